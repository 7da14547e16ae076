"""Replay a bag onto a ROS graph, or rerun a control law offline on its data.

`replay_bag.py BAG [--rate X]` publishes every recorded topic (raw CDR, as recorded)
plus /clock at the recorded timing divided by X. `--rerun CHANNEL=LAW` needs no rclpy:
it feeds the recorded states and references to hfv_control's law, step by step as the
simulator does, and compares the law's commands with the recorded ones (a regression
check: exit 0 on pass, 1 on fail).
"""
from __future__ import annotations

import argparse
import functools
import math
import signal
import sys
import time
from pathlib import Path

from hfv_tools.bag_io import BagError, open_bag
from hfv_runtime.contract import (CHANNELS, COMMAND_FIELD, REFERENCE_FIELDS, SENSED_FIELDS, STATE_X_FIELDS, TOPIC_CLOCK,
                                TOPIC_COMMAND, TOPIC_REFERENCE, TOPIC_STATE, TOPICS)

from . import foxglove_live

STATE_FIELDS = ("step", *STATE_X_FIELDS, "angle_of_attack", "dynamic_pressure", "uncertainty_factor",
                "throttle_applied", "elevator_applied")
REF_FIELDS = ("step", *REFERENCE_FIELDS)
COMMAND = {ch: (TOPIC_COMMAND[ch], COMMAND_FIELD[ch]) for ch in CHANNELS}
DEFAULT_TOLERANCE = 1e-9


# ---------------------------------------------------------------------------------------
# replay onto a graph
def schedule(bag, rate: float):
    """(seconds after the start, topic, CDR bytes) in time order; /clock synthesized from the
    message stamps when the bag has none."""
    synth_clock = bag.counts.get(TOPIC_CLOCK, 0) == 0
    t0 = None
    last_clock = None
    for topic, t_ns, data in bag.raw():
        if t0 is None:
            t0 = t_ns
        due = (t_ns - t0) / 1e9 / rate
        if synth_clock and t_ns != last_clock:
            last_clock = t_ns
            yield due, TOPIC_CLOCK, clock_cdr(t_ns)
        yield due, topic, bytes(data)


def clock_cdr(t_ns: int) -> bytes:
    """CDR bytes of a rosgraph_msgs/Clock at t_ns."""
    from hfv_tools.bag_io import serialize

    return serialize(TOPIC_CLOCK, t_ns, {})


def publish(path, rate: float = 1.0, wait_subscribers: int = 0, wait_timeout: float = 10.0, ros_args=None,
            foxglove: int | None = None, foxglove_wait: bool = False) -> dict:
    """Publish the bag; returns {topic: messages published}. Stops early on SIGINT/SIGTERM.

    ``foxglove``: a port to serve the replay on (hfv_bringup.foxglove_live), the bridge
    subscribed before the first message (``foxglove_wait``: and a client too)."""
    import rclpy
    from rclpy.duration import Duration
    from rclpy.signals import SignalHandlerOptions

    from hfv_runtime.node_runtime import qos_profile
    from hfv_tools.recorder_node import message_class

    stop = []
    previous = {s: signal.signal(s, lambda signum, frame: stop.append(signum)) for s in (signal.SIGINT, signal.SIGTERM)}
    counts = {topic: 0 for topic in TOPICS}
    bridge = None
    with open_bag(path) as bag:
        rclpy.init(args=ros_args, signal_handler_options=SignalHandlerOptions.NO)
        try:
            node = rclpy.create_node("replay")
            topics = [t for t in TOPICS if bag.counts.get(t, 0) or t == TOPIC_CLOCK]
            # offered as the graph offered them when it flew (the contract)
            pubs = {t: node.create_publisher(message_class(TOPICS[t]), t, qos_profile(t)) for t in topics}
            if foxglove is not None:
                bridge = foxglove_live.Bridge(foxglove, {t: 1 for t in topics}, foxglove_wait, "replay")
                if not bridge.start(lambda: bool(stop), wait_timeout):
                    stop.append(signal.SIGINT)
            deadline = time.monotonic() + wait_timeout
            while wait_subscribers and not stop and any(p.get_subscription_count() < wait_subscribers
                                                        for p in pubs.values()):
                if time.monotonic() > deadline:
                    raise BagError(path, f"no {wait_subscribers} subscriber(s) on every topic after {wait_timeout:g} s")
                time.sleep(0.02)
            start = time.monotonic()
            for due, topic, data in schedule(bag, rate):
                if stop:
                    break
                delay = start + due - time.monotonic()
                while delay > 0 and not stop:
                    time.sleep(min(delay, 0.05))
                    delay = start + due - time.monotonic()
                pubs[topic].publish(data)
                counts[topic] += 1
            for topic, pub in pubs.items():
                if topic != TOPIC_CLOCK and not stop:
                    pub.wait_for_all_acked(Duration(seconds=5))
            node.destroy_node()
        finally:
            if bridge is not None:
                bridge.stop()
            rclpy.try_shutdown()
            for signum, handler in previous.items():
                signal.signal(signum, handler)
    return counts


# ---------------------------------------------------------------------------------------
# offline rerun of a law
def _scenario_of(meta: dict, override=None):
    """The recording's scenario when it can be loaded (gains, limits, trim), else None."""
    from hfv_control.scenario import load_scenario

    source = override or meta.get("scenario")
    if isinstance(source, str) and source and Path(source).is_file():
        return load_scenario(source)
    return None


def rerun(path, channel: str, law_name: str, tolerance: float = DEFAULT_TOLERANCE, scenario=None) -> dict:
    """Feed the bag's states and references to `law_name`; compare with the recorded commands.

    Where the recording used another law on this channel, the law is not stepped; where
    the recorded law switches to `law_name` mid-run, it is initialized bumplessly from the
    last recorded command, as the simulator does. If the bag never used `law_name` on this
    channel the whole run is compared (a what-if, not a regression check: no verdict).
    """
    from hfv_control.channel import ChannelRunner
    from hfv_control.laws import PlantState, ReferenceSample, make_law
    from hfv_sim.simulator import default_params
    from hfv_plant.sensors import measurement

    if channel not in COMMAND:
        raise ValueError(f"unknown channel {channel!r}; channels are {', '.join(COMMAND)}")
    topic, field = COMMAND[channel]
    with open_bag(path) as bag:
        meta = bag.metadata
        rate = meta.get("rate")
        sc = _scenario_of(meta, scenario)
        first = {}
        if sc is not None:
            from hfv_sim.simulator import initial_inputs, law_factory

            rate = sc.rate
            make = law_factory(sc, channel, 1.0 / rate)
            inputs_before = functools.partial(initial_inputs, sc)
        else:
            make = None
            inputs_before = lambda: _trim_inputs(first["state"])  # noqa: E731
        try:   # the sensors' readings (a bag recorded before State carried them has none)
            read_state = bag.field_reader(TOPIC_STATE, STATE_FIELDS + SENSED_FIELDS).read
            sensed = len(SENSED_FIELDS)
        except ValueError:
            read_state, sensed = bag.field_reader(TOPIC_STATE, STATE_FIELDS).read, 0
        g = default_params().g
        read_ref = bag.field_reader(TOPIC_REFERENCE, REF_FIELDS).read
        read_cmd = bag.field_reader(topic, ("step", field, "law")).read
        recorded_laws = {read_cmd(data)[2] for _, _, data in bag.raw([topic])}  # a first, cheap pass
        if not recorded_laws:
            raise BagError(path, f"no {topic} messages to compare with")
        what_if = law_name not in recorded_laws
        if rate is None:
            rate = _rate_from_stamps(bag)
        dt = 1.0 / float(rate)
        runner = ChannelRunner(channel, make or (lambda name: make_law(channel, name, dt)), law_name,
                               last_step=2**62, inputs_before=inputs_before)
        states, refs, cmds = {}, {}, {}
        prev_law, prev_value = None, None
        compared, max_diff, worst = 0, 0.0, None
        for topic_in, _, data in bag.raw([TOPIC_STATE, TOPIC_REFERENCE, topic]):
            if topic_in == TOPIC_STATE:
                row = read_state(data)
                states[row[0]] = row
                first.setdefault("state", row)
            elif topic_in == TOPIC_REFERENCE:
                row = read_ref(data)
                refs[row[0]] = row
            else:
                row = read_cmd(data)
                cmds[row[0]] = row
            k = row[0]
            if k not in states or k not in refs or k not in cmds:
                continue
            s, r, c = states.pop(k), refs.pop(k), cmds.pop(k)
            t = k * dt
            if what_if or c[2] == law_name:
                if prev_law is not None and prev_law != law_name and not what_if:
                    runner.take_over(prev_law, prev_value)
                m = measurement(s[-sensed:], g) if sensed else None
                value = runner.step(PlantState(k, t, *s[1:len(STATE_FIELDS)], m),
                                    ReferenceSample(k, t, *r[1:])).command.value
                diff = abs(value - c[1])
                if diff > max_diff or diff != diff:
                    max_diff, worst = diff, (k, t, value, c[1])
                compared += 1
            prev_law, prev_value = (law_name if what_if else c[2]), c[1]
    passed = None if what_if else (compared > 0 and max_diff <= tolerance)
    return {"bag": str(path), "channel": channel, "law": law_name, "recorded_laws": sorted(recorded_laws),
            "compared": compared, "max_abs_diff": max_diff, "worst": worst, "tolerance": tolerance,
            "passed": passed, "scenario": getattr(sc, "source", None)}


def _rate_from_stamps(bag) -> float:
    stamps = []
    for _, t_ns, _ in bag.raw([TOPIC_STATE]):
        stamps.append(t_ns)
        if len(stamps) == 2:
            return 1e9 / (stamps[1] - stamps[0])
    raise BagError(bag.path, "cannot tell the plant rate (no 'rate' metadata, fewer than two states)")


def _trim_inputs(s) -> tuple:
    """(Phi, delta_e) held before step 0 when the scenario is unknown: the trim at x_0."""
    from hfv_plant.params import load_params
    from hfv_plant.trim import trim

    tr = trim(s[1], s[2], load_params(), gamma=s[3])
    return tr.Phi, tr.delta_e


def format_rerun(result: dict) -> str:
    unit = {"velocity": "", "altitude": " rad"}[result["channel"]]
    name = COMMAND[result["channel"]][1]
    line = (f"rerun {result['channel']}={result['law']} on {result['bag']} (recorded: "
            f"{', '.join(result['recorded_laws'])}): {result['compared']} steps, "
            f"max |{name} - recorded| = {result['max_abs_diff']:.3e}{unit}")
    if result["worst"] is not None and result["max_abs_diff"] > 0:
        k, t, value, rec = result["worst"]
        line += f" at t = {t:.3f} s (step {k}: {value:.12g} vs {rec:.12g})"
    if result["passed"] is None:
        return line + f"; no verdict: the bag never used {result['law']} on this channel"
    return line + f"; {'PASS' if result['passed'] else 'FAIL'} (tolerance {result['tolerance']:g})"


def build_parser() -> argparse.ArgumentParser:
    """The command line (also read by scripts/docs.py for the reference pages)."""
    parser = argparse.ArgumentParser(prog="replay_bag.py", description=(
        "Publish a recorded hfv run back onto a ROS graph at the recorded timing (scaled by --rate), "
        "or with --rerun CHANNEL=LAW rerun a control law offline on the recorded states and references "
        "and compare its commands with the recorded ones."))
    parser.add_argument("bag", help="bag directory")
    parser.add_argument("--rate", type=float, default=1.0, help="speed factor (2 = twice as fast)")
    parser.add_argument("--wait-subscribers", type=int, default=0, metavar="N",
                        help="wait until every topic has N subscribers before publishing")
    parser.add_argument("--wait-timeout", type=float, default=10.0, metavar="S", help="for --wait-subscribers")
    parser.add_argument("--foxglove", nargs="?", type=int, const=foxglove_live.DEFAULT_PORT, metavar="PORT",
                        help="serve the replay to Foxglove on 127.0.0.1:PORT (default "
                             f"{foxglove_live.DEFAULT_PORT}), as run_graph --foxglove does (docs/foxglove/README.md)")
    parser.add_argument("--foxglove-wait", action="store_true",
                        help="with --foxglove: start replaying once a Foxglove client has subscribed to /hfv/state")
    parser.add_argument("--rerun", metavar="CHANNEL=LAW", help="offline regression check of a law (no ROS)")
    parser.add_argument("--tolerance", type=float, default=DEFAULT_TOLERANCE,
                        help="--rerun: largest accepted |command difference| (command units)")
    parser.add_argument("--scenario", help="--rerun: scenario file (default: the one named in the bag)")
    return parser


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    ros_args = None
    if "--ros-args" in argv:
        i = argv.index("--ros-args")
        ros_args, argv = ["replay", *argv[i:]], argv[:i]
    parser = build_parser()
    args = parser.parse_args(argv)
    if not (args.rate > 0 and math.isfinite(args.rate)):
        parser.error("--rate must be a positive number")
    try:
        if args.rerun:
            channel, sep, law = args.rerun.partition("=")
            if not sep or not law:
                parser.error("--rerun wants CHANNEL=LAW, e.g. velocity=hb")
            try:
                result = rerun(args.bag, channel, law, args.tolerance, args.scenario)
            except (ValueError, ImportError) as err:  # unknown channel or law, bad scenario, no hfv_control
                print(f"error: --rerun: {' '.join(str(err).split())}", file=sys.stderr)
                return 2
            print(format_rerun(result))
            return 1 if result["passed"] is False else 0
        if args.foxglove_wait and args.foxglove is None:
            parser.error("--foxglove-wait needs --foxglove")
        counts = publish(args.bag, args.rate, args.wait_subscribers, args.wait_timeout, ros_args,
                         args.foxglove, args.foxglove_wait)
    except BagError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except ValueError as err:  # --foxglove: the port is taken
        print(f"error: {err}", file=sys.stderr)
        return 2
    except RuntimeError as err:  # --foxglove: the bridge failed
        print(f"error: {' '.join(str(err).split())}", file=sys.stderr)
        return 1
    print("replayed " + ", ".join(f"{t} {n}" for t, n in counts.items() if n))
    return 0
