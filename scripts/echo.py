#!/usr/bin/env python3
"""Print a topic of a running graph as YAML (no ros2 CLI needed): a shim over hfv_bringup.echo."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()

from hfv_bringup.echo import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
