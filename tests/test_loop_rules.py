"""The loop's rules on their own (no ROS): the array-generic arithmetic (hfv_plant.rules), the
plant's side (hfv_plant.loop) and a channel's side (hfv_control.channel)."""
import math

import numpy as np
import pytest

from hfv_plant.loop import PlantLoop, departure_verdict, is_last
from hfv_plant.plant import Plant
from hfv_plant.rules import ENVELOPE_DEG, clip, envelope_breach, is_finite, outside_envelope
from hfv_plant.trim import trim

DEG = math.pi / 180.0
VALUES = [-2.0, -0.5, 0.0, 0.3, 1.5, 7.0, math.inf, -math.inf, math.nan, 1e308]


def test_finite_and_clip_agree_with_math_and_numpy_on_floats_and_arrays():
    assert [bool(is_finite(v)) for v in VALUES] == [math.isfinite(v) for v in VALUES]
    arr = np.array(VALUES)
    assert is_finite(arr).tolist() == np.isfinite(arr).tolist()
    finite = [v for v in VALUES if math.isfinite(v)]
    for v in finite:
        applied, clipped = clip(v, -0.5, 1.5)
        assert applied == min(max(v, -0.5), 1.5) and clipped == (not -0.5 <= v <= 1.5)
        assert isinstance(applied, float)
    applied, clipped = clip(np.array(finite), -0.5, 1.5)
    assert applied.tolist() == np.clip(finite, -0.5, 1.5).tolist()
    assert clipped.tolist() == [not -0.5 <= v <= 1.5 for v in finite]


def test_envelope_test_and_its_verdict_at_the_limits():
    for name, limit in ENVELOPE_DEG.items():
        for deg, out in ((limit * 0.999, False), (limit * 1.001, True), (-limit * 1.001, True)):
            args = {"alpha": 0.0, "gamma": 0.0, "theta": 0.0, name: deg * DEG}
            assert bool(outside_envelope(**args)) is out
            assert bool(envelope_breach(**args)) is out
            if out:
                assert envelope_breach(**args).startswith(f"|{name}| = ")
    grid = np.linspace(-50, 50, 101) * DEG
    z = np.zeros_like(grid)
    assert outside_envelope(grid, z, z).tolist() == (np.abs(np.degrees(grid)) > 30.0).tolist()
    assert is_last(10, 0.0, 0.0, 0.0, 10) and not is_last(9, 0.0, 0.0, 0.0, 10)
    assert is_last(3, 31 * DEG, 0.0, 0.0, 10)


@pytest.fixture(scope="module")
def trimmed():
    return trim(7846.4, 85000.0)


def test_a_non_finite_or_missing_command_holds_the_last_good_one_and_a_bad_one_is_reported(trimmed):
    loop = PlantLoop(Plant(), steps=10)
    r0 = loop.reset(trimmed.x, trimmed.u)
    assert (r0.Phi_applied, r0.de_applied) == trimmed.u
    r1, ev = loop.advance(0.3, trimmed.delta_e, ("a", "b"))
    assert ev == [] and r1.Phi_applied == 0.3
    r2, ev = loop.advance(math.nan, trimmed.delta_e, ("a", "b"))
    assert r2.Phi_applied == 0.3 and [(e.step, e.kind, e.channel) for e in ev] == [(1, "fault", "velocity")]
    assert "from law 'a' for step 1" in ev[0].detail and "holding the last good command 0.3" in ev[0].detail
    r3, ev = loop.advance(None, None)  # nothing arrived: hold both, no fault
    assert ev == [] and (r3.Phi_applied, r3.de_applied) == (0.3, trimmed.delta_e)
    # the held command is integrated as if it had been sent again: same state as a plain Plant
    ref = Plant()
    ref.reset(trimmed.x, held=trimmed.u)
    for u in ((0.3, trimmed.delta_e),) * 3:
        x = ref.step(*u).x
    assert r3.x == x and loop.faults == 1 and not loop.over


def test_the_run_ends_at_step_n_or_at_the_first_state_outside_the_envelope(trimmed):
    loop = PlantLoop(Plant(), steps=2)
    loop.reset(trimmed.x, trimmed.u)
    loop.advance(*trimmed.u)
    r, ev = loop.advance(*trimmed.u)
    assert r.step == 2 and loop.over and not loop.verdict and ev == []
    assert loop.advance(*trimmed.u) == (None, [])
    # a full-down elevator pitches the vehicle out of the envelope; the departing state is the last
    loop = PlantLoop(Plant(), steps=10_000)
    loop.reset(trimmed.x, trimmed.u)
    while not loop.over:
        r, ev = loop.advance(trimmed.Phi, -20 * DEG)
    assert bool(outside_envelope(r.alpha, r.x[2], r.x[3])) and ev[-1].kind == "departure"
    assert ev[-1].step == r.step and loop.verdict == departure_verdict(r) == ev[-1].detail
    assert loop.verdict.startswith(f"the vehicle left the model's envelope at t = {r.t:.6g} s (step {r.step}): |")


def test_channel_runner_swaps_at_the_first_step_with_t_at_least_T_bumplessly():
    from hfv_control.channel import ChannelRunner
    from hfv_control.laws import PlantState, ReferenceSample
    from hfv_control.scenario import load_scenario
    from hfv_control.simulator import initial_inputs, law_factory, simulate

    sc = load_scenario()
    res = simulate(sc, "hb", "hb", duration=0.1, uncertainty=False)
    make = law_factory(sc, "altitude", 0.01)
    runner = ChannelRunner("altitude", make, "hb", last_step=10, swaps=[(0.045, "tbc")],
                           inputs_before=lambda: initial_inputs(sc))
    laws, values = [], []
    for k in range(10):
        x = res.x[k]
        s = PlantState(k, k * 0.01, *x, res.alpha[k], res.qbar[k], res.factor[k],
                       math.nan if k == 0 else res.Phi_applied[k], math.nan if k == 0 else res.de_applied[k])
        r = ReferenceSample(k, k * 0.01, *res.ref[k])
        out = runner.step(s, r)
        laws.append(out.law)
        values.append(out.command.value)
        if out.switch is not None:
            switch = out.switch
    assert laws == ["hb"] * 5 + ["tbc"] * 5  # t_5 = 0.05 s is the first t_k >= 0.045 s
    assert values[:5] == res.command["altitude"][:5].tolist()  # NaN inputs at step 0 -> the trim's
    assert switch.step == 5 and switch.command_before == values[4] and switch.command_after == values[5]
    assert abs(values[5] - values[4]) <= 1e-12 * max(1.0, abs(values[4]))
    last = PlantState(10, 0.1, *res.x[10], res.alpha[10], res.qbar[10], res.factor[10], 0.0, 0.0)
    assert runner.step(last, ReferenceSample(10, 0.1, *res.ref[10])) is None  # x_N gets no command
    with pytest.raises(ValueError, match="unknown altitude law 'nosuch'"):
        runner.request("nosuch")
