"""Answers every /hfv/state with fixed commands on both command topics (a stand-in for the
controllers in plant tests). Args: PHI DELTA_E [NAN_STEP]: at step NAN_STEP the throttle is NaN.
Prints the Events it sees on /hfv/events as JSON lines on stdout. Two nodes named as the
controllers, each stamping its writer's GID: the plant's identity check accepts them."""
import json
import sys

import rclpy
from rclpy.node import Node

from hfv_msgs.msg import AltitudeCommand, Event, State, VelocityCommand
from hfv_runtime import node_runtime as rt


def main():
    phi, de = float(sys.argv[1]), float(sys.argv[2])
    nan_step = int(sys.argv[3]) if len(sys.argv) > 3 else -1
    rclpy.init(signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
    node, anode = Node("velocity_controller"), Node("altitude_controller")
    pv = node.create_publisher(VelocityCommand, rt.TOPIC_COMMAND["velocity"], rt.DATA_QOS)
    pa = anode.create_publisher(AltitudeCommand, rt.TOPIC_COMMAND["altitude"], rt.DATA_QOS)
    gid = {n.get_name(): min(rt.publisher_gids(n, rt.TOPIC_COMMAND[ch], n.get_name()))
           for n, ch in ((node, "velocity"), (anode, "altitude"))}

    def on_state(m):
        v, a = VelocityCommand(), AltitudeCommand()
        v.header = a.header = m.header
        v.step = a.step = m.step
        v.throttle = float("nan") if m.step == nan_step else phi
        a.elevator = de
        v.law = a.law = "fake"
        v.publisher_gid, a.publisher_gid = gid["velocity_controller"], gid["altitude_controller"]
        pv.publish(v)
        pa.publish(a)

    def on_event(e):
        print(json.dumps({"kind": e.kind, "step": e.step, "channel": e.channel, "detail": e.detail}), flush=True)

    node.create_subscription(State, rt.TOPIC_STATE, on_state, rt.DATA_QOS)
    node.create_subscription(Event, rt.TOPIC_EVENTS, on_event, rt.DATA_QOS)
    stop = rt.Stop()
    rt.install_signal_handlers(stop)
    rt.spin([node, anode], stop)
    node.destroy_node()
    anode.destroy_node()
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()
