"""The graph follows the loop's rules as the simulator does (hfv_plant.loop, hfv_control.channel):
a run that departs the envelope and a law that emits NaN give, in process and composed
mode, bags equal bit for bit to the simulator's, the same verdict and the same exit status."""
import os
from pathlib import Path

import pytest
import yaml

from ros.bag_compare import by_step, differences
from ros.graph_support import start_script, wait_script
from ros.support import require_ros

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "src" / "hfv_plant" / "hfv_plant" / "scenarios" / "paper.yaml"
EXIT_DEPARTED = 3  # hfv_runtime.contract.EXIT_DEPARTED, written out: the test checks the number


def _scenario(tmp_path, name, **changes) -> Path:
    data = yaml.safe_load(PAPER.read_text())
    data.update(changes)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _env() -> dict:
    env = dict(os.environ)
    env["HFV_LAW_MODULES"] = "ros.faulty_laws"
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "tests"), env.get("PYTHONPATH", "")])
    return env


def _both(tmp_path, scenario: Path, duration: str, composed: bool):
    sim = wait_script(start_script("simulate.py", "--scenario", str(scenario), "--duration", duration,
                                   "--bag", str(tmp_path / "sim"), env=_env()), 60)
    graph = wait_script(start_script("run_graph.py", "--scenario", str(scenario), "--duration", duration,
                                     "--bag", str(tmp_path / "graph"), "--quiet",
                                     *(["--composed"] if composed else []), env=_env()), 120)
    return sim, graph


@pytest.mark.parametrize("composed", [False, True], ids=["process", "composed"])
def test_a_departure_ends_the_graph_where_it_ends_the_simulator(tmp_path, composed):
    require_ros()
    scenario = _scenario(tmp_path, "departs", gains={"altitude": {"hb": {"gain_set": "paper"}}})
    sim, graph = _both(tmp_path, scenario, "3", composed)
    verdict = "the vehicle left the model's envelope at t = 0.94 s (step 94)"
    assert sim.returncode == EXIT_DEPARTED, sim.stderr
    assert graph.returncode == EXIT_DEPARTED, graph.stderr
    assert f"DEPARTED: {verdict}" in sim.stdout
    assert f"run_graph: DEPARTED: {verdict}" in graph.stderr
    a, b = by_step(tmp_path / "graph"), by_step(tmp_path / "sim")
    assert max(a["/hfv/state"]) == 94 and max(a["/hfv/altitude/command"]) == 93
    assert [(e["step"], e["kind"]) for e in a["loop"]] == [(94, "departure")]
    assert a["loop"][0]["detail"].startswith(verdict)
    assert differences(a, b) == []


@pytest.mark.parametrize("composed", [False, True], ids=["process", "composed"])
def test_a_nan_command_is_held_and_reported_on_both_sides(tmp_path, composed):
    require_ros()
    scenario = _scenario(tmp_path, "nan", laws={"velocity": "nan_tbc", "altitude": "hb"},
                         gains={"velocity": {"nan_tbc": {"nan_step": 30}}})
    sim, graph = _both(tmp_path, scenario, "0.6", composed)
    assert sim.returncode == 0, sim.stderr
    assert graph.returncode == 0, graph.stderr
    a, b = by_step(tmp_path / "graph"), by_step(tmp_path / "sim")
    assert max(a["/hfv/state"]) == 60
    cmd = a["/hfv/velocity/command"]
    assert cmd[30]["throttle"] != cmd[30]["throttle"] and cmd[31]["throttle"] == cmd[31]["throttle"]
    # the plant held step 29's command over step 30
    assert a["/hfv/state"][31]["throttle_applied"] == a["/hfv/state"][30]["throttle_applied"]
    assert [(e["step"], e["kind"], e["channel"]) for e in a["loop"]] == [(30, "fault", "velocity")]
    assert differences(a, b) == []


@pytest.mark.parametrize("composed", [False, True], ids=["process", "composed"])
def test_a_scheduled_swap_gives_the_same_bag_and_status_on_both_sides(tmp_path, composed):
    require_ros()
    scenario = _scenario(tmp_path, "swap", swaps=[{"t": 0.25, "channel": "altitude", "law": "tbc"},
                                                  {"t": 0.4, "channel": "velocity", "law": "tbc"}])
    sim, graph = _both(tmp_path, scenario, "0.6", composed)
    assert sim.returncode == graph.returncode == 0, (sim.stderr, graph.stderr)
    a, b = by_step(tmp_path / "graph"), by_step(tmp_path / "sim")
    assert [(e["step"], e["channel"], e["to_law"]) for e in sorted(a["switch"], key=lambda e: e["step"])] == [
        (25, "altitude", "tbc"), (40, "velocity", "tbc")]
    assert a["/hfv/altitude/command"][24]["law"] == "hb" and a["/hfv/altitude/command"][25]["law"] == "tbc"
    assert differences(a, b) == []
