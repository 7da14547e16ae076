"""The batched engine: every run of a batch equals the scalar simulator's run of the same row.

Compared per run: the whole score (score_result of the scalar run: RMS and max errors per
phase, command statistics, total variation, saturation, flexible peaks, the bounded
verdict), the number of states (where the run stopped), the departure verdict and the
last state. Floats to 1e-12 relative: numpy's exp and arcsin differ from libm's in the
last bit (hfv_plant.backend), everything else is the same code.
"""
import dataclasses
import math

import numpy as np
import pytest

from hfv_control.batch import RunSpec, run_batch
from hfv_control.scenario import Initial, Swap, UncertaintySettings, load_scenario
from hfv_control.simulator import simulate
from hfv_plant.backend import NUMPY, SCALAR
from hfv_plant.params import load_params
from hfv_plant.uncertainty import Uncertainty, eq60_factor
from hfv_tools.score import score_result

SC = load_scenario()
REL = 1e-12


def _close(a, b, path):
    if isinstance(a, dict):
        assert set(a) == set(b), path
        for k in a:
            _close(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, float) and isinstance(b, float):
        assert (a != a and b != b) or a == pytest.approx(b, rel=REL, abs=1e-14), f"{path}: {a!r} vs {b!r}"
    else:
        assert a == b, f"{path}: {a!r} vs {b!r}"


def _check(row, res):
    expected = score_result(res)
    for key in ("bag", "metadata", "label"):
        expected.pop(key)
    got = {k: v for k, v in row.items() if k in expected}
    _close(got, expected, "score")
    assert row["states"] == len(res.t)
    scale = np.maximum(np.abs(res.x).max(axis=0), 1e-3)
    assert np.all(np.abs(np.array(row["final_state"]) - res.x[-1]) <= 1e-10 * scale), (row["final_state"], res.x[-1])
    if res.diverged:
        assert row["departure"] is not None and row["departure"]["step"] == len(res.t) - 1
        if row["departure"]["kind"] == "envelope":
            assert row["departure"]["reason"] == res.diverged
    else:
        assert row["departure"] is None


def _scenario(start=2.0, amplitude=0.4, frequency=0.1 * math.pi, V=None, h=None):
    sc = dataclasses.replace(SC, uncertainty=UncertaintySettings(True, start, amplitude, frequency))
    if V is not None:
        sc = dataclasses.replace(sc, initial=Initial(V, h))
    return sc


def test_mixed_batch_equals_scalar_runs():
    """HB and TBC (and a mix across channels), different gains, uncertainty realisations and
    initial trims in one call; one run of the paper's printed altitude gains diverges
    mid-batch while the others fly on."""
    T = 6.0
    rows = [
        (RunSpec(_scenario(), "hb", "hb", duration=T), {}),
        (RunSpec(_scenario(amplitude=0.3, frequency=1.0), "hb", "hb", duration=T,
                 gains={"altitude": {"hb": {"K_h": 2.0, "mu_h": 1.2}}, "velocity": {"hb": {"K_V1": 0.7}}}), {}),
        (RunSpec(_scenario(), "hb", "hb", duration=T, gains={"altitude": {"hb": {"gain_set": "paper"}}}), {}),
        (RunSpec(_scenario(amplitude=0.2, V=8000.0, h=86000.0), "tbc", "tbc", duration=T), {}),
        (RunSpec(_scenario(), "tbc", "tbc", duration=T, gains={"altitude": {"tbc": {"k1": 1.3, "omega_Q": 15.0}}}), {}),
        (RunSpec(_scenario(), "hb", "tbc", duration=T, uncertainty=False), {"uncertainty": False}),
    ]
    out = run_batch([spec for spec, _ in rows])
    diverged = 0
    for (spec, extra), row in zip(rows, out):
        res = simulate(spec.scenario, spec.velocity_law, spec.altitude_law, duration=T, gains=spec.gains, **extra)
        diverged += bool(res.diverged)
        _check(row, res)
    assert diverged == 1 and out[2]["departure"]["t"] < T


def test_rigid_plant_and_uncertainty_objects():
    """Plant data per group (rigid) and an Uncertainty given per run, as simulate() takes them."""
    rigid = load_params().rigid()
    T = 4.0
    sc = _scenario(start=1.0)
    out = run_batch([RunSpec(sc, "hb", "hb", plant_params=rigid, duration=T),
                     RunSpec(sc, "tbc", "tbc", uncertainty=Uncertainty(start=1.0), duration=T)])
    _check(out[0], simulate(sc, "hb", "hb", duration=T, plant_params=rigid))
    _check(out[1], simulate(sc, "tbc", "tbc", duration=T))


def test_eq60_factor_is_one_formula_for_floats_and_arrays():
    t = np.array([10.0, 50.0, 50.01, 75.0])
    start = np.array([50.0, 50.0, 50.0, 80.0])
    got = eq60_factor(t, start, 0.4, 0.1 * math.pi, np.array([True, True, True, True]), NUMPY)
    want = [eq60_factor(float(a), float(b), 0.4, 0.1 * math.pi, True, SCALAR) for a, b in zip(t, start)]
    assert got.tolist() == want
    assert want[2] == 1.0 + 0.4 * math.sin(0.1 * math.pi * 50.01) and want[0] == want[1] == want[3] == 1.0
    assert Uncertainty().factor(50.01) == want[2]


def test_bad_rows_raise_before_any_run():
    with pytest.raises(ValueError, match="swaps"):
        run_batch([RunSpec(dataclasses.replace(SC, swaps=(Swap(1.0, "altitude", "tbc"),)))])
    with pytest.raises(ValueError, match="K_h"):
        run_batch([RunSpec(SC, gains={"altitude": {"hb": {"K_h": -1.0}}}, duration=1.0)])
