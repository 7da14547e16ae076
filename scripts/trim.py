#!/usr/bin/env python3
"""Trim and linearize the vehicle: python scripts/trim.py --V 7846.4 --h 85000 [--rigid] [--json] [--plot F.png]

The logic lives in hfv_tools.trim_cli (importable and tested without this shim).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402  BOOTSTRAP: enter the project environment first

_bootstrap.ensure()
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src" / "hfv_plant"))
from hfv_tools.trim_cli import main  # noqa: E402

sys.exit(main())
