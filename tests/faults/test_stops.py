"""Stops at any moment: SIGKILL of each data node while flying, SIGKILL of a node during
start-up, SIGTERM of run_graph. Each ends within STOP_BOUND s of wall time, no process
left in the domain, no Fast DDS file left in /dev/shm, a readable bag holding a contiguous
run, an exit status and a last line that say what happened."""
import os
import signal
import time

import pytest

from faults.harness import Graph, bag_messages
from ros.support import require_ros

STOP_BOUND = 5.0


def _check_aftermath(g):
    assert g.orphans() == []
    assert g.shm_leftovers() == []
    assert (g.bag / "metadata.yaml").exists(), g.text()
    states = [m.step for m in bag_messages(g.bag).get("/hfv/state", [])]
    assert states == list(range(len(states)))
    return states


@pytest.mark.parametrize("node", ["plant", "reference", "velocity_controller"])
def test_sigkill_of_a_node_while_flying_stops_the_run(tmp_path, node):
    require_ros()
    g = Graph(tmp_path, "--duration", "40")
    _, kill_wall = g.fault_at(node, 5.0, "SIGKILL")
    rc = g.finish()
    assert rc == 1, g.text()
    print(f"{node}: stopped {g.ended_at - kill_wall:.2f} s after the kill")
    assert g.ended_at - kill_wall < STOP_BOUND, f"stopped {g.ended_at - kill_wall:.1f} s after the kill"
    assert g.last_line().startswith(f"run_graph: stopped on a fault: node {node} killed by SIGKILL"), g.text()
    states = _check_aftermath(g)
    assert len(states) >= 450  # flown to t = 5 s at least (the watcher's tick)


def test_sigkill_of_a_node_during_start_up_ends_the_run_with_a_clear_error(tmp_path):
    require_ros()
    g = Graph(tmp_path, "--duration", "40")
    pid = g.wait_node_pid("altitude_controller")
    g.note_shm()
    os.kill(pid, signal.SIGKILL)
    killed = time.monotonic()
    rc = g.finish()
    assert rc == 1, g.text()
    print(f"start-up: stopped {g.ended_at - killed:.2f} s after the kill")
    assert g.ended_at - killed < STOP_BOUND
    assert "node(s) exited before the start: altitude_controller (exit -9)" in g.text("stderr")
    assert g.last_line().startswith("run_graph: stopped on a fault: node altitude_controller killed by SIGKILL")
    assert g.orphans() == []
    assert g.shm_leftovers() == []


def test_sigterm_of_run_graph_while_flying(tmp_path):
    require_ros()
    g = Graph(tmp_path, "--duration", "40")
    g.fault_at("plant", 5.0, "SIGCONT")  # a harmless signal: only the sim time is wanted
    g.proc.send_signal(signal.SIGTERM)
    sent = time.monotonic()
    rc = g.finish()
    assert rc == 143, g.text()
    print(f"SIGTERM: stopped {g.ended_at - sent:.2f} s after it")
    assert g.ended_at - sent < STOP_BOUND
    assert "interrupted by SIGTERM" in g.text("stderr")
    _check_aftermath(g)
