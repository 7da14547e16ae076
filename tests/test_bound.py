"""The oracle bound (laws.bound): its LQR against scipy's Riccati solver, its flight on the
nominal scenario, the same rows from simulate() and run_batch(), and the truth it needs."""
import dataclasses

import numpy as np
import pytest
import scipy.linalg

from hfv_sim.batch import RunSpec, run_batch
from hfv_sim.equality import differences
from hfv_control.laws import make_law
from hfv_control.laws.bound import lqr_gains
from hfv_control.scenario import UncertaintySettings, load_scenario
from hfv_sim.simulator import simulate
from hfv_plant.linearize import jacobians_analytic, jacobians_fd_arrays
from hfv_plant.params import UNCERTAIN_COEFFICIENTS, load_params
from hfv_plant.trim import trim
from hfv_plant.uncertainty import Uncertainty, coefficient_table

from hfv_sim.scoring import score_result


SC = load_scenario()
P = load_params()


def test_lqr_gains_equal_scipys_riccati():
    """K = R^-1 B' P with P from scipy.linalg.solve_continuous_are, on a stack of random
    systems and of the vehicle's linearisation with integral states."""
    rng = np.random.default_rng(1)
    A = rng.normal(size=(4, 6, 6))
    B = rng.normal(size=(4, 6, 2))
    xs, us = rng.uniform(0.5, 3.0, 6), rng.uniform(0.5, 2.0, 2)
    tr = trim(7846.4, 85000.0, P)
    Ap, Bp = jacobians_analytic(tr.x, tr.u, P)
    Aa = np.zeros((11, 11))
    Aa[:9, :9], Aa[9, 0], Aa[10, 1] = Ap, 1.0, 1.0
    Ba = np.zeros((11, 2))
    Ba[:9] = Bp
    xv = np.array([2.0, 10.0, 0.0044, 0.0087, 0.0175, 1.0, 10.0, 1.0, 10.0, 10.0, 100.0])
    uv = np.array([0.1, 0.035])
    for As, Bs, x_s, u_s in ((A, B, xs, us), (Aa[None], Ba[None], xv, uv)):
        K = lqr_gains(As, Bs, x_s, u_s)
        for a, b, k in zip(As, Bs, K):
            Q, R = np.diag(1 / x_s ** 2), np.diag(1 / u_s ** 2)
            Pr = scipy.linalg.solve_continuous_are(a, b, Q, R)
            np.testing.assert_allclose(k, np.linalg.solve(R, b.T @ Pr), rtol=1e-6, atol=1e-9 * np.abs(k).max())


def test_array_jacobians_equal_the_analytic_ones():
    tr = trim(8000.0, 86000.0, P, gamma=0.01)
    A, B = jacobians_fd_arrays([np.array([v]) for v in tr.x], [np.array([v]) for v in tr.u],
                               P.coefficient_vector(), P)
    Aa, Ba = jacobians_analytic(tr.x, tr.u, P)
    np.testing.assert_allclose(A[0], Aa, rtol=1e-4, atol=1e-6 * np.abs(Aa).max())
    np.testing.assert_allclose(B[0], Ba, rtol=1e-4, atol=1e-6 * np.abs(Ba).max())


def test_coefficient_table_equals_each_schedules_coefficients():
    uncs = [Uncertainty(start=1.0, overrides=(("c_e", 0.3, 0.5, 1.0), ("CL_0", 0.1, 0.2, 0.0)), ramp=0.5,
                        coefficients=frozenset({"c_e", "CL_0", "CM_alpha"})),
            Uncertainty(start=2.0, phase=1.0), Uncertainty.off()]
    at = coefficient_table(P, uncs)
    for t in (0.5, 1.2, 2.5, 30.0):
        c = np.array(at(t))
        for j, u in enumerate(uncs):
            np.testing.assert_allclose(c[:, j], u.coefficients_at(P, t), rtol=1e-14)


def test_an_oracle_refuses_to_fly_without_the_truth():
    with pytest.raises(ValueError, match="true model"):
        make_law("altitude", "bound", 0.01)


def test_bound_flies_the_nominal_scenario_with_small_errors():
    row = run_batch([RunSpec(SC, "bound", "bound", uncertainty=False, duration=20.0)])[0]
    assert row["departure"] is None and row["bounded"]["ok"]
    assert row["velocity"]["rms_error"]["nominal"] < 0.2      # ft/s, while V_ref climbs 300 ft/s
    assert row["altitude"]["max_abs_error"]["nominal"] < 5.0   # ft, while h_ref climbs 2000 ft


def test_simulate_and_run_batch_give_the_same_rows():
    """Per-coefficient factors from 3 s (so the truth reaches the law), 6 s, two draws in one batch;
    scores under the engines' one equality rule (hfv_sim.equality), final states to 1e-9: the
    design's forward-difference Jacobians (steps 1e-7) amplify the last-bit differences between
    the scalar plant (math) and the batched one (numpy) ~1e7-fold in K (1.5e-11 in the V error's
    RMS, measured: within the rule's 1024 n eps at n = 600)."""
    def draw(seed):
        rng = np.random.default_rng(seed)
        over = tuple((n, float(rng.uniform(0, 0.4)), float(rng.uniform(0.1, 1.0)), float(rng.uniform(0, 6.28)))
                     for n in UNCERTAIN_COEFFICIENTS)
        return dataclasses.replace(SC, uncertainty=UncertaintySettings(True, 3.0, 0.4, 0.3, 0.0, 0.5, (), over))
    rows = [RunSpec(draw(s), "bound", "bound", duration=6.0) for s in (1, 2)]
    for spec, row in zip(rows, run_batch(rows)):
        res = simulate(spec.scenario, "bound", "bound", duration=6.0)
        expected = {k: v for k, v in score_result(res).items() if k not in ("bag", "metadata", "label")}
        assert not differences({k: v for k, v in row.items() if k in expected}, expected, len(res.t))
        scale = np.maximum(np.abs(res.x).max(axis=0), 1e-3)
        assert np.all(np.abs(np.array(row["final_state"]) - res.x[-1]) <= 1e-9 * scale)
        assert row["departure"] is None and not res.diverged


def test_a_runs_row_does_not_depend_on_its_batch_companions():
    """Bit for bit: a campaign's chunking decides which draws share a batch."""
    def draw(seed):
        rng = np.random.default_rng(seed)
        over = tuple((n, float(rng.uniform(0, 0.4)), float(rng.uniform(0.1, 1.0)), float(rng.uniform(0, 6.28)))
                     for n in UNCERTAIN_COEFFICIENTS)
        return dataclasses.replace(SC, uncertainty=UncertaintySettings(True, 1.0, 0.4, 0.3, 0.0, 0.5, (), over))
    alone = run_batch([RunSpec(draw(1), "bound", "bound", duration=3.0)])[0]
    shared = run_batch([RunSpec(draw(s), "bound", "bound", duration=3.0) for s in (1, 2, 3)])[0]
    assert alone["final_state"] == shared["final_state"] and alone["altitude"] == shared["altitude"]
