#!/usr/bin/env python3
"""Start Dask workers inside the project's environment (they import the hfv packages):
python scripts/dask_worker.py tcp://HOST:PORT [--nworkers N] (every option of `dask worker`;
one thread per worker process unless --nthreads is given: the runs are pure Python)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()

import os  # noqa: E402

from distributed.cli.dask_worker import main  # noqa: E402

if __name__ == "__main__":
    argv = sys.argv[1:]
    if "--nthreads" not in argv and not any(a.startswith("--nthreads=") for a in argv):
        argv += ["--nthreads", "1"]
    # worker processes spawned by the nanny find the package sources too
    sources = [str(_bootstrap.SRC / pkg) for pkg in _bootstrap.PACKAGES[1:]]
    os.environ["PYTHONPATH"] = os.pathsep.join([*sources, os.environ.get("PYTHONPATH", "")])
    sys.exit(main(argv, prog_name="dask_worker.py", standalone_mode=True))
