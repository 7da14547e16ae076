"""The quasi-static authority screen against trims computed here, by scipy root on the force
and moment balances of eqs. 1-7 written out in this file (not hfv_plant.trim)."""
import math

import numpy as np
import pytest
from scipy.optimize import root

from hfv_sim.authority import COLUMNS, screen, trims_at
from hfv_control.reference import ReferenceGenerator
from hfv_control.scenario import load_scenario
from hfv_plant.params import UNCERTAIN_COEFFICIENTS, load_params
from hfv_plant.trim import trim
from hfv_plant.uncertainty import Uncertainty


def hand_trim(V, h, gamma, factors: dict, p):
    """(Phi, delta_e) with V_dot = gamma_dot = Q_dot = 0 at (V, h, gamma), coefficients C0 x factor."""
    C = {k: v * factors.get(k, 1.0) for k, v in p.coefficients.items()}
    qS = 0.5 * p.rho0 * math.exp(-(h - p.h0) / p.hs) * V * V * p.S
    w = p.m * p.g

    def balances(z):
        a, de, Phi = z
        T = sum(C[f"beta{2 * k + 1}"] * Phi * a ** (3 - k) + C[f"beta{2 * k + 2}"] * a ** (3 - k) for k in range(4))
        D = qS * (C["CD_alpha2"] * a * a + C["CD_alpha"] * a + C["CD_delta_e2"] * de * de + C["CD_delta_e"] * de
                  + C["CD_0"])
        L = qS * (C["CL_alpha"] * a + C["CL_delta_e"] * de + C["CL_0"])
        M = p.z_T * T + qS * p.cbar * (C["CM_alpha2"] * a * a + C["CM_alpha"] * a + C["CM_0"] + C["c_e"] * de)
        return [(T * math.cos(a) - D - w * math.sin(gamma)) / w, (L + T * math.sin(a) - w * math.cos(gamma)) / w,
                M / (qS * p.cbar)]

    sol = root(balances, [0.03, 0.2, 0.3], tol=1e-13)
    assert max(abs(v) for v in balances(sol.x)) < 1e-12
    return sol.x[2], sol.x[1]


SC = load_scenario()
P = load_params()
#: constant factors after t = 50 s: frequency 0, phase +-pi/2 (f = 1 +- amplitude)
UP, DOWN = math.pi / 2, -math.pi / 2


def constant(factors: dict) -> Uncertainty:
    return Uncertainty(start=50.0, coefficients=frozenset(factors),
                       overrides=tuple((n, abs(f - 1.0), 0.0, UP if f > 1 else DOWN) for n, f in factors.items()))


@pytest.mark.parametrize("factors", [{"c_e": 0.75}, {"CL_delta_e": 1.3, "CM_alpha": 1.2},
                                     {"beta1": 0.7, "beta3": 0.7, "CD_0": 1.3}])
def test_trims_at_chosen_factors(factors):
    """The screen's array trims equal scipy's hand trims at chosen factors and conditions."""
    start = trim(SC.initial.V, SC.initial.h, P)
    conds = [(7846.4, 85000.0, 0.0), (8100.0, 86500.0, 0.02), (8200.0, 88000.0, -0.01)]
    c = np.array([[P.coefficients[n] * factors.get(n, 1.0) for n in UNCERTAIN_COEFFICIENTS]] * 3).T
    V, h, g = (np.array(v) for v in zip(*conds))
    Phi, de, ok = trims_at(V, h, g, c, P, start)
    assert ok.all()
    for i, (Vi, hi, gi) in enumerate(conds):
        Phi_h, de_h = hand_trim(Vi, hi, gi, factors, P)
        assert Phi[i] == pytest.approx(Phi_h, rel=1e-8)
        assert de[i] == pytest.approx(de_h, rel=1e-8)


def hand_screen(unc: Uncertainty, step=0.5):
    gen = ReferenceGenerator(SC)
    out = []
    for t in np.arange(0.0, SC.duration + 0.25, step):
        r = gen.sample(0, t)
        f = dict(zip(UNCERTAIN_COEFFICIENTS, unc.factors(float(t))))
        out.append((t, *hand_trim(r.V, r.h, math.asin(r.h_dot / r.V), f, P)))
    return np.array(out)


def test_nominal_draw_inside_authority():
    s = screen(SC, Uncertainty.off(), P)
    ref = hand_screen(Uncertainty.off())
    np.testing.assert_allclose(s.delta_e, ref[:, 2], rtol=1e-8)
    cols = s.columns()
    assert set(cols) == set(COLUMNS)
    assert cols["screen_beyond_t"] != cols["screen_beyond_t"]      # NaN: never beyond
    assert s.beyond_t is None
    assert cols["screen_elevator_high_margin_deg"] == pytest.approx(20.0 - np.degrees(ref[:, 2]).max(), abs=1e-7)
    assert cols["screen_phi_low_margin"] == pytest.approx(ref[:, 1].min() - SC.limits.Phi_min, abs=1e-9)
    assert cols["screen_phi_high_margin"] == pytest.approx(SC.limits.Phi_max - ref[:, 1].max(), abs=1e-9)


def test_weak_elevator_is_beyond_authority_from_the_onset():
    """c_e x 0.6 with C_M0, C_Malpha x 1.3 needs delta_e beyond +20 deg (hand trim) from t = 50.5 s."""
    unc = constant({"c_e": 0.6, "CM_0": 1.3, "CM_alpha": 1.3})
    ref = hand_screen(unc)
    beyond = np.degrees(ref[:, 2]) > 20.0
    assert beyond.any() and not beyond[ref[:, 0] <= 50.0].any()
    s = screen(SC, unc, P)
    assert s.beyond_t == pytest.approx(ref[np.argmax(beyond), 0]) == 50.5
    cols = s.columns()
    assert cols["screen_elevator_high_margin_deg"] == pytest.approx(20.0 - np.degrees(ref[:, 2]).max(), abs=1e-7)
    assert cols["screen_elevator_high_margin_deg"] < 0
