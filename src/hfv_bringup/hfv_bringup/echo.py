"""echo: print the messages of a running graph's topic as YAML (where the ros2 CLI is missing).

Finds the graph's ROS domain as swap_controller does (its run file, or --domain),
subscribes BEST_EFFORT (compatible with every writer of the contract, and it never holds a
writer up), and prints each message as a YAML document followed by ``---``, as
``ros2 topic echo`` does. It ends after the first message with ``--once``, when the graph
has finished (its publishers are gone), or on Ctrl-C. No message within ``--timeout``
seconds: exit 1; no graph, or a topic outside the contract: exit 2.
"""
from __future__ import annotations

import argparse
import os
import signal
import sys
import time

from hfv_tools.bag_io import TOPICS

from .swap import SwapError, find_domain


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="echo.py", description=(
        "Print a topic of a running hfv graph (run_graph.py) as YAML, one document per message."))
    p.add_argument("topic", choices=sorted(TOPICS), metavar="TOPIC", help=f"one of {', '.join(TOPICS)}")
    p.add_argument("--once", action="store_true", help="print one message and exit")
    p.add_argument("--domain", type=int, help="ROS domain of the graph (default: from the run file of the one "
                                              "graph running)")
    p.add_argument("--timeout", type=float, default=15.0, metavar="S",
                   help="seconds to wait for discovery and the first message (default 15)")
    return p


def message_dict(msg) -> dict:
    """Field -> value of an rclpy message, nested messages as dicts, in the .msg order."""
    out = {}
    for name in msg.get_fields_and_field_types():
        value = getattr(msg, name)
        out[name] = message_dict(value) if hasattr(value, "get_fields_and_field_types") else value
    return out


def to_yaml(msg) -> str:
    import yaml

    return yaml.safe_dump(message_dict(msg), sort_keys=False, default_flow_style=False)


def echo(topic: str, domain: int, once: bool, timeout: float, out=sys.stdout) -> int:
    """Print messages until done; the number printed."""
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    os.environ.pop("ROS_LOCALHOST_ONLY", None)
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
    from rclpy.signals import SignalHandlerOptions

    from hfv_tools.recorder_node import message_class

    stop = []
    previous = {s: signal.signal(s, lambda signum, frame: stop.append(signum)) for s in (signal.SIGINT, signal.SIGTERM)}
    rclpy.init(domain_id=domain, signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node("hfv_echo")
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    printed = []

    def on_message(msg):
        if not (once and printed):
            out.write(to_yaml(msg) + "---\n")
            out.flush()
            printed.append(1)

    qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=100, reliability=ReliabilityPolicy.BEST_EFFORT,
                     durability=DurabilityPolicy.VOLATILE)
    sub = node.create_subscription(message_class(TOPICS[topic]), topic, on_message, qos)
    deadline = time.monotonic() + timeout
    try:
        while not stop and not (once and printed):
            executor.spin_once(timeout_sec=0.05)
            if printed and not sub.get_publisher_count():  # the graph has finished
                break
            if not printed and time.monotonic() > deadline:
                raise SwapError(f"no message on {topic} within {timeout:g} s (domain {domain}; is the graph flying?)")
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        for signum, handler in previous.items():
            signal.signal(signum, handler)
    return len(printed)


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        domain = find_domain(args.domain)
    except SwapError as exc:
        print(f"echo: {exc}", file=sys.stderr)
        return 2
    try:
        echo(args.topic, domain, args.once, args.timeout)
    except SwapError as exc:
        print(f"echo: {exc}", file=sys.stderr)
        return 1
    return 0
