"""`python scripts/campaign.py SPEC --out DIR [--runs N] [--workers N] [--scheduler ADDRESS]`
and `python scripts/campaign.py --rerun DIR RUN_ID --bag PATH`.

SPEC is a built-in study (robustness, stability_velocity, stability_altitude, fwnn_size) or a YAML
file (hfv_campaign.spec). Writes DIR/results.parquet (one row per run) and the figures.
A bad spec or argument is one line and exit 2, before anything runs; an interrupted
campaign exits 130 and resumes when started again with the same --out.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from .engine import DEFAULT_CHUNK, ENGINES, default_chunk
from .spec import SpecError, expand, load_spec, parse_spec, rescaled, studies

def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="campaign.py", description=__doc__.splitlines()[0])
    p.add_argument("spec", nargs="?", help=f"a study ({', '.join(studies())}) or a spec YAML file")
    p.add_argument("--out", metavar="DIR", help="results folder (resumed if it holds this campaign)")
    p.add_argument("--runs", type=int, metavar="N",
                   help="N samples (sampled studies) or N points per grid axis (grid studies)")
    p.add_argument("--workers", type=int, metavar="N", help="local worker processes (default: every core)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--chunk", type=int, default=None, metavar="N",
                   help=f"runs per task and Parquet part (default: at most {DEFAULT_CHUNK['batch']}, scalar "
                        f"engine {DEFAULT_CHUNK['scalar']}, and at least one task per worker)")
    p.add_argument("--engine", choices=ENGINES, default=None,
                   help="batch: each chunk flown as one batch (hfv_sim.batch); scalar: run by run, each "
                        "run's control-step cost measured (default: the spec's engine key, else batch)")
    p.add_argument("--no-references", action="store_true",
                   help="the laws' rows only: the spec with references: false (the oracle bound not flown)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--rerun", nargs=2, metavar=("DIR", "RUN_ID"), help="re-fly one row of DIR and write its bag")
    p.add_argument("--bag", metavar="PATH", help="with --rerun: the bag to write")
    return p


def _fail(msg: str) -> int:
    print(f"campaign.py: error: {msg}", file=sys.stderr)
    return 2


def rerun(out: Path, run_id: int, bag: str) -> int:
    """Fly one row again from the campaign's spec and seed, write its bag, compare its score with the row."""
    import pyarrow.parquet as pq

    from hfv_sim.equality import same
    from hfv_tools.score import score_bag

    from .engine import (TIMING_COLUMNS, TRACE_COLUMNS, reference_columns, row_from_score, step_cost_us,
                         trace_chattering)
    from .runner import RESULTS, load_manifest

    spec, _ = load_manifest(out)
    run = next((r for r in expand(spec) if r["run_id"] == run_id), None)
    if run is None:
        return _fail(f"--rerun: no run {run_id} in {out}")
    if Path(bag).exists():
        return _fail(f"--bag {bag} exists already: choose another path")
    table = pq.read_table(out / RESULTS).to_pylist()
    stored = next((r for r in table if r["run_id"] == run_id), None)
    if stored is None:
        return _fail(f"--rerun: run {run_id} has not finished in {out} (resume the campaign first)")
    from .engine import fly

    res = fly(spec, run, bag)
    steps = len(res.t)   # a row equals its rerun under the one equality rule (hfv_sim.equality)
    row = row_from_score(run, score_bag(bag), res.diverged, float(res.t[-1]), res.wall_time, step_cost_us(res),
                         trace_chattering(res))
    if spec.references:
        row.update(reference_columns(spec, [run])[0])
    # a batched row has no trace columns (NaN): the rerun's own are printed, not compared
    diff = [k for k in stored if k not in TIMING_COLUMNS and not same(stored[k], row.get(k), steps)
            and not (k in TRACE_COLUMNS and math.isnan(stored[k]))]
    print(f"bag: {bag}")
    for k in stored:
        if k not in TIMING_COLUMNS and not isinstance(stored[k], list):
            print(f"{k:<28} {stored[k]!s:<24} {row.get(k)!s:<24}{'' if k not in diff else '  DIFFERS'}")
    print("rerun equals the row" if not diff else f"rerun differs from the row in {', '.join(diff)}")
    return 0 if not diff else 1


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    if args.rerun:
        if not args.bag:
            return _fail("--rerun needs --bag PATH")
        try:
            run_id = int(args.rerun[1])
        except ValueError:
            return _fail(f"--rerun: RUN_ID must be an integer, got {args.rerun[1]!r}")
        try:
            return rerun(Path(args.rerun[0]), run_id, args.bag)
        except SpecError as exc:
            return _fail(str(exc))
    if not args.spec or not args.out:
        return _fail("give SPEC and --out DIR (or --rerun DIR RUN_ID --bag PATH)")
    for name in ("runs", "workers", "chunk"):
        value = getattr(args, name)
        if value is not None and value < 1:
            return _fail(f"--{name} must be an integer >= 1, got {value}")
    try:
        spec = load_spec(args.spec)
        if args.runs:
            spec = rescaled(spec, args.runs)
        if args.no_references:
            spec = parse_spec({**spec.raw, "references": False}, spec.name)
        from .families import resolve
        spec = resolve(spec, Path(args.out))   # keep: flyable: the kept draws, chosen once
        from .runner import Interrupted, planned_workers, prepare, run_campaign
        engine = args.engine or spec.engine
        prepare(spec, Path(args.out), args.chunk or default_chunk(
            engine, sum(1 for _ in expand(spec)), planned_workers(args.workers, args.scheduler)))
    except (SpecError, ValueError) as exc:
        return _fail(str(exc))
    except OSError as exc:
        return _fail(f"--out {args.out}: {exc.strerror or exc}")
    try:
        table = run_campaign(spec, Path(args.out), workers=args.workers, scheduler=args.scheduler,
                             chunk=args.chunk, progress=not args.no_progress, engine=engine)
    except (Interrupted, KeyboardInterrupt) as exc:
        print(f"campaign.py: interrupted ({exc or 'SIGINT'}): finished runs are in {args.out}; "
              f"run the same command again to resume", file=sys.stderr)
        return 130
    from .figures import draw

    figures = draw(table, spec, Path(args.out))
    bounded = sum(table.column("bounded").to_pylist())
    print(f"{spec.name}: {len(table)} runs, {bounded} bounded; {Path(args.out) / 'results.parquet'}")
    for f in figures:
        print(f"figure: {f}")
    return 0
