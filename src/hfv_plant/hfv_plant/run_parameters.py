"""The parameters every node of the graph takes to know its run: one scenario file.

``scenario`` (a path; empty: the paper's) is loaded with a loader of the file's parts (the
plant node: the plant's part, hfv_plant.scenario; the controller and reference nodes: the whole
file, hfv_control.scenario), so a node and the simulator read one file the same way; ``rate``
and ``duration`` default to the scenario's and may be overridden (run_graph passes --rate and
--duration so).
"""
from __future__ import annotations

from typing import Any, Callable, NamedTuple

from .scenario import load_plant_part


class RunParameters(NamedTuple):
    scenario: Any        # what ``load`` gave: hfv_plant.scenario.PlantPart or hfv_control.scenario.Scenario
    scenario_path: str
    rate: float
    duration: float

    @property
    def dt(self) -> float:
        return 1.0 / self.rate

    @property
    def steps(self) -> int:
        """N: the last step of the run (x_N gets no command)."""
        return round(self.duration * self.rate)


def declare_run(node, load: Callable = load_plant_part) -> RunParameters:
    """Declare ``scenario``, ``rate`` and ``duration`` on ``node``; the run they describe, its
    scenario read by ``load`` (default: the plant's part)."""
    path = node.declare_parameter("scenario", "").value
    scenario = load(path or None)
    rate = float(node.declare_parameter("rate", float(scenario.rate)).value)
    duration = float(node.declare_parameter("duration", float(scenario.duration)).value)
    if not (rate > 0.0 and duration > 0.0):
        raise ValueError(f"{node.get_name()}: rate and duration must be positive, got {rate!r} Hz, {duration!r} s")
    return RunParameters(scenario, path, rate, duration)
