"""run_graph: start the plant, reference, two controllers and the recorder as one graph.

Plain Python instead of ``ros2 launch`` (not on PyPI). Each node is its own process in its
own process group (``--composed``: all five in one process on one executor), on a private
ROS domain kept on this machine (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST). A run file
(ros2_ws/graphs/<pid>.json: domain, pid, nodes, bag) lets other tools (swap_controller.py)
find the graph; it is removed at exit.

Sequence: every node prints ``HFV_READY`` once all its endpoints have matched their peers
(hfv_tools.node_runtime); only then is the plant told ``start`` on its stdin, so no
message is lost to discovery. The plant reports progress and ``HFV_DONE``; then the
reference and the controllers are stopped (their reliable publishers wait for their data
to be acknowledged), and the recorder last, which drains and closes the bag. On Ctrl-C or
SIGTERM every child gets SIGINT, then SIGTERM, then SIGKILL if it ignores them; Fast DDS
shared-memory files of children that had to be killed are removed. Exit status: 0 on
success, 1 if a node failed (named, with the tail of its stderr), 130/143 if interrupted.
"""
from __future__ import annotations

import argparse
import collections
import ctypes
import fcntl
import json
import math
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

CHANNELS = ("velocity", "altitude")
NODES = {  # name -> module run with python -m (process mode)
    "recorder": "hfv_tools.recorder_node",
    "reference": "hfv_control.reference_node",
    "velocity_controller": "hfv_control.velocity_controller_node",
    "altitude_controller": "hfv_control.altitude_controller_node",
    "plant": "hfv_plant.plant_node",
}
#: The checkout this module runs from (src/hfv_bringup/hfv_bringup/graph.py), or None when
#: it runs installed (e.g. ros2_ws/install/hfv_bringup/...): the children then import the
#: installed packages, and run files go to $ROS_HOME/hfv_graphs (default ~/.ros/hfv_graphs).
_CHECKOUT = Path(__file__).resolve().parents[3]
REPO = _CHECKOUT if (_CHECKOUT / "scripts" / "_bootstrap.py").is_file() else None
GRAPHS_DIR = (REPO / "ros2_ws" / "graphs" if REPO is not None
              else Path(os.environ.get("ROS_HOME") or Path.home() / ".ros") / "hfv_graphs")
#: Packages whose sources a checkout's children import (composed mode needs hfv_bringup).
SOURCE_PACKAGES = ("hfv_tools", "hfv_plant", "hfv_control", "hfv_bringup")
MAX_DOMAIN = 232  # Fast DDS: "Calculated port number is too high" above
#: Publishers the recorder waits for before it reports ready (the events: plant and controllers).
RECORDER_EXPECTS = {"/hfv/state": 1, "/hfv/reference": 1, "/hfv/velocity/command": 1,
                    "/hfv/altitude/command": 1, "/hfv/events": 3, "/clock": 1}
READY_TIMEOUT = 60.0
#: /clock rate unless --clock-rate says otherwise (measured: docs/graph.md): fewer wake-ups
#: of the five /clock readers, a faster lockstep flight and a lower realtime latency.
CLOCK_RATE = 20.0
#: Seconds a child has after SIGINT (then after SIGTERM) before the next signal, when the
#: run is interrupted or a node failed.
STOP_GRACE = {"SIGINT": 10.0, "SIGTERM": 3.0}
#: After SIGINT at the end of a completed run: the reference and the controllers wait until
#: the recorder has acknowledged their data (node_runtime.ACK_TIMEOUT, 60 s), and the
#: recorder drains until they are gone; under load it can lag thousands of messages.
END_GRACE = 90.0
TAIL_LINES = 25
#: Fast DDS profile for the graph's processes (unless the user has set one). Measured here:
#: with the defaults, peers that missed each other's five initial announcements (100 ms
#: apart) only met at the next 3 s announcement, so start-up took 1.3-4.3 s; 30
#: announcements and a 1 s period made it 1.2-1.5 s. Writers' heartbeats every 50 ms
#: (default 3 s) let a finished node's wait_for_all_acked return in milliseconds, not seconds.
#: A lease of 2 s (default 20 s; announced every 0.5 s): the endpoints of a node that was
#: killed are dropped by its peers within 2 s, so that their reliable writers stop waiting
#: for its acknowledgements and the recorder for its publishers (a stop after a SIGKILLed
#: controller took 33 s, tests/faults).
FASTDDS_PROFILE = """<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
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
        </builtin>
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


#: --on-fault choices (what a controller's death does)
ON_FAULT = ("stop", "restart")
CONTROLLERS = tuple(f"{ch}_controller" for ch in CHANNELS)


class GraphError(RuntimeError):
    """A run that cannot start or did not complete, with the reason."""


# ---------------------------------------------------------------------------------------
# command line
def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="run_graph.py",
        description="Fly the flexible hypersonic vehicle as a ROS 2 graph (plant, reference, "
                    "velocity and altitude controllers, recorder), record the run as a bag and "
                    "print its score. See docs/graph.md.")
    p.add_argument("--scenario", metavar="FILE", help="scenario YAML (default: the paper's, hfv_control/scenarios/paper.yaml)")
    p.add_argument("--law", metavar="LAW", help="law of both channels (e.g. hb, tbc); default: the scenario's")
    p.add_argument("--velocity-law", metavar="LAW", help="law of the velocity channel (overrides --law)")
    p.add_argument("--altitude-law", metavar="LAW", help="law of the altitude channel (overrides --law)")
    p.add_argument("--no-uncertainty", action="store_true", help="fly the nominal model (eq. 60 uncertainty off)")
    p.add_argument("--duration", type=float, metavar="S", help="simulated seconds (default: the scenario's)")
    p.add_argument("--rate", type=float, metavar="HZ", help="plant rate (default: the scenario's, 100 Hz)")
    p.add_argument("--bag", metavar="PATH", help="bag directory to create (default: runs/<YYYYmmdd-HHMMSS>-<vlaw>-<alaw>/ "
                                                  "under the current directory)")
    p.add_argument("--swap", action="append", default=[], metavar="T:CHANNEL=LAW",
                   help="scheduled switch of law at the first step with t >= T s; CHANNEL is velocity, "
                        "altitude or both (repeatable), e.g. --swap 40:altitude=tbc")
    p.add_argument("--realtime", action="store_true",
                   help="step on a wall-clock timer at rate*rate-factor, holding the latest commands "
                        "(late commands are counted and reported); default: lockstep (step k waits for "
                        "both commands of step k: deterministic, equal to the offline simulator)")
    p.add_argument("--rate-factor", type=float, default=1.0, metavar="F",
                   help="realtime only: wall-clock speed-up (1 = real time, 2 = twice as fast)")
    p.add_argument("--clock-rate", type=float, metavar="HZ",
                   help="sim-time rate of /clock, published right after the state on the steps where a tick "
                        "is due (the state stays at the full rate, every message keeps its own stamp); "
                        f"1 .. --rate; default: {CLOCK_RATE:g} Hz (fewer wake-ups of the five /clock readers: "
                        "a faster lockstep flight, lower realtime latency)")
    p.add_argument("--domain", type=int, metavar="ID", help="ROS domain id 1..232 (default: a free one, printed)")
    p.add_argument("--composed", action="store_true",
                   help="all five nodes in one process on one executor (same node code, same results, faster)")
    p.add_argument("--no-rt-priority", action="store_true",
                   help="do not run the plant and the controllers (and, below them, the recorder) SCHED_FIFO (by default they are, where the "
                        "system permits: in realtime lower latency and fewer late commands, in lockstep a faster "
                        "flight; not in --composed lockstep)")
    p.add_argument("--no-cpu-pinning", action="store_true",
                   help="lockstep: do not pin the plant and the controllers to CPUs (by default, with 2 or more "
                        "CPUs, each of their processes runs on one CPU: plant and velocity controller on the first, "
                        "altitude controller on the second, on 3 or more CPUs one each: a much faster flight; not "
                        "in realtime, where it costs latency, nor in --composed mode)")
    p.add_argument("--no-record", action="store_true",
                   help="fly without the recorder: no bag and no score (speed measurements, or a recorder of "
                        "your own)")
    p.add_argument("--on-fault", choices=ON_FAULT, default="stop",
                   help="when a controller dies while flying: 'stop' the run (within seconds, complete bag, exit 1, "
                        "the last line names the node), or 'restart' it (lockstep only): it rejoins at the step the "
                        "plant waits for, bumplessly from the current state and the last applied command, and the "
                        "run flies on. A dead recorder is always restarted into a continuation of the bag. Default: stop")
    p.add_argument("--quiet", action="store_true", help="no progress line")
    p.add_argument("--stats-json", metavar="FILE",
                   help="also write the run's figures (RTF, wall times, latency, late commands, CPU per node) "
                        "as JSON to FILE (benchmarks/graph.py uses it)")
    return p


def parse_swap(text: str) -> list:
    """'T:CHANNEL=LAW' -> [(channel, T, LAW)] (CHANNEL 'both' gives two)."""
    m = re.fullmatch(r"\s*([0-9.eE+-]+)\s*:\s*(velocity|altitude|both)\s*=\s*(\w+)\s*", text)
    if not m:
        raise GraphError(f"--swap {text!r}: expected T:CHANNEL=LAW, e.g. 40:altitude=tbc "
                         "(CHANNEL velocity, altitude or both)")
    t = float(m.group(1))
    if not math.isfinite(t) or t < 0:
        raise GraphError(f"--swap {text!r}: T must be a time >= 0 s")
    channels = CHANNELS if m.group(2) == "both" else (m.group(2),)
    return [(ch, t, m.group(3)) for ch in channels]


# ---------------------------------------------------------------------------------------
# configuration of one run
class RunConfig:
    """Everything a run needs, resolved from the command line and the scenario."""

    def __init__(self, args: argparse.Namespace):
        from hfv_control.laws import available_laws
        from hfv_control.scenario import load_scenario

        try:
            self.scenario = load_scenario(args.scenario)
        except Exception as exc:
            raise GraphError(f"cannot load the scenario: {exc}") from None
        self.scenario_path = str(Path(args.scenario).resolve()) if args.scenario else ""
        sc = self.scenario
        self.rate = float(args.rate if args.rate is not None else sc.rate)
        self.duration = float(args.duration if args.duration is not None else sc.duration)
        if not (self.rate > 0 and math.isfinite(self.rate)):
            raise GraphError(f"--rate must be a positive number of Hz, got {self.rate}")
        if not (self.duration > 0 and math.isfinite(self.duration)):
            raise GraphError(f"--duration must be a positive number of seconds, got {self.duration}")
        self.laws = {}
        for ch in CHANNELS:
            law = getattr(args, f"{ch}_law") or args.law or sc.laws[ch]
            if law not in available_laws(ch):
                raise GraphError(f"unknown {ch} law '{law}'; available: {', '.join(available_laws(ch))}")
            self.laws[ch] = law
        # --swap replaces the scenario's swaps (as in scripts/simulate.py)
        self.cli_swaps = bool(args.swap)
        self.swaps = {ch: [] for ch in CHANNELS}
        if not self.cli_swaps:
            for s in self.scenario.swaps:
                self.swaps[s.channel].append((s.t, s.law))
        for text in args.swap:
            for ch, t, law in parse_swap(text):
                if law not in available_laws(ch):
                    raise GraphError(f"--swap {text!r}: unknown {ch} law '{law}'; "
                                     f"available: {', '.join(available_laws(ch))}")
                self.swaps[ch].append((t, law))
        self.uncertainty = sc.uncertainty.enabled and not args.no_uncertainty
        self.realtime = bool(args.realtime)
        self.rate_factor = float(args.rate_factor)
        if not (self.rate_factor > 0 and math.isfinite(self.rate_factor)):
            raise GraphError(f"--rate-factor must be a positive number, got {self.rate_factor}")
        self.clock_rate = float(args.clock_rate if args.clock_rate is not None else min(CLOCK_RATE, self.rate))
        if not (1.0 <= self.clock_rate <= self.rate):
            raise GraphError(f"--clock-rate must be between 1 Hz and the plant rate ({self.rate:g} Hz), "
                             f"got {self.clock_rate:g}")
        self.composed = bool(args.composed)
        self.on_fault = args.on_fault
        if self.on_fault == "restart" and (self.realtime or self.composed):
            raise GraphError("--on-fault restart needs lockstep process mode (in realtime the plant would have to "
                             "fly a fallback meanwhile: not built yet; --composed has one process)")
        self.rt_priority = not args.no_rt_priority
        #: lockstep only: in realtime the velocity controller then waits for the plant's
        #: bookkeeping after each publish (p99 2.1-2.8 ms pinned, 1.5-1.8 ms not; 30 s, 3 runs each)
        self.cpu_pinning = not args.no_cpu_pinning and not self.composed and not self.realtime
        self.record = not args.no_record
        #: Every node started reports HFV_READY once its endpoints have matched their peers.
        self.nodes = [name for name in NODES if self.record or name != "recorder"]
        stamp = time.strftime("%Y%m%d-%H%M%S")
        self.bag = None
        if args.bag and not self.record:
            raise GraphError("--bag and --no-record contradict each other")
        if self.record:
            self.bag = Path(args.bag) if args.bag else Path.cwd() / "runs" / f"{stamp}-{self.laws['velocity']}-{self.laws['altitude']}"
            if self.bag.exists():
                raise GraphError(f"bag path {self.bag} exists already: choose another --bag")

    @property
    def mode(self) -> str:
        return "realtime" if self.realtime else "lockstep"

    def all_swaps(self) -> list:
        """The run's swaps (the scenario's, or --swap's), as 'T:CHANNEL=LAW' in time order."""
        swaps = [(t, ch, law) for ch in CHANNELS for t, law in self.swaps[ch]]
        return [f"{t:g}:{ch}={law}" for t, ch, law in sorted(swaps)]

    def metadata(self) -> dict:
        sc = self.scenario
        return {
            "source": "graph", "mode": self.mode, "scenario": self.scenario_path or "paper",
            "scenario_name": getattr(sc, "name", ""), "rate": self.rate, "duration": self.duration,
            "laws": dict(self.laws), "swaps": self.all_swaps(),
            "uncertainty": self.uncertainty, "uncertainty_start": sc.uncertainty.start,
            "rate_factor": self.rate_factor if self.realtime else None, "composed": self.composed,
            "clock_rate": self.clock_rate,
        }

    def node_parameters(self) -> dict:
        """ROS parameters of each node (the params file's content)."""
        sc = self.scenario
        unc, lim = sc.uncertainty, sc.limits
        common_control = {"scenario": self.scenario_path, "rate": self.rate, "duration": self.duration,
                          "expect_recorder": self.record}
        params = {
            "plant": {
                "rate": self.rate, "duration": self.duration, "mode": self.mode, "rate_factor": self.rate_factor,
                "substeps": int(sc.substeps), "V0": float(sc.initial.V), "h0": float(sc.initial.h),
                "gamma0": float(sc.initial.gamma), "uncertainty": bool(self.uncertainty),
                "uncertainty_start": float(unc.start), "uncertainty_amplitude": float(unc.amplitude),
                "uncertainty_frequency": float(unc.frequency),
                "Phi_min": float(lim.Phi_min), "Phi_max": float(lim.Phi_max),
                "delta_e_min": float(lim.delta_e_min), "delta_e_max": float(lim.delta_e_max),
                "clock_rate": self.clock_rate,
                "autostart": False, "expect_recorder": self.record, "exit_when_done": True,
            },
            "reference": dict(common_control),
        }
        if self.record:
            params["recorder"] = {"bag_path": str(self.bag), "storage": "mcap",
                                  "metadata_json": json.dumps(self.metadata(), sort_keys=True),
                                  "expect_publishers": [f"{topic}={n}" for topic, n in RECORDER_EXPECTS.items()]}
        for ch in CHANNELS:
            p = dict(common_control, law=self.laws[ch], scenario_swaps=False)
            if self.swaps[ch]:
                p["swaps"] = [f"{t!r}={law}" for t, law in self.swaps[ch]]
            params[f"{ch}_controller"] = p
        return params


def write_params_file(params: dict, folder: Path) -> Path:
    """A ROS 2 parameters YAML with one section per node."""
    import yaml

    path = folder / "params.yaml"
    path.write_text(yaml.safe_dump({name: {"ros__parameters": p} for name, p in params.items()},
                                   default_flow_style=False))
    return path


# ---------------------------------------------------------------------------------------
# domains and run files
def _live(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def active_graphs() -> list:
    """Run files of graphs that are still running (stale ones are removed)."""
    out = []
    for path in sorted(GRAPHS_DIR.glob("*.json")):
        try:
            info = json.loads(path.read_text())
        except (OSError, ValueError):
            continue
        if _live(int(info.get("pid", -1))):
            out.append(info)
        else:
            path.unlink(missing_ok=True)
    return out


def _domains_on_shm() -> set:
    """Domains with Fast DDS port segments in /dev/shm (participant ports 7400 + 250*d + ...)."""
    used = set()
    for name in os.listdir("/dev/shm") if os.path.isdir("/dev/shm") else []:
        m = re.fullmatch(r"fastrtps_port(\d+)(_el)?", name)
        if m:
            used.add((int(m.group(1)) - 7400) // 250)
    return used


def pick_domain(requested: int | None) -> int:
    """The requested domain, or a random one used by no graph and no Fast DDS participant here."""
    if requested is not None:
        if not 1 <= requested <= MAX_DOMAIN:
            raise GraphError(f"--domain must be in 1..{MAX_DOMAIN}, got {requested}")
        return requested
    env_domain = os.environ.get("ROS_DOMAIN_ID", "")
    taken = {int(g["domain"]) for g in active_graphs()} | _domains_on_shm()
    if env_domain.isdigit():
        taken.add(int(env_domain))
    free = [d for d in range(1, MAX_DOMAIN + 1) if d not in taken]
    if not free:
        raise GraphError("no free ROS domain in 1..232: pass --domain")
    return random.choice(free)


class RunFile:
    """ros2_ws/graphs/<pid>.json, written under a lock so two graphs never share a domain."""

    def __init__(self, requested_domain: int | None, info: dict):
        GRAPHS_DIR.mkdir(parents=True, exist_ok=True)
        with (GRAPHS_DIR / ".lock").open("w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            self.domain = pick_domain(requested_domain)
            clash = [g for g in active_graphs() if int(g["domain"]) == self.domain]
            if clash:
                raise GraphError(f"domain {self.domain} is used by the graph of pid {clash[0]['pid']}")
            self.path = GRAPHS_DIR / f"{os.getpid()}.json"
            self.info = dict(info, domain=self.domain, pid=os.getpid(), started=time.time())
            self.path.write_text(json.dumps(self.info, indent=1))

    def remove(self):
        self.path.unlink(missing_ok=True)


# ---------------------------------------------------------------------------------------
# children
_PR_SET_PDEATHSIG = 1


#: The reference is off the critical path (it publishes far ahead): lower CPU priority.
#: The recorder is not lowered: the run ends only when it has written everything, and
#: once it lags, catching up is slow (its reliable readers' histories fill and the writers
#: resend at the heartbeat pace); niced 10 it did not speed the flight up either (lockstep,
#: /clock 20 Hz: median 9.2x niced, 9.6x not, 3 runs each).
NICE = {"reference": 10}
#: In realtime mode the nodes of the plant -> controllers -> plant round trip run
#: SCHED_FIFO (threads inherit it, so Fast DDS's receive threads too) where the system
#: permits it. Measured here (2 shared cores), 100 Hz: latency p50 2.2 -> 0.8 ms, p99
#: 5.4 -> 1.4-1.7 ms, late commands 11 -> 0 in 10 s. They block between messages (no busy
#: loop) and use about 10 % of a core each at 1x. In lockstep too, since the recorder runs
#: on the EventsExecutor (25 % of a core, it keeps up): 100 s paper scenario, /clock 20 Hz,
#: 9.2-10.0x and 12.8-13.4 s whole without; with plant and controllers only, 12.3-14.1x
#: and 9.8-11.1 s in 7 runs but one run of 103 s (the starved recorder drained slowly);
#: with the recorder at RECORDER_PRIORITY too, 11.2-12.2x and 10.9-11.8 s in 4 runs. Not for --composed in lockstep: its one process
#: always has work and would hold a core. --no-rt-priority turns it off.
RT_NODES = ("plant", "velocity_controller", "altitude_controller", "composed")
RT_PRIORITY = 10
#: Fast DDS threads left at normal priority: the asynchronous writer thread resends what a
#: reader missed, and retries at once while that reader's queue is full. At SCHED_FIFO it
#: spun at 94 % of a CPU and starved the recorder it waited for (a run that never ended).
NORMAL_PRIORITY_THREADS = ("dds.asyn",)
#: The recorder runs SCHED_FIFO below the round trip: it never delays a step, but no
#: ordinary process can starve it while the round trip waits (a starved recorder took
#: 100 s to drain after a 7.7 s flight in one lockstep run).
RECORDER_PRIORITY = 5


def cpu_assignment(cpus) -> dict:
    """node -> CPU for the lockstep round trip (plant -> both controllers -> plant), from the
    CPUs run_graph may use.

    Why: each node's Python thread and its Fast DDS receive threads then share one CPU (a
    message handed from the receive thread to the executor wakes a thread on the same CPU),
    and the two controllers, which answer the same state, run side by side. On 2 CPUs the
    plant shares the first with the velocity controller: it is idle while they compute.
    Measured here (2 CPUs, lockstep, 100 s, 3 runs each): 19.2-20.2x with this assignment,
    10.6-11.1x unpinned, 10.3-11.3x with both controllers on one CPU. Recorder and
    reference stay free (pinned beside the round trip they were slower, or starved). With
    fewer than 2 CPUs: no pinning. 3 or more CPUs (one each) is not measured here.
    """
    cpus = sorted(cpus)
    if len(cpus) < 2:
        return {}
    plant, velocity, altitude = "plant", "velocity_controller", "altitude_controller"
    if len(cpus) == 2:
        return {plant: cpus[0], velocity: cpus[0], altitude: cpus[1]}
    return {plant: cpus[0], velocity: cpus[1], altitude: cpus[2]}


def _child_setup():
    """In the child: die with run_graph even if it is SIGKILLed (no orphans)."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
    except Exception:
        pass


def child_env(domain: int, workdir: Path) -> dict:
    env = dict(os.environ)
    if not any(env.get(v) for v in PROFILE_VARS):
        profile = workdir / "fastdds.xml"
        profile.write_text(FASTDDS_PROFILE)
        env[PROFILE_VARS[0]] = str(profile)
    env["ROS_DOMAIN_ID"] = str(domain)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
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

    def threads(self) -> list:
        """Thread ids of the child (empty once it has exited)."""
        try:
            return [int(t) for t in os.listdir(f"/proc/{self.pid}/task")]
        except OSError:
            return []

    def set_priority(self, rt_priority: int = 0, nice: int = 0) -> bool:
        """Every thread of the child (Fast DDS's receive threads too, not those of
        NORMAL_PRIORITY_THREADS) to SCHED_FIFO ``rt_priority``, or niced by ``nice``; False
        if SCHED_FIFO was refused (EPERM).

        Called once the child is ready, not at its start: its imports and discovery then
        run at normal priority, so that three SCHED_FIFO children busy importing on 2 cores
        do not starve run_graph and the other children (start-up took 1.7 s longer so).
        """
        tids = self.threads()
        ok = bool(tids)
        for tid in tids:
            try:
                if rt_priority and self.thread_name(tid).startswith(NORMAL_PRIORITY_THREADS):
                    continue
                if rt_priority:
                    os.sched_setscheduler(tid, os.SCHED_FIFO, os.sched_param(rt_priority))
                elif nice:
                    os.setpriority(os.PRIO_PROCESS, tid, nice)
            except ProcessLookupError:  # a thread that has just ended
                pass
            except PermissionError:  # no CAP_SYS_NICE / RLIMIT_RTPRIO: stays SCHED_OTHER
                ok = False
        return ok

    def thread_name(self, tid: int) -> str:
        try:
            return Path(f"/proc/{self.pid}/task/{tid}/comm").read_text().strip()
        except OSError:
            return ""

    def pin(self, cpu: int) -> None:
        """Every thread of the child to one CPU."""
        for tid in self.threads():
            try:
                os.sched_setaffinity(tid, {cpu})
            except OSError:  # a thread that has just ended, or a CPU taken away meanwhile
                pass

    def scheduling(self) -> dict:
        """How the child's threads are scheduled: counts, SCHED_FIFO priorities, names of the
        threads that are not SCHED_FIFO, nice values, the CPUs they may run on."""
        threads = fifo = 0
        sets = {"fifo_priorities": set(), "not_fifo": set(), "nice": set(), "cpus": set()}
        for tid in self.threads():
            try:
                is_fifo = os.sched_getscheduler(tid) == os.SCHED_FIFO
                prio = os.sched_getparam(tid).sched_priority
                nice = os.getpriority(os.PRIO_PROCESS, tid)
                cpus = os.sched_getaffinity(tid)
            except OSError:
                continue
            threads += 1
            fifo += is_fifo
            if is_fifo:
                sets["fifo_priorities"].add(prio)
            else:
                sets["not_fifo"].add(self.thread_name(tid))
            sets["nice"].add(nice)
            sets["cpus"] |= cpus
        return {"threads": threads, "fifo": fifo, **{key: sorted(values) for key, values in sets.items()}}

    def signal(self, sig: int):
        if self.alive():
            self.signalled = self.signalled or signal.Signals(sig).name
            try:
                os.killpg(self.pid, sig)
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


def remove_shm_of(children: list) -> list:
    """Delete the Fast DDS /dev/shm files of killed children that no live process still uses."""
    candidates = set().union(*(c.shm for c in children)) if children else set()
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


# ---------------------------------------------------------------------------------------
# the run
class Graph:
    """Starts, watches and stops the processes of one run."""

    def __init__(self, config: RunConfig, domain: int, workdir: Path, quiet: bool):
        self.config = config
        self.domain = domain
        self.workdir = workdir
        self.quiet = quiet
        self.children = []
        self.ready = set()
        self.done = None
        self.progress = None
        self.lock = threading.Lock()
        self.wake = threading.Event()
        self.interrupted = None
        self.cpu_start = {}
        self.cpu_flight = {}
        self.ready_time = None
        self.scheduling = {}
        self.commands = {}
        self.env = None
        self.pins = {}
        #: recorders that died while flying and were restarted (hfv_tools.bag_continuation)
        self.replaced = []

    def _on_line(self, child: Child, line: str):
        kind, _, rest = line.partition(" ")
        name, _, payload = rest.partition(" ")
        if kind == "HFV_FINISHED":
            child.finished = True
            return
        if kind == "HFV_READY":
            with self.lock:
                self.ready.add(name)
            if child in self.children and self.scheduling and any(c.name == name for c, _, _ in self.replaced):
                self._prioritize(child)  # a restarted node, once its endpoints match
                if self.config.cpu_pinning and name in self.pins:
                    child.pin(self.pins[name])
        elif kind == "HFV_DONE" and name == "plant":
            self.done = json.loads(payload)
        elif kind == "HFV_PROGRESS" and name == "plant":
            self.progress = json.loads(payload)
        else:
            return
        self.wake.set()

    def start(self):
        env = self.env = child_env(self.domain, self.workdir)
        params = write_params_file(self.config.node_parameters(), self.workdir)
        ros_args = ["--ros-args", "--params-file", str(params), "--log-level", "warn"]
        if self.config.composed:
            cmd = [sys.executable, "-m", "hfv_bringup.composed"] + ([] if self.config.record else ["--no-recorder"])
            self.children.append(Child("composed", cmd + ros_args, env, self._on_line))
        else:
            for name in self.config.nodes:
                self.commands[name] = [sys.executable, "-m", NODES[name]] + ros_args
                self.children.append(Child(name, self.commands[name], env, self._on_line))

    def restart_dead(self, sim_time: float) -> None:
        """A node that died while flying and can be restarted is started again: the recorder
        always (it continues the same bag: recorder_node continue_bag), a controller with
        --on-fault restart (it rejoins at the step the plant waits for: controller_node rejoin)."""
        for c in list(self.children):
            if c.alive() or c.signalled is not None:
                continue
            if c.name == "recorder":
                extra = ["-p", "continue_bag:=true"]
            elif c.name in CONTROLLERS and self.config.on_fault == "restart":
                extra = ["-p", "rejoin:=true", "-p", f"rejoin_detail:={c.name} {_how(c)}, restarted by run_graph"]
            else:
                continue
            print(f"run_graph: fault: node {c.name} died ({_how(c)}) at t = {sim_time:.2f} s; restarting it",
                  file=sys.stderr, flush=True)
            c.wait_threads()
            self.children.remove(c)
            self.replaced.append((c, _how(c), sim_time))
            with self.lock:
                self.ready.discard(c.name)
            self.children.append(Child(c.name, self.commands[c.name] + extra, self.env,
                                       self._on_line))

    def set_priorities(self):
        """Once every child is ready: the round trip SCHED_FIFO and pinned to CPUs, the
        recorder SCHED_FIFO below it, the reference niced."""
        refused = False
        for c in self.children:
            refused |= not self._prioritize(c)
        if self.config.cpu_pinning:
            self.pins = pins = cpu_assignment(os.sched_getaffinity(0))
            for c in self.children:
                if c.name in pins:
                    c.pin(pins[c.name])
        self.scheduling = {c.name: c.scheduling() for c in self.children}
        if refused:
            print(f"run_graph: note: SCHED_FIFO not permitted here (needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at "
                  f"least {RT_PRIORITY}); plant and controllers run at normal priority: a slower lockstep flight, or "
                  "in realtime more latency and maybe late commands (counted and reported); --no-rt-priority "
                  "skips the attempt", file=sys.stderr)

    def _prioritize(self, c: Child) -> bool:
        """One child's priority (see set_priorities); False if SCHED_FIFO was refused."""
        prio = RT_PRIORITY if self.config.rt_priority and (self.config.realtime or not self.config.composed) else 0
        if c.name in RT_NODES and prio:
            return c.set_priority(rt_priority=prio)
        if c.name == "recorder" and prio:
            c.set_priority(rt_priority=RECORDER_PRIORITY)
        elif NICE.get(c.name):
            c.set_priority(nice=NICE[c.name])
        return True

    def child(self, name: str) -> Child:
        if self.config.composed:
            return self.children[0]
        return next(c for c in self.children if c.name == name)

    def failed_children(self) -> list:
        return [c for c in self.children if not c.alive() and c.proc.returncode != 0 and c.signalled is None
                and not c.teardown_timed_out()]

    def wait_ready(self, timeout: float = READY_TIMEOUT):
        deadline = time.monotonic() + timeout
        while not self.ready.issuperset(self.config.nodes):
            if self.interrupted:
                return False
            dead = [c for c in self.children if not c.alive()]
            if dead:
                raise GraphError("node(s) exited before the start: " + ", ".join(
                    f"{c.name} (exit {c.proc.returncode})\n{c.tail()}" for c in dead))
            if time.monotonic() > deadline:
                missing = sorted(set(self.config.nodes) - self.ready)
                raise GraphError(f"peers not matched after {timeout:.0f} s: {', '.join(missing)} not ready")
            self.wake.wait(0.05)
            self.wake.clear()
        for c in self.children:
            c.remember_shm()
        self.set_priorities()
        return True

    def fly(self, on_progress) -> None:
        """Tell the plant to start; wait until it is done, a node fails or a signal arrives."""
        self.cpu_start = {c.name: c.cpu_seconds() for c in self.children}
        self.child("plant").send_and_close("start")
        while self.done is None and not self.interrupted:
            if not self.config.composed:
                self.restart_dead((self.progress or {}).get("sim_time", 0.0))
            if self.failed_children() or not self.child("plant").alive():
                return
            self.wake.wait(0.2)
            self.wake.clear()
            if self.progress is not None:
                on_progress(self.progress)
        self.cpu_flight = {}
        for c in self.children:
            now, before = c.cpu_seconds(), self.cpu_start.get(c.name)
            if now is not None and before is not None:
                self.cpu_flight[c.name] = now - before

    def stop(self, names_in_order: list, grace: float) -> None:
        """SIGINT each group of children, waiting between; SIGTERM, SIGKILL if one ignores it."""
        for group in names_in_order:
            procs = [c for c in self.children if c.name in group and c.alive()]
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
        for c in self.children:
            if any(c.name in group for group in names_in_order):
                try:
                    c.proc.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    pass
                c.wait_threads()

    def stop_all(self):
        """Plant first, recorder last: each group exits before the next is told to (after a
        fault or a signal, plant, reference and controllers together, then the recorder).

        The reference and the controllers leave once the recorder has acknowledged their
        data; the recorder then drains until no publisher is left and its queue is empty.
        """
        completed = self.done is not None and not self.interrupted
        grace = END_GRACE if completed else STOP_GRACE["SIGINT"]
        if self.config.composed:
            self.stop([["composed"]], grace)
        elif completed:
            self.stop([["plant"], ["reference", "velocity_controller", "altitude_controller"], ["recorder"]], grace)
        else:  # nothing more to fly: the data nodes together (one stage less within the 5 s of a fault stop)
            self.stop([["plant", "reference", "velocity_controller", "altitude_controller"], ["recorder"]], grace)
        killed = [c for c in self.children
                  if c.signalled in ("SIGTERM", "SIGKILL") or (c.proc.returncode or 0) < 0]
        killed += [c for c, _, _ in self.replaced]
        return remove_shm_of(killed)


class Progress:
    """One status line while flying: sim time and real-time factor."""

    def __init__(self, duration: float, quiet: bool):
        self.duration = duration
        self.quiet = quiet
        self.tty = sys.stderr.isatty()
        self.last_print = 0.0

    def __call__(self, p: dict):
        if self.quiet:
            return
        text = f"  t = {p['sim_time']:7.2f} / {self.duration:g} s   {p['rtf']:6.1f}x real time"
        if self.tty:
            print("\r" + text, end="", file=sys.stderr, flush=True)
        elif time.monotonic() - self.last_print > 2.0:
            self.last_print = time.monotonic()
            print(text, file=sys.stderr, flush=True)

    def end(self):
        if self.tty and not self.quiet:
            print(file=sys.stderr)


def _install_signals(graph_holder: dict):
    def handler(signum, frame):
        graph = graph_holder.get("graph")
        name = signal.Signals(signum).name
        graph_holder["signal"] = name
        if graph is not None:
            graph.interrupted = name
            graph.wake.set()
    signal.signal(signal.SIGINT, handler)
    signal.signal(signal.SIGTERM, handler)


def run(args: argparse.Namespace) -> int:
    holder = {}
    _install_signals(holder)
    t_start = time.perf_counter()
    config = RunConfig(args)
    run_file = RunFile(args.domain, {
        "nodes": config.nodes, "controllers": {ch: f"{ch}_controller" for ch in CHANNELS},
        "bag": config.bag and str(config.bag), "mode": config.mode, "composed": config.composed})
    say = (lambda *a: None) if args.quiet else (lambda *a: print(*a, file=sys.stderr, flush=True))
    print(f"run_graph: ROS domain {run_file.domain} (attach with ROS_DOMAIN_ID={run_file.domain} "
          f"ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST); run file {run_file.path}", flush=True)
    say(f"run_graph: {config.mode}{' composed' if config.composed else ''}, {config.duration:g} s at "
        f"{config.rate:g} Hz (/clock {config.clock_rate:g} Hz), laws velocity={config.laws['velocity']} altitude={config.laws['altitude']}"
        + (f", swaps {' '.join(config.all_swaps())}" if config.all_swaps() else ""))
    workdir = Path(tempfile.mkdtemp(prefix="hfv-graph-"))
    graph = Graph(config, run_file.domain, workdir, args.quiet)
    holder["graph"] = graph
    progress = Progress(config.duration, args.quiet)
    failure = None
    try:
        if holder.get("signal"):
            graph.interrupted = holder["signal"]
        graph.start()
        t_launch = time.perf_counter()
        if graph.wait_ready():
            graph.ready_time = time.perf_counter() - t_launch
            say(f"run_graph: all nodes matched their peers in {graph.ready_time:.2f} s; flying")
            graph.fly(progress)
            if config.record:  # while the nodes stop: the scorer's imports, its typestore (0.15 s)
                threading.Thread(target=_load_scorer, name="hfv-load-scorer", daemon=True).start()
    except GraphError as exc:
        failure = str(exc)
    finally:
        progress.end()
        removed = graph.stop_all()
        run_file.remove()
        for f in workdir.iterdir():
            f.unlink()
        workdir.rmdir()
    if removed:
        say(f"run_graph: removed {len(removed)} Fast DDS files of killed nodes from /dev/shm")
    failed = graph.failed_children()
    failed += [c for c in graph.children if c.signalled in ("SIGTERM", "SIGKILL") and c not in failed]
    stats = graph.done or {}
    if stats.get("failure"):
        failure = failure or stats["failure"]
    if failed:
        for c in failed:
            print(f"run_graph: node {c.name} failed ({_how(c)}); the end of its stderr:\n{c.tail()}", file=sys.stderr)
    for c in graph.children:
        if c.teardown_timed_out():
            print(f"run_graph: note: node {c.name} hung in its ROS teardown after its data was acknowledged and "
                  "was ended by its own alarm (a Fast DDS participant-deletion race; nothing lost, docs/graph.md)",
                  file=sys.stderr)
    if failure:
        print(f"run_graph: {failure}", file=sys.stderr)
    for c, how, t in graph.replaced:
        print(f"run_graph: recovered: node {c.name} {how} at t = {t:.2f} s was restarted"
              + ("; the bag was continued" if c.name == "recorder" else " and rejoined"), file=sys.stderr)
    wall = time.perf_counter() - t_start
    bag_ok = config.record and (config.bag / "metadata.yaml").exists()
    if graph.interrupted:
        print(f"run_graph: interrupted by {graph.interrupted} at t = {(graph.progress or {}).get('sim_time', 0.0):.2f} s",
              file=sys.stderr)
    if stats:
        lat = stats["latency"]["both"]
        print(f"run_graph: flew {stats['sim_time']:g} s in {stats['wall_time']:.2f} s ({stats['rtf']:.1f}x real time), "
              f"whole run {wall:.2f} s wall; state-to-command latency p50 {lat['p50'] * 1e3:.2f} ms, "
              f"p99 {lat['p99'] * 1e3:.2f} ms, max {lat['max'] * 1e3:.2f} ms; late commands "
              f"{stats['late']['velocity']} velocity, {stats['late']['altitude']} altitude; faults {stats['faults']}")
    if stats and graph.cpu_flight and stats["wall_time"] > 0:
        print("run_graph: CPU while flying (share of one core): " + ", ".join(
            f"{name} {cpu / stats['wall_time'] * 100:.0f}%" for name, cpu in graph.cpu_flight.items()))
    if args.stats_json:
        Path(args.stats_json).write_text(json.dumps({
            "plant": stats, "whole_wall_time": wall, "ready_time": graph.ready_time,
            "cpu_flight_s": graph.cpu_flight, "mode": config.mode, "composed": config.composed,
            "clock_rate": config.clock_rate, "record": config.record,
            "bag": config.bag and str(config.bag), "bag_complete": bag_ok, "failed": [c.name for c in failed],
            "interrupted": graph.interrupted, "scheduling": graph.scheduling}, indent=1, sort_keys=True))
    if bag_ok:
        print(f"run_graph: bag {config.bag}")
        _print_score(config.bag)
    elif config.record:
        print(f"run_graph: no complete bag at {config.bag}", file=sys.stderr)
    if failed:
        t = (graph.progress or {}).get("sim_time", 0.0)
        print("run_graph: stopped on a fault: " + "; ".join(
            f"node {c.name} {_how(c)}" for c in failed) + f" (t = {t:.2f} s)", file=sys.stderr)
    if failed or failure:
        return 1
    if graph.interrupted:
        return 130 if graph.interrupted == "SIGINT" else 143
    return 0


def _how(c: Child) -> str:
    rc = c.proc.returncode
    return (f"had to be stopped with {c.signalled}" if c.signalled is not None
            else f"killed by {signal.Signals(-rc).name}" if rc is not None and rc < 0 else f"exit {rc}")


def _load_scorer() -> None:
    from hfv_tools.bag_io import typestore
    from hfv_tools import score  # noqa: F401

    typestore()


def _print_score(bag: Path) -> None:
    from hfv_tools.bag_io import BagError
    from hfv_tools.score import format_single, score_bag

    try:
        print(format_single(score_bag(bag)))
    except BagError as exc:
        print(f"run_graph: cannot score the bag: {exc}", file=sys.stderr)


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return run(args)
    except GraphError as exc:
        print(f"run_graph: {exc}", file=sys.stderr)
        return 2
