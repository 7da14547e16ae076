"""HB laws: eqs. 15-16 and 40-41 against hand computations, the adaptive laws (24), (49)
against independent integrations, the shared interface, the registry and bad gains."""
import math
import re
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from hfv_control.fwnn import FWNN
from hfv_control.laws import (DIAGNOSTICS, ControlLaw, Gain, PlantState, ReferenceSample, available_laws,
                              make_law, register_law)
from hfv_control.laws.base import Truth, law_class
from hfv_control.laws.hb import H_RANGE, V_RANGE, HBAltitude
from hfv_plant.model import derivatives
from hfv_plant.params import load_params
from hfv_plant.sensors import exact_measurement
from hfv_plant.trim import trim
from hfv_plant.uncertainty import Uncertainty

P = load_params()
DT = 0.01
TR = trim(7846.4, 85000.0, P)
MSG_DIR = Path(__file__).resolve().parents[1] / "src" / "hfv_msgs" / "msg"


def state(V=TR.V, h=TR.h, gamma=0.0, theta=None, Q=0.0, Phi=TR.Phi, de=TR.delta_e, step=0):
    theta = TR.theta if theta is None else theta
    x = (V, h, gamma, theta, Q, TR.x[5], 0.0, TR.x[7], 0.0)
    m = exact_measurement(x, (Phi, de), P.coefficient_vector(), P)   # what the sensors read there
    return PlantState(step, step * DT, *x, theta - gamma, 0.0, 1.0, Phi, de, m)


def ref(V=TR.V, V_dot=0.0, h=TR.h, h_dot=0.0, step=0):
    return ReferenceSample(step, step * DT, V, V_dot, 0.0, h, h_dot, 0.0, 0.0, 0.0)


def msg_fields(name):
    return [line.split()[1] for line in (MSG_DIR / name).read_text().splitlines()
            if line.strip() and not line.startswith("#") and re.match(r"\w", line)]


def test_diagnostics_are_the_command_message_fields():
    for ch, msg in (("velocity", "VelocityCommand.msg"), ("altitude", "AltitudeCommand.msg")):
        fields = set(msg_fields(msg))
        assert set(DIAGNOSTICS[ch]) <= fields
        for name in available_laws(ch):
            oracle = {"truth": Truth(P, Uncertainty.off())} if law_class(ch, name).needs_truth({}) else {}
            cmd = make_law(ch, name, DT, **oracle).step(state(), ref())
            assert set(cmd.diagnostics) == set(DIAGNOSTICS[ch])


def test_velocity_command_is_eqs_15_16():
    law = make_law("velocity", "hb", DT, gain_set="untuned", phi_hat0=3.0, tau_cross=0.0)  # the gains written below
    law.integral = 2.5
    s, r = state(V=7850.0, gamma=0.004, theta=0.03), ref(V=7846.4, V_dot=4.0)
    cmd = law.step(s, r)
    Vt = 7850.0 - 7846.4
    psq = float(np.sum(FWNN(V_RANGE).psi((7850.0,)) ** 2))
    v = 4.0 - 0.5 * Vt - 0.8 * 2.5 - 0.5 * Vt * 3.0 * psq - Vt / (2 * 2.0)
    c = P.coefficient_vector()
    x = (s.V, s.h, s.gamma, s.theta, 0, 0, 0, 0, 0)
    a = derivatives(x, (0.0, s.delta_e_applied), c, P)[0]
    b = derivatives(x, (1.0, s.delta_e_applied), c, P)[0] - a
    assert cmd.value == pytest.approx((v - a) / b, rel=1e-10)
    assert cmd.diagnostics["pseudo_control"] == pytest.approx(v, rel=1e-12)
    assert cmd.diagnostics["tracking_error"] == pytest.approx(Vt)


def test_velocity_adaptive_law_and_integral_against_exact_solution():
    """Held V~: phi(t) = phi_inf + (phi0 - phi_inf) exp(-2t), phi_inf = eta/4 V~^2 psi'psi."""
    eta, phi0, n = 0.1, 1.5, 300
    law = make_law("velocity", "hb", DT, eta_V=eta, phi_hat0=phi0)
    s, r = state(V=7900.0), ref(V=7846.4)
    for k in range(n):
        law.step(s, r)
    Vt = 7900.0 - 7846.4
    psq = float(np.sum(FWNN(V_RANGE).psi((7900.0,)) ** 2))
    phi_inf = eta / 4 * Vt ** 2 * psq
    t = n * DT
    assert law.phi_hat == pytest.approx(phi_inf + (phi0 - phi_inf) * math.exp(-2 * t), rel=1e-12)
    assert law.integral == pytest.approx(n * Vt * DT, rel=1e-12)


def test_altitude_adaptive_law_against_ode_integration():
    """With the state and reference held, E_h grows linearly (its integral of e_h); the ZOH
    update must equal an accurate integration of eq. 49 with E_h piecewise constant."""
    eta, n = 25.0, 200
    law = make_law("altitude", "hb", DT, eta_h=eta, tau_cross=0.0, derivatives="model")
    s, r = state(gamma=0.002, theta=TR.theta + 0.002), ref(h_dot=30.0)
    E, psq = [], []
    for _ in range(n):
        cmd = law.step(s, r)
        E.append(cmd.diagnostics["error_function"])
    psq = float(np.sum(FWNN(H_RANGE).psi((s.gamma, s.theta, s.Q)) ** 2))
    e = law.step(s, r).diagnostics["flight_path_error"]
    mu = law.gains["mu_h"]
    assert np.allclose(np.diff(E), mu ** 3 * e * DT, rtol=1e-9)          # E_h = ... + mu^3 int e_h
    sol = solve_ivp(lambda t, p: [eta / 2 * E[min(int(t / DT), n - 1)] ** 2 * psq - 2 * p[0]], (0, n * DT), [0.0],
                    max_step=DT / 20, rtol=1e-10, atol=1e-14)
    law_phi = law.phi_hat   # after n + 1 steps: undo the last one exactly
    a = math.exp(-2 * DT)
    E_last = law.step(s, r).diagnostics["error_function"]
    assert E_last == pytest.approx(E[-1] + 2 * mu ** 3 * e * DT, rel=1e-9)
    phi_n = (law_phi - 0.5 * (1 - a) * eta / 2 * (E[-1] + mu ** 3 * e * DT) ** 2 * psq) / a
    assert phi_n == pytest.approx(sol.y[0, -1], rel=1e-6)


def test_altitude_command_is_eqs_40_41():
    law = make_law("altitude", "hb", DT, gain_set="untuned", tau_cross=0.0, phi_hat0=0.7, derivatives="model")
    law.integral = 1e-4
    s, r = state(gamma=0.001, theta=TR.theta + 0.003, Q=0.002), ref(h=TR.h + 20.0, h_dot=10.0)
    cmd = law.step(s, r)
    d, k, y, y1, y2, y3, b, gd = law.geo.evaluate(s, r, s.Phi_applied)
    # the pieces that have a hand value: gamma_d (the notes' reading), k, y, y_dot from eqs. 1-5
    # of the rigid nominal model at the held inputs (y2, y3, b: tests/test_nominal.py)
    c = P.coefficients
    assert gd.value == pytest.approx(math.asin((r.h_dot - (s.h - r.h) / 12.0) / s.V), rel=1e-13)
    assert k == pytest.approx(c["CL_delta_e"] * P.Iyy / (P.m * s.V * P.cbar * c["c_e"]), rel=1e-14)
    rig = P.rigid()
    xd = derivatives((s.V, s.h, s.gamma, s.theta, s.Q, 0, 0, 0, 0), (s.Phi_applied, s.delta_e_applied),
                     rig.coefficient_vector(), rig)
    assert y1 == pytest.approx(xd[2] - k * xd[4], rel=1e-12)
    mu, K = 1.5, 3.0
    e, xi1, xi2 = y - gd.value, y1 - gd.d1, y2 - gd.d2
    E = xi2 + 3 * mu * xi1 + 3 * mu ** 2 * e + mu ** 3 * 1e-4
    psq = float(np.sum(FWNN(H_RANGE).psi((s.gamma, s.theta, s.Q)) ** 2))
    v = gd.d3 - K * E - (3 * mu * xi2 + 3 * mu ** 2 * xi1 + mu ** 3 * e) - 0.5 * E * 0.7 * psq - E / 4
    assert cmd.diagnostics["error_function"] == pytest.approx(E, rel=1e-12)
    assert cmd.diagnostics["pseudo_control"] == pytest.approx(v, rel=1e-12)
    assert cmd.value == pytest.approx(s.delta_e_applied + (v - y3) / b, rel=1e-12)
    assert y == pytest.approx(s.gamma - k * s.Q) and k < 0


def test_trim_is_an_equilibrium_of_both_hb_laws():
    s, r = state(), ref()
    assert make_law("velocity", "hb", DT).step(s, r).value == pytest.approx(TR.Phi, rel=1e-9)
    for reading in ("model", "measured"):
        assert make_law("altitude", "hb", DT, derivatives=reading).step(s, r).value == pytest.approx(
            TR.delta_e, rel=1e-9)


def test_gain_sets_and_saturation_flag():
    paper = make_law("altitude", "hb", DT, gain_set="paper")
    assert paper.gains["K_h"] == 50.0 and paper.gains["mu_h"] == 7.0 and not paper.gains["synthetic_output"]
    law = make_law("velocity", "hb", DT)
    assert law.step(state(V=7500.0), ref()).saturated      # a 346 ft/s error asks Phi > 1.5


@pytest.mark.parametrize("kwargs,match", [
    ({"K_V1": -1.0}, "K_V1.*> 0"), ({"K_V1": float("nan")}, "finite"), ({"eta_V": "big"}, "number"),
    ({"K_V1": True}, "number"), ({"K_x": 1.0}, "unknown gain"), ({"gain_set": "nope"}, "unknown gain set"),
    ({"phi_hat0": -0.1}, ">= 0"),
])
def test_bad_velocity_gains(kwargs, match):
    with pytest.raises(ValueError, match=match):
        make_law("velocity", "hb", DT, **kwargs)


def test_bad_altitude_gains_and_dt():
    with pytest.raises(ValueError, match="synthetic_output needs elevator_lift"):
        make_law("altitude", "hb", DT, elevator_lift=False)
    with pytest.raises(ValueError, match="true or false"):
        make_law("altitude", "hb", DT, synthetic_output=1)
    with pytest.raises(ValueError, match="dt"):
        make_law("altitude", "hb", 0.0)
    with pytest.raises(ValueError, match="unknown altitude law"):
        make_law("altitude", "nosuch", DT)
    with pytest.raises(ValueError, match="unknown channel"):
        available_laws("roll")


def test_a_third_law_is_one_registered_class(monkeypatch):
    from hfv_control.laws import base
    # registered for this test only: the registry is global and other tests list the laws it holds
    monkeypatch.setattr(base, "_REGISTRY", {ch: dict(laws) for ch, laws in base._REGISTRY.items()})

    @register_law
    class HoldVelocity(ControlLaw):
        channel, name = "velocity", "hold_for_test"
        GAINS = {"offset": Gain(0.0, "nonnegative")}

        def reset(self):
            self.value = None

        def _match(self, s, r, value):
            self.value = value

        def _step(self, s, r):
            v = (self.value if self.value is not None else s.Phi_applied) + self.gains["offset"]
            return v, {k: 0.0 for k in DIAGNOSTICS["velocity"]}

    assert "hold_for_test" in available_laws("velocity")
    law = make_law("velocity", "hold_for_test", DT, offset=0.01)
    assert law.step(state(), ref()).value == pytest.approx(TR.Phi + 0.01)
    with pytest.raises(ValueError, match="already registered"):
        @register_law
        class Other(HoldVelocity):
            pass
    with pytest.raises(ValueError, match="channel"):
        register_law(type("Bad", (HBAltitude,), {"channel": "roll"}))


@pytest.mark.parametrize("kwargs,message", [
    ({"N": 1}, "gain 'N' must be an integer >= 2, got 1"),
    ({"N": 2.5}, "gain 'N' must be an integer >= 2, got 2.5"),
    ({"N": True}, "gain 'N' must be an integer >= 2, got True"),
    ({"centres": "hex"}, "gain 'centres' must be one of lattice, halton, random, got 'hex'"),
    ({"centre_seed": -1}, "gain 'centre_seed' must be an integer >= 0, got -1"),
])
@pytest.mark.parametrize("channel", ["velocity", "altitude"])
def test_bad_fwnn_structure_is_one_line(channel, kwargs, message):
    with pytest.raises(ValueError) as exc:
        make_law(channel, "hb", DT, **kwargs)
    assert str(exc.value) == f"{channel} law 'hb': {message}"


@pytest.mark.parametrize("layout", ["lattice", "halton", "random"])
def test_fwnn_size_and_layout_reach_the_network(layout):
    from hfv_control.fwnn import centre_layout

    for channel, ranges in (("velocity", V_RANGE), ("altitude", H_RANGE)):
        law = make_law(channel, "hb", DT, N=20.0, centres=layout, centre_seed=4)   # 20.0: a campaign grid value
        assert law.gains["N"] == 20 and isinstance(law.gains["N"], int)
        assert np.array_equal(law.net.centres, centre_layout(layout, 20, len(ranges), 4))
        net = FWNN(ranges, N=20, centres=law.net.centres)
        z = (7950.0,) if channel == "velocity" else (0.01, 0.03, -0.02)
        assert law.net.psi_sq(z) == net.psi_sq(z)
    default = make_law("altitude", "hb", DT)
    assert default.gains["N"] == 10 and np.array_equal(default.net.centres, FWNN(H_RANGE).centres)
