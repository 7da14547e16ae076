"""The claims C1-C5 from a synthetic results table whose answers are known by construction,
and the held-out study's draws disjoint from the tuning's training set."""
import math

import pytest

from hfv_campaign.claims import ALPHA, claims, measure_text, read_rows, table

N = 10


def _row(sample, law, **values):
    row = {"run_id": 2 * sample + (law == "tbc"), "sample": sample, "seed": 100 + sample, "velocity_law": law,
           "altitude_law": law, "plant": "flexible", "bounded": True}
    row.update(values)
    return row


def synthetic(n=N):
    """TBC's value of every measure is 1 + s (sample s); HB's: V error 0.1 (s + 1) smaller, h error
    0.1 (s + 1) larger, throttle TV equal, elevator TV alternately larger and smaller by (s + 1),
    eta1, eta2 half; TBC departs on sample 9."""
    rows = []
    for s in range(n):
        base = 1.0 + s
        tbc = dict.fromkeys(("velocity_rms_uncertain", "altitude_rms_uncertain", "throttle_tv_uncertain",
                             "elevator_tv_uncertain", "eta1_std_uncertain", "eta2_std_uncertain"), base)
        hb = {"velocity_rms_uncertain": base - 0.1 * (s + 1), "altitude_rms_uncertain": base + 0.1 * (s + 1),
              "throttle_tv_uncertain": base, "elevator_tv_uncertain": base + (s + 1) * (-1) ** s,
              "eta1_std_uncertain": base / 2, "eta2_std_uncertain": base / 2}
        rows.append(_row(s, "hb", **hb))
        rows.append(_row(s, "tbc", **tbc))
    rows[-1]["bounded"] = False
    rows[-1]["velocity_rms_uncertain"] = math.nan
    return rows


def written(tmp_path, rows):
    import pyarrow as pa
    import pyarrow.parquet as pq
    pq.write_table(pa.Table.from_pylist(rows), tmp_path / "results.parquet")
    return tmp_path


def test_paired_claims_from_a_table_with_known_answers(tmp_path):
    rows = read_rows(written(tmp_path, synthetic()))
    c1, c4, c5 = claims(rows)
    v = c1["measures"]["RMS V error under uncertainty, ft/s"]
    assert v["pairs"] == 9                                        # sample 9: TBC departed
    assert v["tbc"]["median"] == 5.0 and v["tbc"]["iqr"] == [3.0, 7.0]
    assert v["hb"]["median"] == pytest.approx(0.9 + 0.9 * 4) and v["hb"]["iqr"] == pytest.approx([2.7, 6.3])
    assert v["diff"]["median"] == pytest.approx(-0.5) and v["diff"]["hb_smaller"] == 1.0
    assert v["p_wilcoxon"] == pytest.approx(2.0 / 2 ** 9)         # exact: all 9 differences negative
    assert v["outcome"] == "smaller"
    h = c1["measures"]["RMS h error under uncertainty, ft"]
    assert h["outcome"] == "larger" and h["p_wilcoxon"] == pytest.approx(2.0 / 2 ** 9)
    assert c1["bounded"]["bounded"] == {"hb": 1.0, "tbc": 0.9}
    assert c1["bounded"]["only_hb_bounded"] == 1 and c1["bounded"]["p_sign"] == 1.0
    assert c1["verdict"] == "holds only for RMS V error under uncertainty, ft/s"
    tv = c4["measures"]
    assert tv["total variation of Phi under uncertainty"]["p_wilcoxon"] == 1.0   # identical: nothing to test
    e = tv["total variation of delta_e under uncertainty, rad"]
    assert e["p_wilcoxon"] > ALPHA and e["diff"]["hb_smaller"] == pytest.approx(4 / 9)
    assert c4["verdict"] == "does not hold" and "no measure distinguishes" in c4["why"]
    assert c5["verdict"] == "holds"
    text = table([c1, c4, c5], "python scripts/claims.py X")
    assert text.count("\n| C") == 3 and "**holds**" in text and "`python scripts/claims.py X`" in text


def test_hb_departing_more_often_is_part_of_c1s_verdict():
    """20 samples, HB departs on 8 that TBC flies: sign test p = 2/2^8 < ALPHA; the 11 pairs both
    fly still favour HB's V error (p = 2/2^11)."""
    rows = synthetic(20)
    for r in rows:
        if r["velocity_law"] == "hb" and r["sample"] < 8:
            r["bounded"] = False
    c1 = claims(rows)[0]
    b = c1["bounded"]
    assert b["only_tbc_bounded"] == 8 and b["only_hb_bounded"] == 1 and b["bounded"] == {"hb": 0.6, "tbc": 0.95}
    assert b["p_sign"] == pytest.approx(2 * sum(math.comb(9, k) for k in (0, 1)) / 2 ** 9)
    assert c1["measures"]["RMS V error under uncertainty, ft/s"]["p_wilcoxon"] == pytest.approx(2 / 2 ** 11)
    assert b["p_sign"] > ALPHA and c1["verdict"] == "holds only for RMS V error under uncertainty, ft/s"
    for r in rows:
        if r["velocity_law"] == "hb" and 8 <= r["sample"] < 11:
            r["bounded"] = False      # 11 against 1: p = 26/2^12 < ALPHA; 8 pairs left, p = 2/2^8
    c1 = claims(rows)[0]
    assert c1["bounded"]["p_sign"] == pytest.approx(26 / 2 ** 12) and c1["bounded"]["p_sign"] < ALPHA
    assert c1["verdict"] == "does not hold"
    assert c1["why"].startswith("HB departs more often; among the runs both keep bounded: holds only for RMS V")


def test_a_measure_without_a_draw_both_keep_bounded_says_so():
    rows = synthetic(4)
    for r in rows:
        r["bounded"] = r["velocity_law"] == "tbc"
    measure = claims(rows)[0]["measures"]["RMS V error under uncertainty, ft/s"]
    assert measure["pairs"] == 0 and measure["outcome"] == "not distinguishable"
    assert measure_text(measure) == "no draw that HB and TBC both keep bounded: nothing to pair"


def test_stable_region_and_step_cost_claims():
    stab = [{"velocity_law": law, "altitude_law": law, "plant": plant, "bounded": ok}
            for plant, law, oks in (("flexible", "hb", (1, 1, 0, 0)), ("flexible", "tbc", (1, 0, 0, 0)),
                                    ("rigid", "hb", (1, 1, 0, 0)), ("rigid", "tbc", (1, 1, 1, 0)))
            for ok in map(bool, oks)]
    claim2 = {"velocity": {"hb": {"median_us": 10.0}, "conventional": {"median_us": 30.0}, "ratio": 3.0},
              "altitude": {"hb": {"median_us": 20.0}, "conventional": {"median_us": 10.0}, "ratio": 0.5}}
    c1, c2, c3, c4, c5 = claims(synthetic(), {"stab": stab}, claim2)
    assert c3["grids"]["stab, flexible"] == {"hb": {"bounded": 0.5, "points": 4}, "tbc": {"bounded": 0.25, "points": 4}}
    assert c3["verdict"] == "holds only for stab, flexible"
    assert claims(synthetic(), {"a": stab[:8], "b": stab[:8]})[1]["verdict"] == "holds"
    assert claims(synthetic(), {"a": stab[8:]})[1]["verdict"] == "does not hold"
    assert c2["ratios"] == {"velocity": 3.0, "altitude": 0.5} and c2["verdict"] == "holds only for velocity"


def test_any_pair_of_laws_gives_the_same_statistics_under_its_own_names():
    """The claims of a law renamed 'mine' against TBC are HB's, under the names of the pair."""
    from hfv_campaign.claims import compare, table

    rows = synthetic()
    renamed = [dict(r, velocity_law="mine", altitude_law="mine") if r["velocity_law"] == "hb" else r for r in rows]
    ours, theirs = claims(rows), claims(renamed, laws=("mine", "tbc"))
    v, w = ours[0]["measures"]["RMS V error under uncertainty, ft/s"], theirs[0]["measures"]["RMS V error under uncertainty, ft/s"]
    assert w["mine"] == v["hb"] and w["diff"]["mine_smaller"] == v["diff"]["hb_smaller"] == 1.0
    assert w["p_wilcoxon"] == v["p_wilcoxon"] and theirs[0]["bounded"]["only_mine_bounded"] == 1
    assert [c["verdict"] for c in theirs] == [c["verdict"] for c in ours]
    text = table(theirs, "X", ("mine", "tbc"))
    assert "| claim | measurement (MINE vs TBC) |" in text and "paired MINE−TBC median -0.5" in text
    c = compare(renamed, "mine", "tbc", ["velocity_rms_uncertain"])
    assert list(c) == ["all"] and c["all"]["measures"]["velocity_rms_uncertain"] == w


def test_every_statistic_split_by_a_boolean_or_a_categorical_row_column():
    """groups: all draws, the draws where a boolean column holds, one group per value of a
    categorical one; compare() pairs within each group."""
    from hfv_campaign.claims import compare, groups

    rows = synthetic()
    for r in rows:
        r["flyable"] = r["sample"] < 6
        r["family"] = "steps" if r["sample"] % 2 else "ramps"
    assert list(groups(rows, "flyable")) == ["all", "flyable"]
    assert list(groups(rows, "family")) == ["all", "ramps", "steps"]
    assert list(groups(synthetic(), "flyable")) == ["all"]       # no such column: all draws only
    c = compare(rows, "hb", "tbc", ["velocity_rms_uncertain"], split="flyable")
    assert c["all"]["bounded"]["samples"] == 10 and c["flyable"]["bounded"]["samples"] == 6
    flyable = c["flyable"]["measures"]["velocity_rms_uncertain"]
    assert flyable["pairs"] == 6 and flyable["tbc"]["median"] == 3.5            # 1..6
    assert flyable["p_wilcoxon"] == pytest.approx(2.0 / 2 ** 6)
    f = compare(rows, "hb", "tbc", ["velocity_rms_uncertain"], split="family")
    assert f["steps"]["bounded"]["samples"] == 5 and f["steps"]["measures"]["velocity_rms_uncertain"]["pairs"] == 4


def test_two_rows_of_one_law_per_sample_are_refused():
    rows = synthetic() + [_row(0, "hb", velocity_rms_uncertain=1.0)]
    with pytest.raises(ValueError, match="one pair of laws per sample"):
        claims(rows)


def test_cli_bad_input_exit_2_and_a_table(tmp_path, capsys):
    from hfv_campaign.claims_cli import main
    assert main([str(tmp_path / "none")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("claims.py: ") and "results.parquet" in err[0]
    d = written(tmp_path, synthetic())
    (tmp_path / "fig").mkdir()
    assert main([str(d), "--json", str(tmp_path / "c.json"), "--figures", str(tmp_path / "fig")]) == 0
    out = capsys.readouterr().out
    assert "| C1 smaller tracking errors" in out and (tmp_path / "fig" / "claims_paired.png").stat().st_size > 0
    import json
    assert [c["claim"] for c in json.loads((tmp_path / "c.json").read_text())] == ["C1", "C4", "C5"]
    rows = synthetic()
    for r in rows:
        r["flyable"] = r["sample"] < 6
    (tmp_path / "split").mkdir()
    assert main([str(written(tmp_path / "split", rows)), "--split", "flyable"]) == 0
    out = capsys.readouterr().out
    assert out.count("| C1 smaller tracking errors") == 2 and "flyable: flyable draws only" in out
    assert "of 6 (only HB" in out.split("flyable draws only")[1]


def test_heldout_draws_are_disjoint_from_the_training_set():
    from hfv_campaign.spec import expand, load_spec
    from hfv_campaign.tune import TRAINING_SEED, training_seeds, training_spec
    from hfv_control.laws.tuned import untuned_gains
    held = load_spec("heldout")
    assert held.samples >= 200 and held.seed != TRAINING_SEED and held.plants == ("flexible",)
    assert held.raw["vary"] == training_spec(8)["vary"] == load_spec("robustness").raw["vary"]
    seeds = {r["seed"] for r in expand(held)}
    assert len(seeds) == held.samples and not seeds & set(training_seeds(64))
    train = {tuple(r["params"]["uncertainty.amplitude_i"]) for r in expand(load_spec("heldout"))}
    assert len(train) == held.samples
    untuned = load_spec("heldout_untuned")
    assert untuned.seed == held.seed and untuned.raw["vary"] == held.raw["vary"]
    for pair in untuned.pairs:                     # the written-out gains are each law's `untuned` set
        for p in pair.vary:
            _, ch, law, gain = p.path.split(".")
            assert p.values[0] == untuned_gains(ch, law)[gain]


def test_a_gain_named_like_a_list_column_is_a_number_column():
    """TBC's k_i ends in _i as the per-coefficient list columns do; its column is a float."""
    import pyarrow as pa

    from hfv_campaign.runner import schema
    from hfv_campaign.spec import load_spec
    s = schema(load_spec("heldout_untuned"))
    assert s.field("gains.altitude.tbc.k_i").type == pa.float64()
    assert s.field("uncertainty.amplitude_i").type == pa.list_(pa.float64())
