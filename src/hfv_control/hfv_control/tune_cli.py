"""`python scripts/tune.py`: tune one law by the common protocol (hfv_control.tuning), print the winner."""
from __future__ import annotations

import argparse
import json
import math
import sys

from .tuning import BOUNDS, Protocol, sampled_loop_margin, simulate_objective, training_realisations, tune


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="tune.py", description=__doc__)
    p.add_argument("--channel", required=True, choices=("velocity", "altitude"))
    p.add_argument("--law", required=True, help="law to tune: " + ", ".join(sorted({k[1] for k in BOUNDS})))
    p.add_argument("--budget", type=int, default=40, help="gain sets flown (default 40)")
    p.add_argument("--initial", type=int, default=20, help="Latin-hypercube sample size (default 20)")
    p.add_argument("--training", type=int, default=4, help="training realisations of eq. 60 (default 4)")
    p.add_argument("--seed", type=int, default=0, help="seed of the search and of the training set")
    p.add_argument("--margin", type=float, default=0.05, help="required max Re s <= -margin, 1/s (default 0.05)")
    p.add_argument("--duration", type=float, help="simulated seconds per flight (default: the scenario's)")
    p.add_argument("--json", action="store_true", help="print the result as one JSON object")
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    key = (args.channel, args.law)
    try:
        if key not in BOUNDS:
            raise ValueError(f"no declared gain bounds for the {args.channel} law '{args.law}'; "
                             f"known: {', '.join(f'{c}/{n}' for c, n in sorted(BOUNDS))}")
        if args.training < 0 or (args.duration is not None and not args.duration > 0):
            raise ValueError("--training must be >= 0 and --duration > 0")
        proto = Protocol(budget=args.budget, n_initial=args.initial, margin=args.margin, seed=args.seed)
    except ValueError as exc:
        print(f"tune.py: {exc}", file=sys.stderr)
        return 2
    realisations = [None] + training_realisations(args.training, args.seed)
    res = tune(args.channel, args.law, BOUNDS[key], simulate_objective(duration=args.duration),
               sampled_loop_margin, realisations, proto)
    out = {"channel": res.channel, "law": res.law, "seed": args.seed, "budget": args.budget,
           "flown": res.evaluated, "rejected_by_margin": sum(1 for h in res.history if h.max_real > -args.margin),
           "best": res.best, "objective": res.best_objective if math.isfinite(res.best_objective) else None,
           "training": realisations}
    if args.json:
        print(json.dumps(out))
    else:
        print(f"{res.channel} law {res.law}: {out['flown']} gain sets flown, {out['rejected_by_margin']} rejected "
              f"by the margin (max Re s > -{args.margin:g}); best objective {res.best_objective:.4g}")
        for name, v in sorted(res.best.items()):
            print(f"  {name} = {v:.6g}")
    return 0 if res.best else 1
