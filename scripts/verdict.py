#!/usr/bin/env python3
"""The whole verdict from nothing: the family campaigns, the claims, the figures and the docs' tables (hfv_campaign.verdict): a shim."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()  # set up ros2_ws/ if needed and run inside it

from claims import claim2  # noqa: E402
from hfv_campaign.verdict import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:], root=Path(__file__).resolve().parents[1], claim2=claim2))
