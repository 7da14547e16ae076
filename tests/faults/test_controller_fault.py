"""SIGKILL of the altitude controller in the middle of a 40 s lockstep run (default
--on-fault stop): the run ends within STOP_BOUND s of wall time after the kill, with a
complete bag (no recovery needed) holding every step up to the one the plant waited for,
a non-zero exit status, and a last line naming the node and the fault."""
import pytest

from faults.harness import Graph, bag_messages
from ros.support import require_ros

#: The issue's bound: the stop ends within 5 s of the fault, on a loaded machine.
STOP_BOUND = 5.0


@pytest.fixture(scope="module")
def killed_controller(tmp_path_factory):
    require_ros()
    tmp = tmp_path_factory.mktemp("controller_fault")
    g = Graph(tmp, "--duration", "40")
    kill_t, kill_wall = g.fault_at("altitude_controller", 20.0, "SIGKILL")
    rc = g.finish()
    return g, rc, kill_t, kill_wall


def test_the_run_stops_within_the_bound_and_says_which_node_failed(killed_controller):
    g, rc, kill_t, kill_wall = killed_controller
    assert rc == 1, g.text()
    print(f"stopped {g.ended_at - kill_wall:.2f} s after the kill")
    assert g.ended_at - kill_wall < STOP_BOUND, f"stopped {g.ended_at - kill_wall:.1f} s after the kill"
    assert "node altitude_controller failed (killed by SIGKILL)" in g.text("stderr")
    last = g.last_line("stderr")
    assert "altitude_controller" in last and "SIGKILL" in last, last
    assert g.orphans() == []
    assert g.shm_leftovers() == []


def test_the_bag_is_complete_up_to_the_fault(killed_controller):
    g, _, kill_t, _ = killed_controller
    assert (g.bag / "metadata.yaml").exists()
    msgs = bag_messages(g.bag)
    states = [m.step for m in msgs["/hfv/state"]]
    k = states[-1]  # the step the plant waited for when the controller died
    assert states == list(range(k + 1))
    assert round(kill_t * 100) - 5 <= k <= round(kill_t * 100) + 1000  # the watcher's /clock may lag the graph
    assert [m.step for m in msgs["/hfv/altitude/command"]] == list(range(k))
    assert [m.step for m in msgs["/hfv/velocity/command"]][:k] == list(range(k))


def test_a_silent_controller_is_caught_by_the_plant_watchdog(tmp_path):
    """SIGSTOP: the altitude controller is alive but answers nothing. The plant's lockstep
    watchdog ends the run COMMAND_TIMEOUT s of wall time after the state it waited on."""
    require_ros()
    from hfv_bringup.config import COMMAND_TIMEOUT

    g = Graph(tmp_path, "--duration", "40")
    _, stopped = g.fault_at("altitude_controller", 20.0, "SIGSTOP")
    rc = g.finish()
    assert rc == 1, g.text()
    # from the stop: the watchdog counts from the state it waits on, published at most a step before
    print(f"stopped {g.ended_at - stopped:.2f} s after the SIGSTOP")
    assert COMMAND_TIMEOUT - 0.1 <= g.ended_at - stopped < COMMAND_TIMEOUT + STOP_BOUND
    assert "watchdog: no altitude command for step" in g.text("stderr")
    msgs = bag_messages(g.bag)
    k = msgs["/hfv/state"][-1].step
    (e,) = [e for e in msgs["/hfv/events"] if e.kind == "node_fault"]
    assert e.source == "plant" and e.step == k and "altitude_controller silent" in e.detail
    assert g.orphans() == []
    assert g.shm_leftovers() == []
