"""The batched engine: every run of a batch equals the scalar simulator's run of the same row.

Compared per run: the whole score (score_result of the scalar run: RMS and max errors per
phase, command statistics and counts, total variation, saturation, flexible peaks, the
bounded verdict), the number of states (where the run stopped), the departure verdict's
text, the number of faults (refused non-finite commands) and the last state. The laws
that misbehave on purpose (NaN, a diverging kick) are tests/ros/faulty_laws.py's, the
ones the graph tests fly. Numbers under the one equality rule (hfv_sim.equality): numpy's
exp and arcsin differ from libm's in the last bit (hfv_plant.backend), everything else is the
same code.
"""
import dataclasses
import math
import re

import numpy as np
import pytest

from hfv_sim.batch import ENGINES, RunSpec, run_batch
from hfv_sim.equality import differences, same
from hfv_control.scenario import Initial, Swap, UncertaintySettings, load_scenario
from hfv_sim.simulator import simulate
from hfv_plant.actuators import ActuatorLimits
from hfv_plant.backend import NUMPY, SCALAR
from hfv_plant.params import UNCERTAIN_COEFFICIENTS, load_params
from hfv_plant.uncertainty import GridFactors, Uncertainty, onset_ramp, sine_factor
from hfv_sim.scoring import score_result

SC = load_scenario()


def _check(row, res):
    """The batch's row is the scalar run's under the one equality rule (hfv_sim.equality)."""
    expected = score_result(res)
    for key in ("bag", "metadata", "label"):
        expected.pop(key)
    got = {k: v for k, v in row.items() if k in expected}
    steps = len(res.t)
    diff = differences(got, expected, steps)
    assert not diff, diff
    assert row["states"] == len(res.t)
    assert same(row["final_state"], tuple(float(v) for v in res.x[-1]), steps), (row["final_state"], res.x[-1])
    assert row["events"].get("fault", 0) == res.faults
    if res.diverged:
        assert row["departure"] is not None and row["departure"]["step"] == len(res.t) - 1
        assert same(row["departure"]["reason"], res.diverged, steps), (row["departure"]["reason"], res.diverged)
    else:
        assert row["departure"] is None


def _scenario(start=2.0, amplitude=0.4, frequency=0.1 * math.pi, V=None, h=None):
    sc = dataclasses.replace(SC, uncertainty=UncertaintySettings(True, start, amplitude, frequency))
    if V is not None:
        sc = dataclasses.replace(sc, initial=Initial(V, h))
    return sc


@pytest.mark.parametrize("engine", ENGINES)
def test_mixed_batch_equals_scalar_runs(faulty_laws, engine):
    """HB and TBC (and a mix across channels), different gains, uncertainty realisations and
    initial trims in one call; one run of the paper's printed altitude gains diverges
    mid-batch while the others fly on; on both engines (numpy: the compiled one's fallback)."""
    T = 6.0
    rows = [
        (RunSpec(_scenario(), "hb", "hb", duration=T), {}),
        (RunSpec(_scenario(amplitude=0.3, frequency=1.0), "hb", "hb", duration=T,
                 gains={"altitude": {"hb": {"K_h": 2.0, "mu_h": 1.2}}, "velocity": {"hb": {"K_V1": 0.7}}}), {}),
        (RunSpec(_scenario(), "hb", "hb", duration=T, gains={"altitude": {"hb": {"gain_set": "paper"}}}), {}),
        (RunSpec(_scenario(amplitude=0.2, V=8000.0, h=86000.0), "tbc", "tbc", duration=T), {}),
        (RunSpec(_scenario(), "tbc", "tbc", duration=T, gains={"altitude": {"tbc": {"k1": 1.3, "omega_Q": 15.0}}}), {}),
        (RunSpec(_scenario(), "hb", "tbc", duration=T, uncertainty=False), {"uncertainty": False}),
        # NaN at a chosen step (two steps in one batched law group): held, counted, flown on
        (RunSpec(_scenario(), "nan_tbc", "tbc", duration=T, gains={"velocity": {"nan_tbc": {"nan_step": 120}}}), {}),
        (RunSpec(_scenario(), "nan_tbc", "hb", duration=T,
                 gains={"velocity": {"nan_tbc": {"nan_step": 0, "k_P": 1.2}}}), {}),
    ]
    out = run_batch([spec for spec, _ in rows], engine=engine)
    diverged = 0
    for (spec, extra), row in zip(rows, out):
        res = simulate(spec.scenario, spec.velocity_law, spec.altitude_law, duration=T, gains=spec.gains, **extra)
        diverged += bool(res.diverged)
        _check(row, res)
    assert diverged == 1 and out[2]["departure"]["kind"] == "envelope" and out[2]["departure"]["t"] < T
    assert out[2]["departure"]["reason"].startswith("the vehicle left the model's envelope at t = ")
    n = round(T * SC.rate) + 1
    for row in out[-2:]:   # the NaN runs fly to the end; the NaN is in the score's command, not in the state
        assert row["events"] == {"switch": 0, "fault": 1} and row["departure"] is None and row["states"] == n
        assert row["throttle"]["count"] == n - 1 and np.all(np.isfinite(row["final_state"]))
    assert all("fault" not in row["events"] for row in out[:-2]) and out[2]["events"]["departure"] == 1


def test_a_run_that_diverges_ends_at_its_last_finite_state_while_the_others_fly_on(faulty_laws):
    """Under unlimited limits a -1e12 throttle command overflows the plant in one step: the
    run's last state is x_k, its command u_k counts (simulate keeps it), its verdict is
    Plant.step's; its batch-mates (same law group, kick never due; TBC) fly to the end."""
    T = 1.0
    sc = dataclasses.replace(_scenario(start=0.5), limits=ActuatorLimits.unlimited())
    rows = [RunSpec(sc, "kick_tbc", "tbc", duration=T, gains={"velocity": {"kick_tbc": {"kick_step": 40}}}),
            RunSpec(sc, "kick_tbc", "tbc", duration=T, gains={"velocity": {"kick_tbc": {"kick_step": 1e6}}}),
            RunSpec(sc, "tbc", "hb", duration=T)]
    out = run_batch(rows)
    for spec, row in zip(rows, out):
        _check(row, simulate(sc, spec.velocity_law, spec.altitude_law, duration=T, gains=spec.gains))
    d = out[0]["departure"]
    assert d["kind"] == "diverged" and d["step"] == 40 and out[0]["states"] == 41 and out[0]["throttle"]["count"] == 41
    assert d["reason"].startswith("the vehicle diverged between t = 0.4 s and 0.41 s (step 40 -> 41)")
    assert [row["departure"] for row in out[1:]] == [None, None] and [row["states"] for row in out[1:]] == [101, 101]


def test_fwnn_structures_are_law_groups():
    """Runs with different FWNN sizes and layouts in one call: each flies as its scalar run;
    one batched law cannot hold two sizes. At the hand-set gains (gain set untuned)."""
    from hfv_control.laws import law_class

    T = 6.0
    sc = _scenario(start=3.0)
    specs = [RunSpec(sc, "hb", "hb", duration=T, gains={ch: {"hb": g} for ch in ("velocity", "altitude")})
             for g in ({"gain_set": "untuned"}, {"N": 5, "gain_set": "untuned"},
                       {"N": 20, "centres": "halton", "gain_set": "untuned"},
                       {"N": 20, "centres": "random", "gain_set": "untuned"})]
    for spec, row in zip(specs, run_batch(specs, engine="numpy")):   # grouping is the engines' common code;
        _check(row, simulate(spec.scenario, "hb", "hb", duration=T, gains=spec.gains))   # numpy: no compilations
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


def test_sine_factor_is_one_formula_for_floats_and_arrays():
    """The array build of the generalised factor (phase, onset ramp) is the float build entry by entry."""
    t = np.array([49.99, 50.0, 50.01, 50.5, 51.2, 80.0])
    start, a, w, p, ramp = 50.0, np.linspace(0.0, 0.4, 6), np.linspace(0.1, 1.0, 6), np.linspace(0, 6, 6), 1.0
    got = sine_factor(t, start, a, w, p, ramp)
    want = [sine_factor(float(t[j]), start, float(a[j]), float(w[j]), float(p[j]), ramp) for j in range(6)]
    assert got.tolist() == pytest.approx(want, rel=1e-15) and want[0] == want[1] == 1.0
    assert want[2] == 1.0 + a[2] * math.sin(w[2] * 50.01 + p[2]) * (0.01 ** 2 * (3 - 2 * 0.01))
    assert Uncertainty().factor(50.01) == sine_factor(50.01, 50.0, 0.4, 0.1 * math.pi)


def _stage_times(t0, dt, substeps):
    """The times hfv_plant.model's rk4_period asks its coefficients at, in its order and arithmetic."""
    h = dt / substeps
    for i in range(substeps):
        t = t0 + i * h
        yield from (t, t + 0.5 * h, t + h)


@pytest.mark.parametrize("span", [1, 16])
def test_grid_factors_equal_sine_factor_at_the_stage_times(span):
    """The batch's angle-addition path equals sine_factor at every RK4 stage time of 100 s
    (two sub-steps, per-coefficient sines, a ramped onset; to 1e-13, the float rounding of
    w t + p at t ~ 100 s being ~1e-14), also at times off the grid and going back in time."""
    rng = np.random.default_rng(7)
    B = 8
    a, w, p = rng.uniform(0, 0.4, (27, B)), rng.uniform(0.05, 1.0, (27, B)), rng.uniform(0, 6.3, (27, B))
    start, ramp = rng.uniform(40.0, 60.0, B), np.where(np.arange(B) % 2, 2.0, 0.0)
    dt, substeps = 0.01, 2
    grid = GridFactors(start, a, w, p, ramp, 0.5 * dt / substeps, 2 * substeps, span=span)
    worst = 0.0
    for k in range(10000):
        for t in _stage_times(k * dt, dt, substeps):
            f = grid.at(t)
            if k % 3 == 0 or 4000 < k < 4300:      # all of the onsets and ramps, a third elsewhere
                want = sine_factor(t, start, a, w, p, ramp)
                worst = max(worst, float(np.max(np.abs(f - want))))
                assert np.all(f[:, onset_ramp(t, start, ramp) == 0.0] == 1.0)   # before a run's onset: exactly 1
    assert worst < 1e-13
    for t in (73.4567, 12.0, 99.99, 99.9925):   # off the grid, backwards, then on it again
        assert np.max(np.abs(grid.at(t) - sine_factor(t, start, a, w, p, ramp))) < 1e-13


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
    from hfv_sim.batch import BatchCoefficients
    from hfv_plant.plant import _Coefficients

    p = load_params()
    uncs = [_independent(1), _independent(2, coefficients=("CL_0", "CM_alpha", "CD_alpha")),
            Uncertainty(start=1.0, phase=2.0, ramp=0.3, amplitude=0.3, frequency=0.7),
            Uncertainty(start=1.0, coefficients=frozenset({"CD_0", "CL_delta_e"})), Uncertainty.off(),
            Uncertainty(start=1.0, amplitude=0.0)]
    for group in (uncs, uncs[2:4]):          # with and without per-coefficient runs
        batch = BatchCoefficients(p, group, 1.0 / SC.rate, SC.substeps)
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
    plant built twice (one group by value), both laws under both readings of their rates and
    a departing run, in one call. (HB measured under draw 3 departs at 3.6 s, and its score
    then differs by 3e-12 relative: rounding amplified by the departure; it flies the model
    reading here, as the row did before the measured reading became the default.)"""
    T = 4.0
    rigid = (load_params().rigid(), load_params().rigid())
    model = {"altitude": {"hb": {"derivatives": "model"}}}
    rows = [RunSpec(_carrying(_independent(3)), "hb", "hb", gains=model, duration=T),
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


def test_both_readings_of_the_rates_in_one_batch_equal_scalar_runs():
    """The altitude laws' measured reading (the sensors' readings computed on arrays) and the
    model's, side by side (structural: two law groups per law), under per-coefficient factors
    and eq. 60, flexible and rigid plants; runs with sensor errors of their own (noise and
    bias, seeds, one sensor) beside exact ones. A noisy loop amplifies the last-bit
    differences more: a nominal-phase velocity RMS of 0.0136 ft/s, a difference of states near
    8000 ft/s, differed by 1.1e-11 relative (TBC, 0.1x TYPICAL_ERRORS), within the rule."""
    from hfv_plant.sensors import TYPICAL_ERRORS, SensorConfig
    T = 6.0
    rigid = load_params().rigid()
    rows = [RunSpec(_carrying(_independent(seed)), law, law, duration=T, plant_params=params,
                    gains={"altitude": {law: {"derivatives": reading}}})
            for seed, law, reading, params in [   # draws under which every run stays bounded
                (4, "hb", "measured", None), (5, "hb", "model", None), (7, "tbc", "measured", None),
                (4, "tbc", "model", None), (5, "hb", "measured", rigid), (7, "tbc", "measured", rigid)]]
    rows.append(RunSpec(SC, "hb", "hb", duration=T))
    for seed, cfg in ((1, SensorConfig(TYPICAL_ERRORS, seed=1).scaled(0.1)), (2, SensorConfig(TYPICAL_ERRORS, seed=2)),
                      (3, SensorConfig({"a_n": {"bias": 0.01}, "Q": {"noise": 1e-4}}, seed=3))):
        for law in ("hb", "tbc"):
            rows.append(RunSpec(dataclasses.replace(_carrying(_independent(4 + seed % 2)), sensors=cfg), law, law,
                                duration=T))
    out = run_batch(rows)
    for spec, row in zip(rows, out):
        res = simulate(spec.scenario, spec.velocity_law, spec.altitude_law, duration=T, gains=spec.gains,
                       plant_params=spec.plant_params)
        _check(row, res)
    assert all(row["departure"] is None for row in out)
    # the noise reaches the commands (the noisy rows differ from the same rows noise-free)
    clean = run_batch([RunSpec(dataclasses.replace(r.scenario, sensors=SensorConfig()), r.velocity_law,
                               r.altitude_law, duration=T) for r in rows[-6:]])
    assert all(a["final_state"] != b["final_state"] for a, b in zip(out[-6:], clean))


def test_observer_bandwidths_and_notch_dampings_mixed_in_one_call_equal_scalar_runs():
    """omega_d and notch_zeta build a measured reading's estimator constants (per_batch gains):
    runs that differ in them are law groups of their own, in one run_batch call (a call with
    them mixed used to raise, and a campaign chunk then flew run by run on the scalar engine)."""
    T = 4.0
    rows = [RunSpec(_carrying(_independent(4)), law, law, duration=T,
                    gains={"altitude": {law: {"omega_d": omega, "notch_zeta": zeta}}})
            for law in ("hb", "tbc") for omega, zeta in ((10.0, None), (5.0, None), (20.0, None), (10.0, 0.3))]
    for r in rows:
        g = r.gains["altitude"][r.altitude_law]
        if g["notch_zeta"] is None:
            del g["notch_zeta"]
    out = run_batch(rows, engine="numpy")   # the grouping is both engines'; numpy: eight law groups, no compilation
    for spec, row in zip(rows, out):
        _check(row, simulate(spec.scenario, spec.velocity_law, spec.altitude_law, duration=T, gains=spec.gains))
    assert len({row["final_state"] for row in out}) == len(rows)   # every setting flew its own run


def test_runs_that_end_are_compacted_away_while_the_others_fly_on(faulty_laws, monkeypatch):
    """On both engines, runs ending at different steps (diverging at once, kicks that diverge, one that leaves
    the envelope, before the first score flush and between the first and the second): at each
    flush the batch drops them from its arrays (laws rebuilt on the kept runs with their
    states, a law group that lost all its runs gone, per-coefficient factors), and every run,
    ended or not, still equals its scalar run; a fault after the compactions is counted for
    the right run; a channel's group that is not contiguous after sorting (tbc/hb among hb/*
    and tbc/*) flies on index arrays. Unlimited limits: the kicks are not clipped. The altitude
    laws on the model's rates: a run diverging on the measured rates with unlimited actuators
    amplifies last-bit differences past 1e-10 (also at B = 1, without compaction), which
    test_both_readings_of_the_rates_in_one_batch_equal_scalar_runs covers on bounded runs."""
    from hfv_sim import batch

    T = 9.0
    widths = []
    compact = batch._Flight._compact

    def spy(self):
        before = len(self.alive)
        keep = compact(self)
        widths.append((before, len(keep)))
        return keep

    monkeypatch.setattr(batch._Flight, "_compact", spy)
    unlimited = lambda sc: dataclasses.replace(sc, limits=ActuatorLimits.unlimited())  # noqa: E731
    sc = unlimited(_scenario())
    drawn = lambda seed: unlimited(_carrying(_independent(seed, start=2.0)))  # noqa: E731
    kick = lambda step, size=1e12: {"velocity": {"kick_tbc": {"kick_step": step, "kick": size}}}  # noqa: E731
    rows = [RunSpec(drawn(11), "hb", "hb", duration=T),
            RunSpec(sc, "hb", "hb", duration=T, gains={"altitude": {"hb": {"gain_set": "paper"}}}),
            RunSpec(sc, "kick_tbc", "tbc", duration=T, gains=kick(130)),
            RunSpec(sc, "kick_tbc", "tbc", duration=T, gains=kick(300)),
            RunSpec(sc, "kick_tbc", "tbc", duration=T, gains=kick(350, 2e5)),
            RunSpec(sc, "kick_tbc", "hb", duration=T, gains=kick(420)),
            RunSpec(drawn(12), "tbc", "tbc", duration=T),
            RunSpec(drawn(13), "tbc", "hb", duration=T),
            RunSpec(unlimited(_scenario(V=8000.0, h=86000.0)), "tbc", "tbc", duration=T),   # its own references
            RunSpec(sc, "nan_tbc", "tbc", duration=T, gains={"velocity": {"nan_tbc": {"nan_step": 700}}})]
    rows = [dataclasses.replace(r, gains={**(r.gains or {}), "altitude": {r.altitude_law: {
        **(r.gains or {}).get("altitude", {}).get(r.altitude_law, {}), "derivatives": "model"}}}) for r in rows]
    out = run_batch(rows, engine="numpy")     # the numpy engine compacts; the compiled one skips ended runs
    compiled = run_batch(rows)
    for spec, row, row_c in zip(rows, out, compiled):
        res = simulate(spec.scenario, spec.velocity_law, spec.altitude_law, duration=T, gains=spec.gains)
        _check(row, res)
        _check(row_c, res)
    ended = [row["departure"]["step"] for row in out if row["departure"]]
    assert {row["departure"]["kind"] for row in out if row["departure"]} == {"diverged", "envelope"}
    expected, width = [], len(rows)
    for flush in (255, 511, 767):      # a run that ended at step <= k is dropped at the flush after step k
        dead = sum(step <= flush for step in ended) - (len(rows) - width)
        if dead:
            expected.append((width, width - dead))
            width -= dead
    assert widths == expected and len(widths) == 2 and min(ended) < 256 < max(ended) < 512
    assert out[-1]["events"]["fault"] == 1 and out[-1]["departure"] is None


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
