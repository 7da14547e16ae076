"""The bag of an offline run: a SimResult written as the graph records it (every topic,
the run's metadata), so a simulator bag and a graph bag score, plot and replay alike.
Kept on the bag side so that the simulator (hfv_control) needs no bag library.
"""
from __future__ import annotations

from hfv_control.channel import Switch
from hfv_sim.simulator import SimResult
from hfv_runtime.contract import (COMMAND_FIELD, REFERENCE_FIELDS, SENSED_FIELDS, STATE_X_FIELDS, TOPIC_CLOCK,
                                  TOPIC_COMMAND, TOPIC_EVENTS, TOPIC_REFERENCE, TOPIC_STATE)

from .bag_io import BagWriter

def write_bag(res: SimResult, path, metadata: dict | None = None) -> None:
    """All topics of the run (state, reference, both commands, events, /clock) as an hfv bag."""
    sc = res.scenario
    meta = {"source": "simulator", "mode": "offline", "scenario": sc.source, "scenario_name": sc.name,
            "rate": sc.rate, "duration": float(res.t[-1]), "laws": dict(res.laws),
            "swaps": [f"{e['t']:g}:{e['channel']}={e['to_law']}" for e in res.events],
            "uncertainty": res.uncertainty, "uncertainty_start": sc.uncertainty.start,
            "diverged": res.diverged}
    meta.update(metadata or {})
    ev_at = {}
    for e in res.events:
        ev_at.setdefault(e["step"], []).append({
            "step": e["step"], "source": "simulator", "kind": "switch", "channel": e["channel"],
            "from_law": e["from_law"], "to_law": e["to_law"], "command_before": e["command_before"],
            "command_after": e["command_after"], "detail": Switch(**e).detail()})
    for e in res.plant_events:
        ev_at.setdefault(e.step, []).append({"step": e.step, "source": "simulator", "kind": e.kind,
                                             "channel": e.channel, "detail": e.detail})
    ns = [round(k * 1e9 * res.dt) for k in range(len(res.t))]
    ncmd = len(res.command["velocity"])
    with BagWriter(path, meta) as w:
        for k, t_ns in enumerate(ns):
            x = res.x[k]
            w.write(TOPIC_CLOCK, t_ns, {})
            w.write(TOPIC_STATE, t_ns, {
                "step": k, **dict(zip(STATE_X_FIELDS, x)), "angle_of_attack": res.alpha[k], "dynamic_pressure": res.qbar[k],
                "uncertainty_factor": res.factor[k], "throttle_applied": res.Phi_applied[k],
                "elevator_applied": res.de_applied[k], "throttle_clipped": bool(res.Phi_clipped[k]),
                "elevator_clipped": bool(res.de_clipped[k]), **dict(zip(SENSED_FIELDS, res.sensed[k]))})
            w.write(TOPIC_REFERENCE, t_ns, {"step": k, **dict(zip(REFERENCE_FIELDS, res.ref[k]))})
            for ch, topic in TOPIC_COMMAND.items():
                if k >= ncmd:  # the last state gets no command
                    break
                fields = {"step": k, COMMAND_FIELD[ch]: res.command[ch][k], "law": res.law_name[ch][k],
                          "saturated": bool(res.saturated[ch][k]), "compute_time": res.compute_time[ch][k]}
                for key, v in res.diagnostics[ch].items():
                    fields[key] = bool(v[k]) if key == "flight_path_command_clipped" else float(v[k])
                w.write(topic, t_ns, fields)
            for e in ev_at.get(k, ()):
                w.write(TOPIC_EVENTS, t_ns, e)
