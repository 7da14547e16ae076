"""Position limits of the two inputs: fuel equivalence ratio Phi and elevator delta_e.

Defaults (see ``ActuatorLimits`` for the reasons and the numbers behind them): Phi in
[0.05, 1.5], delta_e in [-20 deg, +20 deg]. Commands outside are clipped and the clip is reported; a non-finite
command is refused (``CommandError``) so that it can never reach the integrator.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .rules import clip


class CommandError(ValueError):
    """A command is not a finite number."""


DEG = math.pi / 180.0


@dataclass(frozen=True)
class ActuatorLimits:
    """Saturation of (Phi, delta_e); delta_e in rad.

    Why these values (no source found states the validity range of the Parker et al. 2007
    fits; these are the project's choice, made from the numbers below):
    * The only public code found that uses these very coefficients with input bounds
      (unm-hscl/vigsiv-CSS-L-STOC-ECF, MATLAB/src/Figure5.m, source D of the data file)
      bounds Phi in [0.2, 1.2] and delta_e in [-15, 15] deg (0.2618 rad).
    * delta_e: +15 deg is too tight for this project's data. Trim at V = 7846.4 ft/s,
      h = 85000 ft needs 12.3 deg nominally and 16.4 deg when eq. 60 scales every
      coefficient by 0.6 (t = 55 s; 10.8 deg at 1.4), so the paper's scenario could not even
      hold level flight within +15 deg. [-20, 20] deg, a common elevator travel in control
      studies of this vehicle, leaves 7.7 deg above nominal trim and 3.6 deg above the
      worst-case uncertain trim; the fits are quadratic in delta_e and we do not extrapolate
      them further.
    * Phi: trim needs 0.22-0.42 over the uncertainty range and 0.26-0.32 over V in
      [7700, 8700] ft/s, h in [80000, 90000] ft. The lower bound 0.05 keeps the engine lit
      (Phi = 0 is not a flight condition the thrust fit represents; its beta8 gives drag-like
      negative thrust); the upper bound 1.5 is the usual generous bound for this model,
      wider than D's 1.2 so that the limit rarely binds, while keeping the affine thrust
      fit from being extrapolated without bound (stoichiometric is Phi = 1).
    """

    Phi_min: float = 0.05
    Phi_max: float = 1.5
    delta_e_min: float = -20.0 * DEG
    delta_e_max: float = 20.0 * DEG

    def __post_init__(self):
        for name in ("Phi_min", "Phi_max", "delta_e_min", "delta_e_max"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError(f"ActuatorLimits.{name} must be a finite number, got {value!r}")
            object.__setattr__(self, name, float(value))
        if not self.Phi_min < self.Phi_max:
            raise ValueError(f"ActuatorLimits: Phi_min {self.Phi_min} must be < Phi_max {self.Phi_max}")
        if not self.delta_e_min < self.delta_e_max:
            raise ValueError(
                f"ActuatorLimits: delta_e_min {self.delta_e_min} must be < delta_e_max {self.delta_e_max} rad")

    @classmethod
    def unlimited(cls) -> "ActuatorLimits":
        """Very wide limits, for analyses that must not saturate (still refuses NaN)."""
        return cls(-1e12, 1e12, -1e12, 1e12)

    def contains(self, Phi: float, delta_e: float) -> bool:
        return self.Phi_min <= Phi <= self.Phi_max and self.delta_e_min <= delta_e <= self.delta_e_max

    def apply(self, Phi: float, delta_e: float) -> tuple[float, float, bool, bool]:
        """(Phi_applied, delta_e_applied, Phi_clipped, delta_e_clipped); raises CommandError on NaN/inf."""
        try:
            Phi = float(Phi)
            delta_e = float(delta_e)
        except (TypeError, ValueError):
            raise CommandError(f"command is not a number: Phi={Phi!r}, delta_e={delta_e!r}") from None
        if not math.isfinite(Phi):
            raise CommandError(f"non-finite command Phi={Phi!r}: refused, not integrated")
        if not math.isfinite(delta_e):
            raise CommandError(f"non-finite command delta_e={delta_e!r} rad: refused, not integrated")
        Pa, Pc = clip(Phi, self.Phi_min, self.Phi_max)
        da, dc = clip(delta_e, self.delta_e_min, self.delta_e_max)
        return Pa, da, Pc, dc
