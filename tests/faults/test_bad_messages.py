"""Bad commands: the plant's CommandGate (hfv_plant.loop) alone, and against the real graph
with a foreign publisher in the domain: each rejected command is never integrated, counted
per kind, recorded as a 'bad_message' event and reported at the end."""
import os
import subprocess
import sys
from pathlib import Path

from hfv_plant.loop import CommandGate
from faults.harness import WAIT, Graph, bag_messages
from ros.graph_support import kill_group
from ros.support import require_ros


def test_the_gate_keeps_one_command_per_step_the_plant_waits_for():
    gate = CommandGate()
    assert gate.check(5, 5, waiting=False) == ""
    assert gate.check(5, 5, waiting=True) == "duplicate"
    assert gate.check(4, 5, waiting=False) == "stale"
    assert gate.check(6, 5, waiting=False) == "future"
    assert gate.check(4, 5, waiting=False, realtime=True) == ""  # late in realtime: counted late, not bad
    assert gate.rejected == {"stale": 1, "duplicate": 1, "future": 1}


def test_foreign_commands_are_rejected_counted_recorded_and_change_nothing(tmp_path):
    require_ros()
    from hfv_control.scenario import load_scenario
    from hfv_control.simulator import simulate
    from hfv_tools.sim_bag import write_bag
    from ros.bag_compare import by_step

    g = Graph(tmp_path, "--duration", "40")
    env = dict(os.environ, ROS_DOMAIN_ID=str(g.domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    foreign = subprocess.Popen([sys.executable, str(Path(__file__).parent / "foreign_commands.py"), "5.0"], env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        out, err = foreign.communicate(timeout=WAIT)
    finally:
        kill_group(foreign)
    assert "SENT" in out, err
    assert g.finish() == 0, g.text()
    flew = next(line for line in g.text("stdout").splitlines() if line.startswith("run_graph: flew"))
    assert flew.endswith("rejected commands 1 future, 1 stale"), flew
    bad = [e for e in bag_messages(g.bag)["/hfv/events"] if e.kind == "bad_message"]
    assert sorted(e.detail.split()[0] for e in bad) == ["future", "stale"]
    assert all(e.source == "plant" and e.channel == "altitude" for e in bad)
    write_bag(simulate(load_scenario(), duration=40.0), str(tmp_path / "sim"))
    assert by_step(g.bag)["/hfv/state"] == by_step(tmp_path / "sim")["/hfv/state"]  # nothing of them integrated
