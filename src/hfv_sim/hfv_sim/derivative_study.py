"""The altitude laws' rates, model-predicted or measured: the evidence (issue 13).

``python scripts/derivative_study.py`` prints three tables (docs/sensors.md quotes them):

1. the paper scenario flown with eq. 60 on and off by HB and TBC under both readings
   (gain ``derivatives``: model, measured): altitude RMS per phase, the uncertain phase's
   max |h error|, velocity RMS, the elevator's total variation;
2. the linearised sampled loop on the flexible plant (``stability.closed_loop_modes``, the
   estimator's states included) with eq. 60's coefficients frozen at factors 0.6, 1 and 1.4;
3. noise: the sensors' errors (``TYPICAL_ERRORS``) propagated to the measured y_dot, the
   observer's error on a known signal with that noise, and the closed loop flown with
   0.1x and 1x those errors.
"""
from __future__ import annotations

import argparse
import dataclasses
import math
import sys

import numpy as np

from hfv_plant.params import UNCERTAIN_COEFFICIENTS
from hfv_plant.sensors import TYPICAL_ERRORS, SensorConfig, Sensors, true_readings

from hfv_control.differentiator import Differentiator
from hfv_control.laws import make_law
from hfv_control.scenario import load_scenario
from .simulator import default_params, initial_inputs, initial_state, simulate
from .stability import closed_loop_modes

#: (label, velocity law, altitude law, altitude gains)
READINGS = (
    ("HB, model-predicted rates", "hb", "hb", {"derivatives": "model"}),
    ("HB, measured rates (K_h 3)", "hb", "hb", {}),
    ("HB, measured rates, K_h 2", "hb", "hb", {"K_h": 2.0}),
    ("TBC, model-predicted rates", "tbc", "tbc", {"derivatives": "model"}),
    ("TBC, measured rates", "tbc", "tbc", {}),
)


def _frozen(factor: float):
    """The plant's data with every coefficient of eq. 60 scaled by ``factor``."""
    p = default_params()
    return dataclasses.replace(p, coefficients={n: v * factor if n in UNCERTAIN_COEFFICIENTS else v
                                                for n, v in p.coefficients.items()})


def flight_row(vlaw, alaw, gains, uncertainty=True, duration=None, noise: float = 0.0) -> dict:
    """One flight's figures; ``noise``: the sensors' errors as a multiple of TYPICAL_ERRORS."""
    sc = load_scenario()
    if noise:
        sc = dataclasses.replace(sc, sensors=SensorConfig(TYPICAL_ERRORS).scaled(noise))
    res = simulate(sc, vlaw, alaw, uncertainty=uncertainty, duration=duration, gains={"altitude": {alaw: gains}})
    s = res.summary()
    t = res.t[:-1]
    de = res.command["altitude"]
    unc = t >= load_scenario().uncertainty.start
    return {"diverged": res.diverged, "h_nom": s["nominal"]["h"][0],
            "h_unc": s["uncertain"]["h"][0] if s["uncertain"] else math.nan,
            "h_unc_max": s["uncertain"]["h"][1] if s["uncertain"] else math.nan,
            "V_unc": s["uncertain"]["V"][0] if s["uncertain"] else math.nan,
            "tv_de_unc": float(np.abs(np.diff(de[unc])).sum())}


def modes_at(vlaw, alaw, gains, factor: float) -> complex:
    """The least stable mode of the sampled loop with eq. 60 frozen at ``factor``."""
    m = closed_loop_modes(vlaw, alaw, altitude_gains=gains, plant_params=_frozen(factor))
    return complex(m[np.argmax(m.real)])


def measured_ydot_noise(n: int = 4000, seed: int = 0) -> float:
    """Standard deviation of y_dot_m = gamma_dot_m - k Q_dot_m at the initial trim under TYPICAL_ERRORS."""
    sc = load_scenario()
    p = default_params()
    x, u = initial_state(sc), initial_inputs(sc)
    true = true_readings(x, u, p.coefficient_vector(), p)
    k = make_law("altitude", "hb", 0.01).geo.model.synthetic_gain(x[0])
    sens = Sensors(SensorConfig(TYPICAL_ERRORS, seed))
    y = np.array([(m.gamma_dot - k * m.Q_dot) for m in (sens.measure(true, p.g) for _ in range(n))])
    return float(y.std())


def observer_error_on_a_known_signal(sigma: float, omega_d: float = 10.0, order: int = 3, w: float = 0.5,
                                     amplitude: float = 1e-3, seed: int = 0) -> tuple:
    """RMS error of the observer's value and first derivative on y = A sin(w t) + white noise
    of ``sigma`` per sample (100 Hz, 60 s, after a 5 s transient), against the closed form."""
    dt = 0.01
    t = np.arange(0.0, 60.0, dt)
    rng = np.random.default_rng(seed)
    y = amplitude * np.sin(w * t) + sigma * rng.standard_normal(t.size)
    est = Differentiator(order, omega_d, dt).run(y, (amplitude * w,))
    late = t > 5.0
    e0 = est[late, 0] - amplitude * np.sin(w * t[late])
    e1 = est[late, 1] - amplitude * w * np.cos(w * t[late])
    return float(np.sqrt(np.mean(e0 ** 2))), float(np.sqrt(np.mean(e1 ** 2)))


def build_parser() -> argparse.ArgumentParser:
    """The command line (also read by scripts/docs.py for the reference pages)."""
    ap = argparse.ArgumentParser(prog="python scripts/derivative_study.py", description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="skip the frozen-factor modes and the noisy flights")
    return ap


def main(argv=None) -> int:
    ap = build_parser()
    args = ap.parse_args(argv)
    print("1. paper scenario, 100 s (altitude RMS per phase, ft; uncertain phase max |h err| ft, V RMS ft/s, "
          "elevator total variation rad)")
    print(f"{'reading':<34}{'eq. 60':>7}{'h nom':>8}{'h 50-100':>10}{'max':>8}{'V 50-100':>10}{'TV de':>9}")
    for label, vlaw, alaw, gains in READINGS:
        for unc in (True, False):
            r = flight_row(vlaw, alaw, gains, unc)
            tail = f"  diverged: {r['diverged'][:60]}" if r["diverged"] else ""
            print(f"{label:<34}{'on' if unc else 'off':>7}{r['h_nom']:>8.3f}{r['h_unc']:>10.3f}{r['h_unc_max']:>8.2f}"
                  f"{r['V_unc']:>10.3f}{r['tv_de_unc']:>9.3f}{tail}", flush=True)
    if not args.quick:
        print("\n2. least stable mode of the sampled loop, flexible plant, eq. 60 frozen at a factor: Re s (|Im s|), 1/s")
        print(f"{'reading':<34}" + "".join(f"{'factor ' + str(f):>20}" for f in (0.6, 1.0, 1.4)))
        for label, vlaw, alaw, gains in READINGS:
            cells = [modes_at(vlaw, alaw, gains, f) for f in (0.6, 1.0, 1.4)]
            print(f"{label:<34}" + "".join(f"{c.real:>12.3f} ({abs(c.imag):5.1f})" for c in cells), flush=True)
    print("\n3. noise (hfv_plant.sensors.TYPICAL_ERRORS, per 100 Hz sample)")
    sigma = measured_ydot_noise()
    print(f"   measured y_dot = gamma_dot - k Q_dot at trim: sigma = {sigma:.3g} rad/s")
    for od in (5.0, 10.0, 30.0):
        d = Differentiator(3, od, 0.01)
        e0, e1 = observer_error_on_a_known_signal(sigma, od)
        e0c, e1c = observer_error_on_a_known_signal(0.0, od)
        print(f"   observer omega_d = {od:g} (3 states): noise gain value {d.noise_gain()[0]:.3g}, "
              f"derivative {d.noise_gain()[1]:.3g} /s; on 1e-3 sin(0.5 t) + noise: RMS error y_dot {e0:.3g} rad/s "
              f"(noise-free {e0c:.2g}), y_ddot {e1:.3g} rad/s^2 (noise-free {e1c:.2g})")
    if not args.quick:
        for scale in (0.1, 1.0):
            r = flight_row("hb", "hb", {"K_h": 2.0}, True, noise=scale)
            tail = f"  diverged: {r['diverged'][:60]}" if r["diverged"] else ""
            print(f"   HB measured, K_h 2, {scale:g} x TYPICAL_ERRORS, eq. 60: h RMS {r['h_nom']:.3f} / {r['h_unc']:.3f} ft, "
                  f"TV de (50-100 s) {r['tv_de_unc']:.2f} rad{tail}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
