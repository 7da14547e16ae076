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

import math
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
        lim = self.plant.limits
        limits = (lim.Phi_min, lim.Phi_max) if channel == "velocity" else (lim.delta_e_min, lim.delta_e_max)
        fb = self.fallbacks[channel] = Fallback(channel, k, self.last_good[channel], x_trim, u, self.plant.rate, x,
                                                limits)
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
#: The fallback's gains per channel (units ft, rad, s): ``state`` K on (V, h, gamma, theta, Q)
#: and ``integral`` Ki on the integral z of its held error (throttle: V - V*, elevator: h - h*),
#: u = u* - K (x - x*) - Ki z. LQI: LQR of the rigid linearisation at the paper's trim (V 7846.4
#: ft/s, h 85 000 ft) augmented with the two integrals, state weights 1/(3 ft/s, 50 ft, 0.5 deg,
#: 1 deg, 2 deg/s)^2, integral weights 1/(30 ft, 400 ft s)^2, input weights 1/(0.1, 2 deg)^2;
#: the gain matrix split so that each channel feeds back what it owns (throttle: V and its
#: integral; elevator: h, gamma, theta, Q and its integral) and rounded. The closed-loop poles
#: (flexible model, both channels fallen, nominal and eq. 60's extreme factors 0.6 and 1.4)
#: and the flight they give: tests/test_loop_rules.py, docs/faults.md.
FALLBACK_GAIN = {"velocity": {"state": (3.4e-2, 0.0, 0.0, 0.0, 0.0), "integral": 3.0e-3},
                 "altitude": {"state": (0.0, -9.6e-4, -20.0, -6.8, -3.4), "integral": -7.9e-5}}
#: the state (index in (V, h, ...)) whose error each channel's integral holds at zero
FALLBACK_HELD = {"velocity": 0, "altitude": 1}


class Fallback:
    """The safe command the plant applies on a channel whose controller died or went silent.

    The rule: a stabilising state feedback with integral action about the trim of the condition
    at the fault,

        u_k = u* - K (x_k - x*) - Ki z_k + b_k,   z_k = dt * sum_{j=step0}^{k-1} (x_j - x*)[held],

    where x*, u* are the level-flight trim at the V, h of the state then (hfv_plant.trim,
    computed once, by the caller: the condition the vehicle is in, on the nominal model),
    K, Ki = FALLBACK_GAIN[channel] (throttle: a velocity hold; elevator: an altitude hold
    through a flight-path, pitch-attitude and pitch-rate damper), z the integral of the
    held state's error (V for the throttle, h for the elevator) and b_k a bumpless offset, the
    last command the plant integrated minus the first feedback command, decaying linearly to
    zero over FALLBACK_BLEND s.

    Why: the open-loop vehicle is unstable in pitch (a real pole at +1.7 1/s at the paper's
    trim), so no fixed command keeps it flying; and the trim is the nominal model's, so without
    the integral a perturbed plant (eq. 60) flies off the condition at the fault (on average
    76 ft over eq. 60's last period with the elevator alone fallen). Anti-windup (conditional integration): a step whose command is beyond the
    actuator limit ``limits`` adds nothing to z if its error would push it further out.

    The command of step k is a function of the states x_step0..x_k alone, so every caller
    (simulator, plant node; once or twice per step: a step asked again gets the same value)
    gives the same command, and a test recomputes it from a bag. The other channel's
    controller, alive, keeps closing its loop (the elevator's feedback alone leaves the velocity
    free, the throttle's alone the pitch unstable: a channel falls back with its partner alive,
    or both fall back).
    """

    def __init__(self, channel: str, step: int, last: float, trim_x, trim_command: float, rate: float,
                 x, limits: tuple = (-math.inf, math.inf), blend_s: float = FALLBACK_BLEND):
        self.channel, self.step0, self.last, self.trim = channel, step, float(last), float(trim_command)
        self.x_trim = tuple(float(v) for v in trim_x[:5])
        self.gain = FALLBACK_GAIN[channel]["state"]
        self.integral_gain = FALLBACK_GAIN[channel]["integral"]
        self.held = FALLBACK_HELD[channel]
        self.limits = (float(limits[0]), float(limits[1]))
        self.dt = 1.0 / rate
        self.blend_steps = max(1, int(round(blend_s * rate)))
        #: z_k, and the step k, error and command it was last asked for (a step asked again)
        self.z, self._at, self._error, self._u = 0.0, step - 1, 0.0, math.nan
        self.offset = self.last - self.feedback(x)

    def feedback(self, x, z: float = 0.0) -> float:
        """u* - K (x - x*) - Ki z: the stabilising part of the command at state x, integral z."""
        return (self.trim - sum(k * (float(xi) - xt) for k, xi, xt in zip(self.gain, x, self.x_trim))
                - self.integral_gain * z)

    def _integrate(self) -> None:
        """z_{k+1} from z_k, the error and the command of step k: skipped when that command
        is beyond a limit and the error would drive it further out (anti-windup)."""
        push = -self.integral_gain * self._error      # the sign of the change the error asks of u
        lo, hi = self.limits
        if not ((self._u > hi and push > 0) or (self._u < lo and push < 0)):
            self.z += self._error * self.dt

    def command(self, step: int, x) -> float:
        """The fallback command of ``step`` (the step after the last one asked, or the same) at x_step."""
        if step == self._at:
            return self._u
        if step != self._at + 1:
            raise ValueError(f"{self.channel} fallback: asked for step {step} after step {self._at} "
                             "(its integral needs every step in order)")
        if step > self.step0:
            self._integrate()
        n = step - self.step0
        fade = 1.0 - n / self.blend_steps if n < self.blend_steps else 0.0
        self._at, self._error = step, float(x[self.held]) - self.x_trim[self.held]
        self._u = self.feedback(x, self.z) + self.offset * fade
        return self._u

    def describe(self) -> str:
        V, h = self.x_trim[:2]
        return (f"{self.channel} fallback from step {self.step0}: state feedback K = {self.gain} on "
                f"(V, h, gamma, theta, Q) and Ki = {self.integral_gain} on the integral of "
                f"{('V', 'h')[self.held]} - {('V', 'h')[self.held]}* about the trim at V = {V:.6g} ft/s, "
                f"h = {h:.6g} ft (command {self.trim!r}), from the last command {self.last!r} bumplessly "
                f"over {self.blend_steps} steps")
