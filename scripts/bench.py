#!/usr/bin/env python3
"""Measure every hot path and print the figures: python scripts/bench.py [--quick] [--json] [--markdown FILE].

A shim over benchmarks/suite.py: each module under benchmarks/ has run(quick) -> dict of
figures; they run in one invocation on this machine, so ratios between them compare like
with like. --quick is a short version for trends, not for the targets.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from benchmarks.suite import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
