"""SIGKILL of the altitude controller in the middle of a 40 s lockstep run with
--on-fault restart: run_graph restarts it, it rejoins at the step the plant waited for
(bumplessly: its first command equals the last applied one), and the run completes with
every state recorded once, the fault and the recovery as events, exit status 0."""
import pytest

from faults.harness import bag_messages, fly_with_kill
from ros.support import require_ros

STEPS = 4000
BUMP_BOUND = 1e-12  # tests/test_switch.py: |u_first - u_last| <= 1e-12 max(1, |u_last|)


@pytest.fixture(scope="module")
def restarted(tmp_path_factory):
    require_ros()
    return fly_with_kill(tmp_path_factory.mktemp("controller_restart"), "altitude_controller", 20.0, "--on-fault", "restart")


def test_the_run_completes_with_exit_0_and_says_what_happened(restarted):
    g, rc, _ = restarted
    assert rc == 0, g.text()
    err = g.text("stderr")
    assert "fault: node altitude_controller died (killed by SIGKILL)" in err
    assert "recovered: node altitude_controller killed by SIGKILL" in err and "rejoined" in err
    assert g.orphans() == []
    assert g.shm_leftovers() == []


def test_every_step_once_and_the_rejoin_bumpless(restarted):
    g, _, kill_t = restarted
    msgs = bag_messages(g.bag)
    assert [m.step for m in msgs["/hfv/state"]] == list(range(STEPS + 1))
    for topic in ("/hfv/velocity/command", "/hfv/altitude/command"):
        assert [m.step for m in msgs[topic]] == list(range(STEPS)), topic
    events = {e.kind: e for e in msgs["/hfv/events"] if e.source == "altitude_controller"}
    assert set(events) == {"node_fault", "recovery"}
    k = events["recovery"].step
    assert events["node_fault"].step == k
    assert round(kill_t * 100) <= k <= round(kill_t * 100) + 1000  # the watcher's /clock may lag the graph
    assert "killed by SIGKILL" in events["node_fault"].detail
    states = msgs["/hfv/state"]
    elevator = msgs["/hfv/altitude/command"]
    applied = states[k].elevator_applied  # the command of step k-1 as the plant applied it
    assert applied == elevator[k - 1].elevator  # inside the actuator limits: unclipped
    assert abs(elevator[k].elevator - applied) <= BUMP_BOUND * max(1.0, abs(applied))
    assert elevator[k].law == "hb"
