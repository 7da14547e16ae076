"""The RK4/ZOH plant: accuracy against solve_ivp, step semantics, refusals and divergence."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm, solve_discrete_are

from hfv_plant.actuators import ActuatorLimits, CommandError
from hfv_plant.model import STATE_NAMES, derivatives
from hfv_plant.params import load_params
from hfv_plant.plant import DivergenceError, Plant, update
from hfv_plant.trim import trim
from hfv_plant.uncertainty import Uncertainty

DT = 0.01
T_END = 100.0


def eq60(p, t):
    """Coefficients of eq. 60 written out here: C0 up to 50 s, C0 (1 + 0.4 sin(0.1 pi t)) after."""
    f = 1.0 if t <= 50.0 else 1.0 + 0.4 * math.sin(0.1 * math.pi * t)
    return tuple(v * f for v in p.coefficient_vector())


@pytest.fixture(scope="module")
def setup():
    p = load_params()
    tp = trim(7846.4, 85000.0, p)
    x0, u0 = np.array(tp.x), np.array(tp.u)
    # a stabilizing discrete LQR on a finite-difference Jacobian (the open loop is unstable)
    c0 = p.coefficient_vector()
    F = lambda x, u: np.array(derivatives(x, u, c0, p))  # noqa: E731
    A, B = np.zeros((9, 9)), np.zeros((9, 2))
    for i in range(9):
        e = np.zeros(9)
        e[i] = 1e-6 * max(1.0, abs(x0[i]))
        A[:, i] = (F(x0 + e, u0) - F(x0 - e, u0)) / (2 * e[i])
    for i in range(2):
        e = np.zeros(2)
        e[i] = 1e-7
        B[:, i] = (F(x0, u0 + e) - F(x0, u0 - e)) / 2e-7
    Mx = expm(np.block([[A, B], [np.zeros((2, 11))]]) * DT)
    Ad, Bd = Mx[:9, :9], Mx[:9, 9:]
    Q = np.diag([1e-2, 1e-4, 1e3, 1e3, 1e2, 1e-2, 1e-2, 1e-2, 1e-2])
    R = np.diag([1e2, 1e3])
    P = solve_discrete_are(Ad, Bd, Q, R)
    K = np.linalg.solve(R + Bd.T @ P @ Bd, Bd.T @ P @ Ad)

    def command(k, x):
        """Closed-loop-like ZOH command: LQR around trim plus slow deterministic variations."""
        t = k * DT
        u = u0 - K @ (np.asarray(x) - x0)
        return (u[0] + 0.02 * math.sin(0.5 * t) + 0.01 * ((k // 200) % 2),
                u[1] + math.radians(0.3) * math.sin(1.3 * t))

    return p, tp, x0, command


def run_plant(p, x0, command, substeps):
    plant = Plant(p, Uncertainty(), ActuatorLimits(), rate=1 / DT, substeps=substeps)
    plant.reset(x0)
    X = [tuple(x0)]
    for k in range(int(round(T_END / DT))):
        X.append(plant.step(*command(k, plant.x)).x)
    return np.array(X)


@pytest.fixture(scope="module")
def reference(setup):
    """solve_ivp (DOP853, rtol 1e-10) period by period, each with its own ZOH command."""
    p, tp, x0, command = setup
    atol = 1e-12 * np.maximum(1.0, np.abs(x0))
    x = np.array(x0)
    X = [x]
    for k in range(int(round(T_END / DT))):
        u = command(k, x)
        sol = solve_ivp(lambda t, y: derivatives(y, u, eq60(p, t), p), (k * DT, (k + 1) * DT), x,
                        method="DOP853", rtol=1e-10, atol=atol)
        x = sol.y[:, -1]
        X.append(x)
    return np.array(X)


def test_rk4_accuracy_against_solve_ivp(setup, reference, record_property):
    p, tp, x0, command = setup
    err = {n: np.max(np.abs(run_plant(p, x0, command, n) - reference), axis=0) for n in (1, 2)}
    span = np.ptp(reference, axis=0)
    lines = [f"{'state':<9}{'range':>11}{'err N=1':>11}{'err N=2':>11}"]
    lines += [f"{s:<9}{span[i]:11.3e}{err[1][i]:11.2e}{err[2][i]:11.2e}" for i, s in enumerate(STATE_NAMES)]
    print("\nRK4 (100 Hz publish) vs DOP853 rtol 1e-10, 100 s closed loop, eq. 60 on:\n" + "\n".join(lines))
    record_property("rk4_max_error_substeps2", dict(zip(STATE_NAMES, err[2].tolist())))
    # the run exercised the dynamics (uncertainty swings, flexible modes excited)
    assert span[0] > 1.0 and span[7] > 0.1 and span[8] > 0.05
    # required accuracy of the default (2 sub-steps): far below any controller's resolution
    tol = np.array([1e-5, 1e-4, 1e-8, 1e-8, 1e-7, 1e-5, 1e-4, 1e-5, 1e-3])
    assert np.all(err[2] < tol), dict(zip(STATE_NAMES, err[2]))
    # fourth order: halving the step divides the error by about 2^4 = 16
    for i in (0, 1, 3, 7):
        assert 10.0 < err[1][i] / err[2][i] < 25.0, STATE_NAMES[i]


def test_one_period_is_rk4_with_stage_factor():
    """Two RK4 sub-steps written out here, eq. 60 evaluated at each stage time, command held."""
    p = load_params()
    tp = trim(7846.4, 85000.0, p)
    x0 = np.array(tp.x) + np.array([3.0, 10.0, 1e-3, 2e-3, 1e-3, 0.1, 0.2, -0.1, 0.3])
    u = (0.3, math.radians(11.0))
    k0 = 5050  # t = 50.5 s: the factor changes within the period
    plant = Plant(p, rate=100.0, substeps=2)
    plant.reset(x0, step=k0)
    r = plant.step(*u)
    f = lambda t, x: np.array(derivatives(x, u, eq60(p, t), p))  # noqa: E731
    x, h, t = x0.copy(), DT / 2, k0 * DT
    for _ in range(2):
        k1 = f(t, x)
        k2 = f(t + h / 2, x + h / 2 * k1)
        k3 = f(t + h / 2, x + h / 2 * k2)
        k4 = f(t + h, x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t += h
    np.testing.assert_allclose(r.x, x, rtol=1e-13, atol=1e-13)
    assert r.step == k0 + 1 and r.t == (k0 + 1) * DT
    assert r.factor == pytest.approx(1 + 0.4 * math.sin(0.1 * math.pi * r.t), rel=1e-15)


def test_step_result_fields():
    p = load_params()
    tp = trim(7846.4, 85000.0, p)
    plant = Plant(p)
    r0 = plant.reset(tp.x)
    assert r0.step == 0 and r0.t == 0.0 and r0.x == tp.x and r0.factor == 1.0
    assert math.isnan(r0.Phi_applied) and math.isnan(r0.de_applied) and not r0.Phi_clipped
    held = plant.reset(tp.x, held=tp.u)  # a trimmed vehicle: x_0 reports the inputs that held it
    assert (held.Phi_applied, held.de_applied, held.Phi_clipped, held.de_clipped) == (*tp.u, False, False)
    assert held.x == r0.x and held.step == 0
    r1 = plant.step(*tp.u)
    assert (r1.step, r1.t) == (1, 0.01)
    assert (r1.Phi_applied, r1.de_applied, r1.Phi_clipped, r1.de_clipped) == (tp.Phi, tp.delta_e, False, False)
    np.testing.assert_allclose(r1.x, tp.x, rtol=1e-12, atol=1e-12)  # trim stays put
    rho = p.rho0 * math.exp(-(r1.x[1] - p.h0) / p.hs)
    assert r1.qbar == pytest.approx(0.5 * rho * r1.x[0] ** 2, rel=1e-14)
    assert r1.alpha == r1.x[3] - r1.x[2]
    plant.reset(tp.x, step=5000)
    assert plant.t == 50.0
    r = plant.step(*tp.u)
    assert r.t == 5001 * 0.01 and r.step == 5001


def test_clipping_is_applied_and_reported():
    p = load_params()
    tp = trim(7846.4, 85000.0, p)
    a, b = Plant(p), Plant(p)
    a.reset(tp.x)
    b.reset(tp.x)
    ra = a.step(5.0, -1.0)
    rb = b.step(1.5, math.radians(-20.0))
    assert ra.x == rb.x
    assert (ra.Phi_applied, ra.Phi_clipped, ra.de_clipped) == (1.5, True, True)
    assert ra.de_applied == pytest.approx(math.radians(-20.0))


@pytest.mark.parametrize("cmd", [(math.nan, 0.2), (0.3, math.inf)])
def test_non_finite_command_is_never_integrated(cmd):
    tp = trim(7846.4, 85000.0)
    plant = Plant()
    plant.reset(tp.x)
    plant.step(*tp.u)
    before = (plant.k, plant.x)
    with pytest.raises(CommandError, match="non-finite command"):
        plant.step(*cmd)
    assert (plant.k, plant.x) == before


def test_divergence_is_reported():
    plant = Plant()
    plant.reset((1e120, 85000.0, 0, 0.03, 0, 0, 0, 0, 0))  # absurd speed: the step ends in NaN
    with pytest.raises(DivergenceError, match=r"diverged at t = 0.01 s \(step 1\): state \(nan"):
        plant.step(0.3, 0.2)
    assert plant.k == 0 and plant.x[0] == 1e120  # the last finite state is kept
    plant.reset((7846.4, -1.5e7, 0, 0.03, 0, 0, 0, 0, 0), step=7)  # 1e305 times the density: overflow
    with pytest.raises(DivergenceError, match=r"diverged .*t = 0.0[78] s"):
        plant.step(0.3, 0.2)
    with pytest.raises(ValueError, match="outside the model's domain"):
        plant.reset((7846.4, -3e7, 0, 0.03, 0, 0, 0, 0, 0))


def test_bad_construction_and_reset():
    with pytest.raises(ValueError, match="rate"):
        Plant(rate=0.0)
    with pytest.raises(ValueError, match="substeps"):
        Plant(substeps=0)
    plant = Plant()
    with pytest.raises(RuntimeError, match="before Plant.reset"):
        plant.step(0.3, 0.2)
    with pytest.raises(ValueError, match="9 components"):
        plant.reset((1.0, 2.0))
    with pytest.raises(ValueError, match="non-finite"):
        plant.reset((math.nan,) * 9)
    with pytest.raises(ValueError, match="velocity"):
        plant.reset((-1.0,) + (0.0,) * 8)


def test_update_is_python_control_style():
    p = load_params()
    tp = trim(7846.4, 85000.0, p)
    params = {"model": p, "uncertainty": Uncertainty()}
    d = update(55.0, tp.x, tp.u, params)
    assert isinstance(d, np.ndarray) and d.shape == (9,)
    np.testing.assert_allclose(d, derivatives(tp.x, tp.u, eq60(p, 55.0), p), rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(update(10.0, tp.x, tp.u, {}), derivatives(tp.x, tp.u, p.coefficient_vector(), p),
                               atol=1e-12)
    clipped = update(0.0, tp.x, (9.0, 0.2), {"model": p, "limits": ActuatorLimits()})
    np.testing.assert_allclose(clipped, derivatives(tp.x, (1.5, 0.2), p.coefficient_vector(), p), rtol=1e-14)
    # usable as a solve_ivp right-hand side, as python-control's updfcn(t, x, u, params) would be
    sol = solve_ivp(lambda t, x: update(t, x, tp.u, params), (0, 0.5), tp.x, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(sol.y[:, -1], tp.x, rtol=1e-8, atol=1e-7)
