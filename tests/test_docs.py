"""The documentation site: its generated pages are current, it builds strictly, its examples fly.

A generated page (docs/reference/) that differs from what the code gives now fails here
(run ``python scripts/docs.py generate``); the strict build fails on any broken link,
missing anchor, page left out of the nav or other mkdocs warning.
"""
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import _docsite  # noqa: E402


def test_every_generated_page_is_current():
    assert _docsite.stale() == [], "stale generated pages: run python scripts/docs.py generate"


def test_every_script_shows_its_options():
    page = _docsite.cli_page()
    assert "has no `build_parser()`" not in page
    for script in _docsite.scripts():
        assert f"## `{script.name}`" in page


def test_the_generated_pages_follow_the_code():
    """Each page says what its source says: a topic, a field, a key, an option."""
    from hfv_campaign.spec import SPEC_KEYS, VARY_PATHS
    from hfv_control.scenario import CONTROL_KEYS
    from hfv_plant.scenario import PLANT_KEYS
    from hfv_runtime.contract import TOPICS
    pages = _docsite.pages()
    assert all(f"`{topic}`" in pages["reference/topics.md"] for topic in TOPICS)
    assert "| `sensed_pitch_rate` | `float64` |" in pages["reference/topics.md"]
    assert all(f"| `{k}` |" in pages["reference/scenario.md"]
               for table in (PLANT_KEYS, CONTROL_KEYS) for section in table.values() for k in section)
    assert all(f"| `{k}` |" in pages["reference/campaign-spec.md"] for k in [*SPEC_KEYS, *VARY_PATHS])
    assert "`--restart-delay S`" in pages["reference/cli.md"] and "`--foxglove-wait`" in pages["reference/cli.md"]


def test_the_site_builds_strict(tmp_path, monkeypatch):
    monkeypatch.setattr(_docsite, "SITE", tmp_path / "site")
    done = _docsite.mkdocs("build")
    problems = _docsite.warnings(done.stdout + done.stderr)
    assert done.returncode == 0 and problems == [], "\n".join(problems) or done.stderr[-3000:]
    assert (tmp_path / "site" / "reference" / "cli.html").is_file()


def test_the_tutorials_law_flies(tmp_path):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT / "docs" / "tutorials"), os.environ.get("PYTHONPATH", "")]),
               HFV_LAW_MODULES="pi_law")
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "simulate.py"), "--velocity-law", "pi",
                           "--duration", "20", "--no-bag"], env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.startswith("laws: velocity=pi altitude=hb;")
