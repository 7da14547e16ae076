"""Make the pure-Python cores importable straight from the source tree."""
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
for pkg in ("hfv_runtime", "hfv_plant", "hfv_control", "hfv_sim", "hfv_tools", "hfv_campaign", "hfv_bringup"):
    path = str(ROOT / "src" / pkg)
    if path not in sys.path:
        sys.path.insert(0, path)
