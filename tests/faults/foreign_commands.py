"""A foreign publisher in a graph's domain. Once sim time reaches T:

* stamped with the real altitude controller's GID copied from the ROS graph (a deliberate
  forgery, which the identity check does not guard against), one command for a future step
  and one for a step long integrated (law 'foreign'): rejected by step;
* then it answers the next ANSWERS states it gets (its reader keeps the newest only, so it
  answers the step being flown, racing the real controller) with well-formed altitude
  commands for their steps (the state's own applied elevator, law 'hb', stamped with its
  own writer's GID as our controller stamps its own), all before step ANSWER_BEFORE: the
  plant must reject every one by identity ('foreign', never 'stale' nor kept), also those
  that arrive while it waits for that very step.

Usage: foreign_commands.py T   (environment: the graph's ROS_DOMAIN_ID). Prints ``UP`` once
its participant exists (start the graph after it), ``MATCHED`` once its endpoints have their
peers and the real controller's GID is known (then let the graph fly: run_graph
--start-gate), then ``SENT t n`` (n: the commands it answered with); exits 3 with
``MISSED`` if the run ended (its /clock writer left) before T.
"""
import sys

import rclpy
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock

from hfv_msgs.msg import AltitudeCommand, State

RELIABLE = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)
BEST_EFFORT = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.BEST_EFFORT,
                         durability=DurabilityPolicy.VOLATILE)
FUTURE_STEP = 10**9
STALE_STEP = 0
TOPIC = "/hfv/altitude/command"
ANSWERS = 50
#: well before the end of the 40 s run: the plant still takes every answer in
ANSWER_BEFORE = 3000


def wait_until(node: Node, at: float, pubs, readers: int, subs=(), ready=lambda: True) -> float:
    """Spin until sim time reaches ``at``, each of ``pubs`` has ``readers`` readers, each of
    ``subs`` a writer and ``ready()`` holds; the sim time."""
    now = []
    node.create_subscription(Clock, "/clock", lambda m: now.append(m.clock.sec + m.clock.nanosec * 1e-9), BEST_EFFORT)
    print("UP", flush=True)
    seen_clock = False
    matched = False
    while not (now and now[-1] >= at and matched):
        rclpy.spin_once(node, timeout_sec=0.05)
        if not matched and all(p.get_subscription_count() >= readers for p in pubs) and all(
                s.get_publisher_count() >= 1 for s in subs) and ready():
            matched = True
            print("MATCHED", flush=True)   # the graph may start flying now (run_graph --start-gate)
        writers = node.count_publishers("/clock")
        seen_clock = seen_clock or writers > 0
        if seen_clock and writers == 0:
            print(f"MISSED the run ended at t = {now[-1] if now else 0.0:.3f} s, before {at} s", flush=True)
            sys.exit(3)
    return now[-1]


def sent(node: Node, pubs, t: float, n: int = 0) -> int:
    """Once every reader has acknowledged: ``SENT t n`` and the node's end."""
    for p in pubs:
        p.wait_for_all_acked(Duration(seconds=30))
    print(f"SENT {t:.6f} {n}", flush=True)
    node.destroy_node()
    rclpy.try_shutdown()
    return 0


def main() -> int:
    at = float(sys.argv[1])
    rclpy.init()
    node = Node("foreign_commands")
    pub = node.create_publisher(AltitudeCommand, TOPIC, RELIABLE)
    answered = []

    def answer(state: State):
        if active and len(answered) < ANSWERS and state.step < ANSWER_BEFORE:
            msg = AltitudeCommand()
            msg.header.stamp = state.header.stamp
            msg.step, msg.elevator, msg.law, msg.publisher_gid = state.step, state.elevator_applied, "hb", own
            pub.publish(msg)
            answered.append(state.step)

    active = False
    newest_only = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.VOLATILE)
    sub = node.create_subscription(State, "/hfv/state", answer, newest_only)
    own = gid_of(node, "foreign_commands")
    real = []

    def real_known() -> bool:
        real[:] = real or [gid for gid in [gid_of(node, "altitude_controller")] if gid]
        return bool(real)

    t = wait_until(node, at, [pub], 2, [sub], real_known)  # the plant and the recorder; the plant's states
    for step in (FUTURE_STEP, STALE_STEP):
        msg = AltitudeCommand()
        msg.step, msg.elevator, msg.law, msg.publisher_gid = step, 0.5, "foreign", real[0]
        pub.publish(msg)
    active = True
    while len(answered) < ANSWERS and node.count_publishers("/clock"):
        rclpy.spin_once(node, timeout_sec=0.05)
    return sent(node, [pub], t, len(answered))


def gid_of(node: Node, name: str) -> str:
    """The GID (hex) of node ``name``'s writer on the altitude command topic ('' if unknown yet)."""
    return next((bytes(i.endpoint_gid).hex() for i in node.get_publishers_info_by_topic(TOPIC) if i.node_name == name),
                "")


if __name__ == "__main__":
    sys.exit(main())
