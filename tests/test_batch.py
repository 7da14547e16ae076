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
from hfv_plant.backend import NUMPY
from hfv_plant.params import UNCERTAIN_COEFFICIENTS, load_params
from hfv_plant.uncertainty import Uncertainty, sine_factor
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


def test_sine_factor_is_one_formula_for_floats_and_arrays():
    """The array build of the generalised factor (phase, onset ramp) is the float build entry by entry."""
    t = np.array([49.99, 50.0, 50.01, 50.5, 51.2, 80.0])
    start, a, w, p, ramp = 50.0, np.linspace(0.0, 0.4, 6), np.linspace(0.1, 1.0, 6), np.linspace(0, 6, 6), 1.0
    got = sine_factor(t, start, a, w, p, ramp)
    want = [sine_factor(float(t[j]), start, float(a[j]), float(w[j]), float(p[j]), ramp) for j in range(6)]
    assert got.tolist() == pytest.approx(want, rel=1e-15) and want[0] == want[1] == 1.0
    assert want[2] == 1.0 + a[2] * math.sin(w[2] * 50.01 + p[2]) * (0.01 ** 2 * (3 - 2 * 0.01))
    assert Uncertainty().factor(50.01) == sine_factor(50.01, 50.0, 0.4, 0.1 * math.pi)


def _independent(seed, start=1.0, ramp=0.5, coefficients=None):
    """An Uncertainty with its own (amplitude, frequency, phase) per coefficient, as a campaign draws it."""
    rng = np.random.default_rng(seed)
    names = UNCERTAIN_COEFFICIENTS if coefficients is None else coefficients
    over = tuple((n, float(rng.uniform(0, 0.4)), float(rng.uniform(0.1, 1.0)), float(rng.uniform(0, 6.28)))
                 for n in names)
    extra = {} if coefficients is None else {"coefficients": frozenset(coefficients)}
    return Uncertainty(start=start, ramp=ramp, overrides=over, **extra)


def test_generalised_uncertainty_factors_equal_the_plants():
    """BatchCoefficients (per-coefficient draws, phase, ramp, subsets, off, common mixed in) gives
    each run the coefficients and the reported factor of the scalar plant's _Coefficients."""
    from hfv_control.batch import BatchCoefficients
    from hfv_plant.plant import _Coefficients

    p = load_params()
    uncs = [_independent(1), _independent(2, coefficients=("CL_0", "CM_alpha", "CD_alpha")),
            Uncertainty(start=1.0, phase=2.0, ramp=0.3, amplitude=0.3, frequency=0.7),
            Uncertainty(start=1.0, coefficients=frozenset({"CD_0", "CL_delta_e"})), Uncertainty.off(),
            Uncertainty(start=1.0, amplitude=0.0)]
    for group in (uncs, uncs[2:4]):          # with and without per-coefficient runs
        batch = BatchCoefficients(p, group)
        scalar = [_Coefficients(p, u) for u in group]
        for t in (0.5, 1.0, 1.1, 1.25, 1.4, 2.0, 7.3):
            c = [np.broadcast_to(v, (len(group),)) for v in batch.at(t)]
            f = np.broadcast_to(batch.factor(t), (len(group),))
            for j, sc in enumerate(scalar):
                assert [float(v[j]) for v in c] == pytest.approx(sc.at(t), rel=1e-14)
                assert float(f[j]) == pytest.approx(sc.factor(t), rel=1e-15)


def _carrying(u: Uncertainty):
    """The paper scenario with ``u`` as its uncertainty (simulate() takes the scenario's)."""
    names = () if u.coefficients == frozenset(UNCERTAIN_COEFFICIENTS) else tuple(sorted(u.coefficients))
    return dataclasses.replace(SC, uncertainty=UncertaintySettings(u.enabled, u.start, u.amplitude, u.frequency,
                                                                   u.phase, u.ramp, names, u.overrides))


def test_campaign_uncertainty_and_plants_equal_scalar_runs():
    """Independent per-coefficient factors with ramp and phase, coefficient subsets, the rigid
    plant built twice (one group by value), both laws and a departing run, in one call."""
    T = 4.0
    rigid = (load_params().rigid(), load_params().rigid())
    rows = [RunSpec(_carrying(_independent(3)), "hb", "hb", duration=T),
            RunSpec(_carrying(_independent(4, coefficients=("CL_alpha", "CM_alpha"))), "tbc", "tbc", duration=T),
            RunSpec(_carrying(_independent(5)), "hb", "hb", plant_params=rigid[0], duration=T),
            RunSpec(_carrying(Uncertainty(start=1.0, phase=2.5, ramp=0.4, frequency=0.9)), "tbc", "tbc",
                    plant_params=rigid[1], duration=T),
            RunSpec(_carrying(Uncertainty(start=1.0, ramp=0.2, amplitude=0.9, frequency=6.0, phase=1.0)), "hb", "hb",
                    gains={"altitude": {"hb": {"gain_set": "paper"}}}, duration=T)]
    out = run_batch(rows)
    for spec, row in zip(rows, out):
        res = simulate(spec.scenario, spec.velocity_law, spec.altitude_law, duration=T, gains=spec.gains,
                       plant_params=spec.plant_params)
        _check(row, res)
    assert out[4]["departure"] is not None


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
