"""The whole 100 s paper scenario flown by the graph equals the offline simulator, bit for bit.

Too long for the test suite (tests/test_graph_run.py checks 2-3 s runs with swaps): for
each law (default HB and TBC on both channels) the simulator writes its bag, then
run_graph.py flies the scenario in process and in composed mode (default /clock rate),
and tests/ros/bag_compare.py compares every field of every state, reference and command
(but compute_time and publisher_gid) and every switch, fault and departure Event. Prints one JSON object;
exit 1 on a difference.
Run: ``python benchmarks/graph_equality.py [LAW ...]``.
"""
from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def check(law: str, tmp: Path) -> dict:
    from ros.bag_compare import by_step, differences

    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    from hfv_tools.sim_bag import write_bag

    write_bag(simulate(load_scenario(), law, law), str(tmp / f"sim_{law}"))
    sim = by_step(tmp / f"sim_{law}")
    out = {}
    for mode in ("process", "composed"):
        bag = tmp / f"{mode}_{law}"
        cmd = [sys.executable, str(ROOT / "scripts" / "run_graph.py"), "--law", law, "--bag", str(bag), "--quiet"]
        res = subprocess.run(cmd + (["--composed"] if mode == "composed" else []), capture_output=True, text=True,
                             timeout=600, cwd=tmp)
        if res.returncode != 0:
            out[mode] = {"error": res.stderr[-2000:]}
            continue
        graph = by_step(bag)
        out[mode] = {"differences": differences(graph, sim),
                     "messages": {topic: len(graph[topic]) for topic in graph if topic != "switch"},
                     "summary": next(line for line in res.stdout.splitlines() if "flew" in line)}
    return out


def main(laws) -> int:
    sys.path.insert(0, str(ROOT / "tests"))
    with tempfile.TemporaryDirectory(prefix="hfv-equality-") as tmp:
        result = {law: check(law, Path(tmp)) for law in laws}
    print(json.dumps(result, indent=1))
    ok = all("error" not in r and not r["differences"] for modes in result.values() for r in modes.values())
    return 0 if ok else 1


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT / "scripts"))
    import _bootstrap

    _bootstrap.ensure()
    sys.exit(main(sys.argv[1:] or ["hb", "tbc"]))
