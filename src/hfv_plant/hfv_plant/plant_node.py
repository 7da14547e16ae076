"""The `plant` node: a thin ROS 2 shell over the plant's side of the loop (hfv_plant.loop).

Takes its run from one scenario file (parameter ``scenario``: its plant's part, read by
hfv_plant.scenario, the loader the simulator's plant part goes through; ``rate``, ``duration``
and ``uncertainty`` may override it; ``model_data`` and
``uncertainty_coefficients`` change the truth model), starts from the scenario's trim and publishes /hfv/state (step k, stamp t_k = k/rate)
each step, and /clock = t_k right after it on the steps where a tick of ``clock_rate`` (Hz
of sim time; 0: every step) is due (state first: it is what the controllers wait for). Every
message carries its own stamp, so nothing but the nodes' clocks depends on /clock; fewer
ticks spare the five readers of /clock (each node's TimeSource, the recorder) a wake-up per
step, the largest cost of a lockstep step (docs/graph.md). Takes Phi from
/hfv/velocity/command and delta_e from /hfv/altitude/command. Timing convention:
docs/architecture.md.

* ``mode:=lockstep`` (default): step k is integrated only once both commands stamped
  ``step = k`` have arrived, so the run is deterministic and equals the offline simulator.
* ``mode:=realtime``: a wall-clock timer at rate*rate_factor steps the plant with a
  zero-order hold of the latest commands; each step whose commands had not arrived is
  reported (Event kind 'late_command') and counted, never hidden.

Faults (docs/faults.md): a command is kept only from the channel's controller (its
``publisher_gid`` is a writer of the node <channel>_controller in the ROS graph; else
CommandGate's 'foreign'; in lockstep a writer the graph does not name yet, such as a
restarted controller's, is given IDENTITY_GRACE s before it counts as foreign); the watchdog (lockstep: ``command_timeout`` s of wall time for the
commands of a step; realtime: the command readers' DDS deadline ``command_deadline``, with
liveliness events as the diagnosis) acts by ``on_fault``: stop the run, fly the channel by
the loop's Fallback rule, or (realtime 'restart') fly it so until the restarted controller
is heard again.

What a bad or missing command does and when the run ends are the loop's rules
(hfv_plant.loop.PlantLoop): a non-finite command is held at the last good one and reported
(Event 'fault'); a departure publishes its last state and an Event 'departure' with the
verdict, which HFV_DONE carries too (run_graph then exits with contract.EXIT_DEPARTED).

The run starts once every endpoint has matched its peers (and, with ``autostart:=false``,
once the supervisor writes ``start`` on stdin); after the last state x_N (N = duration*rate;
as in the offline simulator, x_N gets no command) the node waits until its data is
acknowledged, prints ``HFV_DONE plant {stats}`` and exits.
"""
from __future__ import annotations

import functools
import math
import time

from rclpy.clock import Clock, ClockType
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMsg

from hfv_msgs.msg import AltitudeCommand, Event, State, VelocityCommand
from hfv_plant.loop import FALLBACK_LAW, CommandGate, PlantLoop
from hfv_plant.params import load_params
from hfv_plant.run_parameters import declare_run
from hfv_plant.scenario import initial_condition, make_plant
from hfv_runtime import node_runtime as rt
from hfv_runtime.contract import SENSED_FIELDS, STATE_X_FIELDS

#: Wall-clock period of the lockstep watchdog's check (command_timeout).
WATCHDOG_PERIOD = 0.1
#: Lockstep: how long a command from a writer the ROS graph does not attribute yet may wait
#: for its identity (a restarted controller's writer is matched before the graph names its
#: node: its first command would be rejected and the plant, waiting for it, would hang), s.
IDENTITY_GRACE = 2.0
#: Wall-clock period of the readiness check before the start.
READY_PERIOD = 0.005


def percentiles(values: list) -> dict:
    """Median, p99 and max of a list of seconds (empty: zeros)."""
    if not values:
        return {"n": 0, "p50": 0.0, "p99": 0.0, "max": 0.0}
    s = sorted(values)
    return {"n": len(s), "p50": s[len(s) // 2], "p99": s[min(len(s) - 1, math.ceil(0.99 * len(s)) - 1)],
            "max": s[-1]}


def clock_due(k: int, per_step: float) -> bool:
    """Is a /clock tick due at step k (``per_step`` ticks per step, <= 1)? Step 0, then each
    step whose t_k reaches the next tick of the clock rate."""
    return k == 0 or math.floor(k * per_step + 1e-9) > math.floor((k - 1) * per_step + 1e-9)


class PlantNode(Node):
    """Publishes x_k and /clock, integrates under the commands of step k."""

    def __init__(self, **kwargs):
        kwargs["parameter_overrides"] = rt.sim_time_overrides(kwargs.get("parameter_overrides"))
        super().__init__("plant", **kwargs)
        run = declare_run(self)
        sc = run.scenario
        p = {name: self.declare_parameter(name, default).value for name, default in (
            ("mode", "lockstep"), ("rate_factor", 1.0), ("uncertainty", sc.uncertainty.enabled),
            ("clock_rate", 0.0), ("model_data", ""), ("uncertainty_coefficients", ""),
            ("autostart", True), ("expect_recorder", True), ("state_subscribers", 2), ("exit_when_done", True),
            ("command_timeout", 0.0), ("on_fault", "stop"), ("command_deadline", 0.0), ("external_controllers", 0))}
        #: 'stop' | 'fallback' | 'restart': what a silent or dead controller does (run_graph --on-fault)
        self.on_fault = p["on_fault"]
        #: realtime watchdog: s of wall time without a command on a channel (the DDS deadline
        #: QoS of the command topics, contract.command_deadline); 0: none
        self.command_deadline = float(p["command_deadline"]) if p["mode"] == "realtime" else 0.0
        #: lockstep watchdog: s of wall time the plant waits for the commands of a step (0: for ever)
        self.command_timeout = float(p["command_timeout"])
        if p["mode"] not in ("lockstep", "realtime"):
            raise ValueError(f"plant: mode must be 'lockstep' or 'realtime', got {p['mode']!r}")
        if not (p["rate_factor"] > 0 and math.isfinite(p["rate_factor"])):
            raise ValueError(f"plant: rate_factor must be a positive number, got {p['rate_factor']!r}")
        clock_rate = float(p["clock_rate"])
        if not (0.0 <= clock_rate <= run.rate):
            raise ValueError(f"plant: clock_rate must be 0 (every step) or a rate in Hz up to rate "
                             f"({run.rate}), got {p['clock_rate']!r}")
        #: /clock ticks per step: a tick is due at step k when k*q crosses an integer
        self.clock_per_step = clock_rate / run.rate if clock_rate else 1.0
        self.clock_published = 0
        self.mode = p["mode"]
        self.rate_factor = float(p["rate_factor"])
        # model_data: another data file for the plant (the truth); the controllers keep their own
        # nominal model. uncertainty_coefficients: comma-separated names; empty = all of eq. 60.
        params = load_params(p["model_data"]) if p["model_data"] else None
        names = [n.strip() for n in str(p["uncertainty_coefficients"]).split(",") if n.strip()]
        self.plant = make_plant(sc, bool(p["uncertainty"]), params, run.rate, names)
        self.steps = run.steps
        self.x0, self.held = initial_condition(sc, params)  # as the simulator
        self.loop = PlantLoop(self.plant, self.steps)
        self.gate = CommandGate()
        self.exit_when_done = bool(p["exit_when_done"])

        self.pub_state = self.create_publisher(State, rt.TOPIC_STATE, rt.DATA_QOS)
        self.pub_clock = self.create_publisher(ClockMsg, rt.TOPIC_CLOCK, rt.CLOCK_QOS)
        self.pub_events = self.create_publisher(Event, rt.TOPIC_EVENTS, rt.DATA_QOS)
        self.commands = {"velocity": {}, "altitude": {}}
        #: channel -> the plant's publisher of its fallback commands (once it fell back)
        self.fallback_pubs = {}
        self.latest = {"velocity": None, "altitude": None}
        #: channels whose controller has been heard (the realtime watchdog is armed for them)
        self.heard = set()
        #: channel -> perf_counter time of its controller's last command kept
        self.heard_at = {}
        #: identity check: channel -> GIDs of its controller's command writers (the ROS graph's
        #: view), the plant's own fallback writers' GIDs, the GID of a controller that fell silent
        self.controller_gids = {ch: set() for ch in self.commands}
        self.own_gids = set()
        self.silent_gid = {}
        #: lockstep: channel -> (command, arrival) from a GID the graph does not attribute yet;
        #: GIDs whose grace ran out (foreign: rejected at once from then on)
        self.unverified = {}
        self.foreign_gids = set()
        #: recovered fallbacks (--on-fault restart in realtime): channel, first and last step
        self.bridged = []
        qos = rt.command_qos(self.command_deadline, reader=True)
        self.subs = [self.create_subscription(msg_type, rt.TOPIC_COMMAND[ch], functools.partial(self._on_command, ch),
                                              qos, event_callbacks=self._watchdog_callbacks(ch))
                     for ch, msg_type in (("velocity", VelocityCommand), ("altitude", AltitudeCommand))]
        rec = 1 if p["expect_recorder"] else 0
        #: readers each publisher must have again before the run ends (a restarted recorder); not
        #: the state readers of controllers started outside run_graph (``external_controllers``,
        #: run_graph --external): they may leave once they have the last state
        self.readers_at_end = [(self.pub_state, int(p["state_subscribers"]) + rec - int(p["external_controllers"])),
                               (self.pub_events, rec), (self.pub_clock, rec)]
        self.readiness = rt.Readiness(self)
        self.readiness.expect(self.pub_state, int(p["state_subscribers"]) + rec)
        self.readiness.expect(self.subs[0], 1)
        self.readiness.expect(self.subs[1], 1)
        self.readiness.expect(self.pub_events, rec)
        self.readiness.expect(self.pub_clock, rec)
        self.start_word = None if p["autostart"] else rt.stdin_word(rt.START_WORD)
        self.steady = Clock(clock_type=ClockType.STEADY_TIME)
        self._ready_timer = self.create_timer(READY_PERIOD, self._poll_start, clock=self.steady)
        self._step_timer = None
        self._identity_timer = None
        self.started = False
        self.done = False
        self.published_at = {}
        self.latency = {"velocity": [], "altitude": []}
        self.latency_by_step = {}
        self.late = {"velocity": 0, "altitude": 0}
        self.wall_start = None
        self._last_progress = 0.0
        self.wall_end = None
        #: why the run failed (the watchdog), for run_graph
        self.failure = None

    # -- start ----------------------------------------------------------------------------
    def _poll_start(self):
        if not self.readiness.check() or not all(self._trusted(ch, None) for ch in self.commands):
            return
        if self.start_word is not None and not self.start_word.is_set():
            return
        self.start()

    def start(self):
        """Publish x_0 and begin stepping (called once every peer is ready)."""
        if self.started:
            return
        self.started = True
        self.destroy_timer(self._ready_timer)
        self.wall_start = time.perf_counter()
        self._publish(self.loop.reset(self.x0, self.held))
        if self.mode == "realtime" and not self.done:
            period = self.plant.dt / self.rate_factor
            self._step_timer = self.create_timer(period, self._on_tick, clock=self.steady)
        elif self.command_timeout > 0 and not self.done:
            self._step_timer = self.create_timer(WATCHDOG_PERIOD, self._on_watchdog, clock=self.steady)
        if self.mode == "lockstep" and not self.done:
            self._identity_timer = self.create_timer(WATCHDOG_PERIOD / 2, self._recheck_identities, clock=self.steady)

    def _recheck_identities(self, flush: bool = False) -> None:
        """Lockstep: a deferred command is handled once the graph attributes its writer to the
        channel's controller, or (then as foreign) after IDENTITY_GRACE s or at the end."""
        now = time.perf_counter()
        for channel, (msg, since) in list(self.unverified.items()):
            trusted = self._trusted(channel, msg.publisher_gid)
            if trusted or flush or now - since > IDENTITY_GRACE:
                del self.unverified[channel]
                if not trusted:
                    self.foreign_gids.add(msg.publisher_gid)
                self._handle_command(channel, msg, now)

    def _watchdog_callbacks(self, channel: str):
        """Realtime: the DDS deadline and liveliness events of ``channel``'s command reader."""
        if not self.command_deadline:
            return None
        return SubscriptionEventCallbacks(deadline=functools.partial(self._on_deadline, channel),
                                          liveliness=functools.partial(self._on_liveliness, channel))

    def _trusted(self, channel: str, gid: str | None) -> bool:
        """Is ``gid`` a command writer of ``channel``'s controller (the node named
        <channel>_controller in the ROS graph)? None: is any known yet? The graph is asked again
        only for a GID not seen before (a restarted controller, or a foreign publisher)."""
        known = self.controller_gids[channel]
        if gid in known or (gid is None and known):
            return True
        known |= rt.publisher_gids(self, rt.TOPIC_COMMAND[channel], f"{channel}_controller")
        return gid in known if gid is not None else bool(known)

    def _on_deadline(self, channel: str, status) -> None:
        """Realtime: no command on ``channel`` for command_deadline s of wall time (DDS deadline
        QoS), once its controller had been heard: a fault (dead, stopped or silent)."""
        if not self.started or self.done or channel not in self.heard or channel in self.loop.fallbacks:
            return
        last = self.latest[channel].step if self.latest[channel] is not None else -1
        silent = time.perf_counter() - self.heard_at[channel]
        why = (f"watchdog: no {channel} command within the deadline of {self.command_deadline * 1e3:.0f} ms of wall "
               f"time (DDS deadline QoS; the last, for step {last}, came {silent * 1e3:.0f} ms ago, the plant at step "
               f"{self.plant.k}): {channel}_controller silent")
        self._channel_fault([channel], why, self.plant.k)

    def _on_liveliness(self, channel: str, status) -> None:
        """Realtime: a command writer lost its liveliness (its process, DDS threads included,
        died or stopped: no assertion within the lease): recorded, the diagnosis of a fault."""
        if self.started and not self.done and status.not_alive_count_change > 0:
            self.event("info", f"{channel} command writer not alive (DDS liveliness lease "
                               f"{rt.LIVELINESS_LEASE:g} s lost: its process died or is stopped)", channel)

    def _on_watchdog(self):
        """Lockstep: a controller that has not answered x_k within command_timeout s of wall
        time (alive but silent, or stopped) ends the run as a failure, named."""
        k = self.plant.k
        sent = self.published_at.get(k)
        if self.done or sent is None or time.perf_counter() - sent < self.command_timeout:
            return
        missing = [ch for ch in ("velocity", "altitude") if k not in self.commands[ch]]
        if not missing:
            return
        why = (f"watchdog: no {' and no '.join(missing)} command for step {k} (t = {k * self.plant.dt:.6g} s) "
               f"within {self.command_timeout:g} s of wall time: {', '.join(f'{ch}_controller' for ch in missing)} "
               "silent")
        self._channel_fault(missing, why, k)

    def _channel_fault(self, channels: list, why: str, k: int) -> None:
        """The watchdog found ``channels`` silent at step k: a 'node_fault' event, then by
        --on-fault: 'stop' ends the run as a failure, named; 'fallback' flies the channels by
        the loop's Fallback rule to the end; 'restart' in realtime does so until the restarted
        controller is heard again (in lockstep the plant waits for it: no time passes)."""
        self.event("node_fault", why, channels[0], step=k)
        if self.on_fault == "fallback" or (self.on_fault == "restart" and self.mode == "realtime"):
            for ch in channels:
                self._fall_back(ch, why)
            if self.mode == "lockstep":
                self._advance_if_complete()
            return
        self.failure = why
        self.done = True
        self._finish()

    def _fall_back(self, channel: str, why: str) -> None:
        """The loop's Fallback rule flies ``channel`` from step k on; the plant publishes each of
        its commands on the channel's topic (law 'fallback': the per-step mark in the bag). The
        silent controller's state reader is not waited for at the end."""
        e = self.loop.fall_back(channel, why)
        self.event(e.kind, e.detail, e.channel, step=e.step)
        if channel not in self.fallback_pubs:
            msg_type = VelocityCommand if channel == "velocity" else AltitudeCommand
            pub = self.fallback_pubs[channel] = self.create_publisher(msg_type, rt.TOPIC_COMMAND[channel], rt.DATA_QOS)
            self.readers_at_end.append((pub, self.readers_at_end[1][1]))
            self.own_gids |= rt.publisher_gids(self, rt.TOPIC_COMMAND[channel], self.get_name())
        if self.latest[channel] is not None:
            self.silent_gid[channel] = self.latest[channel].publisher_gid
        self._count_state_reader(-1)

    def _count_state_reader(self, change: int) -> None:
        pub_state, n = self.readers_at_end[0]
        self.readers_at_end[0] = (pub_state, n + change)

    def _recover(self, channel: str, msg) -> None:
        """Realtime, --on-fault restart: the restarted controller's first command for the step
        the plant is at or later ends the channel's fallback (a 'recovery' event)."""
        first = self.loop.fallbacks[channel].step0
        e = self.loop.recover(channel, f"{channel}_controller heard again (law '{msg.law}', step {msg.step})")
        self.bridged.append({"channel": channel, "first": first, "last": e.step - 1})
        self.event(e.kind, e.detail, e.channel, step=e.step)
        self._count_state_reader(+1)

    def _publish_fallback(self, k: int) -> None:
        """The fallback commands of step k, as the controllers publish theirs."""
        for channel in self.loop.fallbacks:
            pub = self.fallback_pubs[channel]
            m = VelocityCommand() if channel == "velocity" else AltitudeCommand()
            rt.set_step_stamp(m.header.stamp, k, self.plant.dt)
            m.step, m.law = k, FALLBACK_LAW
            m.publisher_gid = min(self.own_gids, default="")
            setattr(m, "throttle" if channel == "velocity" else "elevator", self.loop.fallback_command(channel))
            pub.publish(m)

    # -- publishing -------------------------------------------------------------------------
    def _publish(self, r):
        """x_k on /hfv/state, then t_k on /clock if due: the controllers' critical message goes first."""
        m = State()
        rt.set_step_stamp(m.header.stamp, r.step, self.plant.dt)
        m.step = r.step
        for name, value in zip(STATE_X_FIELDS, r.x):
            setattr(m, name, value)
        m.angle_of_attack = r.alpha
        m.dynamic_pressure = r.qbar
        m.uncertainty_factor = r.factor
        m.throttle_applied = r.Phi_applied
        m.elevator_applied = r.de_applied
        m.throttle_clipped = r.Phi_clipped
        m.elevator_clipped = r.de_clipped
        for name, value in zip(SENSED_FIELDS, r.measurement):   # the sensors' readings (not the derived rates)
            setattr(m, name, value)
        self.published_at[r.step] = time.perf_counter()
        self.published_at.pop(r.step - 100, None)
        self.pub_state.publish(m)
        if clock_due(r.step, self.clock_per_step):
            clock = ClockMsg()
            clock.clock = m.header.stamp
            self.pub_clock.publish(clock)
            self.clock_published += 1
        if r.step % 50 == 0:
            self._progress()
        if self.loop.over:
            self._end()

    def _progress(self):
        """``HFV_PROGRESS plant {sim_time, rtf}`` on stdout, at most every 0.25 s of wall time."""
        now = time.perf_counter()
        if now - self._last_progress >= 0.25:
            self._last_progress = now
            wall = now - self.wall_start
            rt.report(rt.PROGRESS, self.get_name(),
                      {"sim_time": self.plant.t, "rtf": self.plant.t / wall if wall > 0 else 0.0})

    def _end(self):
        """The run is over (its last state published): lockstep finishes now, realtime at the next tick."""
        self.done = True
        if self.loop.verdict:
            self.get_logger().error(self.loop.verdict)
        if self.mode == "lockstep":
            self._finish()

    def event(self, kind: str, detail: str, channel: str = "", step: int | None = None):
        step = self.plant.k if step is None else step
        e = Event()
        rt.set_step_stamp(e.header.stamp, step, self.plant.dt)
        e.step, e.source, e.kind, e.channel, e.detail = step, self.get_name(), kind, channel, detail
        self.pub_events.publish(e)
        text = f"{kind} at step {step}: {detail}"
        if kind in ("fault", "departure"):  # one call site per severity: rclpy refuses to mix them
            self.get_logger().error(text)
        elif kind in ("late_command", "bad_message"):
            self.get_logger().warning(text)
        else:
            self.get_logger().info(text)

    # -- commands ---------------------------------------------------------------------------
    def _on_command(self, channel: str, msg):
        now = time.perf_counter()
        step = msg.step
        sent = self.published_at.get(step)
        if sent is not None:
            self.latency[channel].append(now - sent)
            self.latency_by_step.setdefault(step, []).append(now - sent)
        self._handle_command(channel, msg, now)

    def _handle_command(self, channel: str, msg, now: float) -> None:
        """A command after its latency is counted: identity, fallback, the gate's step rules."""
        step, gid = msg.step, msg.publisher_gid
        if not self.started or gid in self.own_gids:
            return  # the plant's own fallback commands
        current = self.plant.k
        trusted = self._trusted(channel, gid)
        if (not trusted and self.mode == "lockstep" and not self.done and gid and gid not in self.foreign_gids
                and step >= current and channel not in self.unverified):
            self.unverified[channel] = (msg, now)   # the graph may not name a new writer's node yet
            return
        if trusted and channel in self.loop.fallbacks:
            if not (self.on_fault == "restart" and self.mode == "realtime" and step >= current
                    and gid != self.silent_gid.get(channel)):
                return  # a fallen channel's controller is not heard again, unless restarted
            self._recover(channel, msg)
        bad = self.gate.check(step, current, step in self.commands[channel], self.mode == "realtime", trusted)
        if bad:
            who = "" if trusted else f", publisher {gid or '(none)'}: not {channel}_controller's"
            self.event("bad_message", f"{bad} {channel} command for step {step} (law '{msg.law}'{who}), the plant at "
                                      f"step {current}: rejected", channel, step=current)
            return
        self.heard.add(channel)
        self.heard_at[channel] = now
        if step < current:
            return  # realtime: late, counted at its tick already
        self.commands[channel][step] = msg
        self.latest[channel] = msg
        if self.mode == "lockstep":
            self._advance_if_complete()

    def _advance_if_complete(self):
        """Lockstep: step k once each channel has its command of step k (or has fallen back)."""
        k = self.plant.k
        if self.done or not all(ch in self.loop.fallbacks or k in self.commands[ch] for ch in self.commands):
            return
        self._advance(*(self.commands[ch].pop(k, None) for ch in ("velocity", "altitude")))

    def _advance(self, v_msg, a_msg):
        """Step k under the commands of step k (None: none arrived, or fallen back: the loop's
        Fallback gives it); the loop's events, then x_{k+1}."""
        self._publish_fallback(self.plant.k)
        r, events = self.loop.advance(None if v_msg is None else v_msg.throttle,
                                      None if a_msg is None else a_msg.elevator,
                                      ("" if v_msg is None else v_msg.law, "" if a_msg is None else a_msg.law))
        for e in events:
            self.event(e.kind, e.detail, e.channel, step=e.step)
        if r is None:
            self._end()
            return
        self._publish(r)

    def _on_tick(self):
        """Realtime: integrate step k under the latest commands, late or not."""
        if self.done:
            self._finish()
            return
        k = self.plant.k
        msgs = {}
        for channel in ("velocity", "altitude"):
            msg = self.commands[channel].pop(k, None)
            if msg is None and channel not in self.loop.fallbacks:
                self.late[channel] += 1
                msg = self.latest[channel]
                got = "none yet" if msg is None else f"holding the command of step {msg.step}"
                self.event("late_command", f"{channel} command for step {k} not there at the tick ({got})",
                           channel, step=k)
            msgs[channel] = msg
        for channel in ("velocity", "altitude"):
            for old in [s for s in self.commands[channel] if s <= k]:
                del self.commands[channel][old]
        self._advance(msgs["velocity"], msgs["altitude"])  # the latest command, the held one if none yet

    # -- end ----------------------------------------------------------------------------------
    def _finish(self):
        if self.wall_end is not None:
            return
        self._recheck_identities(flush=True)   # a deferred foreign command is still counted
        self.wall_end = time.perf_counter()
        for timer in (self._step_timer, self._identity_timer):
            if timer is not None:
                self.destroy_timer(timer)
        if self.mode == "realtime":
            self.event("info", f"run over: {self.late['velocity']} late velocity and {self.late['altitude']} "
                               f"late altitude commands, {self.loop.faults} faults", step=self.plant.k)
        if self.failure:  # a silent controller's reader may never come back: only the acknowledgements
            rt.wait_acked(self._data_pubs())
        else:
            self._wait_for_readers()
        rt.report(rt.DONE, self.get_name(), self.stats())
        if self.exit_when_done and hasattr(self, "run_stop"):
            self.run_stop.set("done")

    def _wait_for_readers(self) -> None:
        """Until every publisher has its readers and they have acknowledged everything
        (bounded by rt.ACK_TIMEOUT, or a stop).

        Why: a recorder restarted by run_graph after a crash is resent the history it missed
        (TRANSIENT_LOCAL) only while the publishers live; the plant must not end the run
        before it has matched. The dead recorder's readers count until their lease ends
        (graph.FASTDDS_PROFILE), so the counts are checked again after the acknowledgements.
        Polled: no DDS event says that a reader matched."""
        deadline = time.monotonic() + rt.ACK_TIMEOUT.nanoseconds * 1e-9
        stop = getattr(self, "run_stop", None)
        pubs = self._data_pubs()
        while True:
            while not self._readers_there():
                if time.monotonic() > deadline or (stop is not None and stop.requested):
                    return
                time.sleep(0.01)
            rt.wait_acked(pubs)
            if self._readers_there():
                return

    def _readers_there(self) -> bool:
        return all(pub.get_subscription_count() >= n for pub, n in self.readers_at_end)

    def stats(self) -> dict:
        wall = (self.wall_end or time.perf_counter()) - (self.wall_start or time.perf_counter())
        sim = self.plant.t
        both = [max(v) for v in self.latency_by_step.values() if len(v) == 2]
        return {"mode": self.mode, "steps": self.plant.k, "sim_time": sim, "wall_time": wall,
                "rtf": sim / wall if wall > 0 else 0.0, "late": dict(self.late), "faults": self.loop.faults,
                "rejected": dict(self.gate.rejected),
                "fallback": {ch: {"step": fb.step0, "steps": self.plant.k - fb.step0}
                             for ch, fb in self.loop.fallbacks.items()},
                "bridged": self.bridged,
                "verdict": self.loop.verdict,
                "clock_rate": self.clock_per_step * self.plant.rate, "clock_published": self.clock_published,
                "latency": {"velocity": percentiles(self.latency["velocity"]),
                            "altitude": percentiles(self.latency["altitude"]), "both": percentiles(both)},
                "failure": self.failure}

    def _data_pubs(self) -> list:
        return [self.pub_state, self.pub_clock, self.pub_events, *self.fallback_pubs.values()]

    def finish(self):
        """After the loop: wait for acks so a recorder gets the last messages."""
        rt.wait_acked(self._data_pubs())


def main(args=None) -> int:
    return rt.main([PlantNode], args)


if __name__ == "__main__":
    rt.exit_process(main())
