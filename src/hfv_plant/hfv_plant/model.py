"""Equations of motion of the flexible hypersonic vehicle: eqs. 1-7 of the seed paper.

States (in this order, see STATE_NAMES): V, h, gamma, theta, Q, eta1, eta1_dot, eta2,
eta2_dot; inputs: Phi (fuel equivalence ratio) and delta_e (rad). The forces are the curve
fits printed under eq. 7; the modal accelerations of eqs. 6-7 are coupled to each other and
solved exactly as a 2x2 linear system at every evaluation, then substituted in eq. 5.

Written once against a math namespace (backend.py) and built twice: with ``math`` on
floats (the module's functions, evaluated ~10^5 times per run, where scalar Python is
several times faster than numpy) and with numpy on arrays of shape (B,), one entry per
run (``ARRAY``, the batched engine): every argument may then be a (B,) array, the
coefficients one array each (per-run uncertainty), ``ModelParams`` shared by the batch.
"""
from __future__ import annotations

from types import SimpleNamespace
from typing import NamedTuple, Sequence

from .backend import NUMPY, SCALAR
from .params import UNCERTAIN_COEFFICIENTS, ModelParams

STATE_NAMES = ("V", "h", "gamma", "theta", "Q", "eta1", "eta1_dot", "eta2", "eta2_dot")
INPUT_NAMES = ("Phi", "delta_e")
N_STATES = len(STATE_NAMES)


class Forces(NamedTuple):
    """Forces and moments at one state (per unit span): lbf/ft, lbf*ft/ft, generalized."""

    T: float
    D: float
    L: float
    M: float
    N1: float
    N2: float
    qbar: float
    alpha: float


def _equations(xp) -> SimpleNamespace:
    """Eqs. 1-7 written against the namespace ``xp`` (backend.SCALAR or backend.NUMPY)."""
    exp, sin, cos = xp.exp, xp.sin, xp.cos

    def dynamic_pressure(V: float, h: float, p: ModelParams) -> float:
        """qbar = rho V^2 / 2 with the exponential atmosphere rho = rho0 exp(-(h - h0)/hs)."""
        return 0.5 * p.rho0 * exp(-(h - p.h0) / p.hs) * V * V


    def forces(x: Sequence[float], u: Sequence[float], c: Sequence[float], p: ModelParams) -> Forces:
        """T, D, L, M, N1, N2 of the fits under eq. 7, with coefficients ``c`` (UNCERTAIN_COEFFICIENTS order)."""
        V, h, gamma, theta = x[0], x[1], x[2], x[3]
        Phi, de = u[0], u[1]
        (CLa, CLde, CL0, CDa2, CDa, CDde2, CDde, CD0, CMa2, CMa, CM0, ce,
         b1, b2, b3, b4, b5, b6, b7, b8, N1a2, N1a, N10, N2a2, N2a, N2de, N20) = c
        a = theta - gamma
        qbar = 0.5 * p.rho0 * exp(-(h - p.h0) / p.hs) * V * V
        qS = qbar * p.S
        T = (((b1 * Phi + b2) * a + (b3 * Phi + b4)) * a + (b5 * Phi + b6)) * a + (b7 * Phi + b8)
        D = qS * ((CDa2 * a + CDa) * a + (CDde2 * de + CDde) * de + CD0)
        L = qS * (CLa * a + CLde * de + CL0)
        M = p.z_T * T + qS * p.cbar * ((CMa2 * a + CMa) * a + CM0 + ce * de)
        N1 = (N1a2 * a + N1a) * a + N10
        N2 = (N2a2 * a + N2a) * a + N2de * de + N20
        return Forces(T, D, L, M, N1, N2, qbar, a)


    def modal_accelerations(x: Sequence[float], f: Forces, p: ModelParams) -> tuple[float, float, float]:
        """Solve eqs. 5-7 for (Q_dot, eta1_ddot, eta2_ddot).

        Eqs. 6-7 read  k1*e1dd + (psi1 psi2 / Iyy) e2dd = r1  and
        (psi1 psi2 / Iyy) e1dd + k2*e2dd = r2  with r_i = -2 zeta_i w_i e_i_dot - w_i^2 e_i + N_i
        - psi_i M / Iyy; k1, k2, c12 = psi1 psi2 / Iyy and the determinant (> 0) are
        ``ModelParams.modal_coupling``.
        """
        I = p.Iyy
        ps1, ps2 = p.psi1_tilde, p.psi2_tilde
        r1 = -2.0 * p.zeta1 * p.omega1 * x[6] - p.omega1 ** 2 * x[5] + f.N1 - ps1 * f.M / I
        r2 = -2.0 * p.zeta2 * p.omega2 * x[8] - p.omega2 ** 2 * x[7] + f.N2 - ps2 * f.M / I
        k1, k2, c12, det = p.modal_coupling
        e1dd = (k2 * r1 - c12 * r2) / det
        e2dd = (k1 * r2 - c12 * r1) / det
        Qdot = (f.M + ps1 * e1dd + ps2 * e2dd) / I
        return Qdot, e1dd, e2dd


    def derivatives(x: Sequence[float], u: Sequence[float], c: Sequence[float], p: ModelParams) -> tuple:
        """dx/dt of eqs. 1-7 at state ``x``, input ``u`` = (Phi, delta_e), coefficients ``c``."""
        V, gamma = x[0], x[2]
        f = forces(x, u, c, p)
        m = p.m
        sg, cg = sin(gamma), cos(gamma)
        sa, ca = sin(f.alpha), cos(f.alpha)
        Vdot = (f.T * ca - f.D) / m - p.g * sg
        hdot = V * sg
        gdot = (f.L + f.T * sa) / (m * V) - p.g * cg / V
        Qdot, e1dd, e2dd = modal_accelerations(x, f, p)
        return (Vdot, hdot, gdot, x[4], Qdot, x[6], e1dd, x[8], e2dd)

    def rk4_period(x, u, coeffs, t0: float, dt: float, substeps: int, p: ModelParams, f=derivatives) -> tuple:
        """x(t0 + dt) by ``substeps`` RK4 steps under the held input ``u``; ``coeffs(t)``
        gives the coefficient vector at a stage time (the plant's and the batch's loop);
        ``f``: eqs. 1-7 (hfv_sim.kernel passes the call of its compiled derivatives)."""
        h = dt / substeps
        h2, h6 = 0.5 * h, h / 6.0
        for i in range(substeps):
            t = t0 + i * h
            c1, c2, c3 = coeffs(t), coeffs(t + h2), coeffs(t + h)
            k1 = f(x, u, c1, p)
            k2 = f([a + h2 * b for a, b in zip(x, k1)], u, c2, p)
            k3 = f([a + h2 * b for a, b in zip(x, k2)], u, c2, p)
            k4 = f([a + h * b for a, b in zip(x, k3)], u, c3, p)
            x = tuple([a + h6 * (b1 + 2.0 * (b2 + b3) + b4) for a, b1, b2, b3, b4 in zip(x, k1, k2, k3, k4)])
        return x

    return SimpleNamespace(dynamic_pressure=dynamic_pressure, forces=forces,
                           modal_accelerations=modal_accelerations, derivatives=derivatives, rk4_period=rk4_period)


#: the equations on floats (these are the module's functions) and on (B,) arrays
SCALAR_EQUATIONS = _equations(SCALAR)
ARRAY = _equations(NUMPY)
dynamic_pressure = SCALAR_EQUATIONS.dynamic_pressure
forces = SCALAR_EQUATIONS.forces
modal_accelerations = SCALAR_EQUATIONS.modal_accelerations
derivatives = SCALAR_EQUATIONS.derivatives
rk4_period = SCALAR_EQUATIONS.rk4_period


def perturbed_coefficients(p: ModelParams, factor: float, affected: frozenset = frozenset(UNCERTAIN_COEFFICIENTS)) -> tuple:
    """Coefficients of eq. 60: C = C0 * factor for each name in ``affected``, C0 otherwise."""
    return tuple(
        p.coefficients[name] * factor if name in affected else p.coefficients[name]
        for name in UNCERTAIN_COEFFICIENTS
    )
