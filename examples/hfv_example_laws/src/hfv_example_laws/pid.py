"""A classical PID pair with conditional-integration anti-windup, law name ``pid``.

Velocity (throttle Phi):  Phi = Phi_I + k_p (V_ref - V) + k_ff V_ref_dot, with
Phi_I' = k_i (V_ref - V); k_ff ~ 1/(dV_dot/dPhi) at the trim (24.5 ft/s^2 per unit Phi).

Altitude (elevator delta_e), a cascade h -> gamma -> theta -> Q:
    gamma_c = clip((h_ref_dot + k_h (h_ref - h)) / V, +-gamma_max)
    theta_c = theta_I + k_gamma (gamma_c - gamma),   theta_I' = k_gamma_i (gamma_c - gamma)
    delta_e = delta_e0 + k_theta (theta - theta_c) + k_q Q
(a positive delta_e pitches the nose down). The outer integral absorbs the trim's change
with speed, dynamic pressure and eq. 60; delta_e0 is the elevator the law took over with.

Anti-windup by conditional integration: an integrator stops while its channel's command is
at an actuator limit and its error would push it further (the limits: ``self.limits``).
Each law takes over bumplessly (``_match``): at its first step from the inputs the vehicle
was flying with, at a swap from the last command. Written against ``self.xp``, so the batched
engine (hfv_sim.batch) flies it too. Sensors: ``sensed_state`` (as the built-in laws).
"""
from __future__ import annotations

import math

from hfv_control.laws import ControlLaw, Gain, register_law
from hfv_control.laws.base import sensed_state


def _windup(xp, value, lo, hi, error_sign_up):
    """1.0 where the integrator may run: not at a limit that its error would push further
    (``error_sign_up``: the error's push raises the command)."""
    stuck = ((value >= hi) & error_sign_up) | ((value <= lo) & xp.not_(error_sign_up))
    return xp.where(stuck, 0.0, 1.0)


@register_law
class PIDVelocity(ControlLaw):
    """PI on V with feed-forward of V_ref_dot and conditional-integration anti-windup."""

    channel = "velocity"
    name = "pid"
    GAINS = {
        "k_p": Gain(0.06, "positive", "proportional gain, Phi per ft/s"),
        "k_i": Gain(0.04, "nonnegative", "integral gain, Phi per ft"),
        "k_ff": Gain(0.04, "nonnegative", "feed-forward of V_ref_dot, Phi per ft/s^2"),
    }
    STATE = ("integral",)

    def reset(self):
        self.integral = math.nan   # taken over at the first step (_step)

    def _rest(self, s, r):
        g = self.gains
        return g["k_p"] * (r.V - sensed_state(s).V) + g["k_ff"] * r.V_dot

    def _match(self, s, r, value):
        self.integral = value - self._rest(s, r)

    def _step(self, s, r):
        # the first step takes over from the inputs flown with; a ``where``, not a Python branch,
        # so the compiled engine records it per run (docs/tutorials/own-law.md)
        self.integral = self.xp.where(self.xp.isnan(self.integral), s.Phi_applied - self._rest(s, r), self.integral)
        e = r.V - sensed_state(s).V
        value = self.integral + self._rest(s, r)
        lim = self.limits
        run = _windup(self.xp, value, lim.Phi_min, lim.Phi_max, e > 0.0)
        diag = {"tracking_error": -e, "integral_error": self.integral, "pseudo_control": value,
                "adaptive_estimate": 0.0}
        self.integral = self.integral + run * self.gains["k_i"] * e * self.dt
        return value, diag


@register_law
class PIDAltitude(ControlLaw):
    """Cascade PID h -> gamma -> theta -> Q with conditional-integration anti-windup."""

    channel = "altitude"
    name = "pid"
    GAINS = {
        "k_h": Gain(0.3, "positive", "altitude error to flight-path command, 1/s"),
        "gamma_max": Gain(0.0872664626, "positive", "clip of |gamma_c|, rad (5 deg)"),
        "k_gamma": Gain(6.0, "nonnegative", "flight-path error to pitch command, rad/rad"),
        "k_gamma_i": Gain(5.0, "nonnegative", "integral of the flight-path error into the pitch command, 1/s"),
        "k_theta": Gain(10.0, "positive", "pitch error to elevator, rad/rad"),
        "k_q": Gain(2.0, "nonnegative", "pitch-rate damping, rad per rad/s"),
    }
    STATE = ("theta_i", "delta_e0")

    def reset(self):
        self.theta_i = self.delta_e0 = math.nan   # taken over at the first step (_step)

    def _gamma_error(self, s, r):
        x = sensed_state(s)
        g = self.gains
        raw = (r.h_dot + g["k_h"] * (r.h - x.h)) / x.V
        gamma_c = self.xp.clip(raw, -g["gamma_max"], g["gamma_max"])
        return gamma_c, gamma_c - x.gamma, (raw > g["gamma_max"]) | (raw < -g["gamma_max"])

    def _matched(self, s, r, value):
        x = sensed_state(s)
        _, eg, _ = self._gamma_error(s, r)
        return x.theta - self.gains["k_gamma"] * eg, value - self.gains["k_q"] * x.Q   # theta_c = theta

    def _match(self, s, r, value):
        self.theta_i, self.delta_e0 = self._matched(s, r, value)

    def _step(self, s, r):
        # the first step takes over from the inputs flown with (a ``where``: see PIDVelocity)
        first, (theta_i, delta_e0) = self.xp.isnan(self.theta_i), self._matched(s, r, s.delta_e_applied)
        self.theta_i = self.xp.where(first, theta_i, self.theta_i)
        self.delta_e0 = self.xp.where(first, delta_e0, self.delta_e0)
        g = self.gains
        x = sensed_state(s)
        gamma_c, eg, clipped = self._gamma_error(s, r)
        theta_c = self.theta_i + g["k_gamma"] * eg
        value = self.delta_e0 + g["k_theta"] * (x.theta - theta_c) + g["k_q"] * x.Q
        lim = self.limits
        # a positive flight-path error raises theta_c, which lowers delta_e
        run = _windup(self.xp, value, lim.delta_e_min, lim.delta_e_max, eg < 0.0)
        diag = {"tracking_error": x.h - r.h, "flight_path_error": -eg, "flight_path_command": gamma_c,
                "flight_path_command_clipped": clipped, "error_function": x.theta - theta_c,
                "pseudo_control": theta_c, "adaptive_estimate": 0.0}
        self.theta_i = self.theta_i + run * g["k_gamma_i"] * eg * self.dt
        return value, diag
