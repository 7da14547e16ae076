"""Benchmark of serving a run to Foxglove (issue 16): does it slow the graph?

``run(quick=False) -> dict``: the paper scenario in lockstep (100 s; quick: 10 s), REPS times
each, interleaved: run_graph.py as it is, with ``--foxglove`` and no client, and with
``--foxglove --foxglove-wait`` and a client (tests/ros/foxglove_client.py) subscribed to
every channel, reading all (a light client reading the socket in bulk, and the tests'
decoding client); the flight's real-time factor, the whole run's wall time and
what the client received. Then realtime (30 s; quick: 3 s) without and with a client:
late commands and state-to-command latency. Run: ``python benchmarks/foxglove.py [--quick]``.
"""
from __future__ import annotations

import json
import re
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT / "tests") not in sys.path:  # the protocol client of the tests (tests/ros/foxglove_client.py)
    sys.path.insert(0, str(ROOT / "tests"))
REPS = 3
URL = re.compile(r"Foxglove: open connection (ws://\S+)")


def _client(url: str, counts: dict) -> None:
    """Subscribe to every channel, then read the socket in bulk until the server closes it.

    A light client: the handshake and the subscription go through the tests' protocol
    client, the data is read raw (1 MiB at a time, not parsed), so that the figures are the
    cost of serving, not of a Python client decoding 10^4 frames per second on the same
    2 cores (``decoding_client``: the tests' client reading every frame, for comparison).
    """
    from ros.foxglove_client import FoxgloveClient

    with FoxgloveClient(url, timeout=120, raw=True) as client:
        client.subscribe(list(client.wait_advertised(["/hfv/state"])))
        counts["bytes"] = client.drain()


def _decoding_client(url: str, counts: dict) -> None:
    from ros.foxglove_client import FoxgloveClient

    with FoxgloveClient(url, timeout=120) as client:
        client.subscribe(list(client.wait_advertised(["/hfv/state"])))
        for topic, _, _ in client.messages():
            counts[topic] = counts.get(topic, 0) + 1


WAIT = ["--foxglove", "0", "--foxglove-wait"]
#: name -> (run_graph.py arguments, client)
SETTINGS = {"without": ([], None), "foxglove_no_client": (["--foxglove", "0"], None),
            "foxglove_client": (WAIT, _client), "foxglove_decoding_client": (WAIT, _decoding_client)}


def _run(*args: str, client=None) -> dict:
    with tempfile.TemporaryDirectory(prefix="hfv-bench-fox-") as tmp:
        stats = Path(tmp) / "stats.json"
        t0 = time.perf_counter()
        proc = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "run_graph.py"), *args, "--quiet",
                                 "--bag", str(Path(tmp) / "bag"), "--stats-json", str(stats)],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=tmp)
        counts, reader = {}, None
        for line in proc.stdout:
            m = URL.search(line)
            if m and client:
                reader = threading.Thread(target=client, args=(m.group(1), counts), daemon=True)
                reader.start()
        err = proc.stderr.read()
        proc.wait(timeout=300)
        outer = time.perf_counter() - t0
        if reader is not None:
            reader.join(timeout=30)
        if proc.returncode != 0:
            raise RuntimeError(f"run_graph {' '.join(args)} failed ({proc.returncode}):\n{err[-3000:]}")
        data = json.loads(stats.read_text())
    plant = data["plant"]
    return {"rtf": round(plant["rtf"], 2), "run_graph_wall_s": round(outer, 2), "ready_s": round(data["ready_time"], 2),
            "late_commands": plant["late"], "latency_ms": {k: round(v * 1e3, 3) for k, v in plant["latency"]["both"].items()
                                                          if k != "n"},
            "cpu_percent_of_one_core": {name: round(cpu / plant["wall_time"] * 100, 1)
                                        for name, cpu in data["cpu_flight_s"].items()},
            **({"client_received": counts} if client else {})}


def run(quick: bool = False) -> dict:
    duration = "10" if quick else "100"
    runs = {}
    for _ in range(1 if quick else REPS):  # interleaved: a burst of load elsewhere hits every setting alike
        for key, (extra, client) in SETTINGS.items():
            runs.setdefault(key, []).append(_run("--duration", duration, *extra, client=client))
    summary = {key: {"rtf_median": statistics.median(r["rtf"] for r in rs),
                     "run_graph_wall_s_median": statistics.median(r["run_graph_wall_s"] for r in rs),
                     "ready_s_median": statistics.median(r["ready_s"] for r in rs)} for key, rs in runs.items()}
    base = summary["without"]["rtf_median"]
    rt_s = "3" if quick else "30"
    return {
        "lockstep": summary,
        "lockstep_rtf_over_without": {key: round(s["rtf_median"] / base, 3) for key, s in summary.items()},
        "lockstep_runs": runs,
        "realtime_without": _run("--duration", rt_s, "--realtime"),
        "realtime_foxglove_client": _run("--duration", rt_s, "--realtime", *WAIT, client=_client),
    }


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT / "scripts"))
    import _bootstrap

    _bootstrap.ensure()
    print(json.dumps(run(quick="--quick" in sys.argv), indent=1))
