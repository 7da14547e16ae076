#!/usr/bin/env python3
"""HB with model-predicted or measured error derivatives: flights, sampled-loop modes, noise (a shim)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()  # set up ros2_ws/ if needed and run inside it

from hfv_sim.derivative_study import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
