"""The engine: a chunk of runs -> rows (``run_rows``), batched by default.

``run_rows(spec, runs)`` is what the runner calls on a worker. The default engine, "batch",
flies the whole chunk with hfv_sim.batch.run_batch on its compiled engine (one batch per
plant model, each run with its own uncertainty and onset, the laws grouped inside it); "numpy"
the same batch on numpy arrays (the engine before the compiled one, for comparisons). "scalar"
flies each run with the simulator (``run_row``); it is also the fallback, row by row, for what a
batch cannot fly: a scenario with scheduled swaps, or a chunk run_batch refuses or cannot start
(a bad gain, a failed trim: the scalar engine makes each such run a row with its reason). All
give the same rows under the one equality rule (hfv_sim.equality; tests/test_campaign.py), wall time aside: a batched
row's wall time is its batch's divided by its runs. The score is hfv_sim.scoring's, the
numbers score_bag gives on the run's bag, so ``--rerun`` with ``--bag`` checks the row against
the bag it writes. A run that raises is a row with its reason, never an exception out of here.

Every row also says what its draw allows (``reference_columns``, docs/campaigns.md): the
oracle bound (hfv_control.laws.bound) flown on the run's draw (its plant, uncertainty,
initial condition and reference: the law pair and gains aside), batched, once per distinct
draw of the chunk, gives ``flyable`` and the bound's own scores; the authority screen
(hfv_sim.authority) gives the smallest margins to the actuator limits and the first
instant beyond authority.
"""
from __future__ import annotations

import math
import re
import sys
import time
import traceback
from pathlib import Path

import numpy as np

from hfv_sim import authority
from hfv_sim.batch import RunSpec, run_batch
from hfv_sim.simulator import default_params, simulate
from hfv_sim.scoring import chattering, score_result, stamp_time
from hfv_tools.sim_bag import write_bag

from .spec import ENGINES, Spec, plant_of, scenario_of

#: the score columns of a row, in order (besides run_id, seed, laws, plant and the varied parameters)
SCORE_COLUMNS = (
    "velocity_rms_nominal", "velocity_rms_uncertain", "altitude_rms_nominal", "altitude_rms_uncertain",
    "velocity_max_nominal", "velocity_max_uncertain", "altitude_max_nominal", "altitude_max_uncertain",
    "throttle_tv", "elevator_tv", "throttle_tv_uncertain", "elevator_tv_uncertain",
    "eta1_std_uncertain", "eta2_std_uncertain", "throttle_saturated_s", "elevator_saturated_s", "simulated_s",
    "elevator_tv_per_s_nominal", "elevator_tv_per_s_uncertain", "elevator_hf_rms_nominal",
    "elevator_hf_rms_uncertain", "velocity_step_us", "altitude_step_us", "wall_time")
#: delta_e's chattering computed from its trace (hfv_sim.scoring.chattering), which only
#: the scalar engine keeps: NaN in a batched row (the total variation per second is the score's)
TRACE_COLUMNS = ("elevator_hf_rms_nominal", "elevator_hf_rms_uncertain")
#: columns measured in wall time (not reproducible): the control-step costs and the run's wall time
TIMING_COLUMNS = ("velocity_step_us", "altitude_step_us", "wall_time")
#: the oracle bound's law (both channels) and its columns on every row: whether it keeps the
#: draw bounded to the end, when and why it departs, its RMS errors per phase
BOUND_LAW = "bound"
BOUND_COLUMNS = ("flyable", "bound_departure_time", "bound_reason", "bound_velocity_rms_nominal",
                 "bound_velocity_rms_uncertain", "bound_altitude_rms_nominal", "bound_altitude_rms_uncertain")
#: every column ``reference_columns`` adds (the bound's, then the screen's)
REFERENCE_COLUMNS = BOUND_COLUMNS + authority.COLUMNS
#: engines of run_rows, the default first, and the largest default chunk (runs per task) of
#: each: a batch pays numpy's per-call overhead once per step for all its runs, so it wants
#: thousands (the robustness study's runs per CPU second at 500 / 1000 / 2000 runs per chunk:
#: about 20 / 26 / 31 on a loaded machine, ``bench.py --only batch``, robustness_chunk; 4000
#: runs on 2 local workers, quiet machine: 46.5 runs/s at 1000, 56.7 at 2000)
DEFAULT_CHUNK = {"batch": 2000, "numpy": 2000, "scalar": 2}


def default_chunk(engine: str, runs: int, workers: int) -> int:
    """Runs per task when the user gives none: at most DEFAULT_CHUNK[engine], in a number of
    tasks that is a multiple of ``workers``, as equal as they can be, so that the workers get
    as many runs each and finish together (no chunk flown alone at the end): 4000 runs on 2
    workers are two tasks of 2000, 2000 runs two of 1000, 10000 runs six of 1667."""
    workers = max(1, workers)
    tasks = workers * max(1, -(-runs // (workers * DEFAULT_CHUNK[engine])))
    return max(1, -(-runs // tasks))


_AT = re.compile(r"at t = ([0-9.eE+-]+) s")


def _num(v) -> float:
    return math.nan if v is None else float(v)


def _std(rms, mean) -> float:
    """sqrt(rms^2 - mean^2) (NaN for an empty phase; 0 where rounding makes it negative)."""
    return math.nan if rms is None or mean is None else math.sqrt(max(0.0, rms * rms - mean * mean))


def step_cost_us(res) -> dict:
    """channel -> the median wall time of the law's control step over the run, in microseconds
    (the simulator's compute_time; the median, robust to a loaded machine's preemptions)."""
    return {ch: float(np.median(t)) * 1e6 if len(t) else math.nan for ch, t in res.compute_time.items()}


def row_from_score(run: dict, score: dict, diverged: str, simulated_s: float, wall: float, step_us: dict,
                   chatter: dict) -> dict:
    """The row of one run from score_bag's dict, the simulator's departure, if any, the
    control-step costs (``step_cost_us``) and delta_e's chattering (``trace_chattering``,
    or ``score_chattering`` where there is no trace)."""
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
        row[f"{cmd}_tv_uncertain"] = _num(score[cmd]["total_variation_by_phase"]["uncertain"])
        row[f"{cmd}_saturated_s"] = _num(score[cmd]["time_saturated"]["whole"])
    for eta in ("eta1", "eta2"):   # the bending's fluctuation about its mean in the uncertain phase
        row[f"{eta}_std_uncertain"] = _std(score["flexible_rms"][eta]["uncertain"],
                                           score["flexible_mean"][eta]["uncertain"])
    row.update(chatter)
    row.update(simulated_s=float(simulated_s), velocity_step_us=step_us["velocity"],
               altitude_step_us=step_us["altitude"], wall_time=float(wall))
    return row


def trace_chattering(res) -> dict:
    """delta_e's chattering columns of a simulated run, per phase, from its trace."""
    t_u = float(res.scenario.uncertainty.start)
    out = {}
    for phase, window in (("nominal", (-math.inf, t_u)), ("uncertain", (t_u, math.inf))):
        c = chattering(res.command["altitude"], res.dt, *window)
        out[f"elevator_tv_per_s_{phase}"], out[f"elevator_hf_rms_{phase}"] = c["tv_per_s"], c["hf_rms"]
    return out


def score_chattering(score: dict, dt: float) -> dict:
    """The same from a score alone (a batch keeps no trace): the total variation per second
    of each phase (its increments counted as scoring counts them), no RMS above the cut-off."""
    el, t_u = score["elevator"], float(score["uncertainty_start"])
    n_nominal = int(np.sum(stamp_time(np.arange(el["count"]), dt) <= t_u))   # commands with t <= t_u
    increments = {"nominal": n_nominal - 1, "uncertain": el["count"] - max(n_nominal, 1)}
    out = {}
    for phase, n in increments.items():
        tv = el["total_variation_by_phase"][phase]
        out[f"elevator_tv_per_s_{phase}"] = tv / (n * dt) if n > 0 and tv is not None else math.nan
        out[f"elevator_hf_rms_{phase}"] = math.nan
    return out


def base_row(run: dict) -> dict:
    return {"run_id": run["run_id"], "sample": run["sample"], "seed": run["seed"],
            "velocity_law": run["velocity_law"], "altitude_law": run["altitude_law"], "plant": run["plant"],
            "family": run["family"],
            **run["params"]}


def failed_row(run: dict, reason: str) -> dict:
    row = base_row(run)
    row.update(bounded=False, departure_time=math.nan, reason=reason, **{k: math.nan for k in SCORE_COLUMNS})
    return row


def fly(spec: Spec, run: dict, bag: str | None = None):
    """Simulate one run (and write its bag at ``bag``); returns the SimResult."""
    scenario = scenario_of(spec, run)
    params = plant_of(run)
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
                              step_cost_us(res), trace_chattering(res))
    except Exception as exc:  # a run that raises is a row with its reason
        where = traceback.extract_tb(exc.__traceback__)[-1]
        return failed_row(run, f"error: {type(exc).__name__}: {exc} ({Path(where.filename).name}:{where.lineno})")


#: a batch steps every run's law at once, so no run has a control-step cost of its own
#: (the scalar engine measures it: fwnn_size flies with engine scalar)
BATCH_STEP_US = {"velocity": float("nan"), "altitude": float("nan")}


def _batch_rows(spec: Spec, runs: list, engine: str) -> list:
    """Rows of the runs that fly in a batch; None where a run needs the scalar engine."""
    rows: list = [None] * len(runs)
    specs, where = [], []
    for i, run in enumerate(runs):
        try:
            scenario = scenario_of(spec, run)
        except Exception:   # the scalar engine makes it a row with its reason
            continue
        if not scenario.swaps:
            specs.append(RunSpec(scenario, run["velocity_law"], run["altitude_law"], plant_params=plant_of(run)))
            where.append(i)
    if not specs:
        return rows
    try:
        results = run_batch(specs, engine="numpy" if engine == "numpy" else "compiled")
    except Exception as exc:   # a row the batch refuses or cannot trim: the chunk goes scalar, row by row
        print(f"campaign: the batched engine refused a chunk of {len(specs)} runs ({exc}); flying them one "
              "by one on the scalar engine (same rows, tens of times slower)", file=sys.stderr, flush=True)
        return rows
    for i, rs, res in zip(where, specs, results):
        dep = res["departure"]
        simulated = (res["states"] - 1) * (1.0 / rs.scenario.rate)   # the simulator's t[-1]
        rows[i] = row_from_score(runs[i], res, dep["reason"] if dep else "", simulated, res["wall_time"],
                                 BATCH_STEP_US, score_chattering(res, 1.0 / rs.scenario.rate))
    return rows


def draw_key(run: dict) -> str:
    """What the bound and the screen see of a run: its plant and every parameter but the gains."""
    return repr((run["plant"], sorted((k, v) for k, v in run["params"].items() if not k.startswith("gains."))))


def _bound_columns(res: dict | None, reason: str = "") -> dict:
    if res is None:
        return {"flyable": False, "bound_departure_time": math.nan, "bound_reason": reason,
                **{c: math.nan for c in BOUND_COLUMNS[3:]}}
    dep = res["departure"]
    ok = res["bounded"]["ok"] and dep is None
    why = dep["reason"] if dep else ("" if ok else res["bounded"]["reason"])
    m = _AT.search(why) if not ok else None
    out = {"flyable": bool(ok), "bound_reason": why,
           "bound_departure_time": dep["t"] if dep else float(m.group(1)) if m else math.nan}
    for ch in ("velocity", "altitude"):
        for phase in ("nominal", "uncertain"):
            out[f"bound_{ch}_rms_{phase}"] = _num(res[ch]["rms_error"][phase])
    return out


def reference_columns(spec: Spec, runs: list) -> list:
    """REFERENCE_COLUMNS of each run (dicts, in order): the bound and the screen of its draw,
    each draw computed once (the bound's runs in one batch; a draw whose bound cannot start
    is not flyable, with the reason)."""
    keys = [draw_key(r) for r in runs]
    first = {}
    for k, run in zip(keys, runs):
        first.setdefault(k, run)
    scen = {k: scenario_of(spec, run) for k, run in first.items()}
    specs = [RunSpec(scen[k], BOUND_LAW, BOUND_LAW, plant_params=plant_of(first[k])) for k in first]
    # a lone draw flies beside a twin: in a batch of one the score's sums over time run on a
    # contiguous column (numpy's pairwise order), in any wider batch row by row, and the last bit
    # of a draw's columns would depend on how a campaign was cut into chunks
    twin = specs[:1] if len(specs) == 1 else []
    try:
        flown = dict(zip(first, (_bound_columns(res) for res in run_batch(specs + twin))))
    except Exception:   # one by one: the draw that cannot start says why
        flown = {}
        for k, rs in zip(first, specs):
            try:
                flown[k] = _bound_columns(run_batch([rs])[0])
            except Exception as exc:
                flown[k] = _bound_columns(None, f"error: {type(exc).__name__}: {exc}")
    cols = {}
    for k, run in first.items():
        sc = scen[k]
        try:
            screened = authority.screen(sc, sc.uncertainty.make(), plant_of(run) or default_params()).columns()
        except Exception:
            screened = {c: math.nan for c in authority.COLUMNS}
        cols[k] = {**flown[k], **screened}
    return [dict(cols[k]) for k in keys]


def run_rows(spec: Spec, runs: list, engine: str = ENGINES[0], references: bool | None = None) -> list:
    """The engine interface: a chunk of runs -> their rows, in order (see the module docstring);
    ``references``: with the bound's and the screen's columns (REFERENCE_COLUMNS; default: the
    spec's ``references``)."""
    references = spec.references if references is None else references
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
    rows = _batch_rows(spec, runs, engine) if engine != "scalar" else [None] * len(runs)
    rows = [row if row is not None else run_row(spec, run) for row, run in zip(rows, runs)]
    if references:
        for row, extra in zip(rows, reference_columns(spec, runs)):
            row.update(extra)
    return rows
