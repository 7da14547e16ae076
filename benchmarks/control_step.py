"""Benchmark of the control hot path and of the paper's claim 2.

``run(quick=False) -> dict`` times, in microseconds (median and p10/p90 over repeats):
* one control step of every law of each channel (``law.step(x_k, r_k)``), replayed over the
  states, sensor readings and references of a 10 s closed-loop run of the paper's scenario;
  the altitude laws under both readings of their rates (``derivatives``: measured, the
  default, and model);
* claim 2 of the paper: one HB step per channel against the *conventional* adaptive FWNN
  controller that tunes all weights W (N), centres c and dilations b (N x n) online with
  Taylor-linearised gradient laws (``hfv_control.fwnn.ConventionalFWNN``), in the same law
  (HB's inversion, robust term and integral, the model's rates; only the approximator
  differs), and the ratio;
* the FWNN basis alone: psi'psi fast path vs the numpy basis vector;
* a controller node's own work per message (no ROS spinning): a State message's CDR bytes to
  the checked PlantState (``controller_node.plant_state``, ``channel.check_input``), a
  Reference likewise, over the same run's messages; and, for comparison, rclpy's
  deserialization of the same bytes into message objects (what a non-raw subscription pays);
* the 100 s offline closed loop (no bag) per law: wall time of the loop.
"""
from __future__ import annotations

import dataclasses
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from benchmarks._support import stats, use_sources  # noqa: E402

use_sources("hfv_plant", "hfv_control", "hfv_sim", "hfv_tools")

from hfv_control.fwnn import ConventionalFWNN  # noqa: E402
from hfv_control.laws import PlantState, ReferenceSample, available_laws, law_class, make_law  # noqa: E402
from hfv_control.laws.hb import HBAltitude, HBVelocity  # noqa: E402
from hfv_control.scenario import load_scenario  # noqa: E402
from hfv_sim.simulator import default_params, initial_inputs, simulate  # noqa: E402
from hfv_plant.sensors import measurement  # noqa: E402


class ConventionalVelocity(HBVelocity):
    """HB velocity law with v_V3 = W' psi(V; c, b), W, c, b all adapted (claim 2's comparison)."""

    name = "hb_conventional"

    def _configure(self):
        super()._configure()
        self.conv = ConventionalFWNN(self.net)

    def _step(self, s, r):
        Vt = s.V - r.V
        a, b = self.model.velocity_affine(s.V, s.h, s.gamma, s.alpha, self._cross_value(s.delta_e_applied))
        v3 = self.conv.step((s.V,), Vt, self.dt)       # output, then the update of W, c, b
        g = self.gains
        v = r.V_dot - g["K_V1"] * Vt - g["K_V2"] * self.integral - v3 - self._k_rob * Vt
        self.integral += Vt * self.dt
        self._cross_advance(s.delta_e_applied)
        return (v - a) / b, {"tracking_error": Vt, "integral_error": self.integral, "pseudo_control": v,
                             "adaptive_estimate": float(self.conv.W @ self.conv.W)}


class ConventionalAltitude(HBAltitude):
    """HB altitude law with v_h3 = W' psi(gamma, theta, Q; c, b), W, c, b all adapted."""

    name = "hb_conventional"

    def _configure(self):
        super()._configure()
        self.conv = ConventionalFWNN(self.net)

    def _step(self, s, r):
        e, xi1, xi2, y3, b, gd, _ = self._terms(s, r)
        c1, c2, c3 = self._c1, self._c2, self._c3
        E = xi2 + c1 * xi1 + c2 * e + c3 * self.integral
        v3 = self.conv.step((s.gamma, s.theta, s.Q), E, self.dt)
        v = gd.d3 - self.gains["K_h"] * E - (c1 * xi2 + c2 * xi1 + c3 * e) - v3 - self._k_rob * E
        self.integral += e * self.dt
        self._cross_advance(s.Phi_applied)
        return s.delta_e_applied + (v - y3) / b, {
            "tracking_error": s.h - r.h, "flight_path_error": e, "flight_path_command": gd.value,
            "flight_path_command_clipped": gd.clipped, "error_function": E, "pseudo_control": v,
            "adaptive_estimate": float(self.conv.W @ self.conv.W)}

    GAINS = dict(HBAltitude.GAINS, derivatives=dataclasses.replace(HBAltitude.GAINS["derivatives"], default="model"))

    def _terms(self, s, r):
        d, k, y, y1, y2, y3, b, gd = self.geo.evaluate(s, r, self._cross_value(s.Phi_applied))
        return y - gd.value, y1 - gd.d1, y2 - gd.d2, y3, b, gd, None


def _samples(duration: float):
    """(PlantState, ReferenceSample) pairs of a closed-loop run (HB, uncertainty on), of Python
    floats as the plant and a State message give them (numpy scalars would time numpy)."""
    sc = load_scenario()
    res = simulate(sc, "hb", "hb", duration=duration)
    before = initial_inputs(sc)
    g = default_params().g
    out = []
    for k in range(len(res.t) - 1):
        Pa = res.Phi_applied[k] if k else before[0]
        da = res.de_applied[k] if k else before[1]
        out.append((PlantState(k, float(res.t[k]), *res.x[k].tolist(), float(res.alpha[k]), float(res.qbar[k]),
                               float(res.factor[k]), float(Pa), float(da), measurement(res.sensed[k].tolist(), g)),
                    ReferenceSample(k, float(res.t[k]), *res.ref[k].tolist())))
    return sc, out


def _time_law(make, pairs, repeats: int) -> dict:
    """Per-step cost: each repeat replays all pairs through a fresh law and averages."""
    samples = []
    clock = time.perf_counter
    for _ in range(repeats):
        law = make()
        step = law.step
        t0 = clock()
        for s, r in pairs:
            step(s, r)
        samples.append((clock() - t0) / len(pairs) * 1e6)
    return stats(samples)


def _message_path(pairs, dt: float, repeats: int) -> dict:
    """Per message, a controller node's conversion and check (the graph's environment: needs
    the built hfv_msgs), over the run's states and references as messages."""
    from hfv_control.channel import check_input
    from hfv_control.controller_node import plant_state, reference_sample
    from hfv_msgs.msg import Reference, State
    from rclpy.serialization import deserialize_message, serialize_message
    from hfv_runtime.contract import REFERENCE_FIELDS, SENSED_FIELDS, STATE_X_FIELDS
    states, refs = [], []
    for s, r in pairs:
        m = State(step=s.step, **dict(zip(STATE_X_FIELDS, s[2:11])), **dict(zip(SENSED_FIELDS, s.measurement)),
                  angle_of_attack=s.alpha, dynamic_pressure=s.qbar, uncertainty_factor=s.factor,
                  throttle_applied=s.Phi_applied, elevator_applied=s.delta_e_applied)
        states.append(serialize_message(m))
        refs.append(serialize_message(Reference(step=r.step, **dict(zip(REFERENCE_FIELDS, r[2:])))))
    g = default_params().g
    out = {}
    for key, msgs, convert in (("state", states, lambda m: check_input(plant_state(m, dt, g)[1])),
                               ("reference", refs, lambda m: check_input(reference_sample(m, dt)[1])),
                               ("state_rclpy_message", states, lambda m: deserialize_message(m, State)),
                               ("reference_rclpy_message", refs, lambda m: deserialize_message(m, Reference))):
        samples = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            for m in msgs:
                convert(m)
            samples.append((time.perf_counter() - t0) / len(msgs) * 1e6)
        out[key] = stats(samples)
    return out


def _takes_model_rates(channel: str, name: str, dt: float) -> bool:
    """Whether the law flies on the model's rates too (hb_robust refuses them: its k is for measured rates)."""
    try:
        make_law(channel, name, dt, derivatives="model")
    except ValueError:
        return False
    return True


def run(quick: bool = False) -> dict:
    """Timings in microseconds (the closed loops in seconds); ``quick``: fewer repeats, no 100 s runs."""
    sc, pairs = _samples(2.0 if quick else 10.0)
    dt = 1.0 / sc.rate
    repeats = 5 if quick else 15
    out = {"steps": {}, "claim2": {}, "fwnn": {}, "message": _message_path(pairs, dt, repeats), "closed_loop_s": {}}
    for ch in ("velocity", "altitude"):
        for name in available_laws(ch):
            if law_class(ch, name).needs_truth({}):   # an oracle steps on the plant's truth, which a replay has not
                continue
            out["steps"][f"{ch}/{name}"] = _time_law(lambda: make_law(ch, name, dt, limits=sc.limits), pairs, repeats)
            if "derivatives" in make_law(ch, name, dt).gains and _takes_model_rates(ch, name, dt):
                out["steps"][f"{ch}/{name} (model)"] = _time_law(
                    lambda: make_law(ch, name, dt, limits=sc.limits, derivatives="model"), pairs, repeats)
    for ch, cls in (("velocity", ConventionalVelocity), ("altitude", ConventionalAltitude)):
        conv = _time_law(lambda: cls(dt, limits=sc.limits), pairs, repeats)
        hb = out["steps"][f"{ch}/hb" + (" (model)" if ch == "altitude" else "")]
        out["claim2"][ch] = {"hb": hb, "conventional": conv, "ratio": conv["median_us"] / hb["median_us"]}
    law_v, law_h = make_law("velocity", "hb", dt), make_law("altitude", "hb", dt)
    for key, net, arg in (("V", law_v.net, (7950.0,)), ("h", law_h.net, (0.01, 0.03, 0.002))):
        for label, fn in (("psi_sq", net.psi_sq), ("psi_numpy", lambda a, n=net: (lambda p: float(p @ p))(n.psi(a)))):
            n = 2000 if quick else 20000
            samples = []
            for _ in range(repeats):
                t0 = time.perf_counter()
                for _ in range(n):
                    fn(arg)
                samples.append((time.perf_counter() - t0) / n * 1e6)
            out["fwnn"][f"{key}/{label}"] = stats(samples)
    if not quick:
        for law in ("hb", "tbc"):
            walls = [simulate(sc, law, law).wall_time for _ in range(3)]
            out["closed_loop_s"][law] = {"median_s": statistics.median(walls), "min_s": min(walls),
                                         "simulated_s": sc.duration}
    return out


def _print(res: dict) -> None:
    print("one control step (us): median [p10, p90]")
    for key, s in res["steps"].items():
        print(f"  {key:<22} {s['median_us']:8.1f} [{s['p10_us']:.1f}, {s['p90_us']:.1f}]")
    print("claim 2: HB (one scalar learned) vs conventional FWNN (W, c, b learned), per step (us)")
    for ch, c in res["claim2"].items():
        print(f"  {ch:<9} HB {c['hb']['median_us']:7.1f}   conventional {c['conventional']['median_us']:7.1f}"
              f"   ratio {c['ratio']:.2f}")
    print("FWNN basis (us): psi'psi fast path vs numpy psi")
    for key, s in res["fwnn"].items():
        print(f"  {key:<14} {s['median_us']:7.2f}")
    print("controller node per message (us): CDR bytes to the checked sample; rclpy's message object")
    for key, s in res["message"].items():
        print(f"  {key:<24} {s['median_us']:7.2f}")
    for law, c in res["closed_loop_s"].items():
        print(f"100 s closed loop, {law}: {c['median_s']:.2f} s wall (min {c['min_s']:.2f} s), no bag")


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
    import _bootstrap

    _bootstrap.ensure()   # the message timings need the built hfv_msgs
    _print(run(quick="--quick" in sys.argv[1:]))
