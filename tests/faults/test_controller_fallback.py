"""SIGKILL of the altitude controller in the middle of a 40 s lockstep run with
--on-fault fallback: the plant's watchdog finds the channel silent, the plant flies it by
the loop's Fallback rule (hfv_plant.loop: feedback with integral action about the trim of
the condition at the fault) to the end, and the run completes with every
state recorded once, every step's altitude command once (the fallback's marked with law
'fallback'), the fault and the fallback as events, exit status EXIT_FALLBACK (4)."""
import pytest

from faults.harness import bag_messages, fly_with_kill
from ros.support import require_ros

STEPS = 4000


@pytest.fixture(scope="module")
def fallen(tmp_path_factory):
    require_ros()
    return fly_with_kill(tmp_path_factory.mktemp("controller_fallback"), "altitude_controller", 20.0, "--on-fault", "fallback")


def test_the_run_completes_with_the_fallback_status_and_says_so(fallen):
    from hfv_runtime.contract import EXIT_FALLBACK

    g, rc, _ = fallen
    assert rc == EXIT_FALLBACK == 4, g.text()
    err = g.text("stderr")
    assert "fault: node altitude_controller died (killed by SIGKILL)" in err
    assert "completed under fallback (exit 4): altitude flown by the plant's fallback from step" in err
    assert g.orphans() == []
    assert g.shm_leftovers() == []


def test_every_step_recorded_and_the_fallback_steps_marked(fallen):
    from fallback_reference import fallback_commands
    from hfv_plant.actuators import ActuatorLimits
    from hfv_plant.loop import FALLBACK_BLEND, FALLBACK_GAIN, FALLBACK_HELD, FALLBACK_LAW
    from hfv_plant.trim import trim
    from hfv_runtime.contract import STATE_X_FIELDS

    g, _, kill_t = fallen
    msgs = bag_messages(g.bag)
    states = msgs["/hfv/state"]
    assert [m.step for m in states] == list(range(STEPS + 1))
    for topic in ("/hfv/velocity/command", "/hfv/altitude/command"):
        assert [m.step for m in msgs[topic]] == list(range(STEPS)), topic
    (fault,) = [e for e in msgs["/hfv/events"] if e.kind == "node_fault"]
    (fb,) = [e for e in msgs["/hfv/events"] if e.kind == "fallback"]
    k = fb.step
    assert fault.step == k and fault.source == fb.source == "plant" and fb.channel == "altitude"
    assert round(kill_t * 100) <= k <= round(kill_t * 100) + 1000  # the watcher's /clock may lag the graph
    elevator = msgs["/hfv/altitude/command"]
    assert {m.law for m in elevator[:k]} == {"hb"} and {m.law for m in elevator[k:]} == {FALLBACK_LAW}
    assert {m.law for m in msgs["/hfv/velocity/command"]} != {FALLBACK_LAW}  # the live channel flies on
    # the rule, computed independently from the bag (tests/fallback_reference.py): feedback with
    # integral action about the trim at x_k's V, h, bumpless from the last applied command
    tp = trim(states[k].velocity, states[k].altitude)
    x = [[getattr(m, f) for f in STATE_X_FIELDS] for m in states[k:STEPS]]
    lim = ActuatorLimits()
    want = fallback_commands(x, tp.x, tp.delta_e, FALLBACK_GAIN["altitude"], FALLBACK_HELD["altitude"],
                             elevator[k - 1].elevator, round(FALLBACK_BLEND * 100), 0.01,
                             (lim.delta_e_min, lim.delta_e_max))
    assert [m.elevator for m in elevator[k:]] == pytest.approx(want, rel=1e-9, abs=1e-12)
    for j in range(k + 1, STEPS + 1):  # what the plant integrated: the fallback's command (in the limits)
        assert states[j].elevator_applied == pytest.approx(elevator[j - 1].elevator, rel=1e-12)
    h = [m.altitude for m in states[k:]]
    assert max(abs(v - h[0]) for v in h) < 1000.0  # levelled off near the altitude at the fault: bounded


def test_the_states_equal_the_offline_simulator_with_the_same_fallback(fallen):
    """The rule lives in the loop core: simulate() with the altitude channel lost at the same
    step flies the same states, bit for bit."""
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    from hfv_runtime.contract import STATE_X_FIELDS

    g, _, _ = fallen
    msgs = bag_messages(g.bag)
    (fb,) = [e for e in msgs["/hfv/events"] if e.kind == "fallback"]
    res = simulate(load_scenario(), duration=40.0, fallback={"altitude": fb.step})
    assert res.law_name["altitude"][fb.step:] == ["fallback"] * (STEPS - fb.step)
    graph = [tuple(getattr(m, f) for f in STATE_X_FIELDS) for m in msgs["/hfv/state"]]
    assert graph == [tuple(x) for x in res.x.tolist()]
