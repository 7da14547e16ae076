"""SIGKILL of the recorder in the middle of a lockstep run: run_graph restarts it into a
continuation of the same bag, which ends complete (no recovery needed), every message
exactly once, equal to the offline simulator, with the fault and the recovery as events."""
import pytest

from faults.harness import Graph, bag_messages
from ros.support import require_ros

DURATION = 40.0
STEPS = 4000


@pytest.fixture(scope="module")
def killed_recorder(tmp_path_factory):
    require_ros()
    tmp = tmp_path_factory.mktemp("recorder_fault")
    g = Graph(tmp, "--duration", f"{DURATION:g}")
    kill_t, _ = g.fault_at("recorder", 20.0, "SIGKILL")
    g.note_shm()
    rc = g.finish()
    return g, rc, kill_t


def test_the_nodes_talk_udp_only(killed_recorder):
    """No shared memory: a node killed at the wrong instant could leave a peer's shared-memory
    port unusable (hfv_bringup.processes.FASTDDS_PROFILE)."""
    g, _, _ = killed_recorder
    assert set(g.shm_by_node) >= {"plant", "recorder", "reference", "velocity_controller", "altitude_controller"}
    assert g.shm_by_node == {name: set() for name in g.shm_by_node}


def test_the_run_completes_with_exit_0_and_says_what_happened(killed_recorder):
    g, rc, kill_t = killed_recorder
    assert rc == 0, g.text()
    assert 20.0 <= kill_t < 30.0  # the watcher reads /clock late under load
    err = g.text("stderr")
    assert "fault: node recorder died (killed by SIGKILL)" in err
    assert "recovered: node recorder killed by SIGKILL" in err and "the bag was continued" in err
    assert f"run_graph: bag {g.bag}" in g.text("stdout")
    assert g.orphans() == []
    assert g.shm_leftovers() == [], g.domain


def test_the_bag_holds_every_message_once_and_needs_no_recovery(killed_recorder):
    g, rc, kill_t = killed_recorder
    assert (g.bag / "metadata.yaml").exists() and not any(g.bag.glob(".part-*"))
    msgs = bag_messages(g.bag)
    assert [m.step for m in msgs["/hfv/state"]] == list(range(STEPS + 1))
    assert [m.step for m in msgs["/hfv/reference"]] == list(range(STEPS + 1))
    for topic in ("/hfv/velocity/command", "/hfv/altitude/command"):
        assert [m.step for m in msgs[topic]] == list(range(STEPS)), topic
    clock = [m.clock.sec * 10**9 + m.clock.nanosec for m in msgs["/clock"]]
    assert clock == sorted(set(clock))  # best effort before the kill: maybe not every tick, never twice
    events = [(e.source, e.kind) for e in msgs["/hfv/events"]]
    assert events.count(("recorder", "node_fault")) == 1 and events.count(("recorder", "recovery")) == 1
    fault = next(e for e in msgs["/hfv/events"] if e.kind == "node_fault")
    # at the last state the dead recorder had on disk: flushed every second of wall time
    assert 0 < fault.step < STEPS and "its file recovered" in fault.detail


def test_the_continued_bag_equals_the_offline_simulator(killed_recorder, tmp_path):
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    from hfv_tools.sim_bag import write_bag
    from ros.bag_compare import by_step, differences

    g, _, _ = killed_recorder
    write_bag(simulate(load_scenario(), duration=DURATION), str(tmp_path / "sim"))
    assert differences(by_step(g.bag), by_step(tmp_path / "sim")) == []
