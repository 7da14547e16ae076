"""Joins a graph's domain, follows its /clock and, at sim time T, sends a signal to a pid.

Usage: clock_watch.py T PID SIGNAL   (environment: the graph's ROS_DOMAIN_ID)
Prints ``WATCHING`` once its /clock reader has matched the plant's publisher, then
``SENT <sim time s> <CLOCK_MONOTONIC s>`` right after the signal, and exits 0. The signal
is sent from the /clock callback itself, so the sim time of the fault is exact to one tick
of /clock (50 ms at the default 20 Hz). Best effort and VOLATILE: the plant never waits
for this reader and it gets no history.
"""
import os
import signal
import sys
import time

import rclpy
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock

QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.BEST_EFFORT,
                 durability=DurabilityPolicy.VOLATILE)


def main() -> int:
    at, pid, sig = float(sys.argv[1]), int(sys.argv[2]), signal.Signals[sys.argv[3]]
    rclpy.init()
    node = Node("fault_clock_watch")
    sent = []

    def on_clock(msg):
        t = msg.clock.sec + msg.clock.nanosec * 1e-9
        if not sent and t >= at:
            os.kill(pid, sig)
            sent.append((t, time.monotonic()))

    sub = node.create_subscription(Clock, "/clock", on_clock, QOS)
    matched = False
    while not sent:
        rclpy.spin_once(node, timeout_sec=0.05)
        if not matched and sub.get_publisher_count():
            matched = True
            print("WATCHING", flush=True)
    print(f"SENT {sent[0][0]:.6f} {sent[0][1]:.6f}", flush=True)
    node.destroy_node()
    rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
