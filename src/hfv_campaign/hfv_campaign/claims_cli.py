"""`python scripts/claims.py RESULTS_DIR [--stability DIR ...] [--claim2] [--json FILE] [--figures DIR]
[--split COLUMN]`: the claims table C1-C5 from a held-out campaign (hfv_campaign.claims);
``--split``: one table per group of draws (all, and per a boolean or categorical column)."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .claims import claims, groups, read_rows, table


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="claims.py", description=__doc__.splitlines()[0])
    p.add_argument("results", type=Path, help="a held-out campaign's folder (results.parquet): HB and TBC paired")
    p.add_argument("--stability", type=Path, action="append", default=[], metavar="DIR",
                   help="a stability_altitude / stability_velocity campaign's folder (C3); repeatable")
    p.add_argument("--claim2", action="store_true", help="time the control steps (benchmarks/control_step.py, C2)")
    p.add_argument("--json", type=Path, metavar="FILE", help="also write every measurement as JSON")
    p.add_argument("--figures", type=Path, metavar="DIR", help="draw the paired differences (claims_paired.png)")
    p.add_argument("--split", metavar="COLUMN",
                   help="also a table per group of draws by this row column, if the rows have it: a boolean one "
                        "(e.g. flyable) gives the draws where it holds, a categorical one (e.g. family) one per value")
    return p


def main(argv=None, claim2=None) -> int:
    """``claim2``: a callable returning benchmarks/control_step.run()'s ``claim2`` dict."""
    args = build_parser().parse_args(argv)
    try:
        for d in (args.figures, args.json.parent if args.json else None):
            if d is not None and not d.is_dir():
                raise ValueError(f"no directory {d}")
        rows = read_rows(args.results)
        stab = {d.name: read_rows(d) for d in args.stability}
        results = claims(rows, stab or None, claim2() if args.claim2 and claim2 else None)
    except (OSError, ValueError) as exc:
        print(f"claims.py: {exc}", file=sys.stderr)
        return 2
    command = "python scripts/claims.py " + " ".join(argv if argv is not None else sys.argv[1:])
    print(table(results, command))
    for label, grp in list(groups(rows, args.split).items())[1:]:
        print(f"\n{args.split}: {label} draws only\n")
        print(table(claims(grp, stab or None, None), command))
    if args.json:
        args.json.write_text(json.dumps(results, indent=1))
    if args.figures:
        from .figures import claims_differences
        print(claims_differences(rows, args.figures, f"{args.results.name}: paired differences, HB − TBC"))
    return 0
