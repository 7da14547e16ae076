"""`python scripts/verdict.py [--out DIR] [--runs N] [--workers N] [--study S ...]`: the whole
verdict from nothing, in one command, resumable.

1. Flies every family study (``families.FAMILY_STUDIES``: each law of the study with its
   oracle version, every row with the bound's and the screen's columns) and the stability
   grids (``STABILITY_STUDIES``, claim C3) into DIR/<study> with the campaign runner: a
   finished study is read back, an interrupted one resumed (run the same command again), a
   ``keep: flyable`` study's draws chosen once (families.resolve).
2. Times claim C2's control steps (benchmarks/control_step.py, quick) unless ``--no-claim2``.
3. Writes, under the repository: docs/claims.json (C1-C5 on ``heldout``, claims.claims),
   docs/claims_families.json ({study: claims.family_report}), the figures in docs/figures/
   (claims_paired.png, heldout_ecdf.png, families_*.png), docs/claims_table.md (generated
   whole), and the marked blocks of README.md, docs/verdict.md and docs/questions.md
   (family_tables.rewrite): every number of those pages is this command's.

``--runs N`` flies N draws per study (N points per grid axis), to try the command: give it
its own ``--out``, the runner refuses to mix two sizes in one folder. ``--report-only`` flies
nothing: steps 2-3 from the studies whose results DIR holds already (the others left out).
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

from . import families

#: the stability-grid studies of claim C3
STABILITY_STUDIES = ("stability_altitude", "stability_velocity")
#: the study whose rows the C1-C5 table of docs/claims.json reads
HELDOUT = "heldout"
#: the hand-written pages whose marked blocks the command fills, relative to the repository
PAGES = ("README.md", "docs/verdict.md", "docs/questions.md")


def fly(study: str, out: Path, runs: int | None, workers: int | None, progress: bool) -> tuple:
    """One study (a name of hfv_campaign/studies or a YAML file) flown, resumed or read back into
    ``out``/<its name>; (its name, its rows), with its figures drawn there."""
    from .families import resolve
    from .figures import draw
    from .runner import run_campaign
    from .spec import load_spec, rescaled

    spec = load_spec(study)
    spec = resolve(rescaled(spec, runs) if runs else spec, out / spec.name)
    t0 = time.perf_counter()
    table = run_campaign(spec, out / spec.name, workers=workers, progress=progress)
    print(f"verdict: {spec.name}: {len(table)} runs in {out / spec.name} ({time.perf_counter() - t0:.0f} s)", flush=True)
    draw(table, spec, out / spec.name)
    return spec.name, table.to_pylist()


def read_back(study: str, out: Path, *_) -> tuple | None:
    """``--report-only``: (name, rows) of a study whose results ``out``/<its name> holds, else None."""
    from .claims import read_rows
    from .spec import load_spec

    name = load_spec(study).name
    if not (out / name / "results.parquet").is_file():
        print(f"verdict: {name}: no results in {out / name}, left out", flush=True)
        return None
    return name, read_rows(out / name)


def flown(folder: Path) -> str:
    """When a campaign's table was written (UTC, to the minute)."""
    t = (Path(folder) / "results.parquet").stat().st_mtime
    return datetime.fromtimestamp(t, timezone.utc).strftime("%Y-%m-%d %H:%M UTC")


def write_docs(root: Path, family_rows: dict, stability: dict, claim2: dict | None, out: Path, command: str) -> list:
    """Every file of step 3 from the flown rows; the paths written."""
    from . import family_tables
    from .claims import claims, family_report
    from .figures import claims_differences
    from .figures_families import family_figures

    docs, figs = root / "docs", root / "docs" / "figures"
    figs.mkdir(parents=True, exist_ok=True)
    # through JSON, so that the pages are what the committed JSON renders (tests/test_verdict.py)
    reports = {s: family_report(rows) for s, rows in family_rows.items()}
    for s, r in reports.items():   # when its campaign finished: which families a page's numbers are from
        r["flown"] = flown(out / s)
    reports = json.loads(json.dumps(reports))
    heldout_dir = out / HELDOUT
    heldout = json.loads(json.dumps(claims(family_rows[HELDOUT], stability or None, claim2))) \
        if HELDOUT in family_rows else []
    written = [docs / "claims_families.json"]
    written[0].write_text(json.dumps({"command": command, "families": reports}, indent=1))
    if heldout:
        (docs / "claims.json").write_text(json.dumps(heldout, indent=1))
        written.append(docs / "claims.json")
        written.append(claims_differences(family_rows[HELDOUT], figs, f"{HELDOUT}: paired differences, HB − TBC"))
        if (heldout_dir / "robustness_ecdf.png").is_file():
            written.append(Path(shutil.copyfile(heldout_dir / "robustness_ecdf.png", figs / "heldout_ecdf.png")))
    written += family_figures(reports, figs)
    (docs / "claims_table.md").write_text(family_tables.full_page(reports, heldout, command))
    written.append(docs / "claims_table.md")
    generated = family_tables.blocks(reports, heldout, command)
    for page in PAGES:
        if (root / page).is_file() and family_tables.rewrite(root / page, generated):
            written.append(root / page)
    return written


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="verdict.py", description=__doc__.splitlines()[0].split(": ", 1)[1])
    p.add_argument("--out", type=Path, default=Path("runs/verdict"), metavar="DIR",
                   help="where the campaigns go, one folder per study (default runs/verdict; resumed if there)")
    p.add_argument("--runs", type=int, metavar="N", help="N draws per study (N points per grid axis): a trial run")
    p.add_argument("--workers", type=int, metavar="N", help="local Dask workers (default: every core)")
    p.add_argument("--study", action="append", choices=families.FAMILY_STUDIES, metavar="STUDY",
                   help=f"only these family studies, flown in this order (repeatable; default all: "
                        f"{', '.join(families.FAMILY_STUDIES)})")
    p.add_argument("--no-stability", action="store_true", help="no stability grids (no claim C3)")
    p.add_argument("--no-claim2", action="store_true", help="do not time the control steps (no claim C2)")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.add_argument("--report-only", action="store_true",
                   help="fly nothing: the docs from the studies whose results --out holds (the others left out)")
    return p


def main(argv=None, root: Path | None = None, claim2=None) -> int:
    """``root``: the repository whose docs are written (default: the current folder);
    ``claim2``: a callable returning benchmarks/control_step.run()'s ``claim2`` dict."""
    from .runner import Interrupted

    args = build_parser().parse_args(argv)
    root = Path(root) if root is not None else Path.cwd()
    if args.runs is not None and args.runs < 1:
        print(f"verdict.py: --runs must be an integer >= 1, got {args.runs}", file=sys.stderr)
        return 2
    if not (root / "docs").is_dir():
        print(f"verdict.py: no docs/ folder in {root}: run it from the repository", file=sys.stderr)
        return 2
    studies = args.study or list(families.FAMILY_STUDIES)
    command = "python scripts/verdict.py " + " ".join(argv if argv is not None else sys.argv[1:])
    progress = not args.no_progress
    try:
        get = read_back if args.report_only else fly
        family_rows = dict(r for r in (get(s, args.out, args.runs, args.workers, progress) for s in studies) if r)
        stability = {} if args.no_stability else dict(
            r for r in (get(s, args.out, args.runs, args.workers, progress) for s in STABILITY_STUDIES) if r)
        if not family_rows:
            raise ValueError(f"no family study's results in {args.out}")
        # flown in the order asked (the one that matters most first), reported in the studies' order
        order = {s: i for i, s in enumerate(families.FAMILY_STUDIES)}
        family_rows = dict(sorted(family_rows.items(), key=lambda kv: order.get(kv[0], len(order))))
        timed = claim2() if claim2 is not None and not args.no_claim2 else None
        written = write_docs(root, family_rows, stability, timed, args.out, command.strip())
    except (Interrupted, KeyboardInterrupt) as exc:
        print(f"verdict.py: interrupted ({exc or 'SIGINT'}): finished runs are in {args.out}; run the same "
              "command again to resume", file=sys.stderr)
        return 130
    except (ValueError, OSError) as exc:
        print(f"verdict.py: {exc}", file=sys.stderr)
        return 2
    for path in written:
        print(f"wrote {path}")
    return 0
