"""scripts/echo.py against a running graph: a state as YAML, equal to the one the bag recorded."""
import signal

import yaml

from ros.graph_support import domain_of, kill_group, run_script, start_script, wait_script
from ros.support import require_ros


def test_echo_once_prints_a_state_of_the_running_graph_as_the_bag_recorded_it(tmp_path, own_registry):
    require_ros()
    from hfv_tools.bag_io import fields_of, open_bag

    bag = tmp_path / "bag"
    graph = start_script("run_graph.py", "--realtime", "--duration", "60", "--bag", str(bag))
    try:
        domain_of(graph.stdout.readline())
        for line in graph.stderr:  # flying
            if "matched their peers" in line:
                break
        res = run_script("echo.py", "/hfv/state", "--once", timeout=60)
        graph.send_signal(signal.SIGINT)
        done = wait_script(graph, timeout=60)
    finally:
        kill_group(graph)
    assert res.returncode == 0, res.stderr
    text, sep, rest = res.stdout.partition("---\n")
    assert sep and rest == ""  # one YAML document, closed by ---
    echoed = yaml.safe_load(text)
    assert list(echoed) == [name for name, _ in fields_of("hfv_msgs/msg/State")]  # the .msg order
    assert set(echoed["header"]) == {"stamp", "frame_id"}
    assert done.returncode == 130, done.stderr
    with open_bag(bag) as b:
        recorded = {m.step: m for _, _, m in b.messages(["/hfv/state"])}
    want = recorded[echoed["step"]]
    assert {k: v for k, v in echoed.items() if k != "header"} == {
        k: getattr(want, k) for k in echoed if k != "header"}
    assert echoed["header"]["stamp"] == {"sec": want.header.stamp.sec, "nanosec": want.header.stamp.nanosec}


def test_echo_refuses_a_topic_outside_the_contract():
    res = run_script("echo.py", "/hfv/nosuch", "--once", timeout=60)
    assert res.returncode == 2 and "invalid choice" in res.stderr


def test_echo_without_a_graph_says_so(tmp_path):
    require_ros()
    res = run_script("echo.py", "/hfv/state", "--once", "--domain", "231", "--timeout", "2", timeout=60)
    assert res.returncode == 1 and "no message on /hfv/state within 2 s (domain 231" in res.stderr
