"""Trim of eqs. 1-7: steady flight at (V, h, gamma) with Q = 0 and eta_dot = 0.

Unknowns alpha, delta_e, Phi, eta1, eta2 (theta = alpha + gamma) make V_dot, gamma_dot,
Q_dot, eta1_ddot and eta2_ddot vanish (h_dot = V sin gamma is the only non-zero derivative).

Why it is solved in this order: with Q = eta_dot = 0 and the modal accelerations zero,
eqs. 5-7 reduce to M = 0 and eta_i = N_i / omega_i^2, and none of T, D, L, M depends on
eta, so the rigid unknowns (alpha, delta_e, Phi) decouple from the flexible ones. The
initial guess comes from the model itself: lift = weight and pitch moment = 0 with the
thrust's lift and moment and the alpha^2 moment term dropped (a 2x2 linear system), then
Phi from thrust = drag (thrust is affine in Phi), and eta from N/omega^2. From there Newton
with the analytic Jacobian on the scaled 5x5 system, accepted only while its residual falls
at every iteration (the guess's basin), or else Powell's hybrid method (scipy, imported only
then), lands on the physical root (the spurious one near alpha = -2.6 deg, delta_e = 39 deg,
Phi = 3 is far from this guess), and a Newton polish takes the relative residual to round-off.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .actuators import ActuatorLimits
from .linearize import jacobians_analytic
from .model import STATE_NAMES, derivatives, dynamic_pressure, forces
from .params import ModelParams, load_params

#: equations solved (indices into the derivative vector); the unknowns are z = (alpha, delta_e, Phi, eta1, eta2)
_EQS = (0, 2, 4, 6, 8)
TOLERANCE = 1e-9


class TrimError(ValueError, RuntimeError):
    """No trim at the requested condition (no convergence, or outside the actuator limits).

    A ValueError, like every other bad-input error of the cores (a bad scenario, parameter or
    model data file), so that a caller that reports those in one line reports this one too;
    still a RuntimeError for callers written against its first definition."""


@dataclass(frozen=True)
class TrimResult:
    """A trim point; angles in rad (``*_deg`` properties for display)."""

    V: float
    h: float
    gamma: float
    alpha: float
    delta_e: float
    Phi: float
    eta1: float
    eta2: float
    #: relative residual of each derivative (h_dot's entry is 0: it is not required to vanish)
    residuals: tuple
    rigid: bool
    params: ModelParams

    @property
    def residual(self) -> float:
        """Largest relative residual over the 8 derivatives that must vanish."""
        return max(abs(r) for r in self.residuals)

    @property
    def theta(self) -> float:
        return self.alpha + self.gamma

    @property
    def x(self) -> tuple:
        """The 9-state trim vector (STATE_NAMES order)."""
        return (self.V, self.h, self.gamma, self.theta, 0.0, self.eta1, 0.0, self.eta2, 0.0)

    @property
    def u(self) -> tuple:
        return (self.Phi, self.delta_e)

    @property
    def alpha_deg(self) -> float:
        return math.degrees(self.alpha)

    @property
    def delta_e_deg(self) -> float:
        return math.degrees(self.delta_e)

    @property
    def qbar(self) -> float:
        return forces(self.x, self.u, self.params.coefficient_vector(), self.params).qbar


def relative_residuals(x, u, p: ModelParams, c=None) -> np.ndarray:
    """Each derivative divided by the size of the largest term that enters it.

    Scales: V_dot by (|T cos a| + |D|)/m + g|sin gamma|; gamma_dot by (|L| + |T sin a|)/(mV)
    + g cos gamma / V; Q_dot and the modal accelerations by the moment and modal terms;
    theta_dot and eta_i_dot (= Q, eta_i_dot) by 1 rad/s and 1 unit/s. h_dot is reported as 0.
    """
    c = p.coefficient_vector() if c is None else c
    d = derivatives(x, u, c, p)
    f = forces(x, u, c, p)
    a, V, g = f.alpha, x[0], p.g
    qSc = f.qbar * p.S * p.cbar
    CMa2, CMa, CM0, ce = c[8:12]
    M_scale = abs(p.z_T * f.T) + qSc * (abs(CMa2 * a * a) + abs(CMa * a) + abs(CM0) + abs(ce * u[1]))
    I = p.Iyy
    e1 = p.omega1 ** 2 * abs(x[5]) + 2 * p.zeta1 * p.omega1 * abs(x[6]) + abs(f.N1) + abs(p.psi1_tilde) * M_scale / I
    e2 = p.omega2 ** 2 * abs(x[7]) + 2 * p.zeta2 * p.omega2 * abs(x[8]) + abs(f.N2) + abs(p.psi2_tilde) * M_scale / I
    scales = (
        (abs(f.T * math.cos(a)) + abs(f.D)) / p.m + g * abs(math.sin(x[2])),
        math.inf,
        (abs(f.L) + abs(f.T * math.sin(a))) / (p.m * V) + g * math.cos(x[2]) / V,
        1.0,
        M_scale / I,
        1.0,
        max(e1, 1e-300),
        1.0,
        max(e2, 1e-300),
    )
    return np.array([di / si for di, si in zip(d, scales)])


def _initial_guess(qS, gamma, p: ModelParams, c) -> np.ndarray:
    (CLa, CLde, CL0, CDa2, CDa, CDde2, CDde, CD0, CMa2, CMa, CM0, ce,
     b1, b2, b3, b4, b5, b6, b7, b8, N1a2, N1a, N10, N2a2, N2a, N2de, N20) = c
    # lift = weight, CM = 0 (no thrust terms, no alpha^2 term): linear in (alpha, delta_e)
    Mat = np.array([[CLa, CLde], [CMa, ce]])
    rhs = np.array([p.m * p.g * math.cos(gamma) / qS - CL0, -CM0])
    if abs(np.linalg.det(Mat)) < 1e-12:
        raise TrimError("trim initial guess: lift and moment equations are singular in (alpha, delta_e)")
    a, de = np.linalg.solve(Mat, rhs)
    # thrust = drag + m g sin(gamma), affine in Phi
    D = qS * (CDa2 * a * a + CDa * a + CDde2 * de * de + CDde * de + CD0)
    T1 = ((b1 * a + b3) * a + b5) * a + b7
    T0 = ((b2 * a + b4) * a + b6) * a + b8
    if abs(T1) < 1e-12:
        raise TrimError("trim initial guess: thrust does not depend on Phi at this alpha")
    Phi = ((D + p.m * p.g * math.sin(gamma)) / math.cos(a) - T0) / T1
    eta1 = ((N1a2 * a + N1a) * a + N10) / p.omega1 ** 2
    eta2 = ((N2a2 * a + N2a) * a + N2de * de + N20) / p.omega2 ** 2
    return np.array([a, de, Phi, eta1, eta2])


def _newton(F, J, z0, iterations: int = 10):
    """Newton on the scaled system from the initial guess, accepted only when the residual falls
    at every iteration to 1e-13 within ``iterations`` with |alpha| <= 30 deg (the guess's own
    basin, not a far root); None otherwise (the caller falls back to Powell's hybrid method)."""
    z = np.array(z0, float)
    r = F(z)
    size = np.max(np.abs(r))
    for _ in range(iterations):
        if not size > 1e-13:
            break
        try:
            z = z + np.linalg.solve(J(z), -r)
        except np.linalg.LinAlgError:
            return None
        r = F(z)
        new = np.max(np.abs(r))
        if not new < size:
            return None
        size = new
    return z if size <= 1e-13 and abs(z[0]) <= math.radians(30.0) else None


def trim(V: float, h: float, params: ModelParams | None = None, gamma: float = 0.0,
         rigid: bool = False, limits: ActuatorLimits = ActuatorLimits()) -> TrimResult:
    """Trim at speed V [ft/s], altitude h [ft], flight-path angle gamma [rad].

    ``rigid=True`` trims ``params.rigid()`` (eta = 0). Raises TrimError when the solver does
    not reach a relative residual of 1e-9, or when the trim inputs leave ``limits``.
    """
    for name, value in (("V", V), ("h", h), ("gamma", gamma)):
        if not (isinstance(value, (int, float)) and math.isfinite(value)):
            raise TrimError(f"trim: {name} must be a finite number, got {value!r}")
    if V <= 0:
        raise TrimError(f"trim: V must be positive, got {V} ft/s")
    if abs(gamma) >= math.pi / 2:
        raise TrimError(f"trim: |gamma| must be below 90 deg, got {math.degrees(gamma):.3g} deg")
    p = params if params is not None else load_params()
    if rigid:
        p = p.rigid()
    c = p.coefficient_vector()

    def state(z):
        a, de, Phi, e1, e2 = z
        return (V, h, gamma, a + gamma, 0.0, e1, 0.0, e2, 0.0), (Phi, de)

    try:
        qbar = dynamic_pressure(V, h, p)
    except OverflowError:
        qbar = math.inf
    if not (math.isfinite(qbar) and qbar > 0.0):
        raise TrimError(f"trim: dynamic pressure {qbar:g} lbf/ft^2 at V = {V} ft/s, h = {h} ft: outside the "
                        f"model's exponential atmosphere (h0 = {p.h0:g} ft, hs = {p.hs:g} ft)")
    # characteristic sizes so that the five equations are O(1) near trim
    qS = qbar * p.S
    eq_scale = np.array([p.g, p.g / V, qS * p.cbar / p.Iyy,
                         max(p.omega1 ** 2, 1.0), max(p.omega2 ** 2, 1.0)])

    def F(z):
        x, u = state(z)
        d = derivatives(x, u, c, p)
        return np.array([d[i] for i in _EQS]) / eq_scale

    def J(z):
        x, u = state(z)
        A, B = jacobians_analytic(x, u, p, c)
        # d/d(alpha) = d/d(theta) at fixed gamma; d/d(eta_i) from columns 5, 7
        cols = np.column_stack([A[:, 3], B[:, 1], B[:, 0], A[:, 5], A[:, 7]])
        return cols[list(_EQS), :] / eq_scale[:, None]

    z0 = _initial_guess(qS, gamma, p, c)
    z, message = _newton(F, J, z0), "Newton from the initial guess converged"
    if z is None:   # Powell's hybrid method, as robust as it is slow to import (scipy: 0.3-0.5 s)
        from scipy.optimize import root
        sol = root(F, z0, jac=J, method="hybr", options={"xtol": 1e-14, "maxfev": 400})
        z, message = sol.x, sol.message
    if not np.all(np.isfinite(z)):
        raise TrimError(f"trim at V = {V} ft/s, h = {h} ft: solver produced non-finite values ({message})")
    for _ in range(5):  # Newton polish
        step = np.linalg.lstsq(J(z), -F(z), rcond=None)[0]
        z = z + step
        if np.max(np.abs(step) / np.maximum(np.abs(z), 1.0)) < 1e-15:
            break
    x, u = state(z)
    rel = relative_residuals(x, u, p, c)
    rel[1] = 0.0  # h_dot = V sin(gamma) is not a trim condition
    res = float(np.max(np.abs(rel)))
    where = f"trim at V = {V} ft/s, h = {h} ft, gamma = {math.degrees(gamma):.4g} deg"
    if not math.isfinite(res) or res > TOLERANCE:
        worst = STATE_NAMES[int(np.nanargmax(np.abs(rel)))]
        raise TrimError(f"{where} did not converge: relative residual {res:.3g} (worst: d{worst}/dt) "
                        f"> {TOLERANCE:g}; the solver reported: {' '.join(str(message).split())}")
    a, de, Phi, e1, e2 = (float(v) for v in z)
    if not limits.contains(Phi, de):
        raise TrimError(
            f"{where} needs Phi = {Phi:.4g}, delta_e = {math.degrees(de):.4g} deg, outside the actuator "
            f"limits Phi in [{limits.Phi_min:g}, {limits.Phi_max:g}], delta_e in "
            f"[{math.degrees(limits.delta_e_min):.4g}, {math.degrees(limits.delta_e_max):.4g}] deg")
    if abs(a) > math.radians(30.0):
        raise TrimError(f"{where} converged to an implausible alpha = {math.degrees(a):.4g} deg")
    return TrimResult(V=float(V), h=float(h), gamma=float(gamma), alpha=a, delta_e=de, Phi=Phi,
                      eta1=e1, eta2=e2, residuals=tuple(float(r) for r in rel),
                      rigid=rigid, params=p)


class ArrayTrim(NamedTuple):
    """``trim_arrays``'s result, one entry per column: unknowns z = (alpha, delta_e, Phi, eta1,
    eta2) as (5, B), the largest scaled residual (B,), whether it is below TOLERANCE (and
    |alpha| <= 30 deg), and the last Jacobian d residual / dz (B, 5, 5)."""

    z: np.ndarray
    residual: np.ndarray
    converged: np.ndarray
    jacobian: np.ndarray


def array_trim_state(z, V, h, gamma, Q=0.0) -> tuple:
    """(x, u) of the trim unknowns z (5, B) at (V, h, gamma) with pitch rate Q."""
    a, de, Phi, e1, e2 = z
    zero = np.zeros_like(a)
    return (V + zero, h + zero, gamma + zero, a + gamma, Q + zero, e1, zero, e2, zero), (Phi, de)


def trim_residual(z, V, h, gamma, c, p: ModelParams, V_dot=0.0, gamma_dot=0.0) -> np.ndarray:
    """The scaled residual (5, B) of ``trim_arrays``'s equations at the unknowns z (5, B)."""
    from .model import ARRAY

    x, u = array_trim_state(z, V, h, gamma, gamma_dot)
    d = ARRAY.derivatives(x, u, c, p)
    qS = ARRAY.dynamic_pressure(x[0], x[1], p) * p.S
    one = np.ones_like(x[0])
    scale = (p.g * one, p.g / x[0], qS * p.cbar / p.Iyy, max(p.omega1 ** 2, 1.0) * one,
             max(p.omega2 ** 2, 1.0) * one)
    target = (V_dot, gamma_dot, 0.0, 0.0, 0.0)
    return np.stack([(d[i] - tg) / sc for i, tg, sc in zip(_EQS, target, scale)])


#: forward-difference steps of trim_arrays' Jacobian, per unknown (rad, rad, 1, 1, 1)
_TRIM_FD_STEPS = (1e-7, 1e-7, 1e-6, 1e-6, 1e-6)


def trim_arrays(V, h, gamma, c, p: ModelParams, z0, V_dot=0.0, gamma_dot=0.0, iterations: int = 20) -> ArrayTrim:
    """Trims of eqs. 1-7 for B conditions at once, each with its own coefficients ``c`` (27
    rows of (B,) arrays or floats): Newton from ``z0`` (5, B) with a forward-difference
    Jacobian on the array equations (model.ARRAY), no limits checked (the caller judges them).

    Why beside ``trim``: the authority screen and the oracle bound trim hundreds of
    conditions along a reference, each near a known solution (the nominal trim, the last
    instant's), where a few vectorised Newton steps cost what one scipy ``root`` does.
    ``V_dot``, ``gamma_dot``: the trim of an accelerating flight (V_dot, gamma_dot as given,
    Q = gamma_dot so that alpha holds, Q_dot and the modal accelerations zero): the oracle's
    feed-forward along a reference; 0 (the default) is the steady trim of ``trim``.
    """
    V = np.asarray(V, float)
    z = np.array(z0, float) * np.ones_like(V)

    def F(z):
        return trim_residual(z, V, h, gamma, c, p, V_dot, gamma_dot)

    J = np.tile(np.eye(5), (V.size, 1, 1))
    with np.errstate(all="ignore"):
        r = F(z)
        for it in range(iterations + 1):
            J = np.empty((V.size, 5, 5))
            for j, step in enumerate(_TRIM_FD_STEPS):
                dz = np.zeros_like(z)
                dz[j] = step
                J[:, :, j] = ((F(z + dz) - r) / step).T
            # a column stops where it has converged, so that its result does not depend on the others
            done = np.max(np.abs(r), axis=0) < 1e-13
            if it == iterations or done.all():
                break
            bad = ~(np.isfinite(J).all(axis=(1, 2)) & np.isfinite(r).all(axis=0))
            J[bad] = np.eye(5)
            step = np.linalg.solve(J, np.where(bad, 0.0, -r).T[..., None])[..., 0].T
            z = np.where(bad, np.nan, np.where(done, z, z + step))
            r = F(z)
        res = np.max(np.abs(r), axis=0)
    ok = np.isfinite(res) & (res < TOLERANCE) & (np.abs(z[0]) <= math.radians(30.0))
    return ArrayTrim(z, res, ok, J)
