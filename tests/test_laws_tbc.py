"""TBC laws: the PI inversion, the back-stepping chain and its command filters against hand
computations and exact solutions; bad gains."""
import math

import pytest

from hfv_control.laws import make_law
from hfv_control.nominal import NominalModel
from hfv_plant.model import derivatives
from hfv_plant.params import load_params

from test_laws_hb import DT, TR, ref, state

P = load_params()


def test_velocity_pi_inversion_and_integral():
    law = make_law("velocity", "tbc", DT, k_P=1.2, k_I=0.7, tau_cross=0.0)
    s, r = state(V=7860.0, gamma=0.003, theta=0.03), ref(V=7846.4, V_dot=2.0)
    n = 50
    for _ in range(n):
        cmd = law.step(s, r)
    Vt = 7860.0 - 7846.4
    I = (n - 1) * Vt * DT                          # the command at step k uses the integral to k-1
    v = 2.0 - 1.2 * Vt - 0.7 * I
    c = P.coefficient_vector()
    x = (s.V, s.h, s.gamma, s.theta, 0, 0, 0, 0, 0)
    a = derivatives(x, (0.0, s.delta_e_applied), c, P)[0]
    b = derivatives(x, (1.0, s.delta_e_applied), c, P)[0] - a
    assert cmd.value == pytest.approx((v - a) / b, rel=1e-10)
    assert law.integral == pytest.approx(n * Vt * DT, rel=1e-12)
    assert cmd.diagnostics["adaptive_estimate"] == 0.0


def test_trim_is_an_equilibrium_of_both_tbc_laws():
    s, r = state(), ref()
    assert make_law("velocity", "tbc", DT).step(s, r).value == pytest.approx(TR.Phi, rel=1e-9)
    alt = make_law("altitude", "tbc", DT)
    for _ in range(20):
        assert alt.step(s, r).value == pytest.approx(TR.delta_e, rel=1e-9)


def test_textbook_reading_misplaces_the_trim():
    """Neglecting C_L^de altogether drops the elevator's share of the trim lift (about 60 % here:
    C_L^de de = 0.164 of C_L = 0.272), so the textbook model is not at equilibrium at the trim."""
    m = NominalModel(P, elevator_lift=False)
    G = m.strict_feedback_terms(TR.V, TR.h, 0.0, TR.alpha, TR.Phi, TR.delta_e)[0]
    c = P.coefficients
    share = c["CL_delta_e"] * TR.delta_e / (c["CL_alpha"] * TR.alpha + c["CL_delta_e"] * TR.delta_e + c["CL_0"])
    assert 0.55 < share < 0.65
    qS = 0.5 * P.rho0 * TR.V ** 2 * P.S
    assert G == pytest.approx(-qS * c["CL_delta_e"] * TR.delta_e / (P.m * TR.V), rel=1e-6)


def test_command_filter_is_the_exact_first_order_response():
    """k_i = 0 and a held state: theta_d is constant, so theta_c(t) = theta_d + (theta_c0 - theta_d) e^{-w t}."""
    w = 5.0
    law = make_law("altitude", "tbc", DT, k_i=0.0, omega_theta=w, tau_cross=0.0, derivatives="model")
    s, r = state(gamma=0.001, theta=TR.theta + 0.004), ref(h_dot=20.0)
    law.step(s, r)
    theta_d = law._front(s, r)[3]
    theta_c1 = law.theta_c
    n = 40
    for _ in range(n):
        law.step(s, r)
    assert law.theta_c == pytest.approx(theta_d + (theta_c1 - theta_d) * math.exp(-w * n * DT), rel=1e-12)


def test_backstepping_chain_by_hand():
    g = dict(k1=1.0, k2=1.0, k3=2.0, k_i=2.0, omega_theta=5.0, omega_Q=20.0, tau_cross=0.0, derivatives="model")
    law = make_law("altitude", "tbc", DT, **g)
    s, r = state(gamma=0.002, theta=TR.theta + 0.001, Q=0.003), ref(h=TR.h - 15.0, h_dot=12.0)
    law.integral, law.theta_c, law.Q_c = 1e-3, TR.theta, 0.001
    cmd = law.step(s, r)
    m = NominalModel(P, elevator_lift=True)
    V, h, gam, al = s.V, s.h, s.gamma, s.alpha
    G, Ga, q, qa, qde = m.strict_feedback_terms(V, h, gam, al, s.Phi_applied, s.delta_e_applied)
    # against eqs. 3 and 5 of the rigid nominal model: values, alpha-slopes by central differences
    rig = P.rigid()
    f = lambda th, de=s.delta_e_applied: derivatives((V, h, gam, th, s.Q, 0, 0, 0, 0),  # noqa: E731
                                                     (s.Phi_applied, de), rig.coefficient_vector(), rig)
    assert (G, q) == pytest.approx((f(s.theta)[2], f(s.theta)[4]), rel=1e-12)
    e = 1e-6
    assert Ga == pytest.approx((f(s.theta + e)[2] - f(s.theta - e)[2]) / (2 * e), rel=1e-7)
    assert qa == pytest.approx((f(s.theta + e)[4] - f(s.theta - e)[4]) / (2 * e), rel=1e-7)
    assert qde == pytest.approx((f(s.theta, 0.3)[4] - f(s.theta, 0.1)[4]) / 0.2, rel=1e-12)
    k = m.synthetic_gain(V)
    Vdot = m.f_hat_V(V, h, gam, al, s.delta_e_applied, s.Phi_applied)
    u = (r.h_dot - (h - r.h) / 12.0) / V
    u1 = (r.h_ddot - (V * math.sin(gam) - r.h_dot) / 12.0 - u * Vdot) / V
    gd, gd1 = math.asin(u), u1 / math.sqrt(1 - u * u)
    z1 = gam - k * s.Q - gd
    alpha_d = al + (gd1 - 1.0 * z1 - 2.0 * 1e-3 - (G - k * q)) / (Ga - k * qa)
    theta_d = gam + alpha_d
    z2 = s.theta - TR.theta
    Q_d = 5.0 * (theta_d - TR.theta) - 1.0 * z2 - (Ga - k * qa) * z1
    z3 = s.Q - 0.001
    Qdot_d = 20.0 * (Q_d - 0.001) - 2.0 * z3 - z2
    assert cmd.diagnostics["flight_path_error"] == pytest.approx(z1, rel=1e-10)
    assert cmd.diagnostics["pseudo_control"] == pytest.approx(Qdot_d, rel=1e-10)
    assert cmd.value == pytest.approx(s.delta_e_applied + (Qdot_d - q) / qde, rel=1e-10)


@pytest.mark.parametrize("channel,kwargs,match", [
    ("velocity", {"k_P": 0.0}, "k_P.*> 0"), ("velocity", {"k_I": float("inf")}, "finite"),
    ("altitude", {"k1": -2.0}, "k1"), ("altitude", {"k_i": -1.0}, ">= 0"),
    ("altitude", {"k3": 20.0, "omega_Q": 20.0}, "k3 must differ from omega_Q"),
    ("altitude", {"omega": 3.0}, "unknown gain"), ("altitude", {"gain_set": "paper"}, "unknown gain set"),
])
def test_bad_tbc_gains(channel, kwargs, match):
    with pytest.raises(ValueError, match=match):
        make_law(channel, "tbc", DT, **kwargs)
