"""Campaign throughput (issues 12, 14 and 20): runs of the robustness study (100 s paper scenario,
HB and TBC, per-coefficient uncertainty) flown with the batched engine (the default, compiled),
on 1 local worker, on 2 local workers (LocalCluster) and through a Dask scheduler and 2 workers
started with scripts/dask_scheduler.py and scripts/dask_worker.py; and on 2 local workers with
the numpy engine (campaign engine "numpy"), in the same invocation. Reported: runs per second
and simulated seconds per wall second (wall times include starting the cluster and writing
the Parquet parts, as a user sees them), parallel efficiency = throughput on N workers /
(N x throughput on 1), and the CPU time of the worker processes (runs per CPU second: what
the machine's other users do not change). Each case also reports its batches' own wall time
(``batch_s``: per chunk, the sum of its rows' wall_time, i.e. run_batch's stepping, set-up and
results) and ``outside_batch_s`` = wall - sum(batch_s) / workers: what the campaign costs
beyond stepping its batches on balanced workers (cluster start-up, worker imports, the
chunks' scenarios, transfer, Parquet, shutdown, a worker left idle at the end). The machine is
shared: wall figures are loaded ones.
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

use_sources("hfv_tools", "hfv_plant", "hfv_control", "hfv_sim", "hfv_campaign")

from hfv_campaign.engine import default_chunk  # noqa: E402
from hfv_campaign.runner import run_campaign  # noqa: E402
from hfv_campaign.spec import load_spec, parse_spec, rescaled  # noqa: E402

WORKERS = 2


def _spec(runs: int, duration: float | None):
    """``runs`` runs of the robustness study (half HB, half TBC), at ``duration`` (None: 100 s)."""
    spec = rescaled(load_spec("robustness"), runs // 2)
    return parse_spec({**spec.raw, "name": "bench", "duration": duration, "figures": "none"}
                      if duration else {**spec.raw, "name": "bench", "figures": "none"}, "bench")


def _children_cpu() -> float:
    t = os.times()
    return t.children_user + t.children_system


def _measure(spec, chunk: int, workers: int, on_exit=None, engine: str = "batch", **where) -> dict:
    """One campaign; CPU time of the worker processes from the rusage of reaped children
    (``on_exit`` stops an external cluster so that its processes are reaped too)."""
    cpu0 = _children_cpu()
    with tempfile.TemporaryDirectory(prefix="hfv-bench-campaign-") as tmp:
        t0 = time.perf_counter()
        table = run_campaign(spec, Path(tmp) / "out", progress=False, chunk=chunk, engine=engine,
                             **({"workers": workers} if "scheduler" not in where else {}), **where)
        wall = time.perf_counter() - t0
    if on_exit:
        on_exit()
    cpu = _children_cpu() - cpu0
    simulated = sum(table.column("simulated_s").to_pylist())
    n = len(table)
    walls = table.column("wall_time").to_pylist()
    batch = [sum(walls[i:i + chunk]) for i in range(0, n, chunk)]
    return {"runs": n, "batch_s": [round(b, 2) for b in batch],
            "outside_batch_s": round(wall - sum(batch) / workers, 2), "bounded": sum(table.column("bounded").to_pylist()), "wall_s": round(wall, 2),
            "runs_per_s": round(n / wall, 2), "simulated_s_per_wall_s": round(simulated / wall, 1),
            "worker_cpu_s": round(cpu, 1), "runs_per_cpu_s": round(n / cpu, 2) if cpu > 0 else None}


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


def _stop(procs):
    for p in reversed(procs):
        os.killpg(p.pid, signal.SIGTERM)
        p.wait(timeout=60)


def run(quick: bool = False) -> dict:
    runs, duration = (40, 5.0) if quick else (4000, None)
    spec = _spec(runs, duration)
    # the default chunk of WORKERS workers (2000), the same for every case
    chunk = default_chunk("batch", runs, WORKERS) if not quick else 10
    out = {"cores": os.cpu_count(), "load_average": [round(v, 1) for v in os.getloadavg()],
           "study": {"runs": runs, "simulated_s_per_run": spec.duration or 100.0, "engine": "batch", "chunk": chunk}}
    out["local_1_worker"] = _measure(spec, chunk, 1)
    out[f"local_{WORKERS}_workers"] = _measure(spec, chunk, WORKERS)
    # the numpy engine (before the compiled one) in the same invocation, for the ratio
    out[f"numpy_local_{WORKERS}_workers"] = _measure(spec, chunk, WORKERS, engine="numpy")
    out["compiled_over_numpy"] = round(out[f"local_{WORKERS}_workers"]["runs_per_s"]
                                       / out[f"numpy_local_{WORKERS}_workers"]["runs_per_s"], 2)
    address, procs = _cluster(WORKERS)
    try:
        out[f"dask_scheduler_{WORKERS}_workers"] = _measure(spec, chunk, WORKERS, on_exit=lambda: _stop(procs),
                                                            scheduler=address)
    finally:
        if any(p.poll() is None for p in procs):
            _stop(procs)
    one = out["local_1_worker"]["runs_per_s"]
    for key in (f"local_{WORKERS}_workers", f"dask_scheduler_{WORKERS}_workers"):
        out[key]["parallel_efficiency"] = round(out[key]["runs_per_s"] / (WORKERS * one), 3)
    out["load_average_after"] = [round(v, 1) for v in os.getloadavg()]
    return out


if __name__ == "__main__":
    print(json.dumps(run(quick="--quick" in sys.argv), indent=1))
