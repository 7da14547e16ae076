"""The arithmetic of the loop's rules, written once for floats and numpy arrays alike.

Each function takes Python floats (the scalar loop: simulator, plant node) or numpy arrays
of one shape (a batched engine) and returns the same kind; no branch depends on a value,
so a batch evaluates exactly the formula the scalar loop does. The rules that use them
(hold, clip, refuse, end the run) are in hfv_plant.loop; docs/architecture.md lists them.
"""
from __future__ import annotations

import math

import numpy as np

#: Departure envelope: beyond these |alpha|, |gamma|, |theta| (deg) the curve fits of the
#: model are meaningless, so a run that gets there has left the model and ends (the
#: verdict). Not the scorer's "bounded" envelope (hfv_sim.scoring), which is a quality line.
ENVELOPE_DEG = {"alpha": 30.0, "gamma": 30.0, "theta": 45.0}
#: math.degrees' factor: the test is made in degrees, as the verdict reports it
_DEG_PER_RAD = 180.0 / math.pi
_ALPHA, _GAMMA, _THETA = ENVELOPE_DEG["alpha"], ENVELOPE_DEG["gamma"], ENVELOPE_DEG["theta"]


def is_finite(x):
    """True where x is a finite number (for a float: x - x is 0 unless x is NaN or +-inf,
    the cheapest test in the scalar hot path; for an array: np.isfinite, the same answer)."""
    if isinstance(x, float):
        return x - x == 0.0
    return np.isfinite(x)


def clip(value, low, high):
    """(value limited to [low, high], whether it was limited); value must be finite.

    Floats take the plain comparisons (no numpy call in the scalar hot path); arrays
    np.minimum/np.maximum, which give the same bits element by element.
    """
    if isinstance(value, float):
        applied = low if value < low else high if value > high else value
        return applied, applied != value
    applied = np.minimum(np.maximum(value, low), high)
    return applied, applied != value


def hold(value, last_good):
    """(the command to integrate, whether ``value`` was refused): a non-finite command is
    not integrated, the channel's last good command ``last_good`` is held instead
    (hfv_plant.loop.PlantLoop; arrays: run by run)."""
    if not isinstance(value, (float, int)):   # arrays, and the traced values of hfv_plant.trace
        ok = np.isfinite(value)
        return np.where(ok, value, last_good), ~ok
    return (value, False) if is_finite(value) else (last_good, True)


#: ft: below it a state has left the model's domain (the exponential atmosphere's density
#: overflows a float near h = -1.5e7 ft, so the state's sensors and dynamic pressure could not
#: be evaluated; a finite state that low is reached only by a run already diverging)
MIN_ALTITUDE = -1.0e7


def diverged(x):
    """True where an integrated state x (its components: floats or arrays) left the model's
    domain: NaN or inf anywhere, V <= 0, or h below MIN_ALTITUDE. One sum tests every
    component (it is not finite if one is not, nor if finite ones overflow it: states of
    ~1e308, far outside the model). Plant.step raises DivergenceError on it."""
    s = sum(x)
    if isinstance(s, float):
        return s - s != 0.0 or not x[0] > 0.0 or not x[1] > MIN_ALTITUDE
    return ~np.isfinite(s) | ~(x[0] > 0.0) | ~(x[1] > MIN_ALTITUDE)


def outside_envelope(alpha, gamma, theta):
    """True where any of |alpha|, |gamma|, |theta| (rad) exceeds ENVELOPE_DEG (floats: the
    same comparisons, short-circuited: the scalar loop asks it three times a step)."""
    d = _DEG_PER_RAD
    if isinstance(alpha, float):
        return abs(alpha * d) > _ALPHA or abs(gamma * d) > _GAMMA or abs(theta * d) > _THETA
    return (abs(alpha * d) > _ALPHA) | (abs(gamma * d) > _GAMMA) | (abs(theta * d) > _THETA)


def envelope_breach(alpha: float, gamma: float, theta: float) -> str:
    """Which limit a scalar state breaks, for the verdict ('' inside the envelope)."""
    for name, v in (("alpha", alpha), ("gamma", gamma), ("theta", theta)):
        deg = abs(v * _DEG_PER_RAD)
        if deg > ENVELOPE_DEG[name]:
            return f"|{name}| = {deg:.3g} deg > {ENVELOPE_DEG[name]:g} deg"
    return ""
