"""run_graph --external: everything but one controller, which a node of the user's own flies.

(a) our own altitude controller, started by hand with the command run_graph prints (its
console script: what ``ros2 run hfv_control altitude_controller`` runs), gives the ordinary
run's bag bit for bit; (b) examples/external_controller (rclpy and hfv_msgs only) flies to the
end, its commands named by their law field; (c) no external node: a clear timeout."""
import os
import shlex
import subprocess
import sys
from pathlib import Path

from ros.bag_compare import by_step, differences
from ros.graph_support import kill_group, start_script, wait_script
from ros.support import require_ros

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "external_controller" / "altitude_controller.py"
INSTALLED = ROOT / "ros2_ws" / "install" / "hfv_control" / "lib" / "hfv_control"


def _printed(proc: subprocess.Popen) -> dict:
    """run_graph's lines up to its 'waiting' line: the environment and our own node's command."""
    out = {}
    for line in proc.stdout:
        if line.startswith("    ROS_DOMAIN_ID="):
            out["env"] = dict(word.split("=", 1) for word in shlex.split(line))
        elif line.startswith("  Ours in its place: "):
            words = shlex.split(line.split(": ", 1)[1])
            out["ours"] = words[words.index("ros2"):]
        elif line.startswith("  Its parameters in this run"):
            out["params"] = shlex.split(line.split(": ", 1)[1])
        elif line.startswith("run_graph: waiting up to"):
            return out
    raise AssertionError(f"run_graph ended before it waited for the external node:\n{proc.stderr.read()}")


def _external(tmp_path, name: str, command_of, *args: str):
    """run_graph --external altitude, and the external node started as ``command_of(printed)`` says."""
    graph = start_script("run_graph.py", "--external", "altitude", "--bag", str(tmp_path / name), "--quiet", *args)
    try:
        printed = _printed(graph)
        node = subprocess.Popen(command_of(printed), env=dict(os.environ, **printed["env"]), stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, start_new_session=True)
        try:
            done = wait_script(graph, 180)
            node_out, node_err = node.communicate(timeout=60)   # it leaves by itself after the last state
        finally:
            kill_group(node)
    finally:
        kill_group(graph)
    assert done.returncode == 0, done.stderr
    assert node.returncode == 0, node_err
    assert "whole run" in done.stdout, done.stdout
    return done, printed


def test_our_own_controller_started_by_hand_gives_the_ordinary_bag(tmp_path):
    require_ros()
    ordinary = wait_script(start_script("run_graph.py", "--duration", "1", "--swap", "0.5:altitude=tbc",
                                        "--bag", str(tmp_path / "ordinary"), "--quiet"), 180)
    assert ordinary.returncode == 0, ordinary.stderr

    def ros2_run(printed):   # `ros2 run hfv_control altitude_controller ARGS`: its console script
        ros2, run, package, executable, *rest = printed["ours"]
        assert (ros2, run, package, executable) == ("ros2", "run", "hfv_control", "altitude_controller")
        return [str(INSTALLED / executable), *rest]

    done, printed = _external(tmp_path, "external", ros2_run, "--duration", "1", "--swap", "0.5:altitude=tbc")
    assert "-p exit_when_done:=true" in " ".join(printed["params"])
    a, b = by_step(tmp_path / "external"), by_step(tmp_path / "ordinary")
    assert max(a["/hfv/state"]) == 100
    assert differences(a, b) == []
    assert [(e["step"], e["to_law"]) for e in a["switch"]] == [(50, "tbc")]


def test_an_rclpy_only_controller_flies_to_the_end(tmp_path):
    require_ros()
    source = EXAMPLE.read_text()
    imports = {line.split()[1].split(".")[0] for line in source.splitlines() if line.startswith(("import ", "from "))}
    assert imports == {"rclpy", "hfv_msgs"} and len(source.splitlines()) < 100
    done, _ = _external(tmp_path, "example", lambda printed: [sys.executable, str(EXAMPLE), "--ros-args",
                                                               "-p", "rate:=100.0", "-p", "duration:=6.0"],
                        "--duration", "6")
    a = by_step(tmp_path / "example")
    cmd = a["/hfv/altitude/command"]
    assert sorted(cmd) == list(range(600)) and {c["law"] for c in cmd.values()} == {"example_pid"}
    assert {c["law"] for c in a["/hfv/velocity/command"].values()} == {"hb"}
    assert max(a["/hfv/state"]) == 600
    assert "bounded: yes" in done.stdout and "rejected commands none" in done.stdout
    h = [abs(s["altitude"] - a["/hfv/reference"][k]["altitude"]) for k, s in a["/hfv/state"].items()]
    assert max(h) < 5.0   # ft: the climb has just begun at 5 s


def test_no_external_node_is_a_clear_timeout(tmp_path):
    require_ros()
    run = wait_script(start_script("run_graph.py", "--external", "both", "--duration", "1", "--no-record",
                                   "--external-timeout", "2", "--quiet"), 120)
    assert run.returncode == 1
    assert ("run_graph: the external velocity and altitude controllers did not match within 2 s (--external-timeout)"
            in run.stderr)
    assert "Start a node named velocity_controller and altitude_controller in ROS domain" in run.stderr
    assert run.stdout.count("must (hfv_runtime.contract.external_controller)") == 2


def test_the_printed_contract_is_the_one_the_nodes_use():
    from rclpy.qos import DurabilityPolicy

    from hfv_runtime import node_runtime as rt
    from hfv_runtime.contract import external_controller

    lock, real = external_controller("velocity", 500, 100.0, 0.0), external_controller("velocity", 500, 100.0, 0.5)
    assert lock[0].startswith("node name: velocity_controller")
    assert "subscribe /hfv/state [hfv_msgs/msg/State] with RELIABLE, VOLATILE, KEEP_LAST 10000" in lock[1]
    assert rt.LIVE_QOS.durability == DurabilityPolicy.VOLATILE and rt.LIVE_QOS.depth == 10000
    assert "for each state k < 500" in lock[4] and "throttle = your value" in lock[4]
    assert lock[3] == "publish /hfv/velocity/command [hfv_msgs/msg/VelocityCommand] with RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 10000"
    assert real[3].endswith(", deadline <= 0.5 s, liveliness AUTOMATIC with a lease <= 0.5 s")
    assert lock[5].startswith("lockstep:") and real[5].startswith("realtime: at 100 Hz")


def test_the_plants_watchdog_and_fallback_take_an_external_node_that_dies(tmp_path):
    """The example killed as soon as the graph flies: the plant's lockstep watchdog finds the channel
    silent and, with --on-fault fallback, flies it to the end (exit 4), as for our own controller."""
    require_ros()
    graph = start_script("run_graph.py", "--external", "altitude", "--on-fault", "fallback", "--duration", "10",
                         "--bag", str(tmp_path / "fallen"))
    try:
        printed = _printed(graph)
        node = subprocess.Popen([sys.executable, str(EXAMPLE), "--ros-args", "-p", "rate:=100.0", "-p", "duration:=10.0"],
                                env=dict(os.environ, **printed["env"]), stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            for line in graph.stderr:
                if "matched their peers" in line:
                    node.kill()
                    break
            done = wait_script(graph, 180)
        finally:
            kill_group(node)
    finally:
        kill_group(graph)
    assert done.returncode == 4, done.stderr
    a = by_step(tmp_path / "fallen")
    laws = [a["/hfv/altitude/command"][k]["law"] for k in range(1000)]
    first = laws.index("fallback")
    assert set(laws[:first]) <= {"example_pid"} and set(laws[first:]) == {"fallback"}
    assert max(a["/hfv/state"]) == 1000 and "bounded: yes" in done.stdout
