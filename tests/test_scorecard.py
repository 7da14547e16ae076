"""The scorecard (hfv_campaign.scorecard) on its quick suite, for a law registered from outside
the project (tests/scorecard_law.py: TBC under the name tbc_twin), flown on the campaign
engine's Dask workers: against TBC every paired difference is zero; against HB its numbers
are TBC's against HB, the mirror of claims.compare(HB, TBC) on the same rows."""
import json
import math
import os
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def scored(tmp_path_factory):
    import scorecard_law  # noqa: F401  (registers tbc_twin in this process too)
    from hfv_campaign.scorecard import main

    out = tmp_path_factory.mktemp("scorecard")
    report = out / "report"
    env = {"HFV_LAW_MODULES": "scorecard_law",
           "PYTHONPATH": os.pathsep.join([str(TESTS), os.environ.get("PYTHONPATH", "")])}
    old = {k: os.environ.get(k) for k in env}
    os.environ.update(env)            # the Dask workers this starts import the law too
    try:
        assert main(["--law", "tbc_twin", "--suite", "quick", "--out", str(out), "--report", str(report),
                     "--workers", "1", "--no-progress"]) == 0
    finally:
        for k, v in old.items():
            os.environ.pop(k) if v is None else os.environ.__setitem__(k, v)
    return out, json.loads((report / "scorecard.json").read_text())


def test_a_registered_law_against_tbc_and_hb_with_known_answers(scored):
    from hfv_campaign.claims import compare, read_rows
    from hfv_campaign.scorecard import MEASURES

    out, summary = scored
    s = summary["suites"]["quick"]["studies"]["scorecard_quick"]
    assert s["runs"] == 12 and set(s["laws"]) == {"tbc_twin", "hb", "tbc"}
    twin, tbc = s["laws"]["tbc_twin"], s["laws"]["tbc"]
    assert twin["bounded"] == tbc["bounded"] and twin["median"] == pytest.approx(tbc["median"], rel=1e-9)
    for m, c in s["paired"]["tbc_twin"]["tbc"]["all"]["measures"].items():
        assert c["outcome"] == "not distinguishable" and abs(c["diff"]["median"]) <= 1e-9 * abs(c["tbc"]["median"]), m
    hb_vs_tbc = compare(read_rows(out / "quick"), "hb", "tbc", list(MEASURES))["all"]
    for m in MEASURES:
        mine, mirror = s["paired"]["tbc_twin"]["hb"]["all"]["measures"][m], hb_vs_tbc["measures"][m]
        assert mine["pairs"] == mirror["pairs"] and mine["p_wilcoxon"] == pytest.approx(mirror["p_wilcoxon"])
        assert mine["diff"]["median"] == pytest.approx(-mirror["diff"]["median"], rel=1e-9)
    for law in ("tbc_twin", "hb"):
        for ch in ("velocity", "altitude"):
            t = s["laws"][law]["step"][ch]
            assert 0 < t["median_us"] <= t["p99_us"] and math.isfinite(t["p99_us"])


def test_the_report_and_its_figure(scored):
    out, summary = scored
    text = (out / "report" / "scorecard.md").read_text()
    assert text.startswith("# Scorecard: tbc_twin against hb, tbc")
    assert "## Suite `quick`" in text and "### tbc_twin against hb" in text and "### tbc_twin against tbc" in text
    assert text.count("**not distinguishable**: median") >= 6
    assert (out / "report" / "scorecard_quick.png").stat().st_size > 0 and "![suite quick](scorecard_quick.png)" in text
    assert sorted(p.name for p in (out / "report").iterdir()) == ["scorecard.json", "scorecard.md", "scorecard_quick.png"]


def test_bad_laws_and_suites_are_one_line_and_exit_2(tmp_path, capsys):
    from hfv_campaign.scorecard import ScorecardError, main, suite_specs

    assert main(["--law", "nosuch", "--out", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("scorecard.py: ") and "law 'nosuch' is not a velocity or altitude law" \
        in err[0], err
    assert not (tmp_path / "x").exists()
    with pytest.raises(ScorecardError, match="unknown suite 'nosuch'; allowed: heldout, families, quick"):
        suite_specs("nosuch", ["hb"])


def test_the_families_suite_is_the_verdicts_family_studies():
    from hfv_campaign.families import FAMILY_STUDIES
    from hfv_campaign.scorecard import SUITES, suite_specs

    specs = suite_specs("families", ["tbc", "hb"])
    assert SUITES["families"].studies == FAMILY_STUDIES and list(specs) == list(FAMILY_STUDIES)
    for study, spec in specs.items():
        assert [(p.velocity, p.altitude) for p in spec.pairs] == [("tbc",) * 2, ("hb",) * 2], study
        assert spec.name == f"scorecard_families_{study}"
    assert specs["heldout_40_flyable"].keep == "flyable"


def test_a_suite_of_several_studies_reports_each(tmp_path, monkeypatch):
    """The families suite's shape at the quick suite's size: two small studies (eq. 60's drawn
    onsets; per-coefficient draws kept only when flyable), each flown, reported and drawn on its own."""
    import yaml

    from hfv_campaign import families, scorecard
    from hfv_campaign.claims import read_rows
    from hfv_campaign.spec import load_spec

    quick = load_spec("scorecard_quick").raw
    paths = []
    for name, change in (("tiny_eq60", {"uncertainty_mode": "common", "samples": 3,
                                        "vary": {**quick["vary"], "uncertainty.start": {"uniform": [4.0, 6.0]}}}),
                         ("tiny_flyable", {"keep": "flyable", "samples": 3})):
        paths.append(tmp_path / f"{name}.yaml")
        paths[-1].write_text(yaml.safe_dump({**quick, "name": name, **change}))
    monkeypatch.setitem(scorecard.SUITES, "families", scorecard.Suite(tuple(map(str, paths)), 1.0))
    monkeypatch.setattr(families, "BLOCK", 4)
    out = tmp_path / "out"
    assert scorecard.main(["--law", "hb", "--against", "tbc", "--suite", "families", "--out", str(out),
                           "--workers", "1", "--no-progress"]) == 0
    summary = json.loads((out / "scorecard.json").read_text())
    studies = summary["suites"]["families"]["studies"]
    assert list(studies) == ["tiny_eq60", "tiny_flyable"]
    for name, s in studies.items():
        assert s["runs"] == 6 and s["dir"] == str(out / "families" / name) and set(s["laws"]) == {"hb", "tbc"}
        assert set(s["paired"]["hb"]) == {"tbc"} and (out / f"scorecard_families_{name}.png").stat().st_size > 0
    onsets = {r["uncertainty.start"] for r in read_rows(out / "families" / "tiny_eq60")}
    assert len(onsets) == 3 and all(4.0 <= t <= 6.0 for t in onsets)
    flyable = studies["tiny_flyable"]["laws"]["tbc"]
    assert flyable["runs"] == {"all": 3, "flyable": 3}        # only flyable draws kept
    text = (out / "scorecard.md").read_text()
    for name in studies:
        assert f"## Suite `families`, study `{name}`" in text and f"![suite families, study {name}]" in text
