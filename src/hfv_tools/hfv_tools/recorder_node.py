"""The `recorder` node: writes every hfv topic, still serialized, into a bag.

A thin rclpy shell over bag_io.BagWriter. Messages are received raw (CDR bytes) and
written without decoding, stamped with their simulation time (header stamp, or /clock's
clock field). It spins on the EventsExecutor in the spin_once loop of node_runtime (28 %
of a core in a lockstep graph instead of 61 % with the SingleThreadedExecutor) and reports
``HFV_READY recorder`` once each topic has as many publishers as ``expect_publishers``
asks (run_graph waits for it as for the other nodes).

Stopping never loses the end of a run. SIGINT and SIGTERM only set a flag (rclpy's own
handlers are not installed, so no KeyboardInterrupt can land in the middle of a write);
the recorder then drains: it takes messages until no publisher is matched any more and
nothing has arrived for DRAIN_QUIET seconds, however long a backlog that is. A reliable
publisher leaves only once its data is acknowledged, i.e. in this reader's queue, so
then everything it sent has been written. If publishers are still matched (a graph that
is still flying) it stops ``drain_timeout`` seconds after the request; a second signal
stops it at once. An exception in a callback closes the bag at once (exit status 1). A
timer flushes the bag every ``flush_period`` seconds, which bounds what SIGKILL can lose.

With ``continue_bag:=true`` and an existing ``bag_path`` (run_graph restarting a recorder
that died) it continues that bag (hfv_tools.bag_continuation): the dead recorder's file is
recovered into the bag first, the new messages go to a file of their own that is listed in
metadata.yaml at close, and its readers are TRANSIENT_LOCAL, so the publishers resend their
history (what the recorder missed while it was down); what is on disk already is dropped.
Two events say so in the bag: a ``node_fault`` (the recorder died; what its file kept) and a
``recovery`` (the continuation started).
"""
from __future__ import annotations

import importlib
import json
import sys
import time
from pathlib import Path

import rclpy
from rcl_interfaces.msg import ParameterDescriptor, ParameterType
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions

from hfv_runtime import node_runtime as rt
from .bag_continuation import Continuation, disk_index, message_key
from .bag_io import TOPICS, BagWriter, cdr_stamp_ns

# Lossless for the graph's topics: RELIABLE with unbounded history.
RECORD_QOS = QoSProfile(history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE,
                        durability=DurabilityPolicy.VOLATILE)
#: A continuing recorder: the publishers' TRANSIENT_LOCAL history (node_runtime.DATA_QOS) is
#: resent to it on matching, /clock's too (offered RELIABLE).
CONTINUE_QOS = QoSProfile(history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.TRANSIENT_LOCAL)
# /clock as rclpy's TimeSource subscribes it (best effort), with a deeper queue.
CLOCK_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1000, reliability=ReliabilityPolicy.BEST_EFFORT,
                       durability=DurabilityPolicy.VOLATILE)
#: Drained once nothing has arrived for this long and no publisher is left (s). Short: a
#: reliable publisher leaves only once this reader has acknowledged its data, and by then
#: the data is in this reader's queue, its events already handed to the executor.
DRAIN_QUIET = 0.05
READY_PERIOD = 0.005


def message_class(msgtype: str):
    """The rclpy message class of 'pkg/msg/Name'."""
    package, _, name = msgtype.split("/")
    return getattr(importlib.import_module(f"{package}.msg"), name)


def parse_expectations(entries) -> dict:
    """["TOPIC=N", ...] -> {topic: N} for topics of TOPICS."""
    out = {}
    for entry in entries:
        entry = str(entry).strip()
        if not entry:
            continue
        topic, sep, count = entry.partition("=")
        if not sep or topic not in TOPICS or not count.strip().isdigit():
            raise ValueError(f"recorder: expect_publishers entry {entry!r}: expected 'TOPIC=N' with TOPIC one of "
                             f"{', '.join(TOPICS)}")
        out[topic] = int(count)
    return out


class Recorder(Node):
    """Subscribes to every topic of TOPICS and writes the raw messages."""

    def __init__(self, **kwargs):
        super().__init__("recorder", **kwargs)
        bag_path = self.declare_parameter("bag_path", "").value or time.strftime("hfv_%Y%m%d_%H%M%S")
        storage = self.declare_parameter("storage", "mcap").value
        metadata = json.loads(self.declare_parameter("metadata_json", "{}").value or "{}")
        flush_period = float(self.declare_parameter("flush_period", 1.0).value)
        self.drain_timeout = float(self.declare_parameter("drain_timeout", 10.0).value)
        expected = parse_expectations(self.declare_parameter(
            "expect_publishers", [""], ParameterDescriptor(
                type=ParameterType.PARAMETER_STRING_ARRAY,
                description="'TOPIC=N': report HFV_READY once TOPIC has N matched publishers")).value)
        continuing = bool(self.declare_parameter("continue_bag", False).value) and Path(bag_path).exists()
        classes = {topic: message_class(msgtype) for topic, msgtype in TOPICS.items()}
        self.continuation = Continuation(bag_path) if continuing else None
        self.on_disk = None
        self.duplicates = 0
        if continuing:
            if storage != "mcap":
                raise ValueError("recorder: continue_bag needs the mcap storage")
            part = self.continuation.prepare()
            self.on_disk, last_stamps = disk_index(bag_path)
            self.writer = BagWriter(part, metadata, storage=storage).open()
            self._continuation_events(metadata, last_stamps.get("/hfv/state", 0))
        else:
            self.writer = BagWriter(bag_path, metadata, storage=storage).open()
        self.received = 0
        self.drained = None
        self._subs = {
            topic: self.create_subscription(
                cls, topic, self._callback(topic),
                CONTINUE_QOS if continuing else CLOCK_QOS if topic == "/clock" else RECORD_QOS, raw=True)
            for topic, cls in classes.items()
        }
        self._flush_timer = self.create_timer(flush_period, self.writer.flush)
        self.readiness = rt.Readiness(self)
        for topic, n in expected.items():
            self.readiness.expect(self._subs[topic], n)
        self._ready_timer = self.create_timer(READY_PERIOD, self._poll_ready,
                                              clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.get_logger().info(f"recording {len(TOPICS)} topics into {bag_path} ({storage})")

    def _poll_ready(self):
        if self.readiness.check():
            self.destroy_timer(self._ready_timer)

    def _continuation_events(self, metadata: dict, last: int) -> None:
        """The fault and the recovery, stamped at the last state (ns) the dead recorder kept."""
        step = round(last * float(metadata.get("rate", 100.0)) / 1e9)
        kept = sum(self.on_disk.values())
        how = f"its file recovered ({', '.join(self.continuation.recovered)})" if self.continuation.recovered \
            else "its bag was closed"
        for kind, detail in (
                ("node_fault", f"recorder died; {kept} messages up to t = {last / 1e9:.6g} s kept, {how}"),
                ("recovery", "recorder restarted: continuing the bag, the publishers' history fills the gap")):
            self.writer.write("/hfv/events", last, {"step": step, "source": "recorder", "kind": kind,
                                                    "detail": detail})
        self.get_logger().warning(f"continuing {self.continuation.bag}: {kept} messages on disk")

    def _callback(self, topic: str):
        write = self.writer.write_raw
        on_disk = self.on_disk

        def on_message(data: bytes):
            write(topic, cdr_stamp_ns(data), data)
            self.received += 1

        def on_message_continuing(data: bytes):
            key = message_key(topic, data)
            if on_disk[key]:  # resent from a publisher's history, already in the bag
                on_disk[key] -= 1
                self.duplicates += 1
                return
            on_message(data)

        return on_message if on_disk is None else on_message_continuing

    def publishers_left(self) -> int:
        return sum(sub.get_publisher_count() for sub in self._subs.values())

    def drain(self, executor, stop: rt.Stop, acked: bool = False) -> None:
        """After a stop request: take messages until the publishers are gone and the queue is empty.

        ``acked``: every publisher's data is acknowledged already, so it is in this reader's queue
        and its events in the executor's (the nodes of a composed process, which stay until
        the end: composed.end_run): done once the queue is empty, the publishers matched or not."""
        t0 = last = time.monotonic()
        before = seen = self.received
        while stop.signals < 2 and rclpy.ok():
            executor.spin_once(timeout_sec=0.05)
            now = time.monotonic()
            if self.received != seen:
                seen, last = self.received, now
            left = 0 if acked else self.publishers_left()
            if (not left and now - last >= DRAIN_QUIET) or (left and now - t0 >= self.drain_timeout):
                break
        self.drained = (self.received - before, time.monotonic() - t0, 0 if acked else self.publishers_left())

    def close(self) -> str:
        """Close the bag; a one-line report of what was written."""
        self.writer.close()
        if self.continuation is not None:
            self.continuation.merge()
        counts = ", ".join(f"{topic} {n}" for topic, n in self.writer.counts.items())
        if self.continuation is None:
            line = f"recorder: {self.writer.message_count} messages in {self.writer.path} ({counts})"
        else:
            line = (f"recorder: continued {self.continuation.bag} with {self.writer.message_count} messages "
                    f"({counts}), {self.duplicates} resent ones already on disk dropped")
        if self.drained is not None:
            n, seconds, left = self.drained
            line += f"; {n} taken after the stop request, in {seconds:.2f} s"
            if left:
                line += f" ({left} publishers still matched)"
        return line


def main(args=None) -> int:
    try:
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    except Exception as err:  # e.g. unparsable --ros-args
        print(f"recorder: cannot start: {' '.join(str(err).split())}", file=sys.stderr, flush=True)
        return 2
    from rclpy.experimental import EventsExecutor

    stop = rt.Stop()
    rt.install_signal_handlers(stop)
    node = None
    status = 0
    try:
        try:
            node = Recorder()
        except ValueError as err:  # a bad parameter: one clear line
            print(f"cannot start: {err}", file=sys.stderr, flush=True)
            return 2
        executor = EventsExecutor()
        executor.add_node(node)
        rt.freeze_startup_objects()
        while not stop.requested and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
        node.drain(executor, stop)
    except Exception as err:  # an exception in a callback: keep the bag, report, fail
        status = 1
        print(f"recorder: stopped by {type(err).__name__}: {err}", file=sys.stderr, flush=True)
    finally:
        if node is not None:
            print(node.close(), flush=True)
            rt.guard_teardown([node.get_name()])
            node.destroy_node()
        rclpy.try_shutdown()
    return status


if __name__ == "__main__":
    rt.exit_process(main())
