"""replay: the publishing schedule, a replay received over real DDS by another process, and
--rerun of the recording's own laws (reproduces the commands) on a simulator bag."""
import importlib.util
import json
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from ros.support import ros_env, ros_missing

from hfv_bringup import replay
from hfv_tools import bag_io, synthetic

ROOT = Path(__file__).resolve().parents[1]


def _simulator_missing() -> str:
    try:
        if importlib.util.find_spec("hfv_sim.simulator") is None:
            return "hfv_sim.simulator does not exist yet (the controllers' offline simulator)"
    except ImportError as err:
        return f"hfv_control cannot be imported: {err}"
    return ""


@pytest.fixture(scope="module")
def small_bag(tmp_path_factory):
    path = tmp_path_factory.mktemp("replay") / "run"
    synthetic.write_run(path, 2.0, t_u=1.0, swap_at=1.0)
    return path


def test_schedule_in_time_order(small_bag, tmp_path):
    with bag_io.open_bag(small_bag) as bag:
        items = list(replay.schedule(bag, rate=4.0))
        expected = [(topic, t) for topic, t, _ in bag.raw()]
    assert [due for due, _, _ in items] == sorted(due for due, _, _ in items)
    assert items[-1][0] == pytest.approx(2.0 / 4.0)
    assert len(items) == len(expected)
    # a bag without /clock gets one /clock per distinct stamp
    with bag_io.BagWriter(tmp_path / "noclock", {}) as writer:
        for k in range(5):
            writer.write("/hfv/state", k * 10_000_000, {"step": k})
            writer.write("/hfv/reference", k * 10_000_000, {"step": k})
    with bag_io.open_bag(tmp_path / "noclock") as bag:
        items = list(replay.schedule(bag, rate=1.0))
    clocks = [bag_io.typestore().deserialize_cdr(d, "rosgraph_msgs/msg/Clock") for _, t, d in items if t == "/clock"]
    assert [c.clock.nanosec for c in clocks] == [k * 10_000_000 for k in range(5)]
    assert len(items) == 15 and items[0][1] == "/clock"


SUBSCRIBER = textwrap.dedent("""
    import json, sys, time
    import rclpy
    from rclpy.qos import QoSProfile, HistoryPolicy, ReliabilityPolicy
    from rclpy.executors import SingleThreadedExecutor
    from hfv_tools.bag_io import TOPICS, cdr_stamp_ns
    from hfv_tools.recorder_node import message_class
    expected = int(sys.argv[1])
    rclpy.init()
    node = rclpy.create_node("replay_listener")
    qos = QoSProfile(history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE)
    got = []
    def callback(topic):
        return lambda data: got.append((topic, cdr_stamp_ns(data), time.monotonic()))
    subs = [node.create_subscription(message_class(m), t, callback(t), qos, raw=True) for t, m in TOPICS.items()]
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    print("ready", flush=True)
    deadline = time.monotonic() + 30
    while len(got) < expected and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    print(json.dumps(got), flush=True)
    node.destroy_node()
    rclpy.shutdown()
""")


@pytest.mark.skipif(bool(ros_missing()), reason=ros_missing() or "-")
def test_replay_received_by_another_process(small_bag):
    env = ros_env()
    with bag_io.open_bag(small_bag) as bag:
        expected = [(topic, t) for topic, t, _ in bag.raw()]
    listener = subprocess.Popen([sys.executable, "-c", SUBSCRIBER, str(len(expected))], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert listener.stdout.readline().strip() == "ready"
        player = subprocess.run([sys.executable, str(ROOT / "scripts" / "replay_bag.py"), str(small_bag),
                                 "--rate", "5", "--wait-subscribers", "1"], env=env, capture_output=True,
                                text=True, timeout=60)
        assert player.returncode == 0, player.stderr
        assert player.stdout.startswith("replayed ")
        out, err = listener.communicate(timeout=40)
    finally:
        if listener.poll() is None:
            listener.send_signal(signal.SIGKILL)
            listener.wait(timeout=10)
    got = json.loads(out.strip().splitlines()[-1])
    for topic in bag_io.TOPICS:
        sent = [t for tp, t in expected if tp == topic]
        received = [t for tp, t, _ in got if tp == topic]
        assert received == sent, topic  # every message, in order, with its stamp
    # paced, not a burst: 2 s of bag at 5x take at least 0.4 s to send (how much longer a
    # loaded machine takes is not behaviour; the schedule itself is tested above)
    states = [wall for tp, _, wall in got if tp == "/hfv/state"]
    assert states[-1] - states[0] > 0.5 * 0.4


@pytest.fixture(scope="module")
def sim_bags(tmp_path_factory):
    missing = _simulator_missing()
    if missing:
        pytest.skip(missing)
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    from hfv_tools.sim_bag import write_bag

    tmp = tmp_path_factory.mktemp("sim")
    scenario = load_scenario()
    write_bag(simulate(scenario, duration=2.0, swaps=[(1.0, "velocity", "tbc")]), str(tmp / "swap"))
    # the same run with one recorded throttle command off by 1e-6: a regression to detect
    with bag_io.open_bag(tmp / "swap") as bag, bag_io.BagWriter(tmp / "tampered", bag.metadata) as out:
        for topic, t_ns, msg in bag.messages():
            if topic == "/hfv/velocity/command" and msg.step == 50:
                msg.throttle += 1e-6
            out.write_raw(topic, t_ns, bytes(bag.store.serialize_cdr(msg, bag_io.TOPICS[topic])))
    return tmp


def test_rerun_reproduces_recorded_commands(sim_bags, capsys):
    for channel, law in (("velocity", "hb"), ("velocity", "tbc"), ("altitude", "hb")):
        result = replay.rerun(sim_bags / "swap", channel, law)
        assert result["passed"] and result["compared"] > 50, replay.format_rerun(result)
        assert result["max_abs_diff"] <= 1e-12
    assert replay.main([str(sim_bags / "swap"), "--rerun", "velocity=hb"]) == 0
    assert "PASS" in capsys.readouterr().out


def test_rerun_detects_a_regression(sim_bags, capsys):
    assert replay.main([str(sim_bags / "tampered"), "--rerun", "velocity=hb"]) == 1
    out = capsys.readouterr().out
    assert "FAIL" in out and "(step 50:" in out and "1.000e-06" in out
    assert replay.main([str(sim_bags / "tampered"), "--rerun", "altitude=tbc"]) == 0  # never used: no verdict
    assert "no verdict" in capsys.readouterr().out
    assert replay.main([str(sim_bags / "tampered"), "--rerun", "velocity=nope"]) == 2
    assert replay.main([str(sim_bags / "tampered"), "--rerun", "pitch=hb"]) == 2
    assert "unknown" in capsys.readouterr().err


def test_bad_bag_exit_2(tmp_path, capsys):
    assert replay.main([str(tmp_path / "absent"), "--rerun", "velocity=hb"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and "Traceback" not in err
