"""FWNN of eqs. 10-11: structure, boundedness, normalisation, the psi'psi fast path, and the
conventional (all-parameter) network's Jacobians."""
import math

import numpy as np
import pytest

from hfv_control.fwnn import LAYOUTS, FWNN, ConventionalFWNN, centre_layout, lattice_centres, overlap_dilation
from hfv_control.laws.hb import H_RANGE, V_RANGE

RNG = np.random.default_rng(7)


def explicit_psi(net: FWNN, l):
    """Eq. 11 written out literally (no log-sum-exp shift), on the scaled, clipped input."""
    z = [min(1.0, max(-1.0, (v - 0.5 * (lo + hi)) / (0.5 * (hi - lo)))) for v, (lo, hi) in zip(l, net.ranges)]
    phi, g = [], []
    for j in range(net.N):
        pj, gj = 1.0, 1.0
        for i in range(net.n):
            u = net.dilations[j, i] ** 2 * (z[i] - net.centres[j, i]) ** 2
            pj *= math.exp(-u)
            gj *= 1.0 - u
        phi.append(pj)
        g.append(gj)
    s = sum(phi)
    return np.array([gj * pj / s for gj, pj in zip(g, phi)]), np.array(phi) / s


def samples(ranges, n=300, margin=0.5):
    """Points over the box and beyond it by ``margin`` of each range."""
    lo = np.array([r[0] for r in ranges])
    hi = np.array([r[1] for r in ranges])
    w = hi - lo
    return lo - margin * w + RNG.random((n, len(ranges))) * (1 + 2 * margin) * w


@pytest.mark.parametrize("ranges", [V_RANGE, H_RANGE])
def test_lattice_covers_each_input_evenly(ranges):
    net = FWNN(ranges)
    grid = np.linspace(-1, 1, net.N)
    for i in range(net.n):
        assert np.allclose(np.sort(net.centres[:, i]), grid)
    assert len({tuple(c) for c in net.centres}) == net.N


def test_dilation_gives_half_strength_between_neighbours():
    net = FWNN(V_RANGE)
    spacing = 2.0 / (net.N - 1)
    assert math.exp(-net.dilation ** 2 * (spacing / 2) ** 2) == pytest.approx(0.5, rel=1e-12)
    # 3 inputs: the median over rules of the distance to the nearest other centre, by brute force
    c3 = lattice_centres(10, 3)
    nearest = [min(math.dist(a, b) for j, b in enumerate(c3) if j != i) for i, a in enumerate(c3)]
    d = float(np.median(nearest))
    b = overlap_dilation(c3)
    assert math.exp(-b ** 2 * (d / 2) ** 2) == pytest.approx(0.5, rel=1e-12)
    assert FWNN(H_RANGE).dilation == b and b == pytest.approx(2.26, abs=5e-3)   # docs/controllers.md


@pytest.mark.parametrize("ranges", [V_RANGE, H_RANGE])
def test_psi_matches_eq11_and_is_normalised(ranges):
    net = FWNN(ranges)
    for l in samples(ranges, 200, margin=0.0):
        psi = net.psi(l)
        ref, nphi = explicit_psi(net, l)
        assert np.allclose(psi, ref, rtol=1e-12, atol=1e-15)
        assert nphi.sum() == pytest.approx(1.0, rel=1e-12)   # the normalised firing strengths of eq. 11


@pytest.mark.parametrize("ranges", [V_RANGE, H_RANGE])
def test_psi_bounded_everywhere(ranges):
    """|psi_j| <= exp(u_min): |1-u| e^-u <= 1 for u >= 0, and the normalisation divides by at
    least exp(-u_min). With the input clipped to the box, u_min is bounded, hence psi is too;
    outside the box psi equals its value at the clipped point."""
    net = FWNN(ranges)
    for l in samples(ranges, 300, margin=3.0):
        psi = net.psi(l)
        assert np.all(np.isfinite(psi))
        z = np.array(net.scale(l))
        u_min = np.min((net.dilations ** 2 * (z - net.centres) ** 2).sum(axis=1))
        assert np.max(np.abs(psi)) <= math.exp(u_min) * (1 + 1e-12)
        clipped = [min(hi, max(lo, v)) for v, (lo, hi) in zip(l, ranges)]
        assert np.array_equal(psi, net.psi(clipped))


@pytest.mark.parametrize("ranges", [V_RANGE, H_RANGE])
def test_psi_sq_fast_path_equals_explicit(ranges):
    net = FWNN(ranges)
    for l in samples(ranges, 300, margin=0.3):
        psi, _ = explicit_psi(net, l)
        assert net.psi_sq(l) == pytest.approx(float(psi @ psi), rel=1e-11, abs=1e-300)


def test_bad_construction():
    with pytest.raises(ValueError, match="hi > lo"):
        FWNN([(1.0, 1.0)])
    with pytest.raises(ValueError, match="N >= 2"):
        FWNN(V_RANGE, N=1)
    with pytest.raises(ValueError, match="dilation"):
        FWNN(V_RANGE, dilation=-1.0)
    with pytest.raises(ValueError, match="integer"):
        FWNN(V_RANGE, N=2.5)
    with pytest.raises(ValueError, match="at least one input"):
        FWNN([])
    with pytest.raises(ValueError, match=r"\(lo, hi\) pairs"):
        FWNN([(1.0, 2.0, 3.0)])


def test_conventional_jacobians_match_finite_differences():
    net = FWNN(H_RANGE)
    conv = ConventionalFWNN(net)
    conv.c = conv.c + 0.05 * RNG.standard_normal(conv.c.shape)
    conv.b = conv.b * (1 + 0.1 * RNG.random(conv.b.shape))
    l = (0.01, 0.03, -0.02)
    psi, A, B = conv.evaluate(l)
    eps = 1e-6
    for j in range(net.N):
        for i in range(net.n):
            for param, J in (("c", A), ("b", B)):
                arr = getattr(conv, param)
                old = arr[j, i]
                arr[j, i] = old + eps
                p_plus = conv.evaluate(l)[0]
                arr[j, i] = old - eps
                p_minus = conv.evaluate(l)[0]
                arr[j, i] = old
                assert np.allclose(J[:, j, i], (p_plus - p_minus) / (2 * eps), rtol=1e-5, atol=1e-8)


def test_conventional_update_is_the_euler_step_of_its_gradient_laws():
    """W+ = W + dt gW (psi - A c - B b) s, c+ = c + dt gc A'W s, b+ = b + dt gb B'W s, with
    the Jacobians summed here element by element (A[k, j, i] = d psi_k / d c_ji)."""
    conv = ConventionalFWNN(FWNN(H_RANGE), gain_W=2.0, gain_c=0.03, gain_b=0.05)
    conv.W[:] = 0.1 + 0.01 * np.arange(conv.net.N)
    l, s, dt = (0.01, 0.02, 0.0), 0.5, 0.01
    c0, b0, W0 = conv.c.copy(), conv.b.copy(), conv.W.copy()
    psi, A, B = conv.evaluate(l)
    N, n = c0.shape
    W1 = [W0[k] + dt * 2.0 * (psi[k] - sum(A[k, j, i] * c0[j, i] + B[k, j, i] * b0[j, i]
                                            for j in range(N) for i in range(n))) * s for k in range(N)]
    c1 = [[c0[j, i] + dt * 0.03 * sum(A[k, j, i] * W0[k] for k in range(N)) * s for i in range(n)] for j in range(N)]
    b1 = [[b0[j, i] + dt * 0.05 * sum(B[k, j, i] * W0[k] for k in range(N)) * s for i in range(n)] for j in range(N)]
    y = conv.step(l, s, dt)
    assert y == pytest.approx(float(W0 @ conv.net.psi(l)), rel=1e-13)   # output before the update
    np.testing.assert_allclose(conv.W, W1, rtol=1e-12)
    np.testing.assert_allclose(conv.c, c1, rtol=1e-12)
    np.testing.assert_allclose(conv.b, b1, rtol=1e-12)
    assert not np.array_equal(conv.c, c0) and not np.array_equal(conv.b, b0)


def test_halton_layout_is_the_radical_inverse_sequence():
    """Halton points by hand: base 2 gives 1/2, 1/4, 3/4, 1/8; base 3 gives 1/3, 2/3, 1/9, 4/9."""
    want = np.array([[1 / 2, 1 / 3], [1 / 4, 2 / 3], [3 / 4, 1 / 9], [1 / 8, 4 / 9]])
    np.testing.assert_allclose(centre_layout("halton", 4, 2), 2 * want - 1, rtol=0, atol=1e-15)


def test_random_layout_is_seeded_and_in_the_box():
    a, b = centre_layout("random", 20, 3, seed=1), centre_layout("random", 20, 3, seed=2)
    assert a.shape == (20, 3) and np.all(np.abs(a) <= 1) and np.array_equal(a, centre_layout("random", 20, 3, 1))
    assert not np.array_equal(a, b)
    assert np.array_equal(centre_layout("lattice", 10, 3), lattice_centres(10, 3))


@pytest.mark.parametrize("layout", LAYOUTS)
@pytest.mark.parametrize("N", [2, 5, 40])
@pytest.mark.parametrize("ranges", [V_RANGE, H_RANGE])
def test_psi_sq_fast_path_equals_explicit_for_every_layout_and_size(layout, N, ranges):
    net = FWNN(ranges, N=N, centres=centre_layout(layout, N, len(ranges), seed=3))
    assert net.N == N and net.centres.shape == (N, len(ranges))
    for l in samples(ranges, 50, margin=0.3):
        psi, nphi = explicit_psi(net, l)
        assert nphi.sum() == pytest.approx(1.0, rel=1e-12)
        assert net.psi_sq(l) == pytest.approx(float(psi @ psi), rel=1e-11, abs=1e-300)


def test_bad_layout():
    with pytest.raises(ValueError, match="unknown FWNN centre layout 'hex'; allowed: lattice, halton, random"):
        centre_layout("hex", 10, 1)
    with pytest.raises(ValueError, match="N >= 2"):
        centre_layout("halton", 1, 1)
