"""`python scripts/simulate.py`: run the scenario offline, write its bag, print a summary."""
from __future__ import annotations

import argparse
import math
import re
import sys
import time
from pathlib import Path

from hfv_control.laws import CHANNELS, available_laws
from hfv_control.scenario import ScenarioError, Swap, load_scenario
from hfv_sim.simulator import initial_inputs, law_factory, simulate
from hfv_plant.params import ModelDataError
from hfv_plant.trim import TrimError
from hfv_runtime.contract import EXIT_DEPARTED

REPO = Path(__file__).resolve().parents[3]


def parse_swap(text: str) -> list:
    """'T:CHANNEL=LAW' (CHANNEL velocity, altitude or both) -> [Swap, ...]."""
    m = re.fullmatch(r"\s*([0-9.eE+-]+)\s*:\s*(velocity|altitude|both)\s*=\s*(\w+)\s*", text)
    try:
        t = float(m.group(1)) if m else None
    except ValueError:
        t = None
    if t is None:
        raise ValueError(f"--swap {text!r}: expected T:CHANNEL=LAW with T in seconds, e.g. 40:altitude=tbc")
    if not (math.isfinite(t) and t >= 0):
        raise ValueError(f"--swap {text!r}: T must be a time >= 0 s")
    channels = CHANNELS if m.group(2) == "both" else (m.group(2),)
    for ch in channels:
        if m.group(3) not in available_laws(ch):
            raise ValueError(f"--swap {text!r}: unknown {ch} law '{m.group(3)}'; "
                             f"available: {', '.join(available_laws(ch))}")
    return [Swap(t, ch, m.group(3)) for ch in channels]


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="simulate.py", description=__doc__)
    p.add_argument("--law", help="law of both channels (e.g. hb, tbc); default: the scenario's")
    p.add_argument("--velocity-law", help="law of the velocity channel (overrides --law)")
    p.add_argument("--altitude-law", help="law of the altitude channel (overrides --law)")
    p.add_argument("--no-uncertainty", action="store_true", help="switch eq. 60 off")
    p.add_argument("--duration", type=float, metavar="S", help="simulated seconds (default: the scenario's)")
    p.add_argument("--scenario", metavar="FILE", help="scenario YAML (default: the paper's)")
    p.add_argument("--swap", action="append", default=[], metavar="T:CHANNEL=LAW",
                   help="switch CHANNEL (velocity, altitude, both) to LAW at the first step with t >= T")
    p.add_argument("--bag", metavar="PATH", help="bag directory (default: runs/<stamp>-<vlaw>-<alaw>-sim)")
    p.add_argument("--no-bag", action="store_true", help="do not write a bag")
    return p


def format_summary(res) -> str:
    lines = [f"laws: velocity={res.laws['velocity']} altitude={res.laws['altitude']}; "
             f"uncertainty {'on' if res.uncertainty else 'off'}; {res.t[-1]:g} s simulated in "
             f"{res.wall_time:.2f} s"]
    start = res.scenario.uncertainty.start
    lines.append(f"{'phase':<22} {'RMS |V err|':>12} {'max |V err|':>12} {'RMS |h err|':>12} {'max |h err|':>12}")
    end = float(res.t[-1])
    for phase, label in (("nominal", f"nominal 0-{min(start, end):g} s"), ("uncertain", f"uncertain {start:g}-{end:g} s")):
        e = res.summary()[phase]
        if e is None:
            continue
        lines.append(f"{label:<22} {e['V'][0]:>9.4f} ft/s {e['V'][1]:>7.4f} ft/s "
                     f"{e['h'][0]:>9.4f} ft {e['h'][1]:>9.4f} ft")
    for e in res.events:
        lines.append(f"switch at t = {e['t']:g} s: {e['channel']} {e['from_law']} -> {e['to_law']} "
                     f"(command {e['command_before']:.6g} -> {e.get('command_after', math.nan):.6g})")
    if res.diverged:
        lines.append(f"DEPARTED: {res.diverged}")
    return "\n".join(lines)


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        scenario = load_scenario(args.scenario)
        names = {}
        for ch in CHANNELS:
            name = getattr(args, f"{ch}_law") or args.law or scenario.laws[ch]
            if name not in available_laws(ch):
                raise ValueError(f"unknown {ch} law '{name}'; available: {', '.join(available_laws(ch))}")
            names[ch] = name
        swaps = None
        if args.swap:
            swaps = [s for text in args.swap for s in parse_swap(text)]
        if args.duration is not None:
            if not (math.isfinite(args.duration) and args.duration > 0):
                raise ValueError(f"--duration must be a positive number of seconds, got {args.duration}")
            if round(args.duration * scenario.rate) < 1:
                raise ValueError(f"--duration {args.duration:g} s is shorter than one period "
                                 f"(1/rate = {1 / scenario.rate:g} s)")
        # everything the run needs before its first step: the laws with the scenario's gains
        # (cross-gain rules are checked only there) and the trim of the initial condition
        dt = 1.0 / scenario.rate
        for ch in CHANNELS:
            make = law_factory(scenario, ch, dt)
            for name in {names[ch], *(s.law for s in (swaps or scenario.swaps) if s.channel == ch)}:
                make(name)
        initial_inputs(scenario)
    except (ScenarioError, ValueError, TrimError, ModelDataError) as exc:
        what = "initial trim: " if isinstance(exc, TrimError) else ""
        print(f"simulate.py: error: {what}{exc}", file=sys.stderr)
        return 2
    bag = None
    if not args.no_bag:
        stamp = time.strftime("%Y%m%d-%H%M%S")
        bag = Path(args.bag) if args.bag else REPO / "runs" / f"{stamp}-{names['velocity']}-{names['altitude']}-sim"
        if bag.exists():
            print(f"simulate.py: error: bag path {bag} exists already: choose another --bag", file=sys.stderr)
            return 2
        try:
            bag.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            print(f"simulate.py: error: cannot create the bag's folder {bag.parent}: {exc.strerror or exc}",
                  file=sys.stderr)
            return 2
    res = simulate(scenario, names["velocity"], names["altitude"],
                   uncertainty=False if args.no_uncertainty else None, duration=args.duration, swaps=swaps)
    print(format_summary(res))
    if bag:
        try:
            from .sim_bag import write_bag   # here: a run without a bag skips the bag writer's imports
            write_bag(res, str(bag))
        except OSError as exc:
            print(f"simulate.py: error: cannot write the bag {bag}: {exc.strerror or exc}", file=sys.stderr)
            return 2
        print(f"bag: {bag}")
    return EXIT_DEPARTED if res.diverged else 0
