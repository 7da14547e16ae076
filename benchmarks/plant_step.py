"""Benchmark of the plant hot path and of trim + linearize.

``run(quick=False) -> dict`` (for a central bench script) times one 10 ms publish period of
``Plant.step`` (RK4, default sub-steps) with the eq. 60 uncertainty inactive (t < 50 s) and
active (t > 50 s, coefficients rebuilt at each RK stage time), as median and spread over
repeats, and one trim + 9-state linearization + poles and zeros.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from benchmarks._support import stats, use_sources  # noqa: E402

use_sources("hfv_plant")

from hfv_plant.linearize import linearize  # noqa: E402
from hfv_plant.plant import Plant  # noqa: E402
from hfv_plant.trim import trim  # noqa: E402


def _period(tp, start_step: int, repeats: int, steps: int) -> dict:
    plant = Plant()
    Phi, de = tp.u
    samples = []
    for _ in range(repeats):
        plant.reset(tp.x, step=start_step)
        t0 = time.perf_counter()
        for _ in range(steps):
            plant.step(Phi, de)
        samples.append((time.perf_counter() - t0) / steps * 1e6)
    out = stats(samples)
    out["steps_per_repeat"] = steps
    out["substeps"] = plant.substeps
    return out


def _trim_linearize(repeats: int) -> dict:
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        tp = trim(7846.4, 85000.0)
        lin = linearize(tp)
        lin.poles()
        lin.zeros(["delta_e"], ["gamma"])
        lin.zeros(["Phi", "delta_e"], ["V", "h"])
        samples.append((time.perf_counter() - t0) * 1e6)
    return stats(samples)


def run(quick: bool = False) -> dict:
    """Timings in microseconds; ``quick`` uses fewer repeats (a few tenths of a second in all)."""
    repeats, steps = (5, 200) if quick else (21, 1000)
    tp = trim(7846.4, 85000.0)
    return {
        "plant_period_nominal": _period(tp, 0, repeats, steps),
        "plant_period_uncertain": _period(tp, 5100, repeats, steps),
        "trim_linearize_zeros": _trim_linearize(5 if quick else 21),
        "python": sys.version.split()[0],
    }


if __name__ == "__main__":
    quick = "--quick" in sys.argv[1:]
    for name, value in run(quick).items():
        if isinstance(value, dict):
            print(f"{name:<24} median {value['median_us']:9.1f} us   p10 {value['p10_us']:9.1f}   "
                  f"p90 {value['p90_us']:9.1f}   ({value['repeats']} repeats)")
        else:
            print(f"{name:<24} {value}")
