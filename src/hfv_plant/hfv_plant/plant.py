"""The plant: eqs. 1-7 integrated with fixed-step RK4 under a zero-order-hold command.

One ``step`` is one publish period dt = 1/rate (see docs/architecture.md, timing
convention): the command u_k is clipped to the actuator limits, held over [t_k, t_{k+1}],
and the state is advanced with ``substeps`` RK4 steps of dt/substeps; the eq. 60 factor is
evaluated at each RK stage time, so the time-varying coefficients are integrated to
fourth order too. Times are k*dt (never accumulated), so step k is at exactly t_k.

The default of 2 sub-steps (h = 5 ms at 100 Hz, omega2*h = 0.27 for the second flexible
mode at 53.9 rad/s) comes from a measured error budget. Against solve_ivp (DOP853, rtol
1e-10, period by period) over a 100 s closed-loop run with eq. 60 on, the largest errors
were (tests/test_plant.py prints the full table):
  substeps 1: V 5.0e-6 ft/s, h 4.7e-5 ft, theta 8.8e-9 rad, eta2_dot 4.9e-4
  substeps 2: V 3.2e-7 ft/s, h 3.0e-6 ft, theta 5.6e-10 rad, eta2_dot 3.0e-5
  substeps 4: V 2.0e-8 ft/s, h 1.9e-7 ft, theta 3.4e-11 rad, eta2_dot 1.9e-6
(clean fourth order). Two sub-steps keep RK4's numerical damping of mode 2 below 0.1 % of
its structural damping at about 27 us per period (34 us with eq. 60 active; see
benchmarks/plant_step.py), against ~15 us per extra sub-step.
"""
from __future__ import annotations

import math
from functools import lru_cache
from typing import NamedTuple, Sequence

import numpy as np

from .actuators import ActuatorLimits, CommandError
from .model import N_STATES, derivatives, dynamic_pressure, rk4_period
from .sensors import Measurement, SensorConfig, Sensors, true_readings
from .params import UNCERTAIN_COEFFICIENTS, ModelParams, load_params
from .rules import diverged
from .uncertainty import Uncertainty

__all__ = ["Plant", "StepResult", "DivergenceError", "CommandError", "update"]


class DivergenceError(RuntimeError):
    """The integrated state left the model's domain (non-finite, V <= 0, overflow)."""


def divergence_verdict(k: int, t0: float, dt: float, x, last) -> str:
    """The verdict of a step k -> k + 1 from t0 whose state ``x`` left the model's domain
    (hfv_plant.rules.diverged); ``last``: x_k, the last finite state. Also the batched
    engine's text, run by run."""
    return (f"the vehicle diverged at t = {t0 + dt:.6g} s (step {k + 1}): state {x}; "
            f"last finite state at t = {t0:.6g} s: {last}")


class StepResult(NamedTuple):
    """State x_k at t_k and what produced it.

    ``Phi_applied``/``de_applied`` and the clip flags describe the command held over
    [t_{k-1}, t_k] (after ``reset``: the inputs that held x_0, e.g. the trim's, NaN if
    unknown; not clipped); ``factor``, ``qbar`` and ``alpha`` are
    evaluated at (t_k, x_k). ``measurement``: what the vehicle's sensors read at x_k
    (hfv_plant.sensors), from the true forces under the inputs held over the step that led
    to x_k and the coefficients in force at t_k, with the plant's sensor errors.
    """

    step: int
    t: float
    x: tuple
    factor: float
    Phi_applied: float
    de_applied: float
    Phi_clipped: bool
    de_clipped: bool
    qbar: float
    alpha: float
    measurement: Measurement | None = None


class _Coefficients:
    """Coefficient vector at time t, c_i(t) = c_fixed_i + f_i(t) * c_scaled_i, memoised on t.

    With one common factor (eq. 60) f_i = factor(t) for every perturbed coefficient; with
    per-coefficient overrides the f_i are ``Uncertainty.factors(t)``. RK4's last stage of
    one sub-step is at the first stage time of the next, so the cache saves a third of the
    evaluations; before ``start`` the nominal tuple is returned as is.
    """

    __slots__ = ("unc", "active", "nominal", "fixed", "scaled", "common", "_t", "_f", "_c")

    def __init__(self, p: ModelParams, unc: Uncertainty):
        self.unc = unc
        #: Uncertainty.active, once (the schedule is frozen; the property walks every sine)
        self.active = unc.active
        self.nominal = p.coefficient_vector()
        names = unc.coefficients if self.active else frozenset()
        self.fixed = tuple(0.0 if n in names else p.coefficients[n] for n in UNCERTAIN_COEFFICIENTS)
        self.scaled = tuple(p.coefficients[n] if n in names else 0.0 for n in UNCERTAIN_COEFFICIENTS)
        self.common = not unc.overrides
        self._t = None
        self._f = 1.0
        self._c = self.nominal

    def at(self, t: float) -> tuple:
        if t != self._t:
            f = self.unc.factor(t) if self.active else 1.0
            self._t, self._f = t, f
            if self.common:
                self._c = self.nominal if f == 1.0 else tuple(
                    [a + f * b for a, b in zip(self.fixed, self.scaled)])
            else:
                self._c = self.nominal if t <= self.unc.start or not self.active else tuple(
                    [a + fi * b for a, fi, b in zip(self.fixed, self.unc.factors(t), self.scaled)])
        return self._c

    def factor(self, t: float) -> float:
        self.at(t)
        return self._f


def _check_state(x, t: float, what: str) -> tuple:
    x = tuple(float(v) for v in x)
    if len(x) != N_STATES:
        raise ValueError(f"{what}: state must have {N_STATES} components, got {len(x)}")
    if not all(math.isfinite(v) for v in x):
        raise ValueError(f"{what}: non-finite state at t = {t:.6g} s: {x}")
    if x[0] <= 0.0:
        raise ValueError(f"{what}: non-positive velocity V = {x[0]:.6g} ft/s at t = {t:.6g} s")
    return x


class Plant:
    """Fixed-step RK4 plant with ZOH input, actuator limits and the eq. 60 uncertainty."""

    def __init__(self, params: ModelParams | None = None, uncertainty: Uncertainty = Uncertainty(),
                 limits: ActuatorLimits = ActuatorLimits(), rate: float = 100.0, substeps: int = 2,
                 sensors: SensorConfig | None = None):
        if not (isinstance(rate, (int, float)) and math.isfinite(rate) and rate > 0):
            raise ValueError(f"Plant: rate must be a positive finite number of Hz, got {rate!r}")
        if not (isinstance(substeps, int) and substeps >= 1):
            raise ValueError(f"Plant: substeps must be an integer >= 1, got {substeps!r}")
        self.params = params if params is not None else load_params()
        self.uncertainty = uncertainty
        self.limits = limits
        self.rate = float(rate)
        self.dt = 1.0 / self.rate
        self.substeps = substeps
        self._coeffs = _Coefficients(self.params, uncertainty)
        #: the sensors (errors drawn once per published state, in step order: reproducible)
        self.sensors = Sensors(sensors)
        self.k = 0
        self.x = None

    @property
    def t(self) -> float:
        return self.k * self.dt

    def reset(self, x0: Sequence[float], step: int = 0, held: Sequence[float] = (math.nan, math.nan)) -> StepResult:
        """Set the state x_step at t = step*dt; returns its StepResult (no command yet).

        ``held``: the inputs (Phi, delta_e) that held x_step before, reported as its applied
        inputs (a trimmed vehicle: the trim's), so a controller needs no trim of its own.
        """
        if not isinstance(step, int) or step < 0:
            raise ValueError(f"Plant.reset: step must be a non-negative integer, got {step!r}")
        x = _check_state(x0, step * self.dt, "Plant.reset")
        k_old, x_old = self.k, self.x
        self.k, self.x = step, x
        try:
            return self._result(float(held[0]), float(held[1]), False, False)
        except OverflowError:
            self.k, self.x = k_old, x_old
            raise ValueError(f"Plant.reset: state outside the model's domain (density overflows): {x}") from None

    def _result(self, Pa, da, Pc, dc) -> StepResult:
        t, x, p = self.t, self.x, self.params
        c = self._coeffs.at(t)
        m = self.sensors.measure(true_readings(x, (Pa, da), c, p), p.g)
        return StepResult(self.k, t, x, self._coeffs.factor(t), Pa, da, Pc, dc,
                          dynamic_pressure(x[0], x[1], p), x[3] - x[2], m)

    def step(self, Phi: float, delta_e: float) -> StepResult:
        """Advance one period under the held command (Phi, delta_e [rad]); returns x_{k+1}."""
        if self.x is None:
            raise RuntimeError("Plant.step called before Plant.reset")
        Pa, da, Pc, dc = self.limits.apply(Phi, delta_e)
        t0 = self.t
        try:
            x = rk4_period(self.x, (Pa, da), self._coeffs.at, t0, self.dt, self.substeps, self.params)
        except (OverflowError, ZeroDivisionError, ValueError) as exc:
            raise DivergenceError(
                f"the vehicle diverged between t = {t0:.6g} s and {t0 + self.dt:.6g} s "
                f"(step {self.k} -> {self.k + 1}): {exc}; last finite state {self.x}") from exc
        if diverged(x):
            raise DivergenceError(divergence_verdict(self.k, t0, self.dt, x, self.x))
        self.x = x
        self.k += 1
        return self._result(Pa, da, Pc, dc)


@lru_cache(maxsize=1)
def _default_params() -> ModelParams:
    return load_params()


def update(t: float, x, u, params: dict | None = None) -> np.ndarray:
    """dx/dt in python-control's ``NonlinearIOSystem`` updfcn form.

    ``params``: 'model' (ModelParams, default the shipped data), 'uncertainty' (Uncertainty,
    default off), 'limits' (ActuatorLimits or None, default None: the input is used as is).
    """
    params = params or {}
    p = params.get("model") or _default_params()
    unc = params.get("uncertainty") or Uncertainty.off()
    limits = params.get("limits")
    Phi, de = float(u[0]), float(u[1])
    if limits is not None:
        Phi, de = limits.apply(Phi, de)[:2]
    return np.array(derivatives(x, (Phi, de), unc.coefficients_at(p, t), p))
