"""Benchmark of the bag tools: writer and recorder-path throughput, scorer time and memory.

``run(quick=False) -> dict``: on synthetic runs at 100 Hz (6 topics, about 6 messages per
step) of 100 s and 1000 s (quick: 10 s and 100 s), written once with rosbags' 1 MiB chunks
(as the simulator writes) and once flushed every second (as the recorder writes):

* writer: BagWriter.write (fields -> CDR -> bag) and the recorder's per-message path
  (stamp read from the CDR + BagWriter.write_raw), messages per second;
* decoding: microseconds per State message, rosbags' deserialize_cdr vs FieldReader;
* scorer: wall time (best of a few) and messages per second; peak Python memory
  (tracemalloc, a separate run since tracing slows it) and the process's peak RSS.
"""
from __future__ import annotations

import resource
import shutil
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from benchmarks._support import use_sources  # noqa: E402

use_sources("hfv_sim", "hfv_tools")

from hfv_sim import scoring  # noqa: E402
from hfv_tools import bag_io, score, synthetic  # noqa: E402


def _writer(tmp: Path, n: int) -> dict:
    fields = synthetic.signals(1234, 100.0, 50.0)["/hfv/state"]
    start = time.perf_counter()
    with bag_io.BagWriter(tmp / "w_fields", {}) as writer:
        for k in range(n):
            writer.write("/hfv/state", k * 10_000_000, fields)
    t_fields = time.perf_counter() - start
    cdr = [bag_io.serialize("/hfv/state", k * 10_000_000, fields) for k in range(n)]
    start = time.perf_counter()
    with bag_io.BagWriter(tmp / "w_raw", {}) as writer:
        write, stamp = writer.write_raw, bag_io.cdr_stamp_ns
        for k, data in enumerate(cdr):
            write("/hfv/state", stamp(data), data)
            if k % 600 == 599:  # the recorder flushes every second (~600 messages at 100 Hz)
                writer.flush()
    t_raw = time.perf_counter() - start
    return {"messages": n, "write_fields_msg_per_s": round(n / t_fields),
            "recorder_path_msg_per_s": round(n / t_raw)}


def _decoding(n: int = 5000) -> dict:
    store = bag_io.typestore()
    data = bag_io.serialize("/hfv/state", 1, synthetic.signals(7, 100.0, 50.0)["/hfv/state"])
    reader = bag_io.FieldReader("hfv_msgs/msg/State", scoring.STATE_FIELDS)
    start = time.perf_counter()
    for _ in range(n):
        store.deserialize_cdr(data, "hfv_msgs/msg/State")
    full = time.perf_counter() - start
    start = time.perf_counter()
    for _ in range(n):
        reader.read(data)
    fast = time.perf_counter() - start
    return {"deserialize_cdr_us": round(full / n * 1e6, 2), "field_reader_us": round(fast / n * 1e6, 2),
            "speedup": round(full / fast, 1)}


def _score(path: Path, messages: int, repeats: int) -> dict:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        score.score_bag(path)
        times.append(time.perf_counter() - start)
    tracemalloc.start()
    score.score_bag(path)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    best = min(times)
    return {"score_s": round(best, 3), "score_msg_per_s": round(messages / best),
            "peak_traced_MB": round(peak / 2**20, 2)}


def run(quick: bool = False) -> dict:
    durations = (10.0, 100.0) if quick else (100.0, 1000.0)
    tmp = Path(tempfile.mkdtemp(prefix="hfv_bench_bags_"))
    try:
        out = {"writer": _writer(tmp, 20_000 if quick else 100_000), "decoding": _decoding()}
        for seconds in durations:
            for kind, flush in (("1MiB_chunks", None), ("1s_chunks", 100)):
                path = tmp / f"run_{seconds:g}_{kind}"
                start = time.perf_counter()
                counts = synthetic.write_run(path, seconds, flush_every=flush)
                written = time.perf_counter() - start
                scored = sum(n for topic, n in counts.items() if topic != "/clock")
                entry = {"bag_MB": round(sum(f.stat().st_size for f in path.iterdir()) / 2**20, 2),
                         "messages": sum(counts.values()), "messages_scored": scored,
                         "synthetic_write_s": round(written, 2)}
                entry.update(_score(path, scored, 2 if seconds >= 1000 else 3))
                out[f"score_{seconds:g}s_{kind}"] = entry
                shutil.rmtree(path)
        out["peak_rss_MB"] = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)
        return out
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    import json

    print(json.dumps(run(quick="--quick" in sys.argv), indent=1))
