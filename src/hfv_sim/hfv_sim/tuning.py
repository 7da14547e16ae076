"""One tuning protocol for every law (issue 13): the same budget, search, objective and margin.

A law is tuned over declared gain bounds by:

1. a seeded Latin-hypercube sample of ``n_initial`` gain sets (log-uniform where a bound says
   so), each checked first against the stability margin: ``stability(channel, law, gains)`` ->
   {eq. 60 factor: max Re s of the sampled closed loop on the flexible plant with eq. 60's
   coefficients frozen at that factor}; ``Protocol.admits`` is the rule (max Re s <= -margin
   at factor 1, <= +extreme_growth at the frozen extremes 0.6 and 1.4); a set it refuses is
   not flown and does not count against the budget;
2. a local refinement from the best admissible set: a compass search in the normalised
   (log) coordinates, step halved when no neighbour improves, until ``budget`` gain sets have
   been evaluated.

The objective is whatever ``evaluate(channel, law, gains_list)`` returns for each gain set
(lower is better); it takes a list of gain sets so that a batched engine can fly them
together. hfv_campaign.tune builds the protocol's objective (the campaign engine over
training realisations) and runs it for both laws.

Everything is reproducible from ``seed`` (numpy's PCG64 through ``default_rng``), and the
result keeps every evaluated set.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Callable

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
    margin: float = 0.05          # 1/s: max Re s <= -margin at eq. 60's factor 1
    extreme_growth: float = 0.5   # 1/s: max Re s <= this at the frozen extremes (EXTREMES)
    step0: float = 0.125
    min_step: float = 1.0 / 256.0
    seed: int = 0

    def __post_init__(self):
        if not (isinstance(self.budget, int) and isinstance(self.n_initial, int) and 1 <= self.n_initial <= self.budget):
            raise ValueError(f"Protocol: need integers 1 <= n_initial <= budget, got {self.n_initial}, {self.budget}")
        if not (self.margin >= 0 and math.isfinite(self.extreme_growth)):
            raise ValueError(f"Protocol: need margin >= 0 and a finite extreme_growth, got {self.margin}, "
                             f"{self.extreme_growth}")

    def admits(self, modes: dict) -> bool:
        """The margin rule on {factor: max Re s}: factor 1 decays by ``margin``, the frozen
        extremes grow no faster than ``extreme_growth`` (a NaN admits nothing)."""
        return all(m <= (-self.margin if f == 1.0 else self.extreme_growth) for f, m in modes.items())


@dataclass
class Evaluation:
    gains: dict
    objective: float      # inf when rejected by the margin
    modes: dict           # eq. 60 factor -> max Re s of the sampled loop, 1/s
    stage: str            # "initial" or "refine"
    admitted: bool = True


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
        return sum(1 for h in self.history if h.admitted)


def latin_hypercube(n: int, d: int, rng: np.random.Generator) -> np.ndarray:
    """n points in [0, 1]^d, one in each of n equal slices of every coordinate."""
    u = (rng.random((n, d)) + np.arange(n)[:, None]) / n
    for j in range(d):
        u[:, j] = u[rng.permutation(n), j]
    return u


def tune(channel: str, law: str, bounds: dict, evaluate: Callable, stability: Callable,
         protocol: Protocol = Protocol(), fixed: dict | None = None) -> TuningResult:
    """Tune ``law`` of ``channel`` over ``bounds`` (gain -> Bound); ``fixed`` gains are passed as is."""
    names = sorted(bounds)
    rng = np.random.default_rng(protocol.seed)
    fixed = dict(fixed or {})
    history: list[Evaluation] = []
    seen: dict[tuple, float] = {}

    def gains_at(u) -> dict:
        return dict(fixed, **{n: bounds[n].value(float(v)) for n, v in zip(names, u)})

    def flown() -> int:
        return sum(1 for h in history if h.admitted)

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
            modes = {float(f): float(m) for f, m in stability(channel, law, g).items()}
            out.append(math.inf)
            if not protocol.admits(modes):
                history.append(Evaluation(g, math.inf, modes, stage, admitted=False))
                seen[key] = math.inf
            elif flown() < protocol.budget:
                ev = Evaluation(g, math.inf, modes, stage)
                history.append(ev)
                todo.append((len(out) - 1, ev, key))
        if todo:
            values = evaluate(channel, law, [ev.gains for _, ev, _ in todo])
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


# ------------------------------------------------------------------ the margin
#: eq. 60's factors the margin is checked at: its nominal (1) and its extremes (1 -+ 0.4)
FACTORS = (0.6, 1.0, 1.4)


def frozen_params(factor: float):
    """The shipped plant data with every coefficient of eq. 60 scaled by ``factor``."""
    from hfv_plant.params import UNCERTAIN_COEFFICIENTS

    from .simulator import default_params

    p = default_params()
    return dataclasses.replace(p, coefficients={n: v * factor if n in UNCERTAIN_COEFFICIENTS else v
                                                for n, v in p.coefficients.items()})


def frozen_margins(velocity_law: str, altitude_law: str, velocity_gains: dict, altitude_gains: dict,
                   factors=FACTORS) -> dict:
    """{factor: max Re s} of the sampled closed loop (both laws, flexible plant, at the initial
    trim) with eq. 60's coefficients frozen at each factor (the laws keep the nominal model)."""
    from .stability import closed_loop_modes, max_real

    return {f: max_real(closed_loop_modes(velocity_law, altitude_law, velocity_gains, altitude_gains,
                                          plant_params=frozen_params(f))) for f in factors}


#: declared search ranges, per (channel, law), in comparable bandwidths (docs/verdict.md §2):
#: HB's mu_h (the triple root of E_h) and TBC's stage gains k1, k2 over the same 0.3-3 rad/s;
#: the gain on the last error (HB's K_h on E_h, TBC's k3 on the pitch-rate error) over 0.5-10
#: 1/s; integral gains over 0.05-3 1/s^2; HB's adaptation rates a decade either side of the paper's
BOUNDS = {
    ("velocity", "hb"): {"K_V1": Bound(0.1, 3.0, log=True), "K_V2": Bound(0.05, 3.0, log=True),
                         "eta_V": Bound(0.01, 1.0, log=True)},
    ("velocity", "tbc"): {"k_P": Bound(0.1, 3.0, log=True), "k_I": Bound(0.05, 3.0, log=True)},
    ("altitude", "hb"): {"K_h": Bound(0.5, 10.0, log=True), "mu_h": Bound(0.3, 3.0, log=True),
                         "eta_h": Bound(2.5, 250.0, log=True)},
    ("altitude", "tbc"): {"k1": Bound(0.3, 3.0, log=True), "k2": Bound(0.3, 3.0, log=True),
                          "k3": Bound(0.5, 10.0, log=True), "k_i": Bound(0.05, 3.0, log=True)},
}
