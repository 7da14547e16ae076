"""One tuning protocol for every law (issue 13): the same budget, search, objective and margin.

A law is tuned over declared gain bounds by:

1. seeded Latin-hypercube samples of ``n_initial`` gain sets (log-uniform where a bound says
   so; a bound with ``levels`` takes only that many values), each checked first against the
   stability margin: ``stability(channel, law, gains)`` -> {point: max Re s of the sampled
   closed loop on the flexible plant with coefficients frozen at that point}, the points
   being the nominal plant and each of ``DIRECTIONS`` at its ``EXTREMES``
   (``frozen_margins``); ``Protocol.admits`` is the rule (max Re s <= -margin at the nominal
   plant, <= the direction's ``growth`` at its extremes); a set it refuses is not flown and
   does not count against the budget, and is replaced from a further sample (up to
   ``initial_rounds`` samples) until ``n_initial`` admissible sets are flown: a law whose
   box the screen mostly refuses starts from as many sets as any other;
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


#: the frozen directions of the margin screen: name -> the coefficients scaled (None: all 27 of
#: eq. 60, its common factor). C_L^de alone moves the C_L^de/c_e ratio the synthetic output's
#: k assumes (docs/questions.md §4); c_e alone moves it the other way and the elevator's pitch
#: authority with it; C_M^alpha alone the static stability
DIRECTIONS = {"common": None, "CL_delta_e": ("CL_delta_e",), "CM_alpha": ("CM_alpha",), "c_e": ("c_e",)}
#: each direction's frozen factors: the per-coefficient family's extremes (1 -+ 0.4)
EXTREMES = (0.6, 1.4)
#: the nominal plant's point
NOMINAL = "nominal"
#: the admission rule, 1/s: max Re s at each direction's extremes (docs/verdict.md §1)
GROWTH = {"common": 0.5, "CL_delta_e": 0.5, "CM_alpha": 0.5, "c_e": 0.5}


def point_name(direction: str, factor: float) -> str:
    return f"{direction} x{factor:g}"


def point_direction(point: str) -> str:
    return point.split(" x")[0]


#: the screen's points: the nominal plant, then each direction at each extreme
POINTS = (NOMINAL,) + tuple(point_name(d, f) for d in DIRECTIONS for f in EXTREMES)


@dataclass(frozen=True)
class Bound:
    """Search range of one gain; ``log``: sample and refine uniformly in log(gain);
    ``levels`` >= 2: only that many equally spaced values (a gain the compiled engine builds
    into its kernel, ``Gain.per_batch``: each value is one compilation, cached)."""

    low: float
    high: float
    log: bool = False
    levels: int = 0

    def __post_init__(self):
        if not (math.isfinite(self.low) and math.isfinite(self.high) and self.low < self.high):
            raise ValueError(f"Bound: need finite low < high, got {self.low}, {self.high}")
        if self.log and self.low <= 0:
            raise ValueError(f"Bound: a log bound needs low > 0, got {self.low}")
        if self.levels == 1 or self.levels < 0:
            raise ValueError(f"Bound: levels must be 0 (continuous) or >= 2, got {self.levels}")

    def value(self, u: float) -> float:
        """The gain at normalised coordinate u in [0, 1] (the nearest level's, if levels)."""
        if self.levels:
            u = round(u * (self.levels - 1)) / (self.levels - 1)
        if self.log:
            return math.exp(math.log(self.low) + u * (math.log(self.high) - math.log(self.low)))
        return self.low + u * (self.high - self.low)


@dataclass(frozen=True)
class Protocol:
    """What every law gets: the budget (gain sets flown), the initial sample, the margin, the seed."""

    budget: int = 40
    n_initial: int = 20
    margin: float = 0.05          # 1/s: max Re s <= -margin at the nominal plant
    #: 1/s: max Re s <= growth[direction] at that direction's frozen extremes (GROWTH)
    growth: dict = field(default_factory=lambda: dict(GROWTH))
    step0: float = 0.125
    min_step: float = 1.0 / 256.0
    seed: int = 0
    initial_rounds: int = 10      # Latin-hypercube samples screened at most for n_initial admissible sets

    def __post_init__(self):
        if not (isinstance(self.budget, int) and isinstance(self.n_initial, int) and 1 <= self.n_initial <= self.budget):
            raise ValueError(f"Protocol: need integers 1 <= n_initial <= budget, got {self.n_initial}, {self.budget}")
        if not (self.margin >= 0 and isinstance(self.initial_rounds, int) and self.initial_rounds >= 1):
            raise ValueError(f"Protocol: need margin >= 0 and initial_rounds >= 1, got {self.margin}, "
                             f"{self.initial_rounds}")
        if set(self.growth) != set(DIRECTIONS) or not all(math.isfinite(g) for g in self.growth.values()):
            raise ValueError(f"Protocol: need a finite growth for each of {', '.join(DIRECTIONS)}, got {self.growth}")

    def admits(self, modes: dict) -> bool:
        """The margin rule on {point: max Re s} (``frozen_margins``' points): the nominal plant
        decays by ``margin``, each direction's extremes grow no faster than its ``growth``
        (a NaN admits nothing)."""
        return all(m <= (-self.margin if p == NOMINAL else self.growth[point_direction(p)]) for p, m in modes.items())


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

    def key_of(u) -> tuple:
        """Two points at the same gains (a ``levels`` bound) are one set: flown once."""
        return tuple(round(gains_at(u)[n], 12) for n in names)

    def flown() -> int:
        return sum(1 for h in history if h.admitted)

    def assess(points, stage, limit=None) -> list:
        """Objective of each point: inf outside the margin or beyond the budget (then not
        recorded); the admissible ones within the budget are flown together. ``limit``: screen
        no further once that many new sets are admitted (the rest inf, not recorded)."""
        out, todo = [], []
        for u in points:
            if limit is not None and len(todo) >= limit:
                out.append(math.inf)
                continue
            key = key_of(u)
            if key in seen:
                out.append(seen[key])
                continue
            g = gains_at(u)
            modes = {p: float(m) for p, m in stability(channel, law, g).items()}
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

    initial, values = np.empty((0, len(names))), []
    for _ in range(protocol.initial_rounds):
        need = protocol.n_initial - flown()
        if need <= 0:
            break
        sample = latin_hypercube(protocol.n_initial, len(names), rng)
        initial = np.vstack([initial, sample])
        values += assess(list(sample), "initial", limit=need)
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
def frozen_params(factor: float, coefficients=None):
    """The shipped plant data with eq. 60's coefficients (or only ``coefficients``) scaled by ``factor``."""
    from hfv_plant.params import UNCERTAIN_COEFFICIENTS

    from .simulator import default_params

    scaled = UNCERTAIN_COEFFICIENTS if coefficients is None else coefficients
    p = default_params()
    unknown = sorted(set(scaled) - set(p.coefficients))
    if unknown:
        raise ValueError(f"frozen_params: no coefficient '{unknown[0]}'")
    return dataclasses.replace(p, coefficients={n: v * factor if n in scaled else v
                                                for n, v in p.coefficients.items()})


def point_params(point: str):
    """The plant data of one of the screen's ``POINTS``."""
    if point == NOMINAL:
        return frozen_params(1.0)
    direction, factor = point_direction(point), float(point.split(" x")[1])
    return frozen_params(factor, DIRECTIONS[direction])


def frozen_margins(velocity_law: str, altitude_law: str, velocity_gains: dict, altitude_gains: dict,
                   points=POINTS, admits=None) -> dict:
    """{point: max Re s} of the sampled closed loop (both laws, flexible plant, at the trim of
    each point's plant) with the coefficients frozen at each point (the laws keep the nominal
    model). ``admits`` (a Protocol's): stop at the first point it refuses (the set is out)."""
    from .stability import closed_loop_modes, max_real

    out = {}
    for p in points:
        out[p] = max_real(closed_loop_modes(velocity_law, altitude_law, velocity_gains, altitude_gains,
                                            plant_params=point_params(p)))
        if admits is not None and not admits({p: out[p]}):
            break
    return out


#: the measured-rate observers' bandwidth, rad/s, the same for both laws: 1.25-10 on 7 levels
#: (1.25, 1.77, 2.5, 3.54, 5, 7.07, 10; each one compiled kernel per law): up to sensors.md's
#: 10 (12 and 20 depart, questions.md §4), down to where the C_L^de/c_e screen is met
OMEGA_D = Bound(1.25, 10.0, log=True, levels=7)

#: declared search ranges, per (channel, law), in comparable bandwidths (docs/verdict.md §2):
#: HB's mu_h (the triple root of E_h) and TBC's stage gains k1, k2 over the same 0.3-3 rad/s;
#: the gain on the last error (HB's K_h on E_h, TBC's k3 on the pitch-rate error) over 0.5-10
#: 1/s; integral gains over 0.05-3 1/s^2; HB's adaptation rates a decade either side of the paper's
BOUNDS = {
    ("velocity", "hb"): {"K_V1": Bound(0.1, 3.0, log=True), "K_V2": Bound(0.05, 3.0, log=True),
                         "eta_V": Bound(0.01, 1.0, log=True)},
    ("velocity", "tbc"): {"k_P": Bound(0.1, 3.0, log=True), "k_I": Bound(0.05, 3.0, log=True)},
    ("altitude", "hb"): {"K_h": Bound(0.5, 10.0, log=True), "mu_h": Bound(0.3, 3.0, log=True),
                         "eta_h": Bound(2.5, 250.0, log=True), "omega_d": OMEGA_D},
    ("altitude", "tbc"): {"k1": Bound(0.3, 3.0, log=True), "k2": Bound(0.3, 3.0, log=True),
                          "k3": Bound(0.5, 10.0, log=True), "k_i": Bound(0.05, 3.0, log=True),
                          "omega_d": OMEGA_D},
}
