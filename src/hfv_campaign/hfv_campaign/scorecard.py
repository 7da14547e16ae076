"""A scorecard for any laws: the standard suites flown for each law and the baselines, each
law paired against each baseline with the claims table's statistics (hfv_campaign.claims).

``python scripts/scorecard.py --law mylaw [--against hb,tbc] [--suite heldout|families|quick]
--out DIR``. A suite is a list of campaign studies (SUITES: adding one is one line; ``families``
is the verdict's family studies, hfv_campaign.families.FAMILY_STUDIES), each with its law pairs
replaced by the laws scored, each flying both channels (a ``keep: flyable`` study's draws
chosen once, hfv_campaign.families.resolve); each runs on the campaign engine
(hfv_campaign.runner, Dask, resumable, with progress) into DIR/<suite>/ (one study) or
DIR/<suite>/<study>/. Then per suite and study:

* per law: the bounded fraction (with a split by ``flyable`` when the rows have that column),
  the medians over its bounded runs of the tracking errors, input smoothness and flexible-mode
  response below (``MEASURES``), and its control step's wall time, median and 99th
  percentile per channel, timed on the scalar simulator over ``timing_s`` s of the paper
  scenario (a batch has no per-run step cost: hfv_campaign.engine);
* per law and baseline: ``claims.compare`` (paired differences, Wilcoxon, sign test on the
  bounded fractions), per group of draws (all, and flyable when the column exists);
* a box plot per measure (scorecard_<suite>.png, or scorecard_<suite>_<study>.png).

Written to ``--report`` (default DIR): scorecard.md (the report), scorecard.json (every
number, to compare many laws) and the figures; the campaigns' tables stay in DIR, so a report
can go under docs/ without them.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .claims import ALPHA, MEASURES, SPLIT, compare, comparison_table, groups, law_rows
from .families import FAMILY_STUDIES

DEFAULT_AGAINST = ("hb", "tbc")


@dataclass(frozen=True)
class Suite:
    """Studies (names of hfv_campaign/studies or YAML files), reported one by one, and how long
    the control-step timing flies the paper scenario."""

    studies: tuple
    timing_s: float


SUITES = {
    "heldout": Suite(("heldout",), 20.0),
    "families": Suite(FAMILY_STUDIES, 20.0),
    "quick": Suite(("scorecard_quick",), 2.0),
}


class ScorecardError(ValueError):
    """A bad law, suite or argument: one line."""


def suite_specs(suite: str, laws: list) -> dict:
    """study -> the suite's study with its law pairs replaced by ``laws`` (each on both channels)."""
    from .spec import load_spec, parse_spec

    s = SUITES.get(suite)
    if s is None:
        raise ScorecardError(f"unknown suite '{suite}'; allowed: {', '.join(SUITES)}")
    out = {}
    for study in s.studies:
        base = load_spec(study)
        raw = dict(base.raw, name=f"scorecard_{suite}" + (f"_{base.name}" if len(s.studies) > 1 else ""),
                   figures="none", laws=[{"velocity": law, "altitude": law} for law in laws])
        out[base.name] = parse_spec(raw, f"scorecard suite {suite} ({study})")
    return out


def check_laws(laws: list) -> None:
    from hfv_control.laws import CHANNELS, available_laws

    for law in laws:
        missing = [ch for ch in CHANNELS if law not in available_laws(ch)]
        if missing:
            known = sorted(set(available_laws(CHANNELS[0])) & set(available_laws(CHANNELS[1])))
            raise ScorecardError(f"law '{law}' is not a {' or '.join(missing)} law (a scorecard flies a law on both "
                                 f"channels); laws of both: {', '.join(known)}")


def step_times(law: str, seconds: float) -> dict:
    """channel -> {median_us, p99_us} of the law's control step (the simulator's compute_time)
    over ``seconds`` of the paper scenario."""
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate

    res = simulate(load_scenario(), law, law, duration=seconds)
    return {ch: {"median_us": float(np.median(t)) * 1e6, "p99_us": float(np.percentile(t, 99)) * 1e6}
            for ch, t in res.compute_time.items()}


def law_summary(rows: list, law: str) -> dict:
    """The bounded fraction per group of draws and the medians over the bounded runs."""
    out = {"bounded": {}, "runs": {}}
    for label, grp in groups(rows, SPLIT).items():
        mine = list(law_rows(grp, law).values())
        out["runs"][label] = len(mine)
        out["bounded"][label] = float(np.mean([r["bounded"] for r in mine])) if mine else math.nan
    ok = [r for r in law_rows(rows, law).values() if r["bounded"]]
    out["median"] = {m: _median([r[m] for r in ok if math.isfinite(r[m])]) for m in MEASURES}
    return out


def _median(values: list) -> float:
    return float(np.median(values)) if values else math.nan


def figure(rows: list, laws: list, path: Path, title: str) -> Path:
    """A box plot per measure over each law's bounded runs, the bounded fraction in the legend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 3, figsize=(13, 7))
    for ax, (m, what) in zip(axes.flat, MEASURES.items()):
        data, names = [], []
        for law in laws:
            mine = list(law_rows(rows, law).values())
            v = [r[m] for r in mine if r["bounded"] and math.isfinite(r[m])]
            data.append(v or [math.nan])
            names.append(f"{law}\n{np.mean([r['bounded'] for r in mine]):.0%} bounded")
        ax.boxplot(data)
        ax.set_xticks(range(1, len(names) + 1), names, fontsize=8)
        ax.set_yscale("log")
        ax.set_title(what, fontsize=9)
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def score_study(spec, where: Path, laws: list, against: list, steps: dict, figure_path: Path, workers: int | None,
                progress: bool) -> dict:
    """Fly one study of a suite for the laws and the baselines; its part of the JSON summary."""
    from .families import resolve
    from .runner import run_campaign

    every = list(dict.fromkeys(laws + against))
    spec = resolve(spec, where)
    t0 = time.perf_counter()
    rows = run_campaign(spec, where, workers=workers, progress=progress).to_pylist()
    flown = time.perf_counter() - t0
    return {"description": spec.description, "runs": len(rows), "samples": spec.samples, "campaign_s": flown,
            "dir": str(where), "laws": {law: {**law_summary(rows, law), "step": steps[law]} for law in every},
            "paired": {law: {base: compare(rows, law, base, list(MEASURES), split=SPLIT) for base in against
                             if base != law} for law in laws},
            "figure": figure(rows, every, figure_path, f"scorecard, {spec.name}").name}


def score_suite(suite: str, laws: list, against: list, out: Path, report_dir: Path, workers: int | None,
                progress: bool) -> dict:
    """Fly every study of one suite; its part of the JSON summary: the timing, then per study."""
    every = list(dict.fromkeys(laws + against))
    specs = suite_specs(suite, every)
    timing = SUITES[suite].timing_s
    steps = {law: step_times(law, timing) for law in every}   # before the workers start: less load
    one = len(specs) == 1
    return {"timing_s": timing, "studies": {
        study: score_study(spec, out / suite if one else out / suite / study, laws, against, steps,
                           report_dir / (f"scorecard_{suite}.png" if one else f"scorecard_{suite}_{study}.png"),
                           workers, progress)
        for study, spec in specs.items()}}


def _f(v: float) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.3g}"


def report(summary: dict, command: str) -> str:
    """The Markdown report of a scorecard's JSON summary."""
    lines = [f"# Scorecard: {', '.join(summary['laws'])} against {', '.join(summary['against'])}", "",
             f"`{command}` (load average {summary['load']}; compute times are wall time on this machine)", ""]
    for suite, su in summary["suites"].items():
        for study, s in su["studies"].items():
            lines += _study_report(suite if len(su["studies"]) == 1 else f"{suite}`, study `{study}", s, su["timing_s"])
    return "\n".join(lines)


def _study_report(title: str, s: dict, timing: float) -> list:
    law0 = next(iter(s["laws"].values()))
    split = [g for g in law0["bounded"] if g != "all"]
    lines = [f"## Suite `{title}`: {s['description']}", "",
             f"{s['samples']} draws, every law on each ({s['runs']} runs, {s['campaign_s']:.0f} s); "
             f"results in `{s['dir']}`. Medians over each law's bounded runs; control step timed over "
             f"{timing:g} s of the paper scenario.", "",
             "| law | bounded | " + "".join(f"bounded, {g} draws | " for g in split)
             + " | ".join(MEASURES) + " | step µs, velocity (median / p99) | step µs, altitude (median / p99) |",
             "|---" * (3 + len(split) + len(MEASURES)) + "|---|"]
    for law, d in s["laws"].items():
        st = d["step"]
        lines.append(f"| {law} | {d['bounded']['all']:.0%} of {d['runs']['all']} | "
                     + "".join(f"{d['bounded'][g]:.0%} of {d['runs'][g]} | " for g in split)
                     + " | ".join(_f(d["median"][m]) for m in MEASURES)
                     + f" | {st['velocity']['median_us']:.1f} / {st['velocity']['p99_us']:.1f}"
                     + f" | {st['altitude']['median_us']:.1f} / {st['altitude']['p99_us']:.1f} |")
    lines += ["", "Measures: " + "; ".join(f"`{m}` {w}" for m, w in MEASURES.items()) + ".", ""]
    for law, bases in s["paired"].items():
        for base, by_group in bases.items():
            lines += [f"### {law} against {base}", "",
                      f"Paired on the same draws; a measure is smaller or larger at p < {ALPHA} (Wilcoxon "
                      "signed-rank on the draws both keep bounded), the bounded fractions by the exact sign test.", ""]
            lines += comparison_table(by_group, law, base, MEASURES) + [""]
    return lines + [f"![suite {title.replace('`', '')}]({s['figure']})", ""]


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="scorecard.py", description=" ".join(__doc__.split("\n\n")[0].split()))
    p.add_argument("--law", required=True, help="the law(s) to score, comma-separated (each flies both channels)")
    p.add_argument("--against", default=",".join(DEFAULT_AGAINST),
                   help=f"the baselines, comma-separated (default {','.join(DEFAULT_AGAINST)})")
    p.add_argument("--suite", action="append", choices=tuple(SUITES), metavar="SUITE",
                   help=f"a suite ({', '.join(SUITES)}); repeatable (default heldout)")
    p.add_argument("--out", type=Path, required=True, metavar="DIR",
                   help="where the campaigns go (DIR/<suite>/, resumed if there), and the report unless --report")
    p.add_argument("--report", type=Path, metavar="DIR", help="where scorecard.md, scorecard.json and the figures go")
    p.add_argument("--workers", type=int, metavar="N", help="local Dask workers (default: every core)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p


def main(argv=None) -> int:
    import os

    args = build_parser().parse_args(argv)
    laws = [v for v in args.law.split(",") if v]
    against = [v for v in args.against.split(",") if v]
    suites = args.suite or ["heldout"]
    try:
        check_laws(laws + against)
        for suite in suites:
            suite_specs(suite, list(dict.fromkeys(laws + against)))   # every suite checked before any flies
        report_dir = args.report or args.out
        for d in (args.out, report_dir):
            d.mkdir(parents=True, exist_ok=True)
        summary = {"laws": laws, "against": against, "out": str(args.out),
                   "load": " ".join(f"{v:.1f}" for v in os.getloadavg()),
                   "suites": {s: score_suite(s, laws, against, args.out, report_dir, args.workers,
                                             not args.no_progress) for s in suites}}
    except (ValueError, OSError) as exc:
        print(f"scorecard.py: {exc}", file=sys.stderr)
        return 2
    command = "python scripts/scorecard.py " + " ".join(argv if argv is not None else sys.argv[1:])
    (report_dir / "scorecard.json").write_text(json.dumps(summary, indent=1))
    (report_dir / "scorecard.md").write_text(report(summary, command))
    print(f"scorecard: {report_dir / 'scorecard.md'}, {report_dir / 'scorecard.json'}")
    return 0
