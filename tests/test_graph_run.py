"""run_graph.py end to end: a lockstep run with a scheduled swap, equality with the offline
simulator (at the default lockstep /clock rate, and composed with /clock every step),
Ctrl-C mid-run, --help, bad arguments."""
import json
import os
import signal

import pytest

from ros.graph_support import domain_of, fifo_permitted, kill_group, processes_in_domain, run_script, start_script
from hfv_bringup.scheduling import cpu_assignment
from ros.support import require_ros

DT = 0.01
BUMP_BOUND = 1e-12  # tests/test_switch.py: |u_first - u_last| <= 1e-12 max(1, |u_last|)


def _messages(bag):
    from hfv_tools.bag_io import open_bag

    out = {}
    with open_bag(bag) as b:
        for topic, _, msg in b.messages():
            out.setdefault(topic, []).append(msg)
    return out


def _simulate(bag, duration, swaps):
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    from hfv_tools.sim_bag import write_bag

    write_bag(simulate(load_scenario(), duration=duration, swaps=swaps), str(bag))


@pytest.fixture(scope="module")
def lockstep_run(tmp_path_factory):
    require_ros()
    tmp = tmp_path_factory.mktemp("graph")
    bag = tmp / "lockstep"
    res = run_script("run_graph.py", "--duration", "3", "--swap", "1.5:altitude=tbc", "--bag", str(bag),
                     "--quiet", "--stats-json", str(tmp / "stats.json"), timeout=90)
    return res, bag


def test_lockstep_run_records_every_step_and_the_swap(lockstep_run):
    res, bag = lockstep_run
    assert res.returncode == 0, res.stderr
    assert f"bag {bag}" in res.stdout and "bounded" in res.stdout  # bag location and the score table
    assert processes_in_domain(domain_of(res.stdout)) == []
    msgs = _messages(bag)
    n = 300
    assert [m.step for m in msgs["/hfv/state"]] == list(range(n + 1))
    assert sorted(m.step for m in msgs["/hfv/reference"]) == list(range(n + 1))
    for topic in ("/hfv/velocity/command", "/hfv/altitude/command"):
        assert [m.step for m in msgs[topic]] == list(range(n)), topic  # x_N gets no command
    switches = [e for e in msgs["/hfv/events"] if e.kind == "switch"]
    assert len(switches) == 1
    e = switches[0]
    assert (e.channel, e.from_law, e.to_law, e.step) == ("altitude", "hb", "tbc", 150)
    assert (e.header.stamp.sec, e.header.stamp.nanosec) == (1, 500_000_000)
    # /clock at the default lockstep rate (20 Hz): right after the states of steps 0, 5, 10, ...
    stats = json.loads((bag.parent / "stats.json").read_text())
    assert (stats["clock_rate"], stats["plant"]["clock_published"]) == (20.0, 61)
    # priorities, set once every node was ready: every thread of the round trip SCHED_FIFO 10
    # and of the recorder 5 where permitted (but Fast DDS's asynchronous writer threads), the
    # reference niced 10; the round trip pinned (cpu_assignment), the others free
    sched = stats["scheduling"]
    assert sched["reference"]["fifo"] == 0 and sched["reference"]["nice"] == [10]
    if fifo_permitted():
        for name, prio in (("plant", 10), ("velocity_controller", 10), ("altitude_controller", 10), ("recorder", 5)):
            assert sched[name]["threads"] >= 3 and sched[name]["fifo"] >= 3, (name, sched)
            assert all(t.startswith("dds.asyn") for t in sched[name]["not_fifo"]), (name, sched)
            assert sched[name]["fifo_priorities"] == [prio], (name, sched)
    cpus = sorted(os.sched_getaffinity(0))
    for name, cpu in cpu_assignment(cpus).items():
        assert sched[name]["cpus"] == [cpu], (name, sched)
    for name in ("recorder", "reference"):
        assert sched[name]["cpus"] == cpus, (name, sched)
    clock_ns = [m.clock.sec * 10**9 + m.clock.nanosec for m in msgs.get("/clock", [])]
    assert clock_ns and set(clock_ns) <= {k * 50_000_000 for k in range(61)}  # best effort: maybe not all
    elevator = {m.step: m for m in msgs["/hfv/altitude/command"]}
    assert elevator[149].law == "hb" and elevator[150].law == "tbc"
    assert e.command_before == elevator[149].elevator and e.command_after == elevator[150].elevator
    assert abs(e.command_after - e.command_before) <= BUMP_BOUND * max(1.0, abs(e.command_before))


def test_lockstep_graph_equals_the_offline_simulator(lockstep_run, tmp_path):
    """Bit for bit: every field of every state, reference and command (but compute_time), and the switch."""
    from ros.bag_compare import by_step, differences

    res, bag = lockstep_run
    assert res.returncode == 0, res.stderr
    _simulate(tmp_path / "sim", 3.0, [(1.5, "altitude", "tbc")])
    assert differences(by_step(bag), by_step(tmp_path / "sim")) == []


def test_composed_mode_with_clock_every_step_equals_the_offline_simulator(tmp_path):
    require_ros()
    from ros.bag_compare import by_step, differences

    res = run_script("run_graph.py", "--composed", "--duration", "2", "--swap", "1:velocity=tbc", "--clock-rate", "100",
                     "--bag", str(tmp_path / "composed"), "--quiet", "--stats-json", str(tmp_path / "stats.json"),
                     timeout=90)
    assert res.returncode == 0, res.stderr
    assert json.loads((tmp_path / "stats.json").read_text())["plant"]["clock_published"] == 201  # every step
    assert processes_in_domain(domain_of(res.stdout)) == []
    _simulate(tmp_path / "sim", 2.0, [(1.0, "velocity", "tbc")])
    assert differences(by_step(tmp_path / "composed"), by_step(tmp_path / "sim")) == []


def test_sigint_stops_every_node_and_leaves_a_readable_bag(tmp_path):
    require_ros()
    bag = tmp_path / "interrupted"
    proc = start_script("run_graph.py", "--duration", "100", "--bag", str(bag))
    try:
        domain = domain_of(proc.stdout.readline())
        for line in proc.stderr:  # a progress line past t = 1 s: it flies (100 steps or more done)
            if line.startswith("  t = ") and float(line.split()[2]) >= 1.0:
                break
        assert len(processes_in_domain(domain)) >= 5
        proc.send_signal(signal.SIGINT)  # what Ctrl-C delivers: the children are in groups of their own
        out, err = proc.communicate(timeout=60)
    finally:
        kill_group(proc)
    assert proc.returncode == 130, err
    assert "interrupted by SIGINT" in err
    assert "had to be stopped" not in err  # every node stopped on SIGINT, none needed SIGTERM/SIGKILL
    assert processes_in_domain(domain) == []
    states = [m.step for m in _messages(bag)["/hfv/state"]]
    assert 100 <= len(states) < 10001
    assert states == list(range(len(states)))


def test_help_describes_every_option():
    res = run_script("run_graph.py", "--help", timeout=30)
    assert res.returncode == 0
    for option in ("--scenario", "--law", "--velocity-law", "--altitude-law", "--no-uncertainty", "--duration",
                   "--rate", "--bag", "--swap", "--realtime", "--rate-factor", "--clock-rate", "--domain", "--composed",
                   "--no-rt-priority", "--no-record", "--quiet", "--stats-json", "--on-fault", "--restart-delay"):
        assert option in res.stdout, option


def test_unknown_law_on_the_command_line_is_refused_before_anything_starts(tmp_path):
    res = run_script("run_graph.py", "--law", "nosuch", "--bag", str(tmp_path / "b"), timeout=30)
    assert res.returncode == 2
    assert "unknown velocity law 'nosuch'" in res.stderr
    assert not (tmp_path / "b").exists()


def test_clock_rate_outside_1_hz_to_the_plant_rate_is_refused(tmp_path):
    for rate in ("0.5", "200"):
        res = run_script("run_graph.py", "--clock-rate", rate, "--bag", str(tmp_path / "b"), timeout=30)
        assert res.returncode == 2
        assert "--clock-rate must be between 1 Hz and the plant rate (100 Hz)" in res.stderr
    assert not (tmp_path / "b").exists()


def test_a_negative_or_non_finite_restart_delay_is_refused(tmp_path):
    for delay in ("-1", "nan", "inf"):
        res = run_script("run_graph.py", "--restart-delay", delay, "--bag", str(tmp_path / "b"), timeout=30)
        assert res.returncode == 2
        assert f"--restart-delay must be a number of seconds >= 0, got {float(delay)}" in res.stderr
    assert not (tmp_path / "b").exists()


def test_cpu_assignment_of_the_round_trip():
    assert cpu_assignment([0]) == {}  # one CPU: nothing to pin
    assert cpu_assignment([3, 1]) == {"plant": 1, "velocity_controller": 1, "altitude_controller": 3}
    assert cpu_assignment(range(4)) == {"plant": 0, "velocity_controller": 1, "altitude_controller": 2}


def _teardown_child(tmp_path, after_finished: str):
    """A child that reports HFV_FINISHED as node_runtime does, then runs ``after_finished``."""
    import sys
    import time

    from hfv_bringup.graph import Graph
    from hfv_bringup.processes import Child, child_env

    graph = Graph(None, 0, tmp_path, quiet=True)
    code = ("from hfv_runtime import node_runtime as rt\n"
            "rt.TEARDOWN_TIMEOUT = 0.5\n"
            "rt.guard_teardown(['node'])\n" + after_finished)
    t0 = time.monotonic()
    child = Child("node", [sys.executable, "-c", code], child_env(0, tmp_path), graph._on_line)
    graph.children.append(child)
    child.proc.wait(timeout=20)
    child.wait_threads()
    return graph, child, time.monotonic() - t0


def test_a_teardown_that_hangs_is_ended_by_its_alarm_and_is_not_a_failure(tmp_path):
    require_ros()
    import signal as sig

    graph, child, seconds = _teardown_child(tmp_path, "import time\ntime.sleep(30)\n")  # a teardown that never ends
    assert child.proc.returncode == -sig.SIGALRM and child.finished
    assert seconds < 10  # 0.5 s alarm, plus the interpreter's start
    assert child.teardown_timed_out() and graph.failed_children() == []


def test_an_error_after_the_data_was_acknowledged_is_still_a_failure(tmp_path):
    require_ros()
    graph, child, _ = _teardown_child(tmp_path, "raise SystemExit(1)\n")
    assert child.proc.returncode == 1 and child.finished
    assert not child.teardown_timed_out() and graph.failed_children() == [child]
