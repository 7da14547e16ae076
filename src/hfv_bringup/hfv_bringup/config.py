"""run_graph's command line and the configuration of one run (what each node is told)."""
from __future__ import annotations

import argparse
import json
import math
import re
import time
from pathlib import Path

from hfv_runtime.contract import CHANNELS, TOPIC_EVENTS, TOPICS, command_deadline

from . import foxglove_live
from .errors import GraphError

NODES = {  # name -> module run with python -m (process mode)
    "recorder": "hfv_tools.recorder_node",
    "reference": "hfv_control.reference_node",
    "velocity_controller": "hfv_control.velocity_controller_node",
    "altitude_controller": "hfv_control.altitude_controller_node",
    "plant": "hfv_plant.plant_node",
}
#: Publishers the recorder waits for before it reports ready (the events: plant and controllers).
RECORDER_EXPECTS = {topic: 3 if topic == TOPIC_EVENTS else 1 for topic in TOPICS}
#: --external: which channels a controller of the user's own flies (run_graph starts the rest)
EXTERNAL = {"velocity": ("velocity",), "altitude": ("altitude",), "both": CHANNELS}
#: Seconds run_graph waits for an external controller to match, unless --external-timeout says
EXTERNAL_TIMEOUT = 120.0
#: /clock rate unless --clock-rate says otherwise (measured: docs/graph.md): fewer wake-ups
#: of the five /clock readers, a faster lockstep flight and a lower realtime latency.
CLOCK_RATE = 20.0


#: --on-fault choices: what the death of a controller while flying does
ON_FAULT = ("stop", "restart", "fallback")
#: The plant's lockstep watchdog (s of wall time without the commands of the step it waits
#: for): a silent controller ends the run. Far above a step's round trip (about 1 ms) and the
#: stalls of a loaded machine (tens of ms); with --on-fault restart it must outlast a
#: restart (a process start, its discovery, the rejoin: seconds under load).
COMMAND_TIMEOUT = 3.0
RESTART_COMMAND_TIMEOUT = 30.0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="run_graph.py",
        description="Fly the flexible hypersonic vehicle as a ROS 2 graph (plant, reference, "
                    "velocity and altitude controllers, recorder), record the run as a bag and "
                    "print its score. See docs/graph.md.")
    p.add_argument("--scenario", metavar="FILE", help="scenario YAML (default: the paper's, hfv_plant/scenarios/paper.yaml)")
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
    p.add_argument("--foxglove", nargs="?", type=int, const=foxglove_live.DEFAULT_PORT, metavar="PORT",
                   help=f"serve the run live to Foxglove over its WebSocket protocol on 127.0.0.1:PORT (default "
                        f"{foxglove_live.DEFAULT_PORT}; 0: any free port; the address is printed): every topic with "
                        "its ROS 2 schema, plus derived signals (docs/foxglove/README.md)")
    p.add_argument("--foxglove-wait", action="store_true",
                   help="with --foxglove: start flying only once a Foxglove client has subscribed to /hfv/state "
                        "(a lockstep run is over in seconds)")
    p.add_argument("--on-fault", choices=ON_FAULT, default="stop",
                   help="when a controller dies or goes silent while flying (the plant's watchdog: in lockstep 3 s of "
                        "wall time without the commands of a step, in realtime the DDS deadline QoS of the command "
                        "topics, 10 periods and at least 0.5 s): 'stop' the run (within seconds, complete bag, exit 1, "
                        "the last line names the node); 'fallback': the plant flies the channel by its documented "
                        "safe command to the end (exit 4); 'restart' it: it rejoins bumplessly from the current state "
                        "and the last applied command (in lockstep at the step the plant waits for; in realtime the "
                        "plant bridges with the fallback meanwhile), and the run flies on. A dead recorder is always "
                        "restarted into a continuation of the bag (process mode). With --composed (one process) a "
                        "controller whose callback raises is the node lost: 'fallback' and 'restart' (the node "
                        "re-created in the process) as above. Default: stop")
    p.add_argument("--restart-delay", type=float, default=0.0, metavar="S",
                   help="wait S s of wall time after a node's death before restarting it (a restarted recorder, "
                        "a controller with --on-fault restart; as ros2 launch's respawn_delay): a node that dies "
                        "at once again is not restarted in a tight loop. Default: 0")
    p.add_argument("--start-gate", metavar="FILE",
                   help="once every node is ready, start flying only when FILE exists: an observer of your own "
                        "(a fault injector, a recorder) joins the domain first, since a lockstep flight lasts "
                        "seconds of wall time")
    p.add_argument("--external", choices=tuple(EXTERNAL), metavar="CHANNEL",
                   help="start everything but this channel's controller (velocity, altitude or both): a node of "
                        "your own flies it. run_graph prints what it must subscribe to and publish, the domain to "
                        "join and the command that starts ours in its place, waits for it to match "
                        "(--external-timeout), then flies and records as usual (docs/graph.md, 'Your own node')")
    p.add_argument("--external-timeout", type=float, default=EXTERNAL_TIMEOUT, metavar="S",
                   help=f"with --external: s of wall time to wait for the external node to match (default "
                        f"{EXTERNAL_TIMEOUT:g})")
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

class RunConfig:
    """Everything a run needs, resolved from the command line and the scenario."""

    def __init__(self, args: argparse.Namespace):
        from hfv_control.laws import LawPluginError, load_plugins
        from hfv_control.scenario import load_scenario

        try:
            load_plugins()
        except LawPluginError as exc:
            raise GraphError(str(exc)) from None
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
        from hfv_control.laws import available_laws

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
        self.restart_delay = float(args.restart_delay)
        if not (self.restart_delay >= 0 and math.isfinite(self.restart_delay)):
            raise GraphError(f"--restart-delay must be a number of seconds >= 0, got {args.restart_delay}")
        if self.restart_delay and self.composed:
            raise GraphError("--restart-delay needs process mode (--composed has one process)")
        #: channels flown by a controller of the user's own (--external): not started here
        self.external = EXTERNAL[args.external] if args.external else ()
        self.external_timeout = float(args.external_timeout)
        if self.external and self.composed:
            raise GraphError("--external needs process mode (--composed starts every node in one process)")
        if not (self.external_timeout > 0 and math.isfinite(self.external_timeout)):
            raise GraphError(f"--external-timeout must be a positive number of seconds, got {args.external_timeout}")
        self.rt_priority = not args.no_rt_priority
        #: lockstep only: in realtime the velocity controller then waits for the plant's
        #: bookkeeping after each publish (a higher p99 latency: docs/graph.md)
        self.cpu_pinning = not args.no_cpu_pinning and not self.composed and not self.realtime
        self.record = not args.no_record
        self.start_gate = Path(args.start_gate) if args.start_gate else None
        self.foxglove = args.foxglove
        self.foxglove_wait = bool(args.foxglove_wait)
        if self.foxglove_wait and self.foxglove is None:
            raise GraphError("--foxglove-wait needs --foxglove")
        if self.foxglove is not None:
            try:
                foxglove_live.check_port(self.foxglove)
            except ValueError as exc:
                raise GraphError(str(exc)) from None
        #: Every node started reports HFV_READY once its endpoints have matched their peers.
        self.nodes = [name for name in NODES if (self.record or name != "recorder")
                      and name not in (f"{ch}_controller" for ch in self.external)]
        stamp = time.strftime("%Y%m%d-%H%M%S")
        self.bag = None
        if args.bag and not self.record:
            raise GraphError("--bag and --no-record contradict each other")
        if self.record:
            names = ["external" if ch in self.external else self.laws[ch] for ch in CHANNELS]
            self.bag = Path(args.bag) if args.bag else Path.cwd() / "runs" / f"{stamp}-{names[0]}-{names[1]}"
            if self.bag.exists():
                raise GraphError(f"bag path {self.bag} exists already: choose another --bag")

    @property
    def steps(self) -> int:
        """N: the run's last step (x_N gets no command), as the nodes compute it (run_parameters)."""
        return round(self.duration * self.rate)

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
            # an external controller's law is what its commands say: the score names the laws from them
            "laws": {} if self.external else dict(self.laws), "external": list(self.external),
            "swaps": self.all_swaps(),
            "uncertainty": self.uncertainty, "uncertainty_start": sc.uncertainty.start,
            "rate_factor": self.rate_factor if self.realtime else None, "composed": self.composed,
            "clock_rate": self.clock_rate,
        }

    def recorder_expects(self) -> dict:
        """Publishers per topic the recorder (and the Foxglove bridge) wait for: an external
        controller need not publish events."""
        return dict(RECORDER_EXPECTS, **{TOPIC_EVENTS: RECORDER_EXPECTS[TOPIC_EVENTS] - len(self.external)})

    def node_parameters(self) -> dict:
        """ROS parameters of each node (the params file's content)."""
        # one scenario file for every node, read by the simulator's loader; only what the
        # command line overrides is passed beside it
        common_control = {"scenario": self.scenario_path, "rate": self.rate, "duration": self.duration,
                          "expect_recorder": self.record}
        # realtime watchdog: the command topics' DDS deadline, offered by the controllers, requested by the plant
        watchdog = {"mode": self.mode, "command_deadline": command_deadline(self.rate, self.rate_factor)}
        params = {
            "plant": {
                **common_control, "mode": self.mode, "rate_factor": self.rate_factor,
                "uncertainty": bool(self.uncertainty), "clock_rate": self.clock_rate,
                "autostart": False, "exit_when_done": True, "on_fault": self.on_fault,
                "command_deadline": watchdog["command_deadline"], "external_controllers": len(self.external),
                # lockstep watchdog (plant_node): with --on-fault restart, long enough for a restart
                "command_timeout": RESTART_COMMAND_TIMEOUT if self.on_fault == "restart" else COMMAND_TIMEOUT,
            },
            "reference": dict(common_control),
        }
        if self.record:
            params["recorder"] = {"bag_path": str(self.bag), "storage": "mcap",
                                  "metadata_json": json.dumps(self.metadata(), sort_keys=True),
                                  "expect_publishers": [f"{topic}={n}" for topic, n in self.recorder_expects().items()]}
        if self.foxglove is not None:
            params[foxglove_live.NODE] = foxglove_live.parameters(self.foxglove, self.recorder_expects(), self.foxglove_wait)
        for ch in CHANNELS:
            p = dict(common_control, law=self.laws[ch], scenario_swaps=False, **watchdog)
            if self.swaps[ch]:
                p["swaps"] = [f"{t!r}={law}" for t, law in self.swaps[ch]]
            if ch in self.external:  # ours, started by hand in its place, leaves at the end by itself
                p["exit_when_done"] = True
            params[f"{ch}_controller"] = p
        return params


def write_params_file(params: dict, folder: Path) -> Path:
    """A ROS 2 parameters YAML with one section per node."""
    import yaml

    path = folder / "params.yaml"
    path.write_text(yaml.safe_dump({name: {"ros__parameters": p} for name, p in params.items()},
                                   default_flow_style=False))
    return path
