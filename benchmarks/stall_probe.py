"""A bare 100 Hz loop beside a realtime graph run: does the machine itself stall?

No ROS, no Python work but the loop: SCHED_FIFO 10 where permitted (like the graph's
round trip), it sleeps to absolute 10 ms deadlines and records each wake-up later than
LATE_S. A stall it sees at the same time as the graph's late commands is the machine's
(a virtual CPU descheduled, the kernel), not the graph's. Run by benchmarks/graph.py for
its realtime runs; standalone: ``python benchmarks/stall_probe.py SECONDS`` prints JSON.
"""
from __future__ import annotations

import json
import os
import sys
import time

PERIOD = 0.01
LATE_S = 0.005


def probe(seconds: float) -> dict:
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(10))
        fifo = True
    except OSError:
        fifo = False
    start = time.monotonic()
    n = int(seconds / PERIOD)
    late = []
    worst = 0.0
    for k in range(1, n + 1):
        deadline = start + k * PERIOD
        pause = deadline - time.monotonic()
        if pause > 0:
            time.sleep(pause)
        lateness = time.monotonic() - deadline
        worst = max(worst, lateness)
        if lateness > LATE_S:
            late.append((round(k * PERIOD, 2), round(lateness * 1e3, 1)))
    return {"sched_fifo": fifo, "wakeups": n, "max_late_ms": round(worst * 1e3, 2),
            f"later_than_{LATE_S * 1e3:g}ms": late[:50], "count_late": len(late)}


if __name__ == "__main__":
    print(json.dumps(probe(float(sys.argv[1]) if len(sys.argv) > 1 else 10.0)))
