"""A law of your own, in one class: throttle from a PI on the velocity error.

Fly it (tests/test_docs.py does, on a short run):
    PYTHONPATH=docs/tutorials HFV_LAW_MODULES=pi_law python scripts/simulate.py --velocity-law pi
"""
import math

from hfv_control.laws import ControlLaw, Gain, register_law


@register_law
class PIThrottle(ControlLaw):
    """Phi = bias + k_P (V_ref - V) + k_I * integral of (V_ref - V): no model, no adaptation."""

    channel = "velocity"
    name = "pi"
    GAINS = {"k_P": Gain(0.05, "positive", "proportional gain, 1/(ft/s)"),
             "k_I": Gain(0.01, "positive", "integral gain, 1/ft")}

    def reset(self):
        self.integral = 0.0
        self.bias = math.nan          # taken from the first state's applied throttle (the trim's)

    def _match(self, state, ref, value):
        """Bumpless: the next step returns ``value`` (a swap hands over the last command)."""
        self.integral = 0.0
        self.bias = value - self.gains["k_P"] * (ref.V - state.V)

    def _step(self, state, ref):
        if math.isnan(self.bias):
            self.bias = state.Phi_applied
        error = ref.V - state.V
        u = self.bias + self.gains["k_P"] * error + self.gains["k_I"] * self.integral
        self.integral += error * self.dt
        return u, {"tracking_error": -error, "integral_error": -self.integral, "pseudo_control": 0.0,
                   "adaptive_estimate": 0.0}
