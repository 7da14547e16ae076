"""Fault injection against the real graph: run_graph.py as a subprocess, a child killed by
a chosen signal at a chosen sim time, then the aftermath checked.

Everything waits on events (a line of run_graph, a line of the /clock watcher, a process
exit), never on fixed sleeps; every wait has a generous bound so that a hung graph fails
the test instead of hanging the suite. The pieces:

* ``Graph(tmp, *args)``: starts ``scripts/run_graph.py --bag tmp/bag *args``; its stdout and
  stderr are read by threads, ``wait_line`` blocks until a line matches.
* ``node_pid(name)``: the pid of a child, found by its domain (ROS_DOMAIN_ID in its
  environment) and its module on the command line (hfv_bringup.graph.NODES).
* ``signal_at(name, sim_time, sig)``: tests/faults/clock_watch.py joins the domain and sends
  the signal from its /clock callback once sim time reaches ``sim_time``; returns the sim
  time and the CLOCK_MONOTONIC time of the signal.
* ``finish()``: waits for run_graph's exit; then ``orphans()`` (processes left in the
  domain) and ``shm_leftovers()`` (Fast DDS files of the run's processes, or of its
  domain's ports, still in /dev/shm).
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

from hfv_bringup.graph import NODES
from ros.graph_support import kill_group, processes_in_domain, start_script

HERE = Path(__file__).resolve().parent
#: Bound of any one wait (s): far above what a loaded 2-core machine needs, so that only a
#: hung graph reaches it.
WAIT = 120.0


class Graph:
    """One run_graph.py process and what it printed."""

    def __init__(self, tmp: Path, *args: str, bag: str = "bag"):
        self.bag = Path(tmp) / bag
        self.proc = start_script("run_graph.py", "--bag", str(self.bag), *args)
        self.lines = {"stdout": [], "stderr": []}
        self._cond = threading.Condition()
        self._readers = [threading.Thread(target=self._read, args=(name,), daemon=True) for name in self.lines]
        for t in self._readers:
            t.start()
        self.domain = int(self.wait_line(r"ROS domain (\d+)", "stdout").group(1))
        self.shm_seen: set = set()
        self.ended_at = None

    def _read(self, name: str):
        for line in getattr(self.proc, name):
            with self._cond:
                self.lines[name].append(line.rstrip("\n"))
                self._cond.notify_all()
        with self._cond:
            self.lines[name].append(None)  # EOF
            self._cond.notify_all()

    def wait_line(self, pattern: str, stream: str = "stderr", timeout: float = WAIT) -> re.Match:
        """The first line of ``stream`` matching ``pattern`` (waits for it)."""
        rx = re.compile(pattern)
        deadline = time.monotonic() + timeout
        with self._cond:
            while True:
                for line in self.lines[stream]:
                    if line is None:
                        raise AssertionError(f"run_graph ended without a line matching {pattern!r}:\n{self.text()}")
                    m = rx.search(line)
                    if m:
                        return m
                left = deadline - time.monotonic()
                assert left > 0, f"no line matching {pattern!r} within {timeout:.0f} s:\n{self.text()}"
                self._cond.wait(left)

    def text(self, stream: str | None = None) -> str:
        streams = [stream] if stream else list(self.lines)
        return "\n".join(line for s in streams for line in self.lines[s] if line is not None)

    def last_line(self, stream: str = "stderr") -> str:
        lines = [line for line in self.lines[stream] if line]
        return lines[-1] if lines else ""

    # -- the run's processes -------------------------------------------------------------------
    def pids(self) -> dict:
        """pid -> command line of every live process of this graph's domain."""
        return {int(entry.split(" ", 1)[0]): entry.split(" ", 1)[1] for entry in processes_in_domain(self.domain)}

    def node_pid(self, name: str) -> int:
        module = NODES[name]
        found = [pid for pid, cmd in self.pids().items() if f"-m {module} " in cmd + " "]
        assert len(found) == 1, f"{name}: expected one process running {module}, found {found}"
        return found[0]

    def note_shm(self) -> None:
        """Remember the Fast DDS files the run's processes have mapped now."""
        for pid in self.pids():
            try:
                maps = Path(f"/proc/{pid}/maps").read_text()
            except OSError:
                continue
            self.shm_seen |= set(re.findall(r"/dev/shm/(?:sem\.)?fastrtps_\S+", maps))

    def signal_at(self, name: str, sim_time: float, sig: str) -> tuple[float, float]:
        """Send ``sig`` to node ``name`` once sim time reaches ``sim_time``: (sim time, monotonic time)."""
        self.wait_line(r"all nodes matched their peers")
        pid = self.node_pid(name)
        self.note_shm()
        env = dict(os.environ, ROS_DOMAIN_ID=str(self.domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
                   PYTHONUNBUFFERED="1")
        env.pop("ROS_LOCALHOST_ONLY", None)
        watch = subprocess.Popen([sys.executable, str(HERE / "clock_watch.py"), repr(sim_time), str(pid), sig],
                                 env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                 start_new_session=True)
        try:
            out, err = watch.communicate(timeout=WAIT)
        finally:
            kill_group(watch)
        m = re.search(r"SENT (\S+) (\S+)", out)
        assert watch.returncode == 0 and m, f"clock_watch failed (exit {watch.returncode}):\n{out}\n{err}"
        return float(m.group(1)), float(m.group(2))

    def finish(self, timeout: float = WAIT) -> int:
        """run_graph's exit status once it has exited (its output read to the end)."""
        try:
            self.proc.wait(timeout=timeout)
            self.ended_at = time.monotonic()
        finally:
            kill_group(self.proc)
        for t in self._readers:
            t.join(10)
        return self.proc.returncode

    def orphans(self) -> list:
        return processes_in_domain(self.domain)

    def shm_leftovers(self) -> list:
        """Fast DDS files seen mapped by the run, or port files of its domain, still in /dev/shm."""
        left = [p for p in self.shm_seen if os.path.exists(p)]
        for name in os.listdir("/dev/shm"):
            m = re.fullmatch(r"(?:sem\.)?fastrtps_port(\d+)(?:_el|_mutex)?", name)
            if m and (int(m.group(1)) - 7400) // 250 == self.domain:
                left.append("/dev/shm/" + name)
        return sorted(set(left))


def bag_messages(bag: Path) -> dict:
    """topic -> decoded messages of a bag, in bag order."""
    from hfv_tools.bag_io import open_bag

    out: dict = {}
    with open_bag(bag) as b:
        for topic, _, msg in b.messages():
            out.setdefault(topic, []).append(msg)
    return out
