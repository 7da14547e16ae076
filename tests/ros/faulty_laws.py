"""Laws that misbehave on purpose, loaded into every process through HFV_LAW_MODULES.

``nan_tbc`` (velocity) is the TBC law except that at step ``nan_step`` its command is NaN;
``kick_tbc`` the same with -kick at ``kick_step`` (under unlimited limits the plant diverges);
written against ``self.xp`` like every law, so the batched engine flies it too. ``raise_hb``
(altitude) is HB whose step ``raise_step`` raises (once per process: scalar engines only).
"""
import math
import os

from hfv_control.laws import Gain, register_law
from hfv_control.laws.hb import HBAltitude
from hfv_control.laws.tbc import TBCVelocity


@register_law
class NaNAtStepVelocity(TBCVelocity):
    name = "nan_tbc"
    GAINS = dict(TBCVelocity.GAINS, nan_step=Gain(30.0, "nonnegative", "step whose command is NaN"))

    def _step(self, s, r):
        value, diagnostics = super()._step(s, r)
        return self.xp.where(s.step == self.gains["nan_step"], math.nan, value), diagnostics  # batched too


@register_law
class KickAtStepVelocity(TBCVelocity):
    name = "kick_tbc"
    GAINS = dict(TBCVelocity.GAINS, kick_step=Gain(30.0, "nonnegative", "step whose command is -kick"),
                 kick=Gain(1e12, "positive", "size of the negative command that makes the plant diverge"))

    def _step(self, s, r):
        value, diagnostics = super()._step(s, r)
        return self.xp.where(s.step == self.gains["kick_step"], -self.gains["kick"], value), diagnostics


#: processes in which raise_hb has raised already (a controller re-created in the same process,
#: --composed --on-fault restart, flies on: a crash that does not come back)
_RAISED = set()


@register_law
class RaiseAtStepAltitude(HBAltitude):
    """HB, except that its step ``raise_step`` raises, once per process: a controller whose law
    crashes (a process of its own dies of it; in --composed mode the node is the one lost)."""

    name = "raise_hb"
    GAINS = dict(HBAltitude.GAINS, raise_step=Gain(30.0, "nonnegative", "step whose command raises"))

    def _step(self, s, r):
        if s.step == self.gains["raise_step"] and os.getpid() not in _RAISED:
            _RAISED.add(os.getpid())
            raise RuntimeError(f"raise_hb: the law crashed at step {s.step} (on purpose)")
        return super()._step(s, r)
