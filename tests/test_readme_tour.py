"""README.md's commands, run as a newcomer runs them, on short durations.

TOUR maps every command of the README's shell blocks to how the suite exercises it: RUN, a
short form run here (in README order, all in one folder, so the bags the tour flies first
are the ones it scores, plots and replays later), or SEE, the test that already runs it
(file, and the function in it). The test fails on a README command TOUR does not list, and
on an entry whose command the README no longer has: this table is the one place to adjust
when the README changes. An entry with ``needs`` is skipped while that file is missing
(features of branches not merged yet: the lead adjusts them at merge).
"""
from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from functools import lru_cache
from pathlib import Path

import pytest
from plugin_dist import example_pythonpath
from ros.support import ros_env

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
RUN, SEE = "run", "see"
_SWAP_TEST = "tests/test_graph_realtime_swap.py::test_realtime_run_switched_by_swap_controller"


@lru_cache
def _example_installed(folder: Path) -> dict:
    """The environment in which examples/hfv_example_laws is installed as the README's pip line
    installs it: its entry point (group hfv.laws), name and version, the sources in place
    (tests/plugin_dist.py; the real pip install stays out of the suite: it needs the network)."""
    return {"PYTHONPATH": example_pythonpath(folder / "site")}


#: README command -> (RUN, short form[, needs, extra env of the tour's folder]) or (SEE, "file::function"[, needs])
TOUR = {
    "python scripts/run_graph.py": (SEE, "tests/test_graph_run.py::test_lockstep_run_records_every_step_and_the_swap"),
    "python scripts/run_tests.py": (SEE, "tests/test_readme_tour.py::test_every_readme_command_is_in_the_tour"),
    "python scripts/run_graph.py --bag runs/hb": (RUN, "python scripts/run_graph.py --bag runs/hb --duration 2"),
    "python scripts/simulate.py --law tbc --bag runs/tbc": (RUN, "python scripts/simulate.py --law tbc --bag runs/tbc "
                                                                 "--duration 2"),
    "python scripts/run_graph.py --law tbc --swap 60:altitude=hb --bag runs/swap":
        (RUN, "python scripts/run_graph.py --law tbc --swap 1:altitude=hb --bag runs/swap --duration 2"),
    "python scripts/run_graph.py --realtime --duration 300": (SEE, _SWAP_TEST),
    "python scripts/swap_controller.py altitude tbc": (SEE, _SWAP_TEST),
    "python scripts/run_graph.py --realtime --foxglove":
        (SEE, "tests/test_foxglove_live.py::test_a_client_decodes_the_states_the_bag_recorded_with_the_advertised_schemas"),
    "python scripts/replay_bag.py runs/hb --foxglove":
        (SEE, "tests/test_foxglove_live.py::test_replay_serves_a_recorded_bag_with_the_derived_signals"),
    "python scripts/score_bag.py runs/hb runs/tbc": (RUN, "python scripts/score_bag.py runs/hb runs/tbc"),
    "python scripts/score_bag.py runs/hb --json": (RUN, "python scripts/score_bag.py runs/hb --json"),
    "python scripts/plot_bag.py runs/hb runs/tbc --out figs --overview figs/overview.png":
        (RUN, "python scripts/plot_bag.py runs/hb runs/tbc --out figs --overview figs/overview.png"),
    "python scripts/replay_bag.py runs/hb --rate 2": (RUN, "python scripts/replay_bag.py runs/hb --rate 2"),
    "python scripts/replay_bag.py runs/hb --rerun altitude=hb": (RUN, "python scripts/replay_bag.py runs/hb "
                                                                      "--rerun altitude=hb"),
    "python scripts/campaign.py robustness --runs 20 --out runs/robustness":
        (RUN, "python scripts/campaign.py robustness --runs 1 --workers 1 --no-progress --out runs/robustness"),
    # your own law: the example plug-in installed as its pyproject says (_example_installed)
    "python scripts/laws.py": (RUN, "python scripts/laws.py", None, _example_installed),
    "python scripts/pip.py install -e examples/hfv_example_laws":
        (SEE, "tests/test_example_laws.py::test_laws_py_lists_the_example_with_its_entry_point"),
    "python scripts/simulate.py --law pid --bag runs/pid":
        (RUN, "python scripts/simulate.py --law pid --bag runs/pid --duration 2", None, _example_installed),
    "python scripts/run_graph.py --altitude-law pid --bag runs/pid-graph":
        (RUN, "python scripts/run_graph.py --altitude-law pid --bag runs/pid-graph --duration 2", None,
         _example_installed),
    "python scripts/verdict.py": (SEE, "tests/test_verdict.py::test_the_verdict_command_flies_the_families_and_writes_the_docs"),
    "python scripts/scorecard.py --law pid --suite quick --out runs/scorecard":
        (RUN, "python scripts/scorecard.py --law pid --suite quick --out runs/scorecard --workers 1 --no-progress",
         None, _example_installed),
}


def readme_commands(text: str) -> list:
    """Every command line of the README's shell blocks (```bash, ```sh or bare ```), comments cut."""
    commands, shell = [], None
    for line in text.splitlines():
        fence = re.match(r"^```(\w*)\s*$", line)
        if fence:
            shell = fence.group(1) in ("", "bash", "sh", "shell") if shell is None else None
            continue
        if shell:
            command = " ".join(line.split("#")[0].split())
            if command:
                commands.append(command)
    return commands


def test_every_readme_command_is_in_the_tour():
    commands = readme_commands(README.read_text())
    assert len(commands) == len(set(commands)), "a README command appears twice"
    assert sorted(set(commands) - set(TOUR)) == [], "README commands that TOUR does not map"
    assert sorted(set(TOUR) - set(commands)) == [], "TOUR entries whose command is no longer in the README"


def test_the_readme_fits_a_front_page():
    assert len(README.read_text().splitlines()) <= 250


@pytest.mark.parametrize("command", [c for c, how in TOUR.items() if how[0] == SEE])
def test_a_command_another_test_runs_is_there(command):
    _, target, *needs = TOUR[command]
    _skip_unless(needs)
    path, _, function = target.partition("::")
    assert (ROOT / path).is_file(), f"{command}: {path} is missing"
    assert not function or re.search(rf"^def {function}\(", (ROOT / path).read_text(), re.M), \
        f"{command}: no {function} in {path}"


@pytest.fixture(scope="module")
def tour_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("tour")


def _skip_unless(needs):
    if needs and needs[0] and not (ROOT / needs[0]).exists():
        pytest.skip(f"{needs[0]} is not on this branch yet")


@pytest.mark.parametrize("command", [c for c, how in TOUR.items() if how[0] == RUN])
def test_a_tour_command_runs(command, tour_dir):
    _, short, *rest = TOUR[command]
    _skip_unless(rest)
    words = shlex.split(short)
    assert words[:2] == ["python", words[1]] and words[1].startswith("scripts/"), short
    env = ros_env()   # replay publishes into a domain of its own, not the machine's default
    for key, value in (rest[1](tour_dir) if len(rest) > 1 else {}).items():
        env[key] = os.pathsep.join(p for p in (value, env.get(key, "")) if p) if key == "PYTHONPATH" else value
    done = subprocess.run([sys.executable, str(ROOT / words[1]), *words[2:]], cwd=tour_dir, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"{short}: exit {done.returncode}\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}"


def test_every_readme_link_resolves():
    targets = re.findall(r"\]\(([^)#\s]+)", README.read_text())
    assert [t for t in targets if not t.startswith("http") and not (ROOT / t).exists()] == []
