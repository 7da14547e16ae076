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

``--compare CHECKOUT ...`` (A/B): instead, the default lockstep run (``--duration`` s, whole
run_graph.py wall included) and a realtime run (``--realtime-duration`` s) of this checkout
and of each other checkout (its own scripts/run_graph.py and ros2_ws), alternated ``--reps``
times so that the machine's slower spells hit each alike; medians per checkout.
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
sys.path.insert(0, str(ROOT / "scripts"))
import _bootstrap  # noqa: E402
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


def _run_graph(*args: str, timeout: float = 300.0, stall_probe_s: float = 0.0, root: Path | None = None) -> dict:
    """One run_graph.py run and its figures; ``stall_probe_s`` > 0: benchmarks/stall_probe.py
    beside it. ``root``: run that checkout's run_graph.py as a user would, its environment
    check included (it re-executes into its own ros2_ws), instead of this one's in this
    environment."""
    env = None
    if root is not None:
        env = {k: v for k, v in os.environ.items() if k != _bootstrap.READY_VAR}
    with tempfile.TemporaryDirectory(prefix="hfv-bench-") as tmp:
        stats = Path(tmp) / "stats.json"
        bag = [] if "--no-record" in args else ["--bag", str(Path(tmp) / "bag")]
        busy0, cpu0, t0 = _busy_seconds(), _children_cpu(), time.perf_counter()
        probe = (subprocess.Popen([sys.executable, str(ROOT / "benchmarks" / "stall_probe.py"), str(stall_probe_s)],
                                  stdout=subprocess.PIPE, text=True) if stall_probe_s else None)
        proc = subprocess.run([sys.executable, str((root or ROOT) / "scripts" / "run_graph.py"), *args, "--quiet",
                               *bag, "--stats-json", str(stats)],
                              capture_output=True, text=True, timeout=timeout, cwd=tmp, env=env)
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


def compare(roots: list, reps: int, lock_s: float, rt_s: float) -> dict:
    """A/B: per checkout, ``reps`` default lockstep runs and ``reps`` realtime runs, alternated
    checkout by checkout (each checkout's own run_graph.py), and their medians."""
    runs = {str(r): {"lockstep": [], "realtime": []} for r in roots}
    for _ in range(reps):
        for r in roots:
            runs[str(r)]["lockstep"].append(_run_graph("--duration", f"{lock_s:g}", root=r))
        for r in roots:
            if rt_s > 0:
                runs[str(r)]["realtime"].append(_run_graph("--duration", f"{rt_s:g}", "--realtime", root=r))
    out = {}
    for r, got in runs.items():
        lock, rt = got["lockstep"], got["realtime"]
        out[r] = {"lockstep": _summary(lock), "realtime_p99_ms": [x["latency_ms"]["p99"] for x in rt],
                  "realtime_p50_ms": [x["latency_ms"]["p50"] for x in rt],
                  "realtime_late": [x["late_commands"] for x in rt],
                  "realtime_others_cores": [x["others_cores"] for x in rt]}
        if rt:
            out[r]["realtime_p99_ms_median"] = statistics.median(out[r]["realtime_p99_ms"])
    return {"machine": {"cpus": os.cpu_count(), "load_avg_1min_at_start": os.getloadavg()[0]},
            "compare": out, "runs": runs}


def _print_compare(res: dict) -> None:
    for r, c in res["compare"].items():
        lk = c["lockstep"]
        line = (f"{r}: lockstep RTF {lk['rtf']['median']}x [{lk['rtf']['min']}-{lk['rtf']['max']}], "
                f"whole run {lk['run_graph_wall_s']['median']} s [{lk['run_graph_wall_s']['min']}-"
                f"{lk['run_graph_wall_s']['max']}], others {lk['others_cores']['median']} cores")
        if c["realtime_p99_ms"]:
            line += f"; realtime p99 {c['realtime_p99_ms']} ms (median {c['realtime_p99_ms_median']}), late {c['realtime_late']}"
        print(line)
        print(f"  cpu % of a core (lockstep medians): {lk['cpu_percent_median']}")


def main(argv=None) -> int:
    import argparse
    ap = argparse.ArgumentParser(description="Benchmark of the ROS 2 graph through run_graph.py (JSON on stdout).")
    ap.add_argument("--quick", action="store_true", help="short runs for CI trends (under a minute)")
    ap.add_argument("--compare", nargs="+", metavar="CHECKOUT", type=Path,
                    help="A/B: alternate the default lockstep and a realtime run of this checkout and of each "
                         "CHECKOUT (a tree with its own scripts/run_graph.py)")
    ap.add_argument("--reps", type=int, default=3, help="--compare: runs per checkout and mode (default 3)")
    ap.add_argument("--duration", type=float, default=100.0, help="--compare: lockstep duration, s (default 100)")
    ap.add_argument("--realtime-duration", type=float, default=30.0,
                    help="--compare: realtime duration, s (default 30; 0: none)")
    ap.add_argument("--table", action="store_true", help="--compare: a summary per checkout instead of JSON")
    args = ap.parse_args(argv)
    _bootstrap.ensure()
    if not args.compare:
        print(json.dumps(run(quick=args.quick), indent=1))
        return 0
    roots = [ROOT] + [p.resolve() for p in args.compare]
    for r in roots:
        if not (r / "scripts" / "run_graph.py").is_file():
            print(f"graph.py: {r} has no scripts/run_graph.py", file=sys.stderr)
            return 2
    if args.reps < 1 or args.duration <= 0 or args.realtime_duration < 0:
        print("graph.py: --reps >= 1, --duration > 0 and --realtime-duration >= 0 are required", file=sys.stderr)
        return 2
    res = compare(roots, args.reps, args.duration, args.realtime_duration)
    if args.table:
        _print_compare(res)
    else:
        print(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
