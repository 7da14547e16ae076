"""A composed process's end of run with the race of its teardown provoked (tests/faults/
test_composed_teardown.py): run with the project's Python, a directory as argument, in which
ROUNDS runs each write a bag (round_<i>).

On one EventsExecutor, as in hfv_bringup.composed: a recorder; a watchdog reader shaped as
the plant's in realtime (the command QoS with a deadline, deadline and liveliness event
callbacks); the controller writing to it; and a second controller, lost (removed from the
executor while flying, as lose_controller does). The writer publishes COMMANDS commands;
once the recorder has them all and the reader's deadline has fired (its channel silent, as a
lost one is), composed.end_run ends the run, the reader listed last as the plant is. Each of
the reader's event handlers then has events coming: its deadline every DEADLINE s, its
liveliness when the writer goes. Then what composed.main does: close the bag (its line on
stdout), destroy the nodes; after the last round shut down, exit 0.

The former teardown crashed in about half of such rounds (the events are not timed to the
removal), so that ROUNDS of them fail it all but surely; each takes a fraction of a second.
The deadline is short (5 ms) so that it fires during any teardown, not so short that its
events outpace the executor (1 ms did: a spin_once that never returned).
"""
import sys

import rclpy
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.experimental import EventsExecutor
from rclpy.parameter import Parameter
from rclpy.signals import SignalHandlerOptions

from hfv_bringup.composed import end_run
from hfv_msgs.msg import AltitudeCommand
from hfv_runtime import node_runtime as rt
from hfv_tools.recorder_node import Recorder

COMMANDS = 20
DEADLINE = 0.005
ROUNDS = 5
TOPIC = rt.TOPIC_COMMAND["altitude"]


def spin_until(executor, done) -> None:
    while not done():
        executor.spin_once(timeout_sec=0.05)


def one_round(bag: str) -> int:
    stop = rt.Stop()
    missed = []
    recorder = Recorder(parameter_overrides=[Parameter("bag_path", value=bag)])
    reader = rclpy.create_node("plant")
    reader.create_subscription(AltitudeCommand, TOPIC, lambda msg: None, rt.command_qos(DEADLINE, reader=True),
                               event_callbacks=SubscriptionEventCallbacks(deadline=missed.append,
                                                                          liveliness=lambda status: None))
    writer = rclpy.create_node("altitude_controller")
    pub = writer.create_publisher(AltitudeCommand, TOPIC, rt.command_qos(DEADLINE, reader=False))
    lost = rclpy.create_node("velocity_controller")
    lost.create_publisher(AltitudeCommand, TOPIC, rt.command_qos(DEADLINE, reader=False))
    executor = EventsExecutor()
    for node in (recorder, reader, writer, lost):
        executor.add_node(node)
    spin_until(executor, lambda: pub.get_subscription_count() == 2)
    executor.remove_node(lost)
    for step in range(COMMANDS):
        msg = AltitudeCommand()
        rt.set_step_stamp(msg.header.stamp, step, 0.01)
        msg.step = step
        pub.publish(msg)
    spin_until(executor, lambda: recorder.writer.counts.get(TOPIC, 0) == COMMANDS and missed)
    code = end_run(executor, [writer, reader], [lost], recorder, stop)
    print(recorder.close(), flush=True)
    for node in (writer, reader, lost, recorder):
        node.destroy_node()
    return code


def main(folder: str) -> int:
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    code = max(one_round(f"{folder}/round_{i}") for i in range(ROUNDS))
    rclpy.try_shutdown()
    return code


if __name__ == "__main__":
    rt.exit_process(main(sys.argv[1]))
