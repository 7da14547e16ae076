"""The graph's child processes: start, the stdout protocol, signal escalation, clean-up.

Each child runs in its own process group and dies with the supervisor (PR_SET_PDEATHSIG);
``stop_groups`` sends SIGINT, then SIGTERM, then SIGKILL to a group that ignores them, as
ros2/launch escalates; Fast DDS shared-memory files of killed children are removed.
"""
from __future__ import annotations

import collections
import ctypes
import os
import signal
import subprocess
import threading
import time
from pathlib import Path

from .domains import REPO, port_files

#: Packages whose sources a checkout's children import (composed mode needs hfv_bringup).
SOURCE_PACKAGES = ("hfv_tools", "hfv_plant", "hfv_control", "hfv_sim", "hfv_bringup")
#: Seconds a child has after SIGINT (then after SIGTERM) before the next signal, when the
#: run is interrupted or a node failed.
STOP_GRACE = {"SIGINT": 10.0, "SIGTERM": 3.0}
#: After SIGINT at the end of a completed run: the reference and the controllers wait until
#: the recorder has acknowledged their data (node_runtime.ACK_TIMEOUT, 60 s), and the
#: recorder drains until they are gone; under load it can lag thousands of messages.
END_GRACE = 90.0
TAIL_LINES = 25
#: Fast DDS profile for the graph's processes (unless the user has set one). With the
#: defaults, peers that missed each other's five initial announcements (100 ms apart) only
#: met at the next 3 s announcement (a start-up of seconds); 30 announcements and a 1 s
#: period make it shorter (docs/graph.md). Writers' heartbeats every 50 ms (default 3 s) let
#: a finished node's wait_for_all_acked return in milliseconds, not seconds. A lease of 2 s
#: (default 20 s; announced every 0.5 s): the endpoints of a node that was killed are dropped
#: by its peers within 2 s, so that their reliable writers stop waiting for its
#: acknowledgements and the recorder for its publishers (a stop after a SIGKILLed
#: controller took 33 s with the default, 2.5 s with this: tests/faults).
#:
#: UDPv4 on 127.0.0.1 only, no shared memory: with Fast DDS 2.14's shared-memory transport a
#: process SIGKILLed at the wrong instant can leave a peer's port unusable (eProsima/
#: Fast-DDS#5469: killing one subscriber with kill -9 affects the others). In the fault tests
#: about 1 run in 15 stalled so: after the recorder's kill a controller received nothing more
#: and the lockstep watchdog ended the run; after a controller's kill the other controller
#: went silent for good; or a restarted recorder missed data. Over UDP a dead process's port
#: only drops datagrams. Cost for the graph: none measurable (docs/graph.md). The rest is
#: what ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST sets up (rmw_fastrtps: unicast discovery of
#: 32 participant ids on 127.0.0.1, no multicast); rmw_fastrtps adds shared memory under
#: LOCALHOST whatever a profile says, so the children run with the range SYSTEM_DEFAULT and
#: this profile, and reach only this machine all the same (child_env).
_LOCALHOST = "<locator><udpv4><address>127.0.0.1</address></udpv4></locator>"
FASTDDS_PROFILE = f"""<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>hfv_udp</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="hfv_graph_participant" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <initialAnnouncements>
              <count>30</count>
              <period><sec>0</sec><nanosec>100000000</nanosec></period>
            </initialAnnouncements>
            <leaseDuration><sec>2</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>{_LOCALHOST}</metatrafficUnicastLocatorList>
          <initialPeersList>{_LOCALHOST}</initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>{_LOCALHOST}</defaultUnicastLocatorList>
        <userTransports><transport_id>hfv_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
    <data_writer profile_name="hfv_graph_writer" is_default_profile="true">
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
  </profiles>
</dds>
"""
PROFILE_VARS = ("FASTRTPS_DEFAULT_PROFILES_FILE", "FASTDDS_DEFAULT_PROFILES_FILE")

_PR_SET_PDEATHSIG = 1


def _child_setup():
    """In the child: die with run_graph even if it is SIGKILLed (no orphans)."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
    except Exception:
        pass


def child_env(domain: int, workdir: Path) -> dict:
    """The children's environment: the run's domain, only this machine (FASTDDS_PROFILE, or
    the range LOCALHOST with the user's own profile file), unbuffered, the checkout's sources."""
    env = dict(os.environ)
    env["ROS_DOMAIN_ID"] = str(domain)
    ours = not any(env.get(v) for v in PROFILE_VARS)
    if ours:
        profile = workdir / "fastdds.xml"
        profile.write_text(FASTDDS_PROFILE)
        env[PROFILE_VARS[0]] = str(profile)
    # our profile keeps the nodes on 127.0.0.1 itself (LOCALHOST would add shared memory)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "SYSTEM_DEFAULT" if ours else "LOCALHOST"
    env.pop("ROS_LOCALHOST_ONLY", None)
    env["PYTHONUNBUFFERED"] = "1"
    src = [str(REPO / "src" / pkg) for pkg in SOURCE_PACKAGES] if REPO is not None else []
    env["PYTHONPATH"] = os.pathsep.join(src + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    return env


class Child:
    """One process of the graph: its own process group, stdout protocol, stderr tail."""

    def __init__(self, name: str, cmd: list, env: dict, on_line):
        self.name = name
        self.proc = subprocess.Popen(cmd, env=env, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True, bufsize=1,
                                     start_new_session=True, preexec_fn=_child_setup)
        self.pid = self.proc.pid
        self.stderr_tail = collections.deque(maxlen=TAIL_LINES)
        self.shm = set()
        self.signalled = None
        #: every signal run_graph sent it (by name): a death by another one is a crash
        self.sent = set()
        #: printed HFV_FINISHED: its data is acknowledged, only its teardown is left
        self.finished = False
        self._threads = [threading.Thread(target=self._read, args=(self.proc.stdout, on_line), daemon=True),
                         threading.Thread(target=self._read_err, daemon=True)]
        for t in self._threads:
            t.start()

    def _read(self, stream, on_line):
        for line in stream:
            on_line(self, line.rstrip("\n"))

    def _read_err(self):
        for line in self.proc.stderr:
            self.stderr_tail.append(line.rstrip("\n"))

    def send_and_close(self, text: str):
        """One line on the child's stdin, then EOF (a thread blocked reading stdin would hold
        up the child's interpreter exit)."""
        try:
            self.proc.stdin.write(text + "\n")
            self.proc.stdin.close()
        except (BrokenPipeError, ValueError, OSError):
            pass

    def alive(self) -> bool:
        return self.proc.poll() is None

    def teardown_timed_out(self) -> bool:
        """Ended by node_runtime.guard_teardown's SIGALRM after its data was acknowledged."""
        return self.finished and self.proc.poll() == -signal.SIGALRM

    def crashed(self) -> bool:
        """Ended by a signal run_graph did not send it (SIGSEGV, SIGABRT...), not the teardown's
        alarm: a crash, even after run_graph asked it to stop (its SIGINT)."""
        rc = self.proc.poll()
        return (rc is not None and rc < 0 and signal.Signals(-rc).name not in self.sent
                and not self.teardown_timed_out())

    def signal(self, sig: int):
        """``sig`` to the child's process group, then SIGCONT: a stopped child (SIGSTOP, a
        debugger let go) handles it at once instead of after the grace period."""
        if self.alive():
            self.signalled = self.signalled or signal.Signals(sig).name
            self.sent.add(signal.Signals(sig).name)
            try:
                os.killpg(self.pid, sig)
                os.killpg(self.pid, signal.SIGCONT)
            except ProcessLookupError:
                pass

    def remember_shm(self):
        """Fast DDS files this process has open or mapped, to remove them if it must be killed."""
        names = set()
        try:
            for line in Path(f"/proc/{self.pid}/maps").read_text().splitlines():
                if "/dev/shm/fastrtps_" in line or "/dev/shm/sem.fastrtps_" in line:
                    names.add(line.split(None, 5)[-1])
            for fd in Path(f"/proc/{self.pid}/fd").iterdir():
                target = os.readlink(fd)
                if target.startswith(("/dev/shm/fastrtps_", "/dev/shm/sem.fastrtps_")):
                    names.add(target)
        except OSError:
            pass
        self.shm |= {n.replace(" (deleted)", "") for n in names}

    def wait_threads(self, timeout: float = 2.0):
        for t in self._threads:
            t.join(timeout)

    def cpu_seconds(self) -> float | None:
        """User + system CPU time used so far (from /proc), None once it has exited."""
        try:
            fields = Path(f"/proc/{self.pid}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            return None
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def tail(self) -> str:
        return "\n".join(f"    {line}" for line in self.stderr_tail) or "    (no output on stderr)"


def describe_exit(c: Child) -> str:
    """How a child ended, for a line naming it: 'killed by SIGKILL', 'exit 1', ..."""
    rc = c.proc.returncode
    if c.crashed():
        return f"killed by {signal.Signals(-rc).name}" + (f" after run_graph's {c.signalled}" if c.signalled else "")
    return (f"had to be stopped with {c.signalled}" if c.signalled is not None
            else f"killed by {signal.Signals(-rc).name}" if rc is not None and rc < 0 else f"exit {rc}")


def remove_shm_of(children: list, domain: int | None = None) -> list:
    """Delete the Fast DDS /dev/shm files of killed children that no live process still uses,
    and (with ``domain``) the port files of the run's domain no live process uses: a killed
    child may have opened a peer's port after its files were noted."""
    candidates = set().union(*(c.shm for c in children)) if children else set()
    if children and domain is not None:
        candidates |= {path for path, d in port_files().items() if d == domain}
    if not candidates:
        return []
    in_use = set()
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            text = (proc / "maps").read_text()
        except OSError:
            continue
        in_use |= {n for n in candidates if n in text}
    removed = []
    for name in sorted(candidates - in_use):
        lock = name + "_el" if "/sem." not in name and not name.endswith("_el") else None
        for path in (name, lock) if lock else (name,):
            try:
                os.unlink(path)
                removed.append(path)
            except OSError:
                pass
    return removed


def stop_groups(children: list, names_in_order: list, grace: float) -> None:
    """SIGINT each group of children, waiting between; SIGTERM, SIGKILL if one ignores it."""
    for group in names_in_order:
        procs = [c for c in children if c.name in group and c.alive()]
        for sig, wait in ((signal.SIGINT, grace), (signal.SIGTERM, STOP_GRACE["SIGTERM"]), (signal.SIGKILL, 5.0)):
            procs = [c for c in procs if c.alive()]
            if not procs:
                break
            for c in procs:
                if sig == signal.SIGKILL:
                    c.remember_shm()
                c.signal(sig)
            deadline = time.monotonic() + wait
            while time.monotonic() < deadline and any(c.alive() for c in procs):
                time.sleep(0.02)
    for c in children:
        if any(c.name in group for group in names_in_order):
            try:
                c.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                pass
            c.wait_threads()
