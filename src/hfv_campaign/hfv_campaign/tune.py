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
* the margin is ``tuning.frozen_margins`` (eq. 60 frozen at 0.6, 1, 1.4), judged by
  ``Protocol.admits``.

Every flight sets every tuned gain of both channels explicitly (the partner channel's at
its untuned default, ``UNTUNED``, until its own winner exists), so a rerun reproduces the
winners from the seed whatever defaults the laws carry at the time.
"""
from __future__ import annotations

import copy
import math
import time
from pathlib import Path

import numpy as np
import yaml

from hfv_control.laws import law_class
from hfv_control.laws.tuned import TUNED_FILE, untuned_gains
from hfv_sim.tuning import BOUNDS, FACTORS, Protocol, frozen_margins, tune

from .engine import run_rows
from .spec import ENGINES, expand, load_spec, parse_spec, sample_seed

#: the training set's distribution: the robustness study's (its vary, mode and scenario)
DISTRIBUTION = "robustness"
TRAINING_SEED = 13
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


def campaign_objective(base: dict, law: str, fixed: dict, engine: str = ENGINES[0], log=None):
    """evaluate(channel, law, gains_list) for tuning.tune: the spec ``base`` flown with one
    law pair per gain set (``law`` on both channels, ``fixed``: channel -> gains of the
    partner channel), all sets and realisations in one call of the engine (one batch); ``log``
    gets a line per call with its flights per second."""

    def evaluate(channel, law_, gains_list):
        pairs = []
        for gains in gains_list:
            vary = {f"gains.{channel}.{law}.{k}": float(v) for k, v in gains.items()}
            for ch, g in fixed.items():
                vary.update({f"gains.{ch}.{law}.{k}": float(v) for k, v in g.items()})
            pairs.append({"velocity": law, "altitude": law, "vary": vary})
        spec = parse_spec(dict(base, laws=pairs), "tune")
        runs = list(expand(spec))
        t0 = time.perf_counter()
        rows = run_rows(spec, runs, engine, references=False)   # the draws are the same every step
        if log:
            wall = time.perf_counter() - t0
            log(f"{channel} {law}: {len(gains_list)} gain sets x {len(runs) // len(pairs)} realisations, "
                f"{len(runs)} flights in {wall:.1f} s ({len(runs) / wall:.1f} flights/s)")
        per_set = [[] for _ in pairs]
        for run, row in zip(runs, rows):
            # runs are ordered sample, pair: a pair's index is its position within its sample
            # a flight shorter than the onset has no uncertain phase (NaN): it adds nothing
            cost = sum(v for v in (row[f"{channel}_rms_nominal"], row[f"{channel}_rms_uncertain"]) if v == v)
            per_set[run["run_id"] % len(pairs)].append(cost if row["bounded"] and math.isfinite(cost) else math.inf)
        return [objective(costs) for costs in per_set]

    return evaluate


def objective(costs: list) -> float:
    """DEPARTURE x (departed realisations, cost inf) + the mean cost of the others; inf if all depart."""
    ok = [c for c in costs if math.isfinite(c)]
    return DEPARTURE * (len(costs) - len(ok)) + float(np.mean(ok)) if ok else math.inf


def margin_callback(law: str, fixed: dict):
    """stability(channel, law, gains) for tuning.tune: ``frozen_margins`` with the partner's gains."""

    def stability(channel, law_, gains):
        g = {channel: gains, **fixed}
        return frozen_margins(law, law, g["velocity"], g["altitude"])

    return stability


def tune_law(law: str, protocol: Protocol, base: dict, engine: str = ENGINES[0], log=None) -> dict:
    """Both channels of one law in ``ORDER``: {channel: {best, objective, flown, ...}}."""
    current = {ch: {k: v for k, v in untuned_gains(ch, law).items() if k in BOUNDS[ch, law]} for ch in CHANNELS}
    out = {}
    for channel in ORDER:
        fixed = {OTHER[channel]: current[OTHER[channel]]}
        t0 = time.perf_counter()
        res = tune(channel, law, BOUNDS[channel, law], campaign_objective(base, law, fixed, engine, log),
                   margin_callback(law, fixed), protocol)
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
                         "modes": {str(f): round(m, 4) for f, m in h.modes.items()}, "stage": h.stage}
                        for h in res.history],
        }
        if log:
            log(f"{channel} {law}: objective {res.best_objective:.4g} after {res.evaluated} sets "
                f"({out[channel]['refused_by_margin']} refused), {wall:.0f} s: {out[channel]['gains']}")
    return out


def tune_all(laws=("hb", "tbc"), protocol: Protocol = Protocol(), n_training: int = 8,
             duration: float | None = None, engine: str = ENGINES[0], log: bool = False, jobs: int = 1,
             scheduler: str | None = None, family: str = DISTRIBUTION, flyable: bool = False) -> dict:
    """The whole protocol: the document written to the tuned-gains file (``write_tuned``);
    ``family``, ``flyable``: the training draws (``training_spec``).
    ``log``: print each channel's winner; ``jobs`` > 1: the laws in parallel, one Dask task each
    on a LocalCluster of ``jobs`` worker processes, or on the running cluster at ``scheduler``
    (the same result: each law's search is its own)."""
    for law in laws:
        for ch in CHANNELS:
            if (ch, law) not in BOUNDS:
                raise ValueError(f"no declared bounds for the {ch} law '{law}'")
            law_class(ch, law)
    base = training_spec(n_training, protocol.seed, duration, family, flyable)
    doc = {"protocol": {"budget": protocol.budget, "n_initial": protocol.n_initial, "margin": protocol.margin,
                        "extreme_growth": protocol.extreme_growth, "factors": list(FACTORS),
                        "seed": protocol.seed, "engine": engine},
           "training": {"distribution": family, "flyable": flyable, "samples": n_training, "seed": protocol.seed,
                        "duration": duration,
                        "sample_seeds": training_seeds(n_training, protocol.seed, base.get("sample_ids"))},
           "bounds": {f"{ch}.{law}": {k: [b.low, b.high, "log" if b.log else "linear"]
                                      for k, b in sorted(BOUNDS[ch, law].items())}
                      for law in laws for ch in CHANNELS},
           "laws": {}}
    say = _print if log else None
    if scheduler or (jobs > 1 and len(laws) > 1):
        from .runner import dask_client

        # one Dask task per law, on local worker processes or the cluster at ``scheduler``
        client, cluster = dask_client(min(jobs, len(laws)), scheduler)
        try:
            n = len(laws)
            found = client.gather(client.map(tune_law, laws, [protocol] * n, [base] * n, [engine] * n, [say] * n,
                                             pure=False))
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    else:
        found = [tune_law(law, protocol, base, engine, say) for law in laws]
    doc["laws"] = dict(zip(laws, found))
    return doc


def _print(line: str) -> None:
    """A worker process's log (print is picklable as a reference, a lambda is not)."""
    print(line, flush=True)


def write_tuned(doc: dict, path: Path = TUNED_FILE, history: Path | None = None) -> None:
    """The winners (and the protocol that chose them) to ``path``; every evaluation to ``history``."""
    slim = copy.deepcopy(doc)
    for law in slim["laws"].values():
        for ch in law.values():
            ch.pop("history")
    text = ("# Written by `python scripts/tune.py` (hfv_campaign.tune): the common tuning protocol's winners,\n"
            "# the laws' defaults (hfv_control.laws.tuned); the hand-set defaults stay as gain set 'untuned'.\n")
    Path(path).write_text(text + yaml.safe_dump(slim, sort_keys=False, default_flow_style=None))
    if history is not None:
        Path(history).write_text(yaml.safe_dump(doc["laws"], sort_keys=False, default_flow_style=None))
