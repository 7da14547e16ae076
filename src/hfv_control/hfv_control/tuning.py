"""One tuning protocol for every law (issue 13): the same budget, search, objective and margin.

A law is tuned over declared gain bounds by:

1. a seeded Latin-hypercube sample of ``n_initial`` gain sets (log-uniform where a bound says
   so), each checked first against the stability margin (``stability(channel, law, gains)`` ->
   max Re s of the sampled closed loop on the flexible plant; a set with max Re s > -margin is
   rejected without flying it, and does not count against the budget);
2. a local refinement from the best admissible set: a compass search in the normalised
   (log) coordinates, step halved when no neighbour improves, until ``budget`` gain sets have
   been evaluated.

The objective is whatever ``evaluate(channel, law, gains_list, realisations)`` returns for
each gain set (lower is better), evaluated on the same training ``realisations`` for every
law; it takes a list of gain sets so that a batched engine or a campaign runner can fly them
together. ``simulate_objective`` is the default: the scalar offline simulator over the
realisations (dicts of eq. 60 settings; None: the scenario's own), the tracking RMS of the
channel summed over the nominal and uncertain phases, averaged over realisations.

Everything is reproducible from ``seed`` (numpy's PCG64 through ``default_rng``), and the
result keeps every evaluated set.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np


@dataclass(frozen=True)
class Bound:
    """Search range of one gain; ``log``: sample and refine uniformly in log(gain)."""

    low: float
    high: float
    log: bool = False

    def __post_init__(self):
        if not (math.isfinite(self.low) and math.isfinite(self.high) and self.low < self.high):
            raise ValueError(f"Bound: need finite low < high, got {self.low}, {self.high}")
        if self.log and self.low <= 0:
            raise ValueError(f"Bound: a log bound needs low > 0, got {self.low}")

    def value(self, u: float) -> float:
        """The gain at normalised coordinate u in [0, 1]."""
        if self.log:
            return math.exp(math.log(self.low) + u * (math.log(self.high) - math.log(self.low)))
        return self.low + u * (self.high - self.low)


@dataclass(frozen=True)
class Protocol:
    """What every law gets: the budget (gain sets flown), the initial sample, the margin, the seed."""

    budget: int = 40
    n_initial: int = 20
    margin: float = 0.05
    step0: float = 0.125
    min_step: float = 1.0 / 256.0
    seed: int = 0

    def __post_init__(self):
        if not (isinstance(self.budget, int) and isinstance(self.n_initial, int) and 1 <= self.n_initial <= self.budget):
            raise ValueError(f"Protocol: need integers 1 <= n_initial <= budget, got {self.n_initial}, {self.budget}")


@dataclass
class Evaluation:
    gains: dict
    objective: float      # inf when rejected by the margin
    max_real: float
    stage: str            # "initial" or "refine"


@dataclass
class TuningResult:
    channel: str
    law: str
    protocol: Protocol
    best: dict
    best_objective: float
    history: list = field(default_factory=list)

    @property
    def evaluated(self) -> int:
        """Gain sets flown (the budget counts these)."""
        return sum(1 for h in self.history if math.isfinite(h.max_real) and h.max_real <= -self.protocol.margin)


def latin_hypercube(n: int, d: int, rng: np.random.Generator) -> np.ndarray:
    """n points in [0, 1]^d, one in each of n equal slices of every coordinate."""
    u = (rng.random((n, d)) + np.arange(n)[:, None]) / n
    for j in range(d):
        u[:, j] = u[rng.permutation(n), j]
    return u


def tune(channel: str, law: str, bounds: dict, evaluate: Callable, stability: Callable,
         realisations: Sequence, protocol: Protocol = Protocol(), fixed: dict | None = None) -> TuningResult:
    """Tune ``law`` of ``channel`` over ``bounds`` (gain -> Bound); ``fixed`` gains are passed as is."""
    names = sorted(bounds)
    rng = np.random.default_rng(protocol.seed)
    fixed = dict(fixed or {})
    history: list[Evaluation] = []
    seen: dict[tuple, float] = {}

    def gains_at(u) -> dict:
        return dict(fixed, **{n: bounds[n].value(float(v)) for n, v in zip(names, u)})

    def flown() -> int:
        return sum(1 for h in history if h.max_real <= -protocol.margin)

    def assess(points, stage) -> list:
        """Objective of each point: inf outside the margin or beyond the budget (then not
        recorded); the admissible ones within the budget are flown together."""
        out, todo = [], []
        for u in points:
            key = tuple(np.round(u, 12))
            if key in seen:
                out.append(seen[key])
                continue
            g = gains_at(u)
            mr = float(stability(channel, law, g))
            out.append(math.inf)
            if mr > -protocol.margin:
                history.append(Evaluation(g, math.inf, mr, stage))
                seen[key] = math.inf
            elif flown() < protocol.budget:
                ev = Evaluation(g, math.inf, mr, stage)
                history.append(ev)
                todo.append((len(out) - 1, ev, key))
        if todo:
            values = evaluate(channel, law, [ev.gains for _, ev, _ in todo], list(realisations))
            for (i, ev, key), v in zip(todo, values):
                ev.objective = float(v) if math.isfinite(v) else math.inf
                seen[key] = out[i] = ev.objective
        return out

    initial = latin_hypercube(protocol.n_initial, len(names), rng)
    values = assess(list(initial), "initial")
    best_i = int(np.argmin(values))
    best_u, best_v = initial[best_i].copy(), values[best_i]
    step = protocol.step0
    while flown() < protocol.budget and step >= protocol.min_step and math.isfinite(best_v):
        order = rng.permutation(len(names))
        neighbours = []
        for j in order:
            for sgn in (1.0, -1.0):
                u = best_u.copy()
                u[j] = min(1.0, max(0.0, u[j] + sgn * step))
                if not np.array_equal(u, best_u):
                    neighbours.append(u)
        neighbours = neighbours[: max(0, protocol.budget - flown())]
        if not neighbours:
            break
        vals = assess(neighbours, "refine")
        i = int(np.argmin(vals))
        if vals[i] < best_v:
            best_u, best_v = neighbours[i], vals[i]
        else:
            step /= 2.0
    best = gains_at(best_u) if math.isfinite(best_v) else {}
    return TuningResult(channel, law, protocol, best, best_v, history)


# ------------------------------------------------------------------ default callbacks
#: the law flown on the other channel while one is tuned (its own family's default)
PARTNER = {"hb": "hb", "tbc": "tbc"}


def simulate_objective(scenario=None, duration: float | None = None) -> Callable:
    """evaluate(channel, law, gains_list, realisations) with the scalar simulator.

    A realisation is None (the scenario as it is) or a dict of UncertaintySettings fields
    (enabled, start, amplitude, frequency) replacing the scenario's eq. 60 settings. The value
    is the mean over realisations of the channel's RMS error in the nominal plus the uncertain
    phase (ft/s for velocity, ft for altitude); a diverged run scores inf.
    """
    from .scenario import load_scenario
    from .simulator import simulate

    sc0 = scenario if scenario is not None else load_scenario()
    key = {"velocity": "V", "altitude": "h"}

    def evaluate(channel, law, gains_list, realisations):
        other = "altitude" if channel == "velocity" else "velocity"
        out = []
        for gains in gains_list:
            total = 0.0
            for real in realisations or [None]:
                sc = sc0 if real is None else dataclasses.replace(
                    sc0, uncertainty=dataclasses.replace(sc0.uncertainty, **real))
                laws = {channel: law, other: PARTNER.get(law, law)}
                res = simulate(sc, laws["velocity"], laws["altitude"], duration=duration,
                               gains={channel: {law: gains}})
                if res.diverged:
                    total = math.inf
                    break
                s = res.summary()
                total += s["nominal"][key[channel]][0] + (s["uncertain"][key[channel]][0] if s["uncertain"] else 0.0)
            out.append(total / max(1, len(realisations or [None])))
        return out

    return evaluate


def sampled_loop_margin(channel: str, law: str, gains: dict) -> float:
    """max Re s of the sampled closed loop on the flexible plant at the initial trim."""
    from .stability import closed_loop_modes, max_real

    other = PARTNER.get(law, law)
    if channel == "velocity":
        return max_real(closed_loop_modes(law, other, velocity_gains=gains))
    return max_real(closed_loop_modes(other, law, altitude_gains=gains))


#: declared search ranges, per (channel, law): the same kind of range for both laws' gains
BOUNDS = {
    ("velocity", "hb"): {"K_V1": Bound(0.1, 3.0, log=True), "K_V2": Bound(0.1, 3.0, log=True)},
    ("velocity", "tbc"): {"k_P": Bound(0.1, 3.0, log=True), "k_I": Bound(0.1, 3.0, log=True)},
    ("altitude", "hb"): {"K_h": Bound(0.5, 10.0, log=True), "mu_h": Bound(0.5, 3.0, log=True)},
    ("altitude", "tbc"): {"k1": Bound(0.25, 4.0, log=True), "k_i": Bound(0.1, 5.0, log=True),
                          "k2": Bound(0.25, 4.0, log=True), "k3": Bound(0.5, 8.0, log=True)},
}


def training_realisations(n: int, seed: int) -> list:
    """n seeded eq. 60 variants (amplitude U[0.2, 0.4], frequency U[0.05, 0.2] pi rad/s), a
    provisional training set until the campaign branch's generalised uncertainty exists."""
    rng = np.random.default_rng(seed)
    return [{"amplitude": float(a), "frequency": float(f) * math.pi}
            for a, f in zip(rng.uniform(0.2, 0.4, n), rng.uniform(0.05, 0.2, n))]
