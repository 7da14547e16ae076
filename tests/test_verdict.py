"""The verdict per family (hfv_campaign.claims.family_report, family_tables, verdict): each
law against its oracle and the bound from a table whose answers are known by construction;
the one command that flies the families and writes the docs, on two small studies; and the
committed pages, which must be what the committed JSON renders."""
import json
import math
from pathlib import Path

import pytest

from hfv_campaign import family_tables
from hfv_campaign.claims import family_report

ROOT = Path(__file__).resolve().parents[1]
MEASURES = ("velocity_rms_uncertain", "altitude_rms_uncertain", "throttle_tv_uncertain", "elevator_tv_uncertain",
            "eta1_std_uncertain", "eta2_std_uncertain")


def _rows(n=10):
    """Draws 0-7 flyable (the bound's RMS errors 2 and 4), 8-9 not; the screen says within authority
    on draws 0-5. hb: bounded on even draws, every measure 3 + s; hb_oracle: every flyable draw,
    every measure 1 + s (so hb − oracle = 2); tbc: every flyable draw but 7, every measure 1 + s."""
    rows = []
    for s in range(n):
        fly = s < 8
        for law, ok, value in (("hb", s % 2 == 0, 3.0 + s), ("tbc", fly and s != 7, 1.0 + s),
                               ("hb_oracle", fly, 1.0 + s)):
            rows.append({"run_id": len(rows), "sample": s, "seed": s, "velocity_law": law, "altitude_law": law,
                         "plant": "flexible", "family": "fam", "bounded": ok, "flyable": fly,
                         "bound_velocity_rms_uncertain": 2.0, "bound_altitude_rms_uncertain": 4.0,
                         "bound_velocity_rms_nominal": 1.0, "bound_altitude_rms_nominal": 1.0,
                         "bound_reason": "", "bound_departure_time": math.nan,
                         "screen_beyond_t": math.nan if s < 6 else 70.0, **dict.fromkeys(MEASURES, value)})
    return rows


def test_a_family_report_with_known_answers():
    r = family_report(_rows())
    assert r["laws"] == ["hb", "tbc", "hb_oracle"] and r["draws"] == {"all": 10, "flyable": 8}
    assert r["within_authority"] == {"all": 6, "flyable": 6}
    assert r["bounded"]["flyable"] == {"hb": {"bounded": 4, "runs": 8}, "tbc": {"bounded": 7, "runs": 8},
                                       "hb_oracle": {"bounded": 8, "runs": 8}, "bound": {"bounded": 8, "runs": 8}}
    assert r["bounded"]["all"]["hb"] == {"bounded": 5, "runs": 10} and r["bounded"]["all"]["bound"]["bounded"] == 8
    assert list(r["oracle"]) == ["hb"] and r["oracle"]["hb"]["oracle"] == "hb_oracle"
    o = r["oracle"]["hb"]["compare"]["flyable"]
    assert o["bounded"]["only_hb_oracle_bounded"] == 4 and o["bounded"]["only_hb_bounded"] == 0
    for m in MEASURES:   # hb bounded on 0, 2, 4, 6 among the flyable: every difference +2
        assert o["measures"][m]["pairs"] == 4 and o["measures"][m]["diff"]["median"] == 2.0
        assert o["measures"][m]["p_wilcoxon"] == pytest.approx(2 / 2 ** 4)
    b = r["bound"]["tbc"]["flyable"]   # the bound has the RMS errors only
    assert set(b["measures"]) == {"velocity_rms_uncertain", "altitude_rms_uncertain"}
    assert b["bounded"]["only_bound_bounded"] == 1 and b["measures"]["altitude_rms_uncertain"]["pairs"] == 7
    assert b["measures"]["velocity_rms_uncertain"]["diff"]["median"] == 4.0 - 2.0    # tbc 1..7 against 2
    assert r["bound"]["hb"]["all"]["bounded"]["only_hb_bounded"] == 1                # draw 8: hb flies, the bound not
    c1 = r["claims"]["flyable"][0]
    assert c1["claim"] == "C1" and c1["bounded"]["only_tbc_bounded"] == 3 and c1["bounded"]["only_hb_bounded"] == 0
    assert [c["claim"] for c in r["claims"]["all"]] == ["C1", "C4", "C5"]


def test_the_tables_name_every_law_the_rows_fly():
    rows = _rows()
    rows += [dict(r, velocity_law="hb", altitude_law="mine", run_id=100 + i)    # a pair: HB's velocity law
             for i, r in enumerate(rows) if r["velocity_law"] == "tbc"]
    reports = json.loads(json.dumps({"st": family_report(rows)}))
    laws = family_tables.laws_table(reports)
    assert [line.split(" | ")[1] for line in laws.splitlines()[2:]] == ["`hb`", "`tbc`", "`hb_oracle`", "`hb/mine`"]
    assert "| `hb` | 50 % (4/8) | 50 % (5/10) | 100 % (8/8); 4 / 0 (p 0.1) | V RMS +2 (p 0.1), h RMS +2 (p 0.1); 4 pairs" \
        in laws
    assert family_tables.allows_table(reports).splitlines()[2] == "| fam (`st`) | 10 | 80 % (8/10) | 60 % (6/10) | 2 | - |"
    readme = family_tables.readme_table(reports, [])
    assert "| family | flyable | `hb` | `tbc` | `hb/mine` | C1 | C4 | C5 |" in readme
    assert "| 50 % (oracle 100 %) | 88 % | 88 % |" in readme and "| V +2 / +4, h +2 / +2 | V - / +2, h - / +0 |" in readme
    claims = family_tables.claims_table(reports)
    assert claims.count("| C1 smaller tracking errors") == 1 and "only tbc 3" in claims


def test_a_marked_block_is_rewritten_and_an_unknown_one_refused(tmp_path):
    page = tmp_path / "p.md"
    page.write_text("a\n<!-- verdict: x -->\nold\n<!-- /verdict: x -->\nb\n")
    assert family_tables.rewrite(page, {"x": "new"}) and page.read_text() == \
        "a\n<!-- verdict: x -->\nnew\n<!-- /verdict: x -->\nb\n"
    assert not family_tables.rewrite(page, {"x": "new"})
    page.write_text("<!-- verdict: y -->\n<!-- /verdict: y -->\n")
    with pytest.raises(ValueError, match="unknown verdict block 'y'"):
        family_tables.rewrite(page, {"x": "new"})


def _study(tmp_path, name, **change):
    import yaml
    from hfv_campaign.spec import load_spec

    quick = load_spec("scorecard_quick").raw
    raw = {**quick, "name": name, "family": name, "samples": 2, "duration": 6.0, "figures": "robustness",
           "vary": {**quick["vary"], "uncertainty.start": 2.0}, **change}
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(raw))
    return str(path)


def test_the_verdict_command_flies_the_families_and_writes_the_docs(tmp_path, monkeypatch):
    from hfv_campaign import families, verdict

    studies = (_study(tmp_path, "heldout"), _study(tmp_path, "second", uncertainty_mode="common"))
    monkeypatch.setattr(families, "FAMILY_STUDIES", studies)
    root = tmp_path / "repo"
    (root / "docs").mkdir(parents=True)
    (root / "README.md").write_text("# x\n<!-- verdict: readme -->\n<!-- /verdict: readme -->\n")
    (root / "docs" / "verdict.md").write_text("".join(f"<!-- verdict: {n} -->\n<!-- /verdict: {n} -->\n"
                                                      for n in ("allows", "laws", "claims", "findings")))
    argv = ["--out", str(tmp_path / "runs"), "--workers", "1", "--no-progress", "--no-stability", "--no-claim2"]
    assert verdict.main(argv, root=root) == 0
    fam = json.loads((root / "docs" / "claims_families.json").read_text())
    assert list(fam["families"]) == ["heldout", "second"] and fam["command"].startswith("python scripts/verdict.py")
    assert fam["families"]["second"]["flown"].endswith(" UTC")
    assert [c["claim"] for c in json.loads((root / "docs" / "claims.json").read_text())] == ["C1", "C4", "C5"]
    for f in ("claims_paired", "heldout_ecdf", "families_flyable", "families_bounded", "families_gaps"):
        assert (root / "docs" / "figures" / f"{f}.png").stat().st_size > 0, f
    _assert_rendered(root)
    assert "| heldout (`heldout`) |" in (root / "README.md").read_text()
    parts = sorted((tmp_path / "runs" / "second" / "parts").iterdir())
    stamps = [p.stat().st_mtime_ns for p in parts]
    assert verdict.main(argv, root=root) == 0          # resumed: nothing flown again
    assert [p.stat().st_mtime_ns for p in sorted((tmp_path / "runs" / "second" / "parts").iterdir())] == stamps


def _assert_rendered(root: Path) -> None:
    """Every generated page and block of ``root`` is what its committed JSON renders."""
    fam = json.loads((root / "docs" / "claims_families.json").read_text())
    heldout = json.loads((root / "docs" / "claims.json").read_text())
    reports = fam["families"]
    assert (root / "docs" / "claims_table.md").read_text() == family_tables.full_page(reports, heldout, fam["command"])
    generated = family_tables.blocks(reports, heldout, fam["command"])
    filled = 0
    for page in ("README.md", "docs/verdict.md", "docs/questions.md"):
        if (root / page).is_file():
            for m in family_tables._BLOCK.finditer((root / page).read_text()):
                name, filled = m.group(1), filled + 1
                assert m.group(0) == f"{family_tables.BEGIN.format(name)}\n{generated[name]}\n" \
                                     f"{family_tables.END.format(name)}", (page, name)
    assert filled >= 2


def test_the_committed_verdict_pages_are_what_the_committed_json_renders():
    _assert_rendered(ROOT)


def test_claims_py_given_several_campaigns_prints_the_tables_per_family(tmp_path, capsys):
    import pyarrow as pa
    import pyarrow.parquet as pq

    from hfv_campaign.claims_cli import main

    dirs = []
    for name, family in (("one", "fam1"), ("two", "fam2")):
        (tmp_path / name).mkdir()
        pq.write_table(pa.Table.from_pylist([dict(r, family=family) for r in _rows()]),
                       tmp_path / name / "results.parquet")
        dirs.append(str(tmp_path / name))
    (tmp_path / "fig").mkdir()
    assert main(dirs + ["--json", str(tmp_path / "f.json"), "--figures", str(tmp_path / "fig")]) == 0
    out = capsys.readouterr().out
    assert out.count("| fam1 (`one`) |") == 1 + 3 + 3 and "| fam2 (`two`) | `hb_oracle` |" in out
    assert "## What each family's draws allow" in out and "## The claims per family (hb against tbc" in out
    assert list(json.loads((tmp_path / "f.json").read_text())) == ["one", "two"]
    assert sorted(p.name for p in (tmp_path / "fig").iterdir()) == \
        ["families_bounded.png", "families_flyable.png", "families_gaps.png"]
    assert main(dirs + ["--pair", "hb"]) == 2 and "--pair: two laws" in capsys.readouterr().err
