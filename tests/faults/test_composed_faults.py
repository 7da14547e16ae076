"""--on-fault fallback and restart in --composed mode (one process): a controller whose law
raises (tests/ros/faulty_laws.py raise_hb, at step 300 of a 6 s lockstep run) is the node
lost, as a dead process is in process mode. 'fallback': the plant's watchdog finds the
channel silent at the step it waits for and flies it to the end, exit 4, and the states
equal simulate(fallback=...) bit for bit, as the same crash gives in process mode; 'restart':
the controller is re-created in the process and rejoins at that step, bumplessly, exit 0.
In realtime, 'fallback' from the plant's deadline, with the bag closed. No timing: the crash
is at a step, every wait is on the run's end."""
import os
from pathlib import Path

import pytest
import yaml

from faults.harness import bag_messages
from ros.graph_support import start_script, wait_script
from ros.support import require_ros

TESTS = Path(__file__).resolve().parents[1]
CRASH = 300
STEPS = 600
BUMP_BOUND = 1e-12  # tests/test_switch.py: |u_first - u_last| <= 1e-12 max(1, |u_last|)


def _scenario(tmp_path, crash: int = CRASH) -> Path:
    from hfv_plant.scenario import DEFAULT_SCENARIO   # the paper's scenario file

    data = yaml.safe_load(DEFAULT_SCENARIO.read_text())
    data.update(laws={"velocity": "hb", "altitude": "raise_hb"},
                gains={"altitude": {"raise_hb": {"raise_step": crash}}})
    path = tmp_path / "crash.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _fly(tmp_path, on_fault: str, composed: bool, *extra: str, crash: int = CRASH, steps: int = STEPS):
    require_ros()
    env = dict(os.environ, HFV_LAW_MODULES="ros.faulty_laws",
               PYTHONPATH=os.pathsep.join([str(TESTS), os.environ.get("PYTHONPATH", "")]))
    scenario = _scenario(tmp_path, crash)
    proc = start_script("run_graph.py", "--scenario", str(scenario), "--duration", str(steps / 100),
                        "--bag", str(tmp_path / "bag"), "--on-fault", on_fault,
                        *(["--composed"] if composed else []), *extra, env=env)
    run = wait_script(proc, 180)
    assert (tmp_path / "bag" / "metadata.yaml").exists(), run.stderr
    return scenario, run, bag_messages(tmp_path / "bag")


@pytest.mark.parametrize("composed", [False, True], ids=["process", "composed"])
def test_a_crashed_controller_is_flown_by_the_fallback_as_in_process_mode(tmp_path, composed, faulty_laws):
    from hfv_control.scenario import load_scenario   # faulty_laws: raise_hb registered here too
    from hfv_sim.simulator import simulate
    from hfv_runtime.contract import EXIT_FALLBACK, STATE_X_FIELDS

    scenario, run, msgs = _fly(tmp_path, "fallback", composed)
    assert run.returncode == EXIT_FALLBACK, run.stderr
    if composed:
        assert "run_graph: fault: node altitude_controller died (its callback raised RuntimeError: raise_hb: the " \
               "law crashed at step 300 (on purpose)) at t = " in run.stderr
    else:
        assert "run_graph: fault: node altitude_controller died (exit 1)" in run.stderr
    assert f"altitude flown by the plant's fallback from step {CRASH} for {STEPS - CRASH} steps" in run.stderr
    (fb,) = [e for e in msgs["/hfv/events"] if e.kind == "fallback"]
    assert fb.step == CRASH and fb.channel == "altitude"
    assert [m.law for m in msgs["/hfv/altitude/command"]] == ["raise_hb"] * CRASH + ["fallback"] * (STEPS - CRASH)
    res = simulate(load_scenario(scenario), duration=STEPS / 100, fallback={"altitude": CRASH})
    graph = [tuple(getattr(m, f) for f in STATE_X_FIELDS) for m in msgs["/hfv/state"]]
    assert graph == [tuple(x) for x in res.x.tolist()]


def test_in_realtime_the_composed_process_flies_a_crashed_controller_by_the_fallback_and_closes_the_bag(tmp_path):
    """Realtime: the plant's deadline finds the channel silent; the end of the run, with the
    lost channel's deadline firing meanwhile, closed no bag in about half the runs once
    (tests/faults/test_composed_teardown.py forces that race; this is the whole run)."""
    from hfv_runtime.contract import EXIT_FALLBACK

    crash, steps = 50, 200
    _, run, msgs = _fly(tmp_path, "fallback", True, "--realtime", crash=crash, steps=steps)
    assert run.returncode == EXIT_FALLBACK, run.stderr
    assert "run_graph: fault: node altitude_controller died (its callback raised RuntimeError" in run.stderr
    assert [m.step for m in msgs["/hfv/state"]] == list(range(steps + 1))
    (fb,) = [e for e in msgs["/hfv/events"] if e.kind == "fallback"]
    assert fb.channel == "altitude" and crash < fb.step < steps
    laws = {m.step: m.law for m in msgs["/hfv/altitude/command"]}
    assert {laws[k] for k in range(crash)} == {"raise_hb"}
    assert {laws[k] for k in range(fb.step, steps)} == {"fallback"}


def test_a_crashed_controller_is_re_created_in_the_composed_process_and_rejoins(tmp_path):
    _, run, msgs = _fly(tmp_path, "restart", True)
    assert run.returncode == 0, run.stderr
    assert "run_graph: fault: node altitude_controller died (its callback raised RuntimeError" in run.stderr
    assert "run_graph: recovered: node altitude_controller (its callback raised" in run.stderr
    assert [m.step for m in msgs["/hfv/state"]] == list(range(STEPS + 1))
    elevator = msgs["/hfv/altitude/command"]
    assert [m.step for m in elevator] == list(range(STEPS))
    events = {e.kind: e for e in msgs["/hfv/events"] if e.source == "altitude_controller"}
    assert set(events) == {"node_fault", "recovery"} and events["recovery"].step == CRASH
    assert "restarted in the composed process" in events["node_fault"].detail
    applied = msgs["/hfv/state"][CRASH].elevator_applied  # the command of step CRASH-1 as applied
    assert applied == elevator[CRASH - 1].elevator
    assert abs(elevator[CRASH].elevator - applied) <= BUMP_BOUND * max(1.0, abs(applied))
    assert {m.law for m in elevator} == {"raise_hb"}
    # the new node stamps its own writer's GID, not the lost node's (which the graph still lists)
    assert elevator[CRASH].publisher_gid != elevator[CRASH - 1].publisher_gid

