"""Benchmark of the batched engine (hfv_control.batch): runs per second of the paper scenario.

``run(quick=False) -> dict``: for B = 1, 10, 100, 1000 identical-law batches (HB on both
channels, eq. 60 on, the 100 s paper scenario; ``quick``: 10 s runs) the 100 s runs per
second of CPU time of this one process (single core: the figure that holds whatever else
the machine runs) and of wall time, and the cost per step; then a realistic campaign mix
(1000 runs: half HB, half TBC, gains drawn +-20 % around the defaults, eq. 60 amplitude
and frequency drawn per run) and the scalar simulator's single run for comparison; then the
campaign engine's chunk (``robustness_chunk``: the first N runs of the robustness study, HB
and TBC, per-coefficient uncertainty, flown by hfv_campaign.engine.run_rows as a worker's task
does, for N = 500, 1000, 2000), the figure the default chunk is chosen by. The load of the
machine (1-minute load average) is reported with each figure: the machine is shared, and
wall-time figures are only meaningful next to it.
"""
from __future__ import annotations

import os
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from benchmarks._support import use_sources  # noqa: E402

use_sources("hfv_plant", "hfv_control", "hfv_tools", "hfv_campaign")

from hfv_control.batch import RunSpec, run_batch  # noqa: E402
from hfv_control.scenario import load_scenario  # noqa: E402
from hfv_control.simulator import simulate  # noqa: E402
from hfv_plant.uncertainty import Uncertainty  # noqa: E402

PAPER_S = 100.0
#: gains drawn per run in the mix, +-20 % around the law's default
MIX_GAINS = {"hb": {"velocity": ("K_V1", "K_V2"), "altitude": ("K_h", "mu_h")},
             "tbc": {"velocity": ("k_P", "k_I"), "altitude": ("k1", "k2", "k3")}}


def _timed(specs: list, duration: float) -> dict:
    load = os.getloadavg()[0]
    c0, w0 = time.process_time(), time.perf_counter()
    rows = run_batch(specs)
    cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    runs = len(specs) * duration / PAPER_S     # in 100 s runs
    return {"runs": len(specs), "run_s": duration, "cpu_s": round(cpu, 3), "wall_s": round(wall, 3),
            "runs_per_s_cpu": round(runs / cpu, 2), "runs_per_s_wall": round(runs / wall, 2),
            "ms_per_step_cpu": round(cpu / (duration * specs[0].scenario.rate) * 1e3, 3),
            "bounded": sum(r["bounded"]["ok"] for r in rows), "load_1min": round(load, 2)}


def _mix(sc, n: int, duration: float) -> list:
    from hfv_control.laws import law_class

    rnd = random.Random(12)
    specs = []
    for i in range(n):
        law = "hb" if i % 2 == 0 else "tbc"
        gains = {ch: {law: {g: law_class(ch, law).GAINS[g].default * rnd.uniform(0.8, 1.2) for g in names}}
                 for ch, names in MIX_GAINS[law].items()}
        unc = Uncertainty(start=sc.uncertainty.start, amplitude=rnd.uniform(0.0, 0.4),
                          frequency=rnd.uniform(0.05, 0.2) * 3.141592653589793)
        specs.append(RunSpec(sc, law, law, gains=gains, uncertainty=unc, duration=duration))
    return specs


def _robustness_chunk(runs: int, duration: float | None) -> dict:
    """CPU time of one campaign task: the first ``runs`` runs of the robustness study."""
    from hfv_campaign.engine import run_rows
    from hfv_campaign.spec import expand, load_spec, parse_spec, rescaled

    spec = rescaled(load_spec("robustness"), max(runs // 2, 1))
    raw = {**spec.raw, "name": "bench", "figures": "none", **({"duration": duration} if duration else {})}
    spec = parse_spec(raw, "bench")
    chunk = list(expand(spec))[:runs]
    load = os.getloadavg()[0]
    c0, w0 = time.process_time(), time.perf_counter()
    rows = run_rows(spec, chunk)
    cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    n100 = runs * (duration or PAPER_S) / PAPER_S
    return {"runs": runs, "cpu_s": round(cpu, 2), "wall_s": round(wall, 2), "runs_per_s_cpu": round(n100 / cpu, 2),
            "bounded": sum(r["bounded"] for r in rows), "load_1min": round(load, 2)}


def run(quick: bool = False) -> dict:
    sc = load_scenario()
    duration = 10.0 if quick else PAPER_S
    run_batch([RunSpec(sc, duration=0.1)])            # imports, trim cache
    out = {"batch": {}}
    for B in (1, 10, 100, 1000):
        out["batch"][f"B{B}"] = _timed([RunSpec(sc, "hb", "hb", duration=duration)] * B, duration)
    out["campaign_mix_1000"] = _timed(_mix(sc, 1000, duration), duration)
    out["campaign_mix_1000"]["two_cores_runs_per_s"] = round(2 * out["campaign_mix_1000"]["runs_per_s_cpu"], 1)
    c0 = time.process_time()
    simulate(sc, "hb", "hb", duration=duration)
    cpu = time.process_time() - c0
    out["scalar_simulate_runs_per_s_cpu"] = round(duration / PAPER_S / cpu, 2)
    out["robustness_chunk"] = {f"N{n}": _robustness_chunk(n, 10.0 if quick else None)
                               for n in ((10, 20) if quick else (500, 1000, 2000))}
    return out


if __name__ == "__main__":
    res = run(quick="--quick" in sys.argv[1:])
    for key, fig in res["batch"].items():
        print(f"{key:<6} {fig['runs_per_s_cpu']:8.2f} runs/s (CPU, one core)  {fig['runs_per_s_wall']:8.2f} runs/s wall"
              f"  {fig['ms_per_step_cpu']:.3f} ms/step  load {fig['load_1min']}")
    m = res["campaign_mix_1000"]
    print(f"mix    {m['runs_per_s_cpu']:8.2f} runs/s (CPU, one core), {m['two_cores_runs_per_s']} on two cores; "
          f"{m['bounded']}/{m['runs']} bounded; load {m['load_1min']}")
    print(f"scalar simulate: {res['scalar_simulate_runs_per_s_cpu']} runs/s (CPU)")
    for key, fig in res["robustness_chunk"].items():
        print(f"robustness chunk {key:<6} {fig['runs_per_s_cpu']:8.2f} runs/s (CPU, one core); "
              f"{fig['bounded']}/{fig['runs']} bounded; load {fig['load_1min']}")
