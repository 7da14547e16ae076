"""The derivative estimator against closed forms (polynomials, a sinusoid and the discrete
frequency response of its design) and against the plant's true gamma_ddot along a trajectory."""
import math

import numpy as np
import pytest

from hfv_control.differentiator import Differentiator


@pytest.mark.parametrize("order", [2, 3, 4])
def test_error_map_has_every_pole_at_exp_minus_omega_dt(order):
    d = Differentiator(order, 20.0, 0.01)
    want = np.poly(np.full(order, math.exp(-0.2)))
    np.testing.assert_allclose(np.poly(d.error_map()), want, atol=1e-12)


@pytest.mark.parametrize("order", [2, 3, 4])
def test_exact_on_sampled_polynomials_after_the_transient(order):
    dt = 0.01
    t = np.arange(0.0, 4.0, dt)
    coeffs = [0.3, -1.2, 0.7, 0.25][:order]            # degree order - 1
    y = sum(c * t ** i for i, c in enumerate(coeffs))
    est = Differentiator(order, 15.0, dt).run(y)
    for j in range(order):
        # j-th derivative of the polynomial, closed form
        dj = sum(c * math.factorial(i) / math.factorial(i - j) * t ** (i - j) for i, c in enumerate(coeffs) if i >= j)
        np.testing.assert_allclose(est[-50:, j], dj[-50:], rtol=1e-9, atol=1e-9)


def test_sinusoid_matches_the_designed_frequency_response_and_the_true_derivatives():
    """post_k = A post_{k-1} + L y_k, so for y_k = sin(w k dt) the steady estimate is
    Im(H e^{j w k dt}) with H = (I - A e^{-j w dt})^-1 L (closed form, independent of the
    per-step code); against the true derivatives the error is the designed lag."""
    dt, w = 0.01, 2.0
    d = Differentiator(3, 30.0, dt)
    k = np.arange(1500)
    y = np.sin(w * k * dt)
    est = d.run(y)
    z = np.exp(1j * w * dt)
    H = np.linalg.solve(np.eye(3) - d.error_map() / z, d.L)
    steady = np.imag(np.outer(np.exp(1j * w * k * dt), H))
    np.testing.assert_allclose(est[800:], steady[800:], atol=1e-10)
    true = np.stack([np.sin(w * k * dt), w * np.cos(w * k * dt), -w * w * np.sin(w * k * dt)], axis=1)
    err = np.abs(est[800:] - true[800:]).max(axis=0) / np.array([1.0, w, w * w])
    # relative errors scale as (w/omega)^(order - j) = 1/15^(3 - j): measured 1.9e-4, 0.012, 0.19
    assert err[0] < 4e-4 and err[1] < 0.02 and err[2] < 0.3


def test_array_generic_and_noise_gain():
    dt = 0.01
    d = Differentiator(3, 25.0, dt)
    rng = np.random.default_rng(5)
    B, n = 400, 3000
    noise = rng.standard_normal((n, B))
    prior = d.seed(np.zeros(B))
    out = []
    for yk in noise:
        post = d.correct(prior, yk)
        out.append(post[1])
        prior = d.predict(post)
    out = np.array(out)
    np.testing.assert_allclose(out[:, 7], d.run(np.r_[0.0, noise[:, 7]])[1:, 1], rtol=1e-12, atol=1e-12)
    # steady-state standard deviation of the derivative estimate per unit sample noise
    assert out[500:].std() == pytest.approx(d.noise_gain()[1], rel=0.03)
    assert isinstance(d.correct(d.seed(0.0), 1.0)[0], float)


def test_plant_gamma_ddot_along_a_trajectory_under_eq_60():
    """The vehicle under its trim inputs through t = 50-54 s with eq. 60 active, integrated at
    4 kHz; the estimator reads the measured gamma_dot at 100 Hz; the true gamma_ddot is the
    4th-order central difference of the measured gamma_dot along the 4 kHz trajectory."""
    from hfv_plant.params import load_params
    from hfv_plant.plant import Plant
    from hfv_plant.sensors import Sensors, true_readings
    from hfv_plant.trim import trim
    from hfv_plant.uncertainty import Uncertainty
    p = load_params()
    tr = trim(7846.4, 85000.0, p)
    unc, u, rate = Uncertainty(), (tr.Phi, tr.delta_e), 4000.0
    plant = Plant(p, uncertainty=unc, rate=rate, substeps=1)
    k0 = int(50.0 * rate)
    xs = [plant.reset(tr.x, step=k0).x] + [plant.step(*u).x for _ in range(int(4.0 * rate))]
    sens = Sensors()
    gd = np.array([sens.measure(true_readings(x, u, unc.coefficients_at(p, (k0 + i) / rate), p), p.g).gamma_dot
                   for i, x in enumerate(xs)])
    h = 1.0 / rate
    idx = np.arange(40, len(xs) - 2, 40)                       # the 100 Hz samples (but the first)
    g2 = (gd[idx - 2] - 8 * gd[idx - 1] + 8 * gd[idx + 1] - gd[idx + 2]) / (12 * h)
    est = Differentiator(3, 30.0, 0.01).run(gd[::40])[1:len(idx) + 1, 1]
    late = idx > 40 * 100                                      # after 1 s (transient)
    rel = np.abs(est[late] - g2[late]).max() / np.abs(g2[late]).max()
    assert np.abs(g2[late]).max() > 1e-3 and rel < 0.01        # measured 0.0056


def test_bad_arguments():
    for kwargs in ({"order": 1, "omega": 1.0, "dt": 0.01}, {"order": 3, "omega": 0.0, "dt": 0.01},
                   {"order": 3, "omega": 1.0, "dt": float("nan")}, {"order": True, "omega": 1.0, "dt": 0.01}):
        with pytest.raises(ValueError, match="Differentiator"):
            Differentiator(**kwargs)


def test_notch_removes_its_frequency_and_passes_the_rigid_band():
    """Steady amplitude of the filtered sinusoid against the closed form |H(jw)| of the
    continuous notch (pre-warping makes the discrete zero exact at omega)."""
    from hfv_control.differentiator import Notch
    dt, omega, zeta = 0.01, 53.9, 0.5
    nf = Notch(omega, zeta, dt)
    for w in (omega, 1.0, 5.0):
        t = np.arange(0.0, 20.0, dt)
        state, out = nf.seed(0.0), []
        for yk in np.sin(w * t):
            state, yo = nf.update(state, yk)
            out.append(yo)
        amp = np.abs(np.array(out[-500:])).max()
        if w == omega:
            assert amp < 1e-6
        else:
            s = 1j * w
            H = abs((s * s + omega ** 2) / (s * s + 2 * zeta * omega * s + omega ** 2))
            assert amp == pytest.approx(H, rel=2e-3) and H > 0.99
    state = nf.seed(2.5)
    for _ in range(10):
        state, yo = nf.update(state, 2.5)
        assert yo == pytest.approx(2.5, rel=1e-12)          # unit DC gain, seeded at rest
