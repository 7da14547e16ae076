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

CHANNELS = ("velocity", "altitude")


class LoopEvent(NamedTuple):
    """What the plant reports about a step (an hfv_msgs/Event's fields)."""

    step: int
    kind: str        # 'fault' | 'departure'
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
        u = (self._command("velocity", Phi, laws[0], k, events),
             self._command("altitude", delta_e, laws[1], k, events))
        try:
            r = self.plant.step(*u)
        except DivergenceError as exc:
            self.verdict, self.over = str(exc), True
            events.append(LoopEvent(k, "departure", "", self.verdict))
            return None, events
        self._check_end(r, events)
        return r, events

    def _check_end(self, r: StepResult, events: list | None = None) -> None:
        if is_last(r.step, r.alpha, r.x[2], r.x[3], self.steps):
            self.over = True
            self.verdict = departure_verdict(r)
            if self.verdict and events is not None:
                events.append(LoopEvent(r.step, "departure", "", self.verdict))


#: Kinds of command the plant rejects before they reach the loop (CommandGate)
REJECTED_KINDS = ("stale", "duplicate", "future")


class CommandGate:
    """Which arriving commands of a channel the plant keeps for step k, the step it waits for.

    The rules (lockstep and realtime alike), each rejection counted per kind:

    * ``stale``: a command for a step already integrated (step < k). In realtime that is a
      command that came late, counted late by the plant already: not a bad message there;
    * ``duplicate``: a second command for a step that already has one waiting: the first
      one is kept (a second publisher on the topic must not replace what was sent);
    * ``future``: a command for a step whose state the plant has not published (step > k):
      no law can have answered it.

    Why here and not in a node: these decide what is integrated, like the hold rule above.
    """

    def __init__(self):
        self.rejected = {kind: 0 for kind in REJECTED_KINDS}

    def check(self, step: int, current: int, waiting: bool, realtime: bool = False) -> str:
        """'' to keep the command of ``step`` (the plant at ``current``; ``waiting``: this
        channel has a command for ``step`` already), else the kind of rejection."""
        if step < current:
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

