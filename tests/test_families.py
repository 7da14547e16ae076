"""Families of draws: their studies, training sets disjoint from held-out sets, and the
rejection sampling of flyable draws (seeded, reproducible)."""
import pytest

from hfv_campaign import families
from hfv_campaign.engine import reference_columns, run_rows
from hfv_campaign.spec import expand, load_spec, parse_spec, sample_seed
from hfv_campaign.tune import TRAINING_SEED, training_seeds, training_spec

FAMILIES = {"heldout": "per_coefficient_40", "heldout_20": "per_coefficient_20", "heldout_eq60": "eq60",
            "heldout_40_flyable": "per_coefficient_40_flyable"}


@pytest.mark.parametrize("study, family", FAMILIES.items())
def test_every_family_holds_out_draws_its_training_set_never_sees(study, family):
    """Training draws (the family's distribution, the training seed, flyable or not: sample
    indices up to the rejection sampling's limit) and held-out draws (every candidate the
    held-out study may fly) have disjoint sample seeds."""
    held = load_spec(study)
    assert held.family == family and held.seed != TRAINING_SEED
    assert training_spec(8, family=study)["vary"] == held.raw["vary"]
    limit = families.MAX_TRIES * held.samples if held.keep == "flyable" else held.samples
    held_seeds = {sample_seed(held.seed, i) for i in range(limit)}
    assert {r["seed"] for r in expand(held)} <= held_seeds or held.keep == "flyable"
    train = set(training_seeds(families.MAX_TRIES * 32))
    assert not held_seeds & train
    assert all(r["family"] == family for r in expand(held))


def test_eq60_family_is_one_common_factor_with_random_onset():
    """Each draw its own onset U[40, 60] s, the same for every law on it (the score splits each
    run's phases at its own onset: tests/test_campaign.py, test_drawn_onsets_share_one_batch_per_plant)."""
    spec = load_spec("heldout_eq60")
    runs = list(expand(spec))
    laws = len(spec.pairs)
    assert spec.mode == "common" and len(runs) == laws * 200
    onsets = {r["sample"]: r["params"]["uncertainty.start"] for r in runs}
    assert len(set(onsets.values())) == 200 and all(40.0 <= t <= 60.0 for t in onsets.values())
    assert all(r["params"]["uncertainty.start"] == onsets[r["sample"]] for r in runs)
    assert all(0 <= r["params"]["uncertainty.amplitude"] <= 0.4 for r in runs)


STRONG = {"name": "strong", "scenario": "paper", "duration": 4.0, "seed": 11, "samples": 3, "keep": "flyable",
          "uncertainty_mode": "independent", "laws": [{"velocity": "hb", "altitude": "hb"}],
          "vary": {"uncertainty.start": 0.5, "uncertainty.ramp": 0.2, "uncertainty.amplitude": {"uniform": [0.5, 0.95]},
                   "uncertainty.frequency": {"uniform": [0.0, 0.01]},
                   "uncertainty.phase": {"uniform": [0.0, 6.283185307179586]}}}


def test_rejection_sampling_keeps_the_first_flyable_draws_reproducibly(monkeypatch):
    monkeypatch.setattr(families, "BLOCK", 8)
    spec = parse_spec(STRONG, "strong")
    first = families.resolve(spec)
    assert first.sample_ids == families.resolve(spec).sample_ids and len(first.sample_ids) == 3
    everyone = parse_spec({**STRONG, "keep": "all", "samples": max(first.sample_ids) + 1}, "strong")
    runs = list(expand(everyone))
    flyable = {r["sample"]: c["flyable"] for r, c in zip(runs, reference_columns(everyone, runs))}
    assert [i for i in sorted(flyable) if flyable[i]][:3] == list(first.sample_ids)
    assert not all(flyable.values())                 # some candidate was rejected
    rows = run_rows(first, list(expand(first)))
    assert all(r["flyable"] for r in rows) and [r["sample"] for r in rows] == list(first.sample_ids)
    assert {r["family"] for r in rows} == {"strong"}
