"""Parametric uncertainty: eq. 60 of the seed paper and its generalisation.

Each coefficient C_i of UNCERTAIN_COEFFICIENTS named in ``coefficients`` is C0_i * f_i(t) with

    f_i(t) = 1 + a_i sin(w_i t + p_i) s(t),
    s(t) = 0 for t <= start,  S((t - start) / ramp) for start < t < start + ramp,  1 after,

S(x) = 3x^2 - 2x^3 (a C^1 smooth step); coefficients not named keep f_i = 1. By default every
a_i, w_i, p_i is the common (amplitude, frequency, phase) and ramp = 0, which is eq. 60 as
printed, C = C0 (1 + 0.4 sin(0.1 pi t)) for t > 50 s, bit for bit. The sine is of t itself
(not of t - start), so eq. 60 is continuous at 50 s only by luck of the numbers
(sin(0.1 pi * 50) = 0); with another phase or frequency it jumps at the onset unless
ramp > 0, which makes every f_i continuous there for any draw (f_i(start) = 1).
``overrides`` give single coefficients their own (a_i, w_i, p_i): an independent factor per
coefficient. The common factor ``factor(t)`` (State.uncertainty_factor) is f itself without
overrides and the mean of the perturbed coefficients' f_i with them.

``sine_factor`` is the one formula; it takes numpy arrays of any common shape (a batch of
runs) as well as floats. Only the plant uses this; the controllers keep the nominal model.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .backend import NUMPY
from .params import UNCERTAIN_COEFFICIENTS, ModelParams

_INDEX = {name: i for i, name in enumerate(UNCERTAIN_COEFFICIENTS)}
#: steps (of per_step grid points) between two exact evaluations of the sines by angle addition
#: (GridFactors, hfv_sim.kernel): their rounding grows at most linearly in it
SPAN = 16


def onset_ramp(t, start, ramp, xp=NUMPY):
    """s(t) of the module docstring: 0 up to ``start``, a smooth step over ``ramp`` s, 1 after.
    Floats take the branches; arrays (``xp``: numpy, or hfv_plant.trace's recorder) the same
    values without them."""
    if isinstance(t, float) and isinstance(start, float) and isinstance(ramp, float):
        if t <= start:
            return 0.0
        if ramp <= 0.0 or t >= start + ramp:
            return 1.0
        x = (t - start) / ramp
        return x * x * (3.0 - 2.0 * x)
    if xp is NUMPY:
        t, start, ramp = np.asarray(t, float), np.asarray(start, float), np.asarray(ramp, float)
    x = xp.clip((t - start) / xp.where(ramp > 0.0, ramp, 1.0), 0.0, 1.0)
    s = xp.where(ramp > 0.0, x * x * (3.0 - 2.0 * x), 1.0)
    return xp.where(t <= start, 0.0, s)


def sine_factor(t, start, amplitude, frequency, phase=0.0, ramp=0.0, xp=NUMPY):
    """f(t) = 1 + amplitude sin(frequency t + phase) s(t): floats (math.sin) or arrays (``xp``)."""
    s = onset_ramp(t, start, ramp, xp)
    if isinstance(s, float):
        return 1.0 if s == 0.0 else 1.0 + amplitude * math.sin(frequency * t + phase) * s
    if xp is NUMPY:
        amplitude, frequency = np.asarray(amplitude), np.asarray(frequency)
    return 1.0 + amplitude * xp.sin(frequency * t + phase) * s


def grid_wave(S, C, a_cos, a_sin):
    """a sin(x + d) by angle addition, from (S, C) = (sin x, cos x) and the tabulated
    a cos(d), a sin(d): ``GridFactors``' and the compiled engine's (hfv_sim.kernel) formula."""
    return S * a_cos + C * a_sin


def grid_tables(a, w, delta: float, per_step: int) -> tuple:
    """What the angle additions read, for sines a sin(w t + p) on a grid of spacing ``delta``:
    [a cos(w j delta)] and [a sin(w j delta)] for j = 0..per_step, and (cos, sin) of the
    step's angle w per_step delta (numpy arrays of any shape)."""
    angles = [w * (j * delta) for j in range(per_step + 1)]
    return [a * np.cos(x) for x in angles], [a * np.sin(x) for x in angles], (np.cos(angles[-1]), np.sin(angles[-1]))


def anchored(w, t, p, xp=NUMPY) -> tuple:
    """(sin x, cos x) of x = w t + p, evaluated afresh: where the angle additions start again."""
    x = w * t + p
    return xp.sin(x), xp.cos(x)


def rotated(S, C, cos_d, sin_d) -> tuple:
    """(sin, cos) of x + d from (sin x, cos x) and (cos d, sin d): the anchor moved on by d."""
    return S * cos_d + C * sin_d, C * cos_d - S * sin_d


class GridFactors:
    """``sine_factor`` for a table of sines (numpy arrays, shape (..., B)) at times on a grid
    t = t_a + j delta, without a sine per time: the batched engine's path (hfv_sim.batch).

    An integrator's stage times lie on such a grid (RK4: t0 + i h, + h/2, + h; delta = h/2).
    ``at(t)`` snaps t - t_a to the grid and uses the angle addition
    sin(x + w j delta) = sin x cos(w j delta) + cos x sin(w j delta), x = w t_a + p, with
    a cos(w j delta) and a sin(w j delta) tabulated for j = 0..``per_step`` (one step of the
    caller). Past the step the base t_a moves on by ``per_step`` points, (sin x, cos x)
    rotated by the tabulated angle; every ``span`` rotations, or at a time off the grid, they
    are evaluated afresh (np.sin, np.cos) at the requested t. So the cost is a few
    element-wise operations per time plus two sines per ``span`` steps (np.sin of float64 costs
    ~40 multiplications here); it equals sine_factor to rounding (the rotations' error grows at
    most linearly in ``span``; tested to 1e-13 over 100 s). The onset ramp s(t) is evaluated
    at t itself (``onset_ramp``). The last result is memoised by grid point.
    """

    #: a time is on the grid if it is within this fraction of delta of a grid point
    SNAP = 1e-6

    def __init__(self, start, amplitude, frequency, phase, ramp, delta: float, per_step: int, span: int = None):
        self.start, self.ramp = np.asarray(start, float), np.asarray(ramp, float)
        self.a = np.asarray(amplitude, float)
        self.w, self.p = np.broadcast_arrays(np.asarray(frequency, float), np.asarray(phase, float))
        self.delta, self.per_step, self.span = float(delta), int(per_step), int(SPAN if span is None else span)
        self.a_cos, self.a_sin, self.rot = grid_tables(self.a, self.w, self.delta, self.per_step)
        self.ramped = float(np.max(self.start + self.ramp)) if self.start.size else -math.inf
        self.base = None     # t_a + m per_step delta, the time of (S, C)
        self.key = None
        self.f = None

    def _anchor(self, t: float) -> None:
        self.S, self.C = anchored(self.w, t, self.p)
        self.t_a, self.m, self.base = t, 0, t

    def take(self, keep) -> None:
        """Only the entries ``keep`` of the last axis (runs) from now on."""
        for name in ("start", "ramp", "a", "w", "p", *(("S", "C") if self.base is not None else ())):
            setattr(self, name, getattr(self, name)[..., keep])
        self.a_cos, self.a_sin = [v[..., keep] for v in self.a_cos], [v[..., keep] for v in self.a_sin]
        self.rot = tuple(v[..., keep] for v in self.rot)
        self.ramped = float(np.max(self.start + self.ramp)) if self.start.size else -math.inf
        self.key = None

    def at(self, t: float) -> np.ndarray:
        """f(t) of every sine in the table (sine_factor(t, start, amplitude, frequency, phase, ramp))."""
        if self.base is None:
            self._anchor(t)
        d = (t - self.base) / self.delta
        j = round(d)
        if j > self.per_step and j <= 2 * self.per_step and self.m < self.span and abs(d - j) <= self.SNAP:
            self.S, self.C = rotated(self.S, self.C, *self.rot)
            self.m += 1
            self.base = self.t_a + self.m * self.per_step * self.delta
            d = (t - self.base) / self.delta
            j = round(d)
        if not (0 <= j <= self.per_step and abs(d - j) <= self.SNAP):
            self._anchor(t)
            j = 0
        key = (self.t_a, self.m, j)
        if key != self.key:
            self.key = key
            wave = grid_wave(self.S, self.C, self.a_cos[j], self.a_sin[j])
            if t <= self.ramped:      # some run is before or in its onset ramp
                wave *= onset_ramp(t, self.start, self.ramp)
            self.f = wave + 1.0
        return self.f


def _number(owner: str, name: str, value) -> float:
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{owner}.{name} must be a number, got {value!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"{owner}.{name} must be finite, got {value!r}")
    return value


def _check_sine(owner: str, amplitude: float, frequency: float) -> None:
    if not 0.0 <= amplitude < 1.0:
        # at amplitude >= 1 the factor reaches zero or below and the coefficients flip sign
        raise ValueError(f"{owner}.amplitude must be in [0, 1), got {amplitude}")
    if frequency < 0.0:
        raise ValueError(f"{owner}.frequency must be >= 0 rad/s, got {frequency}")


@dataclass(frozen=True)
class Uncertainty:
    """The schedule; ``frequency`` in rad/s (0.1*pi: sin(0.1 pi t), a 20 s period), ``phase`` in rad,
    ``ramp`` in s; ``overrides``: (name, amplitude, frequency, phase) per independently drawn coefficient."""

    start: float = 50.0
    amplitude: float = 0.4
    frequency: float = 0.1 * math.pi
    coefficients: frozenset = field(default_factory=lambda: frozenset(UNCERTAIN_COEFFICIENTS))
    enabled: bool = True
    phase: float = 0.0
    ramp: float = 0.0
    overrides: tuple = ()

    def __post_init__(self):
        for name in ("start", "amplitude", "frequency", "phase", "ramp"):
            object.__setattr__(self, name, _number("Uncertainty", name, getattr(self, name)))
        _check_sine("Uncertainty", self.amplitude, self.frequency)
        if self.ramp < 0.0:
            raise ValueError(f"Uncertainty.ramp must be >= 0 s, got {self.ramp}")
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
        overrides = []
        for item in self.overrides:
            try:
                name, a, w, p = item
            except (TypeError, ValueError):
                raise ValueError(f"Uncertainty.overrides: each item is (name, amplitude, frequency, phase), "
                                 f"got {item!r}") from None
            if name not in _INDEX:
                raise ValueError(f"Uncertainty.overrides: unknown coefficient {name!r}; "
                                 f"known: {', '.join(UNCERTAIN_COEFFICIENTS)}")
            owner = f"Uncertainty.overrides[{name}]"
            a, w, p = (_number(owner, k, v) for k, v in (("amplitude", a), ("frequency", w), ("phase", p)))
            _check_sine(owner, a, w)
            overrides.append((name, a, w, p))
        if len({o[0] for o in overrides}) != len(overrides):
            raise ValueError("Uncertainty.overrides names a coefficient twice")
        object.__setattr__(self, "overrides", tuple(sorted(overrides, key=lambda o: _INDEX[o[0]])))

    @classmethod
    def off(cls) -> "Uncertainty":
        """No uncertainty: the nominal model at every time."""
        return cls(enabled=False)

    @property
    def active(self) -> bool:
        """True when the schedule can change any coefficient."""
        if not (self.enabled and self.coefficients):
            return False
        return any(a != 0.0 for _, a, _, _ in self.sines())

    def sines(self) -> tuple:
        """(name, amplitude, frequency, phase) of every perturbed coefficient, UNCERTAIN_COEFFICIENTS order."""
        own = {o[0]: o for o in self.overrides}
        return tuple(own.get(n, (n, self.amplitude, self.frequency, self.phase))
                     for n in UNCERTAIN_COEFFICIENTS if n in self.coefficients)

    def factor(self, t: float) -> float:
        """The common factor: f(t) without overrides, else the mean f_i(t) of the perturbed coefficients."""
        if not self.enabled or t <= self.start:
            return 1.0
        if not self.overrides:
            return sine_factor(t, self.start, self.amplitude, self.frequency, self.phase, self.ramp)
        f = [sine_factor(t, self.start, a, w, p, self.ramp) for _, a, w, p in self.sines()]
        return math.fsum(f) / len(f) if f else 1.0

    def factors(self, t: float) -> tuple:
        """f_i(t), one per coefficient of UNCERTAIN_COEFFICIENTS (1.0 for those not perturbed)."""
        if not self.enabled or t <= self.start:
            return (1.0,) * len(UNCERTAIN_COEFFICIENTS)
        if not self.overrides:
            f = self.factor(t)
            return tuple(f if n in self.coefficients else 1.0 for n in UNCERTAIN_COEFFICIENTS)
        out = [1.0] * len(UNCERTAIN_COEFFICIENTS)
        for name, a, w, p in self.sines():
            out[_INDEX[name]] = sine_factor(t, self.start, a, w, p, self.ramp)
        return tuple(out)

    def coefficients_at(self, p: ModelParams, t: float) -> tuple:
        """Coefficient vector (UNCERTAIN_COEFFICIENTS order) in force at time ``t``."""
        return tuple(p.coefficients[n] * f for n, f in zip(UNCERTAIN_COEFFICIENTS, self.factors(t)))


def coefficient_table(params: ModelParams, uncertainties: list):
    """t -> the coefficient vectors in force for B schedules at once (27 rows of (B,) arrays,
    UNCERTAIN_COEFFICIENTS order), ``sine_factor`` on a (27, B) table of each schedule's sines
    (amplitude 0 where a schedule leaves a coefficient alone or is inactive): what an oracle
    law (hfv_control.laws.base.Truth) evaluates; column j equals
    ``uncertainties[j].coefficients_at(params, t)`` to rounding."""
    n, B = len(UNCERTAIN_COEFFICIENTS), len(uncertainties)
    a, w, ph = np.zeros((n, B)), np.zeros((n, B)), np.zeros((n, B))
    for j, u in enumerate(uncertainties):
        if u.active:
            for name, aj, wj, pj in u.sines():
                i = _INDEX[name]
                a[i, j], w[i, j], ph[i, j] = aj, wj, pj
    start = np.array([u.start for u in uncertainties])
    ramp = np.array([u.ramp for u in uncertainties])
    nominal = np.array(params.coefficient_vector())[:, None]

    def at(t: float) -> tuple:
        return tuple(nominal * sine_factor(t, start, a, w, ph, ramp))
    return at
