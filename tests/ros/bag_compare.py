"""Compare two hfv bags message by message (graph vs offline simulator)."""
from __future__ import annotations

import math

from hfv_tools.bag_io import open_bag

DATA_TOPICS = ("/hfv/state", "/hfv/reference", "/hfv/velocity/command", "/hfv/altitude/command")
#: wall-clock or origin fields: not part of the computed data
IGNORED = {"compute_time", "publisher_gid"}
SWITCH_FIELDS = ("step", "kind", "channel", "from_law", "to_law", "command_before", "command_after")
#: the plant's loop events (hfv_plant.loop): compared with their text
LOOP_KINDS = ("fault", "departure")
LOOP_FIELDS = ("step", "kind", "channel", "detail")


def _fields(msg) -> dict:
    out = {}
    for name in msg.__dataclass_fields__:
        if name in IGNORED or name == "__msgtype__":
            continue
        v = getattr(msg, name)
        out[name] = (v.stamp.sec, v.stamp.nanosec) if name == "header" else v
    return out


def by_step(path) -> dict:
    """topic -> {step: fields} for the data topics, and 'switch' -> [switch event fields]."""
    out = {t: {} for t in DATA_TOPICS}
    out["switch"] = []
    out["loop"] = []
    with open_bag(path) as bag:
        for topic, _, msg in bag.messages(DATA_TOPICS + ("/hfv/events",)):
            if topic == "/hfv/events":
                if msg.kind == "switch":
                    out["switch"].append({f: getattr(msg, f) for f in SWITCH_FIELDS})
                elif msg.kind in LOOP_KINDS:
                    out["loop"].append({f: getattr(msg, f) for f in LOOP_FIELDS})
            else:
                out[topic][msg.step] = _fields(msg)
    return out


def _same(a, b) -> bool:
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def differences(a: dict, b: dict, limit: int = 10) -> list:
    """Human-readable differences between two by_step() results (bit-for-bit comparison)."""
    diffs = []
    last = min(max(a["/hfv/state"], default=-1), max(b["/hfv/state"], default=-1))
    for topic in DATA_TOPICS:
        if topic == "/hfv/reference":
            # the reference node publishes ahead of the plant: after a departure a graph's bag
            # holds references past the last state; compare those the states had
            a[topic] = {k: v for k, v in a[topic].items() if k <= last}
            b[topic] = {k: v for k, v in b[topic].items() if k <= last}
        if set(a[topic]) != set(b[topic]):
            diffs.append(f"{topic}: steps differ ({len(a[topic])} vs {len(b[topic])} messages)")
            continue
        for step in sorted(a[topic]):
            fa, fb = a[topic][step], b[topic][step]
            for name in fa:
                if not _same(fa[name], fb[name]):
                    diffs.append(f"{topic} step {step} {name}: {fa[name]!r} != {fb[name]!r}")
                    if len(diffs) >= limit:
                        return diffs
    sa = sorted(a["switch"], key=lambda e: (e["step"], e["channel"]))
    sb = sorted(b["switch"], key=lambda e: (e["step"], e["channel"]))
    if len(sa) != len(sb) or not all(all(_same(x[f], y[f]) for f in SWITCH_FIELDS) for x, y in zip(sa, sb)):
        diffs.append(f"switch events differ: {sa} vs {sb}")
    la = sorted(a["loop"], key=lambda e: (e["step"], e["kind"], e["channel"]))
    lb = sorted(b["loop"], key=lambda e: (e["step"], e["kind"], e["channel"]))
    if la != lb:
        diffs.append(f"fault/departure events differ: {la} vs {lb}")
    return diffs
