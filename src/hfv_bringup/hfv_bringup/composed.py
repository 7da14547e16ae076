"""All five hfv nodes in one process on one EventsExecutor (run_graph --composed).

The node classes are the same as in the separate processes and take their parameters
from the same --params-file; only the transport differs (in-process instead of shared
memory between processes), so results are bit-for-bit those of the process graph while
each message costs far less. The supervisor protocol on stdout/stdin is unchanged: each
node reports HFV_READY, the plant waits for ``start`` and reports HFV_DONE. After the
plant is done (or a signal), the other nodes finish (their data acknowledged); the recorder
then drains until its queue is empty and closes the bag, and only then are the nodes
destroyed (end_run says why). ``--no-recorder`` (before --ros-args; run_graph --no-record)
leaves the recorder out.

A controller whose callback raises is what a dead controller process is in process mode
(docs/faults.md). With the plant's ``on_fault`` 'stop' the exception ends the process (exit
1, the traceback on stderr). With 'fallback' or 'restart' the controller node alone is lost:
it is removed from the executor (it answers nothing more, so the plant's watchdog finds the
channel silent as it would a dead process; destroyed at the end: lose_controller says why); 'fallback': the plant flies
the channel by its fallback to the end; 'restart': a new controller node is created in its
place with ``rejoin`` (controller_node), as run_graph restarts a process.
"""
from __future__ import annotations

import sys
import traceback

from rclpy.parameter import Parameter

import rclpy
from rclpy.signals import SignalHandlerOptions

from hfv_runtime import node_runtime as rt
from hfv_runtime.contract import LOST


def raising_node(exc: BaseException, nodes: list):
    """The node of ``nodes`` whose callback raised ``exc`` (the innermost of its methods on the
    traceback), or None."""
    found, tb = None, exc.__traceback__
    while tb is not None:
        owner = tb.tb_frame.f_locals.get("self")
        if any(owner is n for n in nodes):
            found = owner
        tb = tb.tb_next
    return found


def lose_controller(executor, node, exc: BaseException, on_fault: str):
    """A controller whose callback raised ``exc`` is lost: removed from the executor (the
    caller destroys it at the end of the run); with 'restart', the controller created in its
    place (rejoin), else None.

    Not destroyed at once: rclpy finalises a node removed from the EventsExecutor later, and
    the ROS graph then drops every endpoint of the node *name*, so the new controller's
    command writer was named '_NODE_NAME_UNKNOWN_' and the plant's identity check rejected
    its commands as foreign (seen, rclpy 7.1.6). Kept, the lost node answers nothing: its
    writers are silent, which is what the plant's watchdog detects."""
    name, cls = node.get_name(), type(node)
    how = f"its callback raised {type(exc).__name__}: {exc}"
    traceback.print_exception(exc)
    print(f"{LOST} {name} {how}", flush=True)
    executor.remove_node(node)
    if on_fault != "restart":
        return None
    new = cls(parameter_overrides=[Parameter("rejoin", value=True),
                                   Parameter("rejoin_detail", value=f"{name} {how}, restarted in the composed process")])
    new.run_stop = node.run_stop
    executor.add_node(new)
    return new


def end_run(executor, others: list, lost: list, recorder, stop) -> int:
    """After the run (``others`` finished: their data acknowledged): the lost controllers' data
    acknowledged too, the recorder drains on the same executor, every node still in place, until
    its queue is empty. The nodes are destroyed after that, once nothing spins any more (main).
    1 if a node reports a failure, else 0.

    Why nothing is removed or destroyed before the drain: rclpy 7.1.6's EventsExecutor
    unregisters the callbacks of a removed node, or of a destroyed entity, only at its next
    spin, and an event that DDS posts in between for one of their QoS event handlers is dropped
    there without the GIL, together with the executor's last reference to the handler's wait
    set, whose release calls into Python: a segfault in the recorder's drain, the bag left
    unclosed (docs/faults.md). Events do come then: in realtime the plant's command readers
    have deadline and liveliness handlers, a silent channel misses its deadline every 0.5 s and
    a controller's writer destroyed changes their liveliness. Kept in place, every event is
    handled as during the flight (the plant, done, ignores them)."""
    code = 0
    for node in others:
        if getattr(node, "failure", None):
            print(f"{node.get_name()}: {node.failure}", file=sys.stderr, flush=True)
            code = 1
    for node in lost:
        rt.wait_acked(list(node.publishers))
    if recorder is not None:
        recorder.drain(executor, stop, acked=True)
    return code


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
    recorder, others, lost, code = None, [], [], 0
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
        plant = others[-1]
        while not stop.requested:
            try:
                executor.spin_once(timeout_sec=0.1)
            except Exception as exc:
                node = raising_node(exc, others[1:3])
                if node is None or plant.on_fault == "stop":
                    raise
                others.remove(node)
                lost.append(node)
                new = lose_controller(executor, node, exc, plant.on_fault)
                if new is not None:
                    others.insert(1, new)
        for node in others:
            node.finish()
        code = end_run(executor, others, lost, recorder, stop)
    except Exception:
        traceback.print_exc()
        code = 1
    finally:
        for node in others + lost:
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
