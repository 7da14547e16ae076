#!/usr/bin/env python3
"""List every known control law (built-in and plug-ins): channel, gains, gain sets, origin: a shim."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()

from hfv_control.laws.catalog import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
