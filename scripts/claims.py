#!/usr/bin/env python3
"""The claims table C1-C5 from a held-out campaign (hfv_campaign.claims): a shim."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()  # set up ros2_ws/ if needed and run inside it

from hfv_campaign.claims_cli import main  # noqa: E402


def claim2() -> dict:
    """C2's control-step costs, measured now (benchmarks/control_step.py, quick)."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from benchmarks.control_step import run
    return run(quick=True)["claim2"]


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:], claim2=claim2))
