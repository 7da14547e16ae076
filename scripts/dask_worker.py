#!/usr/bin/env python3
"""Start Dask workers inside the project's environment (they import the hfv packages):
python scripts/dask_worker.py tcp://HOST:PORT [--nworkers N] (every option of `dask worker`;
one thread per worker process unless --nthreads is given: the runs are pure Python). The
workers get the campaign's worker settings (hfv_campaign.runner.WORKER_CONFIG) and import
its engine as they start (WORKER_PRELOAD), as a LocalCluster's do."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()

import os  # noqa: E402

import dask  # noqa: E402
from distributed.cli.dask_worker import main  # noqa: E402

from hfv_campaign.runner import WORKER_CONFIG, WORKER_PRELOAD  # noqa: E402

if __name__ == "__main__":
    argv = sys.argv[1:]
    if "--nthreads" not in argv and not any(a.startswith("--nthreads=") for a in argv):
        argv += ["--nthreads", "1"]
    for module in WORKER_PRELOAD:
        argv += ["--preload", module]
    dask.config.set(WORKER_CONFIG)
    # worker processes spawned by the nanny find the package sources too
    sources = [str(_bootstrap.SRC / pkg) for pkg in _bootstrap.PACKAGES[1:]]
    os.environ["PYTHONPATH"] = os.pathsep.join([*sources, os.environ.get("PYTHONPATH", "")])
    sys.exit(main(argv, prog_name="dask_worker.py", standalone_mode=True))
