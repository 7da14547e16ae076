"""Jacobian linearization of eqs. 1-7, poles and transmission zeros.

Two independent Jacobians: ``jacobians_fd`` (central finite differences of
``model.derivatives``) and ``jacobians_analytic`` (the partial derivatives of the force fits
written out by hand and chained through eqs. 1-7); the tests hold them against each other.

Transmission zeros are the finite generalized eigenvalues of the Rosenbrock pencil
([[A, B], [C, D]], [[I, 0], [0, 0]]) of a square system, computed on a state-scaled
realization (V and h in hundreds of ft, angles in rad) because the raw A spans ten orders of
magnitude. The 5-state rigid model is ``params.rigid()`` restricted to (V, h, gamma, theta,
Q), which is exact: with psi = 0 and N = 0 the modes neither drive nor feel the rigid body.

The zeros are the invariant zeros of the (non-minimal) realization. At trim V and h enter
every equation only through qbar, so A has an exact eigenvalue at 0; with gamma as output
that direction is unobservable and a zero at s = 0 appears with it (it cancels in the
transfer function). The delta_e -> gamma pair near +-3.6 rad/s comes from the elevator's
direct lift (CL_delta_e): with CL_delta_e = 0 it disappears (relative degree 3).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

import numpy as np

from .model import N_STATES, STATE_NAMES, derivatives, forces
from .params import ModelParams

if TYPE_CHECKING:  # pragma: no cover
    from .trim import TrimResult

RIGID_STATES = STATE_NAMES[:5]
#: characteristic size of each state, used to scale the realization before eigen-solves
_STATE_SCALE = np.array([100.0, 100.0, 0.01, 0.01, 0.01, 1.0, 10.0, 1.0, 10.0])
#: finite-difference steps, absolute, per state and per input
_FD_STEP_X = np.array([1e-3, 1e-2, 1e-7, 1e-7, 1e-7, 1e-6, 1e-6, 1e-6, 1e-6])
_FD_STEP_U = np.array([1e-6, 1e-7])


def jacobians_fd(x: Sequence[float], u: Sequence[float], p: ModelParams, c=None) -> tuple[np.ndarray, np.ndarray]:
    """A = df/dx (9x9), B = df/du (9x2) by central differences (truncation error ~ step^2)."""
    c = p.coefficient_vector() if c is None else c
    x = np.asarray(x, float)
    u = np.asarray(u, float)
    A = np.empty((N_STATES, N_STATES))
    B = np.empty((N_STATES, 2))
    for j in range(N_STATES):
        e = np.zeros(N_STATES)
        e[j] = _FD_STEP_X[j]
        A[:, j] = (np.array(derivatives(x + e, u, c, p)) - np.array(derivatives(x - e, u, c, p))) / (2 * e[j])
    for j in range(2):
        e = np.zeros(2)
        e[j] = _FD_STEP_U[j]
        B[:, j] = (np.array(derivatives(x, u + e, c, p)) - np.array(derivatives(x, u - e, c, p))) / (2 * e[j])
    return A, B


def jacobians_fd_arrays(x, u, c, p: ModelParams) -> tuple[np.ndarray, np.ndarray]:
    """``jacobians_fd`` for B points at once (x: 9 rows of (B,) arrays, u: 2, c: 27 rows of
    (B,) arrays or floats), on the array equations: A (B, 9, 9), B (B, 9, 2)."""
    from .model import ARRAY

    x = [np.asarray(v, float) for v in x]
    u = [np.asarray(v, float) for v in u]
    n = np.broadcast(*x, *u).shape[0] if np.ndim(x[0]) else 1
    A = np.empty((n, N_STATES, N_STATES))
    B = np.empty((n, N_STATES, 2))
    for M, vec, steps, other, first in ((A, x, _FD_STEP_X, u, True), (B, u, _FD_STEP_U, x, False)):
        for j, e in enumerate(steps):
            hi = [v + e if i == j else v for i, v in enumerate(vec)]
            lo = [v - e if i == j else v for i, v in enumerate(vec)]
            fp = ARRAY.derivatives(hi, other, c, p) if first else ARRAY.derivatives(other, hi, c, p)
            fm = ARRAY.derivatives(lo, other, c, p) if first else ARRAY.derivatives(other, lo, c, p)
            M[:, :, j] = (np.stack(np.broadcast_arrays(*fp)) - np.stack(np.broadcast_arrays(*fm))).T / (2 * e)
    return A, B


def jacobians_analytic(x: Sequence[float], u: Sequence[float], p: ModelParams, c=None) -> tuple[np.ndarray, np.ndarray]:
    """A, B from hand-derived partials of T, D, L, M, N1, N2 (no differencing)."""
    c = p.coefficient_vector() if c is None else c
    (CLa, CLde, CL0, CDa2, CDa, CDde2, CDde, CD0, CMa2, CMa, CM0, ce,
     b1, b2, b3, b4, b5, b6, b7, b8, N1a2, N1a, N10, N2a2, N2a, N2de, N20) = c
    V, gamma = x[0], x[2]
    Phi, de = u
    f = forces(x, u, c, p)
    a, q, T, D, L = f.alpha, f.qbar, f.T, f.D, f.L
    m, g, S, cb, I = p.m, p.g, p.S, p.cbar, p.Iyy
    q_V, q_h = 2.0 * q / V, -q / p.hs
    # partials of the fits: (d/dq, d/dalpha, d/dPhi, d/ddelta_e)
    T1 = ((b1 * a + b3) * a + b5) * a + b7
    T_a = Phi * ((3 * b1 * a + 2 * b3) * a + b5) + (3 * b2 * a + 2 * b4) * a + b6
    CD = (CDa2 * a + CDa) * a + (CDde2 * de + CDde) * de + CD0
    D_q, D_a, D_de = S * CD, q * S * (2 * CDa2 * a + CDa), q * S * (2 * CDde2 * de + CDde)
    CL = CLa * a + CLde * de + CL0
    L_q, L_a, L_de = S * CL, q * S * CLa, q * S * CLde
    CM = (CMa2 * a + CMa) * a + CM0 + ce * de
    M_q, M_a, M_Phi, M_de = S * cb * CM, p.z_T * T_a + q * S * cb * (2 * CMa2 * a + CMa), p.z_T * T1, q * S * cb * ce
    N1_a = 2 * N1a2 * a + N1a
    N2_a, N2_de = 2 * N2a2 * a + N2a, N2de
    sa, ca, sg, cg = math.sin(a), math.cos(a), math.sin(gamma), math.cos(gamma)

    # each row: partials w.r.t. (V, h, alpha, gamma_direct, Phi, delta_e)
    Vd = np.array([-D_q * q_V / m, -D_q * q_h / m, (T_a * ca - T * sa - D_a) / m, -g * cg,
                   T1 * ca / m, -D_de / m])
    gd = np.array([L_q * q_V / (m * V) - (L + T * sa) / (m * V * V) + g * cg / (V * V),
                   L_q * q_h / (m * V), (L_a + T_a * sa + T * ca) / (m * V), g * sg / V,
                   T1 * sa / (m * V), L_de / (m * V)])
    Mr = np.array([M_q * q_V, M_q * q_h, M_a, 0.0, M_Phi, M_de])
    N1r = np.array([0.0, 0.0, N1_a, 0.0, 0.0, 0.0])
    N2r = np.array([0.0, 0.0, N2_a, 0.0, 0.0, N2_de])

    def to_xu(row6):
        """Map (V, h, alpha, gamma_direct, Phi, de) partials to (x, u), alpha = theta - gamma."""
        rx = np.zeros(N_STATES)
        rx[0], rx[1] = row6[0], row6[1]
        rx[2] = row6[3] - row6[2]
        rx[3] = row6[2]
        return rx, row6[4:6]

    A = np.zeros((N_STATES, N_STATES))
    B = np.zeros((N_STATES, 2))
    A[0], B[0] = to_xu(Vd)
    A[1, 0], A[1, 2] = math.sin(gamma), V * cg
    A[2], B[2] = to_xu(gd)
    A[3, 4] = A[5, 6] = A[7, 8] = 1.0
    # modal block: r_i = -2 z w eta_i_dot - w^2 eta_i + N_i - psi_i M / I, linear map to accelerations
    ps1, ps2 = p.psi1_tilde, p.psi2_tilde
    Mx, Mu = to_xu(Mr)
    r1x, r1u = to_xu(N1r)
    r2x, r2u = to_xu(N2r)
    r1x, r1u = r1x - ps1 * Mx / I, r1u - ps1 * Mu / I
    r2x, r2u = r2x - ps2 * Mx / I, r2u - ps2 * Mu / I
    r1x[5] -= p.omega1 ** 2
    r1x[6] -= 2 * p.zeta1 * p.omega1
    r2x[7] -= p.omega2 ** 2
    r2x[8] -= 2 * p.zeta2 * p.omega2
    k1, k2, c12, det = p.modal_coupling
    A[6], B[6] = (k2 * r1x - c12 * r2x) / det, (k2 * r1u - c12 * r2u) / det
    A[8], B[8] = (k1 * r2x - c12 * r1x) / det, (k1 * r2u - c12 * r1u) / det
    A[4] = (Mx + ps1 * A[6] + ps2 * A[8]) / I
    B[4] = (Mu + ps1 * B[6] + ps2 * B[8]) / I
    return A, B


def output_matrix(outputs: Sequence[str], states: Sequence[str] = STATE_NAMES) -> np.ndarray:
    """C selecting the named states of a model whose state vector is ``states``."""
    C = np.zeros((len(outputs), len(states)))
    for i, name in enumerate(outputs):
        C[i, states.index(name)] = 1.0
    return C


def transmission_zeros(A, B, C, D=None, scale: Sequence[float] | None = None) -> np.ndarray:
    """Finite transmission zeros of a square system (as many outputs as inputs).

    ``scale``: per-state characteristic sizes; the realization x = diag(scale) z is used,
    which leaves the zeros unchanged and conditions the pencil.
    """
    A, B, C = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C))
    n, m = B.shape
    if C.shape[0] != m:
        raise ValueError(f"transmission_zeros needs a square system, got {C.shape[0]} outputs, {m} inputs")
    D = np.zeros((m, m)) if D is None else np.atleast_2d(np.asarray(D, float))
    s = np.ones(n) if scale is None else np.asarray(scale, float)
    A, B, C = A * s[None, :] / s[:, None], B / s[:, None], C * s[None, :]
    P = np.block([[A, B], [C, D]])
    E = np.block([[np.eye(n), np.zeros((n, m))], [np.zeros((m, n + m))]])
    import scipy.linalg  # here, not at the top: trim imports this module, and a node's start-up should not pay for it

    w = scipy.linalg.eigvals(P, E, homogeneous_eigvals=True)
    alpha, beta = w
    finite = np.abs(beta) > 1e-9 * np.maximum(np.abs(alpha), 1.0)
    z = alpha[finite] / beta[finite]
    return _sorted(z[np.abs(z) < 1e8])


def _sorted(z) -> np.ndarray:
    z = np.asarray(z, complex)
    z = np.where(np.abs(z) < 1e-10, 0j, z)  # structural zeros come out at ~1e-17
    z = np.where(np.abs(z.imag) < 1e-9 * np.maximum(np.abs(z), 1e-300), z.real + 0j, z)
    return z[np.lexsort((z.imag, z.real))]


@dataclass(frozen=True)
class Linearization:
    """Linear model about a trim point; states and inputs in SI-of-the-model units (ft, rad, s)."""

    A: np.ndarray
    B: np.ndarray
    states: tuple
    rigid: bool
    trim: "TrimResult"

    @property
    def n(self) -> int:
        return len(self.states)

    def C(self, outputs: Sequence[str]) -> np.ndarray:
        return output_matrix(outputs, self.states)

    def poles(self) -> np.ndarray:
        s = _STATE_SCALE[: self.n]
        return _sorted(np.linalg.eigvals(self.A * s[None, :] / s[:, None]))

    def zeros(self, inputs: Sequence[str], outputs: Sequence[str]) -> np.ndarray:
        """Transmission zeros from the named inputs ('Phi', 'delta_e') to the named states."""
        cols = [("Phi", "delta_e").index(i) for i in inputs]
        return transmission_zeros(self.A, self.B[:, cols], self.C(outputs), scale=_STATE_SCALE[: self.n])


def linearize(trim_point: "TrimResult", rigid: bool | None = None, method: str = "analytic") -> Linearization:
    """A, B at a trim point. ``rigid`` (default: as trimmed) gives the 5-state rigid model.

    ``method``: 'analytic' or 'fd'. A rigid linearization of a flexible trim uses
    ``params.rigid()`` at the same (V, h, alpha, delta_e, Phi), which is still a trim of it.
    """
    rigid = trim_point.rigid if rigid is None else rigid
    p = trim_point.params.rigid() if rigid and not trim_point.rigid else trim_point.params
    jac = {"analytic": jacobians_analytic, "fd": jacobians_fd}[method]
    A, B = jac(trim_point.x, trim_point.u, p)
    if rigid:
        return Linearization(A[:5, :5].copy(), B[:5].copy(), RIGID_STATES, True, trim_point)
    return Linearization(A, B, STATE_NAMES, False, trim_point)
