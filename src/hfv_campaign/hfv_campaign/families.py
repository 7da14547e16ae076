"""Families of draws a user can defend, and rejection sampling of the flyable ones.

A family is the distribution a spec draws its realisations from (the spec's ``family``, a
column of every row). ``keep: flyable`` keeps only the draws that the oracle bound keeps
bounded (hfv_control.laws.bound): ``resolve`` flies the candidate samples 0, 1, 2, ... of
the spec's seed with the bound, in fixed blocks of ``BLOCK`` (so the verdict of a candidate
never depends on how many were asked for), and keeps the first ``samples`` whose every
plant is flyable; the kept indices are written into the spec as ``sample_ids``, so that a
campaign's manifest (and a resumed campaign) holds them and never flies the candidates
again. Reproducible: the same spec and seed give the same indices.
"""
from __future__ import annotations

import json
from pathlib import Path

from .engine import reference_columns
from .spec import Spec, SpecError, expand, parse_spec

#: the family studies of the verdict (hfv_campaign.verdict) and of the scorecard's ``families`` suite
FAMILY_STUDIES = ("heldout", "heldout_20", "heldout_eq60", "heldout_40_flyable")
#: candidate samples flown with the bound at once
BLOCK = 64
#: candidates tried per sample asked for, at most, before giving up
MAX_TRIES = 20


def _candidates(spec: Spec, ids: list) -> Spec:
    """The spec on the candidates ``ids``, one law pair (the bound flies each draw once anyway)."""
    raw = {k: v for k, v in spec.raw.items() if k not in ("keep", "sample_ids")}
    raw.update(samples=len(ids), sample_ids=ids)
    if "laws" in raw:
        raw["laws"] = raw["laws"][:1]
    return parse_spec(raw, spec.name)


def flyable_samples(spec: Spec) -> list:
    """The first ``spec.samples`` candidate sample indices whose draws the bound flies on every plant."""
    kept, start = [], 0
    while len(kept) < spec.samples:
        if start >= MAX_TRIES * spec.samples:
            raise SpecError(f"{spec.name}: keep flyable: only {len(kept)} of the first {start} candidate draws "
                            f"are flyable, {spec.samples} asked for")
        ids = list(range(start, start + BLOCK))
        cand = _candidates(spec, ids)
        runs = list(expand(cand))
        ok = {i: True for i in ids}
        for run, cols in zip(runs, reference_columns(cand, runs)):
            ok[run["sample"]] &= bool(cols["flyable"])
        kept += [i for i in ids if ok[i]]
        start += BLOCK
    return kept[:spec.samples]


def resolve(spec: Spec, out: Path | None = None) -> Spec:
    """The spec with its ``keep: flyable`` samples chosen (``sample_ids``); unchanged for
    ``keep: all`` or when already chosen. ``out``: a campaign directory whose manifest holds
    this spec resolved already (a resumed campaign): its indices are taken, nothing flown."""
    if spec.keep == "all" or spec.sample_ids is not None:
        return spec
    manifest = Path(out) / "campaign.json" if out is not None else None
    if manifest is not None and manifest.is_file():
        old = json.loads(manifest.read_text())["spec"]
        if {k: v for k, v in old.items() if k != "sample_ids"} == json.loads(json.dumps(spec.raw)) and \
                "sample_ids" in old:
            return parse_spec({**spec.raw, "sample_ids": old["sample_ids"]}, spec.name)
    return parse_spec({**spec.raw, "sample_ids": flyable_samples(spec)}, spec.name)
