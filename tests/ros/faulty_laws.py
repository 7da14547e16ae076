"""Laws that misbehave on purpose, loaded into every process through HFV_LAW_MODULES.

``nan_tbc`` (velocity) is the TBC law except that at step ``nan_step`` its command is NaN.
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
        return (math.nan if s.step == int(self.gains["nan_step"]) else value), diagnostics
