"""The sensor equations against eqs. 1-3 evaluated by hand, and the measured rates against
finite differences of a true trajectory under eq. 60 (where the nominal model is wrong)."""
import math

import numpy as np
import pytest

from hfv_plant.params import load_params
from hfv_plant.plant import Plant
from hfv_plant.sensors import (SENSORS, TYPICAL_ERRORS, SensorConfig, SensorError, Sensors,
                               flight_path_rates, specific_force, true_readings)
from hfv_plant.trim import trim
from hfv_plant.uncertainty import Uncertainty

X = (8000.0, 86000.0, 0.01, 0.05, 0.002, 1.2, 0.3, 0.8, -0.5)   # off trim, nonzero rates
U = (0.3, 0.2)


def hand_forces(p, x, u, factor=1.0):
    """T, D, L of the fits under eq. 7 written out term by term (no hfv_plant.model)."""
    C = {k: v * factor for k, v in p.coefficients.items()}
    V, h, gam, th = x[:4]
    Phi, de = u
    al = th - gam
    qbar = 0.5 * p.rho0 * math.exp(-(h - p.h0) / p.hs) * V ** 2
    b = [C[f"beta{j}"] for j in range(1, 9)]
    T = (b[0] * Phi + b[1]) * al ** 3 + (b[2] * Phi + b[3]) * al ** 2 + (b[4] * Phi + b[5]) * al + b[6] * Phi + b[7]
    D = qbar * p.S * (C["CD_alpha2"] * al ** 2 + C["CD_alpha"] * al + C["CD_delta_e2"] * de ** 2
                      + C["CD_delta_e"] * de + C["CD_0"])
    L = qbar * p.S * (C["CL_alpha"] * al + C["CL_delta_e"] * de + C["CL_0"])
    return T, D, L, al


def hand_sensors(p, x, u, factor=1.0):
    """Specific force by rotating the wind-axis force vector into body axes with a rotation
    matrix, and eqs. 1 and 3 as printed."""
    T, D, L, al = hand_forces(p, x, u, factor)
    V, gam = x[0], x[2]
    # wind axes (along V, normal up): aerodynamic force (-D, L); thrust along the body x axis
    F_wind = np.array([-D, L]) + T * np.array([math.cos(al), math.sin(al)])
    R_body_from_wind = np.array([[math.cos(al), math.sin(al)], [-math.sin(al), math.cos(al)]])
    a_body = R_body_from_wind @ F_wind / p.m
    Vdot = T * math.cos(al) / p.m - D / p.m - p.g * math.sin(gam)                   # eq. 1
    gdot = L / (p.m * V) + T * math.sin(al) / (p.m * V) - p.g * math.cos(gam) / V   # eq. 3
    return a_body, al, Vdot, gdot


def hand_Qdot(p, x, u, factor):
    """Eq. 5 with eqs. 6-7: one 3x3 linear system in (Q_dot, eta1_ddot, eta2_ddot)."""
    C = {k: v * factor for k, v in p.coefficients.items()}
    T, D, L, al = hand_forces(p, x, u, factor)
    qbar = 0.5 * p.rho0 * math.exp(-(x[1] - p.h0) / p.hs) * x[0] ** 2
    de = u[1]
    M = p.z_T * T + qbar * p.S * p.cbar * (C["CM_alpha2"] * al ** 2 + C["CM_alpha"] * al + C["CM_0"] + C["c_e"] * de)
    N1 = C["N1_alpha2"] * al ** 2 + C["N1_alpha"] * al + C["N1_0"]
    N2 = C["N2_alpha2"] * al ** 2 + C["N2_alpha"] * al + C["N2_delta_e"] * de + C["N2_0"]
    I, ps1, ps2 = p.Iyy, p.psi1_tilde, p.psi2_tilde
    A = np.array([[I, -ps1, -ps2], [0, 1 + ps1 ** 2 / I, ps1 * ps2 / I], [0, ps1 * ps2 / I, 1 + ps2 ** 2 / I]])
    rhs = [M, -2 * p.zeta1 * p.omega1 * x[6] - p.omega1 ** 2 * x[5] + N1 - ps1 * M / I,
           -2 * p.zeta2 * p.omega2 * x[8] - p.omega2 ** 2 * x[7] + N2 - ps2 * M / I]
    return np.linalg.solve(A, rhs)[0]


@pytest.mark.parametrize("factor", [1.0, 1.4, 0.6])
def test_sensor_equations_match_eqs_1_to_3_by_hand(factor):
    p = load_params()
    c = tuple(v * factor for v in p.coefficient_vector())
    a_body, al, Vdot, gdot = hand_sensors(p, X, U, factor)
    tr = true_readings(X, U, c, p)
    assert tr[0] == pytest.approx(a_body[0], rel=1e-12)
    assert tr[1] == pytest.approx(a_body[1], rel=1e-12)
    assert tr[2] == X[4] and tr[4:] == (pytest.approx(al, rel=1e-14), X[0], X[1], X[2], X[3])
    assert tr[3] == pytest.approx(hand_Qdot(p, X, U, factor), rel=1e-12)
    m = Sensors().measure(tr, p.g)
    assert m.V_dot == pytest.approx(Vdot, rel=1e-11, abs=1e-12)
    assert m.gamma_dot == pytest.approx(gdot, rel=1e-11, abs=1e-15)
    assert 0.5 < tr[1] / p.g < 2.5 and abs(gdot) > 1e-4 and abs(Vdot) > 0.1   # a point with real dynamics


def test_array_generic():
    """The same formulas on arrays of B points equal the scalar ones point by point."""
    p = load_params()
    rng = np.random.default_rng(3)
    B = 7
    T, D, L = (rng.uniform(1000, 3000, B), rng.uniform(1000, 3000, B), rng.uniform(8000, 11000, B))
    al, gam, V = rng.uniform(-0.05, 0.08, B), rng.uniform(-0.05, 0.05, B), rng.uniform(7500, 8500, B)
    ax, an = specific_force(T, D, L, al, p.m)
    Vd, gd = flight_path_rates(ax, an, al, gam, V, p.g)
    assert ax.shape == an.shape == Vd.shape == gd.shape == (B,)
    for i in range(B):
        s = specific_force(float(T[i]), float(D[i]), float(L[i]), float(al[i]), p.m)
        r = flight_path_rates(*s, float(al[i]), float(gam[i]), float(V[i]), p.g)
        assert isinstance(s[0], float) and isinstance(r[1], float)
        np.testing.assert_allclose([ax[i], an[i], Vd[i], gd[i]], [*s, *r], rtol=1e-14, atol=1e-15)
    # noise on arrays: one independent draw per vehicle
    sens = Sensors(SensorConfig(TYPICAL_ERRORS, seed=1), shape=(B,))
    m = sens.measure((ax, an, np.zeros(B), np.zeros(B), al, V, np.full(B, 85000.0), gam, gam + al), p.g)
    assert m.a_x.shape == (B,) and len(set(np.round(m.a_x - ax, 12))) == B


def test_measured_rates_follow_the_true_trajectory_under_eq_60():
    """Along the paper scenario flown by TBC with eq. 60 on, at t = 52, 53, ..., 69 s: from the
    flown state, the plant integrated at 4 kHz under the held command for +-1 ms; the measured
    V_dot, gamma_dot and Q_dot equal 4th-order central differences of that true motion, while the
    nominal model's prediction at the same states is off by far more."""
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    p = load_params()
    res = simulate(load_scenario(), "tbc", "tbc", duration=70.0)
    unc = Uncertainty()
    rate = 4000.0
    dt = 1.0 / rate
    sens = Sensors()
    errs, model_errs = [], []
    for t in np.arange(52.0, 70.0, 1.0):
        k = int(round(t / res.dt))
        u = (res.command["velocity"][k], res.command["altitude"][k])   # held over [t_k, t_k+1]
        plant = Plant(p, uncertainty=unc, rate=rate, substeps=1)
        i0 = int(round(t * rate))
        xs = [plant.reset(res.x[k], step=i0).x]                 # t_k and 4 steps after
        xs += [plant.step(*u).x for _ in range(4)]
        xs = np.array(xs)
        mid = i0 + 2
        c = unc.coefficients_at(p, mid * dt)
        m = sens.measure(true_readings(xs[2], u, c, p), p.g)
        fd = (xs[0] - 8 * xs[1] + 8 * xs[3] - xs[4]) / (12 * dt)
        nominal = sens.measure(true_readings(xs[2], u, p.coefficient_vector(), p), p.g)
        errs.append((m.V_dot - fd[0], m.gamma_dot - fd[2], m.Q_dot - fd[4]))
        model_errs.append((nominal.V_dot - fd[0], nominal.gamma_dot - fd[2], nominal.Q_dot - fd[4]))
    errs, model_errs = np.abs(errs), np.abs(model_errs)
    # ft/s^2, rad/s, rad/s^2 (measured 2e-9, 2e-15, 4e-13)
    assert errs[:, 0].max() < 1e-7 and errs[:, 1].max() < 1e-12 and errs[:, 2].max() < 1e-10
    # the nominal model, at the same states and inputs, is wrong by orders of magnitude more
    assert model_errs[:, 0].max() > 0.3 and model_errs[:, 1].max() > 1e-3   # (measured 0.83, 2.7e-3)
    assert model_errs[:, 2].max() > 0.05                                    # (measured 0.25)


def test_noise_and_bias_are_seeded_per_sensor():
    p = load_params()
    true = true_readings(X, U, p.coefficient_vector(), p)
    exact = Sensors().measure(true, p.g)
    assert tuple(exact[:9]) == true
    cfg = SensorConfig({"a_n": {"noise": 0.01, "bias": 0.002}, "Q": SensorError(noise=1e-4, bias_std=1e-5)}, seed=7)
    runs = [[Sensors(cfg).measure(true, p.g) for _ in range(1)] for _ in range(2)]
    assert runs[0] == runs[1]                                   # reproducible from the seed
    s = Sensors(cfg)
    draws = np.array([s.measure(true, p.g).a_n for _ in range(4000)]) - true[1]
    assert draws.mean() == pytest.approx(0.002, abs=4 * 0.01 / math.sqrt(4000))
    assert draws.std() == pytest.approx(0.01, rel=0.05)
    # adding noise to another sensor leaves a_n's sequence unchanged
    s1, s2 = Sensors(cfg), Sensors(SensorConfig(dict(cfg.errors, V=SensorError(noise=1.0)), seed=7))
    assert [s1.measure(true, p.g).a_n for _ in range(5)] == [s2.measure(true, p.g).a_n for _ in range(5)]
    assert Sensors(SensorConfig(cfg.errors, seed=8)).measure(true, p.g).a_n != s1.measure(true, p.g).a_n
    # derived rates use the measured values
    m = Sensors(SensorConfig({"a_n": {"bias": 0.05}})).measure(true, p.g)
    assert m.gamma_dot - exact.gamma_dot == pytest.approx(0.05 * math.cos(true[4]) / X[0], rel=1e-6)


def test_bad_config_is_refused_with_one_line():
    with pytest.raises(ValueError, match="unknown sensor"):
        SensorConfig({"pitot": {"noise": 1.0}})
    with pytest.raises(ValueError, match="noise and bias_std must be >= 0"):
        SensorError(noise=-1.0)
    with pytest.raises(ValueError, match="finite"):
        SensorError(bias=float("nan"))
    with pytest.raises(ValueError, match="seed"):
        SensorConfig(seed=-1)
    assert set(TYPICAL_ERRORS) == set(SENSORS) and SensorConfig().exact and not SensorConfig(TYPICAL_ERRORS).exact


def test_offsets_are_the_errors_measure_would_add():
    """Sensors.offsets(n) draws what n calls of measure add (the batched engine's errors)."""
    p = load_params()
    true = true_readings(X, U, p.coefficient_vector(), p)
    cfg = SensorConfig(dict(TYPICAL_ERRORS, h={"bias": 3.0}), seed=5)
    s = Sensors(cfg)
    live = [s.measure(true, p.g) for _ in range(300)]
    off = Sensors(cfg).offsets(300)
    for i, name in enumerate(SENSORS):
        bias, noise = off[name]
        expected = [(true[i] + bias) + (noise[k] if noise is not None else 0.0) for k in range(300)]
        assert [m[i] for m in live] == expected, name
    assert off["h"] == (3.0, None) and off["V"][1] is not None and Sensors().offsets(3) == {}
