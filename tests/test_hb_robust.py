"""hb_robust (laws/hb_robust.py, this project's extension): HB's altitude law with k scaled by
the ratio margin screen's k_scale, or (ratio: true) the plant's instantaneous C_L^de/c_e."""
import dataclasses
import math

import numpy as np
import pytest

from hfv_control.laws import PlantState, ReferenceSample, law_class, make_law
from hfv_control.laws.base import Truth
from hfv_control.scenario import UncertaintySettings, load_scenario
from hfv_plant.params import UNCERTAIN_COEFFICIENTS, load_params
from hfv_plant.sensors import exact_measurement
from hfv_plant.uncertainty import Uncertainty
from hfv_sim.batch import RunSpec, run_batch
from hfv_sim.equality import differences
from hfv_sim.scoring import score_result
from hfv_sim.simulator import simulate
from hfv_sim.stability import ratio_window

SC = load_scenario()
P = load_params()
X = (7846.4, 85000.0, 0.0, 0.0271, 0.0, 1.45, 0.0, 0.94, 0.0)


def _state(t, unc):
    s = PlantState(int(t * 100), t, *X, 0.0271, 0.0, unc.factor(t), 0.27, 0.215, None)
    return s._replace(measurement=exact_measurement(X, (0.27, 0.215), unc.coefficients_at(P, t), P))


def _k(CLde, ce, V):
    """The synthetic output's gain, written out: C_L^de Iyy / (m V cbar c_e)."""
    return CLde * P.Iyy / (P.m * V * P.cbar * ce)


def test_it_is_hb_with_hbs_tuned_gains_and_k_scaled():
    hb, robust = law_class("altitude", "hb"), law_class("altitude", "hb_robust")
    assert {g: robust.GAINS[g].default for g in hb.GAINS} == {g: hb.GAINS[g].default for g in hb.GAINS}
    law = make_law("altitude", "hb_robust", 0.01, k_scale=1.3)
    m = _state(1.0, Uncertainty.off()).measurement
    _, k = law._model_at(m, 0.27, 0.215, 1.0)
    assert k == pytest.approx(1.3 * _k(P.coefficients["CL_delta_e"], P.coefficients["c_e"], m.V), rel=1e-14)
    plain = simulate(SC, "hb", "hb", uncertainty=False, duration=2.0)
    same = simulate(SC, "hb", "hb_robust", uncertainty=False, duration=2.0,
                    gains={"altitude": {"hb_robust": {"k_scale": 1.0}}})
    np.testing.assert_array_equal(same.x, plain.x)


def test_nominal_flight_is_close_to_hbs():
    """Uncertainty off, the first 10 s of the paper scenario (its first step): altitude error within
    a few tenths of a foot of HB's, velocity error alike."""
    plain = simulate(SC, "hb", "hb", uncertainty=False, duration=10.0)
    robust = simulate(SC, "hb", "hb_robust", uncertainty=False, duration=10.0)
    assert not robust.diverged
    assert np.max(np.abs(robust.h_error - plain.h_error)) < 0.5
    assert np.max(np.abs(robust.V_error - plain.V_error)) < 0.05


def test_the_true_ratio_is_the_plants_at_t():
    """ratio: true: k from the plant's C_L^de and c_e in force at t (Uncertainty.coefficients_at),
    the rest of the model nominal."""
    unc = Uncertainty(start=1.0, amplitude=0.0, overrides=(("CL_delta_e", 0.3, 0.7, 0.4), ("c_e", 0.25, 0.3, 1.1)))
    law = make_law("altitude", "hb_robust", 0.01, truth=Truth(P, unc), ratio="true", k_scale=1.0)
    t = 5.3
    s = _state(t, unc)
    law.step(s, ReferenceSample(530, t, 7846.4, 0, 0, 85000.0, 0, 0, 0, 0))
    c = dict(zip(UNCERTAIN_COEFFICIENTS, unc.coefficients_at(P, t)))
    assert not math.isclose(c["CL_delta_e"] / c["c_e"], P.coefficients["CL_delta_e"] / P.coefficients["c_e"])
    _, k = law._model_at(s.measurement, 0.27, 0.215, t)
    assert k == pytest.approx(_k(c["CL_delta_e"], c["c_e"], s.measurement.V), rel=1e-13)
    assert law.geo.model.ce == P.coefficients["c_e"]   # nothing else of the model moved
    with pytest.raises(ValueError, match="true model"):
        make_law("altitude", "hb_robust", 0.01, ratio="true")
    with pytest.raises(ValueError, match="hb_oracle"):
        make_law("altitude", "hb_robust", 0.01, truth=Truth(P, unc), ratio="true", model="true")
    with pytest.raises(ValueError, match="derivatives: measured"):
        make_law("altitude", "hb_robust", 0.01, derivatives="model")


def test_batch_equals_simulate_on_the_compiled_engine(capsys):
    """Per-coefficient draws from 1 s, default and another k_scale in one batch: every run is the
    simulator's under hfv_sim.equality's rule, and none falls back to the numpy engine."""
    T = 3.0
    rows = []
    for ks, (a, b) in ((1.3, (0.3, 0.2)), (1.4, (0.1, 0.35))):
        unc = UncertaintySettings(True, 1.0, 0.0, 1.0, 0.0, 0.5,
                                  overrides=(("CL_delta_e", a, 0.9, 0.3), ("c_e", b, 0.6, 2.0)))
        rows.append(RunSpec(dataclasses.replace(SC, uncertainty=unc), "hb", "hb_robust",
                            gains={"altitude": {"hb_robust": {"k_scale": ks}}}, duration=T))
    out = run_batch(rows)
    assert "numpy engine" not in capsys.readouterr().err
    for spec, row in zip(rows, out):
        res = simulate(spec.scenario, "hb", "hb_robust", duration=T, gains=spec.gains)
        expected = score_result(res)
        for key in ("bag", "metadata", "label"):
            expected.pop(key)
        assert not differences({k: row[k] for k in expected}, expected, len(res.t))


def test_the_default_k_scale_centres_the_ratio_window():
    """The margin screen (C_L^de alone scaled, frozen, sampled loop at the trim): HB flies ratios
    in a window lopsided below the nominal ratio; hb_robust's default in one centred on it, reaching
    further above it."""
    hb_lo, hb_hi = ratio_window("hb", rel_tol=0.05)
    lo, hi = ratio_window("hb_robust", rel_tol=0.05)
    assert math.sqrt(hb_lo * hb_hi) < 0.8 and hi > 1.2 * hb_hi
    assert math.sqrt(lo * hi) == pytest.approx(1.0, abs=0.1)
