#!/usr/bin/env python3
"""Run the whole test suite (pytest) inside the project environment, setting it up first.

Usage: python scripts/run_tests.py [pytest arguments...]   (e.g. -k trim, -x, tests/test_model.py)
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]

# guarded: a worker process spawned by a test (a Dask LocalCluster) imports this module again
if __name__ == "__main__":
    _bootstrap.ensure()
    import pytest

    sys.exit(pytest.main(["-ra", "--rootdir", str(ROOT), *(sys.argv[1:] or [str(ROOT / "tests")])]))
