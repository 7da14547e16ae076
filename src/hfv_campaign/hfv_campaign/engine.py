"""The engine: one run spec -> one row (``run_row``), and a chunk of runs -> rows (``run_rows``).

``run_rows`` is the interface the runner calls on a worker; today it flies each run with the
scalar simulator (hfv_control.simulator.simulate). A batched engine plugs in here with the
same signature. The row's score is hfv_tools.score.score_result, the numbers score_bag gives
on the run's bag, so ``--rerun`` with ``--bag`` checks the row against the bag it writes.
A run that raises is a row with its reason, never an exception out of here.
"""
from __future__ import annotations

import math
import re
import time
import traceback
from pathlib import Path

import numpy as np

from hfv_control.simulator import simulate
from hfv_plant.params import load_params
from hfv_control.scoring import score_result
from hfv_tools.sim_bag import write_bag

from .spec import Spec, scenario_of

#: the score columns of a row, in order (besides run_id, seed, laws, plant and the varied parameters)
SCORE_COLUMNS = (
    "velocity_rms_nominal", "velocity_rms_uncertain", "altitude_rms_nominal", "altitude_rms_uncertain",
    "velocity_max_nominal", "velocity_max_uncertain", "altitude_max_nominal", "altitude_max_uncertain",
    "throttle_tv", "elevator_tv", "throttle_saturated_s", "elevator_saturated_s", "simulated_s",
    "velocity_step_us", "altitude_step_us", "wall_time")
#: columns measured in wall time (not reproducible): the control-step costs and the run's wall time
TIMING_COLUMNS = ("velocity_step_us", "altitude_step_us", "wall_time")
_AT = re.compile(r"at t = ([0-9.eE+-]+) s")


def _num(v) -> float:
    return math.nan if v is None else float(v)


def step_cost_us(res) -> dict:
    """channel -> the median wall time of the law's control step over the run, in microseconds
    (the simulator's compute_time; the median, robust to a loaded machine's preemptions)."""
    return {ch: float(np.median(t)) * 1e6 if len(t) else math.nan for ch, t in res.compute_time.items()}


def row_from_score(run: dict, score: dict, diverged: str, simulated_s: float, wall: float, step_us: dict) -> dict:
    """The row of one run from score_bag's dict, the simulator's departure, if any, and the
    control-step costs (``step_cost_us``)."""
    row = base_row(run)
    ok = score["bounded"]["ok"] and not diverged
    reason = diverged or ("" if ok else score["bounded"]["reason"])
    when = simulated_s if diverged else math.nan
    if not diverged and reason:
        m = _AT.search(reason)
        when = float(m.group(1)) if m else math.nan
    row.update(bounded=bool(ok), departure_time=when, reason=reason)
    for ch in ("velocity", "altitude"):
        for phase in ("nominal", "uncertain"):
            row[f"{ch}_rms_{phase}"] = _num(score[ch]["rms_error"][phase])
            row[f"{ch}_max_{phase}"] = _num(score[ch]["max_abs_error"][phase])
    for cmd in ("throttle", "elevator"):
        row[f"{cmd}_tv"] = _num(score[cmd]["total_variation"])
        row[f"{cmd}_saturated_s"] = _num(score[cmd]["time_saturated"]["whole"])
    row.update(simulated_s=float(simulated_s), velocity_step_us=step_us["velocity"],
               altitude_step_us=step_us["altitude"], wall_time=float(wall))
    return row


def base_row(run: dict) -> dict:
    return {"run_id": run["run_id"], "sample": run["sample"], "seed": run["seed"],
            "velocity_law": run["velocity_law"], "altitude_law": run["altitude_law"], "plant": run["plant"],
            **run["params"]}


def failed_row(run: dict, reason: str) -> dict:
    row = base_row(run)
    row.update(bounded=False, departure_time=math.nan, reason=reason, **{k: math.nan for k in SCORE_COLUMNS})
    return row


def fly(spec: Spec, run: dict, bag: str | None = None):
    """Simulate one run (and write its bag at ``bag``); returns the SimResult."""
    scenario = scenario_of(spec, run)
    params = load_params().rigid() if run["plant"] == "rigid" else None
    res = simulate(scenario, plant_params=params)
    if bag is not None:
        write_bag(res, bag, {"campaign": spec.name, "run_id": run["run_id"], "seed": run["seed"]})
    return res


def run_row(spec: Spec, run: dict) -> dict:
    """One run spec -> one row (never raises)."""
    t0 = time.perf_counter()
    try:
        res = fly(spec, run)
        return row_from_score(run, score_result(res), res.diverged, float(res.t[-1]), time.perf_counter() - t0,
                              step_cost_us(res))
    except Exception as exc:  # a run that raises is a row with its reason
        where = traceback.extract_tb(exc.__traceback__)[-1]
        return failed_row(run, f"error: {type(exc).__name__}: {exc} ({Path(where.filename).name}:{where.lineno})")


def run_rows(spec: Spec, runs: list) -> list:
    """The engine interface: a chunk of runs -> their rows, in order."""
    return [run_row(spec, run) for run in runs]
