"""The paper's direct nonaffine hybrid controllers (HB): velocity eqs. 13-27, altitude 35-52.

Readings of the printed text that are ours (each is also a gain/option of the law):

* Internal states advance once per control step (architecture timing convention): the
  integrals of V_tilde and e_h by explicit Euler (the command at step k uses the integral
  up to step k-1); the adaptive laws (24), (49) by their exact solution over the step with
  the input E^2 psi'psi held (zero-order hold), phi(k+1) = a phi(k) + (1-a)/2 (eta/2) E^2 psi'psi,
  a = exp(-2 dt): the leakage term -2 phi is linear, so this is exact and cannot overshoot.
* phi_hat starts at ``phi_hat0`` (default 0: nothing learned yet).
* gamma_d = arcsin((h_ref_dot - h_tilde/kappa_h)/V) (see the paper notes); its argument is
  clipped at sin(``gamma_d_max``) (default 5 deg, the FWNN's gamma range), reported in the
  command's ``flight_path_command_clipped``.
* ``derivatives`` (``MeasuredRates``): where xi1 = e_h_dot, xi2 = e_h_ddot and gamma_d's
  derivatives come from. ``measured`` (default): from the sensors (PlantState.measurement):
  y_dot_m = gamma_dot_m - k Q_dot_m (specific force and angular accelerometer, read at one
  instant), notched at the bending frequencies, into an observer driven by F_hat_h at the
  command; xi1 and xi2 are its y_dot and y_ddot, h'' and V_dot are measured, h''' and
  V'', V''' come from observers on them, and the states the law uses are the sensors'
  readings. ``model``: the nominal rigid model's prediction at the state with the inputs
  held over the last step (``nominal.NominalModel``); under eq. 60 it is wrong and the law
  feeds that error back with a weight of ~20 (docs/sensors.md). Either way the reference's
  derivatives are analytic (no numerical differentiation of the reference).
* ``synthetic_output``: the altitude law regulates y = gamma - k(V) Q, k = C_L^de Iyy /
  (m V cbar c_e), instead of gamma. This is where the reproduction departs from the paper:
  with gamma itself the law diverges within seconds on this plant at any gain that gives it
  a useful bandwidth, because of the elevator's direct lift (a right-half-plane zero at
  3.6 rad/s of delta_e -> gamma); y has the same steady value as gamma (Q = 0 in steady
  flight) and no zero in the right half plane. See docs/controllers.md for the evidence.
* ``elevator_lift``: whether the controller's nominal model keeps C_L^de (True, the
  plant's truth) or neglects it (the textbook relative-degree-3 assumption; here the elevator
  carries about 60 % of the trim lift, so neglecting it misplaces the trim).
* ``tau_cross``: each channel's nominal model needs the other channel's input (the drag
  depends on delta_e, gamma_dot and Q_dot on Phi through the thrust). Using the value held
  over the last step closes an algebraic loop between the two laws (d delta_e/d Phi x
  d Phi/d delta_e = 8.3 x 1.7 at the paper's gains: a one-step divergence); the default
  feeds it through a first-order low-pass of 0.5 s instead. A law's own input is always the
  held value (it enters F_hat_h only through the exact affine moment path).
* Gains: section 4's values are kept where the loop flies (K_V1, K_V2, eta_V, rho_V,
  kappa_h, eta_h, rho_h); K_h = 3 and mu_h = 1.5 replace 50 and 7, which excite the
  flexible modes of this plant (gain set "paper" keeps them all; docs/controllers.md).
* ``flight_path_error`` reports e_h of the regulated output, y - gamma_d.
* Every law reads x_k as the sensors give it (``base.sensed_state``: PlantState.measurement
  when the state carries one; noise-free, the state itself bit for bit), whatever its reading
  of the rates.
* FWNN structure (both laws): ``N`` rules (the paper's 10) on the ``centres`` layout
  (fwnn.LAYOUTS; default the lattice, ``random`` drawn from ``centre_seed``), dilation from
  the layout's spacing (fwnn.overlap_dilation). Structural: a batched law has one of each.
"""
from __future__ import annotations

import math
from operator import attrgetter

from hfv_plant.backend import SCALAR

from ..differentiator import Differentiator, Notch
from ..fwnn import FWNN, LAYOUTS, centre_layout
from ..nominal import NominalModel
from .base import ControlLaw, Gain, PlantState, ReferenceSample, register_law, sensed_state

DEG = math.pi / 180.0
SQRT2 = math.sqrt(2.0)

#: FWNN input ranges of section 4: V in ft/s; gamma, theta in rad; Q in rad/s
V_RANGE = ((7700.0, 8700.0),)
H_RANGE = ((-5.0 * DEG, 5.0 * DEG), (-10.0 * DEG, 10.0 * DEG), (-10.0 * DEG, 10.0 * DEG))


def _leak_step(phi: float, drive: float, decay: float) -> float:
    """Exact ZOH step of phi_dot = drive - 2 phi (decay = exp(-2 dt))."""
    return decay * phi + 0.5 * (1.0 - decay) * drive


def _lowpass_gain(dt: float, tau, xp=SCALAR):
    """Per-step gain of the exact ZOH first-order low-pass of time constant tau (0: none, gain 1)."""
    held = tau == 0.0
    return xp.where(held, 1.0, 1.0 - xp.exp(-dt / xp.where(held, 1.0, tau)))


def fwnn_gains() -> dict:
    """The FWNN structure options of an HB law: N, the centre layout, the random layout's seed."""
    return {"N": Gain(10, "integer", "number of FWNN rules (paper: 10)", low=2),
            "centres": Gain(LAYOUTS[0], "choice", "FWNN centre layout (fwnn.LAYOUTS)", choices=LAYOUTS),
            "centre_seed": Gain(0, "integer", "seed of the random centre layout", low=0)}


def fwnn_of(law, ranges) -> FWNN:
    """The law's FWNN over ``ranges`` with its N and centre layout (errors name the law)."""
    g = law.gains
    try:
        centres = centre_layout(g["centres"], g["N"], len(ranges), g["centre_seed"])
    except ValueError as exc:
        raise ValueError(f"{law.channel} law '{law.name}': {exc}") from None
    return FWNN(ranges, N=g["N"], centres=centres, xp=law.xp)


def tau_cross_gain(other: str) -> Gain:
    """The ``tau_cross`` gain of a law whose nominal model needs the ``other`` channel's input."""
    return Gain(0.5, "nonnegative", f"time constant of the low-pass on the other channel's input ({other}) "
                                    "in the nominal model, s; 0: the held value")


#: the model a law inverts (gain ``model``): the nominal coefficients (the paper's), or the
#: plant's own at each instant (an oracle version of the law, laws.base.Truth; laws.oracle)
MODELS = ("nominal", "true")


def model_gain() -> Gain:
    return Gain(MODELS[0], "choice", "the law's model: nominal coefficients, or the plant's true ones at each "
                "instant (an oracle: needs the plant's Truth)", choices=MODELS)


class ModelChoice:
    """Mixin of the laws with a ``model`` gain: with ``model: true`` the law is built with the
    plant's Truth and its nominal model takes the plant's coefficients at each step's t
    (NominalModel.use_coefficients) before it is evaluated; nothing else changes, so with the
    uncertainty off it is the plain law bit for bit."""

    @classmethod
    def needs_truth(cls, gains: dict) -> bool:
        return gains.get("model", cls.GAINS["model"].default) == "true"

    def _true_model(self, t: float, model: NominalModel) -> None:
        if self.truth is not None:
            c = self.truth.coefficients(t)
            model.use_coefficients(tuple(float(v[0]) for v in c) if self.xp.name == "scalar" else c)


class CrossInput:
    """Mixin of the laws whose nominal model needs the other channel's input (``tau_cross``).

    The model sees that input through a first-order low-pass (state ``cross``, started at the
    first held value it is given) or, with tau_cross = 0, the held value itself (``cross``
    then stays NaN: no state). See the module docstring for why.
    """

    cross: float

    def _configure_cross(self) -> None:
        self._cross_gain = _lowpass_gain(self.dt, self.gains["tau_cross"], self.xp)
        self._cross_held = self.xp.uniform(self._cross_gain == 1.0)

    def _cross_value(self, held: float) -> float:
        if self._cross_held:
            return held
        self.cross = self.xp.where(self.xp.isnan(self.cross), held, self.cross)
        return self.cross

    def _cross_advance(self, held: float) -> None:
        """One step of the low-pass towards the input held over this step."""
        if not self._cross_held:
            self.cross = self.cross + self._cross_gain * (held - self.cross)


@register_law
class HBVelocity(ModelChoice, CrossInput, ControlLaw):
    """Eqs. 13-27: v_V = V_ref_dot - K_V1 V~ - K_V2 int V~ - 1/2 V~ phi psi'psi - V~/(2 rho^2)."""

    channel = "velocity"
    name = "hb"
    GAINS = {
        "K_V1": Gain(0.5, "positive", "proportional gain on V - V_ref, 1/s"),
        "K_V2": Gain(0.8, "positive", "integral gain, 1/s^2"),
        "eta_V": Gain(0.1, "positive", "adaptation rate of phi_hat_V (eq. 24)"),
        "rho_V": Gain(SQRT2, "positive", "robust term v_V4 = -V~/(2 rho_V^2) (eq. 27)"),
        "phi_hat0": Gain(0.0, "nonnegative", "initial phi_hat_V"),
        "tau_cross": tau_cross_gain("delta_e, in the drag"),
        "model": model_gain(),
        **fwnn_gains(),
    }
    GAIN_SETS = {"paper": {"K_V1": 0.5, "K_V2": 0.8, "eta_V": 0.1, "rho_V": SQRT2, "tau_cross": 0.0}}
    STATE = ("integral", "phi_hat", "cross")

    def _configure(self):
        g = self.gains
        self.model = NominalModel(self.params, elevator_lift=True, xp=self.xp)
        self.net = fwnn_of(self, V_RANGE)
        self._decay = math.exp(-2.0 * self.dt)
        self._k_rob = 1.0 / (2.0 * g["rho_V"] ** 2)
        self._configure_cross()

    def reset(self):
        self.integral = 0.0
        self.phi_hat = self.gains["phi_hat0"]
        self.cross = math.nan

    def _terms(self, s: PlantState, r: ReferenceSample):
        self._true_model(s.t, self.model)
        x = sensed_state(s)
        Vt = x.V - r.V
        psq = self.net.psi_sq((x.V,))
        a, b = self.model.velocity_affine(x.V, x.h, x.gamma, x.alpha, self._cross_value(s.delta_e_applied))
        return Vt, psq, a, b

    def _pseudo(self, Vt, psq, r):
        g = self.gains
        return (r.V_dot - g["K_V1"] * Vt - g["K_V2"] * self.integral
                - 0.5 * Vt * self.phi_hat * psq - self._k_rob * Vt)

    def _match(self, s, r, value):
        Vt, psq, a, b = self._terms(s, r)
        v_needed = a + b * value
        self.integral = 0.0
        v0 = self._pseudo(Vt, psq, r)
        self.integral = (v0 - v_needed) / self.gains["K_V2"]

    def _step(self, s, r):
        Vt, psq, a, b = self._terms(s, r)
        v = self._pseudo(Vt, psq, r)
        Phi = (v - a) / b
        diag = {"tracking_error": Vt, "integral_error": self.integral,
                "pseudo_control": v, "adaptive_estimate": self.phi_hat}
        self.integral = self.integral + Vt * self.dt
        self.phi_hat = _leak_step(self.phi_hat, 0.5 * self.gains["eta_V"] * Vt * Vt * psq, self._decay)
        self._cross_advance(s.delta_e_applied)
        return Phi, diag


class AltitudeGeometry:
    """What both altitude laws share: the nominal model, the output y and gamma_d."""

    def __init__(self, params, elevator_lift: bool, synthetic_output: bool,
                 kappa_h: float, gamma_d_max: float, xp=SCALAR):
        self.model = NominalModel(params, elevator_lift=elevator_lift, xp=xp)
        self.synthetic = synthetic_output
        self.kappa = kappa_h
        self.arg_limit = xp.sin(gamma_d_max)

    def evaluate(self, s: PlantState, r: ReferenceSample, Phi: float):
        """(d, k, y, y1, y2, y3_at_de0, b, gd) at x_k (as sensed), r_k, with the throttle ``Phi``:
        the rates the nominal model predicts."""
        m, x = self.model, sensed_state(s)
        d = m.altitude_derivatives(x.V, x.h, x.gamma, x.alpha, x.Q, Phi, s.delta_e_applied)
        k = m.synthetic_gain(x.V) if self.synthetic else 0.0
        y1, y2, y3, b = m.output_derivatives(d, k)
        gd = m.gamma_demand((x.h, d.h1, d.h2, d.h3), (x.V, d.V1, d.V2, d.V3),
                            (r.h, r.h_dot, r.h_ddot, r.h_dddot, r.h_ddddot), self.kappa, self.arg_limit, m.xp)
        return d, k, x.gamma - k * x.Q, y1, y2, y3, b, gd


#: the readings of an altitude law's rates (gain ``derivatives``)
DERIVATIVES = ("measured", "model")
#: the signals a measured reading may observe (keys of a law's OBSERVERS)
OBSERVED = {"y": "y_dot_m = gamma_dot_m - k Q_dot_m (notched)", "V": "V_dot_m", "h": "h_ddot_m"}
MAX_ORDER = 5


def rate_gains(notch_zeta: float) -> dict:
    """The gains of ``MeasuredRates``: the reading and its estimator (docs/sensors.md §2-3);
    the notches' damping is the law's own (each law's margins on the flexible plant chose it)."""
    return {
        "derivatives": Gain(DERIVATIVES[0], "choice", "where the law's rates come from: the sensors "
                            "(measured) or the nominal model's prediction (model)", choices=DERIVATIVES),
        "omega_d": Gain(10.0, "positive", "measured: bandwidth of the derivative observers, rad/s", per_batch=True),
        "order_d": Gain(3, "integer", f"measured: states of each observer (value and order_d - 1 "
                        f"derivatives), 2..{MAX_ORDER}", low=2),
        "notch_zeta": Gain(notch_zeta, "nonnegative", "measured: damping of the notches at the two bending "
                           "frequencies on y_dot_m (0: none)", per_batch=True),
    }


#: the two notches' state attributes
NOTCH_STATES = (("n1_1", "n1_2"), ("n2_1", "n2_2"))


def rate_states(observers: tuple) -> tuple:
    """The STATE attributes of ``MeasuredRates`` with ``observers`` (keys of OBSERVED)."""
    return tuple(f"obs_{o}{j}" for o in observers for j in range(MAX_ORDER)) + NOTCH_STATES[0] + NOTCH_STATES[1]


def _seeded(xp, state: tuple, seed, *args) -> tuple:
    """``state``, or where it is NaN (a law not yet started) ``seed(*args)``: checked on the
    first entry, so a running law pays one isnan (all entries of a filter start together)."""
    if not xp.any(xp.isnan(state[0])):
        return state
    return tuple([xp.where(xp.isnan(a), b, a) for a, b in zip(state, seed(*args))])


class MeasuredRates:
    """Mixin of the altitude laws: their rates from the sensors (``derivatives: measured``).

    Per step: the measurement of x_k (PlantState.measurement) gives y_dot_m, V_dot_m and
    h_ddot_m; y_dot_m passes two notches (the bending modes, which the angular
    accelerometer senses), then each observed signal's observer (hfv_control.differentiator)
    corrects its prior with the sample; after the command, ``_advance_rates(u)`` predicts
    the priors of step k+1, the y observer driven by u = F_hat_h(x_k, delta_e_k), the
    model's third derivative of y at the command (an extended state observer: its top
    state is the model's error). Priors and notch states are float attributes
    (``rate_states``), NaN until first used or seeded by ``initialize`` (value measured,
    derivatives the model's), so a bumpless switch and stability.closed_loop_modes see
    them. ``OBSERVERS``: the signals a law observes.
    """

    OBSERVERS: tuple = ()

    def _configure_rates(self) -> None:
        g = self.gains
        self._measured = g["derivatives"] == "measured"
        order = g["order_d"]
        self._obs = Differentiator(order, g["omega_d"], self.dt)
        zeta = g["notch_zeta"]
        p = self.params
        notches = (Notch(p.omega1, zeta, self.dt), Notch(p.omega2, zeta, self.dt)) if zeta else ()
        self._obs_names = {o: tuple(f"obs_{o}{j}" for j in range(order)) for o in self.OBSERVERS}
        # per step, each filter's state attributes are read by one attrgetter (a tuple) and
        # written by one update of the instance dict: the hot path has no loop over names
        self._notches = tuple((nf, names, attrgetter(*names)) for nf, names in zip(notches, NOTCH_STATES))
        self._obs_slots = tuple((o, names, attrgetter(*names), o == "y") for o, names in self._obs_names.items())

    def _validate_rates(self) -> None:
        if self.gains["order_d"] > MAX_ORDER:
            raise ValueError(f"altitude law '{self.name}': order_d must be an integer in 2..{MAX_ORDER}, "
                             f"got {self.gains['order_d']}")

    def _reset_rates(self) -> None:
        for name in rate_states(self.OBSERVERS):
            setattr(self, name, math.nan)
        self._posts = None
        self._notch_states = None

    def _sensed(self, s: PlantState):
        m = s.measurement
        if m is None:
            raise ValueError(f"altitude law '{self.name}' (derivatives: measured) needs the sensors' readings, "
                             "and this state has none (PlantState.measurement is None): fly it through the "
                             "plant (simulate, run_batch, the graph) or set derivatives: model")
        return m

    def _model_at(self, m, Phi, de0, t):
        """The nominal model's derivatives and k at the measured state (``t``: for a subclass whose k
        moves with time, hb_robust)."""
        model = self.geo.model
        d = model.altitude_derivatives(m.V, m.h, m.gamma, m.alpha, m.Q, Phi, de0)
        return d, (model.synthetic_gain(m.V) if self.geo.synthetic else 0.0)

    def _rate_inputs(self, m, d, k) -> dict:
        """signal -> (its sample, the model's derivatives to seed its observer with); y notched."""
        xp = self.xp
        y1 = m.gamma_dot - k * m.Q_dot
        states = []
        for nf, _, get in self._notches:
            st, y1 = nf.update(_seeded(xp, get(self), nf.seed, y1), y1)
            states.append(st)
        self._notch_states = states
        out = {"y": (y1, (d.g2 - k * d.Q2, 0.0))}   # every law observes y
        if "V" in self.OBSERVERS:
            out["V"] = (m.V_dot, (d.V2, d.V3))
        if "h" in self.OBSERVERS:
            out["h"] = (m.V_dot * xp.sin(m.gamma) + m.V * xp.cos(m.gamma) * m.gamma_dot, (d.h3,))
        return out

    def _observe(self, inputs: dict) -> dict:
        """Posteriors of step k (kept for ``_advance_rates``); a NaN prior is seeded first."""
        xp, obs = self.xp, self._obs
        post = {}
        for o, _, get, _ in self._obs_slots:
            y, derivs = inputs[o]
            post[o] = obs.correct(_seeded(xp, get(self), obs.seed, y, derivs), y)
        self._posts = post
        return post

    def _set_notches(self) -> None:
        for st, (_, names, _) in zip(self._notch_states, self._notches):
            vars(self).update(zip(names, st))

    def _seed_rates(self, s: PlantState, Phi) -> None:
        """Bumpless start: this step's priors and notch states as the first step would seed them."""
        self._true_model(s.t, self.geo.model)
        m = self._sensed(s)
        d, k = self._model_at(m, Phi, s.delta_e_applied, s.t)
        inputs = self._rate_inputs(m, d, k)
        self._set_notches()
        for o, (y, derivs) in inputs.items():
            for n, v in zip(self._obs_names[o], self._obs.seed(y, derivs)):
                setattr(self, n, v)
        self._posts = self._notch_states = None

    def _advance_rates(self, u_y) -> None:
        """After the command: the priors of step k+1 (the y observer driven by ``u_y``), notches."""
        posts, predict = self._posts, self._obs.predict
        for o, names, _, driven in self._obs_slots:
            vars(self).update(zip(names, predict(posts[o], u_y if driven else None)))
        self._set_notches()
        self._posts = self._notch_states = None


@register_law
class HBAltitude(ModelChoice, MeasuredRates, CrossInput, ControlLaw):
    """Eqs. 35-52: E_h = (d/dt + mu)^3 int e_h and
    v_h = gd''' - K_h E_h - (3 mu xi2 + 3 mu^2 xi1 + mu^3 e_h) - 1/2 E_h phi psi'psi - E_h/(2 rho^2),
    delta_e = F_hat_h^-1(x, v_h)."""

    channel = "altitude"
    name = "hb"
    GAINS = {
        "kappa_h": Gain(12.0, "positive", "outer altitude loop time constant in gamma_d, s"),
        "mu_h": Gain(1.5, "positive", "root of (s + mu_h)^3 of the error function E_h, 1/s (paper: 7)"),
        "K_h": Gain(3.0, "positive", "gain on E_h, 1/s (paper: 50)"),
        "eta_h": Gain(25.0, "positive", "adaptation rate of phi_hat_h (eq. 49)"),
        "rho_h": Gain(SQRT2, "positive", "robust term v_h4 = -E_h/(2 rho_h^2) (eq. 52)"),
        "phi_hat0": Gain(0.0, "nonnegative", "initial phi_hat_h"),
        "gamma_d_max": Gain(5.0 * DEG, "positive", "clip of |gamma_d| (its arcsin argument), rad"),
        "synthetic_output": Gain(True, "bool", "regulate y = gamma - k(V) Q instead of gamma"),
        "elevator_lift": Gain(True, "bool", "keep C_L^de in the controller's nominal model"),
        "tau_cross": tau_cross_gain("Phi"),
        "model": model_gain(),
        **rate_gains(notch_zeta=0.5),   # 0.7 departs under eq. 60
        **fwnn_gains(),
    }
    GAIN_SETS = {
        # section 4's gains with the textbook reading (gamma output, C_L^de neglected, held
        # inputs, rates predicted by the model)
        "paper": {"kappa_h": 12.0, "mu_h": 7.0, "K_h": 50.0, "eta_h": 25.0, "rho_h": SQRT2,
                  "synthetic_output": False, "elevator_lift": False, "tau_cross": 0.0, "derivatives": "model"},
        # section 4's gains with this project's readings: flies on the rigid plant only, with
        # the model's rates (measured: +5.0 1/s on the rigid plant, docs/sensors.md)
        "paper_synthetic": {"kappa_h": 12.0, "mu_h": 7.0, "K_h": 50.0, "eta_h": 25.0, "rho_h": SQRT2},
    }
    OBSERVERS = ("y", "V", "h")
    STATE = ("integral", "phi_hat", "cross") + rate_states(OBSERVERS)

    def _validate(self):
        g = self.gains
        if g["synthetic_output"] and not g["elevator_lift"]:
            raise ValueError("altitude law 'hb': synthetic_output needs elevator_lift (the output "
                             "cancels the lift that the model would otherwise neglect)")
        self._validate_rates()

    def _configure(self):
        g = self.gains
        self.geo = AltitudeGeometry(self.params, g["elevator_lift"], g["synthetic_output"],
                                    g["kappa_h"], g["gamma_d_max"], self.xp)
        self.net = fwnn_of(self, H_RANGE)
        self._decay = math.exp(-2.0 * self.dt)
        mu = g["mu_h"]
        self._c1, self._c2, self._c3 = 3.0 * mu, 3.0 * mu * mu, mu ** 3
        self._k_rob = 1.0 / (2.0 * g["rho_h"] ** 2)
        self._configure_cross()
        self._configure_rates()

    def reset(self):
        self.integral = 0.0
        self.phi_hat = self.gains["phi_hat0"]
        self.cross = math.nan
        self._reset_rates()

    def initialize(self, state, ref, last_command):
        super().initialize(state, ref, last_command)
        if self._measured:
            self._seed_rates(state, self._cross_value(state.Phi_applied))

    def _terms(self, s, r):
        """(e, xi1, xi2, y''' at the held delta_e, b, gamma_d, psi'psi) under the law's reading."""
        self._true_model(s.t, self.geo.model)
        Phi = self._cross_value(s.Phi_applied)
        if not self._measured:
            d, k, y, y1, y2, y3, b, gd = self.geo.evaluate(s, r, Phi)
            x = sensed_state(s)
            return y - gd.value, y1 - gd.d1, y2 - gd.d2, y3, b, gd, self.net.psi_sq((x.gamma, x.theta, x.Q))
        m = self._sensed(s)
        d, k = self._model_at(m, Phi, s.delta_e_applied, s.t)
        inputs = self._rate_inputs(m, d, k)
        post = self._observe(inputs)
        model, xp = self.geo.model, self.xp
        _, _, y3, b = model.output_derivatives(d, k)
        h_jet = (m.h, m.V * xp.sin(m.gamma), inputs["h"][0], post["h"][1])
        V_jet = (m.V, m.V_dot, post["V"][1], post["V"][2] if self._obs.order > 2 else 0.0)
        gd = model.gamma_demand(h_jet, V_jet, (r.h, r.h_dot, r.h_ddot, r.h_dddot, r.h_ddddot),
                                self.geo.kappa, self.geo.arg_limit, xp)
        e = m.gamma - k * m.Q - gd.value
        return e, post["y"][0] - gd.d1, post["y"][1] - gd.d2, y3, b, gd, self.net.psi_sq((m.gamma, m.theta, m.Q))

    def _pseudo(self, e, xi1, xi2, gd, psq):
        c1, c2, c3 = self._c1, self._c2, self._c3
        E = xi2 + c1 * xi1 + c2 * e + c3 * self.integral
        v = (gd.d3 - self.gains["K_h"] * E - (c1 * xi2 + c2 * xi1 + c3 * e)
             - 0.5 * E * self.phi_hat * psq - self._k_rob * E)
        return E, v

    def _match(self, s, r, value):
        e, xi1, xi2, y3, b, gd, psq = self._terms(s, r)
        v_needed = y3 + b * (value - s.delta_e_applied)
        self.integral = 0.0
        _, v0 = self._pseudo(e, xi1, xi2, gd, psq)
        dv_dI = -(self.gains["K_h"] + 0.5 * self.phi_hat * psq + self._k_rob) * self._c3
        self.integral = (v_needed - v0) / dv_dI

    def _step(self, s, r):
        e, xi1, xi2, y3, b, gd, psq = self._terms(s, r)
        E, v = self._pseudo(e, xi1, xi2, gd, psq)
        de = s.delta_e_applied + (v - y3) / b
        diag = {"tracking_error": s.h - r.h, "flight_path_error": e,
                "flight_path_command": gd.value, "flight_path_command_clipped": gd.clipped,
                "error_function": E, "pseudo_control": v, "adaptive_estimate": self.phi_hat}
        self.integral = self.integral + e * self.dt
        self.phi_hat = _leak_step(self.phi_hat, 0.5 * self.gains["eta_h"] * E * E * psq, self._decay)
        if self._measured:
            self._advance_rates(v)     # v = F_hat_h(x_k, delta_e_k): the model's y''' at the command
        self._cross_advance(s.Phi_applied)
        return de, diag
