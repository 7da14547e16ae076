"""Benchmark of the batched engine (hfv_sim.batch): the compiled engine beside the numpy one.

``run(quick=False) -> dict``, every case flown by both engines in this one process (the
100 s paper scenario; ``quick``: 10 s runs), CPU time of this process (single core: the figure
that holds whatever else the machine runs), wall time and the 1-minute load average beside it:

- ``batch``: B = 1 and 8 identical-law batches (HB on both channels, eq. 60 on): ms per step;
- ``robustness_chunk``: the first N runs of the robustness study (HB and TBC, per-coefficient
  uncertainty) flown by hfv_campaign.engine.run_rows as a worker's task does, N = 8, 500, 1000,
  2000: runs per CPU second;
- ``drawn_onset_chunk``: 500 runs of a user's spec, eq. 60's common factor with drawn amplitude,
  frequency, phase and onset, flexible and rigid, HB and TBC (issue 20: grouped by onset it flew
  B = 2 batches);
- ``compile``: a robustness chunk of 8 on the compiled engine with an empty kernel cache (cold:
  tracing, numba's compilation and the flight) and from the cache (warm), against numpy's;
- ``profile``: where a compiled run-step's time goes (``_profile``);
- the scalar simulator's single run.

``ratio`` is numpy's CPU time over the compiled engine's, from the same invocation.
"""
from __future__ import annotations

import math
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import numpy as np  # noqa: E402

from benchmarks._support import use_sources  # noqa: E402

use_sources("hfv_plant", "hfv_control", "hfv_sim", "hfv_tools", "hfv_campaign")

from hfv_sim import kernel  # noqa: E402
from hfv_sim.batch import RunSpec, run_batch  # noqa: E402
from hfv_control.scenario import load_scenario  # noqa: E402
from hfv_sim.simulator import simulate  # noqa: E402

PAPER_S = 100.0
#: the campaign engines of run_rows: the compiled batch and the numpy one
ENGINES = {"compiled": "batch", "numpy": "numpy"}


def _clock(fly) -> tuple:
    load = os.getloadavg()[0]
    c0, w0 = time.process_time(), time.perf_counter()
    out = fly()
    return time.process_time() - c0, time.perf_counter() - w0, load, out


def _side_by_side(fly, runs: int, duration: float, steps: int) -> dict:
    """``fly(engine)`` on both engines: CPU and wall seconds, runs (of 100 s) per CPU second,
    ms per step, the load, and numpy's CPU time over the compiled engine's."""
    out = {}
    for engine in ENGINES:
        cpu, wall, load, rows = _clock(lambda: fly(engine))
        out[engine] = {"cpu_s": round(cpu, 3), "wall_s": round(wall, 3),
                       "runs_per_s_cpu": round(runs * duration / PAPER_S / cpu, 2),
                       "ms_per_step_cpu": round(cpu / steps * 1e3, 4), "load_1min": round(load, 2),
                       "bounded": sum(bool(r["bounded"]["ok"] if isinstance(r["bounded"], dict) else r["bounded"])
                                      for r in rows)}
    out["ratio"] = round(out["numpy"]["cpu_s"] / out["compiled"]["cpu_s"], 1)
    return out


def _chunk(spec, runs: int) -> tuple:
    from hfv_campaign.spec import expand
    return spec, list(expand(spec))[:runs]


def _robustness(runs: int, duration: float | None):
    from hfv_campaign.spec import load_spec, parse_spec, rescaled

    spec = rescaled(load_spec("robustness"), max(runs // 2, 1))
    raw = {**spec.raw, "name": "bench", "figures": "none", **({"duration": duration} if duration else {})}
    return _chunk(parse_spec(raw, "bench"), runs)


def _drawn_onset(runs: int, duration: float | None):
    from hfv_campaign.spec import parse_spec

    raw = {"name": "onset", "scenario": "paper", "seed": 5, "samples": -(-runs // 4), "uncertainty_mode": "common",
           "plants": ["flexible", "rigid"], "figures": "none",
           "laws": [{"velocity": "hb", "altitude": "hb"}, {"velocity": "tbc", "altitude": "tbc"}],
           "vary": {"uncertainty.start": {"uniform": [30.0, 60.0]}, "uncertainty.amplitude": {"uniform": [0.0, 0.4]},
                    "uncertainty.frequency": {"uniform": [0.1, 1.0]},
                    "uncertainty.phase": {"uniform": [0.0, 6.283185307179586]}}}
    if duration:
        raw["duration"] = duration
        raw["vary"]["uncertainty.start"] = {"uniform": [0.3 * duration, 0.6 * duration]}
    return _chunk(parse_spec(raw, "onset"), runs)


def _campaign_case(make, runs: int, duration: float | None) -> dict:
    """A campaign chunk on both engines, without the reference columns (the engines alone: the
    bound flies on the numpy engine either way), the compiled one's kernels compiled first (a 0.1 s
    flight of the same chunk: ``compile`` measures compilation on its own)."""
    from hfv_campaign.engine import run_rows

    short, few = make(runs, 0.1)
    run_rows(short, few, ENGINES["compiled"], references=False)
    spec, chunk = make(runs, duration)
    T = duration or PAPER_S
    return _side_by_side(lambda engine: run_rows(spec, chunk, ENGINES[engine], references=False), len(chunk), T,
                         round(T * 100))


def _compile_time(duration: float | None) -> dict:
    """A robustness chunk of 8 runs (HB and TBC) on the compiled engine with an empty kernel
    cache (cold: tracing, numba's compilation of its structure and the flight), then from the
    cache as a new process finds it (warm: machine code loaded, the flight), CPU and wall; the
    numpy engine's CPU for the same chunk is robustness_chunk.N8's."""
    from hfv_campaign.engine import run_rows

    spec, chunk = _robustness(8, duration)
    saved = kernel.CACHE

    def unload():   # the next flight loads its kernel from kernel.CACHE (numba: its machine code)
        for name in [m for m in sys.modules if m.startswith("hfv_kernel_")]:
            del sys.modules[name]
    with tempfile.TemporaryDirectory(prefix="hfv-kernels-") as tmp:
        kernel.CACHE = Path(tmp)
        unload()
        cold = _clock(lambda: run_rows(spec, chunk, ENGINES["compiled"], references=False))
        unload()
        warm = _clock(lambda: run_rows(spec, chunk, ENGINES["compiled"], references=False))
    kernel.CACHE = saved
    unload()
    return {"cold_cpu_s": round(cold[0], 2), "cold_wall_s": round(cold[1], 2), "warm_cpu_s": round(warm[0], 2),
            "warm_wall_s": round(warm[1], 2), "compile_cpu_s": round(cold[0] - warm[0], 2),
            "load_1min": round(os.getloadavg()[0], 2)}

def _per_call_us(fn, harness: str, args: tuple, n: int) -> float:
    """CPU microseconds per call of the compiled function ``fn`` in a numba loop (``harness``:
    the source of ``loop(n, ...)``, whose inputs vary with the iteration so nothing is hoisted)."""
    import numba
    ns = {"numba": numba, "fn": fn}
    exec(harness, ns)
    loop = ns["loop"]
    loop(2, *args)                                   # compile the harness
    best = math.inf
    for _ in range(5):
        c0 = time.process_time()
        loop(n, *args)
        best = min(best, time.process_time() - c0)
    return best / n * 1e6


def _varied(name: str, count: int) -> list:
    """The harness's arguments name[0..count-1], each changed by a relative 1e-12 per
    iteration: no part of the timed function is loop-invariant (LLVM would hoist it)."""
    return [f"{name}[{q}] * (1.0 + i * 1e-12)" for q in range(count)]


def _sum(prefix: str, count: int) -> str:
    return " + ".join(f"{prefix}[{q}]" for q in range(count))


def _profile(duration: float) -> dict:
    """Where a compiled run-step's time goes, a robustness chunk of 64 runs (HB and TBC,
    per-coefficient uncertainty, 100 s): the batch's CPU time per run-step, the kernel's share
    (its block calls, the rest is the engine's Python: score sums, set-up, results), and each
    recorded function timed alone in a compiled loop (best of 5) times its calls per step:
    the coefficients c(t) (27 sines each), eqs. 1-7, the sensors' readings, each law group."""
    from hfv_campaign.engine import plant_of, scenario_of
    from hfv_plant.sensors import measurement, true_readings
    from hfv_plant.trace import Tape
    from hfv_sim import batch
    import numba

    spec, chunk = _robustness(64, duration)
    specs = [RunSpec(scenario_of(spec, r), r["velocity_law"], r["altitude_law"], plant_params=plant_of(r))
             for r in chunk]
    run_batch(specs)                                 # compiled and cached
    runs = [batch._resolve(i, s) for i, s in enumerate(specs)]
    seen: dict = {}
    flight = batch._Flight(sorted(runs, key=lambda r: batch._law_order(r, seen)))
    block, layout = kernel.compile_flight(flight)
    spent = [0.0]

    def timed(*a):
        c0 = time.process_time()
        block(*a)
        spent[0] += time.process_time() - c0
    c0 = time.process_time()
    flight.fly_compiled(timed, layout)
    total = time.process_time() - c0
    rows = flight.results(0.0)
    run_steps = sum(r["states"] - 1 for r in rows)
    module = sys.modules[block.py_func.__module__]
    source = Path(module.__file__).read_text()
    fns = {name: getattr(module, name) for name in vars(module)
           if name.startswith(("coefficients_", "derivatives_", "factors_"))}
    calls = {name: source.count(name + "(") for name in fns}
    n = 20000
    out = {"runs": len(rows), "run_steps": run_steps,
           "total_us": total / run_steps * 1e6, "kernel_us": spent[0] / run_steps * 1e6}
    out["python_us"] = out["total_us"] - out["kernel_us"]
    # the same flight with the uncertainty removed from the kernel's table (every onset at
    # infinity: the nominal coefficients, no factors kept): what the time-varying coefficients cost
    table = kernel.uncertainty_table
    spent_nominal = [0.0]

    def nominal_table(*a):
        T = table(*a)
        T[:, 0] = math.inf
        return T

    def timed_nominal(*a):
        c0 = time.process_time()
        block(*a)
        spent_nominal[0] += time.process_time() - c0
    kernel.uncertainty_table = nominal_table
    try:
        again = batch._Flight(flight.runs)
        again.fly_compiled(timed_nominal, layout)
    finally:
        kernel.uncertainty_table = table
    out["kernel_nominal_us"] = spent_nominal[0] / sum(r["states"] - 1 for r in again.results(0.0)) * 1e6
    out["uncertainty_us"] = out["kernel_us"] - out["kernel_nominal_us"]
    rows_of = layout.rows
    UNC = kernel.uncertainty_table(flight.runs, rows_of, flight.dt, flight.substeps)
    m = rows_of.m
    SC = np.zeros((len(flight.runs), 2 * m + 1))
    x0 = np.array([float(v[0]) for v in batch._Flight(flight.runs[:1]).x])
    c_now = np.array(flight.coeffs.at(60.0))[:, 0]
    T = flight.n * flight.dt
    parts = {}
    for name, fn in fns.items():
        if name.startswith("coefficients_"):   # over the flight's times: before the onset they return at once
            SC[0, :m], SC[0, m:2 * m] = np.sin(UNC[0, rows_of.p:rows_of.p + m]), np.cos(UNC[0, rows_of.p:rows_of.p + m])
            h = ("@numba.njit\ndef loop(n, UNC, SC, T, G):\n    s = 0.0\n    for i in range(n):\n"
                 "        c = fn(i * T / n, i % G, UNC, 0, SC)\n        s += " + _sum("c", 27) + "\n    return s\n")
            us = _per_call_us(fn, h, (UNC, SC, T, rows_of.G), n)
            parts["coefficients"] = {"us_per_call": us, "calls_per_step": calls[name], "us": us * calls[name]}
        elif name.startswith("factors_"):
            h = ("@numba.njit\ndef loop(n, UNC, SC, dt):\n    s = 0.0\n    for i in range(n):\n"
                 "        fn(i, i * dt, dt, UNC, 0, SC)\n        s += SC[0, 0]\n    return s\n")
            us = _per_call_us(fn, h, (UNC, SC, flight.dt), n)
            parts["factors"] = {"us_per_call": us, "calls_per_step": calls[name], "us": us * calls[name]}
        else:
            args = ", ".join(_varied("X", 9) + _varied("U", 2) + _varied("C", 27))
            h = ("@numba.njit\ndef loop(n, X, U, C):\n    s = 0.0\n    for i in range(n):\n"
                 f"        d = fn({args})\n        s += " + _sum("d", 9) + "\n    return s\n")
            us = _per_call_us(fn, h, (x0, np.array([float(flight.Pa[0]), float(flight.da[0])]), c_now), n)
            parts["plant_derivatives"] = {"us_per_call": us, "calls_per_step": calls[name], "us": us * calls[name]}
    # the sensors' readings (inline in the block): the same recorded lines as a function of their own
    tape = Tape("v")
    xs, cs = [tape.value(f"x{q}") for q in range(9)], [tape.value(f"c{q}") for q in range(27)]
    Pa, da = tape.value("Pa"), tape.value("da")
    meas = measurement(true_readings(xs, (Pa, da), cs, flight.p, kernel.TRACED_EQUATIONS), flight.p.g)
    src = kernel._function("sense", [f"x{q}" for q in range(9)] + ["Pa", "da"] + [f"c{q}" for q in range(27)],
                           tape.lines, "(" + ", ".join(tape.ref(v) for v in meas) + ",)")
    ns = {"numba": numba, "math": math}
    exec(kernel.PRELUDE + "\n" + src.replace(kernel._JIT, "@numba.njit"), ns)
    args = ", ".join(_varied("X", 9) + _varied("U", 2) + _varied("C", 27))
    h = ("@numba.njit\ndef loop(n, X, U, C):\n    s = 0.0\n    for i in range(n):\n"
         f"        d = fn({args})\n        s += " + _sum("d", len(meas)) + "\n    return s\n")
    us = _per_call_us(ns["sense"], h, (x0, np.array([float(flight.Pa[0]), float(flight.da[0])]), c_now), n)
    parts["sensors"] = {"us_per_call": us, "calls_per_step": 1, "us": us}
    # each law group: one call per step for its runs (weighted by its share of the run-steps)
    fresh = batch._Flight(flight.runs)
    fresh.alpha = fresh.x[3] - fresh.x[2]
    s = fresh.plant_state(0, 0.0)
    R = flight.tables[0, 0]
    state = [float(np.asarray(v).flat[0]) for v in (*s[2:11], s.alpha, s.qbar, s.Phi_applied, s.delta_e_applied,
                                                    *s.measurement)] + [float(v) for v in R]
    A = np.array(state)
    steps_of = {j: r["states"] - 1 for j, r in enumerate(rows)}
    for ch in ("velocity", "altitude"):
        for e in layout.groups[ch]:
            fn = getattr(module, e.fn)
            pos = np.arange(flight.B)[e.group.sel] if e.group.sel is not None else np.arange(flight.B)
            j = int(pos[0])
            P = np.zeros((max(len(layout.params), 1), flight.B))
            for q, v in enumerate(e.params):
                P[e.param_first + q, pos] = v
            S0 = np.zeros((max(len(e.initial), 1), flight.B))
            for q, v in enumerate(e.initial):
                S0[q, pos] = v
            args = ", ".join(["i", "i * 0.01"] + _varied("A", len(state)))
            h = ("@numba.njit\ndef loop(n, A, P, S0, j):\n    S = S0.copy()\n    s = 0.0\n    for i in range(n):\n"
                 "        for q in range(S.shape[0]):\n            S[q, j] = S0[q, j]\n"
                 f"        v, sat, e = fn({args}, P, {e.param_first}, S, 0, j)\n        s += v + e\n    return s\n")
            us = _per_call_us(fn, h, (A, P, S0, j), n)
            share = sum(steps_of[int(q)] for q in pos) / run_steps
            parts[f"{ch}_{e.group.law.name}"] = {"us_per_call": us, "calls_per_step": share, "us": us * share}
    for v in parts.values():
        for k in ("us_per_call", "us", "calls_per_step"):
            v[k] = round(v[k], 4)
    out["parts"] = parts
    out["rest_of_kernel_us"] = out["kernel_us"] - sum(v["us"] for v in parts.values())
    for k in ("total_us", "kernel_us", "python_us", "rest_of_kernel_us", "kernel_nominal_us", "uncertainty_us"):
        out[k] = round(out[k], 4)
    out["load_1min"] = round(os.getloadavg()[0], 2)
    return out


def run(quick: bool = False) -> dict:
    sc = load_scenario()
    duration = 10.0 if quick else PAPER_S
    steps = round(duration * sc.rate)
    out = {"compile": _compile_time(10.0 if quick else None)}
    for engine in ENGINES:                       # imports, trim cache, the kernels of the cases
        run_batch([RunSpec(sc, "hb", "hb", duration=0.1)], engine=engine)
    out["batch"] = {f"B{B}": _side_by_side(lambda e: run_batch([RunSpec(sc, "hb", "hb", duration=duration)] * B,
                                                               engine=e), B, duration, steps)
                    for B in (1, 8)}
    sizes = (8, 20) if quick else (8, 500, 1000, 2000)
    out["robustness_chunk"] = {f"N{n}": _campaign_case(_robustness, n, 10.0 if quick else None) for n in sizes}
    out["drawn_onset_chunk"] = {f"N{n}": _campaign_case(_drawn_onset, n, 10.0 if quick else None)
                                for n in ((20,) if quick else (500,))}
    numpy_8 = out["robustness_chunk"]["N8"]["numpy"]["cpu_s"]
    out["compile"]["numpy_over_cold"] = round(numpy_8 / out["compile"]["cold_cpu_s"], 1)
    out["compile"]["numpy_over_warm"] = round(numpy_8 / out["compile"]["warm_cpu_s"], 1)
    out["profile"] = _profile(10.0 if quick else None)
    cpu = _clock(lambda: simulate(sc, "hb", "hb", duration=duration))[0]
    out["scalar_simulate"] = {"cpu_s": round(cpu, 3), "ms_per_step_cpu": round(cpu / steps * 1e3, 4)}
    return out


def _line(label: str, fig: dict) -> str:
    c, n = fig["compiled"], fig["numpy"]
    return (f"{label:<28} compiled {c['runs_per_s_cpu']:9.2f} runs/CPU s {c['ms_per_step_cpu']:8.4f} ms/step | "
            f"numpy {n['runs_per_s_cpu']:8.2f} runs/CPU s {n['ms_per_step_cpu']:8.4f} ms/step | "
            f"x{fig['ratio']}  bounded {c['bounded']}/{n['bounded']}  load {c['load_1min']}/{n['load_1min']}")


if __name__ == "__main__":
    res = run(quick="--quick" in sys.argv[1:])
    print(f"compile: {res['compile']}")
    print(f"profile: {res['profile']}")
    for group in ("batch", "robustness_chunk", "drawn_onset_chunk"):
        for key, fig in res[group].items():
            print(_line(f"{group} {key}", fig))
    print(f"scalar simulate: {res['scalar_simulate']}")
