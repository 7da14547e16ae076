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
    """The rules the batched engine applies run by run (hfv_sim.batch) give, entry by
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


def test_the_fallback_is_bumpless_then_feeds_back_with_integral_action_about_the_trim_at_the_fault(trimmed):
    """The velocity channel falls back at step 3 of a run off trim: its first command is the
    last one integrated, then u* - K (x_k - x*) - Ki z_k plus an offset fading linearly over
    FALLBACK_BLEND s, x*, u* the trim at x_3's (V, h) (a trim of its own here), z_k the
    integral of V - V* (tests/fallback_reference.py, written from docs/faults.md); a step asked
    twice gets the same command; the dead channel's values are ignored, the altitude channel
    takes its own commands."""
    from fallback_reference import fallback_commands

    rate = 100.0
    loop = PlantLoop(Plant(rate=rate), steps=1000)
    loop.reset(trimmed.x, trimmed.u)
    for _ in range(3):
        loop.advance(0.3, trimmed.delta_e)
    e = loop.fall_back("velocity", "lost")
    assert (e.step, e.kind, e.channel) == (3, "fallback", "velocity") and e.detail.startswith("lost: ")
    states, got = [], []
    lim = loop.plant.limits
    for k in range(3, 3 + round(FALLBACK_BLEND * rate) + 100):  # the elevator at trim: pitch diverges slowly
        states.append(loop.plant.x)
        got.append(loop.fallback_command("velocity"))
        assert loop.fallback_command("velocity") == got[-1]   # asked again: the same
        r, ev = loop.advance(math.nan, trimmed.delta_e)  # the dead channel's value is ignored: no fault
        assert ev == [] and r.Phi_applied == min(max(got[-1], lim.Phi_min), lim.Phi_max)
        assert r.de_applied == trimmed.delta_e
    tp = trim(states[0][0], states[0][1])
    want = fallback_commands(states, tp.x, tp.Phi, FALLBACK_GAIN["velocity"], 0, 0.3,
                             round(FALLBACK_BLEND * rate), 1 / rate, (lim.Phi_min, lim.Phi_max))
    assert got[0] == 0.3  # bumpless
    assert got == pytest.approx(want, rel=1e-12, abs=1e-15)
    assert abs(loop.fallbacks["velocity"].z) > 1e-3  # the integral has something to do
    assert loop.faults == 0


def test_the_fallback_integral_stops_while_its_command_is_beyond_a_limit_and_pushed_further():
    """Anti-windup: a command above the upper limit whose error asks for more adds nothing to
    z; an error asking for less still integrates."""
    from hfv_plant.loop import Fallback

    x_trim = (7846.4, 85000.0, 0.0, 0.02, 0.0)
    fb = Fallback("velocity", 0, 2.0, x_trim, 2.0, 100.0, x_trim, limits=(0.05, 1.5))
    slow = (7846.4 - 1.0,) + x_trim[1:]    # V below V*: the integral asks for more throttle
    fast = (7846.4 + 1.0,) + x_trim[1:]
    for k in range(3):
        assert fb.command(k, slow) > 1.5
    assert fb.z == 0.0
    fb.command(3, fast)
    fb.command(4, fast)
    assert fb.z == pytest.approx(0.01)   # step 3's error, 1 ft/s for 0.01 s
    with pytest.raises(ValueError, match="asked for step 9 after step 4"):
        fb.command(9, fast)


@pytest.fixture(scope="module")
def perturbed_trims():
    """(coefficient vector, params, trim at the paper's V, h) of the nominal model and of eq.
    60's extreme factors 0.6 and 1.4 on every coefficient."""
    import dataclasses

    from hfv_plant.params import load_params

    p0 = load_params()
    out = {}
    for f in (0.6, 1.0, 1.4):
        p = dataclasses.replace(p0, coefficients={k: v * f for k, v in p0.coefficients.items()})
        out[f] = (p.coefficient_vector(), p, trim(7846.4, 85000.0, params=p))
    return out


def test_the_fallback_stabilises_the_open_loop_unstable_vehicle_nominal_and_at_eq60_s_extremes(trimmed, perturbed_trims):
    """Eigenvalues of the flexible model closed by both channels' fallback (state feedback and
    the two integrals, about the nominal trim), at the equilibrium the integrals reach on the
    nominal model and on eq. 60's extreme factors 0.6 and 1.4: by central differences of the
    closed-loop vector field (f(x, u(x, z)), z' = the held errors) itself, so the feedback's
    signs are checked too. All in the left half plane; the open loop has a pole at +1.7 1/s."""
    from hfv_plant.loop import FALLBACK_HELD, Fallback
    from hfv_plant.model import derivatives

    fbs = [Fallback(ch, 0, u, trimmed.x, u, 100.0, trimmed.x) for ch, u in zip(("velocity", "altitude"), trimmed.u)]
    slowest = {}
    for f, (c, p, tp) in perturbed_trims.items():
        # the integrals' equilibrium: feedback(x_p, z) = u_p on each channel
        z_eq = [(fb.feedback(tp.x) - u) / fb.integral_gain for fb, u in zip(fbs, tp.u)]
        y0 = np.array(list(tp.x) + z_eq)

        def closed(y):
            x, z = y[:9], y[9:]
            u = tuple(fb.feedback(x, zi) for fb, zi in zip(fbs, z))
            return np.array(list(derivatives(x, u, c, p)) + [x[FALLBACK_HELD[fb.channel]] - fb.x_trim[fb.held]
                                                             for fb in fbs])

        assert np.abs(closed(y0)).max() < 1e-6 * np.abs(y0).max()   # an equilibrium indeed
        steps = np.maximum(np.abs(y0) * 1e-6, 1e-7)
        J = np.column_stack([(closed(y0 + e) - closed(y0 - e)) / (2 * e[j]) for j, e in enumerate(np.diag(steps))])
        slowest[f] = np.linalg.eigvals(J).real.max()
        if f == 1.0:
            def open_loop(x):
                return np.array(derivatives(x, tp.u, c, p))
            x0 = np.array(tp.x)
            s = np.maximum(np.abs(x0) * 1e-6, 1e-7)
            Jo = np.column_stack([(open_loop(x0 + e) - open_loop(x0 - e)) / (2 * e[j]) for j, e in enumerate(np.diag(s))])
            assert np.linalg.eigvals(Jo).real.max() > 1.0  # the pitch instability
    print("slowest closed-loop pole real part per eq. 60 factor", slowest)
    assert max(slowest.values()) < -0.05, slowest


#: The fallback's bound (docs/faults.md): lost at 30 s in the paper's scenario under eq. 60,
#: flown to 100 s, the fallen channel's held state over the last 20 s (one period of eq. 60's
#: sine): its mean (the offset, which the integral removes) and its largest excursion from
#: its value at the fault
MEAN_BOUND = {"h": 15.0, "V": 0.5}
SWING_BOUND = {"h": 150.0, "V": 7.5}


@pytest.mark.parametrize("channels,uncertainty", [(("velocity", "altitude"), True), (("altitude",), True),
                                                  (("velocity",), True), (("velocity", "altitude"), False)],
                         ids=["both-eq60", "elevator-eq60", "throttle-eq60", "both-nominal"])
def test_under_fallback_from_mid_flight_the_state_at_the_fault_is_held(channels, uncertainty):
    """The paper's scenario, lost at t = 30 s (in its manoeuvre) and flown to 100 s: both channels
    fallen, or one (HB flying the other, which follows its reference). The fallen channel's
    state (V for the throttle, h for the elevator) returns to its value at the fault within
    MEAN_BOUND on average over 80-100 s and stays within SWING_BOUND, under eq. 60 (the trim is the
    nominal model's: the integrals take up the difference). The former rule (no integral)
    swung +-250 ft with eq. 60's sine. HB flies gain set tuned_2026_12_16, the gains the bound
    was measured with: on the re-tuned HB velocity gains (K_V2 0.079 against 3.0) the elevator
    case departs at 80.4 s (docs/faults.md)."""
    from hfv_control.laws.tuned import read_gain_sets
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate

    k0, sc = 3000, load_scenario()
    g = {ch: {"hb": read_gain_sets()["tuned_2026_12_16"][(ch, "hb")]} for ch in ("velocity", "altitude")}
    res = simulate(sc, uncertainty=uncertainty, duration=100.0, gains=g, fallback={ch: k0 for ch in channels})
    assert len(res.x) == 10001 and not res.diverged, res.diverged
    x = res.x[k0:]
    held = {"velocity": ("V", 0), "altitude": ("h", 1)}
    for ch in channels:
        name, i = held[ch]
        d = x[:, i] - x[0, i]
        last = d[-2001:]
        print(ch, name, "80-100 s: mean", last.mean(), "max", np.abs(last).max(), "; 30-100 s max", np.abs(d).max())
        assert abs(last.mean()) < MEAN_BOUND[name] and np.abs(last).max() < SWING_BOUND[name], (ch, last.mean())
        assert set(res.law_name[ch][k0:]) == {"fallback"}
    assert np.degrees(np.abs(x[:, 2])).max() < 1.0 and np.degrees(np.abs(x[:, 4])).max() < 5.0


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
    from hfv_sim.simulator import default_params, initial_inputs, law_factory, simulate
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
