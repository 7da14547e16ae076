"""`python scripts/tune.py`: the common tuning protocol for both laws (hfv_campaign.tune); writes the winners."""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import yaml

from hfv_control.laws.tuned import TUNED_FILE
from hfv_sim.tuning import DIRECTIONS, GROWTH, Protocol

from .spec import ENGINES
from .tune import DISTRIBUTION, SEARCH_SEEDS, TRAINING_SEED, margins_table, summary, tune_all, write_tuned


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="tune.py", description=__doc__)
    p.add_argument("--laws", default="hb,tbc", help="laws to tune, comma-separated (default hb,tbc)")
    p.add_argument("--budget", type=int, default=48, help="gain sets flown per law and channel (default 48)")
    p.add_argument("--initial", type=int, default=24, help="Latin-hypercube sample size (default 24)")
    p.add_argument("--training", type=int, default=8, help="training realisations (default 8)")
    p.add_argument("--seed", type=int, default=TRAINING_SEED,
                   help=f"seed of the training set (default {TRAINING_SEED})")
    p.add_argument("--search-seeds", default=",".join(map(str, SEARCH_SEEDS)),
                   help="seeds every law is searched from, comma-separated (default %(default)s)")
    p.add_argument("--margin", type=float, default=0.05,
                   help="max Re s <= -margin at the nominal plant, 1/s (default 0.05)")
    p.add_argument("--growth", action="append", default=[], metavar="DIRECTION=G",
                   help="max Re s <= G (1/s) at the direction's frozen extremes (directions: "
                        f"{', '.join(DIRECTIONS)}; defaults {GROWTH})")
    p.add_argument("--family", default=DISTRIBUTION,
                   help=f"study whose distribution the training draws come from (default {DISTRIBUTION})")
    p.add_argument("--flyable", action="store_true",
                   help="train only on draws the oracle bound flies (rejection sampling, seeded)")
    p.add_argument("--duration", type=float, help="simulated seconds per flight (default: the scenario's)")
    p.add_argument("--engine", choices=ENGINES, default=ENGINES[0], help="campaign engine (default batch)")
    p.add_argument("--jobs", type=int, default=1,
                   help="laws tuned in parallel: Dask worker processes on this machine (default 1: in this process)")
    p.add_argument("--scheduler", metavar="ADDR", help="tune the laws on the Dask cluster at ADDR (tcp://HOST:PORT)")
    p.add_argument("--out", type=Path, default=TUNED_FILE, help=f"winners file (default {TUNED_FILE.name} of the laws)")
    p.add_argument("--history", type=Path, help="also write every evaluated gain set to this YAML file")
    p.add_argument("--summary", type=Path, metavar="TUNED",
                   help="only print the markdown tables of a tuned file: seeds, winners and the previous pair; "
                        "their margins at the screen's points (recomputed)")
    return p


def _integers(text: str, option: str) -> tuple:
    try:
        return tuple(int(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise ValueError(f"{option}: comma-separated integers, got {text!r}") from None


def _growth(items: list) -> dict:
    out = {}
    for item in items:
        name, _, value = item.partition("=")
        if name not in DIRECTIONS:
            raise ValueError(f"--growth: no direction '{name}' (one of {', '.join(DIRECTIONS)})")
        try:
            out[name] = float(value)
        except ValueError:
            raise ValueError(f"--growth {name}: a number, got {value!r}") from None
    return out


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    if args.summary is not None:
        if not args.summary.is_file():
            print(f"tune.py: --summary: no file {args.summary}", file=sys.stderr)
            return 2
        doc = yaml.safe_load(args.summary.read_text())
        print(summary(doc) + "\n\n" + margins_table(doc))
        return 0
    laws = tuple(n for n in args.laws.split(",") if n)
    try:
        if args.training < 1 or (args.duration is not None and not args.duration > 0):
            raise ValueError("--training must be >= 1 and --duration > 0")
        if args.seed < 0:
            raise ValueError(f"--seed must be >= 0, got {args.seed}")
        seeds = _integers(args.search_seeds, "--search-seeds")
        proto = Protocol(budget=args.budget, n_initial=args.initial, margin=args.margin,
                         growth={**GROWTH, **_growth(args.growth)})
        if not args.out.parent.is_dir():
            raise ValueError(f"--out: no directory {args.out.parent}")
        t0 = time.perf_counter()
        if args.jobs < 1:
            raise ValueError(f"--jobs must be >= 1, got {args.jobs}")
        doc = tune_all(laws, proto, args.training, args.duration, args.engine, log=True, jobs=args.jobs,
                       scheduler=args.scheduler, family=args.family, flyable=args.flyable, seeds=seeds,
                       training_seed=args.seed)
    except ValueError as exc:
        print(f"tune.py: {exc}", file=sys.stderr)
        return 2
    except RuntimeError as exc:     # no admissible gain set: nothing written
        print(f"tune.py: {exc}", file=sys.stderr)
        return 1
    doc["wall_s"] = round(time.perf_counter() - t0, 1)
    write_tuned(doc, args.out, args.history)
    print(summary(doc))
    print(f"wrote {args.out} ({doc['wall_s']:.0f} s)")
    return 0
