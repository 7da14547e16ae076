"""A realtime graph run, switched while flying with swap_controller.py (and an unknown law
refused with the node's reason); swap_controller.py without a graph; a realtime run where
SCHED_FIFO is not permitted. Late commands are counted and reported, never asserted absent:
how many a loaded machine misses is a benchmark figure (benchmarks/graph.py), not behaviour."""
import json
import os
import re

import pytest

from ros.graph_support import (domain_of, kill_group, processes_in_domain, run_script, sched_fifo_refused_prefix,
                               start_script, wait_script)
from ros.support import require_ros


@pytest.fixture
def own_registry(tmp_path, monkeypatch):
    """Run files of this test's own (HFV_GRAPHS_DIR, inherited by the scripts it starts):
    swap_controller.py without --domain sees this test's graph alone, or none, whatever graphs
    other tests fly beside it (pytest -n; their domains stay apart by the ports in use)."""
    monkeypatch.setenv("HFV_GRAPHS_DIR", str(tmp_path / "graphs"))


def test_swap_controller_without_a_graph_says_so(own_registry):
    res = run_script("swap_controller.py", "altitude", "tbc", timeout=30)
    assert res.returncode == 2
    assert "no graph is running" in res.stderr


def test_realtime_run_switched_by_swap_controller(tmp_path, own_registry):
    require_ros()
    from hfv_tools.bag_io import open_bag

    bag = tmp_path / "realtime"
    graph = start_script("run_graph.py", "--realtime", "--duration", "8", "--bag", str(bag), "--quiet")
    tools = []
    try:
        domain = domain_of(graph.stdout.readline())
        # both at once, so that a slow start of either still lands while the graph flies
        tools = [start_script("swap_controller.py", "velocity", "nosuch"),
                 start_script("swap_controller.py", "altitude", "tbc")]
        refused, swapped = (wait_script(p, timeout=40) for p in tools)
        out, err = graph.communicate(timeout=60)
    finally:
        for p in [graph, *tools]:
            kill_group(p)
    assert refused.returncode == 2
    assert "rejected by /velocity_controller: unknown velocity law 'nosuch'" in refused.stderr
    assert swapped.returncode == 0, swapped.stderr
    m = re.search(r"altitude: switched hb -> tbc at t = ([0-9.]+) s \(step (\d+)\)", swapped.stdout)
    assert m, swapped.stdout
    t_switch, step = float(m.group(1)), int(m.group(2))
    assert graph.returncode == 0, err
    assert processes_in_domain(domain) == []
    late = re.search(r"late commands (\d+) velocity, (\d+) altitude", out)
    assert late, out
    with open_bag(bag) as b:
        msgs = list(b.messages())
    states = [m.step for t, _, m in msgs if t == "/hfv/state"]
    assert states == list(range(801))
    events = [m for t, _, m in msgs if t == "/hfv/events"]
    switches = [e for e in events if e.kind == "switch"]
    assert [(e.channel, e.to_law, e.step) for e in switches] == [("altitude", "tbc", step)]
    assert abs(step * 0.01 - t_switch) < 1e-9
    # every late command is in the bag as an Event, and the totals match what was printed
    n_late = sum(1 for e in events if e.kind == "late_command")
    assert n_late == int(late.group(1)) + int(late.group(2))


def test_realtime_where_sched_fifo_is_not_permitted_runs_on_with_one_note(tmp_path):
    require_ros()
    from hfv_tools.bag_io import open_bag

    prefix = sched_fifo_refused_prefix()
    if prefix is None:
        pytest.skip("SCHED_FIFO is permitted here and setpriv cannot take CAP_SYS_NICE away")
    bag = tmp_path / "no_fifo"
    res = run_script("run_graph.py", "--realtime", "--duration", "2", "--bag", str(bag), "--quiet",
                     "--stats-json", str(tmp_path / "stats.json"), timeout=90, prefix=prefix)
    assert res.returncode == 0, res.stderr
    notes = [line for line in res.stderr.splitlines() if "SCHED_FIFO" in line]
    assert len(notes) == 1 and notes[0].startswith("run_graph: note: SCHED_FIFO not permitted here"), res.stderr
    sched = json.loads((tmp_path / "stats.json").read_text())["scheduling"]
    assert all(s["threads"] > 0 and s["fifo"] == 0 for s in sched.values()), sched
    assert all(s["cpus"] == sorted(os.sched_getaffinity(0)) for s in sched.values()), sched  # realtime: not pinned
    assert re.search(r"late commands \d+ velocity, \d+ altitude", res.stdout), res.stdout
    with open_bag(bag) as b:
        assert [m.step for _, _, m in b.messages(["/hfv/state"])] == list(range(201))
