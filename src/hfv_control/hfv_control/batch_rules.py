"""The closed loop's rules on (B,) arrays, one entry per run: what the scalar loop does in
hfv_plant.actuators.ActuatorLimits.apply (clip and clip flags, non-finite command),
hfv_plant.plant.Plant.step (divergence) and simulator._outside_envelope (the model's
envelope), for the batched engine (hfv_control.batch).

The limits and thresholds are imported from those definitions, never restated; these
functions only apply them elementwise. They are kept in this one module so that the loop
core can absorb them.
"""
from __future__ import annotations

import numpy as np

from hfv_plant.actuators import ActuatorLimits

from hfv_plant.rules import ENVELOPE_DEG


def clip_commands(Phi, delta_e, limits: ActuatorLimits):
    """(Phi_applied, delta_e_applied, Phi_clipped, delta_e_clipped), as ActuatorLimits.apply."""
    Pa = np.where(Phi < limits.Phi_min, limits.Phi_min, np.where(Phi > limits.Phi_max, limits.Phi_max, Phi))
    da = np.where(delta_e < limits.delta_e_min, limits.delta_e_min,
                  np.where(delta_e > limits.delta_e_max, limits.delta_e_max, delta_e))
    return Pa, da, Pa != Phi, da != delta_e


def command_refused(Phi, delta_e):
    """True where a command is not finite (the plant refuses it: CommandError)."""
    return ~(np.isfinite(Phi) & np.isfinite(delta_e))


def diverged(x) -> np.ndarray:
    """True where the integrated state left the model's domain (Plant.step: NaN/inf, V <= 0)."""
    return ~np.isfinite(sum(x)) | ~(x[0] > 0.0)   # the sum is finite iff every component is


def outside_envelope(alpha, gamma, theta) -> np.ndarray:
    """True where |alpha|, |gamma| or |theta| exceeds simulator.ENVELOPE_DEG (the reason's text
    comes from simulator._outside_envelope itself, run by run)."""
    return ((np.abs(np.degrees(alpha)) > ENVELOPE_DEG["alpha"]) | (np.abs(np.degrees(gamma)) > ENVELOPE_DEG["gamma"])
            | (np.abs(np.degrees(theta)) > ENVELOPE_DEG["theta"]))
