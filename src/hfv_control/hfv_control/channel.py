"""One channel's side of the closed loop: which law is active and what it is fed.

``ChannelRunner`` owns, per step k, the channel's rules (docs/architecture.md):

* the last state of the run (step N, or a state outside the envelope:
  hfv_plant.loop.is_last) gets no command;
* the inputs a law sees: the applied inputs the plant reports with x_k; where they are not
  known (NaN: a plant that does not report the inputs that held x_0) the inputs held before
  the run (the scenario's trim), computed only then. After a refused command the plant
  reports the last good command it held, so the law sees what was flown;
* swaps: a requested law (set_parameters) or a scheduled one due at t_k (first step with
  t_k >= T) switches at the step boundary, bumplessly: ``new.initialize(x_k, r_k, u_{k-1})``
  before ``new.step(x_k, r_k)``; each switch is reported with the commands either side.

The simulator holds one per channel; so does each controller node; replay's --rerun too.
``law_factory`` makes their laws by name with the scenario's gains, for both alike.

``check_input`` is the rule for what a law may be fed at all: a state or a reference with
a non-finite field, or one outside the model's domain, is rejected before any law (or its
adaptive estimate) sees it. The controller nodes apply it to every message that arrives
(from the plant, the reference node or a foreign publisher); the simulator's inputs are
the loop's own, which ends the run before a state leaves the domain (hfv_plant.loop).
"""
from __future__ import annotations

import math
from operator import itemgetter
from typing import Callable, NamedTuple

from hfv_plant.loop import is_last
from hfv_plant.rules import is_finite
from hfv_plant.scenario import default_params

from .laws import PlantState, ReferenceSample, available_laws, law_class, make_law
from .laws.base import Command, Truth
from .scenario import Scenario


#: Kinds of state or reference a controller rejects before its law (check_input)
REJECTED_INPUT_KINDS = ("non_finite", "out_of_range")
#: Fields a plant may leave NaN (it does not report the inputs that held x_0): law_state
#: replaces them, so they are not rejected
_MAY_BE_NAN = frozenset({"Phi_applied", "delta_e_applied"})


#: per sample type, the fields that must be finite, in one call (check_input's fast path)
_FINITE = {cls: itemgetter(*[i for i, name in enumerate(cls._fields)
                             if name != "measurement" and name not in _MAY_BE_NAN])
           for cls in (PlantState, ReferenceSample)}


def check_input(sample) -> tuple[str, str]:
    """('', '') for a PlantState or ReferenceSample a law may see, else (kind, why):
    ``non_finite`` (NaN or inf in any field), ``out_of_range`` (step < 0, or V <= 0: outside
    the model's domain, hfv_plant.rules.diverged; a speed reference <= 0 likewise); then a
    state's sensor readings and their derived rates (``measurement``): ``non_finite``."""
    m = getattr(sample, "measurement", None)
    if (sample.step >= 0 and sample.V > 0.0 and all(map(math.isfinite, _FINITE[type(sample)](sample)))
            and (m is None or all(map(math.isfinite, m)))):
        return "", ""   # every test below passes (they name the first that fails)
    for name, v in zip(sample._fields, sample):
        if name != "measurement" and name not in _MAY_BE_NAN and not is_finite(float(v)):
            return "non_finite", f"{name} = {v!r}"
    if sample.step < 0:
        return "out_of_range", f"step = {sample.step} < 0"
    if not sample.V > 0.0:
        return "out_of_range", f"V = {sample.V!r} <= 0"
    for sensor, v in zip(m._fields if m is not None else (), m or ()):
        if not is_finite(float(v)):
            return "non_finite", f"measurement.{sensor} = {v!r}"
    return "", ""


class Switch(NamedTuple):
    """A change of law at step k (an Event of kind 'switch')."""

    step: int
    t: float
    channel: str
    from_law: str
    to_law: str
    command_before: float
    command_after: float

    def detail(self) -> str:
        return (f"{self.channel} law {self.from_law} -> {self.to_law} at t = {self.t:.6g} s "
                f"(step {self.step})")


class ChannelStep(NamedTuple):
    command: Command
    law: str
    switch: Switch | None


def check_swaps(channel: str, swaps) -> list:
    """[(T, LAW)] sorted by T, each T a finite time >= 0 and each LAW registered."""
    out = []
    for t, law in swaps:
        if not (isinstance(t, (int, float)) and math.isfinite(t) and t >= 0.0):  # a NaN time never fires
            raise ValueError(f"{channel} swap {t!r}={law}: t must be a finite time >= 0 s")
        if law not in available_laws(channel):
            raise ValueError(f"{channel} swap {t!r}={law}: unknown {channel} law '{law}'; "
                             f"available: {', '.join(available_laws(channel))}")
        out.append((float(t), law))
    return sorted(out, key=lambda p: p[0])


class ChannelRunner:
    """The active law of one channel, its scheduled and requested swaps, its inputs."""

    def __init__(self, channel: str, make_law: Callable, law: str, last_step: int, swaps=(),
                 inputs_before: Callable | None = None):
        if law not in available_laws(channel):
            raise ValueError(f"unknown {channel} law '{law}'; available: {', '.join(available_laws(channel))}")
        self.channel = channel
        self.make_law = make_law
        self.swaps = check_swaps(channel, swaps)
        for _, name in self.swaps:
            make_law(name)  # its gains are checked now, not mid-run
        self.law_name = law
        self.law = make_law(law)
        self.last_step = last_step
        self.inputs_before = inputs_before
        self.requested = None
        self.last_command = None

    def request(self, law: str) -> None:
        """Switch to ``law`` at the next step (validated now)."""
        if law not in available_laws(self.channel):
            raise ValueError(f"unknown {self.channel} law {law!r}; available: {', '.join(available_laws(self.channel))}")
        self.requested = law


    def take_over(self, from_law: str, command: float) -> None:
        """The channel was flown by ``from_law`` until now, last with ``command`` (a bag's
        record, replayed): switch to this runner's law at the next step, bumplessly from it."""
        self.requested, self.law_name, self.last_command = self.law_name, from_law, command

    def rejoin(self, s: PlantState, ref: ReferenceSample) -> tuple[str, float]:
        """Take the channel over at x_k after the controller that flew it died: the law in force
        at t_k (the scheduled swaps due by then, without a switch), initialised as a swap is,
        bumplessly from the command the plant last applied (x_k's applied input). (law, command)."""
        s = self.law_state(s)
        while self.swaps and s.t >= self.swaps[0][0]:
            self.law_name = self.swaps.pop(0)[1]
        applied = s.Phi_applied if self.channel == "velocity" else s.delta_e_applied
        self.law = self.make_law(self.law_name)
        self.law.initialize(s, ref, applied)
        self.last_command = applied
        return self.law_name, applied

    def _target(self, t: float) -> str | None:
        target = None
        if self.requested is not None:
            target, self.requested = self.requested, None
        swaps = self.swaps
        while swaps and t >= swaps[0][0]:
            target = swaps.pop(0)[1]
        return target if target != self.law_name else None

    def law_state(self, s: PlantState) -> PlantState:
        """x_k as the law sees it: NaN applied inputs replaced by the inputs held before the run."""
        if is_finite(s.Phi_applied) and is_finite(s.delta_e_applied):
            return s
        before = self.inputs_before()
        return s._replace(Phi_applied=s.Phi_applied if math.isfinite(s.Phi_applied) else before[0],
                          delta_e_applied=s.delta_e_applied if math.isfinite(s.delta_e_applied) else before[1])

    def step(self, s: PlantState, ref: ReferenceSample) -> ChannelStep | None:
        """u_k of this channel at (x_k, r_k), after any due switch; None for the run's last state."""
        if is_last(s.step, s.alpha, s.gamma, s.theta, self.last_step):
            return None
        s = self.law_state(s)
        target = self._target(s.t)
        switch = None
        if target is not None:
            law = self.make_law(target)
            law.initialize(s, ref, self.last_command)
            before, self.law, self.law_name = self.law_name, law, target
        cmd = self.law.step(s, ref)
        if target is not None:
            switch = Switch(s.step, s.t, self.channel, before, target,
                            math.nan if self.last_command is None else self.last_command, cmd.value)
        self.last_command = cmd.value
        return ChannelStep(cmd, self.law_name, switch)


def law_factory(scenario: Scenario, channel: str, dt: float, gains: dict | None = None, truth: Truth | None = None):
    """name -> a fresh law of ``channel`` with the scenario's gains (overridden by ``gains``);
    ``truth``: the plant's (laws.base.Truth), handed to the oracle laws only."""
    def make(name: str):
        g = dict(scenario.gains.get(channel, {}).get(name, {}))
        g.update((gains or {}).get(name, {}))
        if law_class(channel, name).needs_truth(g):
            g["truth"] = truth
        return make_law(channel, name, dt, params=default_params(), limits=scenario.limits, **g)
    return make
