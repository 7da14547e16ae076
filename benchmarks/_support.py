"""What the benchmark modules share: the package sources on sys.path, timing statistics.

Each module imports this as ``benchmarks._support`` after putting the checkout on
sys.path, so that it runs both standalone (``python benchmarks/NAME.py``) and from
scripts/bench.py.
"""
from __future__ import annotations

import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def use_sources(*packages: str) -> None:
    """Put src/<package> of this checkout first on sys.path (no build needed)."""
    for package in packages:
        path = str(ROOT / "src" / package)
        if path not in sys.path:
            sys.path.insert(0, path)


def stats(samples_us: list) -> dict:
    """Median, p10, p90 and min of timings in microseconds."""
    q = statistics.quantiles(samples_us, n=10)
    return {"median_us": statistics.median(samples_us), "p10_us": q[0], "p90_us": q[-1],
            "min_us": min(samples_us), "repeats": len(samples_us)}
