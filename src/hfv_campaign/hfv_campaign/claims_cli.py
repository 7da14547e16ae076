"""`python scripts/claims.py RESULTS_DIR [DIR ...] [--stability DIR ...] [--claim2] [--json FILE] [--figures DIR]
[--split COLUMN] [--pair LAW,BASE]`: the claims table C1-C5 from a held-out campaign (hfv_campaign.claims);
``--split``: one table per group of draws (all, and per a boolean or categorical column).

Given several campaigns (one per family, e.g. runs/heldout runs/heldout_20 ...), the table per
family instead (claims.family_report, family_tables): what each family's draws allow, each
law's bounded share and its gap to its oracle and to the bound, and the claims, all draws and
flyable draws side by side; ``--json`` writes the reports, ``--figures`` the family figures."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .claims import LAWS, claims, family_report, groups, read_rows, table


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="claims.py", description=__doc__.splitlines()[0])
    p.add_argument("results", type=Path, nargs="+",
                   help="a held-out campaign's folder (results.parquet), the laws paired; several: one per family")
    p.add_argument("--stability", type=Path, action="append", default=[], metavar="DIR",
                   help="a stability_altitude / stability_velocity campaign's folder (C3); repeatable")
    p.add_argument("--claim2", action="store_true", help="time the control steps (benchmarks/control_step.py, C2)")
    p.add_argument("--json", type=Path, metavar="FILE", help="also write every measurement as JSON")
    p.add_argument("--figures", type=Path, metavar="DIR", help="draw the paired differences (claims_paired.png)")
    p.add_argument("--split", metavar="COLUMN",
                   help="also a table per group of draws by this row column, if the rows have it: a boolean one "
                        "(e.g. flyable) gives the draws where it holds, a categorical one (e.g. family) one per value")
    p.add_argument("--pair", default=",".join(LAWS), metavar="LAW,BASE",
                   help=f"the claims' pair: the law claimed better, then its baseline (default {','.join(LAWS)})")
    return p


def main(argv=None, claim2=None) -> int:
    """``claim2``: a callable returning benchmarks/control_step.run()'s ``claim2`` dict."""
    args = build_parser().parse_args(argv)
    try:
        pair = tuple(v for v in args.pair.split(",") if v)
        if len(pair) != 2:
            raise ValueError(f"--pair: two laws, LAW,BASE, got {args.pair!r}")
        for d in (args.figures, args.json.parent if args.json else None):
            if d is not None and not d.is_dir():
                raise ValueError(f"no directory {d}")
        campaigns = {d.name: read_rows(d) for d in args.results}
        if len(campaigns) < len(args.results):
            raise ValueError("two campaigns of one name: give each family's folder once")
        stab = {d.name: read_rows(d) for d in args.stability}
        rows = next(iter(campaigns.values()))
        results = claims(rows, stab or None, claim2() if args.claim2 and claim2 else None, laws=pair)
    except (OSError, ValueError) as exc:
        print(f"claims.py: {exc}", file=sys.stderr)
        return 2
    command = "python scripts/claims.py " + " ".join(argv if argv is not None else sys.argv[1:])
    if len(campaigns) > 1:
        return _families(campaigns, [c for c in results if c["claim"] in ("C2", "C3")], pair, args, command)
    print(table(results, command, pair))
    for label, grp in list(groups(rows, args.split).items())[1:]:
        print(f"\n{args.split}: {label} draws only\n")
        print(table(claims(grp, stab or None, None, laws=pair), command, pair))
    if args.json:
        args.json.write_text(json.dumps(results, indent=1))
    if args.figures:
        from .figures import claims_differences
        print(claims_differences(rows, args.figures, f"{args.results[0].name}: paired differences, HB − TBC"))
    return 0


def _families(campaigns: dict, rest: list, pair: tuple, args, command: str) -> int:
    """The per-family output of several campaigns (the module docstring)."""
    from . import family_tables as ft

    reports = json.loads(json.dumps({name: family_report(rows, pair=pair) for name, rows in campaigns.items()}))
    for title, text in (("What each family's draws allow", ft.allows_table(reports)),
                        ("Each law per family: bounded, and its gap to its oracle and to the bound",
                         ft.laws_table(reports)),
                        (f"The claims per family ({' against '.join(pair)}; paired medians law − baseline)",
                         ft.claims_table(reports))):
        print(f"## {title}\n\n{text}\n")
    for c in rest:
        print(f"{c['claim']} {c['title']}: **{c['verdict']}** ({c['why']})")
    print(f"\n`{command}`")
    if args.json:
        args.json.write_text(json.dumps(reports, indent=1))
    if args.figures:
        from .figures_families import family_figures
        for path in family_figures(reports, args.figures):
            print(path)
    return 0
