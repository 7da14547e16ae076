#!/usr/bin/env python3
"""Measure every hot path and print the figures (issue 7): python scripts/bench.py [--quick] [--json].

Each module under benchmarks/ has run(quick) -> dict of figures; this script runs them in one
invocation on this machine, so ratios between them (graph vs offline) compare like with like.
--quick is a short version for CI trends, not for the README.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()

import argparse  # noqa: E402
import importlib  # noqa: E402
import json  # noqa: E402
import os  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
MODULES = ("plant_step", "control_step", "batch", "bag_tools", "graph", "foxglove", "campaign")


def machine() -> dict:
    cpu = ""
    try:
        cpu = next(line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(), "platform": platform.platform()}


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
    """Figures that compare modules measured in this one invocation (issue 7, item 2)."""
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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="short run (under a minute) for CI trends")
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    ap.add_argument("--only", action="append", choices=MODULES, help="run only these benchmark modules")
    args = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    results = {"machine": machine(), "quick": args.quick}
    for name in args.only or MODULES:
        start = time.perf_counter()
        if not args.json:
            print(f"running benchmarks/{name}.py ...", file=sys.stderr, flush=True)
        module = importlib.import_module(f"benchmarks.{name}")
        results[name] = module.run(quick=args.quick)
        results[name]["bench_wall_s"] = round(time.perf_counter() - start, 2)
    derived = ratios(results)
    if derived:
        results["derived"] = derived
    if args.json:
        print(json.dumps(results, indent=1, default=float))
        return 0
    rows = {}
    for name in [*(args.only or MODULES), *(["derived"] if derived else [])]:
        flatten(name, results[name], rows)
    width = max(len(k) for k in rows)
    print(f"machine: {results['machine']['cpu']} ({results['machine']['cores']} cores), Python {results['machine']['python']}")
    for key, value in rows.items():
        shown = f"{value:.4g}" if isinstance(value, float) else str(value)
        print(f"{key:<{width}}  {shown}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
