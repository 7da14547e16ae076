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
- ``compile_s``: the compiled engine's first flight of a structure with an empty kernel cache
  (tracing, numba's compilation and the flight), against the same flight from the cache;
- the scalar simulator's single run.

``ratio`` is numpy's CPU time over the compiled engine's, from the same invocation.
"""
from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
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
    """A campaign chunk on both engines, the compiled one's kernels compiled first (a 0.1 s
    flight of the same chunk: ``compile`` measures compilation on its own)."""
    from hfv_campaign.engine import run_rows

    short, few = make(runs, 0.1)
    run_rows(short, few, ENGINES["compiled"])
    spec, chunk = make(runs, duration)
    T = duration or PAPER_S
    return _side_by_side(lambda engine: run_rows(spec, chunk, ENGINES[engine]), len(chunk), T,
                         round(T * 100))


def _compile_time(sc, duration: float) -> dict:
    """The first flight of a structure with an empty cache, then the same flight from the cache."""
    spec = [RunSpec(sc, "tbc", "hb", duration=duration)]
    saved = kernel.CACHE

    def unload():   # the next flight loads its kernel from kernel.CACHE (numba: its machine code)
        for name in [m for m in sys.modules if m.startswith("hfv_kernel_")]:
            del sys.modules[name]
    with tempfile.TemporaryDirectory(prefix="hfv-kernels-") as tmp:
        kernel.CACHE = Path(tmp)
        unload()
        first = _clock(lambda: run_batch(spec))[1]
        unload()
        cached = _clock(lambda: run_batch(spec))[1]
    kernel.CACHE = saved
    return {"first_flight_wall_s": round(first, 2), "cached_flight_wall_s": round(cached, 2),
            "compile_s": round(first - cached, 2), "load_1min": round(os.getloadavg()[0], 2)}


def run(quick: bool = False) -> dict:
    sc = load_scenario()
    duration = 10.0 if quick else PAPER_S
    steps = round(duration * sc.rate)
    out = {"compile": _compile_time(sc, duration)}
    for engine in ENGINES:                       # imports, trim cache, the kernels of the cases
        run_batch([RunSpec(sc, "hb", "hb", duration=0.1)], engine=engine)
    out["batch"] = {f"B{B}": _side_by_side(lambda e: run_batch([RunSpec(sc, "hb", "hb", duration=duration)] * B,
                                                               engine=e), B, duration, steps)
                    for B in (1, 8)}
    sizes = (8, 20) if quick else (8, 500, 1000, 2000)
    out["robustness_chunk"] = {f"N{n}": _campaign_case(_robustness, n, 10.0 if quick else None) for n in sizes}
    out["drawn_onset_chunk"] = {f"N{n}": _campaign_case(_drawn_onset, n, 10.0 if quick else None)
                                for n in ((20,) if quick else (500,))}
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
    for group in ("batch", "robustness_chunk", "drawn_onset_chunk"):
        for key, fig in res[group].items():
            print(_line(f"{group} {key}", fig))
    print(f"scalar simulate: {res['scalar_simulate']}")
