"""swap_controller: switch a running graph's control law through the standard parameter service.

Finds the graph's ROS domain in its run file (ros2_ws/graphs/<pid>.json, written by
run_graph) or takes --domain, calls ``/<channel>_controller/set_parameters``
(rcl_interfaces/srv/SetParameters) for ``law``, waits for the acknowledgement (a rejection
carries the node's reason, e.g. an unknown law), then for the controller's Event of kind
'switch', and reports the simulation time at which the switch took effect. Any other ROS 2
tool that sets the node's ``law`` parameter has the same effect.
"""
from __future__ import annotations

import argparse
import os
import sys
import time

CHANNELS = ("velocity", "altitude")


class SwapError(RuntimeError):
    pass


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="swap_controller.py",
        description="Switch the control law of a running hfv graph (run_graph.py) at its next step, "
                    "bumplessly, and report the simulation time at which the switch took effect.")
    p.add_argument("channel", choices=CHANNELS + ("both",), help="which controller")
    p.add_argument("law", help="the law to switch to (e.g. hb, tbc)")
    p.add_argument("--domain", type=int, help="ROS domain of the graph (default: from the run file of the "
                                              "one graph running)")
    p.add_argument("--timeout", type=float, default=15.0, metavar="S",
                   help="seconds to wait for discovery, the acknowledgement and the switch (default 15)")
    return p


def find_domain(requested: int | None) -> int:
    from hfv_bringup.domains import GRAPHS_DIR, active_graphs

    if requested is not None:
        return requested
    graphs = active_graphs()
    if not graphs:
        raise SwapError(f"no graph is running (no live run file in {GRAPHS_DIR}); start one with "
                        "scripts/run_graph.py, or pass --domain for a graph started otherwise")
    if len(graphs) > 1:
        listing = ", ".join(f"domain {g['domain']} (pid {g['pid']}, bag {g.get('bag', '?')})" for g in graphs)
        raise SwapError(f"{len(graphs)} graphs are running: {listing}; choose one with --domain")
    return int(graphs[0]["domain"])


def swap(channels, law: str, domain: int, timeout: float, say=print) -> dict:
    """Set ``law`` on each channel's controller; returns {channel: switch Event as a dict}."""
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    os.environ.pop("ROS_LOCALHOST_ONLY", None)
    import rclpy
    from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
    from rcl_interfaces.srv import GetParameters, SetParameters
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions

    from hfv_msgs.msg import Event
    from hfv_runtime import node_runtime as rt

    rclpy.init(domain_id=domain, signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node("swap_controller")
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    deadline = time.monotonic() + timeout
    switches = {}
    try:
        targets = {ch: f"/{ch}_controller" for ch in channels}

        def on_event(e):
            for ch, name in targets.items():
                if e.kind == "switch" and e.source == name.lstrip("/") and e.to_law == law:
                    switches.setdefault(ch, {"t": e.header.stamp.sec + e.header.stamp.nanosec * 1e-9,
                                             "step": e.step, "from_law": e.from_law, "to_law": e.to_law,
                                             "command_before": e.command_before,
                                             "command_after": e.command_after})
        events = node.create_subscription(Event, rt.TOPIC_EVENTS, on_event, rt.LIVE_QOS)
        clients = {ch: (node.create_client(SetParameters, f"{name}/set_parameters"),
                        node.create_client(GetParameters, f"{name}/get_parameters")) for ch, name in targets.items()}
        for ch, (set_client, get_client) in clients.items():
            if not set_client.wait_for_service(timeout_sec=max(0.1, deadline - time.monotonic())):
                raise SwapError(f"no {ch} controller answers on domain {domain} "
                                f"({targets[ch]}/set_parameters not found within {timeout:g} s)")
        while events.get_publisher_count() < len(targets):
            if time.monotonic() > deadline:
                raise SwapError("the controllers' /hfv/events publishers were not matched in time")
            executor.spin_once(timeout_sec=0.02)
        pending = {}
        for ch, (set_client, get_client) in clients.items():
            future = get_client.call_async(GetParameters.Request(names=["law"]))
            executor.spin_until_future_complete(future, timeout_sec=max(0.1, deadline - time.monotonic()))
            current = future.result().values[0].string_value if future.done() and future.result() else None
            if current == law:
                say(f"{ch}: already flying '{law}' (nothing to switch)")
                continue
            value = ParameterValue(type=ParameterType.PARAMETER_STRING, string_value=law)
            future = set_client.call_async(SetParameters.Request(parameters=[Parameter(name="law", value=value)]))
            executor.spin_until_future_complete(future, timeout_sec=max(0.1, deadline - time.monotonic()))
            if not future.done() or future.result() is None:
                raise SwapError(f"{ch}: no answer from {targets[ch]}/set_parameters within {timeout:g} s")
            result = future.result().results[0]
            if not result.successful:
                raise SwapError(f"{ch}: rejected by {targets[ch]}: {result.reason}")
            say(f"{ch}: '{current}' -> '{law}' acknowledged; waiting for the next step")
            pending[ch] = current
        while any(ch not in switches for ch in pending):
            if time.monotonic() > deadline:
                missing = ", ".join(ch for ch in pending if ch not in switches)
                raise SwapError(f"acknowledged, but no switch Event from {missing} within {timeout:g} s "
                                "(is the graph still flying?)")
            executor.spin_once(timeout_sec=0.05)
        return {ch: switches[ch] for ch in pending}
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    channels = CHANNELS if args.channel == "both" else (args.channel,)
    try:
        domain = find_domain(args.domain)
        done = swap(channels, args.law, domain, args.timeout)
    except SwapError as exc:
        print(f"swap_controller: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    for ch, e in done.items():
        print(f"{ch}: switched {e['from_law']} -> {e['to_law']} at t = {e['t']:.4f} s (step {e['step']}); "
              f"command {e['command_before']:.6g} -> {e['command_after']:.6g}")
    return 0
