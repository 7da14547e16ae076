"""Laws that misbehave on purpose, loaded into every process through HFV_LAW_MODULES.

``nan_tbc`` (velocity) is the TBC law except that at step ``nan_step`` its command is NaN;
``kick_tbc`` the same with -kick at ``kick_step`` (under unlimited limits the plant diverges);
written against ``self.xp`` like every law, so the batched engine flies it too.
"""
import math

from hfv_control.laws import Gain, register_law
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
