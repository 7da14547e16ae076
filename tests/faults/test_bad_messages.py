"""Bad commands, states and references: the plant's CommandGate (hfv_plant.loop) and the
controllers' check_input (hfv_control.channel) alone, and against the real graph with a
foreign publisher in the domain: each rejected message is never integrated nor fed to a
law, counted per kind, recorded as a 'bad_message' event and reported at the end."""
import math
import subprocess
import sys
from pathlib import Path

from hfv_plant.loop import CommandGate
from faults.harness import WAIT, Graph, bag_messages
from ros.graph_support import kill_group
from ros.support import require_ros, ros_env


def fly_with_foreign(tmp_path, script: str, at: float) -> tuple:
    """A 40 s graph with tests/faults/SCRIPT in its domain, sending once sim time reaches ``at``.

    The foreign participant is up before the graph starts and the flight waits (--start-gate)
    until its writers have matched: it cannot miss a lockstep flight of a few seconds."""
    env = ros_env()
    domain = int(env["ROS_DOMAIN_ID"])
    foreign = subprocess.Popen([sys.executable, str(Path(__file__).parent / script), repr(at)], env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        assert foreign.stdout.readline().strip() == "UP", foreign.stderr.read()
        g = Graph(tmp_path, "--duration", "40", "--domain", str(domain))
        assert foreign.stdout.readline().strip() == "MATCHED", foreign.stderr.read()
        g.open_gate()
        out, err = foreign.communicate(timeout=WAIT)
    finally:
        kill_group(foreign)
    assert "SENT" in out, out + err
    return g, out


def test_check_input_rejects_non_finite_and_out_of_domain_states_and_references():
    from hfv_control.channel import check_input
    from hfv_control.laws import PlantState, ReferenceSample

    s = PlantState(3, 0.03, 7846.4, 85000.0, 0.0, 0.03, 0.0, 1.0, 0.0, 1.0, 0.0, 0.03, 2000.0, 1.0, 0.2, 0.1)
    r = ReferenceSample(3, 0.03, 7846.4, 0.0, 0.0, 85000.0, 0.0, 0.0, 0.0, 0.0)
    assert check_input(s) == check_input(r) == ("", "")
    assert check_input(s._replace(Phi_applied=math.nan, delta_e_applied=math.nan)) == ("", "")  # not reported
    assert check_input(s._replace(Q=math.inf)) == ("non_finite", "Q = inf")
    assert check_input(s._replace(V=math.nan))[0] == "non_finite"
    assert check_input(s._replace(V=-1.0)) == ("out_of_range", "V = -1.0 <= 0")
    assert check_input(s._replace(step=-1))[0] == "out_of_range"
    assert check_input(r._replace(h_dot=-math.inf)) == ("non_finite", "h_dot = -inf")
    assert check_input(r._replace(V=0.0))[0] == "out_of_range"


def test_the_gate_keeps_one_command_per_step_the_plant_waits_for():
    gate = CommandGate()
    assert gate.check(5, 5, waiting=False) == ""
    assert gate.check(5, 5, waiting=True) == "duplicate"
    assert gate.check(4, 5, waiting=False) == "stale"
    assert gate.check(6, 5, waiting=False) == "future"
    assert gate.check(4, 5, waiting=False, realtime=True) == ""  # late in realtime: counted late, not bad
    assert gate.check(5, 5, waiting=False, trusted=False) == "foreign"  # in step, but not from the controller
    assert gate.check(5, 5, waiting=True, trusted=False) == "foreign"  # identity first: never a duplicate
    assert gate.rejected == {"foreign": 2, "stale": 1, "duplicate": 1, "future": 1}


def test_foreign_commands_are_rejected_counted_recorded_and_change_nothing(tmp_path):
    require_ros()
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    from hfv_tools.sim_bag import write_bag
    from ros.bag_compare import by_step

    import re

    g, out = fly_with_foreign(tmp_path, "foreign_commands.py", 5.0)
    n = int(out.split()[-1])  # well-formed commands, stamped with the foreign writer's own GID
    assert g.finish() == 0, g.text()
    flew = next(line for line in g.text("stdout").splitlines() if line.startswith("run_graph: flew"))
    assert flew.endswith(f"rejected commands {n} foreign, 1 future, 1 stale"), flew
    bad = [e for e in bag_messages(g.bag)["/hfv/events"] if e.kind == "bad_message"]
    assert sorted(e.detail.split()[0] for e in bad) == ["foreign"] * n + ["future", "stale"]
    assert all(e.source == "plant" and e.channel == "altitude" for e in bad)
    # every answer, in step or late, was rejected by identity (never 'stale', never kept): those
    # that came while the plant waited for their very step neither replaced nor blocked the real one
    steps = [re.search(r"for step (\d+) .* at step (\d+)", e.detail).groups() for e in bad if "foreign" in e.detail]
    in_step = sum(a == b for a, b in steps)
    print(f"{n} foreign commands, {in_step} of them for the step the plant waited for")
    assert n >= 1  # up to 50: a slow foreign node under load answers fewer before its last step
    write_bag(simulate(load_scenario(), duration=40.0), str(tmp_path / "sim"))
    assert by_step(g.bag)["/hfv/state"] == by_step(tmp_path / "sim")["/hfv/state"]  # nothing of them integrated


def test_foreign_bad_states_and_references_are_rejected_by_both_controllers_and_change_nothing(tmp_path):
    require_ros()
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    from hfv_tools.sim_bag import write_bag
    from ros.bag_compare import by_step, differences

    g, _ = fly_with_foreign(tmp_path, "foreign_inputs.py", 5.0)
    assert g.finish() == 0, g.text()
    out = g.text("stdout")
    assert "rejected commands none" in out  # no law answered a foreign state
    line = next(x for x in out.splitlines() if x.startswith("run_graph: rejected inputs: "))
    for node in ("altitude_controller", "velocity_controller"):
        for what in ("state non_finite", "state out_of_range", "reference non_finite"):
            assert f"1 {what} ({node})" in line, line
    bad = [e for e in bag_messages(g.bag)["/hfv/events"] if e.kind == "bad_message"]
    assert sorted((e.source, e.step, e.detail.split()[0]) for e in bad) == sorted(
        (f"{ch}_controller", step, kind) for ch in ("velocity", "altitude")
        for step, kind in ((3900, "non_finite"), (3901, "out_of_range"), (3902, "non_finite")))
    write_bag(simulate(load_scenario(), duration=40.0), str(tmp_path / "sim"))
    # the foreign messages are in the bag too (all traffic); the real ones of their steps came later
    assert differences(by_step(g.bag), by_step(tmp_path / "sim")) == []
