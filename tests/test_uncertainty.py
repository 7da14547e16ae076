"""Eq. 60: C = C0 for t <= 50 s, C0 (1 + 0.4 sin(0.1 pi t)) after."""
import dataclasses
import math

import numpy as np
import pytest

from hfv_plant.model import derivatives
from hfv_plant.params import UNCERTAIN_COEFFICIENTS, load_params
from hfv_plant.plant import update
from hfv_plant.uncertainty import Uncertainty

#: the list printed under eq. 60, symbol by symbol, in this project's names. C_T^0 and
#: C_T^{alpha^i} are the thrust fit's coefficients, which this model writes through the
#: beta_j (T = sum_i (beta_{2i-1} Phi + beta_{2i}) alpha^(4-i)), so they are the beta_j here.
PAPER_EQ60 = {
    "C_D^{delta_e^i}": ("CD_delta_e", "CD_delta_e2"), "C_D^{alpha^i}": ("CD_alpha", "CD_alpha2"),
    "C_D^0": ("CD_0",), "C_L^{delta_e}": ("CL_delta_e",), "C_L^alpha": ("CL_alpha",), "C_L^0": ("CL_0",),
    "C_M^0": ("CM_0",), "C_M^{alpha^i}": ("CM_alpha", "CM_alpha2"), "c_e": ("c_e",),
    "N_1^0": ("N1_0",), "N_1^{alpha^i}": ("N1_alpha", "N1_alpha2"), "N_2^{alpha^i}": ("N2_alpha", "N2_alpha2"),
    "N_2^0": ("N2_0",), "N_2^{delta_e}": ("N2_delta_e",),
    "beta_j (and C_T^0, C_T^{alpha^i})": tuple(f"beta{j}" for j in range(1, 9)),
}


def test_the_perturbed_set_is_exactly_the_papers_list():
    names = [n for group in PAPER_EQ60.values() for n in group]
    assert len(names) == len(set(names)) == 27
    assert set(names) == set(UNCERTAIN_COEFFICIENTS) == Uncertainty().coefficients


def test_nothing_else_is_perturbed():
    """At t = 55 s (factor 0.6) the plant's right-hand side equals eqs. 1-7 with the 27
    coefficients scaled and every other number (m, Iyy, S, cbar, z_T, atmosphere, g, zeta,
    omega, psi) nominal; scaling any of those as well would change it."""
    p = load_params()
    x, u = (8000.0, 86000.0, 0.01, 0.04, 0.002, 1.2, 0.3, 0.8, -0.5), (0.3, 0.2)
    scaled = {k: 0.6 * v for k, v in p.coefficients.items()}
    expected = np.array(derivatives(x, u, tuple(scaled[n] for n in UNCERTAIN_COEFFICIENTS), p))
    got = update(55.0, x, u, {"model": p, "uncertainty": Uncertainty()})
    np.testing.assert_allclose(got, expected, rtol=1e-14, atol=0)
    for name in ("m", "Iyy", "S", "cbar", "z_T", "rho0", "hs", "g", "omega1", "psi1_tilde"):
        q = dataclasses.replace(p, **{name: 0.6 * getattr(p, name)})
        other = np.array(derivatives(x, u, tuple(scaled[n] for n in UNCERTAIN_COEFFICIENTS), q))
        assert np.max(np.abs(other - got) / (np.abs(got) + 1e-30)) > 1e-6, name


def test_schedule_points():
    u = Uncertainty()
    assert u.factor(0.0) == 1.0
    assert u.factor(50.0) == 1.0                       # t <= 50: exactly nominal
    assert u.factor(55.0) == pytest.approx(0.6, abs=1e-12)   # 1 + 0.4 sin(5.5 pi)
    assert u.factor(60.0) == pytest.approx(1.0, abs=1e-12)   # 1 + 0.4 sin(6 pi)
    assert u.factor(65.0) == pytest.approx(1.4, abs=1e-12)   # 1 + 0.4 sin(6.5 pi)
    t = 50.7
    assert u.factor(t) == 1 + 0.4 * math.sin(0.1 * math.pi * t)  # sin of t, not t - 50


def test_coefficients_scaled():
    p = load_params()
    u = Uncertainty()
    c = u.coefficients_at(p, 55.0)
    for name, value in zip(UNCERTAIN_COEFFICIENTS, c):
        assert value == pytest.approx(0.6 * p.coefficients[name], rel=1e-12, abs=0)
    assert u.coefficients_at(p, 10.0) == p.coefficient_vector()
    only = Uncertainty(coefficients={"CL_alpha", "beta7"})
    c = dict(zip(UNCERTAIN_COEFFICIENTS, only.coefficients_at(p, 55.0)))
    assert c["CL_alpha"] == pytest.approx(0.6 * p.coefficients["CL_alpha"], rel=1e-12)
    assert c["beta7"] == pytest.approx(0.6 * p.coefficients["beta7"], rel=1e-12)
    assert c["CD_0"] == p.coefficients["CD_0"]


def test_off():
    u = Uncertainty.off()
    assert not u.enabled and not u.active
    assert all(u.factor(t) == 1.0 for t in (0, 55, 65, 1e4))
    assert Uncertainty(amplitude=0.0).factor(55.0) == 1.0


def test_frozen_and_normalized():
    u = Uncertainty(coefficients=["CL_0", "CL_0"])
    assert u.coefficients == frozenset({"CL_0"})
    with pytest.raises(dataclasses.FrozenInstanceError):
        u.start = 3.0


@pytest.mark.parametrize("kwargs, msg", [
    ({"coefficients": {"CL_alpha", "C_foo", "bar"}}, r"unknown names \['C_foo', 'bar'\]"),
    ({"coefficients": "CL_alpha"}, "not one string"),
    ({"start": math.nan}, "start must be finite"),
    ({"amplitude": math.inf}, "amplitude must be finite"),
    ({"frequency": "fast"}, "frequency must be a number"),
    ({"amplitude": 1.0}, r"\[0, 1\)"),
    ({"amplitude": -0.1}, r"\[0, 1\)"),
    ({"frequency": -1.0}, ">= 0"),
    ({"enabled": "yes"}, "bool"),
])
def test_bad_parameters(kwargs, msg):
    with pytest.raises(ValueError, match=msg):
        Uncertainty(**kwargs)


# --- the generalisation: phase, onset ramp, a factor per coefficient ----------------------
from hfv_plant.plant import Plant, _Coefficients  # noqa: E402
from hfv_plant.uncertainty import sine_factor  # noqa: E402


def test_default_factors_are_eq60_bit_for_bit():
    unc = Uncertainty()
    for t in np.arange(0.0, 100.0, 0.0137):
        want = 1.0 if t <= 50.0 else 1.0 + 0.4 * math.sin(0.1 * math.pi * t)   # the printed formula
        assert unc.factor(float(t)) == want
        assert unc.factors(float(t)) == (want,) * len(UNCERTAIN_COEFFICIENTS)


def test_the_ramp_makes_any_phase_continuous_at_the_onset():
    unc = Uncertainty(start=50.0, amplitude=0.4, frequency=0.7, phase=2.0, ramp=2.0)
    for eps in (1e-1, 1e-2, 1e-3):
        # s = 3x^2 - 2x^3 <= 3 (eps/ramp)^2, so |f - 1| <= 0.4 * 3 (eps/2)^2
        assert abs(unc.factor(50.0 + eps) - 1.0) <= 0.4 * 3 * (eps / 2.0) ** 2
    assert unc.factor(53.0) == 1.0 + 0.4 * math.sin(0.7 * 53.0 + 2.0)
    assert Uncertainty(phase=2.0).factor(50.0 + 1e-9) == pytest.approx(1 + 0.4 * math.sin(5 * math.pi + 2.0))


def test_the_formula_is_array_generic():
    rng = np.random.default_rng(3)
    t = rng.uniform(40, 100, 64)
    a, w, p, r = rng.uniform(0, 0.4, 64), rng.uniform(0.1, 1, 64), rng.uniform(0, 6, 64), rng.uniform(0, 5, 64)
    batch = sine_factor(t, 50.0, a, w, p, r)
    assert batch.shape == (64,)
    one = [sine_factor(float(t[i]), 50.0, float(a[i]), float(w[i]), float(p[i]), float(r[i])) for i in range(64)]
    np.testing.assert_allclose(batch, one, rtol=1e-15, atol=0)


def test_per_coefficient_factors_and_their_mean():
    p = load_params()
    names = UNCERTAIN_COEFFICIENTS
    own = [(n, 0.01 * i, 0.1 + 0.02 * i, 0.3 * i) for i, n in enumerate(names)]
    unc = Uncertainty(overrides=own, ramp=1.0)
    t = 61.3
    f = [1 + a * math.sin(w * t + ph) for _, a, w, ph in own]
    assert unc.factors(t) == pytest.approx(f, rel=1e-15)
    assert unc.factor(t) == pytest.approx(sum(f) / len(f), rel=1e-15)
    assert unc.coefficients_at(p, t) == pytest.approx([p.coefficients[n] * fi for n, fi in zip(names, f)], rel=1e-15)
    c = _Coefficients(p, unc)
    assert c.at(t) == pytest.approx(unc.coefficients_at(p, t), rel=1e-15)
    assert c.at(40.0) == p.coefficient_vector()


def test_overrides_equal_to_the_common_values_fly_the_same_bits():
    p = load_params()
    common = Uncertainty(start=1.0)
    same = Uncertainty(start=1.0, overrides=[(n, 0.4, 0.1 * math.pi, 0.0) for n in UNCERTAIN_COEFFICIENTS])
    from hfv_plant.trim import trim
    tr = trim(7846.4, 85000.0, p)
    runs = []
    for unc in (common, same):
        plant = Plant(p, uncertainty=unc)
        plant.reset(tr.x)
        for _ in range(300):
            r = plant.step(tr.Phi, tr.delta_e)
        runs.append(r.x)
    assert runs[0] == runs[1]


def test_bad_overrides_are_refused():
    with pytest.raises(ValueError, match="unknown coefficient 'CX'"):
        Uncertainty(overrides=[("CX", 0.1, 0.1, 0.0)])
    with pytest.raises(ValueError, match=r"overrides\[CL_0\].amplitude must be in \[0, 1\)"):
        Uncertainty(overrides=[("CL_0", 1.5, 0.1, 0.0)])
    with pytest.raises(ValueError, match="ramp must be >= 0"):
        Uncertainty(ramp=-1.0)
