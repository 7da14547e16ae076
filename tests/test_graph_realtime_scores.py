"""Realtime and lockstep give the same scores: equal when no command was late, and within a
stated tolerance when some were (a late command holds the previous one for a step).

The test flies 8 s at 2x and allows 2 % relative plus an absolute floor (TOLERANCE), wide
enough for a loaded CI machine with many late commands; README.md quotes this tolerance.
"""
import json

from ros.graph_support import run_script
from ros.support import require_ros

TOLERANCE = {  # key path -> absolute floor; the relative part is 2 %
    ("velocity", "rms_error", "whole"): 0.002, ("velocity", "max_abs_error", "whole"): 0.002,
    ("altitude", "rms_error", "whole"): 0.02, ("altitude", "max_abs_error", "whole"): 0.02,
    ("throttle", "total_variation"): 1e-4, ("elevator", "total_variation"): 1e-4,
}


def _get(d, path):
    for key in path:
        d = d[key]
    return d


def test_realtime_scores_equal_lockstep_within_the_stated_tolerance(tmp_path):
    require_ros()
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    from hfv_tools.sim_bag import write_bag
    from hfv_tools.score import score_bag

    res = run_script("run_graph.py", "--realtime", "--rate-factor", "2", "--duration", "8", "--bag",
                     str(tmp_path / "rt"), "--quiet", "--stats-json", str(tmp_path / "stats.json"), timeout=120)
    assert res.returncode == 0, res.stderr
    late = json.loads((tmp_path / "stats.json").read_text())["plant"]["late"]
    write_bag(simulate(load_scenario(), duration=8.0), str(tmp_path / "lockstep"))  # = the lockstep graph, bit for bit
    rt, ls = score_bag(tmp_path / "rt"), score_bag(tmp_path / "lockstep")
    assert rt["states"] == ls["states"] == 801
    for path, floor in TOLERANCE.items():
        a, b = _get(rt, path), _get(ls, path)
        if late["velocity"] == late["altitude"] == 0:
            assert a == b, path
        else:
            assert abs(a - b) <= floor + 0.02 * abs(b), (path, a, b, late)
