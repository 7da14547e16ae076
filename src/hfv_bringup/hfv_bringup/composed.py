"""All five hfv nodes in one process on one EventsExecutor (run_graph --composed).

The node classes are the same as in the separate processes and take their parameters
from the same --params-file; only the transport differs (in-process instead of shared
memory between processes), so results are bit-for-bit those of the process graph while
each message costs far less. The supervisor protocol on stdout/stdin is unchanged: each
node reports HFV_READY, the plant waits for ``start`` and reports HFV_DONE. After the
plant is done (or a signal), the other nodes finish (their data acknowledged) and are
destroyed, so their publishers are gone; the recorder then drains as in its own process
(until no publisher is left and its queue is empty) and closes the bag. ``--no-recorder``
(before --ros-args; run_graph --no-record) leaves the recorder out.
"""
from __future__ import annotations

import sys
import traceback

import rclpy
from rclpy.signals import SignalHandlerOptions

from hfv_runtime import node_runtime as rt


def main(args=None) -> int:
    from rclpy.experimental import EventsExecutor

    from hfv_control.altitude_controller_node import AltitudeControllerNode
    from hfv_control.reference_node import ReferenceNode
    from hfv_control.velocity_controller_node import VelocityControllerNode
    from hfv_plant.plant_node import PlantNode
    from hfv_tools.recorder_node import Recorder

    argv = list(sys.argv if args is None else args)
    own = argv[1:argv.index("--ros-args")] if "--ros-args" in argv else argv[1:]
    rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    stop = rt.Stop()
    rt.install_signal_handlers(stop)
    recorder, others, code = None, [], 0
    try:
        executor = EventsExecutor()
        try:
            recorder = None if "--no-recorder" in own else Recorder()
            others = [cls() for cls in (ReferenceNode, VelocityControllerNode, AltitudeControllerNode, PlantNode)]
        except ValueError as exc:  # a bad parameter or scenario: one clear line
            print(f"cannot start: {exc}", file=sys.stderr, flush=True)
            code = 2
            return code
        for node in ([recorder] if recorder else []) + others:
            node.run_stop = stop
            executor.add_node(node)
        rt.freeze_startup_objects()
        while not stop.requested:
            executor.spin_once(timeout_sec=0.1)
        for node in others:
            node.finish()
        while others:
            node = others.pop()
            if getattr(node, "failure", None):
                print(f"{node.get_name()}: {node.failure}", file=sys.stderr, flush=True)
                code = 1
            executor.remove_node(node)
            node.destroy_node()
        if recorder is not None:
            recorder.drain(executor, stop)
    except Exception:
        traceback.print_exc()
        code = 1
    finally:
        for node in others:
            node.destroy_node()
        if recorder is not None:
            print(recorder.close(), flush=True)
        rt.guard_teardown([recorder.get_name()] if recorder is not None else ["composed"])
        if recorder is not None:
            recorder.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == "__main__":
    rt.exit_process(main())
