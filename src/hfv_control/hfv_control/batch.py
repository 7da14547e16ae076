"""The batched engine: B independent runs of the closed loop stepped together on (B,) arrays.

Same equations, not a copy: the plant is hfv_plant.model.ARRAY (eqs. 1-7 and the RK4 period
built from the one array-generic source, hfv_plant.backend), the laws are the registered
law classes built with ``ControlLaw.batched`` (their gains and states become (B,) arrays),
the loop's rules are the loop core's own, on arrays (hfv_plant.rules: hold, diverged,
outside_envelope; ActuatorLimits.limit; the verdict texts of hfv_plant.loop.departure_verdict
and hfv_plant.plant.divergence_verdict),
the uncertainty is uncertainty.sine_factor on per-run parameters (a (27, B) matrix of
factors where runs draw each coefficient's own), and the score is
hfv_control.scoring's own accumulators (``Signals`` with one column per run), fed every
``BLOCK`` steps, so memory stays O(BLOCK x B) whatever the duration.

API (for campaigns)::

    rows = run_batch([RunSpec(scenario, velocity_law="hb", altitude_law="tbc",
                              gains={"altitude": {"tbc": {"k1": 1.2}}},
                              uncertainty=Uncertainty(amplitude=0.3, frequency=0.2),
                              plant_params=load_params().rigid()), ...])

``RunSpec`` fields mirror ``simulate()``'s arguments: the scenario (its trim, reference
profile, limits, rate, duration, default laws and gains), law names (None: the
scenario's), gain overrides channel -> law -> {gain: value} (``gain_set`` allowed), the
plant's uncertainty (an ``Uncertainty``, or a bool for the scenario's schedule on/off,
None for the scenario's), the plant's model data (None: the shipped data; the laws always
use the nominal model of the shipped data) and the duration. Each result dict is
``hfv_tools.score.summarize``'s score of the run (the dict score_bag gives for the run's
bag, without bag/metadata/label; its ``events`` count the loop's 'fault' and 'departure'
Events as the bag's) plus ``label``, ``laws``, ``departure`` (None, or step (the run's
last state), t, kind in {"envelope", "diverged"} and the simulator's verdict),
``final_state`` (the last recorded state, STATE_NAMES order) and ``wall_time`` (the
batch's wall time divided by its runs). Results come back in the order of ``rows``.

Rows are grouped by what the plant must share: plant data (by value), rate, sub-steps, number of
steps, limits and the uncertainty onset (the score's phase split); each group is stepped
in batches of at most ``max_batch`` runs, one RK4 step for all of them. Within a batch
each channel's runs are grouped by law (name and structural choices: boolean gains,
tau_cross = 0), one batched law per group, on its runs' entries. Trims are computed once
per distinct initial condition, references once per distinct profile. Not supported:
scheduled swaps (use ``simulate``). The loop's rules are simulate()'s (hfv_plant.loop):
a non-finite command is not integrated, that channel's last good command is held (the
trim input before the first) and counted as a fault, and the run flies on; a run that
leaves the envelope at step k + 1 ends there (that state is its last, it gets no
command), one whose integration k -> k + 1 diverges ends at x_k with u_k kept; a run that
ends is frozen with the simulator's verdict while the others fly on (its arrays keep
being computed, masked out of the score).
"""
from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass

import numpy as np

from hfv_plant.loop import departure_verdict
from hfv_plant.model import ARRAY
from hfv_plant.params import UNCERTAIN_COEFFICIENTS, ModelParams
from hfv_plant.plant import DivergenceError, Plant, StepResult, divergence_verdict
from hfv_plant.rules import diverged, hold, outside_envelope
from hfv_plant.trim import trim
from hfv_plant.uncertainty import Uncertainty, sine_factor
from hfv_plant.backend import NUMPY
from hfv_plant.sensors import Measurement, measurement, true_readings

from .laws import CHANNELS, PlantState, ReferenceSample, law_class
from .reference import ReferenceGenerator
from .scenario import Scenario
from .scoring import new_signals, run_label, stamp_time, summarize
from .simulator import default_params, initial_inputs, initial_state

#: steps buffered before they are folded into the score's running sums
BLOCK = 256
COMMAND = {"velocity": "throttle", "altitude": "elevator"}


@dataclass(frozen=True)
class RunSpec:
    """One run of a batch (see the module docstring)."""

    scenario: Scenario
    velocity_law: str | None = None
    altitude_law: str | None = None
    gains: dict | None = None
    uncertainty: Uncertainty | bool | None = None
    plant_params: ModelParams | None = None
    duration: float | None = None


@dataclass
class _Run:
    """A RunSpec resolved: everything the engine needs, checked."""

    index: int
    spec: RunSpec
    names: dict
    gains: dict        # channel -> the law's gain dict
    structure: dict    # channel -> (law name, structural choices): the law group
    uncertainty: Uncertainty
    params: ModelParams
    n: int
    key: tuple


def _resolve(i: int, spec: RunSpec) -> _Run:
    sc = spec.scenario
    if sc.swaps:
        raise ValueError(f"run {i}: the batched engine does not fly scheduled swaps; use simulate()")
    _check_sensors(i, sc)
    rate = sc.rate
    T = sc.duration if spec.duration is None else float(spec.duration)
    if not (T > 0 and math.isfinite(T)) or round(T * rate) < 1:
        raise ValueError(f"run {i}: duration must cover at least one period, got {spec.duration!r}")
    n = int(round(T * rate))
    names = {"velocity": spec.velocity_law or sc.laws["velocity"], "altitude": spec.altitude_law or sc.laws["altitude"]}
    gains, structure = {}, {}
    for ch in CHANNELS:
        g = dict(sc.gains.get(ch, {}).get(names[ch], {}))
        g.update(((spec.gains or {}).get(ch) or {}).get(names[ch], {}))
        structure[ch] = (names[ch], _structure(ch, names[ch], rate, sc.limits, repr(sorted(g.items())), g))
        gains[ch] = g
    unc = spec.uncertainty
    if unc is None or isinstance(unc, bool):
        unc = sc.uncertainty.make(unc)
    params = spec.plant_params or default_params()
    key = (_params_key(params), rate, sc.substeps, n, sc.limits, float(sc.uncertainty.start))
    return _Run(i, spec, names, gains, structure, unc, params, n, key)


def _params_key(p: ModelParams) -> tuple:
    """Plant data by value (equal data built twice, e.g. two ``rigid()`` calls, is one group)."""
    return tuple(sorted(p.coefficients.items())) + tuple(
        getattr(p, f.name) for f in dataclasses.fields(p) if f.name not in ("coefficients", "placeholders"))


_STRUCTURES: dict = {}


def _structure(channel: str, name: str, rate: float, limits, key: str, gains: dict) -> tuple:
    """A law's structural choices (boolean gains, tau_cross = 0), from a scalar law built with
    the run's gains, which validates them too (cached per distinct gain set)."""
    k = (channel, name, rate, limits, key)
    if k not in _STRUCTURES:
        law = law_class(channel, name)(1.0 / rate, params=default_params(), limits=limits, **gains)
        _STRUCTURES[k] = (tuple(sorted((g, v) for g, v in law.gains.items() if law.GAINS[g].structural)),
                          getattr(law, "_cross_held", None))
    return _STRUCTURES[k]


_TRIMS: dict = {}


def _trim(run: _Run) -> tuple:
    """(x0, inputs before) as simulate() takes them: the simulator's cached trim for the
    shipped data, else a trim of the run's plant data (cached here per condition)."""
    sc = run.spec.scenario
    if run.spec.plant_params is None:
        return initial_state(sc), initial_inputs(sc)
    ini = sc.initial
    key = (id(run.params), ini.V, ini.h, ini.gamma, sc.limits)
    if key not in _TRIMS:
        tr = trim(ini.V, ini.h, run.params, gamma=ini.gamma, limits=sc.limits)
        _TRIMS[key] = (run.params, tr.x, (tr.Phi, tr.delta_e))   # keeps params alive: its id stays valid
    return _TRIMS[key][1:]


class BatchCoefficients:
    """Per-run coefficient vectors c(t) = fixed + f(t) * scaled (the plant's _Coefficients
    rule), as 27 rows of (B,) arrays, memoised on t.

    f(t) is hfv_plant.uncertainty.sine_factor on per-run parameters: a (B,) vector when no run
    draws its coefficients independently (one common factor per run, eq. 60's form with its
    phase and onset ramp), else a (27, B) matrix, one f_i per coefficient and run
    (``Uncertainty.sines``; 1 for coefficients a run does not perturb). ``factor(t)`` is what
    the scalar plant reports in State.uncertainty_factor: the common factor, or the mean f_i
    of a run's perturbed coefficients (``Uncertainty.factor``)."""

    def __init__(self, params: ModelParams, uncertainties: list):
        nominal = np.array(params.coefficient_vector())
        self.active = np.array([u.active for u in uncertainties])
        affected = np.array([[name in u.coefficients for u in uncertainties]
                             for name in UNCERTAIN_COEFFICIENTS]).reshape(len(nominal), len(uncertainties))
        affected &= self.active
        self.nominal = tuple(float(v) for v in nominal)
        self.fixed = np.where(affected, 0.0, nominal[:, None])
        self.scaled = np.where(affected, nominal[:, None], 0.0)
        self.all_scaled = not self.fixed.any()
        self.any_active = bool(self.active.any())
        self.start = np.array([u.start for u in uncertainties])
        self.ramp = np.array([u.ramp for u in uncertainties])
        self.first_start = float(self.start[self.active].min()) if self.any_active else math.inf
        self.per_coefficient = any(u.overrides for u in uncertainties)
        if self.per_coefficient:   # (27, B) sine parameters; a = 0 where a run leaves a coefficient alone
            sines = [{name: (a, w, ph) for name, a, w, ph in u.sines()} for u in uncertainties]
            table = np.array([[s.get(name, (0.0, 0.0, 0.0)) for s in sines] for name in UNCERTAIN_COEFFICIENTS])
            self.amplitude, self.frequency, self.phase = np.moveaxis(table, -1, 0)
            self.affected = affected
            self.count = np.maximum(affected.sum(axis=0), 1)
            self.common = np.array([not u.overrides for u in uncertainties])
        else:
            self.amplitude = np.array([u.amplitude for u in uncertainties])
            self.frequency = np.array([u.frequency for u in uncertainties])
            self.phase = np.array([u.phase for u in uncertainties])
        self._t = None
        self._f = None
        self._c = self.nominal

    def factors(self, t: float) -> np.ndarray:
        """f(t): (B,) common factors, or (27, B) per coefficient (see the class docstring)."""
        if t != self._t:
            self._t = t
            self._f = np.where(self.active, sine_factor(t, self.start, self.amplitude, self.frequency,
                                                        self.phase, self.ramp), 1.0)
            self._c = None
        return self._f

    def at(self, t: float):
        if t <= self.first_start:
            return self.nominal
        f = self.factors(t)
        if self._c is None:
            # 0 + f C0 is f C0: skip the addition where every coefficient is perturbed
            self._c = tuple(f * self.scaled) if self.all_scaled else tuple(self.fixed + f * self.scaled)
        return self._c

    def factor(self, t: float):
        """The factor reported in the state (1 where a run's uncertainty is inactive)."""
        if not self.any_active or t <= self.first_start:
            return 1.0
        f = self.factors(t)
        if not self.per_coefficient:
            return f
        mean = np.where(self.affected, f, 0.0).sum(axis=0) / self.count
        # a run without overrides reports its one factor itself (all its f_i are equal)
        own = f[np.argmax(self.affected, axis=0), np.arange(f.shape[1])]
        return np.where(self.active, np.where(self.common, own, mean), 1.0)


def _references(runs: list, n: int, dt: float):
    """ReferenceSample fields per step: one table (n+1, 8) per distinct profile, and each run's profile."""
    tables, index, which = [], {}, []
    for run in runs:
        sc = run.spec.scenario
        key = (sc.reference, sc.initial.V, sc.initial.h)
        if key not in index:
            gen = ReferenceGenerator(sc)
            index[key] = len(tables)
            tables.append(np.array([gen.sample(k, k * dt)[2:] for k in range(n + 1)]))
        which.append(index[key])
    return np.stack(tables), np.array(which)


class _Score:
    """The score's accumulators for the batch, fed BLOCK steps at a time."""

    STATE = ("step", "velocity", "altitude", "eta1", "eta2", "flight_path_angle", "pitch", "pitch_rate",
             "angle_of_attack")

    def __init__(self, t_u: float, B: int, dt: float):
        self.states, self.errors, self.commands = new_signals(t_u, B)
        self.dt, self.B = dt, B
        z = lambda: np.zeros((BLOCK, B))  # noqa: E731
        self.s = {name: z() for name in self.STATE}
        self.e = {ch: z() for ch in CHANNELS}
        self.c = {ch: (z(), z(), z()) for ch in CHANNELS}
        self.s_mask = np.zeros((BLOCK, B), dtype=bool)
        self.c_mask = np.zeros((BLOCK, B), dtype=bool)
        self.k0 = 0          # step of the first buffered row
        self.rows = 0

    def state(self, k: int, x, alpha, ref_V, ref_h, mask):
        i = k - self.k0
        s = self.s
        s["step"][i] = k
        for name, v in zip(self.STATE[1:], (x[0], x[1], x[5], x[7], x[2], x[3], x[4], alpha)):
            s[name][i] = v
        self.e["velocity"][i] = x[0] - ref_V
        self.e["altitude"][i] = x[1] - ref_h
        self.s_mask[i] = mask
        self.c_mask[i] = False
        self.rows = i + 1

    def command(self, k: int, cmds: dict, mask):
        """``cmds``: channel -> (value, saturated, tracking_error) of every run."""
        i = k - self.k0
        for ch, c in cmds.items():
            v, sat, err = self.c[ch]
            v[i], sat[i], err[i] = c
        self.c_mask[i] = mask

    def flush(self):
        m = self.rows
        if not m:
            return
        t = stamp_time(np.arange(self.k0, self.k0 + m), self.dt)
        sm, cm = self.s_mask[:m], self.c_mask[:m]
        self.states.add(t, {name: a[:m] for name, a in self.s.items()}, sm)
        for ch in CHANNELS:
            self.errors[ch].add(t, {"error": self.e[ch][:m]}, sm)
            v, sat, err = self.c[ch]
            self.commands[ch].add(t, {COMMAND[ch]: v[:m], "saturated": sat[:m], "tracking_error": err[:m]}, cm)
        self.k0 += m
        self.rows = 0


def _law_groups(runs: list, channel: str, dt: float, limits, shared: dict) -> list:
    """[(batched law, indices of its runs or None for all)] of one channel; equal index sets
    of the two channels are one array (``shared``), so their runs' entries are gathered once."""
    groups: dict = {}
    for j, run in enumerate(runs):
        groups.setdefault(run.structure[channel], []).append(j)
    out = []
    for (name, _), idx in groups.items():
        law = law_class(channel, name).batched(dt, [runs[j].gains[channel] for j in idx], params=default_params(),
                                               limits=limits)
        out.append((law, None if len(idx) == len(runs) else shared.setdefault(tuple(idx), np.array(idx))))
    return out


def _commands(groups: list, s: PlantState, r: ReferenceSample, B: int, gathered: dict) -> tuple:
    """(value, saturated, tracking_error) of every run, each law group on its runs' entries
    (``gathered``: this step's (state, reference) per index array, shared by the channels)."""
    if len(groups) == 1 and groups[0][1] is None:
        c = groups[0][0].step(s, r)
        return c.value, c.saturated, c.diagnostics["tracking_error"]
    value, sat, err = np.empty(B), np.empty(B, dtype=bool), np.empty(B)
    for law, idx in groups:
        if id(idx) not in gathered:
            gathered[id(idx)] = (_take_state(s, idx),
                                 ReferenceSample(r.step, r.t, *[v[idx] if np.ndim(v) else v for v in r[2:]]))
        c = law.step(*gathered[id(idx)])
        value[idx], sat[idx], err[idx] = c.value, c.saturated, c.diagnostics["tracking_error"]
    return value, sat, err


# ---- the sensors' readings of every run (the measured readings of the laws need them) ----
def _check_sensors(i: int, sc: Scenario) -> None:
    """Sensor errors draw per run and step from the run's own streams: the scalar engine's."""
    if not sc.sensors.exact:
        raise ValueError(f"run {i}: the batched engine reads noise-free sensors only; fly sensor errors "
                         "(the scenario's sensors section) with simulate()")


def _sensed(x, Pa, da, c, p: ModelParams) -> Measurement:
    """What the sensors read at x_k under the held inputs and coefficients in force (the plant's
    StepResult.measurement, noise-free, on (B,) arrays)."""
    return measurement(true_readings(x, (Pa, da), c, p, ARRAY), p.g)


def _take_state(s: PlantState, idx) -> PlantState:
    """The PlantState of the runs ``idx`` (their entries of every array, the measurement's too)."""
    pick = lambda v: v[idx] if np.ndim(v) else v   # noqa: E731
    return PlantState(s.step, s.t, *[pick(v) for v in s[2:-1]], Measurement(*[pick(v) for v in s.measurement]))
# ---- end of the sensors' block ----


def _plant_verdict(run: _Run, k: int, x_k: tuple, u: tuple) -> str:
    """Plant.step's own verdict for run ``run``'s step k -> k + 1 from x_k under the held
    commands u, which the batch found diverging ('' if the scalar step, from the batch's x_k
    equal to rounding, does not diverge): numpy gives inf where math raises OverflowError,
    and the verdict says which happened as the simulator's does."""
    sc = run.spec.scenario
    plant = Plant(run.params, uncertainty=run.uncertainty, limits=sc.limits, rate=sc.rate, substeps=sc.substeps)
    plant.reset(x_k, k)
    try:
        plant.step(*u)
    except DivergenceError as exc:
        return str(exc)
    return ""


def _run_group(runs: list) -> list:
    first = runs[0]
    sc = first.spec.scenario
    B, n, dt, p, limits = len(runs), first.n, 1.0 / sc.rate, first.params, sc.limits
    wall0 = time.perf_counter()
    shared_idx: dict = {}
    laws = {ch: _law_groups(runs, ch, dt, limits, shared_idx) for ch in CHANNELS}
    trims = [_trim(r) for r in runs]
    x = tuple(np.array([tr[0][j] for tr in trims], dtype=float) for j in range(9))
    Pa = np.array([tr[1][0] for tr in trims], dtype=float)
    da = np.array([tr[1][1] for tr in trims], dtype=float)
    coeffs = BatchCoefficients(p, [r.uncertainty for r in runs])
    tables, which = _references(runs, n, dt)
    shared = tables[0].tolist() if tables.shape[0] == 1 else None   # one profile: Python floats broadcast
    # the score's phases split at the scenario's uncertainty onset (shared by the group), as in a bag's metadata
    score = _Score(float(sc.uncertainty.start), B, dt)
    last_x = np.full((9, B), np.nan)    # each run's last recorded state
    alive = np.ones(B, dtype=bool)       # records its state at this step
    departure = [None] * B
    faults = np.zeros(B, dtype=int)
    good = (Pa, da)                      # each channel's last good command (PlantLoop.reset)
    eqs, substeps = ARRAY, sc.substeps

    def ends_outside(k: int, x, alpha, mask) -> np.ndarray:
        """Runs whose state x_k is outside the envelope: their last state, with the verdict."""
        leaving = outside_envelope(alpha, x[2], x[3]) & mask
        for j in np.flatnonzero(leaving):
            xj = tuple(float(v[j]) for v in x)
            last_x[:, j] = xj
            r = StepResult(k, k * dt, xj, math.nan, math.nan, math.nan, False, False, math.nan, float(alpha[j]))
            departure[j] = {"step": k, "t": k * dt, "kind": "envelope", "reason": departure_verdict(r)}
        return leaving

    with np.errstate(all="ignore"):      # frozen runs may overflow; they are masked out
        alpha = x[3] - x[2]
        leaving = ends_outside(0, x, alpha, alive)
        for k in range(n + 1):
            t = k * dt
            R = shared[k] if shared is not None else tables[which, k].T
            score.state(k, x, alpha, R[0], R[3], alive)
            alive &= ~leaving            # the last state gets no command
            if k == n or not alive.any():
                break
            s = PlantState(k, t, *x, alpha, eqs.dynamic_pressure(x[0], x[1], p), coeffs.factor(t), Pa, da,
                           _sensed(x, Pa, da, coeffs.at(t), p))
            r = ReferenceSample(k, t, *R)
            gathered: dict = {}
            cmds = {ch: _commands(laws[ch], s, r, B, gathered) for ch in CHANNELS}
            score.command(k, cmds, alive)
            held = [hold(cmds[ch][0], g) for ch, g in zip(CHANNELS, good)]
            good = tuple(u for u, _ in held)
            faults += sum(refused & alive for _, refused in held)
            Pa, da, _, _ = limits.limit(*good)
            x_k, x = x, eqs.rk4_period(x, (Pa, da), coeffs.at, t, dt, substeps, p)
            bad = diverged(x) & alive
            for j in np.flatnonzero(bad):   # x_k is its last state; u_k was sent (simulate keeps it)
                last = tuple(float(v[j]) for v in x_k)
                last_x[:, j] = last
                reason = _plant_verdict(runs[j], k, last, (float(good[0][j]), float(good[1][j])))
                departure[j] = {"step": k, "t": t, "kind": "diverged", "reason": reason or divergence_verdict(
                    k, t, dt, tuple(float(v[j]) for v in x), last)}
            alive &= ~bad
            alpha = x[3] - x[2]
            leaving = ends_outside(k + 1, x, alpha, alive)
            if score.rows == BLOCK:
                score.flush()
        score.flush()
    last_x[:, alive] = np.array(x)[:, alive]
    wall = (time.perf_counter() - wall0) / B
    out = []
    for j, run in enumerate(runs):
        laws_j = dict(run.names)
        events = {"switch": 0, "fault": int(faults[j]), "departure": int(departure[j] is not None)}
        events = {kind: count for kind, count in events.items() if count or kind == "switch"}  # as score_bag counts
        row = summarize(score.states.t_u, score.states, score.errors, score.commands, laws_j, events, j=j)
        row.update(label=run_label({"laws": laws_j}), laws=laws_j, departure=departure[j],
                   final_state=tuple(float(v) for v in last_x[:, j]), wall_time=wall)
        out.append(row)
    return out


def run_batch(rows: list, max_batch: int = 4096) -> list:
    """Fly every RunSpec of ``rows`` (grouped and batched, see the module docstring); one
    result dict per row, in order. Bad rows raise ValueError naming the row, before any run."""
    runs = [_resolve(i, spec) for i, spec in enumerate(rows)]
    groups: dict = {}
    for run in runs:
        groups.setdefault(run.key, []).append(run)
    results = [None] * len(runs)
    for group in groups.values():
        for lo in range(0, len(group), max_batch):
            chunk = group[lo:lo + max_batch]
            for run, res in zip(chunk, _run_group(chunk)):
                results[run.index] = res
    return results
