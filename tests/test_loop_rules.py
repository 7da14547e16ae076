"""The loop's rules on their own (no ROS): the array-generic arithmetic (hfv_plant.rules), the
plant's side (hfv_plant.loop) and a channel's side (hfv_control.channel)."""
import math

import numpy as np
import pytest

from hfv_plant.loop import FALLBACK_BLEND, FALLBACK_GAIN, PlantLoop, departure_verdict, is_last
from hfv_plant.plant import Plant
from hfv_plant.rules import ENVELOPE_DEG, clip, diverged, envelope_breach, hold, is_finite, outside_envelope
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


def test_hold_diverged_and_the_actuator_clip_agree_on_floats_and_arrays():
    """The rules the batched engine applies run by run (hfv_control.batch) give, entry by
    entry, what the scalar loop's give: hold (PlantLoop), diverged (Plant.step), the clip
    of ActuatorLimits.apply (its checks aside)."""
    from hfv_plant.actuators import ActuatorLimits

    held = [hold(v, 0.25) for v in VALUES]
    assert held == [(v, False) if math.isfinite(v) else (0.25, True) for v in VALUES]
    applied, refused = hold(np.array(VALUES), np.full(len(VALUES), 0.25))
    assert applied.tolist() == [a for a, _ in held] and refused.tolist() == [r for _, r in held]
    states = [(8000.0,) + (1.0,) * 8, (8000.0,) + (1.0,) * 7 + (math.nan,), (-1.0,) + (1.0,) * 8,
              (0.0,) + (1.0,) * 8, (math.inf,) + (1.0,) * 8, (8000.0, 1e308, 1e308) + (1.0,) * 6,
              (8000.0, math.inf, -math.inf) + (1.0,) * 6]
    want = [False, True, True, True, True, True, True]   # 1e308 + 1e308 overflows the sum: out of the model too
    assert [diverged(x) for x in states] == want
    with np.errstate(over="ignore", invalid="ignore"):
        assert diverged(tuple(np.array(c) for c in zip(*states))).tolist() == want
    lim = ActuatorLimits()
    rng = np.random.default_rng(5)
    Phi, de = rng.uniform(-1, 2, 64), rng.uniform(-0.6, 0.6, 64)
    Phi[:2], de[:2] = (lim.Phi_min, lim.Phi_max), (lim.delta_e_min, lim.delta_e_max)
    got = lim.limit(Phi, de)
    for j in range(64):
        assert tuple(v[j].item() for v in got) == lim.apply(float(Phi[j]), float(de[j]))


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


def test_the_fallback_is_bumpless_then_feeds_back_about_the_trim_of_the_condition_at_the_fault(trimmed):
    """The velocity channel falls back at step 3 of a run off trim: its first command is the
    last one integrated, then u* - K (x_k - x*) plus an offset fading linearly over
    FALLBACK_BLEND s, x*, u* the trim at x_3's (V, h) (computed here by a trim of its own);
    the dead channel's values are ignored, the altitude channel takes its own commands."""
    rate = 100.0
    loop = PlantLoop(Plant(rate=rate), steps=1000)
    loop.reset(trimmed.x, trimmed.u)
    for _ in range(3):
        loop.advance(0.3, trimmed.delta_e)
    x3 = loop.plant.x
    e = loop.fall_back("velocity", "lost")
    assert (e.step, e.kind, e.channel) == (3, "fallback", "velocity") and e.detail.startswith("lost: ")
    tp = trim(x3[0], x3[1])  # independent: a trim of its own at the same condition
    K = FALLBACK_GAIN["velocity"]

    def feedback(x):
        return tp.Phi - sum(k * (x[i] - tp.x[i]) for i, k in enumerate(K))

    offset = 0.3 - feedback(x3)
    blend = round(FALLBACK_BLEND * rate)
    assert abs(offset) > 1e-3  # the blend has something to do
    for k in range(3, 3 + blend + 20):
        x = loop.plant.x
        want = feedback(x) + offset * max(0.0, 1.0 - (k - 3) / blend)
        assert loop.fallback_command("velocity") == pytest.approx(want, rel=1e-12, abs=1e-15), k
        r, ev = loop.advance(math.nan, trimmed.delta_e)  # the dead channel's value is ignored: no fault
        assert ev == [] and r.Phi_applied == pytest.approx(want, rel=1e-12) and r.de_applied == trimmed.delta_e
        if k == 3:
            assert r.Phi_applied == 0.3  # bumpless
    assert loop.faults == 0


def test_the_fallback_stabilises_the_open_loop_unstable_vehicle(trimmed):
    """Eigenvalues of the flexible model closed by both channels' fallback feedback, by central
    differences of the closed-loop vector field f(x, u(x)) itself (so the feedback's signs are
    checked too): all in the left half plane; the open loop has a pole at +1.7 1/s."""
    from hfv_plant.loop import Fallback
    from hfv_plant.model import derivatives
    from hfv_plant.params import load_params

    p = load_params()
    c = p.coefficient_vector()
    x0 = np.array(trimmed.x)
    fbs = [Fallback(ch, 0, u, trimmed.x, u, 100.0, trimmed.x) for ch, u in zip(("velocity", "altitude"), trimmed.u)]

    def closed(x):
        return np.array(derivatives(x, tuple(fb.feedback(x) for fb in fbs), c, p))

    def jacobian(f):
        steps = np.maximum(np.abs(x0) * 1e-6, 1e-7)
        return np.column_stack([(f(x0 + e) - f(x0 - e)) / (2 * e[j]) for j, e in enumerate(np.diag(steps))])

    def open_loop(x):
        return np.array(derivatives(x, trimmed.u, c, p))

    assert np.linalg.eigvals(jacobian(open_loop)).real.max() > 1.0  # the pitch instability
    ev = np.linalg.eigvals(jacobian(closed))
    print("slowest closed-loop pole real part", ev.real.max())
    assert ev.real.max() < -0.05


@pytest.mark.parametrize("uncertainty", [False, True], ids=["nominal", "eq60"])
def test_under_fallback_from_mid_flight_the_vehicle_stays_bounded_for_65_s(uncertainty):
    """The paper's scenario, lost at t = 30 s (in its manoeuvre) and flown to 95 s: both channels
    fallen, or the altitude channel alone (HB flying the velocity). Numbers (2026-12-16): both
    fallen, |h - h_30| <= 274 ft, |V - V_30| <= 11.1 ft/s; at 95 s -148 ft, -3.3 ft/s under eq. 60
    (the nominal trim, a perturbed model), 0.2 ft, 0.0 ft/s nominal. The former rule (hold, then
    the trim command) went 21 600 ft below the controlled run in 20 s."""
    from hfv_control.scenario import load_scenario
    from hfv_control.simulator import simulate

    k0, sc = 3000, load_scenario()
    for channels, h_bound, v_bound in ((("velocity", "altitude"), 300.0, 12.0), (("altitude",), 400.0, None)):
        res = simulate(sc, uncertainty=uncertainty, duration=95.0, fallback={ch: k0 for ch in channels})
        x = res.x[k0:]
        assert len(res.x) == 9501 and not res.diverged, res.diverged
        dh, dV = x[:, 1] - x[0, 1], x[:, 0] - x[0, 0]
        assert np.abs(dh).max() < h_bound, (channels, np.abs(dh).max())
        if v_bound:
            assert np.abs(dV).max() < v_bound and abs(dV[-1]) < 5.0, (channels, np.abs(dV).max())
            assert abs(dh[-1]) < 200.0
        assert np.degrees(np.abs(x[:, 2])).max() < 1.0 and np.degrees(np.abs(x[:, 4])).max() < 1.0
        assert set(res.law_name["altitude"][k0:]) == {"fallback"}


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
    from hfv_control.simulator import default_params, initial_inputs, law_factory, simulate
    from hfv_plant.sensors import measurement

    sc = load_scenario()
    res = simulate(sc, "hb", "hb", duration=0.1, uncertainty=False)
    make = law_factory(sc, "altitude", 0.01)
    runner = ChannelRunner("altitude", make, "hb", last_step=10, swaps=[(0.045, "tbc")],
                           inputs_before=lambda: initial_inputs(sc))
    laws, values = [], []
    for k in range(10):
        x = res.x[k]
        s = PlantState(k, k * 0.01, *x, res.alpha[k], res.qbar[k], res.factor[k],
                       math.nan if k == 0 else res.Phi_applied[k], math.nan if k == 0 else res.de_applied[k],
                       measurement(res.sensed[k], default_params().g))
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


def test_a_state_below_the_atmosphere_s_float_range_has_diverged():
    """h below MIN_ALTITUDE: the density exp(-(h - h0)/hs) of such a state overflows near
    -1.5e7 ft (checked here), so the rule ends the run there, scalar and array alike."""
    import math

    import numpy as np

    from hfv_plant.params import load_params
    from hfv_plant.rules import MIN_ALTITUDE, diverged

    p = load_params()
    assert math.isfinite(math.exp(-(MIN_ALTITUDE - p.h0) / p.hs))
    with pytest.raises(OverflowError):
        math.exp(-(-1.6e7 - p.h0) / p.hs)
    x = [7846.4, 85000.0, 0.0, 0.02, 0.0, 0.0, 0.0, 0.0, 0.0]
    assert not diverged(tuple(x))
    low = tuple(x[:1] + [-1.2e7] + x[2:])
    assert diverged(low)
    arrays = tuple(np.array([a, b]) for a, b in zip(x, low))
    assert diverged(arrays).tolist() == [False, True]
