"""The plant's side of the closed loop: every rule of a step that the plant owns.

``PlantLoop`` holds a Plant and applies, per step k, in this order:

* a command that is missing (None: none arrived in time, realtime) holds the last good
  command of its channel; one that is not finite is refused, the last good command is held
  and a 'fault' event says so, and the run goes on. Why this rule and not "end the run":
  a plant cannot stop flying; holding and reporting is what an actuator does with a bad
  input, and it is the base on which fault handling (fallback laws, restarts) builds.
  Before the first good command the last good one is the trim input x_0 was held with.
* zero-order hold of the commands over [t_k, t_{k+1}], actuator limits and clip flags,
  the eq. 60 factor (hfv_plant.plant.Plant.step);
* the departure verdict: a state outside the envelope (hfv_plant.rules.ENVELOPE_DEG) is
  the run's last state (it is published, it gets no command); an integration that leaves
  the model's domain (DivergenceError) gives no new state, the last finite one is the last.
  Either way a 'departure' event carries the verdict and the run ends.

The simulator and the plant node both run their steps through this class, so their
events, last step and verdict are the same by construction. No ROS here.
"""
from __future__ import annotations

from typing import NamedTuple

from .plant import DivergenceError, Plant, StepResult
from .rules import envelope_breach, hold, outside_envelope
from .trim import TrimError, trim

CHANNELS = ("velocity", "altitude")


class LoopEvent(NamedTuple):
    """What the plant reports about a step (an hfv_msgs/Event's fields)."""

    step: int
    kind: str        # 'fault' | 'departure' | 'fallback' | 'recovery'
    channel: str
    detail: str


def is_last(step: int, alpha: float, gamma: float, theta: float, last_step: int) -> bool:
    """Does the run end at this state? The final step N, or a state outside the envelope.

    The controllers ask it too (of the State message): the last state gets no command.
    """
    return step >= last_step or bool(outside_envelope(alpha, gamma, theta))


def departure_verdict(r: StepResult) -> str:
    """The verdict of a state outside the envelope ('' inside)."""
    bad = envelope_breach(r.alpha, r.x[2], r.x[3])
    return f"the vehicle left the model's envelope at t = {r.t:.6g} s (step {r.step}): {bad}" if bad else ""


class PlantLoop:
    """A Plant with the loop's rules for bad and missing commands and for departures."""

    def __init__(self, plant: Plant, steps: int):
        self.plant = plant
        self.steps = steps
        self.last_good = {ch: float("nan") for ch in CHANNELS}
        self.faults = 0
        self.verdict = ""
        self.over = False
        #: channel -> Fallback: the channels whose commands the fallback rule gives
        self.fallbacks = {}

    def reset(self, x0, held) -> StepResult:
        """x_0, held by ``held`` (Phi, delta_e) before t = 0: also the first 'last good' commands."""
        self.last_good = dict(zip(CHANNELS, (float(held[0]), float(held[1]))))
        r = self.plant.reset(x0, 0, held=held)
        self._check_end(r)
        return r

    def _command(self, channel: str, value, law: str, step: int, events: list) -> float:
        if value is None:
            return self.last_good[channel]
        applied, refused = hold(value, self.last_good[channel])
        if refused:
            self.faults += 1
            events.append(LoopEvent(step, "fault", channel,
                                    f"non-finite {channel} command {value!r} from law '{law}' for step {step}: "
                                    f"not integrated, holding the last good command {applied!r}"))
        self.last_good[channel] = applied
        return applied

    def advance(self, Phi, delta_e, laws=("", "")) -> tuple:
        """Step k -> k+1 under the commands of step k (None: missing); (StepResult or None, events).

        None once the run is over (the verdict says why if it departed).
        """
        k = self.plant.k
        events = []
        if self.over:
            return None, events
        u = tuple(self._fallback_command(ch) if ch in self.fallbacks else self._command(ch, v, law, k, events)
                  for ch, v, law in zip(CHANNELS, (Phi, delta_e), laws))
        try:
            r = self.plant.step(*u)
        except DivergenceError as exc:
            self.verdict, self.over = str(exc), True
            events.append(LoopEvent(k, "departure", "", self.verdict))
            return None, events
        self._check_end(r, events)
        return r, events

    def fallback_command(self, channel: str) -> float:
        """The fallback's command of the step the plant is at, at its state x_k."""
        return self.fallbacks[channel].command(self.plant.k, self.plant.x)

    def _fallback_command(self, channel: str) -> float:
        """The fallback's command, also the channel's last good one (a restarted controller's
        rejoin starts from it)."""
        u = self.last_good[channel] = self.fallback_command(channel)
        return u

    def recover(self, channel: str, cause: str) -> LoopEvent:
        """``channel``'s controller is back (--on-fault restart): from the step the plant is at
        on, its commands are integrated again; the 'recovery' event that says so."""
        fb = self.fallbacks.pop(channel)
        k = self.plant.k
        return LoopEvent(k, "recovery", channel, f"{cause}: the {channel} fallback of steps {fb.step0}..{k - 1} ended, "
                                                 f"the controller's commands are integrated again from step {k}")

    def fall_back(self, channel: str, cause: str) -> LoopEvent:
        """From the step the plant is at on, ``channel``'s commands are the Fallback rule's
        (its feedback about the trim at the V, h of the current state, within the actuator
        limits); the 'fallback' event that says so, with ``cause``."""
        k, x = self.plant.k, self.plant.x
        try:  # the controllers' nominal model: the plant side knows no better than they do
            tp = trim(float(x[0]), float(x[1]), limits=self.plant.limits)
            x_trim, u, note = tp.x, tp.u[CHANNELS.index(channel)], ""
        except TrimError as exc:  # no trim within the limits there: feed back about the state now
            x_trim, u = tuple(x[:2]) + (0.0, float(x[3]), 0.0), self.last_good[channel]
            note = f" (no trim at the fault: {exc}; about the state and the last command instead)"
        fb = self.fallbacks[channel] = Fallback(channel, k, self.last_good[channel], x_trim, u, self.plant.rate, x)
        return LoopEvent(k, "fallback", channel, f"{cause}: {fb.describe()}{note}")

    def _check_end(self, r: StepResult, events: list | None = None) -> None:
        if is_last(r.step, r.alpha, r.x[2], r.x[3], self.steps):
            self.over = True
            self.verdict = departure_verdict(r)
            if self.verdict and events is not None:
                events.append(LoopEvent(r.step, "departure", "", self.verdict))


#: Kinds of command the plant rejects before they reach the loop (CommandGate)
REJECTED_KINDS = ("foreign", "stale", "duplicate", "future")


class CommandGate:
    """Which arriving commands of a channel the plant keeps for step k, the step it waits for.

    The rules (lockstep and realtime alike), each rejection counted per kind:

    * ``foreign``: a command whose publisher is not the channel's controller (the node
      decides who is: plant_node's identity check), whatever its step: checked first, so that
      a foreign command in step can neither be kept nor make the real one a duplicate;
    * ``stale``: a command for a step already integrated (step < k). In realtime that is a
      command that came late, counted late by the plant already: not a bad message there;
    * ``duplicate``: a second command from the controller for a step that already has one
      waiting: the first one is kept;
    * ``future``: a command for a step whose state the plant has not published (step > k):
      no law can have answered it.

    Why here and not in a node: these decide what is integrated, like the hold rule above.
    """

    def __init__(self):
        self.rejected = {kind: 0 for kind in REJECTED_KINDS}

    def check(self, step: int, current: int, waiting: bool, realtime: bool = False, trusted: bool = True) -> str:
        """'' to keep the command of ``step`` (the plant at ``current``; ``waiting``: this
        channel has a command for ``step`` already; ``trusted``: from the channel's
        controller), else the kind of rejection."""
        if not trusted:
            kind = "foreign"
        elif step < current:
            if realtime:
                return ""  # late, not bad: the plant counts it and drops it
            kind = "stale"
        elif step > current:
            kind = "future"
        elif waiting:
            kind = "duplicate"
        else:
            return ""
        self.rejected[kind] += 1
        return kind



#: The law name of the fallback's commands (the plant publishes them: the per-step mark)
FALLBACK_LAW = "fallback"
#: s of sim time over which the fallback's bumpless offset (its first command equals the last
#: one the plant integrated) decays linearly to zero (Fallback)
FALLBACK_BLEND = 2.0
#: The fallback's feedback gains, u = u* - K (x - x*) over (V, h, gamma, theta, Q) per channel
#: (units ft, rad, s): LQR on the rigid linearisation at the paper's trim (V 7846.4 ft/s,
#: h 85 000 ft; state weights 1/(10 ft/s, 100 ft, 0.5 deg, 1 deg, 2 deg/s)^2, input weights
#: 1/(0.1, 2 deg)^2), split so that each channel feeds back what it owns (throttle: V;
#: elevator: h, gamma, theta, Q) and rounded. Closed-loop poles of the flexible linearisation
#: with both channels fallen: slowest real part -0.11 1/s (tests/test_loop_rules.py).
FALLBACK_GAIN = {"velocity": (8.6e-3, 0.0, 0.0, 0.0, 0.0),
                 "altitude": (0.0, -2.9e-4, -6.7, -7.4, -3.7)}


class Fallback:
    """The safe command the plant applies on a channel whose controller died or went silent.

    The rule: a stabilising state feedback about the trim of the condition at the fault,
    u_k = u* - K (x_k - x*) + b_k, where x*, u* are the level-flight trim at the V, h of the
    state then (hfv_plant.trim, computed once, by the caller: the condition the vehicle is in),
    K = FALLBACK_GAIN[channel] (throttle: a velocity hold; elevator: an altitude hold through a
    flight-path, pitch-attitude and pitch-rate damper), and b_k a bumpless offset, the last
    command the plant integrated minus the feedback's first command, decaying linearly to zero
    over FALLBACK_BLEND s. Why: the open-loop vehicle is unstable in pitch (a real pole at
    +1.7 1/s at the paper's trim), so no fixed command (neither the last one nor the trim
    one) keeps it flying; the trim input alone drifted 21 600 ft below the controlled run in
    20 s. With the feedback the vehicle returns to level flight at the fault's V, h (a
    small offset remains under eq. 60: the trim is the nominal model's). The other channel's
    controller, alive, keeps closing its loop (the elevator's feedback alone leaves the
    velocity free, the throttle's alone the pitch unstable: a channel falls back with its
    partner alive, or both fall back). A pure function of the step and the state x_k, so
    every caller (simulator, plant node, twice per step or once) gets the same command.
    """

    def __init__(self, channel: str, step: int, last: float, trim_x, trim_command: float, rate: float,
                 x, blend_s: float = FALLBACK_BLEND):
        self.channel, self.step0, self.last, self.trim = channel, step, float(last), float(trim_command)
        self.x_trim = tuple(float(v) for v in trim_x[:5])
        self.gain = FALLBACK_GAIN[channel]
        self.blend_steps = max(1, int(round(blend_s * rate)))
        self.offset = self.last - self.feedback(x)

    def feedback(self, x) -> float:
        """u* - K (x - x*): the stabilising part of the command at state x."""
        return self.trim - sum(k * (float(xi) - xt) for k, xi, xt in zip(self.gain, x, self.x_trim))

    def command(self, step: int, x) -> float:
        """The fallback command of ``step`` (>= the step the fallback began at) at state x_step."""
        n = step - self.step0
        fade = 1.0 - n / self.blend_steps if n < self.blend_steps else 0.0
        return self.feedback(x) + self.offset * fade

    def describe(self) -> str:
        V, h = self.x_trim[:2]
        return (f"{self.channel} fallback from step {self.step0}: state feedback K = {self.gain} on "
                f"(V, h, gamma, theta, Q) about the trim at V = {V:.6g} ft/s, h = {h:.6g} ft (command "
                f"{self.trim!r}), from the last command {self.last!r} bumplessly over {self.blend_steps} steps")
