#!/usr/bin/env python3
"""A scorecard for any laws against the baselines (hfv_campaign.scorecard): a shim."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()  # set up ros2_ws/ if needed and run inside it

from hfv_campaign.scorecard import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
