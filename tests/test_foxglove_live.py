"""run_graph.py --foxglove: a client speaking the Foxglove WebSocket protocol sees the run
the bag recorded (decoded with the schemas the server advertises), its derived signals equal
state minus reference computed here from the bag, and a client that stalls does not hold
up the graph."""
import re
import socket

import pytest

from ros.graph_support import domain_of, kill_group, processes_in_domain, run_script, start_script, wait_script
from ros.support import require_ros

URL = re.compile(r"Foxglove: open connection (ws://\S+)")


def _bag(bag) -> dict:
    from hfv_tools.bag_io import open_bag

    out = {}
    with open_bag(bag) as b:
        for topic, _, msg in b.messages():
            out.setdefault(topic, {})[getattr(msg, "step", None)] = msg
    return out


def _start(tmp_path, *args):
    """run_graph with --foxglove on any free port; returns (process, domain, server url)."""
    proc = start_script("run_graph.py", "--foxglove", "0", "--bag", str(tmp_path / "bag"), "--quiet", *args)
    domain = domain_of(proc.stdout.readline())
    for line in proc.stdout:
        m = URL.search(line)
        if m:
            return proc, domain, m.group(1)
    kill_group(proc)
    pytest.fail(f"run_graph printed no Foxglove address:\n{proc.stderr.read()}")


def _fields(msg) -> dict:
    """Every top-level field but the header, whatever decoder produced ``msg``."""
    names = [n for n in getattr(msg, "__slots__", None) or vars(msg) if n.lstrip("_") != "header"]
    return {n.lstrip("_"): getattr(msg, n) for n in names}


def _receive(client, derived: str) -> dict:
    """Check the advertised channels, subscribe to the state and the tracking error, and
    collect (log time, decoded message) of each until the server closes the connection."""
    from hfv_tools.bag_io import TOPICS

    channels = client.wait_advertised(list(TOPICS) + [derived])
    for topic, msgtype in TOPICS.items():  # as foxglove_bridge advertises ROS 2 topics
        ch = channels[topic]
        assert (ch["encoding"], ch["schemaEncoding"], ch["schemaName"]) == ("cdr", "ros2msg", msgtype), ch
    assert "MSG: std_msgs/Header" in channels["/hfv/state"]["schema"]  # dependencies appended
    client.subscribe(["/hfv/state", derived])  # the graph starts flying now (--foxglove-wait)
    decode = {topic: client.decoder(topic) for topic in ("/hfv/state", derived)}
    got = {"/hfv/state": [], derived: [], "time": []}
    for topic, log_time, payload in client.messages():  # until the bridge stops with the graph
        got[topic].append((log_time, decode[topic](payload) if topic in decode else None))
    return got


def test_a_client_decodes_the_states_the_bag_recorded_with_the_advertised_schemas(tmp_path):
    require_ros()
    from hfv_tools.bag_io import fields_of
    from ros.foxglove_client import FoxgloveClient

    derived = "/hfv/derived/tracking_error"
    proc, domain, url = _start(tmp_path, "--duration", "3", "--foxglove-wait")
    try:
        with FoxgloveClient(url) as client:
            got = _receive(client, derived)
        res = wait_script(proc, timeout=90)
    finally:
        kill_group(proc)
    assert res.returncode == 0, res.stderr
    assert processes_in_domain(domain) == []
    bag = _bag(tmp_path / "bag")
    states, refs = bag["/hfv/state"], bag["/hfv/reference"]
    assert len(states) == 301
    received = got["/hfv/state"]
    # reliable to the bridge: every state from the first one its subscription got (the
    # plant's writer may match it a few steps after the bridge saw the writer), in order,
    # each equal to the bag's state of its step in every field, logged at its sim time
    steps = [m.step for _, m in received]
    assert steps == list(range(steps[0], 301)) and steps[0] <= 30, steps[:40]
    for log_time, msg in received:
        want = states[msg.step]
        assert _fields(msg) == {n: getattr(want, n) for n in _fields(msg)}, msg.step
        assert log_time == msg.step * 10_000_000 == msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
    assert set(_fields(received[0][1])) == {n for n, _ in fields_of("hfv_msgs/msg/State")} - {"header"}
    errors = got[derived]
    assert sorted(e["step"] for _, e in errors) == steps
    for _, e in errors:  # state minus reference at the same step, from the bag
        k = e["step"]
        assert e["velocity_error"] == states[k].velocity - refs[k].velocity
        assert e["altitude_error"] == states[k].altitude - refs[k].altitude
    assert got["time"] and max(t for t, _ in got["time"]) <= 3 * 10**9  # the server's clock is the sim time


def test_a_client_that_stalls_does_not_hold_up_the_graph(tmp_path):
    """It subscribes to everything and never reads: the server drops its oldest messages."""
    require_ros()
    from ros.foxglove_client import FoxgloveClient

    proc, domain, url = _start(tmp_path, "--duration", "30", "--foxglove-wait")
    try:
        with FoxgloveClient(url) as client:
            client.subscribe(list(client.wait_advertised(["/hfv/state"])))  # and never reads again
            res = wait_script(proc, timeout=120)
    finally:
        kill_group(proc)
    assert res.returncode == 0, res.stderr
    assert processes_in_domain(domain) == []
    assert len(_bag(tmp_path / "bag")["/hfv/state"]) == 3001


def test_a_port_in_use_is_refused_before_anything_starts(tmp_path):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        res = run_script("run_graph.py", "--foxglove", str(port), "--bag", str(tmp_path / "b"), timeout=30)
    assert res.returncode == 2
    assert f"cannot serve on 127.0.0.1:{port}" in res.stderr
    assert not (tmp_path / "b").exists()


def test_foxglove_wait_needs_foxglove(tmp_path):
    res = run_script("run_graph.py", "--foxglove-wait", "--bag", str(tmp_path / "b"), timeout=30)
    assert res.returncode == 2 and "--foxglove-wait needs --foxglove" in res.stderr


def test_replay_serves_a_recorded_bag_with_the_derived_signals(tmp_path):
    require_ros()
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    from hfv_tools.sim_bag import write_bag
    from ros.foxglove_client import FoxgloveClient
    from ros.support import ros_env

    write_bag(simulate(load_scenario(), duration=1.0), str(tmp_path / "sim"))
    proc = start_script("replay_bag.py", str(tmp_path / "sim"), "--rate", "4", "--foxglove", "0", "--foxglove-wait",
                        env=ros_env())
    try:
        url = next(URL.search(line).group(1) for line in proc.stdout if URL.search(line))
        with FoxgloveClient(url) as client:
            got = _receive(client, "/hfv/derived/tracking_error")
        res = wait_script(proc, timeout=60)
    finally:
        kill_group(proc)
    assert res.returncode == 0, res.stderr
    assert "replayed /hfv/state 101" in res.stdout
    bag = _bag(tmp_path / "sim")
    states, refs = bag["/hfv/state"], bag["/hfv/reference"]
    assert [m.step for _, m in got["/hfv/state"]] == list(range(101))  # reliable: every one, in order
    for _, msg in got["/hfv/state"]:
        assert _fields(msg) == {n: getattr(states[msg.step], n) for n in _fields(msg)}
    assert [(e["step"], e["velocity_error"], e["altitude_error"]) for _, e in got["/hfv/derived/tracking_error"]] == [
        (k, states[k].velocity - refs[k].velocity, states[k].altitude - refs[k].altitude) for k in range(101)]


def test_the_bridge_subscribes_only_to_what_the_watched_channels_need():
    require_ros()
    from hfv_tools.foxglove_bridge_node import ros_topics_for

    assert ros_topics_for(set()) == set()  # no client: no reader added to the graph
    assert ros_topics_for({"/hfv/derived/tracking_error"}) == {"/hfv/state", "/hfv/reference", "/clock"}
    assert ros_topics_for({"/hfv/derived/adaptive_estimate", "/hfv/events"}) == {
        "/hfv/velocity/command", "/hfv/altitude/command", "/hfv/events", "/hfv/reference", "/clock"}
