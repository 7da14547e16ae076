"""Jacobians (finite differences vs hand-derived), poles, transmission zeros, pole-zero map."""
import math

import numpy as np
import pytest
from scipy.signal import ss2tf

from hfv_plant.linearize import (jacobians_analytic, jacobians_fd, linearize, output_matrix,
                                 transmission_zeros)
from hfv_plant.params import load_params
from hfv_plant.trim import trim

# a realization scaling chosen here (ft/100, rad/100, ...) for the polynomial computations
SCALE = np.array([100.0, 100.0, 0.01, 0.01, 0.01, 1.0, 10.0, 1.0, 10.0])


@pytest.fixture(scope="module")
def tp():
    return trim(7846.4, 85000.0)


def _scaled(A, B, C):
    s = SCALE[: A.shape[0]]
    return A * s[None, :] / s[:, None], B / s[:, None], C * s[None, :]


def _roots(num):
    num = np.atleast_1d(np.squeeze(num))
    big = np.max(np.abs(num))
    first = np.argmax(np.abs(num) > 1e-9 * big)
    return np.roots(num[first:])


def _match(z_pencil, z_poly, tol=1e-5):
    assert len(z_pencil) == len(z_poly), (z_pencil, z_poly)
    left = list(z_poly)
    for z in z_pencil:
        i = int(np.argmin([abs(z - w) for w in left]))
        assert abs(z - left[i]) < tol * max(1.0, abs(z)), (z, left[i])
        left.pop(i)


@pytest.mark.parametrize("rigid", [False, True])
@pytest.mark.parametrize("where", ["trim", "off-trim"])
def test_fd_matches_analytic(tp, rigid, where):
    p = load_params().rigid() if rigid else load_params()
    if where == "trim":
        x, u = tp.x, tp.u
    else:
        x, u = (8000.0, 86000.0, 0.02, 0.05, 0.01, 1.2, 0.3, 0.8, -0.5), (0.4, 0.15)
    Aa, Ba = jacobians_analytic(x, u, p)
    Af, Bf = jacobians_fd(x, u, p)
    for Ma, Mf in ((Aa, Af), (Ba, Bf)):
        row = np.max(np.abs(Ma), axis=1, keepdims=True)
        assert np.all(np.abs(Ma - Mf) <= 1e-6 * row + 1e-12), np.max(np.abs(Ma - Mf) / (row + 1e-300))
    # the rows that must be exact: kinematics
    assert Aa[3, 4] == Aa[5, 6] == Aa[7, 8] == 1.0
    assert Aa[1, 2] == pytest.approx(x[0] * math.cos(x[2]), rel=1e-15)


def test_poles(tp):
    p = load_params()
    flex, rig = linearize(tp), linearize(tp, rigid=True)
    pf, pr = flex.poles(), rig.poles()
    assert len(pf) == 9 and len(pr) == 5
    for poles in (pf, pr):
        real_unstable = poles[(poles.real > 1e-6)]
        assert len(real_unstable) == 1 and abs(real_unstable[0].imag) == 0  # short-period divergence
        assert np.sum(np.abs(poles) < 1e-9) == 1  # V and h enter only through qbar at trim
        phugoid = poles[(np.abs(poles.imag) > 1e-3) & (np.abs(poles) < 1.0)]
        assert len(phugoid) == 2 and np.all(phugoid.real < 0)
    # flexible poles near omega_i / sqrt(k_i) (the inertial coupling of eqs. 6-7), lightly damped
    osc = pf[np.abs(pf.imag) > 5.0]
    for w, k in ((p.omega1, p.k1), (p.omega2, p.k2)):
        near = osc[np.abs(np.abs(osc) - w / math.sqrt(k)) < 0.02 * w]
        assert len(near) == 2 and np.all(near.real < 0), (w, osc)
    assert np.allclose(linearize(tp, method="fd").poles(), pf, rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("rigid", [True, False])
@pytest.mark.parametrize("out", ["gamma", "h"])
def test_siso_zeros_match_ss2tf_numerator(tp, rigid, out):
    lin = linearize(tp, rigid=rigid)
    C = lin.C([out])
    z = lin.zeros(["delta_e"], [out])
    A, B, Cs = _scaled(lin.A, lin.B[:, 1:2], C)
    num, den = ss2tf(A, B, Cs, np.zeros((1, 1)))
    _match(z, _roots(num))
    if out == "gamma":
        rhp = z[z.real > 1e-6]
        print(f"\ndelta_e -> gamma zeros ({'rigid' if rigid else 'flexible'}): {np.round(z, 5)}")
        assert len(rhp) == 1 and rhp[0].imag == 0 and 1.0 < rhp[0].real < 10.0  # "a few rad/s"


def test_rhp_zero_is_the_elevator_lift_short_period_closed_form(tp):
    """Short-period approximation of delta_e -> gamma (alpha, Q; V, h frozen): gamma_dot =
    Z_a alpha + Z_d de, Q_dot = M_a alpha + M_d de, alpha_dot = Q - gamma_dot gives the
    numerator Z_d s^2 + Z_a M_d - Z_d M_a, zeros s = +-sqrt(M_a - Z_a M_d / Z_d): real, one in
    the right half plane because the elevator lifts (Z_d > 0) while it pitches down (M_d < 0).
    Z, M written out here from the fits. Without C_L^de the pair disappears."""
    from dataclasses import replace
    p, C = tp.params, tp.params.coefficients
    a, Phi, V = tp.alpha, tp.Phi, tp.V
    qS = tp.qbar * p.S
    t = [C[f"beta{2 * i + 1}"] * Phi + C[f"beta{2 * i + 2}"] for i in range(4)]   # alpha^3 .. alpha^0
    T = ((t[0] * a + t[1]) * a + t[2]) * a + t[3]
    T_a = (3 * t[0] * a + 2 * t[1]) * a + t[2]
    Z_a = (qS * C["CL_alpha"] + T_a * math.sin(a) + T * math.cos(a)) / (p.m * V)
    Z_d = qS * C["CL_delta_e"] / (p.m * V)
    M_a = (p.z_T * T_a + qS * p.cbar * (2 * C["CM_alpha2"] * a + C["CM_alpha"])) / p.Iyy
    M_d = qS * p.cbar * C["c_e"] / p.Iyy
    z_sp = math.sqrt(M_a - Z_a * M_d / Z_d)
    for rigid, tol in ((True, 1e-3), (False, 5e-3)):   # the flexible coupling moves it by 0.4 %
        z = linearize(tp, rigid=rigid).zeros(["delta_e"], ["gamma"])
        real = z[z.imag == 0].real
        rhp, lhp = real[real > 1e-6], real[(real < -1.0) & (real > -10.0)]
        assert len(rhp) == len(lhp) == 1 and len(z[z.real > 1e-6]) == 1, z
        assert rhp[0] == pytest.approx(z_sp, rel=tol) and -lhp[0] == pytest.approx(z_sp, rel=tol)
    q = replace(p, coefficients=dict(C, CL_delta_e=0.0))
    for rigid in (True, False):
        z = linearize(trim(7846.4, 85000.0, q, rigid=rigid)).zeros(["delta_e"], ["gamma"])
        assert not np.any(z.real > 1e-6) and not np.any((np.abs(z) > 1.0) & (np.abs(z) < 10.0)), z


def test_mimo_zeros_rigid_match_determinant(tp):
    lin = linearize(tp, rigid=True)
    z = lin.zeros(["Phi", "delta_e"], ["V", "h"])
    A, B, C = _scaled(lin.A, lin.B, lin.C(["V", "h"]))
    n1, den = ss2tf(A, B, C, np.zeros((2, 2)), input=0)
    n2, _ = ss2tf(A, B, C, np.zeros((2, 2)), input=1)
    det = np.polysub(np.polymul(n1[0], n2[1]), np.polymul(n2[0], n1[1]))  # den^2 det G(s)
    q, r = np.polydiv(det, den)
    assert np.max(np.abs(r)) < 1e-8 * np.max(np.abs(det))
    _match(z, _roots(q))
    assert np.sum(z.real > 1e-6) == 1


def test_mimo_zeros_flexible_drop_rank(tp):
    lin = linearize(tp)
    for outs in (["V", "h"], ["V", "gamma"]):
        z = lin.zeros(["Phi", "delta_e"], outs)
        assert len(z) >= 6
        A, B, C = _scaled(lin.A, lin.B, lin.C(outs))
        n = A.shape[0]
        P = lambda s: np.block([[A - s * np.eye(n), B], [C, np.zeros((2, 2))]])  # noqa: E731
        for zi in z:
            sv = np.linalg.svd(P(zi), compute_uv=False)
            assert sv[-1] < 1e-8 * sv[0], (zi, sv[-1] / sv[0])
        # and away from the zeros the Rosenbrock matrix has full rank
        sv = np.linalg.svd(P(1.0 + 1.0j), compute_uv=False)
        assert sv[-1] > 1e-6 * sv[0]


def test_transmission_zeros_textbook():
    # G(s) = (s - 2) / ((s + 1)(s + 3)) in controllable canonical form: one zero at +2
    A = np.array([[0.0, 1.0], [-3.0, -4.0]])
    B = np.array([[0.0], [1.0]])
    C = np.array([[-2.0, 1.0]])
    np.testing.assert_allclose(transmission_zeros(A, B, C), [2.0])
    with pytest.raises(ValueError, match="square"):
        transmission_zeros(A, np.eye(2), C)
    assert output_matrix(["gamma", "h"]).tolist()[0][2] == 1.0


def test_pole_zero_png(tp, tmp_path):
    from hfv_tools.polezero import plot_pole_zero
    out = plot_pole_zero(tp, tmp_path / "pz.png")
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000
