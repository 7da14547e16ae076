"""The batched engine: B independent runs of the closed loop stepped together on (B,) arrays.

Same equations, not a copy: the plant is hfv_plant.model.ARRAY (eqs. 1-7 and the RK4 period
built from the one array-generic source, hfv_plant.backend), the laws are the registered
law classes built with ``ControlLaw.batched`` (their gains and states become (B,) arrays),
the loop's rules are the loop core's own, on arrays (hfv_plant.rules: hold, diverged,
outside_envelope; ActuatorLimits.limit; the verdict texts of hfv_plant.loop.departure_verdict
and hfv_plant.plant.divergence_verdict),
the uncertainty is uncertainty.sine_factor's on per-run parameters (a (27, B) matrix of
factors where runs draw each coefficient's own), evaluated at the RK4 stage times by angle
addition (``uncertainty.GridFactors``), and the score is
hfv_sim.scoring's own accumulators (``Signals`` with one column per run), fed every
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
steps and limits (each run keeps its own uncertainty, onset included, and its score's phase split); each group is stepped
in batches of at most ``max_batch`` runs, one RK4 step for all of them. Within a batch
each channel's runs are grouped by law (name and structural choices: boolean gains,
tau_cross = 0), one batched law per group, on its runs' entries (runs are ordered by law group,
so a group's entries are a slice: views, no gathers). Trims are computed once
per distinct initial condition, references once per distinct profile. Not supported:
scheduled swaps (use ``simulate``). The loop's rules are simulate()'s (hfv_plant.loop):
a non-finite command is not integrated, that channel's last good command is held (the
trim input before the first) and counted as a fault, and the run flies on; a run that
leaves the envelope at step k + 1 ends there (that state is its last, it gets no
command), one whose integration k -> k + 1 diverges ends at x_k with u_k kept; a run that
ends is frozen with the simulator's verdict while the others fly on: masked out of the score
at once and, at the next score flush (every ``BLOCK`` steps), compacted away from every array
(``_Flight._compact``: the plant, the coefficients, the references, each law rebuilt on its
kept runs' gains with its ``STATE`` carried over), so it is no longer computed. A per-run
measurement at x_k (sensors) belongs in ``_Flight.plant_state``; per-run arrays it keeps follow
the compaction there.
"""
from __future__ import annotations

import dataclasses
import math
import sys
import time
from dataclasses import dataclass

import numpy as np

from hfv_plant.loop import departure_verdict
from hfv_plant.model import ARRAY
from hfv_plant.params import UNCERTAIN_COEFFICIENTS, ModelParams
from hfv_plant.plant import DivergenceError, Plant, StepResult, divergence_verdict
from hfv_plant.rules import diverged, hold, outside_envelope
from hfv_plant.trim import trim
from hfv_plant.sensors import SENSORS, Measurement, Sensors, measurement, true_readings
from hfv_plant.uncertainty import GridFactors, Uncertainty

from hfv_control.laws import CHANNELS, PlantState, ReferenceSample, law_class
from hfv_control.laws.base import Truth
from hfv_control.reference import ReferenceGenerator
from hfv_control.scenario import Scenario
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
    key = (_params_key(params), rate, sc.substeps, n, sc.limits)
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
        cls = law_class(channel, name)
        truth = Truth(default_params(), Uncertainty.off()) if cls.needs_truth(gains) else None   # checks only
        law = cls(1.0 / rate, params=default_params(), limits=limits, truth=truth, **gains)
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
    (``Uncertainty.sines``; 1 for coefficients a run does not perturb). It is evaluated by
    ``uncertainty.GridFactors`` on the grid of the RK4 stage times (spacing h/2, ``2 substeps``
    points per period): angle additions instead of a sine per stage, equal to sine_factor to
    rounding. ``factor(t)`` is what the scalar plant reports in State.uncertainty_factor: the
    common factor, or the mean f_i of a run's perturbed coefficients (``Uncertainty.factor``)."""

    def __init__(self, params: ModelParams, uncertainties: list, dt: float, substeps: int):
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
        start = np.array([u.start for u in uncertainties])
        self.first_start = float(start[self.active].min()) if self.any_active else math.inf
        self.per_coefficient = any(u.overrides for u in uncertainties)
        if self.per_coefficient:   # (27, B) sine parameters; a = 0 where a run leaves a coefficient alone
            sines = [{name: (a, w, ph) for name, a, w, ph in u.sines()} for u in uncertainties]
            table = np.array([[s.get(name, (0.0, 0.0, 0.0)) for s in sines] for name in UNCERTAIN_COEFFICIENTS])
            amplitude, frequency, phase = np.moveaxis(table, -1, 0)
            self.affected = affected
            self.count = np.maximum(affected.sum(axis=0), 1)
            self.common = np.array([not u.overrides for u in uncertainties])
        else:
            amplitude = np.array([u.amplitude for u in uncertainties])
            frequency = np.array([u.frequency for u in uncertainties])
            phase = np.array([u.phase for u in uncertainties])
        # an inactive run's factors are 1: amplitude 0
        self.grid = GridFactors(start, amplitude * self.active, frequency, phase,
                                np.array([u.ramp for u in uncertainties]), 0.5 * dt / substeps, 2 * substeps)
        self._f = None
        self._c = self.nominal

    def factors(self, t: float) -> np.ndarray:
        """f(t): (B,) common factors, or (27, B) per coefficient (see the class docstring)."""
        return self.grid.at(t)

    def take(self, keep: np.ndarray) -> None:
        """Only the runs ``keep`` (positions) from now on (the batch's compaction)."""
        for name in ("active", "fixed", "scaled", "affected", "count", "common"):
            if hasattr(self, name):
                setattr(self, name, getattr(self, name)[..., keep])
        self.any_active = bool(self.active.any())
        self.grid.take(keep)
        self._f = None

    def at(self, t: float):
        if t <= self.first_start:
            return self.nominal
        f = self.factors(t)
        if f is not self._f:
            self._f = f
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
    """The score's accumulators for the batch's ``B`` runs, fed BLOCK steps at a time from the
    active runs' columns (``ids``: their positions among the B, None while all are active)."""

    STATE = ("step", "velocity", "altitude", "eta1", "eta2", "flight_path_angle", "pitch", "pitch_rate",
             "angle_of_attack")

    def __init__(self, t_u: np.ndarray, B: int, dt: float):
        self.states, self.errors, self.commands = new_signals(t_u, B)
        self.dt, self.B = dt, B
        self.ids = None
        self._buffers(B)
        self.k0 = 0          # step of the first buffered row
        self.rows = 0

    def _buffers(self, width: int):
        z = lambda: np.zeros((BLOCK, width))  # noqa: E731
        self.s = {name: z() for name in self.STATE}
        self.e = {ch: z() for ch in CHANNELS}
        self.c = {ch: (z(), z(), z()) for ch in CHANNELS}
        self.s_mask = np.zeros((BLOCK, width), dtype=bool)
        self.c_mask = np.zeros((BLOCK, width), dtype=bool)

    def compact(self, ids: np.ndarray):
        """After a flush: columns for the runs ``ids`` (positions among the B) from now on."""
        self.ids = ids
        self._buffers(len(ids))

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

    def block(self, k0: int, m: int, X, alpha, C, R, s_mask, c_mask):
        """Rows k0 .. k0 + m - 1 at once, then a flush (the compiled engine): ``X`` (BLOCK, 9, B)
        states, ``alpha`` (BLOCK, B), ``C`` (BLOCK, 6, B) each channel's (value, saturated,
        tracking_error), ``R`` (m, 8, B) the references, masks (BLOCK, B)."""
        s = self.s
        s["step"][:m] = np.arange(k0, k0 + m)[:, None]
        for name, q in zip(self.STATE[1:-1], (0, 1, 5, 7, 2, 3, 4)):
            s[name][:m] = X[:m, q]
        s["angle_of_attack"][:m] = alpha[:m]
        self.e["velocity"][:m] = X[:m, 0] - R[:, 0]
        self.e["altitude"][:m] = X[:m, 1] - R[:, 3]
        for q, ch in enumerate(CHANNELS):
            v, sat, err = self.c[ch]
            v[:m], sat[:m], err[:m] = C[:m, 3 * q], C[:m, 3 * q + 1], C[:m, 3 * q + 2]
        self.s_mask[:m], self.c_mask[:m] = s_mask[:m], c_mask[:m]
        self.k0, self.rows = k0, m
        self.flush()

    def command(self, k: int, cmds: dict, mask):
        """``cmds``: channel -> (value, saturated, tracking_error) of every active run."""
        i = k - self.k0
        for ch, c in cmds.items():
            v, sat, err = self.c[ch]
            v[i], sat[i], err[i] = c
        self.c_mask[i] = mask

    def flush(self):
        m = self.rows
        if not m:
            return
        cols = self.ids      # the active runs' columns: the accumulators of the others are left as they are
        t = stamp_time(np.arange(self.k0, self.k0 + m), self.dt)
        sm, cm = self.s_mask[:m], self.c_mask[:m]
        self.states.add(t, {name: a[:m] for name, a in self.s.items()}, sm, cols)
        for ch in CHANNELS:
            self.errors[ch].add(t, {"error": self.e[ch][:m]}, sm, cols)
            v, sat, err = self.c[ch]
            self.commands[ch].add(t, {COMMAND[ch]: v[:m], "saturated": sat[:m], "tracking_error": err[:m]}, cm, cols)
        self.k0 += m
        self.rows = 0


def _selection(positions: np.ndarray, width: int):
    """Positions in the active arrays as the cheapest index: None (all), a slice (a contiguous
    run of positions: views, no copies) or the index array."""
    if len(positions) == width:
        return None
    lo = int(positions[0])
    if positions[-1] - lo + 1 == len(positions):
        return slice(lo, lo + len(positions))
    return positions


@dataclass
class _LawGroup:
    """One batched law of a channel: ``sel`` its runs' positions in the active arrays
    (``_selection``), ``gains`` their gain dicts (to rebuild it on fewer runs)."""

    law: object
    sel: object
    gains: list
    truths: list | None = None    # the plant's Truth per run, for an oracle law (laws.base.Truth)

    @property
    def key(self):
        sel = self.sel
        return None if sel is None else (sel.start, sel.stop) if isinstance(sel, slice) else sel.tobytes()


def _law_groups(runs: list, channel: str, dt: float, limits) -> list:
    """[_LawGroup] of one channel (runs are ordered by law group: ``_law_order``)."""
    groups: dict = {}
    for j, run in enumerate(runs):
        groups.setdefault(run.structure[channel], []).append(j)
    out = []
    for (name, _), idx in groups.items():
        gains = [runs[j].gains[channel] for j in idx]
        cls = law_class(channel, name)
        truths = [Truth(runs[j].params, runs[j].uncertainty) for j in idx] if cls.needs_truth(gains[0]) else None
        law = cls.batched(dt, gains, params=default_params(), limits=limits, truths=truths)
        out.append(_LawGroup(law, _selection(np.array(idx), len(runs)), gains, truths))
    return out


def _law_order(run: _Run, first_seen: dict) -> tuple:
    """Sort key that makes each channel's law group a contiguous run of positions (a slice)
    whenever the two channels' groups nest, as in campaigns' law pairs."""
    return tuple(first_seen.setdefault((ch, run.structure[ch]), len(first_seen)) for ch in CHANNELS)


def _take_law(group: _LawGroup, keep: np.ndarray, dt: float, limits) -> object:
    """The group's batched law on its runs ``keep`` (bool, one per run of the group): rebuilt
    from their gains (every gain-derived constant), its internal states (``STATE``) carried over.
    A per-run array attribute that is neither (a state not listed in STATE) would be lost: refused."""
    old = group.law
    gains = [g for g, k in zip(group.gains, keep) if k]
    truths = [t for t, k in zip(group.truths, keep) if k] if group.truths else None
    new = type(old).batched(dt, gains, params=default_params(), limits=limits, truths=truths)
    for name in old.STATE:
        v = getattr(old, name)
        setattr(new, name, v[keep] if np.ndim(v) else v)   # a state still at its common initial value stays
    width = len(keep)
    for name, v in vars(old).items():
        if name not in old.STATE and isinstance(v, np.ndarray) and v.shape[-1:] == (width,):
            if not np.array_equal(v[..., keep], getattr(new, name, None), equal_nan=True):
                raise RuntimeError(f"{old.channel} law '{old.name}': per-run array '{name}' is not in STATE; "
                                   "the batch cannot carry it over")
    group.gains, group.truths = gains, truths
    return new


def _commands(groups: list, s: PlantState, r: ReferenceSample, width: int, gathered: dict) -> tuple:
    """(value, saturated, tracking_error) of every active run, each law group on its runs' entries
    (``gathered``: this step's (state, reference) per selection, shared by the channels)."""
    if len(groups) == 1 and groups[0].sel is None:
        c = groups[0].law.step(s, r)
        return c.value, c.saturated, c.diagnostics["tracking_error"]
    value, sat, err = np.empty(width), np.empty(width, dtype=bool), np.empty(width)
    for g in groups:
        sel, key = g.sel, g.key
        if key not in gathered:
            gathered[key] = (_take_state(s, sel),
                             ReferenceSample(r.step, r.t, *[v[sel] if isinstance(v, np.ndarray) else v for v in r[2:]]))
        c = g.law.step(*gathered[key])
        value[sel], sat[sel], err[sel] = c.value, c.saturated, c.diagnostics["tracking_error"]
    return value, sat, err


# ---- the sensors' readings of every run (the measured readings of the laws need them) ----
class _SensorErrors:
    """Each run's sensor errors (its scenario's ``sensors``), drawn BLOCK states at a time from
    the run's own streams: the draws its scalar plant makes one state at a time
    (hfv_plant.sensors.Sensors.offsets), added in the same order (bias, then noise)."""

    def __init__(self, runs: list):
        self.active = not all(r.spec.scenario.sensors.exact for r in runs)
        self.sensors = [Sensors(r.spec.scenario.sensors) for r in runs] if self.active else []
        self.k0 = None
        self.bias, self.noise = {}, {}

    def _draw(self, k: int) -> None:
        per = [s.offsets(BLOCK) for s in self.sensors]
        self.k0 = k
        self.bias = {name: np.array([p[name][0] if name in p else 0.0 for p in per])
                     for name in SENSORS if any(name in p for p in per)}
        none = np.zeros(BLOCK)
        self.noise = {name: np.stack([p[name][1] if name in p and p[name][1] is not None else none for p in per],
                                     axis=1)
                      for name in SENSORS if any(name in p and p[name][1] is not None for p in per)}

    def take(self, keep: np.ndarray) -> None:
        """Keep the runs ``keep`` (positions among the active ones; _Flight._compact)."""
        if self.active:
            self.sensors = [self.sensors[j] for j in keep]
            self.bias = {name: b[keep] for name, b in self.bias.items()}
            self.noise = {name: v[:, keep] for name, v in self.noise.items()}

    def add(self, k: int, readings: tuple) -> tuple:
        """The readings of state k (SENSORS order, (B,) arrays) with the runs' errors."""
        if not self.active:
            return readings
        if self.k0 is None or k - self.k0 >= BLOCK:
            self._draw(k)
        out = list(readings)
        for j, name in enumerate(SENSORS):
            if name in self.bias:
                out[j] = out[j] + self.bias[name]
            if name in self.noise:
                out[j] = out[j] + self.noise[name][k - self.k0]
        return tuple(out)


def _sensed(k: int, errors: _SensorErrors, x, Pa, da, c, p: ModelParams) -> Measurement:
    """What the sensors read at x_k under the held inputs and coefficients in force, with each
    run's errors (the plant's StepResult.measurement, on (B,) arrays)."""
    return measurement(errors.add(k, true_readings(x, (Pa, da), c, p, ARRAY)), p.g)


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


class _Flight:
    """One batch in flight. Its arrays hold the active runs only: a run that ends is frozen
    with its verdict and, at the next score flush, compacted away (``_compact``), so the
    plant, the coefficients and the laws stop computing it; ``ids`` are the active runs'
    positions among the batch's B, the score and the results are kept for all B."""

    def __init__(self, runs: list):
        first = runs[0]
        sc = first.spec.scenario
        self.runs, self.B, self.n, self.dt, self.p = runs, len(runs), first.n, 1.0 / sc.rate, first.params
        self.limits, self.substeps = sc.limits, sc.substeps
        self.laws = {ch: _law_groups(runs, ch, self.dt, self.limits) for ch in CHANNELS}
        trims = [_trim(r) for r in runs]
        self.x = tuple(np.array([tr[0][j] for tr in trims], dtype=float) for j in range(9))
        self.Pa = np.array([tr[1][0] for tr in trims], dtype=float)
        self.da = np.array([tr[1][1] for tr in trims], dtype=float)
        self.good = (self.Pa, self.da)       # each channel's last good command (PlantLoop.reset)
        self.coeffs = BatchCoefficients(self.p, [r.uncertainty for r in runs], self.dt, self.substeps)
        self.sensor_errors = _SensorErrors(runs)
        self.tables, self.which = _references(runs, self.n, self.dt)
        # one profile: Python floats broadcast
        self.shared = self.tables[0].tolist() if self.tables.shape[0] == 1 else None
        # the score's phases split at each run's scenario's uncertainty onset, as in a bag's metadata
        self.score = _Score(np.array([float(r.spec.scenario.uncertainty.start) for r in runs]), self.B, self.dt)
        self.ids = np.arange(self.B)
        self.alive = np.ones(self.B, dtype=bool)       # records its state at this step
        self.faults = np.zeros(self.B, dtype=int)      # refused commands, per active run
        self.last_x = np.full((9, self.B), np.nan)     # each run's last recorded state
        self.departure = [None] * self.B
        self.fault_count = np.zeros(self.B, dtype=int)  # per run of the batch (from faults at compactions, end)

    def plant_state(self, k: int, t: float) -> PlantState:
        """x_k as the laws see it (the State message's content, the sensors' readings included),
        every active run. Per-run arrays kept here (the sensor errors) are indexed by ``keep``
        in ``_compact``, as the laws' states are."""
        x = self.x
        return PlantState(k, t, *x, self.alpha, ARRAY.dynamic_pressure(x[0], x[1], self.p), self.coeffs.factor(t),
                          self.Pa, self.da,
                          _sensed(k, self.sensor_errors, x, self.Pa, self.da, self.coeffs.at(t), self.p))

    def _left_envelope(self, i: int, k: int, xj: tuple, alpha: float) -> None:
        """Run i's state x_k is outside the envelope: its last state, with the verdict."""
        self.last_x[:, i] = xj
        r = StepResult(k, k * self.dt, xj, math.nan, math.nan, math.nan, False, False, math.nan, alpha)
        self.departure[i] = {"step": k, "t": k * self.dt, "kind": "envelope", "reason": departure_verdict(r)}

    def _left_domain(self, i: int, k: int, last: tuple, good: tuple, bad: tuple) -> None:
        """Run i's integration k -> k + 1 diverged (to ``bad``): x_k is its last state, u_k was
        sent (simulate keeps it), the verdict is Plant.step's."""
        t = k * self.dt
        self.last_x[:, i] = last
        reason = _plant_verdict(self.runs[i], k, last, good)
        self.departure[i] = {"step": k, "t": t, "kind": "diverged",
                             "reason": reason or divergence_verdict(k, t, self.dt, bad, last)}

    def _ends_outside(self, k: int) -> np.ndarray:
        """Active runs whose state x_k is outside the envelope."""
        x, alpha = self.x, self.alpha
        leaving = outside_envelope(alpha, x[2], x[3]) & self.alive
        for j in np.flatnonzero(leaving):
            self._left_envelope(self.ids[j], k, tuple(float(v[j]) for v in x), float(alpha[j]))
        return leaving

    def _diverged(self, k: int, x_k: tuple) -> np.ndarray:
        """Active runs whose integration k -> k + 1 diverged."""
        bad = diverged(self.x) & self.alive
        good = self.good
        for j in np.flatnonzero(bad):
            self._left_domain(self.ids[j], k, tuple(float(v[j]) for v in x_k),
                              (float(good[0][j]), float(good[1][j])), tuple(float(v[j]) for v in self.x))
        return bad

    def _compact(self) -> np.ndarray:
        """Drop the runs that have ended from every array (after a score flush); returns the
        kept positions."""
        alive = self.alive
        keep = np.flatnonzero(alive)
        self.fault_count[self.ids] = self.faults
        width = len(alive)
        new_pos = np.cumsum(alive) - 1
        for ch in CHANNELS:
            groups = []
            for g in self.laws[ch]:
                pos = np.arange(width)[g.sel] if g.sel is not None else np.arange(width)
                kept = alive[pos]
                if not kept.any():
                    continue
                if not kept.all():
                    g.law = _take_law(g, kept, self.dt, self.limits)
                g.sel = _selection(new_pos[pos[kept]], len(keep))
                groups.append(g)
            self.laws[ch] = groups
        self.x = tuple(v[keep] for v in self.x)
        self.alpha = self.alpha[keep]
        self.Pa, self.da = self.Pa[keep], self.da[keep]
        self.good = tuple(u[keep] for u in self.good)
        self.faults = self.faults[keep]
        self.coeffs.take(keep)
        self.sensor_errors.take(keep)
        self.which = self.which[keep]
        self.ids = self.ids[keep]
        self.alive = alive[keep]
        self.score.compact(self.ids)
        return keep

    def fly(self):
        n, dt, p, limits, substeps = self.n, self.dt, self.p, self.limits, self.substeps
        score = self.score
        with np.errstate(all="ignore"):      # frozen runs may overflow; they are masked out
            self.alpha = self.x[3] - self.x[2]
            leaving = self._ends_outside(0)
            for k in range(n + 1):
                t = k * dt
                x = self.x
                R = self.shared[k] if self.shared is not None else self.tables[self.which, k].T
                score.state(k, x, self.alpha, R[0], R[3], self.alive)
                self.alive &= ~leaving           # the last state gets no command
                if k == n or not self.alive.any():
                    break
                s = self.plant_state(k, t)
                r = ReferenceSample(k, t, *R)
                gathered: dict = {}
                width = len(self.alive)
                cmds = {ch: _commands(self.laws[ch], s, r, width, gathered) for ch in CHANNELS}
                score.command(k, cmds, self.alive)
                held = [hold(cmds[ch][0], g) for ch, g in zip(CHANNELS, self.good)]
                self.good = tuple(u for u, _ in held)
                self.faults += sum(refused & self.alive for _, refused in held)
                self.Pa, self.da, _, _ = limits.limit(*self.good)
                x_k, self.x = x, ARRAY.rk4_period(x, (self.Pa, self.da), self.coeffs.at, t, dt, substeps, p)
                self.alive &= ~self._diverged(k, x_k)
                self.alpha = self.x[3] - self.x[2]
                leaving = self._ends_outside(k + 1)
                if score.rows == BLOCK:
                    score.flush()
                    if not self.alive.all():
                        leaving = leaving[self._compact()]   # a run leaving at k + 1 still records x_(k+1)
            score.flush()
        self.last_x[:, self.ids[self.alive]] = np.array(self.x)[:, self.alive]
        self.fault_count[self.ids] = self.faults

    def fly_compiled(self, block, layout) -> None:
        """The whole flight on the compiled kernel (hfv_sim.kernel), BLOCK steps per call:
        the kernel steps every run and writes its states, commands and ends; the score, the
        sensor errors and the verdicts are this class's, as in ``fly``."""
        B, n, dt = self.B, self.n, self.dt
        X = np.array(self.x, dtype=float)
        U = np.array([self.Pa, self.da])
        G = U.copy()
        arrays = {}
        for ch, prefix in (("velocity", "SV"), ("altitude", "SA")):
            S = np.zeros((max(layout.slots[ch], 1), B))
            which = np.zeros(B, dtype=np.int64)
            for q, g in enumerate(layout.groups[ch]):
                pos = np.arange(B)[g.group.sel] if g.group.sel is not None else np.arange(B)
                which[pos] = q
                for slot, v in enumerate(g.initial):
                    S[g.slot + slot, pos] = v
            arrays[prefix], arrays[prefix[1]] = S, which
        P = np.zeros((max(len(layout.params), 1), B))
        for ch in CHANNELS:
            for g in layout.groups[ch]:
                pos = np.arange(B)[g.group.sel] if g.group.sel is not None else np.arange(B)
                for q, v in enumerate(g.params):
                    P[g.param_first + q, pos] = v
        from .kernel import uncertainty_table
        UNC = uncertainty_table(self.runs, layout.rows, dt, self.substeps)
        SC = np.zeros((B, 2 * layout.rows.m + 1))
        SC[:, -1] = -2.0                               # no step's sines yet (kernel._factors_function)
        REF, WHICH = np.ascontiguousarray(self.tables), self.which.astype(np.int64)
        errors = self.sensor_errors
        BIAS, NOISE = np.zeros((len(SENSORS), B)), np.zeros((len(SENSORS), BLOCK, B))
        OX, OA, OC = np.empty((BLOCK, 9, B)), np.empty((BLOCK, B)), np.empty((BLOCK, 6, B))
        SMASK, CMASK = np.zeros((BLOCK, B), dtype=bool), np.zeros((BLOCK, B), dtype=bool)
        FAULTS, END, DIVX = np.zeros(B, dtype=np.int64), np.full((2, B), -1, dtype=np.int64), np.empty((9, B))
        alive = np.ones(B, dtype=bool)
        score = self.score
        with np.errstate(all="ignore"):
            for k0 in range(0, n + 1, BLOCK):
                m = min(BLOCK, n + 1 - k0)
                if layout.noisy:
                    errors._draw(k0)
                    for q, name in enumerate(SENSORS):
                        BIAS[q] = errors.bias.get(name, 0.0)
                        NOISE[q] = errors.noise[name] if name in errors.noise else 0.0
                SMASK[:], CMASK[:] = False, False
                block(k0, m, n, dt, alive, X, U, G, arrays["SV"], arrays["SA"], arrays["V"], arrays["A"], P, UNC, SC,
                      REF, WHICH, BIAS, NOISE, OX, OA, OC, SMASK, CMASK, FAULTS, END, DIVX)
                score.block(k0, m, OX, OA, OC, REF[WHICH, k0:k0 + m].transpose(1, 2, 0), SMASK, CMASK)
                if not alive.any():
                    break
        for j in np.flatnonzero(END[1] >= 0):
            xj = tuple(float(v) for v in X[:, j])
            if END[1, j] == 1:
                self._left_envelope(j, int(END[0, j]), xj, xj[3] - xj[2])
            else:
                self._left_domain(j, int(END[0, j]), xj, (float(G[0, j]), float(G[1, j])),
                                  tuple(float(v) for v in DIVX[:, j]))
        self.last_x[:] = X
        self.fault_count[:] = FAULTS

    def results(self, wall: float) -> list:
        out = []
        score = self.score
        for j, run in enumerate(self.runs):
            laws_j = dict(run.names)
            events = {"switch": 0, "fault": int(self.fault_count[j]), "departure": int(self.departure[j] is not None)}
            events = {kind: count for kind, count in events.items() if count or kind == "switch"}  # as score_bag counts
            row = summarize(float(score.states.t_u[j]), score.states, score.errors, score.commands, laws_j, events, j=j)
            row.update(label=run_label({"laws": laws_j}), laws=laws_j, departure=self.departure[j],
                       final_state=tuple(float(v) for v in self.last_x[:, j]), wall_time=wall)
            out.append(row)
        return out


#: the engines of run_batch: the compiled kernel (hfv_sim.kernel), and the numpy one, on which
#: a batch the kernel cannot fly (a law the trace cannot hold) flies instead, saying so on stderr
ENGINES = ("compiled", "numpy")


def _run_group(runs: list, engine: str = ENGINES[0]) -> list:
    """The results of one batch, in order. On the compiled engine, the runs of a law group the
    kernel cannot record fly on the numpy engine (one line on stderr says which and why), the
    others compiled."""
    wall0 = time.perf_counter()
    flight = _Flight(runs)
    if engine == "compiled":
        from .kernel import NotCompiled, compile_flight
        try:
            block, layout = compile_flight(flight)
        except NotCompiled as exc:
            apart = exc.positions if exc.positions is not None else np.arange(len(runs))
            print(f"batch: {len(apart)} of {len(runs)} runs fly on the numpy engine: {exc}", file=sys.stderr,
                  flush=True)
            if len(apart) == len(runs):
                return _run_group(runs, "numpy")
            rest = np.setdiff1d(np.arange(len(runs)), apart)
            out = [None] * len(runs)
            for idx, eng in ((apart, "numpy"), (rest, "compiled")):
                for i, res in zip(idx, _run_group([runs[i] for i in idx], eng)):
                    out[i] = res
            return out
        flight.fly_compiled(block, layout)
    else:
        flight.fly()
    return flight.results((time.perf_counter() - wall0) / len(runs))


def run_batch(rows: list, max_batch: int = 4096, engine: str = ENGINES[0]) -> list:
    """Fly every RunSpec of ``rows`` (grouped and batched, see the module docstring); one
    result dict per row, in order. Bad rows raise ValueError naming the row, before any run.
    ``engine``: one of ENGINES."""
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
    runs = [_resolve(i, spec) for i, spec in enumerate(rows)]
    groups: dict = {}
    for run in runs:
        groups.setdefault(run.key, []).append(run)
    results = [None] * len(runs)
    for group in groups.values():
        first_seen: dict = {}
        group = sorted(group, key=lambda run: _law_order(run, first_seen))
        for lo in range(0, len(group), max_batch):
            chunk = group[lo:lo + max_batch]
            for run, res in zip(chunk, _run_group(chunk, engine)):
                results[run.index] = res
    return results
