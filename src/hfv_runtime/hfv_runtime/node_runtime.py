"""What every hfv node process shares: QoS of the topic contract, readiness, the spin loop.

Why a loop of ``EventsExecutor.spin_once(0.1)`` with our own signal handlers: the
EventsExecutor is the fastest rclpy executor here, but its ``spin()`` busy-loops and
ignores SIGINT/SIGTERM (docs/graph.md). rclpy's own handlers are not installed; SIGINT and
SIGTERM set a flag that the loop checks at least every 0.1 s, and the nodes are then
finished (reliable publishers wait until their data is acknowledged, so a recorder gets
the last messages) and destroyed: a clean exit 0, never a traceback.

Lines this module prints on stdout, for a supervisor such as run_graph (one per event):
``HFV_READY <node>`` once every endpoint of the node has matched its peers,
``HFV_DONE <node> <json>`` when a node has finished its run (the plant), and
``HFV_FINISHED <node>`` once its data is acknowledged (or its bag closed), before the
teardown that ``guard_teardown`` bounds.
"""
from __future__ import annotations

import ctypes
import gc
import json
import os
import signal
import sys
import threading
import traceback
from typing import Iterable

import rclpy
from rclpy.duration import Duration
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, LivelinessPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions

from .contract import (LIVE, LIVELINESS_LEASE, DONE, FINISHED, FOXGLOVE_PORT, FOXGLOVE_URL, PROGRESS, QOS, READY, START_WORD, TOPIC_CLOCK, TOPIC_COMMAND, TOPIC_EVENTS,  # noqa: F401
                       TOPIC_REFERENCE, TOPIC_STATE)

_POLICY = {"history": HistoryPolicy, "reliability": ReliabilityPolicy, "durability": DurabilityPolicy}


def _profile(q: dict) -> QoSProfile:
    return QoSProfile(depth=q["depth"], **{key: getattr(enum, q[key].upper()) for key, enum in _POLICY.items()})


def qos_profile(topic: str) -> QoSProfile:
    """The rclpy QoSProfile of a topic of the contract (hfv_runtime.contract.QOS)."""
    return _profile(QOS[topic])


DATA_QOS = qos_profile(TOPIC_STATE)
REFERENCE_QOS = qos_profile(TOPIC_REFERENCE)
CLOCK_QOS = qos_profile(TOPIC_CLOCK)
#: Readers that want live data only (the controllers, the plant, tools): VOLATILE, compatible
#: with the TRANSIENT_LOCAL the data topics are offered with, and a late joiner gets no
#: history (a restarted controller must not answer old states; only a continuing recorder asks).
LIVE_QOS = _profile(LIVE)


def command_qos(deadline: float, reader: bool) -> QoSProfile:
    """A command topic's QoS: the contract's (a reader: LIVE_QOS), plus in realtime
    (``deadline`` > 0, contract.command_deadline) the watchdog's deadline and AUTOMATIC
    liveliness with a lease of contract.LIVELINESS_LEASE. Writers and the plant's readers
    build theirs here from the same numbers, so that they are compatible by construction."""
    base = LIVE_QOS if reader else DATA_QOS
    if deadline <= 0:
        return base
    return QoSProfile(history=base.history, depth=base.depth, reliability=base.reliability,
                      durability=base.durability, deadline=Duration(seconds=deadline),
                      liveliness=LivelinessPolicy.AUTOMATIC,
                      liveliness_lease_duration=Duration(seconds=LIVELINESS_LEASE))


def publisher_gids(node, topic: str, node_name: str) -> set:
    """The GIDs (hex, the command messages' publisher_gid) of the publishers on ``topic``
    that the ROS graph (as ``node`` sees it) attributes to the node ``node_name``."""
    return {bytes(i.endpoint_gid).hex() for i in node.get_publishers_info_by_topic(topic)
            if i.node_name == node_name}


#: How long a finished node waits for its readers (a lagging recorder) to acknowledge: a
#: reliable writer that left earlier would take its unacknowledged data with it.
ACK_TIMEOUT = Duration(seconds=60.0)
#: Seconds the teardown (destroy_node, rclpy shutdown) may take before SIGALRM ends the process.
TEARDOWN_TIMEOUT = 5.0


def sim_time_overrides(parameter_overrides: Iterable[Parameter] | None) -> list:
    """The node's parameter overrides with use_sim_time forced on (all hfv nodes use /clock)."""
    out = [p for p in (parameter_overrides or []) if p.name != "use_sim_time"]
    out.append(Parameter("use_sim_time", Parameter.Type.BOOL, True))
    return out


def set_step_stamp(stamp, step: int, dt: float) -> None:
    """A builtin_interfaces/Time set to t_k = step*dt, rounded to the ns as the simulator's bags."""
    stamp.sec, stamp.nanosec = divmod(round(step * 1e9 * dt), 1_000_000_000)


def report(kind: str, node_name: str, payload: dict | None = None) -> None:
    """One supervisor line on stdout (see the module docstring)."""
    line = f"{kind} {node_name}" + ("" if payload is None else " " + json.dumps(payload, sort_keys=True))
    sys.stdout.write(line + "\n")
    sys.stdout.flush()


class Readiness:
    """Has every endpoint of a node matched as many peers as it expects? (no sleeps)

    ``expect(endpoint, n)``: a publisher must have >= n matched subscriptions, a
    subscription >= n matched publishers. ``check()`` is cheap; nodes poll it on a
    wall-clock timer until it first holds, then report ``HFV_READY`` once.
    """

    def __init__(self, node):
        self.node = node
        self._wants = []
        self.ready = False

    def expect(self, endpoint, n: int) -> None:
        if n > 0:
            self._wants.append((endpoint, n))

    def missing(self) -> list:
        out = []
        for ep, n in self._wants:
            have = ep.get_subscription_count() if hasattr(ep, "get_subscription_count") else ep.get_publisher_count()
            if have < n:
                out.append(f"{ep.topic_name}: {have}/{n}")
        return out

    def check(self) -> bool:
        if not self.ready and not self.missing():
            self.ready = True
            report(READY, self.node.get_name())
        return self.ready


class Stop:
    """The shutdown flag, set by SIGINT/SIGTERM or by a node that has finished.

    ``signals`` counts SIGINT/SIGTERM: a second one means "now" (the recorder stops draining).
    """

    def __init__(self):
        self.requested = False
        self.reason = ""
        self.signals = 0

    def set(self, reason: str = "") -> None:
        if not self.requested:
            self.requested, self.reason = True, reason


def wait_acked(publishers, timeout: Duration = ACK_TIMEOUT) -> bool:
    """Block until every reliable publisher's data is acknowledged by all its readers."""
    return all([pub.wait_for_all_acked(timeout) for pub in publishers])


def guard_teardown(node_names) -> None:
    """Report ``HFV_FINISHED`` for each node, then let SIGALRM end the process if the
    teardown has not ended within TEARDOWN_TIMEOUT.

    Why: Fast DDS 2.14 can deadlock deleting a participant while a peer's endpoint leaves
    at the same moment (seen in one run of the suite: the main thread spinning in
    DomainParticipant::set_listener, holding the GIL, a receive thread blocked in
    onReaderDiscovery); the process then ignored SIGTERM and spun on for good. SIGALRM's
    default action needs neither the GIL nor a handler. By then the node's data is
    acknowledged (its publishers destroyed), so nothing is lost; run_graph tells this
    apart from a failure by the HFV_FINISHED line and the signal.
    """
    for name in node_names:
        report(FINISHED, name)
    signal.signal(signal.SIGALRM, signal.SIG_DFL)
    signal.setitimer(signal.ITIMER_REAL, TEARDOWN_TIMEOUT)


def freeze_startup_objects() -> None:
    """Exempt every object alive now (modules, classes, the nodes) from the cyclic GC.

    Called once the nodes are built, before the run: the collector then only scans the
    objects of the run itself. Profiled in a lockstep plant (perf): 5 % of its CPU went to
    gc_collect_main and its visits, rescanning the hundred thousand objects of numpy, rclpy
    and the message modules. Nothing is leaked: the frozen objects live as long as the
    process anyway, and the GC keeps collecting what the run creates.
    """
    gc.collect()
    gc.freeze()


def exit_process(code: int) -> None:
    """End a node process after ``main`` has returned (rclpy shut down, bag closed).

    ``os._exit`` after flushing instead of the interpreter's exit: Fast DDS 2.14's
    DomainParticipantFactory destructor, run by the C exit handlers, sleeps 100 ms
    (strace and gdb of a node's exit), and the staged stop of run_graph waits for each
    group of nodes in turn. By then every participant is deleted (no /dev/shm file left
    behind: checked) and every reliable writer's data acknowledged, so nothing is lost.
    """
    sys.stdout.flush()
    sys.stderr.flush()
    try:
        ctypes.CDLL(None).fflush(None)  # C stdio buffers (Fast DDS and rcutils logging)
    except (OSError, AttributeError):
        pass
    os._exit(code)


def spin(nodes: list, stop: Stop, executor=None) -> None:
    """Spin the nodes on one EventsExecutor until ``stop`` is set."""
    from rclpy.experimental import EventsExecutor

    executor = executor or EventsExecutor()
    for node in nodes:
        executor.add_node(node)
    freeze_startup_objects()
    try:
        while not stop.requested and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    finally:
        for node in nodes:
            executor.remove_node(node)


def install_signal_handlers(stop: Stop) -> None:
    def handler(signum, frame):
        stop.signals += 1
        stop.set(signal.Signals(signum).name)
    signal.signal(signal.SIGINT, handler)
    signal.signal(signal.SIGTERM, handler)


def stdin_word(word: str) -> threading.Event:
    """An Event set when ``word`` is read on stdin (a supervisor's "start" line).

    The EventsExecutor supports no guard conditions, so the node polls the Event on the
    wall-clock timer it already runs for its readiness check.
    """
    seen = threading.Event()

    def listen():
        for line in sys.stdin:
            if line.strip() == word:
                seen.set()
                return
    threading.Thread(target=listen, name="hfv-stdin", daemon=True).start()
    return seen


def main(factories: list, args=None) -> int:
    """Process entry point of one or more nodes (``factories``: callables returning nodes).

    Each node may offer ``finish()``: called once after the loop ends (e.g. wait for acks).
    A node sets ``node.run_stop`` (the shared Stop) when its run is over and the process should
    exit, with ``node.failure`` (text) if the run failed; a failure raised from a callback ends the process with exit code 1 and the
    traceback on stderr.
    """
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = Stop()
    install_signal_handlers(stop)
    nodes = []
    code = 0
    try:
        for make in factories:
            try:
                node = make()
            except ValueError as exc:  # a bad parameter or scenario: one clear line
                print(f"cannot start: {exc}", file=sys.stderr, flush=True)
                code = 2
                return code
            node.run_stop = stop
            nodes.append(node)
        spin(nodes, stop)
    except Exception:  # a callback failed: the traceback says where; exit non-zero
        traceback.print_exc()
        sys.stderr.flush()
        code = 1
    finally:
        for node in nodes:
            finish = getattr(node, "finish", None)
            if finish is not None:
                try:
                    finish()
                except Exception:
                    traceback.print_exc()
                    code = 1
        for node in nodes:
            failure = getattr(node, "failure", None)
            if failure:
                print(f"{node.get_name()}: {failure}", file=sys.stderr, flush=True)
                code = 1
        guard_teardown([node.get_name() for node in nodes])
        for node in nodes:
            node.destroy_node()
        rclpy.try_shutdown()
    return code
