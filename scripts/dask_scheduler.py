#!/usr/bin/env python3
"""Start a Dask scheduler inside the project's environment: python scripts/dask_scheduler.py [--port N]
(every option of `dask scheduler`, e.g. --scheduler-file FILE)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()

from distributed.cli.dask_scheduler import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:], prog_name="dask_scheduler.py", standalone_mode=True))
