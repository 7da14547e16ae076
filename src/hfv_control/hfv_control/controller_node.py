"""What the velocity_controller and altitude_controller nodes share: one channel's law as a node.

Per step (timing convention, docs/architecture.md): once x_k (/hfv/state) and r_k
(/hfv/reference, published ahead and buffered here by step) are both in, the active law
computes u_k = law.step(x_k, r_k), published with the same ``step`` and stamp t_k.

The law is the ROS parameter ``law``; setting it through the standard parameter services
(``/<node>/set_parameters``) is validated against the law registry (an unknown name is
rejected with the reason) and the switch takes effect at the next step boundary,
bumplessly: ``new.initialize(x_k, r_k, u_{k-1})`` before ``new.step(x_k, r_k)``. Scheduled
swaps (the scenario's unless ``scenario_swaps:=false``, plus parameter ``swaps`` with
entries "T=LAW") apply at the first step with t_k >= T, so they
are deterministic in lockstep. Every switch is an Event of kind 'switch' stamped t_k.

The arithmetic is the offline simulator's (hfv_sim.simulator; same core calls: law_factory and
initial_inputs, same order, float64 fields), so a lockstep graph run equals an offline
run of the same scenario; like the simulator, the last state x_N (N = duration*rate) gets
no command.
"""
from __future__ import annotations

import functools
import math
import time
from operator import itemgetter
from typing import NamedTuple

from rcl_interfaces.msg import ParameterDescriptor, ParameterType, SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from hfv_msgs.msg import AltitudeCommand, Event, Reference, State, VelocityCommand
from hfv_control.channel import REJECTED_INPUT_KINDS, ChannelRunner, check_input, law_factory
from hfv_control.laws import DIAGNOSTICS, PlantState, ReferenceSample, available_laws
from hfv_control.run_parameters import declare_run
from hfv_runtime import node_runtime as rt
from hfv_runtime.cdr import FlatReader
from hfv_plant.scenario import default_params, initial_inputs
from hfv_plant.sensors import measurement
from hfv_runtime.contract import COMMAND_FIELD, REFERENCE_FIELDS, SENSED_FIELDS, STATE_X_FIELDS

COMMAND_TYPE = {"velocity": VelocityCommand, "altitude": AltitudeCommand}
READY_PERIOD = 0.005


#: A restarted controller (``rejoin:=true``) takes the state the plant waits for from the
#: plant's TRANSIENT_LOCAL history: in lockstep the newest one, once none has come for
#: REJOIN_QUIET s (the plant waits for this controller's command, so nothing newer can come
#: meanwhile); in realtime (the plant flies the channel by its fallback meanwhile) the newest
#: at once, initialised from the fallback's command the plant applied last.
REJOIN_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE,
                        durability=DurabilityPolicy.TRANSIENT_LOCAL)
REJOIN_QUIET = 0.5


def parse_swaps(entries, channel: str) -> list:
    """["T=LAW", ...] -> [(T, LAW)] (checked by the channel runner)."""
    out = []
    for entry in entries:
        entry = str(entry).strip()
        if not entry:
            continue
        t_text, sep, law = entry.partition("=")
        try:
            t = float(t_text)
        except ValueError:
            t = math.nan
        if not sep or not math.isfinite(t) or t < 0:
            raise ValueError(f"{channel} swap {entry!r}: expected 'T=LAW' with T >= 0 seconds")
        out.append((t, law))
    return out


class Stamped(NamedTuple):
    """What a controller keeps of a message besides its sample: its step and header stamp."""

    step: int
    sec: int
    nanosec: int


def _picker(reader: FlatReader, *names: str):
    return itemgetter(*[reader.index(n) for n in names])


# The controllers subscribe raw and read the fields straight from the CDR bytes
# (hfv_runtime.cdr: rclpy's message objects cost more than the law): each group in one call.
_STATE = FlatReader(State)
_STATE_STAMP = _picker(_STATE, "step", "header.stamp.sec", "header.stamp.nanosec")
_STATE_X = _picker(_STATE, *STATE_X_FIELDS, "angle_of_attack", "dynamic_pressure", "uncertainty_factor",
                   "throttle_applied", "elevator_applied")
_SENSED = _picker(_STATE, *SENSED_FIELDS)
_REFERENCE = FlatReader(Reference)
_REFERENCE_STAMP = _picker(_REFERENCE, "step", "header.stamp.sec", "header.stamp.nanosec")
_REFERENCE_FIELDS = _picker(_REFERENCE, *REFERENCE_FIELDS)


def plant_state(data: bytes, dt: float, g: float) -> tuple[Stamped, PlantState]:
    """x_k from a State message's CDR bytes, with the sensors' readings (their derived rates
    computed here, with gravity ``g``, as the plant does); t_k = k*dt as the plant computes it."""
    v = _STATE.read(data)
    stamp = Stamped(*_STATE_STAMP(v))
    k = stamp.step
    return stamp, PlantState(k, k * dt, *_STATE_X(v), measurement(_SENSED(v), g))


def reference_sample(data: bytes, dt: float) -> tuple[Stamped, ReferenceSample]:
    """r_k from a Reference message's CDR bytes."""
    v = _REFERENCE.read(data)
    stamp = Stamped(*_REFERENCE_STAMP(v))
    k = stamp.step
    return stamp, ReferenceSample(k, k * dt, *_REFERENCE_FIELDS(v))


class ControllerNode(Node):
    """One channel's controller; subclasses set ``channel`` and the node name."""

    channel = ""

    def __init__(self, **kwargs):
        kwargs["parameter_overrides"] = rt.sim_time_overrides(kwargs.get("parameter_overrides"))
        super().__init__(f"{self.channel}_controller", **kwargs)
        ch = self.channel
        run = declare_run(self)
        self.scenario = run.scenario
        self.dt = run.dt
        #: gravity of the derived rates (the laws' model data, as the simulator's plant by default)
        self.g = default_params().g
        default_law = self.scenario.laws[ch]
        law_name = self.declare_parameter(
            "law", default_law,
            ParameterDescriptor(type=ParameterType.PARAMETER_STRING,
                                description=f"{ch} law, one of {', '.join(available_laws(ch))}; "
                                            "a change takes effect at the next step, bumplessly")).value
        swaps = self.declare_parameter(
            "swaps", [""], ParameterDescriptor(type=ParameterType.PARAMETER_STRING_ARRAY, read_only=True,
                                               description="scheduled switches 'T=LAW' (t_k >= T)")).value
        scenario_swaps = self.declare_parameter("scenario_swaps", True).value
        rec = 1 if self.declare_parameter("expect_recorder", True).value else 0
        #: restarted by run_graph after a crash: rejoin at the step the plant waits for
        self.rejoin = bool(self.declare_parameter("rejoin", False).value)
        self.rejoin_detail = str(self.declare_parameter("rejoin_detail", "").value)
        #: leave once the run's last state is in (a controller started by hand beside run_graph
        #: --external: nobody stops it; run_graph stops its own controllers with SIGINT)
        self.exit_when_done = bool(self.declare_parameter("exit_when_done", False).value)
        #: realtime: the plant does not wait, so a rejoin answers the newest state at once
        self.realtime = self.declare_parameter("mode", "lockstep").value == "realtime"
        #: realtime: the command writer's deadline (the plant's watchdog, contract.command_deadline)
        deadline = float(self.declare_parameter("command_deadline", 0.0).value) if self.realtime else 0.0
        self.newest = None
        self.newest_at = 0.0
        own = [(s.t, s.law) for s in self.scenario.swaps if s.channel == ch] if scenario_swaps else []
        #: trim inputs for a State whose applied inputs are NaN; computed (scipy) only then
        self.runner = ChannelRunner(ch, law_factory(self.scenario, ch, self.dt), law_name,
                                    run.steps, own + parse_swaps(swaps, ch),
                                    functools.partial(initial_inputs, self.scenario))
        self.states = {}
        self.refs = {}
        #: rejected inputs (check_input) per message and kind, reported at the end
        self.rejected = {f"{what} {kind}": 0 for what in ("state", "reference") for kind in REJECTED_INPUT_KINDS}
        self.field = COMMAND_FIELD[ch]
        self.diag_fields = DIAGNOSTICS[ch]
        #: the one command message, refilled per step (publish serialises it at once)
        self.command = COMMAND_TYPE[ch]()

        #: this node's command writer's GID (hex), stamped in each command: the plant's identity check
        self.identity = ""
        #: writers the graph attributes to this node's name before this node has one: a lost
        #: predecessor's (a dead process's, or one --composed keeps), never this node's identity
        self.not_mine = rt.publisher_gids(self, rt.TOPIC_COMMAND[ch], self.get_name())
        self.pub_command = self.create_publisher(COMMAND_TYPE[ch], rt.TOPIC_COMMAND[ch], rt.command_qos(deadline, reader=False))
        self.pub_events = self.create_publisher(Event, rt.TOPIC_EVENTS, rt.DATA_QOS)
        self.sub_state = self.create_subscription(State, rt.TOPIC_STATE, self._on_state, rt.LIVE_QOS, raw=True)
        #: a rejoin's reader of the plant's newest past state, destroyed once rejoined: kept for
        #: the rest of a realtime run, its depth of 1 lost a state whenever two came before the
        #: executor took one (a command missing from the bag)
        self.sub_rejoin = (self.create_subscription(State, rt.TOPIC_STATE, self._on_state, REJOIN_QOS, raw=True)
                           if self.rejoin else None)
        #: the last step answered: a state at or before it (a rejoin's second copy) is not answered
        self.answered = -1
        self.sub_ref = self.create_subscription(Reference, rt.TOPIC_REFERENCE, self._on_reference,
                                                rt.REFERENCE_QOS, raw=True)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.readiness = rt.Readiness(self)
        self.readiness.expect(self.sub_state, 1)
        self.readiness.expect(self.sub_ref, 1)
        self.readiness.expect(self.pub_command, 1 + rec)
        self.readiness.expect(self.pub_events, rec)
        self._ready_timer = self.create_timer(READY_PERIOD, self._poll_ready,
                                              clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _poll_ready(self):
        if self.readiness.check() and not (self.rejoin and self._try_rejoin()):
            self.destroy_timer(self._ready_timer)

    def _try_rejoin(self) -> bool:
        """Rejoin once the newest state has settled: True while still waiting for it."""
        quiet = 0.0 if self.realtime else REJOIN_QUIET
        if self.newest is None or time.monotonic() - self.newest_at < quiet or self.newest[0].step not in self.refs:
            return True
        m, sample = self.newest
        k = m.step
        law_name, applied = self.runner.rejoin(sample, self.refs[k])
        self.rejoin = False
        self.destroy_subscription(self.sub_rejoin)   # rclpy defers it if its callback is running
        for kind, detail in (
                ("node_fault", self.rejoin_detail or f"{self.get_name()} had died"),
                ("recovery", f"{self.get_name()} rejoined at t = {k * self.dt:.6g} s (step {k}) with law "
                             f"{law_name}, initialised from the current state and the last applied command "
                             f"{applied!r}")):
            self._event(m, kind, detail)
        self.states[k] = (m, sample)
        self._compute()
        return False

    # -- parameters ---------------------------------------------------------------------------
    def _on_set_parameters(self, params) -> SetParametersResult:
        for p in params:
            if p.name != "law":
                continue
            laws = available_laws(self.channel)
            if not isinstance(p.value, str) or p.value not in laws:
                return SetParametersResult(
                    successful=False,
                    reason=f"unknown {self.channel} law {p.value!r}; available: {', '.join(laws)}")
        for p in params:
            if p.name == "law":
                self.runner.request(p.value)
                self.get_logger().info(f"law '{p.value}' requested: takes effect at the next step")
        return SetParametersResult(successful=True)

    # -- data -----------------------------------------------------------------------------------
    def _rejected(self, what: str, msg, sample) -> bool:
        """check_input's verdict on an arriving message: a rejected one is counted, reported
        (Event 'bad_message') and dropped; True if so."""
        kind, why = check_input(sample)
        if not kind:
            return False
        self.rejected[f"{what} {kind}"] += 1
        self._event(msg, "bad_message", f"{kind} {what} for step {msg.step} ({why}): rejected, not fed to the law")
        return True

    def _on_state(self, data: bytes):
        msg, sample = plant_state(data, self.dt, self.g)
        if self._rejected("state", msg, sample):
            return
        if self.rejoin:  # history first: keep the newest, answer it once it has settled
            if self.newest is None or msg.step > self.newest[0].step:
                self.newest, self.newest_at = (msg, sample), time.monotonic()
            if self.realtime and self.readiness.ready:
                self._try_rejoin()
            return
        if msg.step <= self.answered:
            return
        self.states[msg.step] = (msg, sample)
        self._compute()

    def _on_reference(self, data: bytes):
        msg, sample = reference_sample(data, self.dt)
        if self._rejected("reference", msg, sample):
            return
        self.refs[msg.step] = sample
        if msg.step in self.states:
            self._compute()

    def _compute(self):
        """Answer every buffered state whose reference is in, in step order (buffers: step ->
        the state's (Stamped, PlantState), the reference's ReferenceSample)."""
        while self.states:
            k = min(self.states)
            ref = self.refs.pop(k, None)
            if ref is None:
                return
            m, sample = self.states.pop(k)
            self._answer(m, sample, ref)

    def _answer(self, m: Stamped, sample: PlantState, ref: ReferenceSample):
        t0 = time.perf_counter()
        out = self.runner.step(sample, ref)
        self.answered = m.step
        if out is None:  # the run's last state: no command, as in the offline simulator
            if self.exit_when_done and hasattr(self, "run_stop"):
                self.run_stop.set("done")
            return
        cmd = out.command
        msg = self.command
        msg.header.stamp.sec, msg.header.stamp.nanosec = m.sec, m.nanosec
        msg.step = m.step
        setattr(msg, self.field, cmd.value)
        msg.law = out.law
        msg.saturated = bool(cmd.saturated)
        for name in self.diag_fields:
            setattr(msg, name, cmd.diagnostics[name])
        msg.compute_time = time.perf_counter() - t0
        if not self.identity:  # our own endpoint is in our graph view as soon as it exists
            self.identity = min(rt.publisher_gids(self, rt.TOPIC_COMMAND[self.channel], self.get_name()) - self.not_mine,
                                default="")
        msg.publisher_gid = self.identity
        self.pub_command.publish(msg)
        if out.switch is not None:
            self._switch_event(m, out.switch)

    def _event(self, m: Stamped, kind: str, detail: str, **fields) -> None:
        e = Event()
        e.header.stamp.sec, e.header.stamp.nanosec = m.sec, m.nanosec
        e.step = m.step
        e.source = self.get_name()
        e.kind = kind
        e.channel = self.channel
        e.detail = detail
        for name, value in fields.items():
            setattr(e, name, value)
        self.pub_events.publish(e)
        self.get_logger().info(detail)

    def _switch_event(self, m: Stamped, sw):
        self._event(m, "switch", sw.detail(), from_law=sw.from_law, to_law=sw.to_law,
                    command_before=sw.command_before, command_after=sw.command_after)

    def finish(self):
        """After the loop: wait for acks so a recorder gets the last commands and events; then
        ``HFV_DONE <node> {"rejected": ...}`` for run_graph's report."""
        rt.wait_acked([self.pub_command, self.pub_events])
        rt.report(rt.DONE, self.get_name(), {"rejected": self.rejected})
