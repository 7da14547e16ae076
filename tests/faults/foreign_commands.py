"""A foreign publisher in a graph's domain: once sim time reaches T, one altitude command
for a future step and one for a step long integrated (law 'foreign'), then exits.

Usage: foreign_commands.py T   (environment: the graph's ROS_DOMAIN_ID). Prints ``SENT t``.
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


def main() -> int:
    at = float(sys.argv[1])
    rclpy.init()
    node = Node("foreign_commands")
    pub = node.create_publisher(AltitudeCommand, "/hfv/altitude/command", RELIABLE)
    now = []
    node.create_subscription(Clock, "/clock", lambda m: now.append(m.clock.sec + m.clock.nanosec * 1e-9), BEST_EFFORT)
    while not (now and now[-1] >= at and pub.get_subscription_count() >= 2):  # the plant and the recorder
        rclpy.spin_once(node, timeout_sec=0.05)
    for step in (FUTURE_STEP, STALE_STEP):
        msg = AltitudeCommand()
        msg.step, msg.elevator, msg.law = step, 0.5, "foreign"
        pub.publish(msg)
    pub.wait_for_all_acked(Duration(seconds=30))
    print(f"SENT {now[-1]:.6f}", flush=True)
    node.destroy_node()
    rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
