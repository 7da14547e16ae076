"""The `plant` node: a thin ROS 2 shell over the plant's side of the loop (hfv_plant.loop).

Takes its run from one scenario file (parameter ``scenario``, loaded as the simulator
loads it; ``rate``, ``duration`` and ``uncertainty`` may override it; ``model_data`` and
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

import math
import time

from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMsg

from hfv_msgs.msg import AltitudeCommand, Event, State, VelocityCommand
from hfv_control.run_parameters import declare_run
from hfv_control.simulator import initial_condition, make_plant
from hfv_plant.loop import FALLBACK_LAW, CommandGate, PlantLoop
from hfv_plant.params import load_params
from hfv_runtime import node_runtime as rt
from hfv_runtime.contract import SENSED_FIELDS, STATE_X_FIELDS

#: Wall-clock period of the lockstep watchdog's check (command_timeout).
WATCHDOG_PERIOD = 0.1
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
            ("command_timeout", 0.0), ("on_fault", "stop"))}
        #: lockstep watchdog: with 'fallback' a silent channel is flown by the loop's Fallback rule
        self.on_fault_fallback = p["on_fault"] == "fallback"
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
        self.subs = [
            self.create_subscription(VelocityCommand, rt.TOPIC_COMMAND["velocity"],
                                     lambda m: self._on_command("velocity", m), rt.LIVE_QOS),
            self.create_subscription(AltitudeCommand, rt.TOPIC_COMMAND["altitude"],
                                     lambda m: self._on_command("altitude", m), rt.LIVE_QOS),
        ]
        rec = 1 if p["expect_recorder"] else 0
        #: readers each publisher must have again before the run ends (a restarted recorder)
        self.readers_at_end = [(self.pub_state, int(p["state_subscribers"]) + rec), (self.pub_events, rec),
                               (self.pub_clock, rec)]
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
        if not self.readiness.check():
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
        self.event("node_fault", why, missing[0], step=k)
        if self.on_fault_fallback:
            for ch in missing:
                self._fall_back(ch, why)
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
        msg_type = VelocityCommand if channel == "velocity" else AltitudeCommand
        pub = self.fallback_pubs[channel] = self.create_publisher(msg_type, rt.TOPIC_COMMAND[channel], rt.DATA_QOS)
        pub_state, n = self.readers_at_end[0]
        self.readers_at_end[0] = (pub_state, n - 1)
        self.readers_at_end.append((pub, self.readers_at_end[1][1]))

    def _publish_fallback(self, k: int) -> None:
        """The fallback commands of step k, as the controllers publish theirs."""
        for channel, pub in self.fallback_pubs.items():
            m = VelocityCommand() if channel == "velocity" else AltitudeCommand()
            rt.set_step_stamp(m.header.stamp, k, self.plant.dt)
            m.step, m.law = k, FALLBACK_LAW
            setattr(m, "throttle" if channel == "velocity" else "elevator", self.loop.fallbacks[channel].command(k))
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
        if not self.started or channel in self.loop.fallbacks:
            return  # a fallen channel's controller is not heard again (nor the plant's own fallback)
        current = self.plant.k
        bad = self.gate.check(step, current, step in self.commands[channel], self.mode == "realtime")
        if bad:
            self.event("bad_message", f"{bad} {channel} command for step {step} (law '{msg.law}'), the plant at "
                                      f"step {current}: rejected", channel, step=current)
            return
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
            if msg is None:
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
        self.wall_end = time.perf_counter()
        if self._step_timer is not None:
            self.destroy_timer(self._step_timer)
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
