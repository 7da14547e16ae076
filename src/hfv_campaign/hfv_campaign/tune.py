"""The tuning protocol run for both laws on the campaign engine (issue 13's verdict).

For each law (HB, TBC), the altitude channel first, then the velocity channel with the
altitude winner (``ORDER``: the margin on the flexible plant is the altitude law's, and
HB's untuned altitude gains on measured rates fail it at the frozen factor 1.4, so a
velocity search beside them could admit no set): ``hfv_sim.tuning.tune`` over the declared ``BOUNDS`` with one
``Protocol`` (budget, seeded Latin hypercube + compass search, margin rule) and one
objective, the same for every law:

* the objective of a gain set ranks first by how many training realisations depart (leave
  the envelope or diverge), then by the mean over the others of the channel's RMS tracking
  error in the nominal phase plus that in the uncertain phase (ft/s or ft): ``objective``
  = DEPARTURE x departures + that mean (inf if all depart). The robustness distribution
  is harsh (many runs of either law depart), so "inf if any departs" would refuse every
  set. The realisations are the robustness study's
  distribution (per-coefficient amplitude, frequency, phase, 2 s onset ramp) drawn with the
  training seed: every gain set of a batch is one law pair of a campaign spec, so the
  engine (``engine.run_rows``, batched, the scalar engine where a batch cannot fly) flies
  all sets x realisations of a search step at once, every set on the same draws;
* the margin is ``tuning.frozen_margins`` (the nominal plant, and each of
  ``tuning.DIRECTIONS`` frozen at its extremes 0.6 and 1.4), judged by ``Protocol.admits``.

Each law is searched from every one of ``SEARCH_SEEDS`` (the Latin hypercube and the compass
search's order; the training draws are the same for every seed, ``TRAINING_SEED``). A law's
pair of channel winners is judged on the training draws by ``pair_objective`` (departures
first, then the mean of the altitude and velocity costs, ft + ft/s); the best seed's pair
becomes the law's default only if it beats the pair it replaces (the tuned file's, kept as
the gain set ``PREVIOUS``) on that same objective and the same draws.

Every flight sets every tuned gain of both channels explicitly (the partner channel's at
its untuned default, ``UNTUNED``, until its own winner exists), so a rerun reproduces the
winners from the seed whatever defaults the laws carry at the time.
"""
from __future__ import annotations

import copy
import dataclasses
import math
import time
from pathlib import Path

import numpy as np
import yaml

from hfv_control.laws import law_class
from hfv_control.laws.tuned import TUNED_FILE, read_tuned, untuned_gains
from hfv_sim.tuning import BOUNDS, EXTREMES, NOMINAL, POINTS, Protocol, frozen_margins, point_direction, tune

from .engine import run_rows
from .spec import ENGINES, expand, load_spec, parse_spec, sample_seed

#: the training set's distribution: the robustness study's (its vary, mode and scenario)
DISTRIBUTION = "robustness"
TRAINING_SEED = 13
#: the search seeds every law is tuned from (the spread of their winners is reported)
SEARCH_SEEDS = (13, 14, 15)
#: the gain set that keeps the winners a run replaces (the protocol of 2026-12-16)
PREVIOUS = "tuned_2026_12_16"
CHANNELS = ("velocity", "altitude")
ORDER = ("altitude", "velocity")
#: the objective's weight of one departing realisation: larger than any mean RMS of a bounded run
DEPARTURE = 1e6
OTHER = {"velocity": "altitude", "altitude": "velocity"}


def training_spec(n: int, seed: int = TRAINING_SEED, duration: float | None = None, family: str = DISTRIBUTION,
                  flyable: bool = False) -> dict:
    """The raw spec of the training realisations (laws to be filled in by the objective):
    ``family``, the study whose distribution they are drawn from (its vary, mode, scenario:
    the robustness study's by default, or a family's held-out study such as heldout_20), with
    the training ``seed``; ``flyable``: only draws that the oracle bound flies (rejection
    sampling, families.resolve: the kept sample indices in ``sample_ids``)."""
    raw = copy.deepcopy(load_spec(family).raw)
    raw.update(name="tune", description="training realisations of the tuning protocol", seed=seed,
               samples=n, figures="none", keep="flyable" if flyable else "all")
    raw.pop("sample_ids", None)
    if duration is not None:
        raw["duration"] = duration
    if flyable:
        from .families import resolve
        raw = resolve(parse_spec(raw, "tune")).raw
    return raw


def training_seeds(n: int, seed: int = TRAINING_SEED, sample_ids=None) -> list:
    """The sample seeds of the training set (the held-out study's must be disjoint)."""
    return [sample_seed(seed, i) for i in (range(n) if sample_ids is None else sample_ids)]


def tuned_names(channel: str, law: str) -> list:
    return sorted(BOUNDS[channel, law])


def _structure(law: str, gains: dict) -> tuple:
    """The structural gains of a law pair's flights (``Gain.structural``: per_batch numbers
    such as omega_d), the key that keeps one compiled kernel per batch."""
    return tuple(sorted((f"{ch}.{k}", v) for ch, g in gains.items() for k, v in g.items()
                        if law_class(ch, law).GAINS[k].structural))


def fly_pairs(base: dict, law: str, pairs: list, engine: str = ENGINES[0], log=None, label: str = "") -> list:
    """The training draws of spec ``base`` flown under each of ``pairs`` ({channel: gains},
    ``law`` on both channels): one list of rows per pair, in sample order. Pairs with the same
    structural gains fly as one batch (one engine call), so a batch is one law group."""
    groups: dict = {}
    for i, gains in enumerate(pairs):
        groups.setdefault(_structure(law, gains), []).append(i)
    out = [None] * len(pairs)
    for members in groups.values():
        laws = [{"velocity": law, "altitude": law,
                 "vary": {f"gains.{ch}.{law}.{k}": float(v) for ch, g in pairs[i].items() for k, v in g.items()}}
                for i in members]
        spec = parse_spec(dict(base, laws=laws), "tune")
        runs = list(expand(spec))
        t0 = time.perf_counter()
        rows = run_rows(spec, runs, engine, references=False)   # the draws are the same every step
        if log:
            wall = time.perf_counter() - t0
            log(f"{label}: {len(members)} gain sets x {len(runs) // len(members)} realisations, "
                f"{len(runs)} flights in {wall:.1f} s ({len(runs) / wall:.1f} flights/s)")
        for i in members:
            out[i] = []
        for run, row in zip(runs, rows):
            # runs are ordered sample, pair: a pair's index is its position within its sample
            out[members[run["run_id"] % len(members)]].append(row)
    return out


def channel_cost(row: dict, channel: str) -> float:
    """The channel's RMS error in the nominal phase plus that in the uncertain phase; inf when
    the flight departs (a flight shorter than the onset has no uncertain phase: NaN adds nothing)."""
    cost = sum(v for v in (row[f"{channel}_rms_nominal"], row[f"{channel}_rms_uncertain"]) if v == v)
    return cost if row["bounded"] and math.isfinite(cost) else math.inf


def campaign_objective(base: dict, law: str, fixed: dict, engine: str = ENGINES[0], log=None):
    """evaluate(channel, law, gains_list) for tuning.tune: the spec ``base`` flown with one
    law pair per gain set (``law`` on both channels, ``fixed``: channel -> gains of the
    partner channel), every set on the same draws (``fly_pairs``); ``log`` gets a line per
    batch with its flights per second."""

    def evaluate(channel, law_, gains_list):
        pairs = [{channel: dict(g), **fixed} for g in gains_list]
        rows = fly_pairs(base, law, pairs, engine, log, f"{channel} {law}")
        return [objective([channel_cost(r, channel) for r in rs]) for rs in rows]

    return evaluate


def objective(costs: list) -> float:
    """DEPARTURE x (departed realisations, cost inf) + the mean cost of the others; inf if all depart."""
    ok = [c for c in costs if math.isfinite(c)]
    return DEPARTURE * (len(costs) - len(ok)) + float(np.mean(ok)) if ok else math.inf


def pair_objective(base: dict, law: str, pair: dict, engine: str = ENGINES[0]) -> dict:
    """A law's gain pair ({channel: gains}) judged on the training draws: ``objective`` of
    the altitude plus velocity cost of each draw (ft + ft/s), with each channel's own mean."""
    rows = fly_pairs(base, law, [pair], engine)[0]
    costs = {ch: [channel_cost(r, ch) for r in rows] for ch in CHANNELS}
    total = objective([a + v for a, v in zip(costs["altitude"], costs["velocity"])])
    return {"objective": total, "departed": sum(1 for c in costs["altitude"] if not math.isfinite(c)),
            **{f"{ch}_mean": objective(c) % DEPARTURE if math.isfinite(objective(c)) else None
               for ch, c in costs.items()}}


def margin_callback(law: str, fixed: dict, protocol: Protocol):
    """stability(channel, law, gains) for tuning.tune: ``frozen_margins`` with the partner's
    gains, stopping at the first point the protocol refuses."""

    def stability(channel, law_, gains):
        g = {channel: gains, **fixed}
        return frozen_margins(law, law, g["velocity"], g["altitude"], admits=protocol.admits)

    return stability


def tune_law(law: str, protocol: Protocol, base: dict, engine: str = ENGINES[0], log=None) -> dict:
    """Both channels of one law in ``ORDER``: {channel: {best, objective, flown, ...}}."""
    current = {ch: {k: v for k, v in untuned_gains(ch, law).items() if k in BOUNDS[ch, law]} for ch in CHANNELS}
    out = {}
    for channel in ORDER:
        fixed = {OTHER[channel]: current[OTHER[channel]]}
        t0 = time.perf_counter()
        res = tune(channel, law, BOUNDS[channel, law], campaign_objective(base, law, fixed, engine, log),
                   margin_callback(law, fixed, protocol), protocol)
        wall = time.perf_counter() - t0
        if not res.best:
            raise RuntimeError(f"{channel} law '{law}': no admissible gain set within the budget")
        current[channel] = res.best
        out[channel] = {
            "gains": {k: float(f"{v:.6g}") for k, v in sorted(res.best.items())},
            "objective": float(res.best_objective), "departed": int(res.best_objective // DEPARTURE),
            "mean_cost": float(res.best_objective % DEPARTURE), "flown": res.evaluated,
            "refused_by_margin": sum(1 for h in res.history if not h.admitted),
            "wall_s": round(wall, 1),
            "partner": {k: float(f"{v:.6g}") for k, v in sorted(fixed[OTHER[channel]].items())},
            "history": [{"gains": {k: float(f"{v:.6g}") for k, v in sorted(h.gains.items())},
                         "objective": h.objective if math.isfinite(h.objective) else None,
                         "modes": {p: round(m, 4) for p, m in h.modes.items()}, "stage": h.stage}
                        for h in res.history],
        }
        if log:
            log(f"{channel} {law} seed {protocol.seed}: objective {res.best_objective:.4g} after {res.evaluated} "
                f"sets ({out[channel]['refused_by_margin']} refused), {wall:.0f} s: {out[channel]['gains']}")
    out["pair"] = pair_objective(base, law, {ch: current[ch] for ch in CHANNELS}, engine)
    return out


def previous_pair(law: str, path: Path = TUNED_FILE) -> dict:
    """The tuned pair a run replaces: the file's winners, every tuned gain explicit (those the
    file does not name at the law's untuned default)."""
    tuned = read_tuned(path)
    return {ch: {k: float(tuned.get((ch, law), {}).get(k, untuned_gains(ch, law)[k])) for k in BOUNDS[ch, law]}
            for ch in CHANNELS}


def _gains(g: dict) -> dict:
    return {k: float(f"{v:.6g}") for k, v in sorted(g.items())}


def select(seeds: dict, previous_score: dict) -> dict:
    """A law's choice over its seeds ({seed: tune_law's entry}): the best seed (lowest
    ``pair`` objective), ``adopted`` if its pair beats the previous pair's ``previous_score``
    on the same objective and draws (else the previous pair stays the default)."""
    best = min(seeds, key=lambda s: seeds[s]["pair"]["objective"])
    return {"best_seed": best, "adopted": bool(seeds[best]["pair"]["objective"] < previous_score["objective"]),
            "previous": previous_score,
            "seeds": {s: {**{ch: {k: v for k, v in e[ch].items() if k != "history"} for ch in CHANNELS},
                          "pair": e["pair"]} for s, e in seeds.items()}}


def tune_all(laws=("hb", "tbc"), protocol: Protocol = Protocol(), n_training: int = 8,
             duration: float | None = None, engine: str = ENGINES[0], log: bool = False, jobs: int = 1,
             scheduler: str | None = None, family: str = DISTRIBUTION, flyable: bool = False,
             seeds=(TRAINING_SEED,), training_seed: int = TRAINING_SEED, previous: Path = TUNED_FILE) -> dict:
    """The whole protocol: the document written to the tuned-gains file (``write_tuned``).
    ``family``, ``flyable``, ``training_seed``: the training draws (``training_spec``);
    ``seeds``: the search seeds (``protocol.seed`` is replaced by each); ``previous``: the
    tuned file whose pairs a law's winner must beat. ``log``: print each channel's winner;
    ``jobs`` > 1: the (law, seed) searches in parallel, one Dask task each on a LocalCluster
    of ``jobs`` worker processes, or on the running cluster at ``scheduler`` (the same
    result: each search is its own)."""
    for law in laws:
        for ch in CHANNELS:
            if (ch, law) not in BOUNDS:
                raise ValueError(f"no declared bounds for the {ch} law '{law}'")
            law_class(ch, law)
    seeds = tuple(int(s) for s in seeds)
    if not seeds or len(set(seeds)) != len(seeds) or min(seeds) < 0:
        raise ValueError(f"search seeds must be distinct integers >= 0, got {seeds}")
    t0 = time.perf_counter()
    base = training_spec(n_training, training_seed, duration, family, flyable)
    training_wall = time.perf_counter() - t0
    doc = {"protocol": {"budget": protocol.budget, "n_initial": protocol.n_initial, "margin": protocol.margin,
                        "growth": dict(protocol.growth), "extremes": list(EXTREMES), "points": list(POINTS),
                        "search_seeds": list(seeds), "engine": engine},
           "training": {"distribution": family, "flyable": flyable, "samples": n_training, "seed": training_seed,
                        "duration": duration, "sample_ids": base.get("sample_ids"),
                        "sample_seeds": training_seeds(n_training, training_seed, base.get("sample_ids")),
                        "wall_s": round(training_wall, 1)},
           "bounds": {f"{ch}.{law}": {k: [b.low, b.high, "log" if b.log else "linear"] + ([b.levels] if b.levels else [])
                                      for k, b in sorted(BOUNDS[ch, law].items())}
                      for law in laws for ch in CHANNELS},
           "laws": {}}
    say = _print if log else None
    tasks = [(law, s) for law in laws for s in seeds]
    protos = [dataclasses.replace(protocol, seed=s) for _, s in tasks]
    olds = {law: previous_pair(law, previous) for law in laws}
    if scheduler or (jobs > 1 and len(tasks) > 1):
        from .runner import dask_client

        # one Dask task per (law, seed), on local worker processes or the cluster at ``scheduler``
        client, cluster = dask_client(min(jobs, len(tasks)), scheduler)
        try:
            n = len(tasks)
            futures = client.map(tune_law, [t[0] for t in tasks], protos, [base] * n, [engine] * n, [say] * n,
                                 pure=False)
            old_futures = client.map(pair_objective, [base] * len(laws), list(laws), [olds[law] for law in laws],
                                     [engine] * len(laws), pure=False)
            found, old_scores = client.gather(futures), client.gather(old_futures)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    else:
        found = [tune_law(law, p, base, engine, say) for (law, _), p in zip(tasks, protos)]
        old_scores = [pair_objective(base, law, olds[law], engine) for law in laws]
    doc["history"] = {law: {s: found[i] for i, (lw, s) in enumerate(tasks) if lw == law} for law in laws}
    doc["selection"] = {law: select(doc["history"][law], score) for law, score in zip(laws, old_scores)}
    doc["gain_sets"] = {PREVIOUS: {law: {ch: _gains(olds[law][ch]) for ch in CHANNELS} for law in laws}}
    doc["laws"] = {law: {ch: {"gains": dict(sel["seeds"][sel["best_seed"]][ch]["gains"] if sel["adopted"]
                                            else doc["gain_sets"][PREVIOUS][law][ch])} for ch in CHANNELS}
                   for law, sel in doc["selection"].items()}
    return doc


def _print(line: str) -> None:
    """A worker process's log (print is picklable as a reference, a lambda is not)."""
    print(line, flush=True)


def write_tuned(doc: dict, path: Path = TUNED_FILE, history: Path | None = None) -> None:
    """The chosen pairs, the selection and the protocol to ``path`` (the laws' defaults, and
    the replaced pairs as gain set PREVIOUS); every evaluation of every seed to ``history``."""
    slim = {k: v for k, v in doc.items() if k != "history"}
    text = ("# Written by `python scripts/tune.py` (hfv_campaign.tune): the common tuning protocol's choice,\n"
            "# the laws' defaults (hfv_control.laws.tuned); the hand-set defaults stay as gain set 'untuned',\n"
            f"# the pairs this run replaced as gain set '{PREVIOUS}' (gain_sets).\n")
    Path(path).write_text(text + yaml.dump(slim, Dumper=_Plain, sort_keys=False, default_flow_style=None))
    if history is not None:
        Path(history).write_text(yaml.dump(doc["history"], Dumper=_Plain, sort_keys=False, default_flow_style=None))


def summary(doc: dict) -> str:
    """The markdown table of a tuned file (``write_tuned``'s document): per law, each search
    seed's winners and objectives, the previous pair on the same draws, and which became the
    default (docs/verdict.md §2 is this table)."""
    n = doc["training"]["samples"]
    lines = ["| law | search seed | altitude winner | velocity winner | altitude stage: departed; mean cost "
             "| velocity stage | the pair: departed of " f"{n}; mean h + V cost | flown / refused by the "
             "margin (altitude, velocity) | wall (s) |", "|" + "---|" * 9]

    def fmt(g):
        return ", ".join(f"{k} {v:.3g}" for k, v in g.items())

    def pair(p):
        return f"{p['departed']}; {p['objective'] % DEPARTURE:.3g}" if math.isfinite(p["objective"]) else "all"

    for law, sel in doc["selection"].items():
        for seed, e in sel["seeds"].items():
            mark = " (best)" if seed == sel["best_seed"] else ""
            lines.append(f"| {law} | {seed}{mark} | {fmt(e['altitude']['gains'])} | {fmt(e['velocity']['gains'])} | "
                         f"{e['altitude']['departed']}; {e['altitude']['mean_cost']:.3g} ft | "
                         f"{e['velocity']['departed']}; {e['velocity']['mean_cost']:.3g} ft/s | {pair(e['pair'])} | "
                         f"{e['altitude']['flown']} / {e['altitude']['refused_by_margin']}, "
                         f"{e['velocity']['flown']} / {e['velocity']['refused_by_margin']} | "
                         f"{e['altitude']['wall_s'] + e['velocity']['wall_s']:.0f} |")
        prev = doc["gain_sets"][PREVIOUS][law]
        lines.append(f"| {law} | {PREVIOUS} | {fmt(prev['altitude'])} | {fmt(prev['velocity'])} | | | "
                     f"{pair(sel['previous'])} | | |")
        lines.append(f"| {law} | **default** | {'best seed' if sel['adopted'] else PREVIOUS} "
                     f"({'better' if sel['adopted'] else 'not better'} on the pair's objective) | | | | | | |")
    return "\n".join(lines)


def margins_table(doc: dict) -> str:
    """The markdown table of the screen's points (max Re s, 1/s) for each law's previous pair
    and each seed's pair of a tuned file, with the rule's limit on top (docs/verdict.md §1)."""
    proto = Protocol(margin=doc["protocol"]["margin"], growth=doc["protocol"]["growth"])
    lines = ["| law, pair | " + " | ".join(POINTS) + " | admitted |", "|" + "---|" * (len(POINTS) + 2),
             "| the rule | " + " | ".join(f"<= {-proto.margin:g}" if p == NOMINAL else
                                         f"<= {proto.growth[point_direction(p)]:g}" for p in POINTS) + " | |"]
    for law, sel in doc["selection"].items():
        pairs = {PREVIOUS: doc["gain_sets"][PREVIOUS][law],
                 **{f"seed {s}": {ch: e[ch]["gains"] for ch in CHANNELS} for s, e in sel["seeds"].items()}}
        for name, pair in pairs.items():
            modes = frozen_margins(law, law, pair["velocity"], pair["altitude"])
            lines.append(f"| {law}, {name} | " + " | ".join(f"{modes[p]:+.3f}" for p in POINTS) +
                         f" | {'yes' if proto.admits(modes) else 'no'} |")
    return "\n".join(lines)


class _Plain(yaml.SafeDumper):
    """Every value written out where it appears (no anchors: the file is read by people)."""

    def ignore_aliases(self, data):
        return True
