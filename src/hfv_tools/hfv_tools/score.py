"""Offline scoring of hfv bags, and the score report (``score_bag`` CLI).

One streaming pass per bag: the fields needed are read straight from the CDR bytes
(bag_io.FieldReader) and folded into the running sums of hfv_sim.scoring (phases,
errors, effort, boundedness: defined there), so memory stays flat in the bag's length.
"""
from __future__ import annotations

import argparse
import json
import math
import sys

from hfv_sim.scoring import (BLOCK, CHANNELS, MAX_PENDING, PHASES, REF_FIELDS, STAMP, STATE_FIELDS, new_signals,
                                 run_label, summarize, uncertainty_start)

from .bag_io import BagError, open_bag


def score_bag(path) -> dict:
    """Score one bag (see the module docstring); raises BagError for a bad bag."""
    with open_bag(path) as bag:
        meta = bag.metadata
        t_u = uncertainty_start(meta)
        use_refs = bag.counts.get("/hfv/reference", 0) > 0
        states, errors, by_channel = new_signals(t_u)
        commands, laws, read = {}, {}, {}
        for channel, (_, command, topic, _) in CHANNELS.items():
            commands[topic] = by_channel[channel]
            read[topic] = bag.field_reader(topic, (*STAMP, command, "saturated", "tracking_error")).read
            laws[topic] = bag.field_reader(topic, ("law",)).read
        read_state = bag.field_reader("/hfv/state", STATE_FIELDS).read
        read_ref = bag.field_reader("/hfv/reference", REF_FIELDS).read
        channel_of = {topic: channel for channel, (_, _, topic, _) in CHANNELS.items()}
        pending_states, pending_refs = {}, {}
        events = {"switch": 0}
        law = {}
        add_state, add_v, add_h = states.append, errors["velocity"].append, errors["altitude"].append
        for topic, _, data in bag.raw(["/hfv/state", "/hfv/reference", *commands, "/hfv/events"]):
            if topic == "/hfv/state":
                row = read_state(data)
                add_state(row)
                if use_refs:
                    ref = pending_refs.pop(row[2], None)
                    if ref is not None:
                        add_v((row[0], row[1], row[3] - ref[0]))
                        add_h((row[0], row[1], row[4] - ref[1]))
                    elif len(pending_states) < MAX_PENDING:
                        pending_states[row[2]] = row
                if len(states.rows) >= BLOCK:
                    for signals in (states, *errors.values()):
                        signals.flush()
            elif topic == "/hfv/reference":
                step, rv, rh = read_ref(data)
                row = pending_states.pop(step, None)
                if row is not None:
                    add_v((row[0], row[1], row[3] - rv))
                    add_h((row[0], row[1], row[4] - rh))
                elif len(pending_refs) < MAX_PENDING:
                    pending_refs[step] = (rv, rh)
            elif topic == "/hfv/events":
                kind = bag.store.deserialize_cdr(data, "hfv_msgs/msg/Event").kind
                events[kind] = events.get(kind, 0) + 1
            else:
                signals = commands[topic]
                row = read[topic](data)
                signals.append(row)
                if topic not in law:
                    law[topic] = laws[topic](data)[0]
                if not use_refs:
                    errors[channel_of[topic]].append((row[0], row[1], row[4]))
                if len(signals.rows) >= BLOCK:
                    signals.flush()
                    errors[channel_of[topic]].flush()
        for signals in (states, *errors.values(), *commands.values()):
            signals.flush()

    commands = {channel: commands[topic] for channel, (_, _, topic, _) in CHANNELS.items()}
    laws = {channel: law.get(topic, "") for channel, (_, _, topic, _) in CHANNELS.items()}
    result = {"bag": str(path), "metadata": meta}
    result.update(summarize(t_u, states, errors, commands, laws, events, use_refs))
    result["label"] = run_label(meta, fallback=laws, path=path)
    return result


# ---------------------------------------------------------------------------------------
# report
def _rows(result: dict):
    """(description, unit, {phase: value}, lower_is_better) lines of the report."""
    for channel, (unit, command, _, cunit) in CHANNELS.items():
        yield f"{channel} rms error", unit, result[channel]["rms_error"], True
        yield f"{channel} max |error|", unit, result[channel]["max_abs_error"], True
    for channel, (_, command, _, cunit) in CHANNELS.items():
        c = result[command]
        yield f"{command} rms", cunit, c["rms"], True
        yield f"{command} mean", cunit, c["mean"], False
        yield f"{command} total variation", cunit, c["total_variation_by_phase"], True
        yield f"{command} time saturated", "s", c["time_saturated"], True
    yield "peak |eta1|", "-", result["flexible"]["eta1"], True
    yield "peak |eta2|", "-", result["flexible"]["eta2"], True


def _fmt(x) -> str:
    if x is None:
        return "-"
    if x == 0:
        return "0"
    return f"{x:.4g}" if 1e-3 <= abs(x) < 1e5 else f"{x:.3e}"


def format_single(result: dict) -> str:
    lines = [f"bag: {result['bag']}  [{result['label']}]",
             f"phases: nominal t <= {result['uncertainty_start']:g} s, uncertain after; "
             f"{result['states']} states; errors from {result['velocity']['error_source']}"]
    head = f"{'metric':<30}{'unit':<7}" + "".join(f"{p:>12}" for p in PHASES)
    lines += [head, "-" * len(head)]
    for name, unit, values, _ in _rows(result):
        lines.append(f"{name:<30}{unit:<7}" + "".join(f"{_fmt(values[p]):>12}" for p in PHASES))
    b = result["bounded"]
    lines.append(f"bounded: {'yes' if b['ok'] else 'NO'}" + (f" ({b['reason']})" if b["reason"] else "")
                 + " [flexible data are placeholders]")
    return "\n".join(lines)


def _labels(results: list) -> list:
    labels = [r["label"] for r in results]
    return [f"{lab} #{i + 1}" if labels.count(lab) > 1 else lab for i, lab in enumerate(labels)]


def wins(results: list) -> list:
    """(metric, unit, phase, values, index of the best bag or None) for the comparison."""
    out = []
    for rows in zip(*[list(_rows(r)) for r in results]):
        name, unit, _, lower = rows[0]
        for phase in PHASES:
            values = [row[2][phase] for row in rows]
            best = None
            if lower and all(v is not None and math.isfinite(v) for v in values):
                low = min(values)
                best = None if values.count(low) == len(values) else values.index(low)
            out.append((name, unit, phase, values, best))
    return out


def format_multi(results: list) -> str:
    labels = _labels(results)
    width = max(12, *(len(lab) + 2 for lab in labels))
    lines = [f"[{lab}] {r['bag']}" for lab, r in zip(labels, results)]
    head = f"{'metric':<30}{'unit':<6}{'phase':<11}" + "".join(f"{lab:>{width}}" for lab in labels) + "  best"
    lines += [head, "-" * len(head)]
    for name, unit, phase, values, best in wins(results):
        lines.append(f"{name:<30}{unit:<6}{phase:<11}" + "".join(f"{_fmt(v):>{width}}" for v in values)
                     + f"  {labels[best] if best is not None else '-'}")
    lines.append(f"{'bounded':<47}" + "".join(f"{('yes' if r['bounded']['ok'] else 'NO'):>{width}}" for r in results))
    counts = [sum(1 for *_, best in wins(results) if best == i) for i in range(len(results))]
    lines.append(f"{'lines won':<47}" + "".join(f"{c:>{width}}" for c in counts))
    return "\n".join(lines)


def _json_safe(value):
    """Non-finite floats (a diverged run) become null: strict JSON has no NaN."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    return value if isinstance(value, (str, int, bool, type(None))) else str(value)


def build_parser() -> argparse.ArgumentParser:
    """The command line (also read by scripts/docs.py for the reference pages)."""
    parser = argparse.ArgumentParser(prog="score_bag.py", description=(
        "Score hfv bags per channel and phase (nominal t <= uncertainty onset, uncertain after, whole): "
        "rms and max tracking errors, command effort and total variation, saturation, flexible peaks, "
        "boundedness. Several bags: side by side, with the best bag of each line."))
    parser.add_argument("bags", nargs="+", help="bag directories")
    parser.add_argument("--json", action="store_true", help="print JSON (one object, or a list for several bags)")
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        results = [score_bag(path) for path in args.bags]
    except BagError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(_json_safe(results[0] if len(results) == 1 else results), indent=1, allow_nan=False))
    else:
        print(format_single(results[0]) if len(results) == 1 else format_multi(results))
    return 0
