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


def test_fwnn_structures_are_law_groups():
    """Runs with different FWNN sizes and layouts in one call: each flies as its scalar run;
    one batched law cannot hold two sizes."""
    from hfv_control.laws import law_class

    T = 6.0
    sc = _scenario(start=3.0)
    specs = [RunSpec(sc, "hb", "hb", duration=T, gains={ch: {"hb": g} for ch in ("velocity", "altitude")})
             for g in ({}, {"N": 5}, {"N": 20, "centres": "halton"}, {"N": 20, "centres": "random"})]
    for spec, row in zip(specs, run_batch(specs)):
        _check(row, simulate(spec.scenario, "hb", "hb", duration=T, gains=spec.gains))
    with pytest.raises(ValueError, match="structural gain 'N' differs between runs of one batch"):
        law_class("altitude", "hb").batched(0.01, [{"N": 5}, {"N": 20}])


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


def test_backends_agree_entry_by_entry():
    """The array build of the model, FWNN and gamma_d equals the float build run by run,
    including the branches written as where/clip (inputs outside the FWNN box, a clipped
    arcsin argument), to rounding."""
    from hfv_control.fwnn import FWNN
    from hfv_control.laws.hb import H_RANGE, V_RANGE, _lowpass_gain
    from hfv_control.nominal import NominalModel
    from hfv_plant import model

    rng = np.random.default_rng(3)
    B = 64
    p = load_params()
    x = [rng.uniform(7500, 8500, B), rng.uniform(80000, 90000, B), rng.uniform(-0.05, 0.05, B),
         rng.uniform(-0.02, 0.08, B), rng.uniform(-0.05, 0.05, B), rng.uniform(-2, 2, B), rng.uniform(-5, 5, B),
         rng.uniform(-1, 1, B), rng.uniform(-5, 5, B)]
    u = [rng.uniform(0.1, 0.6, B), rng.uniform(-0.3, 0.3, B)]
    c = [np.full(B, v) * rng.uniform(0.6, 1.4, B) for v in p.coefficient_vector()]
    got = model.ARRAY.derivatives(x, u, c, p)
    for j in range(B):
        want = model.derivatives([float(v[j]) for v in x], [float(v[j]) for v in u], [float(v[j]) for v in c], p)
        assert [float(g[j]) for g in got] == pytest.approx(want, rel=1e-13, abs=1e-13)
    for ranges, n in ((V_RANGE, 1), (H_RANGE, 3)):
        arr, sca = FWNN(ranges, xp=NUMPY), FWNN(ranges)
        lo, hi = np.array(ranges).T
        ins = [rng.uniform(lo[i] - (hi[i] - lo[i]), hi[i] + (hi[i] - lo[i]), B) for i in range(n)]  # half outside
        got = arr.psi_sq(ins)
        assert [float(v) for v in got] == pytest.approx([sca.psi_sq([float(v[j]) for v in ins]) for j in range(B)], rel=1e-13)
    h_jet = (rng.uniform(84000, 86000, B), rng.uniform(-50, 50, B), rng.uniform(-1, 1, B), rng.uniform(-0.1, 0.1, B))
    V_jet = (rng.uniform(7800, 8200, B), rng.uniform(-5, 5, B), rng.uniform(-1, 1, B), rng.uniform(-0.1, 0.1, B))
    href = (rng.uniform(75000, 95000, B), *(rng.uniform(-50, 50, B) for _ in range(4)))
    lim = math.sin(math.radians(5.0))
    gd = NominalModel.gamma_demand(h_jet, V_jet, href, 12.0, lim, NUMPY)
    assert 0 < int(np.sum(gd.clipped)) < B
    for j in range(B):
        want = NominalModel.gamma_demand(*([float(v[j]) for v in jet] for jet in (h_jet, V_jet, href)), 12.0, lim)
        assert bool(gd.clipped[j]) is want.clipped
        assert [float(gd.value[j]), float(gd.d1[j]), float(gd.d2[j]), float(gd.d3[j])] == pytest.approx(
            [want.value, want.d1, want.d2, want.d3], rel=1e-13, abs=1e-300)
    tau = np.array([0.0, 0.5, 2.0])
    assert _lowpass_gain(0.01, tau, NUMPY).tolist() == [_lowpass_gain(0.01, float(v)) for v in tau]
    assert _lowpass_gain(0.01, 0.0) == 1.0 and _lowpass_gain(0.01, 0.5) == 1.0 - math.exp(-0.02)


def test_batch_rules_are_the_scalar_rules_elementwise():
    """Clip and clip flags (ActuatorLimits.apply), refused commands (CommandError),
    divergence (Plant.step's test) and the envelope (simulator._outside_envelope)."""
    from types import SimpleNamespace

    from hfv_control import batch_rules
    from hfv_control.simulator import _outside_envelope
    from hfv_plant.actuators import ActuatorLimits, CommandError

    lim = ActuatorLimits()
    rng = np.random.default_rng(5)
    Phi = np.concatenate([rng.uniform(-1, 2, 50), [np.nan, np.inf, 0.05, 1.5]])
    de = np.concatenate([rng.uniform(-0.6, 0.6, 50), [0.0, 0.0, -np.inf, lim.delta_e_max]])
    Pa, da, Pc, dc = batch_rules.clip_commands(Phi, de, lim)
    refused = batch_rules.command_refused(Phi, de)
    for j in range(len(Phi)):
        try:
            want = lim.apply(float(Phi[j]), float(de[j]))
        except CommandError:
            assert refused[j]
            continue
        assert not refused[j] and (float(Pa[j]), float(da[j]), bool(Pc[j]), bool(dc[j])) == want
    x = [np.array([8000.0, 8000.0, -1.0, 8000.0, np.inf]), *(np.array([1.0, np.nan, 1.0, 1.0, 1.0]),) * 8]
    assert batch_rules.diverged(x).tolist() == [False, True, True, False, True]
    ang = np.radians(rng.uniform(-50, 50, (3, 200)))
    got = batch_rules.outside_envelope(ang[0], ang[1], ang[2])
    for j in range(200):
        state = SimpleNamespace(alpha=float(ang[0, j]), x=(0.0, 0.0, float(ang[1, j]), float(ang[2, j])))
        assert bool(got[j]) is bool(_outside_envelope(state))
