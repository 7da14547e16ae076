"""Prototype (issue 13): HB's altitude law with its error derivatives taken from the sensors.

The law of ``laws/hb.py`` predicts xi1 = e_h' and xi2 = e_h'' with the nominal rigid model;
under eq. 60 that prediction is wrong, and the error is fed back with a weight of ~20. This
subclass, registered as altitude law ``hb_measured``, changes only how the law obtains its
signals (``_terms``); the error function, the adaptive law and the inversion F_hat_h^-1 are
the parent's:

* the states it uses (V, h, gamma, theta, Q, alpha) are the sensors' readings;
* y_dot_m = gamma_dot_m - k Q_dot_m: the measured gamma_dot (from the specific force,
  ``hfv_plant.sensors``) and the angular accelerometer's Q_dot, read at the same instant, so
  the elevator's lift and moment cancel in it as they do in the plant; then notches at the
  two bending frequencies (``notch_zeta``; Q_dot carries the modes, which the raw signal
  destabilises), then an observer (``hfv_control.differentiator``, ``omega_d``, ``order_d``
  states) driven by F_hat_h at the command (``observer_input``: an extended state observer;
  without it the observer's lag destabilises the loop); xi1 = its y_dot (``xi1_observed``;
  False: the notched measurement) - gamma_d', xi2 = its y_ddot - gamma_d'' (``xi2_model``:
  the nominal model's, for diagnosis). docs/sensors.md has the evidence for each choice;
* gamma_d's derivatives from measured h' = V sin(gamma), h'' = V_dot sin(gamma) + V cos(gamma)
  gamma_dot and V' = V_dot, and from observers on h'' (for h''') and on V_dot (for V'', V''');
* F_hat_h (y''' at the held elevator and its slope b) stays the nominal model's: it is the
  paper's analytically invertible model (eq. 38), not a derivative estimate.

The observers start (first step, or a bumpless switch) at the measured value with the
nominal model's derivatives; their priors are float attributes listed in STATE, so
``hfv_control.stability.closed_loop_modes(..., altitude_law='hb_measured')`` linearises the
sampled loop with the estimator's states included.

Stand-in until the plant publishes its sensors in State: ``SensorFeed`` computes them from
the PlantState's true state, its applied inputs and its eq. 60 factor (all coefficients
scaled, as by default), with the law's model data as the plant's (true by default; set
``HBAltitudeMeasured.plant_params`` for another plant). Wiring into the real laws needs the
hooks listed in docs/sensors.md.
"""
from __future__ import annotations

import math

from hfv_plant.model import perturbed_coefficients
from hfv_plant.sensors import TYPICAL_ERRORS, Measurement, SensorConfig, Sensors, true_readings

from .differentiator import Differentiator, Notch
from .laws.base import Gain, PlantState, register_law
from .laws.hb import HBAltitude

#: the three observers (signal observed: y_dot_m, V_dot_m, h_ddot_m) and their prior attributes
_OBSERVERS = ("y", "V", "h")


def _names(order: int) -> tuple:
    return tuple(f"obs_{o}{j}" for o in _OBSERVERS for j in range(order))


class SensorFeed:
    """Sensor readings at x_k from a PlantState: the plant's true forces under the inputs held
    over the last step and its eq. 60 factor, plus the configured errors (drawn once per step
    index, so a linearisation, which re-evaluates one step, must use the error-free feed)."""

    def __init__(self, plant_params, config: SensorConfig):
        self.p = plant_params
        self.sensors = Sensors(config)
        self.noisy = not config.exact
        self._last = None

    def __call__(self, s: PlantState) -> Measurement:
        if self.noisy and self._last is not None and self._last[0] == s.step:
            return self._last[1]
        x = (s.V, s.h, s.gamma, s.theta, s.Q, s.eta1, s.eta1_dot, s.eta2, s.eta2_dot)
        c = perturbed_coefficients(self.p, s.factor)
        m = self.sensors.measure(true_readings(x, (s.Phi_applied, s.delta_e_applied), c, self.p), self.p.g)
        self._last = (s.step, m)
        return m


@register_law
class HBAltitudeMeasured(HBAltitude):
    """HB altitude (eqs. 35-52) with xi1 from the sensors and xi2 from a high-gain observer."""

    name = "hb_measured"
    GAINS = dict(HBAltitude.GAINS, **{
        "omega_d": Gain(10.0, "positive", "bandwidth of the derivative observers, rad/s"),
        "order_d": Gain(3.0, "positive", "states of each observer (value and order_d - 1 derivatives), 2..5"),
        "observer_input": Gain(True, "bool", "drive the y_dot observer with F_hat_h at the command (extended state observer)"),
        "notch_zeta": Gain(0.5, "nonnegative", "damping of notches at the two bending frequencies on y_dot_m (0: none)"),
        "xi1_observed": Gain(True, "bool", "xi1 from the observer's estimate of y_dot instead of the raw measurement"),
        "xi2_model": Gain(False, "bool", "diagnosis: xi2 from the nominal model, as hb"),
        "sensor_noise": Gain(0.0, "nonnegative", "sensor errors as a multiple of hfv_plant.sensors.TYPICAL_ERRORS"),
        "sensor_seed": Gain(0.0, "nonnegative", "seed of the sensor errors (an integer)"),
    })
    STATE = HBAltitude.STATE + _names(5) + ("n1_1", "n1_2", "n2_1", "n2_2")
    plant_params = None

    def _configure(self):
        super()._configure()
        g = self.gains
        order = int(g["order_d"])
        if order != g["order_d"] or not 2 <= order <= 5:
            raise ValueError(f"altitude law '{self.name}': order_d must be an integer in 2..5, got {g['order_d']}")
        self._obs = Differentiator(order, g["omega_d"], self.dt)
        p = self.params
        self._notches = (Notch(p.omega1, g["notch_zeta"], self.dt), Notch(p.omega2, g["notch_zeta"], self.dt)) \
            if g["notch_zeta"] else ()
        self._notch_pending = None
        self._names = {o: tuple(f"obs_{o}{j}" for j in range(order)) for o in _OBSERVERS}
        seed = int(g["sensor_seed"])
        if seed != g["sensor_seed"]:
            raise ValueError(f"altitude law '{self.name}': sensor_seed must be an integer, got {g['sensor_seed']}")
        cfg = SensorConfig(TYPICAL_ERRORS, seed).scaled(g["sensor_noise"]) if g["sensor_noise"] else SensorConfig()
        self.feed = SensorFeed(self.plant_params or self.params, cfg)

    def reset(self):
        super().reset()
        for name in _names(5) + ("n1_1", "n1_2", "n2_1", "n2_2"):
            setattr(self, name, math.nan)
        self._pending = None

    def _prior(self, o: str):
        return tuple(getattr(self, n) for n in self._names[o])

    def _signals(self, s: PlantState, Phi: float):
        """Measurement, measured state, nominal derivatives, k and the three observers' inputs."""
        m = self.feed(s)
        model = self.geo.model
        d = model.altitude_derivatives(m.V, m.h, m.gamma, m.alpha, m.Q, Phi, s.delta_e_applied)
        k = model.synthetic_gain(m.V) if self.geo.synthetic else 0.0
        sg, cg = math.sin(m.gamma), math.cos(m.gamma)
        y1 = m.gamma_dot - k * m.Q_dot
        if self._notches:
            pend = []
            for i, nf in enumerate(self._notches, 1):
                st = (getattr(self, f"n{i}_1"), getattr(self, f"n{i}_2"))
                st = st if st[0] == st[0] else nf.seed(y1)
                st, y1 = nf.update(st, y1)
                pend.append(st)
            self._notch_pending = pend
        h2 = m.V_dot * sg + m.V * cg * m.gamma_dot
        # driven by F_hat_h, the observer's top state is the model's error in y''' (seeded 0)
        top = 0.0 if self.gains["observer_input"] else d.g3 - k * d.Q3
        inputs = {"y": (y1, (d.g2 - k * d.Q2, top)), "V": (m.V_dot, (d.V2, d.V3)), "h": (h2, (d.h3,))}
        return m, d, k, inputs

    def _posteriors(self, inputs) -> dict:
        obs = self._obs
        post = {}
        for o, (y, derivs) in inputs.items():
            prior = self._prior(o)
            if prior[0] != prior[0]:
                prior = obs.seed(y, derivs)
            post[o] = obs.correct(prior, y)
        return post

    def initialize(self, state, ref, last_command):
        super().initialize(state, ref, last_command)
        _, _, _, inputs = self._signals(state, self._cross_value(state.Phi_applied))
        self._commit_filters()
        for o, (y, derivs) in inputs.items():
            for n, v in zip(self._names[o], self._obs.seed(y, derivs)):
                setattr(self, n, v)

    def _terms(self, s, r):
        m, d, k, inputs = self._signals(s, self._cross_value(s.Phi_applied))
        post = self._posteriors(inputs)
        self._pending = post
        _, _, y3, b = self.geo.model.output_derivatives(d, k)
        y1 = post["y"][0] if self.gains["xi1_observed"] else inputs["y"][0]
        h_jet = (m.h, m.V * math.sin(m.gamma), inputs["h"][0], post["h"][1])
        V_jet = (m.V, m.V_dot, post["V"][1], post["V"][2] if self._obs.order > 2 else 0.0)
        gd = self.geo.model.gamma_demand(h_jet, V_jet, (r.h, r.h_dot, r.h_ddot, r.h_dddot, r.h_ddddot),
                                         self.geo.kappa, self.geo.arg_limit)
        e = m.gamma - k * m.Q - gd.value
        psq = self.net.psi_sq((m.gamma, m.theta, m.Q))
        y2 = (d.g2 - k * d.Q2) if self.gains["xi2_model"] else post["y"][1]
        return e, y1 - gd.d1, y2 - gd.d2, y3, b, gd, psq

    def _step(self, s, r):
        value, diag = super()._step(s, r)
        for o, post in self._pending.items():
            u = None
            if o == "y" and self.gains["observer_input"]:
                u = diag["pseudo_control"]     # F_hat_h(x_k, delta_e_k): the model's y3 at the command
            for n, v in zip(self._names[o], self._obs.predict(post, u)):
                setattr(self, n, v)
        self._pending = None
        self._commit_filters()
        return value, diag

    def _commit_filters(self):
        for i, st in enumerate(self._notch_pending or (), 1):
            setattr(self, f"n{i}_1", st[0])
            setattr(self, f"n{i}_2", st[1])
