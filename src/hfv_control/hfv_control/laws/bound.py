"""The oracle bound: a full-state LQR that knows the plant's true, time-varying model.

Not a controller one could fly (it reads the true state, the flexible modes included, and
the plant's coefficients at each instant, ``base.Truth``): it says what is achievable on a
draw, so that a law's departure can be told from a draw that nothing flies. A draw is
*flyable* when this law keeps it bounded to the end (hfv_campaign.engine's ``flyable``).

Design (ours, documented in docs/campaigns.md):

* Feed-forward: the trim of the accelerating flight along the reference (``trim_arrays`` at
  V_ref, h_ref, gamma_ref = arcsin(h_ref_dot / V_ref) with V_dot = V_ref_dot, gamma_dot =
  gamma_ref_dot) with the true coefficients at t, tracked every step by one chord-Newton
  step (the Jacobian of the last design) and solved afresh at every design.
* Feedback: u = u_trim - K [x - x_trim; int(V - V_ref); int(h - h_ref)] on all 9 states
  (V, h, gamma, theta, Q and both bending modes) plus the two integrals; K the
  continuous-time LQR gain (``lqr_gains``) of the true model's linearisation at the trim
  (``jacobians_fd_arrays``), re-designed every ``redesign`` s, Bryson weights (the largest
  acceptable deviation of each state and input: the gains below).
* Conditional integration: an integral does not advance over a step whose command is
  beyond a limit, when the advance would push that command further beyond it.
* Pitch first: the pitch acceleration that a limited delta_e cannot give is asked of Phi
  (the thrust's moment, B's Q_dot row), whatever that costs the velocity: the vehicle is
  unstable in pitch, and with delta_e at its limit the LQR alone loses it.
* Where no trim converges (the draw beyond authority there), the last design is kept.

The two channels are one design: ``bound`` is registered for both. The velocity law
computes the whole u and leaves it in ``_LAST`` with the state it answers; the altitude law of
the same runs (the same Truths) given that very state takes it from there instead of
computing it again (simulate and run_batch step velocity, then altitude, on one PlantState);
an altitude bound without a velocity bound beside it computes u itself.
"""
from __future__ import annotations

import math

import numpy as np

from hfv_plant.linearize import jacobians_fd_arrays
from hfv_plant.actuators import ActuatorLimits
from hfv_plant.trim import array_trim_state, trim, trim_arrays, trim_residual

from .base import DIAGNOSTICS, ControlLaw, Gain, PlantState, ReferenceSample, register_law

DEG = math.pi / 180.0
#: the LQR's states: the plant's 9 and the two integrals
N_AUG = 11


def lqr_gains(A: np.ndarray, B: np.ndarray, x_scale, u_scale) -> np.ndarray:
    """K (n_batch, m, n) of the continuous LQR for each (A, B) of a stack, with the Bryson
    weights Q = diag(1/x_scale^2), R = diag(1/u_scale^2): from the stable invariant subspace
    of the Hamiltonian of the scaled system (x = diag(x_scale) x~, u = diag(u_scale) u~, where
    Q and R are identities), P~ = X2 X1^-1; numpy's eig on the whole stack at once. A stack
    entry whose Hamiltonian has no n stable eigenvalues (not stabilisable) gets NaN."""
    xs, us = np.asarray(x_scale, float), np.asarray(u_scale, float)
    n, m = A.shape[-1], B.shape[-1]
    As = A * xs[None, :] / xs[:, None]
    Bs = B * us[None, :] / xs[:, None]
    H = np.zeros((A.shape[0], 2 * n, 2 * n))
    H[:, :n, :n] = As
    H[:, :n, n:] = -Bs @ np.swapaxes(Bs, 1, 2)
    H[:, n:, :n] = -np.eye(n)
    H[:, n:, n:] = -np.swapaxes(As, 1, 2)
    ok = np.isfinite(H).all(axis=(1, 2))
    H[~ok] = np.eye(2 * n)
    w, v = np.linalg.eig(H)
    order = np.argsort(w.real, axis=1)[:, :n]
    stable = np.take_along_axis(w.real, order, axis=1) < 0
    ok &= stable.all(axis=1)
    X = np.take_along_axis(v, order[:, None, :], axis=2)
    X1, X2 = X[:, :n, :], X[:, n:, :]
    bad = ~ok | (np.abs(np.linalg.det(X1)) < 1e-300)
    X1[bad] = np.eye(n)
    P = np.real(np.swapaxes(np.linalg.solve(np.swapaxes(X1, 1, 2), np.swapaxes(X2, 1, 2)), 1, 2))
    P = 0.5 * (P + np.swapaxes(P, 1, 2))
    Ks = np.swapaxes(Bs, 1, 2) @ P                    # R~ = I
    K = Ks * (us[:, None] / xs[None, :])[None]        # u = us u~, x~ = x / xs
    K[bad] = np.nan
    return K


def _gains() -> dict:
    """Bryson maxima (one value per batch: they build every run's design)."""
    g = lambda v, doc: Gain(v, "positive", doc, per_batch=True)  # noqa: E731
    return {
        "V_max": g(2.0, "acceptable V error, ft/s"),
        "h_max": g(10.0, "acceptable h error, ft"),
        "gamma_max": g(0.25 * DEG, "acceptable flight-path angle error, rad"),
        "theta_max": g(0.5 * DEG, "acceptable pitch error, rad"),
        "Q_max": g(1.0 * DEG, "acceptable pitch-rate error, rad/s"),
        "eta_max": g(1.0, "acceptable bending deviation (each mode)"),
        "eta_dot_max": g(10.0, "acceptable bending rate (each mode), 1/s"),
        "int_V_max": g(10.0, "acceptable integral of the V error, ft"),
        "int_h_max": g(100.0, "acceptable integral of the h error, ft s"),
        "Phi_max": g(0.1, "acceptable Phi deviation from the trim"),
        "delta_e_max": g(2.0 * DEG, "acceptable delta_e deviation from the trim, rad"),
        "redesign": g(0.25, "seconds between LQR designs (trim re-solved, linearised, Riccati)"),
    }


#: the last u computed: (the PlantState it answers, the runs' truth key, u); holding the state
#: keeps its id from being reused while the entry lives
_LAST: list = [None]


class OracleLQR:
    """The whole design, shared by both channels' laws (module docstring)."""

    TRUTH = True
    GAINS = _gains()
    #: per-run arrays have the runs on their first axis (trim_z (B, 5), K (B, 2, 11), J (B, 5, 5))
    STATE = ("int_V", "int_h", "trim_z", "K", "J", "B_Q", "next_design")
    INDEX: int

    def _configure(self):
        g = self.gains
        self._x_scale = np.array([g["V_max"], g["h_max"], g["gamma_max"], g["theta_max"], g["Q_max"],
                                  g["eta_max"], g["eta_dot_max"], g["eta_max"], g["eta_dot_max"],
                                  g["int_V_max"], g["int_h_max"]], float)
        self._u_scale = np.array([g["Phi_max"], g["delta_e_max"]], float)
        lim = self.limits
        self._lo = np.array([lim.Phi_min, lim.delta_e_min])[:, None]
        self._hi = np.array([lim.Phi_max, lim.delta_e_max])[:, None]

    def reset(self):
        self.int_V = self.int_h = 0.0
        self.trim_z = self.K = self.J = self.B_Q = math.nan
        self.next_design = -math.inf
        self._follower = False

    @staticmethod
    def _targets(r: ReferenceSample):
        """(V, h, gamma, V_dot, gamma_dot) of the reference at r (gamma_ref = asin(h_dot/V))."""
        V, Vd = np.asarray(r.V, float), np.asarray(r.V_dot, float)
        s = r.h_dot / V
        gamma = np.arcsin(s)
        sd = (r.h_ddot * V - r.h_dot * Vd) / (V * V)
        return V, np.asarray(r.h, float), gamma, Vd, sd / np.cos(gamma)

    def _design(self, t: float, tg, c, width: int) -> None:
        """Trim at the reference and the LQR gains at it, for every run (NaN: keep the last)."""
        p = self.truth.params
        V, h, gamma, Vd, gd = tg
        first = not np.ndim(self.K)
        z0 = self._start(tg, width) if first else self.trim_z.T
        tr = trim_arrays(V, h, gamma, c, p, z0, Vd, gd, iterations=20 if first else 4)
        ok = tr.converged
        x, u = array_trim_state(tr.z, V, h, gamma, gd)
        A, B = jacobians_fd_arrays(x, u, c, p)
        Aa = np.zeros((width, N_AUG, N_AUG))
        Aa[:, :9, :9] = A
        Aa[:, 9, 0] = Aa[:, 10, 1] = 1.0
        Ba = np.zeros((width, N_AUG, 2))
        Ba[:, :9] = B
        K = lqr_gains(Aa, Ba, self._x_scale, self._u_scale)
        ok &= np.isfinite(K).all(axis=(1, 2))
        if first:
            if not ok.all():
                raise ValueError(f"bound: no trim at the reference at t = {t:g} s for the first design")
            self.trim_z, self.K, self.J, self.B_Q = tr.z.T, K, tr.jacobian, B[:, 4, :]
            return
        self.B_Q = np.where(ok[:, None], B[:, 4, :], self.B_Q)
        self.trim_z = np.where(ok[:, None], tr.z.T, self.trim_z)
        self.K = np.where(ok[:, None, None], K, self.K)
        self.J = np.where(ok[:, None, None], tr.jacobian, self.J)

    def _start(self, tg, width: int) -> np.ndarray:
        """The first design's initial guess: the plant's steady trim at the first run's reference."""
        tr = trim(float(tg[0].flat[0]), float(tg[1].flat[0]), self.truth.params, gamma=float(tg[2].flat[0]),
                  limits=ActuatorLimits.unlimited())
        return np.array([tr.alpha, tr.delta_e, tr.Phi, tr.eta1, tr.eta2])[:, None] * np.ones(width)

    def _command(self, s: PlantState, r: ReferenceSample):
        """u (2, B) of every run at (x_k, r_k); advances the integrals (conditionally)."""
        x = np.array(np.broadcast_arrays(*(np.atleast_1d(np.asarray(v, float)) for v in s[2:11])))
        width = x.shape[1]
        tg = tuple(np.broadcast_to(v, (width,)) for v in self._targets(r))
        c = self.truth.coefficients(s.t)
        if s.t >= self.next_design - 1e-9:
            self._design(s.t, tg, c, width)
            self.next_design = s.t + self.gains["redesign"]
        else:   # one chord-Newton step of the trim with the last design's Jacobian
            res = trim_residual(self.trim_z.T, tg[0], tg[1], tg[2], c, self.truth.params, tg[3], tg[4])
            step = np.linalg.solve(self.J, -res.T[..., None])[..., 0]
            self.trim_z = np.where(np.isfinite(step).all(axis=1)[:, None], self.trim_z + step, self.trim_z)
        xt, ut = array_trim_state(self.trim_z.T, tg[0], tg[1], tg[2], tg[4])
        e = np.vstack([x - np.array(xt), np.broadcast_to(self.int_V, (width,)), np.broadcast_to(self.int_h, (width,))])
        # K e run by run, summed along K's contiguous last axis: no batch-size-dependent contraction
        # order (einsum's), so a run's numbers do not depend on which runs share its batch
        u = np.array(ut) - (self.K * e.T[:, None, :]).sum(axis=2).T
        # conditional integration: an integral holds where its advance pushes a limited command further out
        eV, eh = x[0] - tg[0], x[1] - tg[1]
        over = np.where(u > self._hi, 1.0, np.where(u < self._lo, -1.0, 0.0))
        dt = self.dt
        for name, err, col in (("int_V", eV, 9), ("int_h", eh, 10)):
            push = -self.K[:, :, col].T * err * dt * over      # (2, B): > 0 where it deepens a saturation
            self.__dict__[name] = getattr(self, name) + np.where((push > 0).any(axis=0), 0.0, err * dt)
        # pitch first: the pitch acceleration a limited delta_e cannot give is asked of Phi (thrust moment)
        short = u[1] - np.clip(u[1], self._lo[1], self._hi[1])
        return np.array([u[0] + short * self.B_Q[:, 1] / self.B_Q[:, 0], u[1]])

    def _out(self, u):
        v = u[self.INDEX]
        return v if self.xp.name == "numpy" else float(v[0])

    def _shared_command(self, s, r):
        """u of (x_k, r_k): the velocity law's, where it has just computed it for these runs."""
        key = tuple(id(t.uncertainty) for t in self.truth.truths)
        last = _LAST[0]
        if self.INDEX == 1 and last is not None and last[0] is s and last[1] == key:
            self._follower = True
            return last[2]
        if self._follower:
            raise RuntimeError("altitude law 'bound': the velocity bound it followed stopped answering its states")
        u = self._command(s, r)
        _LAST[0] = (s, key, u)
        return u

    def _step(self, s, r):
        u = self._shared_command(s, r)
        v = self._out(u)
        err = (s.V - r.V) if self.channel == "velocity" else (s.h - r.h)
        diag = dict.fromkeys(DIAGNOSTICS[self.channel], 0.0)
        diag["tracking_error"] = err
        return v, diag

    def _match(self, s, r, value):
        """Bumpless start: the channel's own integral set so that the next command is ``value``
        (called after ``reset``: the integrals are 0 in this command)."""
        u = self._command(s, r)
        self.next_design = -math.inf
        k = self.K[:, self.INDEX, 9 + self.INDEX]
        setattr(self, ("int_V", "int_h")[self.INDEX], (u[self.INDEX] - value) / k)
        setattr(self, ("int_h", "int_V")[self.INDEX], 0.0)


@register_law
class BoundVelocity(OracleLQR, ControlLaw):
    """The oracle bound's Phi (module docstring)."""

    channel = "velocity"
    name = "bound"
    INDEX = 0


@register_law
class BoundAltitude(OracleLQR, ControlLaw):
    """The oracle bound's delta_e (module docstring)."""

    channel = "altitude"
    name = "bound"
    INDEX = 1
