"""Parametric uncertainty of eq. 60 of the seed paper.

C = C0 for t <= start, and C = C0 * (1 + amplitude * sin(frequency * t)) after, one common
factor for every coefficient named in ``coefficients``. The sine is of t itself, as printed
(not of t - start), so the factor jumps from 1 to 1 + 0.4 sin(5 pi) = 1 at t = 50 s (it is
continuous there by luck of the numbers: sin(0.1 pi * 50) = 0).
Only the plant uses this; the controllers keep the nominal model. ``eq60_factor`` is the
formula itself, array-generic (hfv_plant.backend): the batched engine evaluates it on (B,)
arrays of per-run parameters.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from .backend import SCALAR
from .model import perturbed_coefficients
from .params import UNCERTAIN_COEFFICIENTS, ModelParams


def eq60_factor(t, start, amplitude, frequency, enabled, xp=SCALAR):
    """1 + amplitude sin(frequency t) where enabled and t > start, else 1 (floats or arrays)."""
    return xp.where(enabled & (t > start), 1.0 + amplitude * xp.sin(frequency * t), 1.0)


@dataclass(frozen=True)
class Uncertainty:
    """The eq. 60 schedule; ``frequency`` in rad/s (0.1*pi: sin(0.1 pi t), a 20 s period)."""

    start: float = 50.0
    amplitude: float = 0.4
    frequency: float = 0.1 * math.pi
    coefficients: frozenset = field(default_factory=lambda: frozenset(UNCERTAIN_COEFFICIENTS))
    enabled: bool = True

    def __post_init__(self):
        for name in ("start", "amplitude", "frequency"):
            value = getattr(self, name)
            try:
                value = float(value)
            except (TypeError, ValueError):
                raise ValueError(f"Uncertainty.{name} must be a number, got {value!r}") from None
            if not math.isfinite(value):
                raise ValueError(f"Uncertainty.{name} must be finite, got {value!r}")
            object.__setattr__(self, name, value)
        if not 0.0 <= self.amplitude < 1.0:
            # at amplitude >= 1 the factor reaches zero or below and the coefficients flip sign
            raise ValueError(f"Uncertainty.amplitude must be in [0, 1), got {self.amplitude}")
        if self.frequency < 0.0:
            raise ValueError(f"Uncertainty.frequency must be >= 0 rad/s, got {self.frequency}")
        if isinstance(self.coefficients, str):
            raise ValueError("Uncertainty.coefficients must be a collection of names, not one string")
        names = frozenset(self.coefficients)
        unknown = sorted(str(n) for n in names - frozenset(UNCERTAIN_COEFFICIENTS))
        if unknown:
            raise ValueError(
                f"Uncertainty.coefficients has unknown names {unknown}; "
                f"known: {', '.join(UNCERTAIN_COEFFICIENTS)}")
        object.__setattr__(self, "coefficients", names)
        if not isinstance(self.enabled, bool):
            raise ValueError(f"Uncertainty.enabled must be a bool, got {self.enabled!r}")

    @classmethod
    def off(cls) -> "Uncertainty":
        """No uncertainty: the nominal model at every time."""
        return cls(enabled=False)

    @property
    def active(self) -> bool:
        """True when the schedule can change any coefficient."""
        return self.enabled and self.amplitude != 0.0 and bool(self.coefficients)

    def factor(self, t: float) -> float:
        """The common multiplier 1 + amplitude sin(frequency t) for t > start, 1 otherwise."""
        return eq60_factor(t, self.start, self.amplitude, self.frequency, self.enabled)

    def coefficients_at(self, p: ModelParams, t: float) -> tuple:
        """Coefficient vector (UNCERTAIN_COEFFICIENTS order) in force at time ``t``."""
        return perturbed_coefficients(p, self.factor(t), self.coefficients)
