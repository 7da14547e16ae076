"""Fault injection against the real graph: run_graph.py as a subprocess, a child killed by
a chosen signal at a chosen sim time, then the aftermath checked.

Everything waits on events (a line of run_graph, a line of the /clock watcher, a process
exit), never on fixed sleeps; every wait has a generous bound so that a hung graph fails
the test instead of hanging the suite. The pieces:

* ``Graph(tmp, *args)``: starts ``scripts/run_graph.py --bag tmp/bag *args``; its stdout and
  stderr are read by threads, ``wait_line`` blocks until a line matches.
* ``wait_node_pid(name)``: the pid of a child, found by its domain (ROS_DOMAIN_ID in its
  environment) and its module on the command line (hfv_bringup.graph.NODES).
* ``signal_at(name, sim_time, sig)``: tests/faults/clock_watch.py joins the domain while the
  nodes start and sends the signal from its /clock callback once sim time reaches
  ``sim_time``; ``.wait()`` gives the sim time and the CLOCK_MONOTONIC time of the signal.
* ``finish()``: waits for run_graph's exit; then ``orphans()`` (processes left in the
  domain) and ``shm_leftovers()`` (Fast DDS files of the run's processes still in
  /dev/shm with no process using them).

Time bounds are measured between two events the harness observes where they happen, on
CLOCK_MONOTONIC (system-wide): the fault, stamped by the process that sends the signal right
after sending it (clock_watch.py, or the test itself), and run_graph's exit, stamped by a
thread blocked in waitpid (``Graph.ended_at``), so that neither a slow test thread nor the
order of the test's waits on a loaded machine adds to them.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

from hfv_bringup.domains import domain_of_port
from hfv_bringup.graph import NODES
from ros.graph_support import kill_group, processes_in_domain, start_script
from ros.support import ros_env

HERE = Path(__file__).resolve().parent
#: Bound of any one wait (s): far above what a loaded 2-core machine needs, so that only a
#: hung graph reaches it.
WAIT = 120.0


class Graph:
    """One run_graph.py process and what it printed."""

    def __init__(self, tmp: Path, *args: str, bag: str = "bag", hold: bool = True):
        """``hold``: the flight waits (run_graph --start-gate) until a watcher of ``signal_at``
        has matched /clock, or ``finish()``: a watcher that joins late would miss a lockstep
        flight of a few seconds of wall time."""
        self.bag = Path(tmp) / bag
        self.gate = Path(tmp) / f"{bag}.start-gate"
        if not hold:
            self.open_gate()
        self.proc = start_script("run_graph.py", "--bag", str(self.bag), "--start-gate", str(self.gate), *args)
        self.lines = {"stdout": [], "stderr": []}
        self._cond = threading.Condition()
        self._readers = [threading.Thread(target=self._read, args=(name,), daemon=True) for name in self.lines]
        for t in self._readers:
            t.start()
        #: CLOCK_MONOTONIC time of run_graph's exit, stamped by a thread blocked in waitpid
        self.ended_at = None
        self._waiter = threading.Thread(target=self._wait_exit, daemon=True)
        self._waiter.start()
        self.domain = int(self.wait_line(r"ROS domain (\d+)", "stdout").group(1))
        self.shm_seen: set = set()
        #: node -> the shared-memory files it mapped once flying (``fault_at``)
        self.shm_by_node: dict = {}

    def _wait_exit(self):
        self.proc.wait()
        self.ended_at = time.monotonic()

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

    def note_shm(self) -> None:
        """Remember the Fast DDS files the run's processes have mapped now."""
        for pid in self.pids():
            self.shm_seen |= shm_mapped(pid)

    def wait_node_pid(self, name: str, timeout: float = WAIT) -> int:
        """The pid of node ``name`` once run_graph has started it (polled: a process appearing
        sends no event; bounded)."""
        deadline = time.monotonic() + timeout
        while True:
            found = self._node_pids(name)
            if found:
                return found[0]
            assert time.monotonic() < deadline, f"no process of {name} after {timeout:.0f} s:\n{self.text()}"
            assert self.proc.poll() is None, f"run_graph ended before {name} started:\n{self.text()}"
            time.sleep(0.02)

    def nodes_shm(self) -> dict:
        """node -> the Fast DDS shared-memory files its process maps now (the nodes running, not
        the tests' own participants, such as clock_watch.py's)."""
        pids = {name: self._node_pids(name) for name in NODES}
        return {name: set().union(*map(shm_mapped, found)) for name, found in pids.items() if found}

    def _node_pids(self, name: str) -> list:
        module = NODES[name]
        return [pid for pid, cmd in self.pids().items() if f"-m {module} " in cmd + " "]

    def signal_at(self, name: str, sim_time: float, sig: str) -> "Watch":
        """Send ``sig`` to node ``name`` once sim time reaches ``sim_time`` (started at once,
        so that its watcher has matched /clock before the flight; ``Watch.wait()`` for the result)."""
        return Watch(self, self.wait_node_pid(name), sim_time, sig)

    def fault_at(self, name: str, sim_time: float, sig: str) -> tuple[float, float]:
        """``signal_at`` with the run's Fast DDS files noted once it flies (``note_shm``, and
        per node in ``shm_by_node``): (sim time, CLOCK_MONOTONIC time) of the signal."""
        watch = self.signal_at(name, sim_time, sig)
        self.wait_line(r"all nodes matched their peers")
        self.note_shm()
        self.shm_by_node = self.nodes_shm()
        return watch.wait()

    def open_gate(self) -> None:
        """Let the flight start (run_graph --start-gate)."""
        self.gate.touch()

    def finish(self, timeout: float = WAIT) -> int:
        """run_graph's exit status once it has exited (its output read to the end)."""
        self.open_gate()
        try:
            self._waiter.join(timeout)
            assert not self._waiter.is_alive(), f"run_graph still running after {timeout:.0f} s:\n{self.text()}"
        finally:
            kill_group(self.proc)
        for t in self._readers:
            t.join(10)
        return self.proc.returncode

    def orphans(self) -> list:
        return processes_in_domain(self.domain)

    def _ours(self, path: str) -> bool:
        """A participant's own segment (fastrtps_<16 hex>), or a port file of this domain's
        ports (hfv_bringup.domains.domain_of_port): port files of other ports are shared with
        the other graphs and tests on this machine, which may come and go meanwhile."""
        m = re.search(r"fastrtps_port(\d+)", path)
        return m is None or domain_of_port(int(m.group(1))) == self.domain

    def shm_leftovers(self) -> list:
        """Fast DDS files of this run that are still in /dev/shm although no live process maps
        them."""
        left = {p for p in self.shm_seen if os.path.exists(p) and self._ours(p)}
        for proc in Path("/proc").iterdir():
            if left and proc.name.isdigit():
                try:
                    maps = (proc / "maps").read_text()
                except OSError:
                    continue
                left = {p for p in left if p not in maps}
        return sorted(left)


def shm_mapped(pid: int) -> set:
    """The Fast DDS shared-memory files process ``pid`` maps now (empty once it has exited)."""
    try:
        maps = Path(f"/proc/{pid}/maps").read_text()
    except OSError:
        return set()
    return set(re.findall(r"/dev/shm/(?:sem\.)?fastrtps_\S+", maps))


class Watch:
    """tests/faults/clock_watch.py against one graph: a signal at a sim time."""

    def __init__(self, graph: Graph, pid: int, sim_time: float, sig: str):
        env = ros_env(graph.domain)
        self.graph = graph
        self.pid = pid
        self.proc = subprocess.Popen([sys.executable, str(HERE / "clock_watch.py"), repr(sim_time), str(pid), sig],
                                     env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                     start_new_session=True)
        self.first = self.proc.stdout.readline()   # WATCHING: its /clock reader has matched the plant's
        graph.open_gate()

    def wait(self) -> tuple[float, float]:
        """(sim time, CLOCK_MONOTONIC time) of the signal, once it was sent."""
        try:
            out, err = self.proc.communicate(timeout=WAIT)
        finally:
            kill_group(self.proc)
        out = self.first + out
        m = re.search(r"SENT (\S+) (\S+)", out)
        assert self.proc.returncode == 0 and m, f"clock_watch failed (exit {self.proc.returncode}):\n{out}\n{err}"
        return float(m.group(1)), float(m.group(2))


def fly_with_kill(tmp: Path, node: str, sim_time: float, *args: str) -> tuple:
    """A 40 s run_graph run (``args`` added) whose ``node`` is SIGKILLed at ``sim_time``:
    (Graph, exit status, sim time of the kill)."""
    g = Graph(tmp, "--duration", "40", *args)
    kill_t, _ = g.fault_at(node, sim_time, "SIGKILL")
    return g, g.finish(), kill_t


def bag_messages(bag: Path) -> dict:
    """topic -> decoded messages of a bag, in bag order."""
    from hfv_tools.bag_io import open_bag

    out: dict = {}
    with open_bag(bag) as b:
        for topic, _, msg in b.messages():
            out.setdefault(topic, []).append(msg)
    return out
