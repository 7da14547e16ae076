"""run_graph: start the plant, reference, two controllers and the recorder as one graph.

Plain Python instead of ``ros2 launch`` (not on PyPI). Each node is its own process in its
own process group (``--composed``: all five in one process on one executor), on a private
ROS domain kept on this machine (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST). The supervisor
is split by responsibility: command line and run configuration (config), processes and
signal escalation (processes), domains and run files (domains), scheduling (scheduling),
what it prints (report); this module is the run itself.

Sequence: every node prints ``HFV_READY`` once all its endpoints have matched their peers
(hfv_runtime.node_runtime); only then is the plant told ``start`` on its stdin, so no
message is lost to discovery. The plant reports progress and ``HFV_DONE``; then the
reference and the controllers are stopped (their reliable publishers wait for their data
to be acknowledged), and the recorder last, which drains and closes the bag. On Ctrl-C or
SIGTERM every child gets SIGINT, then SIGTERM, then SIGKILL if it ignores them. Exit
status: 0 on success, 1 if a node failed (named, with the tail of its stderr),
contract.EXIT_DEPARTED (3) if the vehicle departed (the verdict is printed and is an Event
in the bag, which is complete up to the last state), EXIT_FALLBACK (4) if the run completed
but a channel was flown by the plant's fallback (--on-fault fallback: a complete bag, but not
a result of the controller under test, so no script may take it for one), 130/143 if
interrupted, 2 for a bad command line.
"""
from __future__ import annotations

import argparse
import json
import signal
import sys
import tempfile
import threading
import time
from pathlib import Path

from hfv_runtime.contract import (CHANNELS, DONE, EXIT_DEPARTED, EXIT_FALLBACK, FINISHED, FOXGLOVE_URL, LOST, PROGRESS,
                                  READY, START_WORD)

from . import foxglove_live, scheduling
from .config import NODES, RunConfig, build_parser, write_params_file
from .domains import RunFile
from .errors import GraphError
from .processes import Child, child_env, describe_exit, remove_shm_of, stop_groups
from .report import Progress, external_instructions, load_scorer, print_score

READY_TIMEOUT = 60.0
CONTROLLERS = tuple(f"{ch}_controller" for ch in CHANNELS)
#: Exit status of a completed run of which a channel was flown by the plant's fallback
#: Seconds a child has after SIGINT (then after SIGTERM) before the next signal, when the
#: run is interrupted or a node failed.
STOP_GRACE_SIGINT = 10.0
#: After SIGINT at the end of a completed run: the reference and the controllers wait until
#: the recorder has acknowledged their data (node_runtime.ACK_TIMEOUT, 60 s), and the
#: recorder drains until they are gone; under load it can lag thousands of messages.
END_GRACE = 90.0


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
        self.params_file = None
        self.env = None
        #: nodes that died while flying and were restarted: (child, how it ended, sim time)
        self.replaced = []
        #: HFV_DONE payloads of the controllers (their rejected inputs)
        self.controller_done = {}
        #: controllers that died while flying with --on-fault fallback (the plant flies their channel)
        self.fallen = []
        #: dead children to restart -> CLOCK_MONOTONIC time their death was seen (--restart-delay)
        self.dead_since = {}
        #: --composed: controllers the composed process lost (HFV_LOST): (name, how, sim time)
        self.lost = []

    def _on_line(self, child: Child, line: str):
        kind, _, rest = line.partition(" ")
        name, _, payload = rest.partition(" ")
        if kind == FINISHED:
            child.finished = True
            return
        if kind == READY:
            with self.lock:
                self.ready.add(name)
            if child in self.children and self.scheduling and any(c.name == name for c, _, _ in self.replaced):
                scheduling.apply_one(child, self.config)  # a restarted node, once its endpoints match
        elif kind == DONE and name == "plant":
            self.done = json.loads(payload)
        elif kind == DONE and name in CONTROLLERS:
            self.controller_done[name] = json.loads(payload)
        elif kind == PROGRESS and name == "plant":
            self.progress = json.loads(payload)
        elif kind == FOXGLOVE_URL:
            foxglove_live.announce(payload, "run_graph")
        elif kind == LOST:
            t = (self.progress or {}).get("sim_time", 0.0)
            self.lost.append((name, payload, t))
            print(f"run_graph: fault: node {name} died ({payload}) at t = {t:.2f} s in the composed process; "
                  + ("it is re-created there" if self.config.on_fault == "restart" else
                     "the plant flies its channel by its fallback once its watchdog finds it silent"),
                  file=sys.stderr, flush=True)
        else:
            return
        self.wake.set()

    def start(self):
        env = self.env = child_env(self.domain, self.workdir)
        params = self.params_file = write_params_file(self.config.node_parameters(), self.workdir)
        ros_args = ["--ros-args", "--params-file", str(params), "--log-level", "warn"]
        if self.config.composed:
            cmd = [sys.executable, "-m", "hfv_bringup.composed"] + ([] if self.config.record else ["--no-recorder"])
            self.children.append(Child("composed", cmd + ros_args, env, self._on_line))
        else:
            for name in self.config.nodes:
                self.commands[name] = [sys.executable, "-m", NODES[name]] + ros_args
                self.children.append(Child(name, self.commands[name], env, self._on_line))
        if self.config.foxglove is not None:
            self.children.append(Child(foxglove_live.NODE, [sys.executable, "-m", foxglove_live.MODULE] + ros_args,
                                       env, self._on_line))

    def restart_dead(self, sim_time: float) -> None:
        """A node that died while flying and can be restarted is started again, --restart-delay
        s after its death was seen: the recorder always (it continues the same bag:
        recorder_node continue_bag), a controller with --on-fault restart (it rejoins at the
        step the plant waits for: controller_node rejoin)."""
        now = time.monotonic()
        for c in list(self.children):
            if c.alive() or c.signalled is not None or c in self.fallen:
                continue
            how = describe_exit(c)
            if c.name in CONTROLLERS and self.config.on_fault == "fallback":
                print(f"run_graph: fault: node {c.name} died ({how}) at t = {sim_time:.2f} s; the plant flies its "
                      "channel by its fallback once its watchdog finds it silent", file=sys.stderr, flush=True)
                self.fallen.append(c)
                continue
            if c.name == "recorder":
                extra = ["-p", "continue_bag:=true"]
            elif c.name in CONTROLLERS and self.config.on_fault == "restart":
                extra = ["-p", "rejoin:=true", "-p", f"rejoin_detail:={c.name} {how}, restarted by run_graph"]
            else:
                continue
            if c not in self.dead_since:
                self.dead_since[c] = now
                delay = self.config.restart_delay
                print(f"run_graph: fault: node {c.name} died ({how}) at t = {sim_time:.2f} s; restarting it"
                      + (f" in {delay:g} s" if delay else ""), file=sys.stderr, flush=True)
            if now - self.dead_since[c] < self.config.restart_delay:
                continue
            c.wait_threads()
            self.children.remove(c)
            self.replaced.append((c, how, sim_time))
            with self.lock:
                self.ready.discard(c.name)
            self.children.append(Child(c.name, self.commands[c.name] + extra, self.env, self._on_line))

    def set_priorities(self):
        """Once every child is ready (see hfv_bringup.scheduling)."""
        self.scheduling, refused = scheduling.apply(self.children, self.config)
        if refused:
            print(f"run_graph: note: SCHED_FIFO not permitted here (needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at "
                  f"least {scheduling.RT_PRIORITY}); plant and controllers run at normal priority: a slower lockstep "
                  "flight, or in realtime more latency and maybe late commands (counted and reported); "
                  "--no-rt-priority skips the attempt", file=sys.stderr)

    def child(self, name: str) -> Child:
        if self.config.composed:
            return self.children[0]
        return next(c for c in self.children if c.name == name)

    def failed_children(self) -> list:
        return [c for c in self.children if not c.alive() and c.proc.returncode != 0
                and (c.signalled is None or c.crashed())
                and not c.teardown_timed_out() and c not in self.fallen and c not in self.dead_since]

    def wait_ready(self, timeout: float = READY_TIMEOUT):
        """Until every node has matched its peers (with --external, the external controllers
        among them: --external-timeout)."""
        external = self.config.external
        if external:
            timeout = self.config.external_timeout
        deadline = time.monotonic() + timeout
        while not self.ready.issuperset(self.config.nodes):
            if self.interrupted:
                return False
            self._raise_if_one_died()
            if time.monotonic() > deadline:
                missing = sorted(set(self.config.nodes) - self.ready)
                if external:
                    raise GraphError(
                        f"the external {' and '.join(external)} controller{'s' if len(external) > 1 else ''} did not "
                        f"match within {timeout:g} s "
                        f"(--external-timeout): {', '.join(missing)} still waiting for its endpoints. Start a node "
                        f"named {' and '.join(f'{ch}_controller' for ch in external)} in ROS domain {self.domain} "
                        "as printed above")
                raise GraphError(f"peers not matched after {timeout:.0f} s: {', '.join(missing)} not ready")
            self.wake.wait(0.05)
            self.wake.clear()
        if self.config.foxglove is not None and not self._start_foxglove(deadline - time.monotonic()):
            return False
        if self.config.start_gate is not None and not self._wait_gate(self.config.start_gate):
            return False
        for c in self.children:
            c.remember_shm()
        self.set_priorities()
        return True

    def _raise_if_one_died(self) -> None:
        """Before the start: a node that has exited ends the start-up, named with its output."""
        dead = [c for c in self.children if not c.alive()]
        if dead:
            raise GraphError("node(s) exited before the start: " + ", ".join(
                f"{c.name} (exit {c.proc.returncode})\n{c.tail()}" for c in dead))

    def _wait_gate(self, gate: Path) -> bool:
        """--start-gate: every node is ready; fly once ``gate`` exists (False: interrupted)."""
        while not gate.exists():
            if self.interrupted:
                return False
            self._raise_if_one_died()
            self.wake.wait(0.05)
            self.wake.clear()
        return True

    def _start_foxglove(self, timeout: float) -> bool:
        bridge = next(c for c in self.children if c.name == foxglove_live.NODE)
        try:
            return foxglove_live.start_and_wait(bridge, lambda: foxglove_live.NODE in self.ready,
                                                lambda: self.interrupted, self.wake, self.config.foxglove_wait,
                                                max(timeout, 1.0))
        except RuntimeError as exc:
            raise GraphError(str(exc)) from None

    def fly(self, on_progress) -> None:
        """Tell the plant to start; wait until it is done, a node fails or a signal arrives."""
        self.cpu_start = {c.name: c.cpu_seconds() for c in self.children}
        self.child("plant").send_and_close(START_WORD)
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

    def stop_all(self):
        """Plant first, recorder last: each group exits before the next is told to (after a
        fault or a signal, plant, reference, controllers and recorder together).

        The reference and the controllers leave once the recorder has acknowledged their
        data; the recorder then drains until no publisher is left and its queue is empty.
        """
        completed = self.done is not None and not self.interrupted and not self.done.get("failure")
        grace = END_GRACE if completed else STOP_GRACE_SIGINT
        data_nodes = ["reference", "velocity_controller", "altitude_controller"]
        if self.config.composed:
            stop_groups(self.children, [["composed"], [foxglove_live.NODE]], grace)
        elif completed:
            stop_groups(self.children, [["plant"], data_nodes, ["recorder"], [foxglove_live.NODE]], grace)
        else:  # nothing more to fly: all at once within the 5 s of a fault stop (the recorder drains
            # until the others' writers have left, so it still gets everything they sent)
            stop_groups(self.children, [["plant", "recorder"] + data_nodes, [foxglove_live.NODE]], grace)
        killed = [c for c in self.children
                  if c.signalled in ("SIGTERM", "SIGKILL") or (c.proc.returncode or 0) < 0]
        killed += [c for c, _, _ in self.replaced] + self.fallen
        return remove_shm_of(killed, self.domain)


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
        f"{config.rate:g} Hz (/clock {config.clock_rate:g} Hz), laws " + " ".join(
            f"{ch}={'external' if ch in config.external else config.laws[ch]}" for ch in CHANNELS)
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
        if config.external:
            print(external_instructions(config, graph.env, graph.params_file), flush=True)
        t_launch = time.perf_counter()
        if graph.wait_ready():
            graph.ready_time = time.perf_counter() - t_launch
            say(f"run_graph: all nodes matched their peers in {graph.ready_time:.2f} s; flying")
            graph.fly(progress)
            completed = graph.done is not None and not graph.done.get("failure") and not graph.interrupted
            if config.record and completed:  # while the nodes stop: the scorer's imports, its typestore (0.15 s)
                threading.Thread(target=load_scorer, name="hfv-load-scorer", daemon=True).start()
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
    watchdog = stats.get("failure")  # the plant's watchdog ended the run: a silent controller
    if watchdog:  # the plant exited 1 on purpose: its line says why, the plant did not crash
        failed = [c for c in failed if c.name != "plant" or c.proc.returncode != 1]
    if failed:
        for c in failed:
            print(f"run_graph: node {c.name} failed ({describe_exit(c)}); the end of its stderr:\n{c.tail()}",
                  file=sys.stderr)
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
    if config.on_fault == "restart":
        for name, how, t in graph.lost:
            print(f"run_graph: recovered: node {name} ({how}) at t = {t:.2f} s was re-created in the composed "
                  "process and rejoined", file=sys.stderr)
    for b in stats.get("bridged", []):
        print(f"run_graph: the plant's fallback bridged the {b['channel']} channel over steps {b['first']}..{b['last']} "
              "until its controller was heard again", file=sys.stderr)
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
              f"{stats['late']['velocity']} velocity, {stats['late']['altitude']} altitude; faults {stats['faults']}; rejected commands "
              + (", ".join(f"{n} {kind}" for kind, n in stats.get("rejected", {}).items() if n) or "none"))
    rejected_inputs = [f"{n} {what} ({name})" for name, done in sorted(graph.controller_done.items())
                       for what, n in done.get("rejected", {}).items() if n]
    if rejected_inputs:
        print("run_graph: rejected inputs: " + ", ".join(rejected_inputs))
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
    if bag_ok and (failed or failure or watchdog or graph.interrupted):  # within the 5 s of a stop: no scoring
        print(f"run_graph: bag {config.bag} (complete up to the stop; not scored: scripts/score_bag.py scores it)")
    elif bag_ok:
        print(f"run_graph: bag {config.bag}")
        print_score(config.bag)
    elif config.record:
        print(f"run_graph: no complete bag at {config.bag}", file=sys.stderr)
    verdict = stats.get("verdict")
    if verdict:
        print(f"run_graph: DEPARTED: {verdict}", file=sys.stderr)
    if failed or watchdog:
        print("run_graph: stopped on a fault: " + "; ".join([f"node {c.name} {describe_exit(c)}" for c in failed]
                                                            + ([watchdog] if watchdog else []))
              + f" (t = {(graph.progress or {}).get('sim_time', 0.0):.2f} s)", file=sys.stderr)
    fellback = stats.get("fallback") or {}
    if fellback:
        dead = "; ".join([f"node {c.name} {describe_exit(c)}" for c in graph.fallen]
                         + [f"node {name} ({how})" for name, how, _ in graph.lost]) or "a silent controller"
        print("run_graph: completed under fallback (exit 4): " + ", ".join(
            f"{ch} flown by the plant's fallback from step {fb['step']} for {fb['steps']} steps"
            for ch, fb in fellback.items()) + f", after {dead}", file=sys.stderr)
    if failed or failure or watchdog:
        return 1
    if verdict:
        return EXIT_DEPARTED
    if graph.interrupted:
        return 130 if graph.interrupted == "SIGINT" else 143
    if fellback:
        return EXIT_FALLBACK
    return 0


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return run(args)
    except GraphError as exc:
        print(f"run_graph: {exc}", file=sys.stderr)
        return 2
