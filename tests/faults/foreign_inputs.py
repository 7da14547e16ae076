"""A foreign publisher in a graph's domain: once sim time reaches T, two bad states (NaN V,
V = -1) and one bad reference (infinite h_dot) for steps far ahead (law inputs the
controllers must reject), then exits.

Usage: foreign_inputs.py T   (environment: the graph's ROS_DOMAIN_ID). Prints ``SENT t``.
"""
import math
import sys

import rclpy
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from foreign_commands import sent, wait_until  # the same directory: on sys.path when run as a script
from hfv_msgs.msg import Reference, State

#: TRANSIENT_LOCAL: the controllers' reference readers are TRANSIENT_LOCAL (a VOLATILE writer
#: would not match them); VOLATILE readers match it too
OFFERED = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
#: far ahead of the flight when sent (t = 5 s of a 40 s run): the real messages of these
#: steps come later and replace nothing
STEPS = {"nan_state": 3900, "negative_state": 3901, "inf_reference": 3902}
READERS = 3  # two controllers and the recorder


def main() -> int:
    at = float(sys.argv[1])
    rclpy.init()
    node = Node("foreign_inputs")
    pub_state = node.create_publisher(State, "/hfv/state", OFFERED)
    pub_ref = node.create_publisher(Reference, "/hfv/reference", OFFERED)
    pubs = [pub_state, pub_ref]
    t = wait_until(node, at, pubs, READERS)
    for step, velocity in ((STEPS["nan_state"], math.nan), (STEPS["negative_state"], -1.0)):
        s = State()
        s.step, s.velocity, s.altitude, s.dynamic_pressure = step, velocity, 85000.0, 2000.0
        pub_state.publish(s)
    r = Reference()
    r.step, r.velocity, r.altitude, r.altitude_dot = STEPS["inf_reference"], 7846.4, 85000.0, math.inf
    pub_ref.publish(r)
    return sent(node, pubs, t)


if __name__ == "__main__":
    sys.exit(main())
