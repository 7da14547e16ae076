"""The run parameters of the controller and reference nodes: hfv_plant.run_parameters with the
whole scenario file (hfv_control.scenario: the laws' part too)."""
from __future__ import annotations

from hfv_plant.run_parameters import RunParameters, declare_run as _declare_run

from .scenario import load_scenario

__all__ = ["RunParameters", "declare_run"]


def declare_run(node) -> RunParameters:
    """Declare ``scenario``, ``rate`` and ``duration`` on ``node``; the run, its scenario whole."""
    return _declare_run(node, load_scenario)
