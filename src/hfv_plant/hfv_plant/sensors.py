"""What the vehicle's sensors measure: an IMU at the centre of gravity and an air-data system.

The controllers' error derivatives should come from measurements, not from the nominal
model's prediction (issue 13): under eq. 60 the model's gamma_dot is wrong, the specific
force the IMU senses is not. The sensor equations (docs/sensors.md has the derivation):

* **Accelerometers** (IMU at the c.g., body axes x forward along the thrust line, n normal,
  positive up, i.e. -z of the usual body frame) sense the specific force, every force but
  gravity over the mass. Thrust acts along x (eqs. 1 and 3 carry T cos(alpha), T sin(alpha));
  lift is normal to the velocity (up), drag along -V; the body x axis is alpha above V:

      a_x = (T - D cos(alpha) + L sin(alpha)) / m
      a_n = (L cos(alpha) + D sin(alpha)) / m                 (n_z = a_n / g, in g)

* **Rate gyro**: the body pitch rate Q. **Angular accelerometer**: Q_dot, as a pair of
  normal accelerometers at stations x1, x2 measures it on a rigid body,
  (a_n(x2) - a_n(x1)) / (x2 - x1) = Q_dot; here eq. 5's Q_dot (with the modes' coupling).
  The synthetic output's rate y_dot = gamma_dot - k Q_dot needs it undelayed: the elevator's
  lift in gamma_dot and its moment in Q_dot cancel only if both are read at the same instant
  (k V is a constant of the vehicle, so this is also what one normal accelerometer at
  x_a = -k V, 58 ft ahead of the c.g., senses: V y_dot up to terms in 1 - cos(alpha)). **INS**: pitch attitude theta and flight-path angle
  gamma (from the inertial velocity vector). **Air data**: alpha, V (airspeed; no wind in this
  model, so V is also the inertial speed), h (altitude).
* **Derived rates.** Rotating (a_x, a_n) by -alpha into wind axes and adding gravity gives
  eqs. 1 and 3 from measured quantities only:

      V_dot     = a_x cos(alpha) - a_n sin(alpha) - g sin(gamma)
      gamma_dot = (a_x sin(alpha) + a_n cos(alpha) - g cos(gamma)) / V

  With alpha, gamma, V and the specific force measured, these are the vehicle's true
  V_dot and gamma_dot whatever its coefficients are (the nominal model's prediction is not).

What is not modelled, and why: the IMU sits at the c.g. and sees the rigid-body motion only;
a real one at a station x_a also senses x_a Q_dot and the local bending accelerations, whose
mode shapes the (placeholder) flexible data do not give. The force fits have no eta terms, so
a_x and a_n carry no flexible content; Q does (eq. 5 couples the modes into Q_dot).

**Errors** (``SensorConfig``): per sensor a white noise (standard deviation per sample) and a
bias (a fixed value plus an optional seeded draw); noise-free by default. Each sensor draws
from its own stream spawned from one seed, so adding noise to one sensor leaves the others'
sequences unchanged and a run reproduces from its seed. ``TYPICAL_ERRORS`` documents the
levels used in the analyses (docs/sensors.md gives their sources).

Arithmetic is array-generic: every function works on floats and on numpy arrays of one
shape (the batched engine evaluates B vehicles at once); with floats it stays on ``math``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from .model import SCALAR_EQUATIONS
from .params import ModelParams

#: the measured quantities, in the order of ``Measurement`` (units in UNITS)
SENSORS = ("a_x", "a_n", "Q", "Q_dot", "alpha", "V", "h", "gamma", "theta")
UNITS = {"a_x": "ft/s^2", "a_n": "ft/s^2", "Q": "rad/s", "Q_dot": "rad/s^2", "alpha": "rad", "V": "ft/s",
         "h": "ft", "gamma": "rad", "theta": "rad"}


def _lib(a):
    """math for Python floats (fast), numpy otherwise (arrays, numpy scalars)."""
    return math if isinstance(a, (float, int)) else np


class Measurement(NamedTuple):
    """One sample of the sensors, and the rates derived from it (``flight_path_rates``)."""

    a_x: object
    a_n: object
    Q: object
    Q_dot: object
    alpha: object
    V: object
    h: object
    gamma: object
    theta: object
    V_dot: object
    gamma_dot: object


def specific_force(T, D, L, alpha, m: float):
    """(a_x, a_n): body-axis specific force, ft/s^2, from thrust, drag, lift (lbf/ft) and alpha."""
    xp = _lib(alpha)
    sa, ca = xp.sin(alpha), xp.cos(alpha)
    return (T - D * ca + L * sa) / m, (L * ca + D * sa) / m


def flight_path_rates(a_x, a_n, alpha, gamma, V, g: float):
    """(V_dot, gamma_dot) of eqs. 1 and 3 from the specific force, alpha, gamma and V."""
    xp = _lib(alpha)
    sa, ca = xp.sin(alpha), xp.cos(alpha)
    return (a_x * ca - a_n * sa - g * xp.sin(gamma),
            (a_x * sa + a_n * ca - g * xp.cos(gamma)) / V)


def true_readings(x, u, c, p: ModelParams, eqs=SCALAR_EQUATIONS) -> tuple:
    """The error-free sensor values (SENSORS order) at state ``x`` under input ``u`` = (Phi, de)
    held at that instant and coefficients ``c``; ``eqs``: hfv_plant.model's equations on floats
    (default) or on (B,) arrays (``model.ARRAY``, the batched engine)."""
    f = eqs.forces(x, u, c, p)
    a_x, a_n = specific_force(f.T, f.D, f.L, f.alpha, p.m)
    return a_x, a_n, x[4], eqs.modal_accelerations(x, f, p)[0], f.alpha, x[0], x[1], x[2], x[3]


@dataclass(frozen=True)
class SensorError:
    """Errors of one sensor, in its unit: white noise ``noise`` (standard deviation per sample),
    bias = ``bias`` + ``bias_std`` * N(0, 1) drawn once from the sensor's seeded stream."""

    noise: float = 0.0
    bias: float = 0.0
    bias_std: float = 0.0

    def __post_init__(self):
        for name in ("noise", "bias", "bias_std"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError(f"SensorError.{name} must be a finite number, got {v!r}")
            object.__setattr__(self, name, float(v))
        if self.noise < 0 or self.bias_std < 0:
            raise ValueError(f"SensorError: noise and bias_std must be >= 0, got {self.noise}, {self.bias_std}")


@dataclass(frozen=True)
class SensorConfig:
    """Errors per sensor (names of SENSORS; missing ones are exact) and the seed of their draws."""

    errors: dict = field(default_factory=dict)
    seed: int = 0

    def __post_init__(self):
        unknown = sorted(set(self.errors) - set(SENSORS))
        if unknown:
            raise ValueError(f"SensorConfig: unknown sensor(s) {', '.join(unknown)}; known: {', '.join(SENSORS)}")
        errs = {}
        for name, e in self.errors.items():
            errs[name] = e if isinstance(e, SensorError) else SensorError(**e)
        object.__setattr__(self, "errors", errs)
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ValueError(f"SensorConfig.seed must be an integer >= 0, got {self.seed!r}")

    @property
    def exact(self) -> bool:
        return all(e == SensorError() for e in self.errors.values())

    def scaled(self, factor: float) -> "SensorConfig":
        """Every noise and bias multiplied by ``factor`` (same seed): for noise sweeps."""
        return SensorConfig({n: SensorError(e.noise * factor, e.bias * factor, e.bias_std * factor)
                             for n, e in self.errors.items()}, self.seed)


#: Levels used in the analyses (1 sigma per 100 Hz sample; docs/sensors.md): a tactical-grade
#: IMU (accelerometer ~300 ug noise, ~100 ug bias; gyro 0.1 deg/sqrt(h) random walk, i.e.
#: 0.017 deg/s per 100 Hz sample, 1 deg/h bias; Q_dot from two such accelerometers 50 ft
#: apart: 0.01 sqrt(2) / 50 rad/s^2), an INS attitude and flight-path angle to
#: 0.01 deg, and a flush air-data system (alpha to 0.1 deg, V to 1 ft/s, h to 10 ft).
TYPICAL_ERRORS = {
    "a_x": SensorError(noise=0.01, bias_std=0.003),
    "a_n": SensorError(noise=0.01, bias_std=0.003),
    "Q": SensorError(noise=math.radians(0.1 / 60.0) * 10.0, bias_std=math.radians(1.0 / 3600.0)),
    "Q_dot": SensorError(noise=0.01 * math.sqrt(2.0) / 50.0, bias_std=0.003 * math.sqrt(2.0) / 50.0),
    "alpha": SensorError(noise=math.radians(0.1)),
    "V": SensorError(noise=1.0),
    "h": SensorError(noise=10.0),
    "gamma": SensorError(noise=math.radians(0.01)),
    "theta": SensorError(noise=math.radians(0.01)),
}


class Sensors:
    """Sampled sensors with the errors of ``config``; ``shape``: () for one vehicle, (B,) for B.

    ``measure(true)`` takes the error-free values (SENSORS order: ``true_readings`` or the
    batched engine's arrays) and returns a Measurement whose derived rates use the *measured*
    values, as the vehicle's computer would.
    """

    def __init__(self, config: SensorConfig | None = None, shape: tuple = ()):
        self.config = config if config is not None else SensorConfig()
        self.shape = tuple(shape)
        streams = np.random.SeedSequence(self.config.seed).spawn(len(SENSORS))
        self._noisy = []
        self._bias = {}
        for name, ss in zip(SENSORS, streams):
            e = self.config.errors.get(name)
            if e is None or e == SensorError():
                continue
            rng = np.random.default_rng(ss)
            bias = e.bias + (e.bias_std * rng.standard_normal(self.shape) if e.bias_std else 0.0)
            self._bias[name] = float(bias) if self.shape == () else bias
            if e.noise:
                self._noisy.append((name, rng, e.noise))

    def measure(self, true, g: float) -> Measurement:
        if not self._bias and not self._noisy:
            return measurement(true, g)
        values = dict(zip(SENSORS, true))
        for name, b in self._bias.items():
            values[name] = values[name] + b
        for name, rng, sd in self._noisy:
            n = sd * rng.standard_normal(self.shape)
            values[name] = values[name] + (float(n) if self.shape == () else n)
        return measurement([values[n] for n in SENSORS], g)


def exact_measurement(x, u, c, p: ModelParams) -> Measurement:
    """The error-free Measurement at state ``x`` under held input ``u`` and coefficients ``c``
    (scalar; the plant's reading without sensor errors, for analyses and tests)."""
    return measurement(true_readings(x, u, c, p), p.g)


def measurement(readings, g: float) -> Measurement:
    """The Measurement of sensor readings (SENSORS order), with the rates derived from them:
    what the vehicle's computer (or a controller node receiving the readings) computes."""
    a_x, a_n, _, _, alpha, V, _, gamma, _ = readings
    return Measurement(*readings, *flight_path_rates(a_x, a_n, alpha, gamma, V, g))
