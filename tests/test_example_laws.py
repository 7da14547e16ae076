"""The worked example under examples/hfv_example_laws, installed as its pyproject.toml says
(tests/plugin_dist.py: its entry point, name and version, the sources in place): listed by
scripts/laws.py, flying the paper scenario bounded offline (100 s, eq. 60 after 50 s), on the
batched engine, and in the graph with --law and a --swap to it, bit for bit the simulator's."""
import json
import os
import subprocess
import sys
from pathlib import Path

from plugin_dist import example_pythonpath
from ros.bag_compare import by_step, differences
from ros.graph_support import start_script, wait_script
from ros.support import require_ros

ROOT = Path(__file__).resolve().parents[1]

FLY = """
import json
from hfv_sim.batch import RunSpec, run_batch
from hfv_control.scenario import load_scenario
from hfv_sim.scoring import score_result
from hfv_sim.equality import differences
from hfv_sim.simulator import simulate
sc = load_scenario()
res = simulate(sc, "pid", "pid")
s = score_result(res)
row, = run_batch([RunSpec(sc, "pid", "pid")])   # the compiled engine, the whole 100 s
expected = {k: v for k, v in s.items() if k not in ("bag", "metadata", "label")}
print(json.dumps({"full": s, "differ": differences({k: row[k] for k in expected}, expected, len(res.t))},
                 default=str))
"""


def _env(tmp_path) -> dict:
    return dict(os.environ, PYTHONPATH=os.pathsep.join([example_pythonpath(tmp_path / "site"),
                                                         os.environ.get("PYTHONPATH", "")]))


def test_laws_py_lists_the_example_with_its_entry_point(tmp_path):
    run = subprocess.run([sys.executable, str(ROOT / "scripts" / "laws.py")], env=_env(tmp_path),
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    for ch, cls in (("velocity", "PIDVelocity"), ("altitude", "PIDAltitude")):
        assert (f"{ch} law 'pid'  [entry point pid = hfv_example_laws.pid (hfv-example-laws 0.1.0)]  "
                f"hfv_example_laws.pid.{cls}") in run.stdout


def test_the_example_flies_the_paper_scenario_bounded_offline_and_batched(tmp_path):
    run = subprocess.run([sys.executable, "-c", FLY], env=_env(tmp_path), capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    s = out["full"]
    assert s["bounded"]["ok"] and s["states"] == 10001
    assert s["altitude"]["rms_error"]["nominal"] < 10.0 and s["altitude"]["rms_error"]["uncertain"] < 20.0
    assert s["altitude"]["max_abs_error"]["whole"] < 40.0
    assert s["velocity"]["rms_error"]["uncertain"] < 2.0 and s["velocity"]["max_abs_error"]["whole"] < 5.0
    assert s["elevator"]["time_saturated"]["whole"] < 0.5 and s["throttle"]["time_saturated"]["whole"] == 0.0
    # the compiled engine records the same law code: the same flight under the equality rule
    # (a Python branch on xp.any in the law's first-step takeover once made it re-match every step)
    assert out["differ"] == []


def test_the_example_flies_in_the_graph_with_law_and_a_swap_to_it(tmp_path):
    """--law tbc with a --swap to pid on both channels, then --law pid: each bag equals the simulator's."""
    require_ros()
    env = _env(tmp_path)
    for name, args in (("swap", ["--law", "tbc", "--swap", "0.3:both=pid"]), ("law", ["--law", "pid"])):
        common = ["--duration", "0.6", *args]
        sim = wait_script(start_script("simulate.py", *common, "--bag", str(tmp_path / f"sim-{name}"), env=env), 120)
        graph = wait_script(start_script("run_graph.py", *common, "--bag", str(tmp_path / f"graph-{name}"), "--quiet",
                                         env=env), 180)
        assert sim.returncode == 0, sim.stderr
        assert graph.returncode == 0, graph.stderr
        a, b = by_step(tmp_path / f"graph-{name}"), by_step(tmp_path / f"sim-{name}")
        assert differences(a, b) == []
        laws = {ch: {m["law"] for m in a[f"/hfv/{ch}/command"].values()} for ch in ("velocity", "altitude")}
        if name == "swap":
            assert laws == {"velocity": {"tbc", "pid"}, "altitude": {"tbc", "pid"}}
            assert sorted((e["step"], e["channel"], e["to_law"]) for e in a["switch"]) == [
                (30, "altitude", "pid"), (30, "velocity", "pid")]
        else:
            assert laws == {"velocity": {"pid"}, "altitude": {"pid"}}


def test_a_campaign_on_dask_workers_flies_the_example(tmp_path):
    """The campaign's Dask worker processes load the plug-in too (each at its first lookup of a law)."""
    import pyarrow.parquet as pq
    import yaml

    spec = tmp_path / "spec.yaml"
    spec.write_text(yaml.safe_dump({"name": "pid_tiny", "scenario": "paper", "duration": 1.0, "seed": 3, "samples": 1,
                                    "laws": [{"velocity": "pid", "altitude": "pid"}, {"velocity": "hb", "altitude": "hb"}],
                                    "vary": {"uncertainty.amplitude": {"uniform": [0.0, 0.4]}}}))
    run = subprocess.run([sys.executable, str(ROOT / "scripts" / "campaign.py"), str(spec), "--out", str(tmp_path / "out"),
                          "--no-progress", "--workers", "1"], env=_env(tmp_path), capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0, run.stderr
    rows = pq.read_table(tmp_path / "out" / "results.parquet").to_pylist()
    assert sorted((r["velocity_law"], r["altitude_law"]) for r in rows) == [("hb", "hb"), ("pid", "pid")]
