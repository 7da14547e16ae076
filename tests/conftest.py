"""Make the pure-Python cores importable straight from the source tree; fixtures more than
one test file uses."""
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
for pkg in ("hfv_runtime", "hfv_plant", "hfv_control", "hfv_sim", "hfv_tools", "hfv_campaign", "hfv_bringup"):
    path = str(ROOT / "src" / pkg)
    if path not in sys.path:
        sys.path.insert(0, path)


@pytest.fixture
def faulty_laws(monkeypatch):
    """tests/ros/faulty_laws.py's laws, registered for this test only: the registry is global
    and other tests list the laws it holds. Registered here, not by importing the module: it
    registers once, at its first import, into the registry of that moment (which may be an
    earlier test's copy, under whatever order pytest -n runs the files in)."""
    from hfv_control.laws import base
    monkeypatch.setattr(base, "_REGISTRY", {ch: dict(laws) for ch, laws in base._REGISTRY.items()})
    from ros import faulty_laws as laws
    for cls in (laws.NaNAtStepVelocity, laws.KickAtStepVelocity, laws.RaiseAtStepAltitude):
        base.register_law(cls)
