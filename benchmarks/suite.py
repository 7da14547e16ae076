"""Every benchmark module in one invocation, as a table, JSON or the docs' performance page.

``python scripts/bench.py [--quick] [--json] [--only NAME] [--markdown FILE]``. Each module
under benchmarks/ has ``run(quick) -> dict`` of figures; running them in one invocation on
one machine makes ratios between them (graph vs offline) compare like with like. The
markdown page carries the provenance of every figure (machine, date, tree, the load before
and after each module, the command that measured it), so no figure is typed by hand.
"""
from __future__ import annotations

import argparse
import datetime
import importlib
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MODULES = ("plant_step", "control_step", "batch", "bag_tools", "graph", "foxglove", "campaign")


#: The speed targets, written once: figure (dotted key of the results) -> (at least | at most, bound, what).
TARGETS = {
    "derived.offline_hb_rtf": ("at least", 100, "offline closed loop (HB, 100 s), x real time"),
    "graph.lockstep.default.rtf.median": ("at least", 12, "five-process lockstep graph in flight, x real time"),
    "graph.lockstep.default.run_graph_wall_s.median": ("at most", 10, "a whole run_graph.py, start-up and score "
                                                                      "included, s"),
    "graph.realtime.latency_ms.p99": ("at most", 2, "realtime 100 Hz, state-to-command p99, ms"),
    "graph.realtime.late_commands.velocity": ("at most", 0, "realtime 100 Hz, late velocity commands"),
    "graph.realtime.late_commands.altitude": ("at most", 0, "realtime 100 Hz, late altitude commands"),
    "bag_tools.score_100s_1MiB_chunks.score_s": ("at most", 0.5, "scoring a 100 s bag, s"),
    "campaign.local_2_workers.runs_per_s": ("at least", 50, "campaign on two local workers, runs/s"),
}


def machine() -> dict:
    cpu, mem_gib = "", None
    try:
        cpu = next(line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name"))
        kib = next(int(line.split()[1]) for line in open("/proc/meminfo") if line.startswith("MemTotal"))
        mem_gib = round(kib / 2 ** 20, 1)
    except (OSError, StopIteration, ValueError):
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "memory_gib": mem_gib, "python": platform.python_version(),
            "platform": platform.platform(), "sched_fifo": _can_fifo()}


def _can_fifo() -> bool:
    """Whether this user may set SCHED_FIFO (the graph's figures depend on it)."""
    try:
        old = os.sched_getscheduler(0), os.sched_getparam(0)
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(1))
        os.sched_setscheduler(0, old[0], old[1])
        return True
    except (PermissionError, OSError):
        return False


def tree() -> str:
    """The commit measured (with ``+changes`` when the work tree differs from it)."""
    try:
        head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return head + (" +changes" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def flatten(prefix: str, value, out: dict) -> None:
    """Nested figures as dotted keys; lists (every single run) are left to --json."""
    if isinstance(value, list):
        return
    if isinstance(value, dict):
        for key, sub in value.items():
            flatten(f"{prefix}.{key}" if prefix else str(key), sub, out)
    else:
        out[prefix] = value


def ratios(results: dict) -> dict:
    """Figures that compare modules measured in this one invocation."""
    out = {}
    loop = results.get("control_step", {}).get("closed_loop_s", {}).get("hb")
    graph = results.get("graph", {})
    if loop and graph:
        offline_rtf = loop["simulated_s"] / loop["median_s"]
        out["offline_hb_rtf"] = round(offline_rtf, 1)
        for key, fig in graph.get("lockstep", {}).items():
            out[f"graph_lockstep_{key}_over_offline"] = round(fig["rtf"]["median"] / offline_rtf, 3)
        if "lockstep_composed" in graph:
            out["graph_composed_over_offline"] = round(graph["lockstep_composed"]["rtf"] / offline_rtf, 3)
    return out


def _utc() -> str:
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")


def run_all(modules, quick: bool, say=lambda text: None) -> dict:
    """Run the modules in order; each with its wall time and the load average around it."""
    sys.path.insert(0, str(ROOT))
    results = {"machine": machine(), "quick": quick, "tree": tree(), "started": _utc(), "provenance": {}}
    for name in modules:
        say(f"running benchmarks/{name}.py ...")
        load_before, start = os.getloadavg()[0], time.perf_counter()
        results[name] = importlib.import_module(f"benchmarks.{name}").run(quick=quick)
        results[name]["bench_wall_s"] = round(time.perf_counter() - start, 2)
        results["provenance"][name] = {"load_before": round(load_before, 2),
                                       "load_after": round(os.getloadavg()[0], 2), "finished": _utc()}
    derived = ratios(results)
    if derived:
        results["derived"] = derived
    return results


def _shown(value) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def table(results: dict, modules) -> str:
    rows = {}
    for name in [*modules, *(["derived"] if "derived" in results else [])]:
        flatten(name, results[name], rows)
    width = max(len(k) for k in rows)
    m = results["machine"]
    lines = [f"machine: {m['cpu']} ({m['cores']} cores), Python {m['python']}"]
    lines += [f"{key:<{width}}  {_shown(value)}" for key, value in rows.items()]
    return "\n".join(lines)


def _summary(name: str) -> str:
    """The first paragraph of a benchmark module's docstring, on one line."""
    doc = importlib.import_module(f"benchmarks.{name}").__doc__ or ""
    return " ".join(doc.strip().split("\n\n")[0].split())


def markdown(results: dict, modules) -> str:
    """The performance page: provenance first, then every figure of every module."""
    m, quick = results["machine"], results["quick"]
    flag = " --quick" if quick else ""
    out = ["# Performance (measured)", "",
           "<!-- Written by `python scripts/bench.py --markdown FILE`: do not edit by hand, re-measure. -->", "",
           f"Every figure below was measured by `python scripts/bench.py{flag} --markdown` in one "
           f"invocation, on the machine and at the time stated here; none is typed by hand. "
           "Wall-time figures on a shared machine are only meaningful beside its load, which is given "
           "for each module (1-minute load average before and after it ran).", ""]
    if quick:
        out += ["!!! warning \"A quick run\"",
                "    `--quick` runs every benchmark short (10 s scenarios instead of 100 s, fewer repeats, "
                "small campaigns): the figures show trends and orders of magnitude, not the targets' "
                "measurements. Re-measure without `--quick` on a quiet machine for those.", ""]
    out += ["| provenance | |", "|---|---|",
            f"| date | {results['started']} |",
            f"| tree | `{results['tree']}` |",
            f"| machine | {m['cpu'] or 'unknown CPU'}, {m['cores']} cores, {m['memory_gib']} GiB |",
            f"| software | Python {m['python']}, {m['platform']} |",
            f"| SCHED_FIFO permitted | {'yes' if m['sched_fifo'] else 'no'} |",
            f"| mode | {'quick' if quick else 'full'} |", ""]
    flat = {}
    for name in [*modules, "derived"]:
        if name in results:
            flatten(name, results[name], flat)
    out += ["## Against the targets", "", "| target | bound | measured | met |", "|---|---|---|---|"]
    for key, (sense, bound, what) in TARGETS.items():
        value = flat.get(key)
        met = "not measured" if value is None else "quick run: not judged" if quick else \
            ("yes" if (value >= bound if sense == "at least" else value <= bound) else "**no**")
        out.append(f"| {what} (`{key}`) | {sense} {bound} | {'' if value is None else _shown(value)} | {met} |")
    out.append("")
    for name in modules:
        prov = results["provenance"][name]
        rows = {}
        flatten("", results[name], rows)
        out += [f"## `{name}`", "", _summary(name), "",
                f"Re-measure: `python scripts/bench.py{flag} --only {name}`; ran {results[name]['bench_wall_s']} s, "
                f"finished {prov['finished']}, load average {prov['load_before']} before, {prov['load_after']} after.",
                "", "| figure | value |", "|---|---|"]
        out += [f"| `{key}` | {_shown(value)} |" for key, value in rows.items() if key != "bench_wall_s"]
        out.append("")
    if "derived" in results:
        out += ["## Ratios across modules", "",
                "Measured in the same invocation: the graph's real-time factor over the offline loop's.", "",
                "| figure | value |", "|---|---|"]
        out += [f"| `{key}` | {_shown(value)} |" for key, value in results["derived"].items()]
        out.append("")
    return "\n".join(out)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="bench.py", description="Measure every hot path and print the figures.")
    p.add_argument("--quick", action="store_true", help="short run (a few minutes) for trends, not for the targets")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p.add_argument("--only", action="append", choices=MODULES, help="run only these benchmark modules (repeatable)")
    p.add_argument("--markdown", metavar="FILE",
                   help="also write the figures with their provenance as a Markdown page "
                        "(the docs' performance page: docs/results/performance.md)")
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    modules = tuple(args.only or MODULES)
    results = run_all(modules, args.quick, say=lambda t: args.json or print(t, file=sys.stderr, flush=True))
    if args.markdown:
        Path(args.markdown).write_text(markdown(results, modules))
    print(json.dumps(results, indent=1, default=float) if args.json else table(results, modules))
    return 0
