"""A foreign publisher in a graph's domain: once sim time reaches T, one altitude command
for a future step and one for a step long integrated (law 'foreign'), then exits.

Usage: foreign_commands.py T   (environment: the graph's ROS_DOMAIN_ID). Prints ``UP`` once
its participant exists (start the graph after it), ``MATCHED`` once its writers have their
readers (then let the graph fly: run_graph --start-gate), then ``SENT t``; exits 3
with ``MISSED`` if the run ended (its /clock writer left) before T.
"""
import sys

import rclpy
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock

from hfv_msgs.msg import AltitudeCommand

RELIABLE = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)
BEST_EFFORT = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.BEST_EFFORT,
                         durability=DurabilityPolicy.VOLATILE)
FUTURE_STEP = 10**9
STALE_STEP = 0


def wait_until(node: Node, at: float, pubs, readers: int) -> float:
    """Spin until sim time reaches ``at`` and each of ``pubs`` has ``readers`` readers; the sim time."""
    now = []
    node.create_subscription(Clock, "/clock", lambda m: now.append(m.clock.sec + m.clock.nanosec * 1e-9), BEST_EFFORT)
    print("UP", flush=True)
    seen_clock = False
    matched = False
    while not (now and now[-1] >= at and matched):
        rclpy.spin_once(node, timeout_sec=0.05)
        if not matched and all(p.get_subscription_count() >= readers for p in pubs):
            matched = True
            print("MATCHED", flush=True)   # the graph may start flying now (run_graph --start-gate)
        writers = node.count_publishers("/clock")
        seen_clock = seen_clock or writers > 0
        if seen_clock and writers == 0:
            print(f"MISSED the run ended at t = {now[-1] if now else 0.0:.3f} s, before {at} s", flush=True)
            sys.exit(3)
    return now[-1]


def sent(node: Node, pubs, t: float) -> int:
    """Once every reader has acknowledged: ``SENT t`` and the node's end."""
    for p in pubs:
        p.wait_for_all_acked(Duration(seconds=30))
    print(f"SENT {t:.6f}", flush=True)
    node.destroy_node()
    rclpy.try_shutdown()
    return 0


def main() -> int:
    at = float(sys.argv[1])
    rclpy.init()
    node = Node("foreign_commands")
    pub = node.create_publisher(AltitudeCommand, "/hfv/altitude/command", RELIABLE)
    t = wait_until(node, at, [pub], 2)  # the plant and the recorder
    for step in (FUTURE_STEP, STALE_STEP):
        msg = AltitudeCommand()
        msg.step, msg.elevator, msg.law = step, 0.5, "foreign"
        pub.publish(msg)
    return sent(node, [pub], t)


if __name__ == "__main__":
    sys.exit(main())
