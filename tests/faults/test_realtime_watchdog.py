"""The realtime watchdog through DDS QoS (contract.command_deadline, LIVELINESS_LEASE):
the altitude controller stopped (SIGSTOP) or killed (SIGKILL) 3 s into a 10 s realtime run,
with each --on-fault. The plant's command reader has a deadline of D = 0.5 s of wall time
(at least WATCHDOG_MIN; 10 periods at 100 Hz are less); the fault is detected within D + DETECT_SLACK of the last command
the plant had (what a loaded machine adds: the executor's wake-up), as the plant measures
it on its wall clock and writes it in its node_fault event."""
import pytest

from faults.harness import Graph, bag_messages
from ros.support import require_ros

DURATION = 10.0
STEPS = 1000
RATE = 100.0
#: wall time a loaded 2-core machine may add to the deadline before the event is handled
DETECT_SLACK = 0.5
#: how much later than DDS received it (where the deadline counts from) a loaded machine may
#: have the plant handle the last command (where the plant's own measure counts from): 15 ms
#: seen without SCHED_FIFO beside two busy loops
HANDLING_SLACK = 0.25
#: the issue's bound for what the user sees: the stop ends within 5 s of the fault
STOP_BOUND = 5.0


def fly(tmp, sig: str, on_fault: str):
    """The run; with --on-fault restart the restart waits until the plant must have found the
    controller silent (D + DETECT_SLACK): a fast machine restarts a controller within D (the
    plant then holds its last command, and no fault is seen)."""
    from hfv_runtime.contract import command_deadline

    delay = ["--restart-delay", f"{command_deadline(RATE, 1.0) + DETECT_SLACK:g}"] if on_fault == "restart" else []
    g = Graph(tmp, "--realtime", "--duration", str(DURATION), "--on-fault", on_fault, *delay)
    _, sent_wall = g.fault_at("altitude_controller", 3.0, sig)
    return g, g.finish(), sent_wall, bag_messages(g.bag)


def detection(msgs) -> tuple:
    """(the plant's node_fault event, the last step the altitude controller answered)."""
    from hfv_plant.loop import FALLBACK_LAW

    faults = [e for e in msgs["/hfv/events"] if e.kind == "node_fault" and e.source == "plant"]
    assert len(faults) == 1, "the plant's node_fault events: " + repr(faults) + "\nall events:\n" + "\n".join(
        f"{e.step} {e.source} {e.kind} {e.channel}: {e.detail}" for e in msgs["/hfv/events"] if e.kind != "late_command")
    (fault,) = faults
    answered = [m.step for m in msgs["/hfv/altitude/command"] if m.law != FALLBACK_LAW and m.step < fault.step]
    return fault, answered[-1]


def assert_detected_within_the_bound(msgs) -> int:
    """The plant's own measure, in its event: the wall time from the last command it kept to
    the deadline event. In steps too: at least one (a live controller is not at fault), at
    most (D + DETECT_SLACK) * RATE (on a loaded machine the plant's timer may lag the wall,
    so steps are no lower bound)."""
    import re

    from hfv_runtime.contract import command_deadline

    deadline = command_deadline(RATE, 1.0)
    assert deadline == pytest.approx(0.5)
    fault, last = detection(msgs)
    assert "DDS deadline QoS" in fault.detail and "altitude_controller silent" in fault.detail
    silent = float(re.search(r"came (\d+) ms ago", fault.detail).group(1)) * 1e-3
    steps = fault.step - last
    print(f"detected {silent:.3f} s, {steps} steps after the last command")
    assert deadline - HANDLING_SLACK <= silent <= deadline + DETECT_SLACK, fault.detail
    assert 1 <= steps <= (deadline + DETECT_SLACK) * RATE, steps
    return fault.step


def test_a_stopped_controller_is_caught_by_the_deadline_and_stops_the_run(tmp_path):
    require_ros()
    g, rc, stopped, msgs = fly(tmp_path, "SIGSTOP", "stop")
    assert rc == 1, g.text()
    assert g.ended_at - stopped < STOP_BOUND
    k = assert_detected_within_the_bound(msgs)
    assert msgs["/hfv/state"][-1].step <= k + 1
    last = g.last_line()
    assert last.startswith("run_graph: stopped on a fault: watchdog: no altitude command within the deadline"), last
    assert g.orphans() == [] and g.shm_leftovers() == []


def test_a_killed_controller_is_flown_by_the_fallback_to_the_end(tmp_path):
    require_ros()
    from hfv_plant.loop import FALLBACK_LAW
    from hfv_runtime.contract import EXIT_FALLBACK

    g, rc, _, msgs = fly(tmp_path, "SIGKILL", "fallback")
    assert rc == EXIT_FALLBACK, g.text()
    k = assert_detected_within_the_bound(msgs)
    assert [m.step for m in msgs["/hfv/state"]] == list(range(STEPS + 1))
    fb = [m.step for m in msgs["/hfv/altitude/command"] if m.law == FALLBACK_LAW]
    assert fb == list(range(k, STEPS))
    (e,) = [e for e in msgs["/hfv/events"] if e.kind == "fallback"]
    assert e.step == k and e.channel == "altitude"
    assert any(e.kind == "info" and "not alive" in e.detail for e in msgs["/hfv/events"])  # liveliness lost
    h = [m.altitude for m in msgs["/hfv/state"][k:]]
    assert max(abs(v - h[0]) for v in h) < 1000.0  # the fallback's feedback levels off near h at the fault
    assert g.orphans() == [] and g.shm_leftovers() == []


def test_a_killed_controller_is_restarted_and_the_fallback_bridges_meanwhile(tmp_path):
    require_ros()
    from hfv_plant.loop import FALLBACK_LAW

    g, rc, _, msgs = fly(tmp_path, "SIGKILL", "restart")
    assert rc == 0, g.text()
    k = assert_detected_within_the_bound(msgs)
    assert [m.step for m in msgs["/hfv/state"]] == list(range(STEPS + 1))
    events = msgs["/hfv/events"]
    (fb,) = [e for e in events if e.kind == "fallback"]
    (rec,) = [e for e in events if e.kind == "recovery" and e.source == "plant"]
    assert fb.step == k < rec.step < STEPS
    assert {e.kind for e in events if e.source == "altitude_controller"} >= {"node_fault", "recovery"}
    elevator = msgs["/hfv/altitude/command"]
    assert [m.step for m in elevator if m.law == FALLBACK_LAW] == list(range(k, rec.step))
    # every step has its command, but those between the death and the detection: held (late)
    _, last = detection(msgs)
    held = set(range(last + 1, k))
    assert {m.step for m in elevator} == set(range(STEPS)) - held
    late = {e.step for e in events if e.kind == "late_command" and e.channel == "altitude"}
    assert held <= late
    assert "node altitude_controller died (killed by SIGKILL) at t = 3.00 s; restarting it in 1 s" in g.text("stderr")
    assert "the plant's fallback bridged the altitude channel over steps" in g.text("stderr")
    # what the plant integrated after the recovery is the restarted controller's
    states = msgs["/hfv/state"]
    ours = {m.step: m.elevator for m in elevator if m.law != FALLBACK_LAW}
    assert states[rec.step + 1].elevator_applied == ours[rec.step]
    assert g.orphans() == [] and g.shm_leftovers() == []
