"""The recorder node over real DDS: one publisher process, four recorder processes.

The recorders are stopped by SIGINT, SIGTERM, SIGKILL (then recovered) and by an
exception in a callback; every bag must be readable and hold what was published. A
recorder that lags far behind a burst loses nothing when it is stopped.
"""
import os
import threading
import signal
import shutil
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from ros.support import ros_missing

from hfv_tools import bag_io, recover

ROOT = Path(__file__).resolve().parents[1]
N_STEPS = 300


_MISSING = ros_missing()
pytestmark = pytest.mark.skipif(bool(_MISSING), reason=_MISSING)

PUBLISHER = textwrap.dedent("""
    import sys, time
    import rclpy
    from rclpy.qos import QoSProfile, HistoryPolicy, ReliabilityPolicy
    from hfv_msgs.msg import State, Reference, VelocityCommand, AltitudeCommand, Event
    from rosgraph_msgs.msg import Clock
    n, subscribers, pause = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
    rclpy.init()
    node = rclpy.create_node("fake_graph")
    qos = QoSProfile(history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE)
    types = {"/hfv/state": State, "/hfv/reference": Reference, "/hfv/velocity/command": VelocityCommand,
             "/hfv/altitude/command": AltitudeCommand, "/hfv/events": Event, "/clock": Clock}
    pubs = {t: node.create_publisher(c, t, 10 if t == "/clock" else qos) for t, c in types.items()}
    deadline = time.monotonic() + 20
    while any(p.get_subscription_count() < subscribers for p in pubs.values()):
        if time.monotonic() > deadline:
            sys.exit("subscribers did not match")
        time.sleep(0.02)
    sys.stdin.readline()  # "go": every recorder has matched us from its side too (HFV_READY)
    for k in range(n):
        sec, nanosec = divmod(k * 10_000_000, 10**9)
        for topic, cls in types.items():
            if topic == "/hfv/events" and k % 100:
                continue
            msg = cls()
            stamp = msg.clock if topic == "/clock" else msg.header.stamp
            stamp.sec, stamp.nanosec = sec, nanosec
            if topic != "/clock":
                msg.step = k
            if topic == "/hfv/state":
                msg.velocity = 7846.0 + k
            if topic == "/hfv/velocity/command":
                msg.law = "hb"
                msg.throttle = 0.001 * k
            pubs[topic].publish(msg)
        time.sleep(pause)
    print("sent", flush=True)
    for topic, pub in pubs.items():
        if topic != "/clock":
            pub.wait_for_all_acked(rclpy.duration.Duration(seconds=60))
    print("published", n, flush=True)
    node.destroy_node()
    rclpy.shutdown()
""")

LAGGING_RECORDER = textwrap.dedent("""
    import sys, time
    from hfv_runtime import node_runtime
    from hfv_tools import recorder_node

    class Stop(node_runtime.Stop):
        made = []

        def __init__(self):
            super().__init__()
            Stop.made.append(self)

    node_runtime.Stop = Stop
    original = recorder_node.BagWriter.write_raw

    def write_raw(self, topic, t_ns, cdr):
        while not Stop.made[0].requested:  # nothing is written before the stop request:
            time.sleep(0.005)              # the whole burst is still to be taken then
        time.sleep(0.001)                  # and slowly: longer than the former fixed 2 s drain
        original(self, topic, t_ns, cdr)

    recorder_node.BagWriter.write_raw = write_raw
    sys.exit(recorder_node.main(sys.argv[1:]))
""")

FAILING_RECORDER = textwrap.dedent("""
    import sys
    from hfv_tools import recorder_node
    original = recorder_node.BagWriter.write_raw
    def write_raw(self, topic, t_ns, cdr):
        if self.message_count >= 50:
            raise RuntimeError("injected failure in a callback")
        original(self, topic, t_ns, cdr)
    recorder_node.BagWriter.write_raw = write_raw
    sys.exit(recorder_node.main(sys.argv[1:]))
""")


def _env():
    """The recorder alone, with the range LOCALHOST (shared memory too: what it leaves in
    /dev/shm is checked), in a domain no participant here uses."""
    from hfv_bringup.domains import pick_domain

    env = dict(os.environ)
    env["ROS_DOMAIN_ID"] = str(pick_domain(None))
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env.pop("ROS_LOCALHOST_ONLY", None)
    paths = [str(ROOT / "src" / p) for p in ("hfv_tools", "hfv_plant", "hfv_control", "hfv_sim")]
    env["PYTHONPATH"] = os.pathsep.join(paths + [env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    return env


def _shm_of(pid: int) -> set:
    """Fast DDS shared-memory files a live process maps or holds open, with their companions
    (the `_el` lock file and the `sem.*_mutex` semaphore of each segment)."""
    names = set()
    try:
        with open(f"/proc/{pid}/maps") as maps:
            names |= {line.split(None, 5)[-1].strip() for line in maps if "/dev/shm/" in line}
        for fd in os.listdir(f"/proc/{pid}/fd"):
            try:
                names.add(os.readlink(f"/proc/{pid}/fd/{fd}"))
            except OSError:
                pass
    except OSError:
        pass
    files = set()
    for name in names:
        base = os.path.basename(name.replace(" (deleted)", ""))
        if name.startswith("/dev/shm/") and base.startswith("fastrtps_"):
            seg = base[:-3] if base.endswith("_el") else base
            files |= {f"/dev/shm/{seg}", f"/dev/shm/{seg}_el", f"/dev/shm/sem.{seg}_mutex"}
    return files


def _unlink_orphans(files: set) -> None:
    """Remove files our processes left, unless some live process still uses them."""
    in_use = set()
    for entry in os.listdir("/proc"):
        if entry.isdigit() and int(entry) != os.getpid():
            in_use |= _shm_of(int(entry)) & files
    for path in files - in_use:
        try:
            os.unlink(path)
        except OSError:
            pass


class Procs:
    """Processes of one test, always terminated; the Fast DDS shared memory they used and
    nobody maps any more (left by SIGKILL, and port segments Fast DDS keeps) is removed."""

    def __init__(self, env):
        self.env = env
        self.procs = []
        self.shm = set()

    def start(self, args):
        proc = subprocess.Popen([sys.executable, *args], env=self.env, stdin=subprocess.PIPE,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.procs.append(proc)
        return proc

    def signal(self, proc, signum):
        """Send a signal, noting the shared memory the process uses (to clean it up after)."""
        self.shm |= _shm_of(proc.pid)
        proc.send_signal(signum)

    def kill(self, proc):
        self.signal(proc, signal.SIGKILL)
        proc.wait(timeout=10)

    def stop_all(self):
        for proc in self.procs:
            if proc.poll() is None:
                self.signal(proc, signal.SIGTERM)
                try:
                    proc.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    self.kill(proc)
            for stream in (proc.stdin, proc.stdout, proc.stderr):
                try:
                    stream.close()
                except OSError:  # stdin of a process that has gone
                    pass
        _unlink_orphans(self.shm)


ALL_TOPICS = "['/hfv/state=1', '/hfv/reference=1', '/hfv/velocity/command=1', '/hfv/altitude/command=1', " \
             "'/hfv/events=1', '/clock=1']"


def _recorder_args(bag: Path, name: str, extra=()):
    return [*extra, "--ros-args", "-r", f"__node:={name}", "-p", f"bag_path:={bag}",
            "-p", "metadata_json:='{\"scenario\": \"dds\", \"laws\": {\"velocity\": \"hb\"}}'", "-p", "flush_period:=0.2",
            "-p", f"expect_publishers:={ALL_TOPICS}"]


def _line(stream, timeout: float) -> str:
    """The next line of a child's output, '' if none comes within timeout."""
    got = []
    reader = threading.Thread(target=lambda: got.append(stream.readline()), daemon=True)
    reader.start()
    reader.join(timeout)
    return got[0].strip() if got else ""


def _go(publisher, recorders: dict):
    """Once every recorder reports HFV_READY (it has matched the publisher), let it publish."""
    for name, proc in recorders.items():
        line = _line(proc.stdout, 30)
        assert line.startswith("HFV_READY recorder_"), f"{name}: {line!r}"
    publisher.stdin.write("go\n")
    publisher.stdin.flush()


def _wait_flushed(bag: Path, tmp: Path, n: int, timeout: float = 30.0) -> None:
    """Until the MCAP file of a live recording holds n states (flushed chunks), as recovery sees it."""
    deadline = time.monotonic() + timeout
    have = -1
    while time.monotonic() < deadline:
        out = tmp / f"probe{have + 1}"
        try:
            have = recover.recover(bag, out)["counts"].get("/hfv/state", 0)
        except bag_io.BagError:
            have = 0
        shutil.rmtree(out, ignore_errors=True)
        if have >= n:
            return
        time.sleep(0.2)
    raise AssertionError(f"{bag}: {have} of {n} states flushed after {timeout:g} s")


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """Run the four recorders against one publisher; the bags and the recorders' outputs."""
    tmp = tmp_path_factory.mktemp("rec")
    procs = Procs(_env())
    bags = {how: tmp / how for how in ("sigint", "sigterm", "sigkill", "exception")}
    try:
        recorders = {how: procs.start(["-m", "hfv_tools.recorder_node", *_recorder_args(bag, f"recorder_{how}")])
                     for how, bag in bags.items() if how != "exception"}
        recorders["exception"] = procs.start(["-c", FAILING_RECORDER, *_recorder_args(bags["exception"],
                                                                                       "recorder_exception")])
        publisher = procs.start(["-c", PUBLISHER, str(N_STEPS), "4", "0.001"])
        _go(publisher, recorders)
        out, err = publisher.communicate(timeout=60)
        assert publisher.returncode == 0, err
        _wait_flushed(bags["sigkill"], tmp, N_STEPS)
        procs.kill(recorders["sigkill"])
        procs.signal(recorders["sigint"], signal.SIGINT)
        procs.signal(recorders["sigterm"], signal.SIGTERM)
        outputs = {}
        for how in ("sigint", "sigterm", "exception"):
            out, err = recorders[how].communicate(timeout=30)
            outputs[how] = (recorders[how].returncode, out, err)
        yield bags, outputs
    finally:
        procs.stop_all()


def _check_complete(bag: Path, n: int):
    with bag_io.open_bag(bag) as reader:
        assert reader.metadata["scenario"] == "dds"
        for topic in ("/hfv/state", "/hfv/reference", "/hfv/velocity/command", "/hfv/altitude/command"):
            assert reader.counts[topic] == n, topic
        assert reader.counts["/hfv/events"] == (n + 99) // 100
        assert 0.5 * n <= reader.counts["/clock"] <= n  # best effort, as /clock usually is: a loaded machine drops some
        states = [(t, msg) for _, t, msg in reader.messages(["/hfv/state"])]
        assert [m.step for _, m in states] == list(range(n))
        assert all(t == m.step * 10_000_000 == bag_io.stamp_ns(m) for t, m in states)
        assert [m.velocity for _, m in states] == [7846.0 + k for k in range(n)]
        commands = [m for _, _, m in reader.messages(["/hfv/velocity/command"])]
        assert commands[-1].law == "hb" and commands[-1].throttle == pytest.approx(0.001 * (n - 1))


@pytest.mark.parametrize("how", ["sigint", "sigterm"])
def test_signal_closes_bag(recorded, how):
    bags, outputs = recorded
    code, out, err = outputs[how]
    assert code == 0, err
    assert f"messages in {bags[how]}" in out and f"/hfv/state {N_STEPS}," in out  # the exit report
    assert (bags[how] / "metadata.yaml").exists()
    _check_complete(bags[how], N_STEPS)


def test_sigkill_then_recover(recorded, tmp_path):
    bags, _ = recorded
    assert not (bags["sigkill"] / "metadata.yaml").exists()
    out = tmp_path / "recovered"
    recover.recover(bags["sigkill"], out)
    _check_complete(out, N_STEPS)


def test_exception_in_callback_closes_bag(recorded):
    bags, outputs = recorded
    code, out, err = outputs["exception"]
    assert code == 1
    assert "injected failure" in err and "Traceback" not in err
    with bag_io.open_bag(bags["exception"]) as reader:
        assert reader.message_count == 50
        assert len(list(reader.messages())) == 50


def test_a_lagging_recorder_loses_nothing_when_stopped(tmp_path):
    """Nothing is written before SIGINT and each message then takes over a millisecond: the
    whole burst is drained after the stop request, however long that takes."""
    procs = Procs(_env())
    bag = tmp_path / "lag"
    n = 600
    try:
        recorder = procs.start(["-c", LAGGING_RECORDER, *_recorder_args(bag, "recorder_lag")])
        publisher = procs.start(["-c", PUBLISHER, str(n), "1", "0"])
        _go(publisher, {"lag": recorder})
        assert _line(publisher.stdout, 60) == "sent"
        procs.signal(recorder, signal.SIGINT)
        out, err = publisher.communicate(timeout=90)
        assert publisher.returncode == 0, err
        out, err = recorder.communicate(timeout=90)
    finally:
        procs.stop_all()
    assert recorder.returncode == 0, err
    with bag_io.open_bag(bag) as reader:
        total = reader.message_count
        for topic in ("/hfv/state", "/hfv/reference", "/hfv/velocity/command", "/hfv/altitude/command"):
            assert [m.step for _, _, m in reader.messages([topic])] == list(range(n)), topic
        assert reader.counts["/hfv/events"] == n // 100
    # all but the first, whose write was held until the request: the whole burst was drained
    assert f"{total - 1} taken after the stop request" in out
