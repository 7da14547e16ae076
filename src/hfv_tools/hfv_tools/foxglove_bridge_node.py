"""The `foxglove_bridge` node: serves a running graph to Foxglove over its WebSocket protocol.

Every topic of the contract is forwarded as received (CDR bytes, never decoded: rclpy's raw
subscriptions) on a channel with its ROS 2 schema (hfv_tools.foxglove_view), so Foxglove
decodes it natively, as from foxglove_bridge; the derived signals (V - V_ref, h - h_ref,
phi_hat) go on JSON channels of their own. The server is the foxglove-sdk's (threads of its
own; per client a bounded queue that drops the oldest message when the client does not
read), so a client that connects, leaves or stalls never holds up this node, and:

* its subscriptions are RELIABLE, KEEP_LAST 1000: the graph's writers keep their last 10000
  samples and never wait for a reader, and a reader that lags more than 1000 samples drops
  the oldest rather than holding anyone up. Measured here, BEST_EFFORT lost 0-60 % of a
  lockstep run's states on the way to this process; reliable lost none.
  /hfv/reference keeps its TRANSIENT_LOCAL durability: its first window went out before
  this node subscribed;
* it subscribes to a topic only while a client watches a channel that needs it (as
  foxglove_bridge does; /hfv/reference and /clock while any client watches anything): with
  no client, the graph's writers have no extra reader to serve;
* with ``autostart`` false (run_graph) it subscribes only on the line ``start`` on its stdin,
  sent once every other node is ready: its subscriptions would otherwise count as the peers
  the other nodes wait for before they report ready;
* /clock's time is broadcast as the server's time (Foxglove's clock follows the sim time),
  and each message's log time is its stamp (sim time), as in the bags.

Parameters: ``host`` (127.0.0.1), ``port`` (8765; 0: any free port), ``expect_publishers``
(["TOPIC=N", ...]: HFV_READY once TOPIC has N publishers, as the recorder's),
``wait_for_client`` (false: if true, HFV_READY only once a client has subscribed to
/hfv/state), ``autostart`` (true). Prints ``HFV_FOXGLOVE foxglove_bridge {"url": ...}`` once
the server listens.
"""
from __future__ import annotations

import threading

import foxglove
from foxglove.websocket import Capability
from rcl_interfaces.msg import ParameterDescriptor, ParameterType
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from hfv_runtime import node_runtime as rt
from .bag_io import TOPICS, cdr_stamp_ns
from .foxglove_view import (DERIVED, MESSAGE_ENCODING, SCHEMA_ENCODING, TOPIC_ADAPTIVE_ESTIMATE,
                            TOPIC_TRACKING_ERROR, DerivedSignals, encode, ros2msg_schema)
from .recorder_node import message_class, parse_expectations

DEFAULT_PORT = rt.FOXGLOVE_PORT
#: 1000 samples: half a second of states of a lockstep graph at 20x real time.
BRIDGE_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                        durability=DurabilityPolicy.VOLATILE)
REFERENCE_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                           durability=DurabilityPolicy.TRANSIENT_LOCAL)
#: Messages each client's queue holds before the oldest is dropped (the SDK's default is 1024).
CLIENT_BACKLOG = 4096
READY_PERIOD = 0.005


#: What each derived channel is computed from.
DERIVED_FROM = {TOPIC_TRACKING_ERROR: (rt.TOPIC_STATE, rt.TOPIC_REFERENCE),
                TOPIC_ADAPTIVE_ESTIMATE: tuple(rt.TOPIC_COMMAND.values())}
#: Subscribed while any client watches anything: /clock (the server's time, 20 Hz of sim
#: time) and the reference (TRANSIENT_LOCAL, its writer keeps 10000 samples: subscribed
#: late, it still delivers the window published ahead, which the derived errors need).
WHILE_WATCHED = (rt.TOPIC_REFERENCE, rt.TOPIC_CLOCK)
SYNC_PERIOD = 0.02


class _Listener:
    """Server callbacks (on the SDK's threads): which channels clients are subscribed to."""

    def __init__(self):
        self._lock = threading.Lock()
        self._clients = {}  # topic -> number of client subscriptions
        self.state_subscribed = threading.Event()

    def on_subscribe(self, client, channel) -> None:
        with self._lock:
            self._clients[channel.topic] = self._clients.get(channel.topic, 0) + 1
        if channel.topic == rt.TOPIC_STATE:
            self.state_subscribed.set()

    def on_unsubscribe(self, client, channel) -> None:
        with self._lock:
            self._clients[channel.topic] = self._clients.get(channel.topic, 1) - 1

    def watched(self) -> set:
        with self._lock:
            return {topic for topic, n in self._clients.items() if n > 0}


def ros_topics_for(channels: set) -> set:
    """The contract's topics to subscribe to for the channels clients watch."""
    if not channels:
        return set()
    wanted = set(WHILE_WATCHED) | (channels & set(TOPICS))
    for derived, sources in DERIVED_FROM.items():
        if derived in channels:
            wanted |= set(sources)
    return wanted


class FoxgloveBridge(Node):
    def __init__(self, **kwargs):
        super().__init__("foxglove_bridge", **kwargs)
        host = self.declare_parameter("host", "127.0.0.1").value
        port = int(self.declare_parameter("port", DEFAULT_PORT).value)
        self.expected = parse_expectations(self.declare_parameter(
            "expect_publishers", [""], ParameterDescriptor(
                type=ParameterType.PARAMETER_STRING_ARRAY,
                description="'TOPIC=N': report HFV_READY once TOPIC has N matched publishers")).value)
        self.wait_for_client = bool(self.declare_parameter("wait_for_client", False).value)
        autostart = bool(self.declare_parameter("autostart", True).value)
        if not 0 <= port <= 65535:
            raise ValueError(f"foxglove_bridge: port must be in 0..65535, got {port}")
        self.listener = _Listener()
        self.fox_context = foxglove.Context()
        try:
            self.server = foxglove.start_server(
                name="hfv-ros", host=host, port=port, capabilities=[Capability.Time],
                server_listener=self.listener, context=self.fox_context, message_backlog_size=CLIENT_BACKLOG)
        except Exception as err:  # the port is taken, the host unknown
            raise ValueError(f"foxglove_bridge: cannot serve on {host}:{port}: {err}") from None
        self.url = f"ws://{host}:{self.server.port}"
        self.channels = {topic: foxglove.Channel(
            topic, message_encoding=MESSAGE_ENCODING, context=self.fox_context,
            schema=foxglove.Schema(name=msgtype, encoding=SCHEMA_ENCODING, data=ros2msg_schema(msgtype).encode()))
            for topic, msgtype in TOPICS.items()}
        self.derived_channels = {topic: foxglove.Channel(topic, schema=schema, context=self.fox_context)
                                 for topic, schema in DERIVED.items()}
        self.derived = DerivedSignals()
        self._subs = {}
        rt.report(rt.FOXGLOVE_URL, self.get_name(), {"url": self.url, "app_url": self.server.app_url()})
        self.readiness = rt.Readiness(self)
        self._start = None if autostart else rt.stdin_word("start")
        self._ready_timer = self.create_timer(READY_PERIOD, self._poll,
                                              clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _sync(self, drop: bool = True) -> None:
        """Subscribe to the topics the watched channels need (those no client watches any
        more are dropped: no reader, no cost to their writers)."""
        wanted = ros_topics_for(self.listener.watched())
        for topic in sorted(wanted - set(self._subs)):
            self._subs[topic] = sub = self.create_subscription(
                message_class(TOPICS[topic]), topic, self._callback(topic),
                REFERENCE_QOS if topic == rt.TOPIC_REFERENCE else BRIDGE_QOS, raw=True)
            if not self.readiness.ready and topic in self.expected:
                self.readiness.expect(sub, self.expected[topic])
        for topic in sorted(set(self._subs) - wanted) if drop else ():
            self.destroy_subscription(self._subs.pop(topic))

    def _poll(self) -> None:
        """Before HFV_READY: once started, subscribe; ready once matched (and watched)."""
        if self._start is not None and not self._start.is_set():
            return
        self._sync(drop=False)
        if self.wait_for_client and not self.listener.state_subscribed.is_set():
            return
        if self.readiness.check():
            self.destroy_timer(self._ready_timer)
            self._sync_timer = self.create_timer(SYNC_PERIOD, self._sync, clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _callback(self, topic: str):
        """Forward the bytes with their stamp as log time; then what else the topic feeds."""
        log = self.channels[topic].log
        then = self._then(topic)

        def on_message(data: bytes):
            t_ns = cdr_stamp_ns(data)
            log(data, log_time=t_ns)
            if then is not None:
                then(data, t_ns)

        return on_message

    def _then(self, topic: str):
        derived = self.derived
        if topic == rt.TOPIC_STATE:
            return lambda data, t_ns: self._log_derived(TOPIC_TRACKING_ERROR, derived.state(data, t_ns), t_ns)
        if topic == rt.TOPIC_REFERENCE:
            return lambda data, t_ns: self._log_derived(TOPIC_TRACKING_ERROR, derived.reference(data), t_ns)
        if topic in rt.TOPIC_COMMAND.values():
            return lambda data, t_ns: self._log_derived(TOPIC_ADAPTIVE_ESTIMATE, derived.command(topic, data, t_ns),
                                                        t_ns)
        if topic == rt.TOPIC_CLOCK:
            return lambda data, t_ns: self.server.broadcast_time(t_ns)
        return None

    def _log_derived(self, topic: str, message: dict | None, t_ns: int) -> None:
        channel = self.derived_channels[topic]
        if message is not None and channel.has_sinks():
            channel.log(encode(message), log_time=t_ns)

    def finish(self) -> None:
        self.server.stop()


def main(args=None) -> int:
    return rt.main([FoxgloveBridge], args)


if __name__ == "__main__":
    rt.exit_process(main())
