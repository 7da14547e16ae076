#!/usr/bin/env python3
"""Run the whole test suite (pytest) inside the project environment, setting it up first.

Usage: python scripts/run_tests.py [pytest arguments...]   (e.g. -k trim, -x, tests/test_model.py)

The tests run on every core this process may use (pytest-xdist), one test file per worker
(``--dist loadfile``: a file's tests share their module fixtures and run in order); ``-n 0``
runs them in this process (for ``--pdb``), ``-n N`` on N workers.
"""
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def parallel(args: list) -> list:
    """pytest-xdist's options for ``args``: a worker per core and a file per worker, unless
    the caller chose the number of workers (-n, --numprocesses) or left xdist out (-p no:xdist)."""
    if any(a.startswith(("-n", "--numprocesses")) or a in ("no:xdist", "-pno:xdist") for a in args):
        return []
    return ["-n", str(len(os.sched_getaffinity(0))), "--dist", "loadfile"]


# guarded: a worker process spawned by a test (a Dask LocalCluster) imports this module again
if __name__ == "__main__":
    _bootstrap.ensure()
    import pytest

    args = sys.argv[1:]
    sys.exit(pytest.main(["-ra", "--rootdir", str(ROOT), *parallel(args), *(args or [str(ROOT / "tests")])]))
