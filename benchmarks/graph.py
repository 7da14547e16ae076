"""Benchmark of the ROS 2 graph (issue 7): run_graph.py as a user runs it.

``run(quick=False) -> dict``:
* lockstep, five processes, the paper scenario (100 s; quick: 10 s), REPS times each,
  interleaved: the default (round trip pinned to CPUs and SCHED_FIFO where permitted,
  /clock 20 Hz, recorder) and one change at a time from it (LOCKSTEP_SETTINGS): flight
  real-time factor and whole run_graph.py wall time (start-up, stop and scoring included);
* the same in composed mode (all nodes in one process) at the default /clock rate and 100 Hz;
* realtime at the default rate (100 Hz; 100 s, quick: 3 s), /clock at 20 Hz (the default)
  and every step, and at 2x and 5x the default plant rate (200 and 500 Hz; 10 s, quick: 3 s):
  state-to-command latency median / p99 / max, late commands and CPU per node.
``quick`` (for CI trends, under a minute): one run each of the default lockstep and of
/clock every step, composed, and the realtime runs, all short.
Each figure comes from run_graph.py --stats-json. Every run also reports the load the rest
of the machine put on it meanwhile (``others_cores``: busy CPU time of the whole machine
minus that of run_graph and its children, per second of wall time), since the 2 cores
here are shared. Run: ``python benchmarks/graph.py [--quick]``.
"""
from __future__ import annotations

import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: name -> extra run_graph.py arguments; "default" is run_graph.py as it is
LOCKSTEP_SETTINGS = {
    "default": [],
    "no_cpu_pinning": ["--no-cpu-pinning"],
    "no_rt_priority": ["--no-rt-priority"],
    "no_record": ["--no-record"],
    "clock_100hz": ["--clock-rate", "100"],
}
QUICK_SETTINGS = ("default", "clock_100hz")
REPS = 5


def _busy_seconds() -> float:
    """CPU time the whole machine has spent busy (all cores), from /proc/stat."""
    fields = [int(v) for v in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
    idle = fields[3] + fields[4]  # idle + iowait
    return (sum(fields[:8]) - idle) / os.sysconf("SC_CLK_TCK")


def _children_cpu() -> float:
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def _run_graph(*args: str, timeout: float = 300.0, stall_probe_s: float = 0.0) -> dict:
    """One run_graph.py run and its figures; ``stall_probe_s`` > 0: benchmarks/stall_probe.py beside it."""
    with tempfile.TemporaryDirectory(prefix="hfv-bench-") as tmp:
        stats = Path(tmp) / "stats.json"
        bag = [] if "--no-record" in args else ["--bag", str(Path(tmp) / "bag")]
        busy0, cpu0, t0 = _busy_seconds(), _children_cpu(), time.perf_counter()
        probe = (subprocess.Popen([sys.executable, str(ROOT / "benchmarks" / "stall_probe.py"), str(stall_probe_s)],
                                  stdout=subprocess.PIPE, text=True) if stall_probe_s else None)
        proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "run_graph.py"), *args, "--quiet",
                               *bag, "--stats-json", str(stats)],
                              capture_output=True, text=True, timeout=timeout, cwd=tmp)
        outer = time.perf_counter() - t0
        stalls = json.loads(probe.communicate(timeout=timeout)[0]) if probe else None
        others = (_busy_seconds() - busy0 - (_children_cpu() - cpu0)) / outer
        if proc.returncode != 0:
            raise RuntimeError(f"run_graph {' '.join(args)} failed ({proc.returncode}):\n{proc.stderr[-3000:]}")
        data = json.loads(stats.read_text())
    plant = data["plant"]
    wall = plant["wall_time"]
    all_cpus = sorted(os.sched_getaffinity(0))
    return {
        "sim_time_s": plant["sim_time"], "flight_wall_s": round(wall, 3), "rtf": round(plant["rtf"], 2),
        "run_graph_wall_s": round(outer, 2), "ready_s": round(data["ready_time"], 2),
        "clock_rate": plant["clock_rate"], "clock_published": plant["clock_published"],
        "latency_ms": {k: round(v * 1e3, 3) for k, v in plant["latency"]["both"].items() if k != "n"},
        "late_commands": plant["late"], "faults": plant["faults"], "others_cores": round(max(others, 0.0), 2),
        "cpu_percent_of_one_core": {name: round(cpu / wall * 100, 1) for name, cpu in data["cpu_flight_s"].items()},
        "scheduling": {name: f"{'cpu ' + '+'.join(map(str, sc['cpus'])) if sc['cpus'] != all_cpus else 'any cpu'}, "
                             f"{sc['fifo']}/{sc['threads']} threads SCHED_FIFO {sc['fifo_priorities']}"
                       for name, sc in data.get("scheduling", {}).items()},
        **({"machine_stall_probe": stalls} if stalls else {}),
    }


def _summary(runs: list) -> dict:
    """Median and range of the figures that matter over repeated runs."""
    out = {"n": len(runs)}
    for key in ("rtf", "run_graph_wall_s", "flight_wall_s", "others_cores"):
        values = [r[key] for r in runs]
        out[key] = {"median": round(statistics.median(values), 2), "min": min(values), "max": max(values)}
    cpu = {}
    for r in runs:
        for name, share in r["cpu_percent_of_one_core"].items():
            cpu.setdefault(name, []).append(share)
    out["cpu_percent_median"] = {name: round(statistics.median(v), 1) for name, v in cpu.items()}
    out["latency_p50_ms_median"] = round(statistics.median(r["latency_ms"]["p50"] for r in runs), 3)
    return out


def run(quick: bool = False) -> dict:
    lock_s = "10" if quick else "100"
    rt_s = "3" if quick else "100"
    reps = 1 if quick else REPS
    machine = {"cpus": os.cpu_count(), "load_avg_1min_at_start": os.getloadavg()[0]}
    sweep = {}
    for _ in range(reps):  # interleaved, so a burst of load elsewhere hits every setting alike
        for key, extra in LOCKSTEP_SETTINGS.items():
            if quick and key not in QUICK_SETTINGS:
                continue
            sweep.setdefault(key, []).append(_run_graph("--duration", lock_s, *extra))
    return {
        "machine": machine,
        "lockstep": {key: _summary(runs) for key, runs in sweep.items()},
        "lockstep_runs": sweep,
        "lockstep_composed": _run_graph("--duration", lock_s, "--composed"),
        "lockstep_composed_clock_100hz": _run_graph("--duration", lock_s, "--composed", "--clock-rate", "100"),
        "realtime": _run_graph("--duration", rt_s, "--realtime", stall_probe_s=float(rt_s) + 3),
        "realtime_clock_100hz": _run_graph("--duration", rt_s, "--realtime", "--clock-rate", "100"),
        **{f"realtime_rate_{rate}hz": _run_graph("--duration", "3" if quick else "10", "--realtime", "--rate", str(rate))
           for rate in (200, 500)},
    }


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT / "scripts"))
    import _bootstrap

    _bootstrap.ensure()
    print(json.dumps(run(quick="--quick" in sys.argv), indent=1))
