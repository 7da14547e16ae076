"""Campaign throughput (issue 12): runs per second and simulated seconds per wall second of one
small study, on 1 local worker, on every local core (LocalCluster), and through a Dask
scheduler and workers started with scripts/dask_scheduler.py and scripts/dask_worker.py;
parallel efficiency = throughput on N workers / (N x throughput on 1). Wall times include
starting the cluster and writing the Parquet parts, as a user sees them.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from benchmarks._support import ROOT, use_sources  # noqa: E402

use_sources("hfv_tools", "hfv_plant", "hfv_control", "hfv_campaign")

from hfv_campaign.runner import run_campaign  # noqa: E402
from hfv_campaign.spec import parse_spec  # noqa: E402


def _spec(samples: int, duration: float):
    return parse_spec({"name": "bench", "scenario": "paper", "duration": duration, "seed": 1, "samples": samples,
                       "uncertainty_mode": "independent", "laws": [{"velocity": "hb", "altitude": "hb"}],
                       "vary": {"uncertainty.start": duration / 2, "uncertainty.amplitude": {"uniform": [0, 0.4]},
                                "uncertainty.ramp": 1.0}})


def _measure(spec, **where) -> dict:
    with tempfile.TemporaryDirectory(prefix="hfv-bench-campaign-") as tmp:
        t0 = time.perf_counter()
        table = run_campaign(spec, Path(tmp) / "out", progress=False, **where)
        wall = time.perf_counter() - t0
    simulated = sum(table.column("simulated_s").to_pylist())
    return {"runs": len(table), "wall_s": round(wall, 2), "runs_per_s": round(len(table) / wall, 3),
            "simulated_s_per_wall_s": round(simulated / wall, 2)}


def _cluster(workers: int):
    """A scheduler and ``workers`` worker processes, as a user starts them; yields its address."""
    tmp = tempfile.mkdtemp(prefix="hfv-bench-dask-")
    info = Path(tmp) / "scheduler.json"
    scripts = ROOT / "scripts"
    procs = [subprocess.Popen([sys.executable, str(scripts / "dask_scheduler.py"), "--port", "0", "--no-dashboard",
                               "--scheduler-file", str(info)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)]
    deadline = time.monotonic() + 120
    while not (info.exists() and info.stat().st_size > 0):
        if time.monotonic() > deadline or procs[0].poll() is not None:
            raise RuntimeError("the Dask scheduler did not start")
        time.sleep(0.05)
    address = json.loads(info.read_text())["address"]
    procs.append(subprocess.Popen([sys.executable, str(scripts / "dask_worker.py"), address, "--nworkers",
                                   str(workers), "--no-dashboard"], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL, start_new_session=True))
    return address, procs


def run(quick: bool = False) -> dict:
    cores = os.cpu_count() or 1
    spec = _spec(4 if quick else 4 * cores, 2.0 if quick else 20.0)
    out = {"cores": cores, "study": {"runs": spec.samples, "simulated_s_per_run": spec.duration}}
    out["local_1_worker"] = _measure(spec, workers=1)
    out["local_all_cores"] = _measure(spec, workers=cores)
    address, procs = _cluster(cores)
    try:
        out["dask_scheduler"] = _measure(spec, scheduler=address)
    finally:
        for p in reversed(procs):
            os.killpg(p.pid, signal.SIGTERM)
            p.wait(timeout=60)
    one = out["local_1_worker"]["runs_per_s"]
    for key in ("local_all_cores", "dask_scheduler"):
        out[key]["parallel_efficiency"] = round(out[key]["runs_per_s"] / (cores * one), 3)
    return out


if __name__ == "__main__":
    print(json.dumps(run(quick="--quick" in sys.argv), indent=1))
