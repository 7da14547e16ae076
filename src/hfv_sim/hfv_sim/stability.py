"""Why the HB altitude law diverges at the paper's gains, and what flies: the evidence.

``closed_loop_modes`` linearises one period of the *sampled* closed loop exactly as the
simulator runs it (plant step with RK4 sub-steps, both laws, their internal states, the
inputs held over the step) at a trim point, by central differences, and returns the
continuous-equivalent eigenvalues s = ln(z)/dt. Max Re(s) < 0 is stability of the loop as
flown; a real z < -1 (Im s = pi/dt) is a one-step algebraic loop through the held inputs.

``python -m hfv_sim.stability`` prints the tables of docs/controllers.md.
"""
from __future__ import annotations

import argparse
import copy
import dataclasses
import math
import sys

import numpy as np

from hfv_plant.plant import Plant
from hfv_plant.trim import trim
from hfv_plant.uncertainty import Uncertainty

from hfv_control.laws import PlantState, ReferenceSample, make_law
from hfv_control.scenario import load_scenario
from .simulator import default_params, simulate


def closed_loop_modes(velocity_law: str = "hb", altitude_law: str = "hb", velocity_gains: dict | None = None,
                      altitude_gains: dict | None = None, V: float = 7846.4, h: float = 85000.0,
                      rigid: bool = False, rate: float = 100.0, substeps: int = 2,
                      plant_params=None) -> np.ndarray:
    """Continuous-equivalent eigenvalues of the linearised sampled closed loop at trim (V, h).

    ``rigid``: the plant without flexible coupling (psi = 0, N = 0); ``plant_params``: other
    plant data instead (e.g. eq. 60's coefficients frozen at one factor); the laws always use
    the nominal model. State: plant x (9), held inputs (2), the laws' STATE attributes.
    """
    p = plant_params if plant_params is not None else (default_params().rigid() if rigid else default_params())
    tr = trim(V, h, p)
    dt = 1.0 / rate
    ref = ReferenceSample(0, 0.0, V, 0.0, 0.0, h, 0.0, 0.0, 0.0, 0.0)
    laws = [make_law("velocity", velocity_law, dt, params=default_params(), **(velocity_gains or {})),
            make_law("altitude", altitude_law, dt, params=default_params(), **(altitude_gains or {}))]
    plant = Plant(p, uncertainty=Uncertainty.off(), rate=rate, substeps=substeps)
    s0 = PlantState.from_step_result(plant.reset(tr.x, held=(tr.Phi, tr.delta_e)))
    laws[0].initialize(s0, ref, tr.Phi)
    laws[1].initialize(s0, ref, tr.delta_e)
    names = [[a for a in law.STATE if math.isfinite(getattr(law, a))] for law in laws]
    z0 = np.array(list(tr.x) + [tr.Phi, tr.delta_e] + [getattr(law, a) for law, ns in zip(laws, names) for a in ns])

    def step(z):
        ls = [copy.deepcopy(law) for law in laws]
        i = 11
        for law, ns in zip(ls, names):
            for a in ns:
                setattr(law, a, z[i])
                i += 1
        r = plant.reset(z[:9], held=(z[9], z[10]))    # the sensors read x under the held inputs
        s = PlantState.from_step_result(r)
        u = [law.step(s, ref).value for law in ls]
        r = plant.step(*u)
        return np.array(list(r.x) + [r.Phi_applied, r.de_applied] +
                        [getattr(law, a) for law, ns in zip(ls, names) for a in ns])

    n = len(z0)
    J = np.empty((n, n))
    for i in range(n):
        d = 1e-4 if i in (0, 1) else 1e-7 * max(1.0, abs(z0[i]))
        e = np.zeros(n)
        e[i] = d
        J[:, i] = (step(z0 + e) - step(z0 - e)) / (2 * d)
    with np.errstate(divide="ignore", invalid="ignore"):   # the held inputs give z = 0 exactly
        return np.log(np.linalg.eigvals(J).astype(complex)) * rate


def max_real(modes: np.ndarray) -> float:
    return float(np.max(modes.real))


#: the readings compared at the paper's gains (K_h = 50, mu_h = 7), all with the rates the
#: model predicts (the analysis that chose the synthetic output; the measured reading's
#: margins: docs/sensors.md)
_MODEL = {"derivatives": "model"}
READINGS = {
    "gamma, C_L^de in model, held inputs": dict(_MODEL, synthetic_output=False, elevator_lift=True, tau_cross=0.0),
    "gamma, C_L^de neglected, held inputs": dict(_MODEL, synthetic_output=False, elevator_lift=False, tau_cross=0.0),
    "synthetic y, held inputs": dict(_MODEL, synthetic_output=True, elevator_lift=True, tau_cross=0.0),
    "synthetic y, cross inputs low-passed": dict(_MODEL, synthetic_output=True, elevator_lift=True, tau_cross=0.5),
}


def largest_stable_gain(gain: str = "K_h", low: float = 0.1, high: float = 1000.0, plant_params=None,
                        altitude_gains: dict | None = None, rate: float = 100.0, rel_tol: float = 0.01) -> float:
    """The largest value of the HB altitude law's ``gain`` (its other gains: the defaults or
    ``altitude_gains``) at which the sampled closed loop at the paper's trim is stable (max Re s
    < 0), by bisection on a log scale between ``low`` and ``high`` to ``rel_tol``, assuming one
    crossing from stable to unstable (as in docs/controllers.md's sweep). 0 if ``low`` is
    already unstable, inf if ``high`` is still stable."""
    def stable(v):
        return max_real(closed_loop_modes("hb", "hb", altitude_gains={**(altitude_gains or {}), gain: v},
                                          rate=rate, plant_params=plant_params)) < 0.0
    if not stable(low):
        return 0.0
    if stable(high):
        return math.inf
    while high / low > 1.0 + rel_tol:
        mid = math.sqrt(low * high)
        low, high = (mid, high) if stable(mid) else (low, mid)
    return low


def ratio_window(altitude_law: str = "hb", altitude_gains: dict | None = None, rel_tol: float = 0.01) -> tuple:
    """(lo, hi): the C_L^de factors of the plant (every other coefficient nominal, frozen) between
    which the sampled closed loop at the paper's trim is stable, bisected on a log scale from the
    nominal ratio (stable) out to 1/10 and 10, to ``rel_tol``; HB velocity law. Scaling C_L^de
    by f scales the plant's C_L^de/c_e ratio by f: the window of ratios the altitude law's
    synthetic output flies (hb_robust: k_scale scales it)."""
    base = default_params()

    def stable(f):
        p = dataclasses.replace(base, coefficients=dict(base.coefficients,
                                                        CL_delta_e=base.coefficients["CL_delta_e"] * f))
        return max_real(closed_loop_modes("hb", altitude_law, altitude_gains=altitude_gains, plant_params=p)) < 0.0

    if not stable(1.0):
        raise ValueError(f"altitude law '{altitude_law}': the loop is unstable at the nominal ratio already")
    edges = []
    for far in (0.1, 10.0):
        if stable(far):
            edges.append(far)
            continue
        inside = 1.0
        while max(far / inside, inside / far) > 1.0 + rel_tol:
            mid = math.sqrt(inside * far)
            inside, far = (mid, far) if stable(mid) else (inside, mid)
        edges.append(inside)
    return tuple(edges)


def readings_table(K=50.0, mu=7.0) -> list:
    rows = []
    for label, opts in READINGS.items():
        vg = {"tau_cross": opts["tau_cross"]}
        row = [label]
        for rigid in (True, False):
            m = closed_loop_modes("hb", "hb", vg, dict(opts, K_h=K, mu_h=mu), rigid=rigid)
            worst = m[np.argmax(m.real)]
            row.append((max_real(m), abs(worst.imag)))
        rows.append(row)
    return rows


def gain_sweep(K_values, mu_values, opts: dict, rigid=False) -> np.ndarray:
    out = np.empty((len(K_values), len(mu_values)))
    vg = {"tau_cross": opts.get("tau_cross", 0.5)}
    for i, K in enumerate(K_values):
        for j, mu in enumerate(mu_values):
            out[i, j] = max_real(closed_loop_modes("hb", "hb", vg, dict(opts, K_h=K, mu_h=mu), rigid=rigid))
    return out


def nonlinear_check(duration: float = 20.0, uncertainty: bool = False) -> list:
    """The readings at the paper's gains flown through the scenario's first seconds (nonlinear,
    rigid and flexible plant): (label, [(diverged at t or None, max |h error|) per plant])."""
    sc = load_scenario()
    rows = []
    for label, opts in READINGS.items():
        gains = {"velocity": {"hb": {"tau_cross": opts["tau_cross"]}},
                 "altitude": {"hb": dict(opts, K_h=50.0, mu_h=7.0)}}
        row = []
        for params in (default_params().rigid(), default_params()):
            res = simulate(sc, "hb", "hb", uncertainty=uncertainty, duration=duration, gains=gains,
                           plant_params=params)
            row.append((float(res.t[-1]) if res.diverged else None, float(np.nanmax(np.abs(res.h_error)))))
        rows.append((label, row))
    return rows


def _print_sweep(title, K_values, mu_values, table):
    print(f"\n{title}\nmax Re(s) [1/s] of the closed loop at trim; < 0 flies (rows K_h, columns mu_h)")
    print("K_h \\ mu_h " + "".join(f"{m:>9g}" for m in mu_values))
    for K, row in zip(K_values, table):
        print(f"{K:>10g} " + "".join(f"{v:>9.3f}" for v in row))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m hfv_sim.stability", description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller sweeps")
    ap.add_argument("--ratio", action="store_true", help="only the ratio margin screen of hb and hb_robust")
    args = ap.parse_args(argv)
    if args.ratio:
        for law in ("hb", "hb_robust"):
            lo, hi = ratio_window(law)
            edge = "below 0.1 (the search's end)" if lo == 0.1 else f"{lo:.3f}"
            print(f"{law} (default gains): stable for a C_L^de/c_e ratio from {edge} to {hi:.3f} x nominal"
                  + ("" if lo == 0.1 else f" (log centre {math.sqrt(lo * hi):.3f})"))
        return 0
    print("HB altitude law at the paper's gains K_h = 50, mu_h = 7 (HB velocity law, paper gains)")
    print(f"{'reading':<40} {'rigid plant: max Re s (|Im|)':>30} {'flexible plant':>24}")
    for label, (r1, i1), (r2, i2) in readings_table():
        print(f"{label:<40} {r1:>20.2f} ({i1:6.1f}) {r2:>16.2f} ({i2:6.1f})")
    dur = 10.0 if args.quick else 20.0
    print(f"\nthe same, flown (nonlinear) through the first {dur:g} s of the paper's scenario, no eq. 60")
    print(f"{'reading':<40} {'rigid plant':>26} {'flexible plant':>26}")
    for label, row in nonlinear_check(dur):
        cells = [f"diverged at {t:.2f} s" if t is not None else f"flies, max|h err| {e:.2f} ft" for t, e in row]
        print(f"{label:<40} {cells[0]:>26} {cells[1]:>26}")
    K_values = (1, 2, 3, 5, 10, 50) if not args.quick else (2, 3, 50)
    mu_values = (1, 1.5, 2, 3, 7) if not args.quick else (1.5, 7)
    for title, opts, rigid in (
            ("synthetic output, cross inputs low-passed, flexible plant", READINGS["synthetic y, cross inputs low-passed"], False),
            ("synthetic output, cross inputs low-passed, rigid plant", READINGS["synthetic y, cross inputs low-passed"], True),
            ("gamma output, C_L^de neglected, cross inputs low-passed, flexible plant",
             dict(READINGS["gamma, C_L^de neglected, held inputs"], tau_cross=0.5, derivatives="model"), False)):
        _print_sweep(title, K_values, mu_values, gain_sweep(K_values, mu_values, opts, rigid))
    return 0


if __name__ == "__main__":
    sys.exit(main())
