"""The baseline: traditional back-stepping control (TBC) on the same nominal model.

The paper cites "traditional back-stepping control [26]" without details; this is the
standard design, with no adaptation, tuned at a bandwidth comparable to HB's by the same
procedure (gains and the tuning evidence are in docs/controllers.md):

Velocity: dynamic inversion of V_dot = f_hat_V(x, Phi) with a PI outer law,
    v = V_ref_dot - k_P V~ - k_I int V~,   Phi = f_hat_V^-1(x, v)   (poles of s^2 + k_P s + k_I).

Altitude: the same outer loop as HB, gamma_d = arcsin((h_ref_dot - h~/kappa_h)/V), then the
strict-feedback chain y -> theta -> Q -> delta_e of the nominal rigid model, where y is the
same regulated output as HB's (``synthetic_output``: y = gamma - k(V) Q, whose derivative
has no delta_e, so the chain is exactly strict-feedback) or, with the "textbook" gain set,
gamma itself with the elevator's lift neglected (the usual assumption; the plant keeps it):
    z1 = y - gamma_d;  alpha_d solves y_dot(alpha_d) = gamma_d' - k1 z1 - k_i int z1
    (one Newton step from the measured alpha, exact to second order);  theta_d = gamma + alpha_d
    z2 = theta - theta_c;  Q_d = theta_c' - k2 z2 - (d y_dot/d alpha) z1
    z3 = Q - Q_c;          Q_dot_d = Q_c' - k3 z3 - z2,  delta_e from Q_dot affine in delta_e.
theta_c, Q_c are first-order command filters of theta_d, Q_d (dynamic surface control),
whose outputs give the virtual controls' derivatives without differentiating them; they
are updated by the exact ZOH solution per step. The integral of z1 is ours: without it the
eq. 60 uncertainty leaves a steady flight-path error, and a baseline without integral
action would be a weak one. As in HB, the other channel's input enters each model through
a 0.5 s low-pass (``tau_cross``; see hb.py). Diagnostics: error_function is z3 (rad/s),
pseudo_control the commanded Q_dot (rad/s^2).

``derivatives`` (hb.MeasuredRates, as HB): ``measured`` (default) takes stage 1's y_dot
from the same notches and observer as HB (driven by F_hat_h at TBC's command), gamma_d's
V_dot from the specific force, and every state from the sensors' readings; ``model``
predicts y_dot and V_dot with the nominal model (under eq. 60: 6.1 ft uncertain-phase RMS
against 0.75 ft measured). The raw notched y_dot_m without the observer destabilises the
sampled loop on the flexible plant (+31 1/s at 99 rad/s): docs/sensors.md.
"""
from __future__ import annotations

import math

from ..nominal import NominalModel
from .base import ControlLaw, Gain, register_law, sensed_state
from .hb import (DEG, AltitudeGeometry, CrossInput, MeasuredRates, ModelChoice, model_gain, rate_gains, rate_states,
                 tau_cross_gain)


@register_law
class TBCVelocity(ModelChoice, CrossInput, ControlLaw):
    """Dynamic inversion of eq. 1 with PI: poles of s^2 + k_P s + k_I."""

    channel = "velocity"
    name = "tbc"
    GAINS = {
        "k_P": Gain(1.44, "positive", "proportional gain, 1/s"),
        "k_I": Gain(0.81, "positive", "integral gain, 1/s^2"),
        "tau_cross": tau_cross_gain("delta_e, in the drag"),
        "model": model_gain(),
    }
    STATE = ("integral", "cross")

    def _configure(self):
        self.model = NominalModel(self.params, elevator_lift=True, xp=self.xp)
        self._configure_cross()

    def reset(self):
        self.integral = 0.0
        self.cross = math.nan

    def _affine(self, s):
        self._true_model(s.t, self.model)
        x = sensed_state(s)
        return self.model.velocity_affine(x.V, x.h, x.gamma, x.alpha, self._cross_value(s.delta_e_applied))

    def _pseudo(self, Vt, r):
        return r.V_dot - self.gains["k_P"] * Vt - self.gains["k_I"] * self.integral

    def _match(self, s, r, value):
        a, b = self._affine(s)
        Vt = sensed_state(s).V - r.V
        self.integral = 0.0
        self.integral = (self._pseudo(Vt, r) - (a + b * value)) / self.gains["k_I"]

    def _step(self, s, r):
        a, b = self._affine(s)
        Vt = sensed_state(s).V - r.V
        v = self._pseudo(Vt, r)
        diag = {"tracking_error": Vt, "integral_error": self.integral, "pseudo_control": v,
                "adaptive_estimate": 0.0}
        self.integral = self.integral + Vt * self.dt
        self._cross_advance(s.delta_e_applied)
        return (v - a) / b, diag


@register_law
class TBCAltitude(ModelChoice, MeasuredRates, CrossInput, ControlLaw):
    """Command-filtered back-stepping gamma -> theta -> Q -> delta_e."""

    channel = "altitude"
    name = "tbc"
    GAINS = {
        "kappa_h": Gain(12.0, "positive", "outer altitude loop time constant in gamma_d, s (as HB)"),
        "gamma_d_max": Gain(5.0 * DEG, "positive", "clip of |gamma_d| (its arcsin argument), rad"),
        "k1": Gain(1.0, "positive", "flight-path error gain, 1/s"),
        "k_i": Gain(2.0, "nonnegative", "integral gain on the flight-path error, 1/s^2"),
        "k2": Gain(1.0, "positive", "pitch error gain, 1/s"),
        "k3": Gain(2.0, "positive", "pitch-rate error gain, 1/s"),
        "omega_theta": Gain(5.0, "positive", "bandwidth of the theta_d command filter, rad/s"),
        "omega_Q": Gain(20.0, "positive", "bandwidth of the Q_d command filter, rad/s"),
        "synthetic_output": Gain(True, "bool", "regulate y = gamma - k(V) Q (as HB) instead of gamma"),
        "elevator_lift": Gain(False, "bool",
                              "gamma output only: keep C_L^de (at the held delta_e) in the model of gamma_dot"),
        "tau_cross": tau_cross_gain("Phi"),
        "model": model_gain(),
        **rate_gains(notch_zeta=0.7),   # 0.5: mode 2 at -0.046 1/s, 0.3: unstable
    }
    #: the textbook strict-feedback reading: gamma output, elevator lift neglected
    GAIN_SETS = {"textbook": {"synthetic_output": False, "elevator_lift": False}}
    OBSERVERS = ("y",)
    STATE = ("integral", "theta_c", "Q_c", "cross") + rate_states(OBSERVERS)

    def _validate(self):
        g = self.gains
        self._validate_rates()
        if math.isclose(g["k3"], g["omega_Q"]):
            raise ValueError(f"altitude law 'tbc': k3 must differ from omega_Q (bumpless matching), "
                             f"both are {g['k3']}")

    def _configure(self):
        g = self.gains
        synthetic = g["synthetic_output"]
        self.geo = AltitudeGeometry(self.params, g["elevator_lift"] or synthetic, synthetic,
                                    g["kappa_h"], g["gamma_d_max"], self.xp)
        self.model = self.geo.model
        self._configure_cross()
        self._a_theta = 1.0 - self.xp.exp(-g["omega_theta"] * self.dt)
        self._a_Q = 1.0 - self.xp.exp(-g["omega_Q"] * self.dt)
        self._configure_rates()

    def reset(self):
        self.integral = 0.0
        self.theta_c = math.nan
        self.Q_c = math.nan
        self.cross = math.nan
        self._reset_rates()

    def initialize(self, state, ref, last_command):
        super().initialize(state, ref, last_command)
        if self._measured:
            self._seed_rates(state, self._cross_value(state.Phi_applied))

    def _front(self, s, r):
        """Everything up to Q_d (stages 1-2) and the states used (x: the sensors' readings under
        ``derivatives: measured``, else the PlantState); initialises the filters on first use."""
        g = self.gains
        self._true_model(s.t, self.model)
        Phi = self._cross_value(s.Phi_applied)
        m = self.model
        if self._measured:   # y_dot and V_dot measured; the model's derivatives drive the observer
            x = self._sensed(s)
            d, k = self._model_at(x, Phi, s.delta_e_applied, s.t)
            Ga, q, qa, qde = d.G_alpha, d.Q1, d.q_alpha, d.q_de
            Y = self._observe(self._rate_inputs(x, d, k))["y"][0]
            self._f_hat = m.output_derivatives(d, k)[2:]
            V1 = x.V_dot
        else:                # predicted by the model
            x = sensed_state(s)
            G, Ga, q, qa, qde = m.strict_feedback_terms(x.V, x.h, x.gamma, x.alpha, Phi, s.delta_e_applied)
            k = m.synthetic_gain(x.V) if self.geo.synthetic else 0.0
            Y = G - k * q
            a, b = m.velocity_affine(x.V, x.h, x.gamma, x.alpha, s.delta_e_applied)
            V1 = a + b * Phi
        Ya = Ga - k * qa   # y_dot's alpha-slope; no delta_e in y_dot when k cancels
        h1 = x.V * self.xp.sin(x.gamma)
        # only gamma_d and its first derivative are used: higher entries of the jets are 0
        gd = m.gamma_demand((x.h, h1, 0.0, 0.0), (x.V, V1, 0.0, 0.0),
                            (r.h, r.h_dot, r.h_ddot, r.h_dddot, r.h_ddddot), g["kappa_h"], self.geo.arg_limit,
                            self.xp)
        z1 = x.gamma - k * x.Q - gd.value
        alpha_d = x.alpha + (gd.d1 - g["k1"] * z1 - g["k_i"] * self.integral - Y) / Ya
        theta_d = x.gamma + alpha_d
        self.theta_c = self.xp.where(self.xp.isnan(self.theta_c), theta_d, self.theta_c)
        theta_c_dot = g["omega_theta"] * (theta_d - self.theta_c)
        z2 = x.theta - self.theta_c
        Q_d = theta_c_dot - g["k2"] * z2 - Ya * z1
        return x, gd, z1, theta_d, z2, Q_d, q, qde

    def _back(self, s, x, z2, Q_d, q, qde):
        Q_c_dot = self.gains["omega_Q"] * (Q_d - self.Q_c)
        z3 = x.Q - self.Q_c
        Qdot_d = Q_c_dot - self.gains["k3"] * z3 - z2
        return z3, Qdot_d, s.delta_e_applied + (Qdot_d - q) / qde

    def _match(self, s, r, value):
        self.theta_c = (self._sensed(s) if self._measured else sensed_state(s)).theta   # z2 = 0: no jump
        x, gd, z1, theta_d, z2, Q_d, q, qde = self._front(s, r)
        # delta_e is affine in Q_c: pick the Q_c that reproduces the last command
        self.Q_c = 0.0
        _, _, de0 = self._back(s, x, z2, Q_d, q, qde)
        slope = (self.gains["k3"] - self.gains["omega_Q"]) / qde
        self.Q_c = (value - de0) / slope

    def _step(self, s, r):
        x, gd, z1, theta_d, z2, Q_d, q, qde = self._front(s, r)
        self.Q_c = self.xp.where(self.xp.isnan(self.Q_c), Q_d, self.Q_c)
        z3, Qdot_d, de = self._back(s, x, z2, Q_d, q, qde)
        diag = {"tracking_error": s.h - r.h, "flight_path_error": z1, "flight_path_command": gd.value,
                "flight_path_command_clipped": gd.clipped, "error_function": z3,
                "pseudo_control": Qdot_d, "adaptive_estimate": 0.0}
        self.integral = self.integral + z1 * self.dt
        self.theta_c = self.theta_c + self._a_theta * (theta_d - self.theta_c)
        self.Q_c = self.Q_c + self._a_Q * (Q_d - self.Q_c)
        if self._measured:   # the y observer driven by F_hat_h at the command
            y3, b = self._f_hat
            self._advance_rates(y3 + b * (de - s.delta_e_applied))
        self._cross_advance(s.Phi_applied)
        return de, diag
