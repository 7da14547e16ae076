"""The compiled engine: one batch's closed loop as one numba function, from the same equations.

``compile_flight(flight)`` records one run's step (hfv_plant.trace): the plant's state
readings and envelope test, the sensors with each run's errors, both channels' laws (every
law group of the batch, chosen per run), ``hold`` and the actuator limits, the RK4 period
with the coefficients c_i(t) = fixed_i + f_i(t) scaled_i of each run's own uncertainty, and
the divergence test; the model, laws and rules run on ``Sym`` values with the recording
namespace, so the kernel is their code, not a copy. The lines go into a loop over runs and
steps (``_TEMPLATE``), written to a file named by its hash under ``CACHE`` and compiled
by numba with ``cache=True``: a batch of the same structure (laws, plant data, rate, limits)
in a later process loads the machine code instead of compiling it again.

numba's arithmetic and libm calls are the scalar path's, operation for operation, so with the
nominal coefficients a compiled run equals its ``simulate()`` run bit for bit
(tests/test_kernel.py). The uncertainty's sines f_i = 1 + a_i sin(w_i t + p_i) s(t) are the
one exception: they were about 60 % of the kernel's time in a per-coefficient run-step as 27 libm sines
at each of 7 stage times (docs/batch.md, the profile), so the kernel evaluates them as the numpy
engine does (uncertainty.GridFactors' formulas: ``grid_wave``, ``rotated``, ``anchored``), by
angle addition on the grid of stage times, each run's (sin, cos) moved on by the step's angle
and evaluated afresh every SPAN steps; with them the equality rule (hfv_sim.equality) is what
is promised, as for the numpy engine.

A law the trace cannot hold (hfv_plant.trace.Untraceable, or any error while recording) makes
``compile_flight`` raise ``NotCompiled`` with the reason: the batch then flies on the numpy
engine and says so on stderr (hfv_sim.batch).
"""
from __future__ import annotations

import hashlib
import importlib.util
import math
import os
import sys
import types
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from hfv_plant import model
from hfv_plant.backend import NUMPY
from hfv_plant.params import UNCERTAIN_COEFFICIENTS
from hfv_plant.rules import diverged, hold, outside_envelope
from hfv_plant.sensors import SENSORS, Measurement, measurement, true_readings
from hfv_plant.trace import PRELUDE, TRACE, Tape, Untraceable
from hfv_plant.uncertainty import SPAN, anchored, grid_tables, grid_wave, onset_ramp, rotated

from hfv_control.laws import CHANNELS, PlantState, ReferenceSample

#: where the generated kernels and numba's cache of them live: beside this module (in ros2_ws
#: once installed); HFV_KERNEL_CACHE overrides
CACHE = Path(os.environ.get("HFV_KERNEL_CACHE", Path(__file__).resolve().parent / "__pycache__" / "kernels"))
TRACED_EQUATIONS = model._equations(TRACE)


class NotCompiled(Exception):
    """The batch cannot fly on the compiled engine (the reason is the message); ``positions``:
    the runs of the law group the trace could not hold (None: the whole batch)."""

    def __init__(self, reason: str, positions=None):
        super().__init__(reason)
        self.positions = positions


class _Unavailable:
    """A PlantState field the compiled step does not compute (the reported factor): any use
    stops the trace."""

    def __getattr__(self, name):
        raise Untraceable("the law reads PlantState.factor, which the compiled engine does not compute")


def _clone(obj, tape: Tape, width: int, params: list, memo: dict):
    """``obj`` with the numpy namespace replaced by the recording one and every per-run array
    (shape (width,)) by an input ``p<slot>`` (its values appended to ``params``), copying the
    objects on the way (the law's own is never changed); objects that hold neither are
    returned as they are."""
    key = id(obj)
    if key in memo:
        return memo[key]
    if obj is NUMPY:
        return TRACE
    if isinstance(obj, np.ndarray):
        if obj.shape == (width,) and obj.dtype.kind == "f":
            params.append(obj)
            out = tape.value(f"p{len(params) - 1}")
        else:   # a constant of the law (a per-run array of another shape stops the trace where it is used)
            out = obj
    elif isinstance(obj, dict):
        items = {k: _clone(v, tape, width, params, memo) for k, v in obj.items()}
        out = obj if all(items[k] is obj[k] for k in obj) else items
    elif isinstance(obj, (list, tuple)):
        items = [_clone(v, tape, width, params, memo) for v in obj]
        if all(a is b for a, b in zip(items, obj)):
            out = obj
        else:
            out = list(items) if isinstance(obj, list) else (
                type(obj)(*items) if hasattr(obj, "_fields") else tuple(items))
    elif isinstance(obj, types.MethodType):
        raise Untraceable("a bound method held as an attribute (it would run on the original object)")
    elif hasattr(obj, "__dict__") and not isinstance(obj, (type, types.ModuleType, types.FunctionType)):
        memo[key] = obj   # a cycle back to it keeps the original until the copy is made
        attrs = {k: _clone(v, tape, width, params, memo) for k, v in vars(obj).items()}
        if all(attrs[k] is v for k, v in vars(obj).items()):
            out = obj
        else:
            out = object.__new__(type(obj))
            out.__dict__.update(attrs)
    else:
        out = obj
    memo[key] = out
    return out


_JIT = '@numba.njit(cache=True, error_model="numpy", nogil=True)'
#: the State message's fields a law function takes (hfv_control.laws.PlantState, its measurement
#: and the ReferenceSample), in this order
_SENSED = [f"m{i}" for i in range(11)]
_LAW_ARGS = ["k", "t"] + [f"x{i}" for i in range(9)] + ["alpha", "qbar", "Pa", "da"] + _SENSED + \
    [f"r{i}" for i in range(8)]


def _function(name: str, args: list, lines: list, result: str, prologue=(), epilogue=()) -> str:
    body = list(prologue) + list(lines) + list(epilogue) + [f"return {result}"]
    return f"{_JIT}\ndef {name}({', '.join(args)}):\n" + _indent(body, 4) + "\n"


class _TracedTruth:
    """An oracle law's Truth in the trace: the plant's coefficients at the step's t, as the
    kernel computes them for the plant (the law function's arguments ``tc0..tc26``); the rest
    is the law's own TruthTable."""

    def __init__(self, coefficients: tuple, table):
        self._c, self._table = coefficients, table

    def coefficients(self, t) -> tuple:
        return self._c

    def __getattr__(self, name):
        return getattr(self._table, name)


#: an oracle law's extra arguments: the plant's coefficients at t
_TRUTH_ARGS = [f"tc{i}" for i in range(len(UNCERTAIN_COEFFICIENTS))]


def _law_function(law) -> tuple:
    """The source of one law group's step, a function of the State fields (and, for an oracle
    law, the plant's coefficients at t), the run's column j of the parameter table P (from row
    prow) and of the state table S (from row srow, updated)."""
    tape = Tape("v")
    k, t, *rest = [tape.value(a) for a in _LAW_ARGS]
    x, (alpha, qbar, Pa, da), meas, R = rest[:9], rest[9:13], rest[13:24], rest[24:]
    s = PlantState(k, t, *x, alpha, qbar, _Unavailable(), Pa, da, Measurement(*meas))
    r = ReferenceSample(k, t, *R)
    params: list = []
    clone = _clone(law, tape, law_width(law), params, {})
    oracle = getattr(law, "truth", None) is not None
    if oracle:
        clone.truth = _TracedTruth(tuple(tape.value(a) for a in _TRUTH_ARGS), law.truth)
    names = tuple(law.STATE)
    for name in names:
        setattr(clone, name, tape.value(f"s_{name}"))
    value, diag = clone._step(s, r)
    sat = clone._saturated(value)
    if "tracking_error" not in diag:
        raise Untraceable("the law's diagnostics have no tracking_error")
    new = [tape.ref(getattr(clone, name)) for name in names]
    loads = [f"p{q} = P[prow + {q}, j]" for q in range(len(params))] + \
        [f"s_{name} = S[srow + {q}, j]" for q, name in enumerate(names)]
    stores = [f"S[srow + {q}, j] = {v}" for q, v in enumerate(new)]
    result = f"(float({tape.ref(value)}), bool({tape.ref(sat)}), float({tape.ref(diag['tracking_error'])}))"
    args = _LAW_ARGS + (_TRUTH_ARGS if oracle else []) + ["P", "prow", "S", "srow", "j"]
    return _function("step", args, tape.lines, result, loads, stores), params, oracle


def law_width(law) -> int:
    """The number of runs of a batched law (the length of its per-run gains)."""
    widths = {len(v) for v in law.gains.values() if isinstance(v, np.ndarray)}
    return widths.pop() if len(widths) == 1 else 1


def _derivatives_function(p) -> str:
    """Eqs. 1-7 of the plant data ``p``: f(x0..x8, u0, u1, c0..c26) -> the 9 derivatives."""
    tape = Tape("v")
    args = [f"x{i}" for i in range(9)] + ["u0", "u1"] + [f"c{i}" for i in range(len(UNCERTAIN_COEFFICIENTS))]
    x, u, c = [tape.value(a) for a in args[:9]], [tape.value(a) for a in args[9:11]], [tape.value(a) for a in args[11:]]
    d = TRACED_EQUATIONS.derivatives(x, u, c, p)
    return _function("derivatives", args, tape.lines, "(" + ", ".join(tape.ref(v) for v in d) + ",)")


class _Rows:
    """Where each number of a run's row of the uncertainty table (``uncertainty_table``) is:
    ``m`` sines (27 if any run of the batch draws each coefficient's own, else its one common
    factor), ``G`` points of the grid of RK4 stage times (spacing h/2) per step."""

    def __init__(self, m: int, G: int):
        self.m, self.G = m, G
        nc = len(UNCERTAIN_COEFFICIENTS)
        self.w, self.p, self.cos_step, self.sin_step = (2 + q * m for q in range(4))
        self.grid = 2 + 4 * m                       # then a cos(w g delta) (m), a sin(w g delta) (m) per point g
        self.fixed = self.grid + 2 * m * G
        self.scaled = self.fixed + nc
        self.count = self.scaled + nc


def _stage_grid(dt: float, substeps: int) -> list:
    """The grid point (multiple of h/2 from the step's t) of each stage time rk4_period asks the
    coefficients at, in the order it asks: from the same rk4_period on floats."""
    times = []
    zeros = (0.0,) * 9

    def coeffs(t):
        times.append(t)
        return ()
    model.SCALAR_EQUATIONS.rk4_period(zeros, (0.0, 0.0), coeffs, 0.0, dt, substeps, None, lambda x, u, c, p: zeros)
    delta = 0.5 * dt / substeps
    points = [round(t / delta) for t in times]
    if any(abs(t / delta - g) > 1e-6 or not 0 <= g <= 2 * substeps for t, g in zip(times, points)):
        raise NotCompiled(f"rk4_period asks the coefficients off the grid of h/2: {times}")
    return points


def _coefficients_function(p, rows: _Rows) -> str:
    """c(t) of run j at grid point g of the step (the scalar plant's rule, plant._Coefficients):
    the nominal vector up to the onset, then fixed_i + f_i(t) scaled_i with f_i = 1 + wave_i s(t),
    wave_i = a_i sin(w_i t + p_i) by angle addition from the run's (sin, cos) at the step's t
    (SC, kept by ``factors``) and its tabulated a cos(w g delta), a sin(w g delta)."""
    tape = Tape("v")
    t = tape.value("t")
    m, nc = rows.m, len(UNCERTAIN_COEFFICIENTS)
    u = {name: tape.value(f"u_{name}") for name in ["start", "ramp"] + [f"{n}{i}" for n in ("S", "C", "ac", "as")
                                                                          for i in range(m)] +
         [f"{n}{q}" for n in ("fx", "sc") for q in range(nc)]}
    s = onset_ramp(t, u["start"], u["ramp"], TRACE)
    out, f = [], None
    for q in range(nc):
        if m > 1 or f is None:
            i = q if m > 1 else 0
            f = grid_wave(u[f"S{i}"], u[f"C{i}"], u[f"ac{i}"], u[f"as{i}"]) * s + 1.0
        out.append(u[f"fx{q}"] + f * u[f"sc{q}"])
    nominal = "(" + ", ".join(tape.ref(v) for v in p.coefficient_vector()) + ",)"
    body = ["if t <= UNC[j, 0]:", f"    return {nominal}", "u_start = UNC[j, 0]", "u_ramp = UNC[j, 1]",
            f"o = {rows.grid} + g * {2 * m}"]
    body += [f"u_S{i} = SC[j, {i}]" for i in range(m)] + [f"u_C{i} = SC[j, {m + i}]" for i in range(m)]
    body += [f"u_ac{i} = UNC[j, o + {i}]" for i in range(m)] + [f"u_as{i} = UNC[j, o + {m + i}]" for i in range(m)]
    body += [f"u_fx{q} = UNC[j, {rows.fixed + q}]" for q in range(nc)]
    body += [f"u_sc{q} = UNC[j, {rows.scaled + q}]" for q in range(nc)]
    return _function("coefficients", ["t", "g", "UNC", "j", "SC"], tape.lines,
                     "(" + ", ".join(tape.ref(v) for v in out) + ",)", body)


def _factors_function(rows: _Rows) -> str:
    """At the start of step k (time t): run j's (sin, cos) of each sine at t into SC, rotated
    from the previous step's by the step's angle, or evaluated afresh every SPAN steps, after
    a step that skipped them, and at the first; skipped while the step's stage times cannot
    pass the onset (they return the nominal vector). SC[j, 2m]: the last step they hold."""
    m = rows.m
    rot, fresh = Tape("r"), Tape("a")
    moved = [rotated(rot.value(f"S{i}"), rot.value(f"C{i}"), rot.value(f"cs{i}"), rot.value(f"sn{i}"))
             for i in range(m)]
    t = fresh.value("t")
    anew = [anchored(fresh.value(f"w{i}"), t, fresh.value(f"p{i}"), TRACE) for i in range(m)]
    body = [f"if (k + 2) * dt <= UNC[j, 0]:", "    return 0", f"if SC[j, {2 * m}] == k - 1 and k % {SPAN} != 0:"]
    body += [f"    S{i} = SC[j, {i}]" for i in range(m)] + [f"    C{i} = SC[j, {m + i}]" for i in range(m)]
    body += [f"    cs{i} = UNC[j, {rows.cos_step + i}]" for i in range(m)]
    body += [f"    sn{i} = UNC[j, {rows.sin_step + i}]" for i in range(m)]
    body += ["    " + line for line in rot.lines]
    body += [f"    SC[j, {i}] = {rot.ref(a)}" for i, (a, _) in enumerate(moved)]
    body += [f"    SC[j, {m + i}] = {rot.ref(b)}" for i, (_, b) in enumerate(moved)]
    body += ["else:"] + [f"    w{i} = UNC[j, {rows.w + i}]" for i in range(m)]
    body += [f"    p{i} = UNC[j, {rows.p + i}]" for i in range(m)] + ["    " + line for line in fresh.lines]
    body += [f"    SC[j, {i}] = {fresh.ref(a)}" for i, (a, _) in enumerate(anew)]
    body += [f"    SC[j, {m + i}] = {fresh.ref(b)}" for i, (_, b) in enumerate(anew)]
    body += [f"SC[j, {2 * m}] = k"]
    return _function("factors", ["k", "t", "dt", "UNC", "j", "SC"], [], "0", body)


def uncertainty_table(runs: list, rows: _Rows, dt: float, substeps: int) -> np.ndarray:
    """(B, rows.count), one contiguous row per run: start (inf if inactive), ramp, then per sine
    (``rows.m``: 27 if per coefficient) w, p and the cos, sin of the step's angle w dt, the
    tabulated a cos(w g delta), a sin(w g delta) of each grid point g, then the fixed and
    scaled coefficients (27 each, plant._Coefficients)."""
    B, m, nc = len(runs), rows.m, len(UNCERTAIN_COEFFICIENTS)
    T = np.zeros((B, rows.count))
    a, w, ph = np.zeros((B, m)), np.zeros((B, m)), np.zeros((B, m))
    for j, run in enumerate(runs):
        u, p = run.uncertainty, run.params
        names = u.coefficients if u.active else frozenset()
        T[j, rows.fixed:rows.fixed + nc] = [0.0 if n in names else p.coefficients[n] for n in UNCERTAIN_COEFFICIENTS]
        T[j, rows.scaled:rows.scaled + nc] = [p.coefficients[n] if n in names else 0.0 for n in UNCERTAIN_COEFFICIENTS]
        if m > 1:
            own = {name: (x, y, z) for name, x, y, z in u.sines()}
            a[j], w[j], ph[j] = np.array([own.get(n, (0.0, 0.0, 0.0)) for n in UNCERTAIN_COEFFICIENTS]).T
        else:
            a[j], w[j], ph[j] = u.amplitude, u.frequency, u.phase
        T[j, 0], T[j, 1] = (u.start if u.active else math.inf), u.ramp
    a_cos, a_sin, (cos_step, sin_step) = grid_tables(a, w, 0.5 * dt / substeps, rows.G - 1)
    for q, v in ((rows.w, w), (rows.p, ph), (rows.cos_step, cos_step), (rows.sin_step, sin_step)):
        T[:, q:q + m] = v
    for g in range(rows.G):
        o = rows.grid + 2 * m * g
        T[:, o:o + m], T[:, o + m:o + 2 * m] = a_cos[g], a_sin[g]
    return T


def _indent(lines, n: int) -> str:
    pad = " " * n
    return "\n".join(pad + line for line in lines)


def _record(flight) -> tuple:
    """(main source, {function name: source}, layout) of the batch's kernel."""
    runs, p, dt, limits, substeps = flight.runs, flight.p, flight.dt, flight.limits, flight.substeps
    per_coefficient = any(r.uncertainty.overrides for r in runs)
    functions = {}

    def named(kind: str, source: str) -> str:
        name = f"{kind}_{hashlib.sha256(source.encode()).hexdigest()[:16]}"
        functions[name] = source
        return name

    rows = _Rows(len(UNCERTAIN_COEFFICIENTS) if per_coefficient else 1, 2 * substeps + 1)
    fc, fd = named("coefficients", _coefficients_function(p, rows)), named("derivatives", _derivatives_function(p))
    ff = named("factors", _factors_function(rows))
    layout = SimpleNamespace(groups={}, params=[], rows=rows, per_coefficient=per_coefficient,
                             noisy=flight.sensor_errors.active, slots={})
    calls = {}
    for ch in CHANNELS:
        layout.groups[ch], slot = [], 0
        for i, g in enumerate(flight.laws[ch]):
            try:
                src, params, oracle = _law_function(g.law)
            except Exception as exc:   # this group's runs fly on the numpy engine
                positions = np.arange(flight.B)[g.sel] if g.sel is not None else np.arange(flight.B)
                raise NotCompiled(f"{ch} law '{g.law.name}': {type(exc).__name__}: {exc}", positions) from None
            entry = SimpleNamespace(group=g, fn=named("law", src), params=params, param_first=len(layout.params),
                                    slot=slot, initial=[getattr(g.law, n) for n in g.law.STATE], oracle=oracle)
            layout.params += params
            slot += len(entry.initial)
            layout.groups[ch].append(entry)
        layout.slots[ch] = slot
        calls[ch] = layout.groups[ch]

    tape = Tape("m")
    x = tuple(tape.value(f"x{i}") for i in range(9))
    Pa, da, gP, gd, t, k = (tape.value(n) for n in ("Pa", "da", "gP", "gd", "t", "k"))
    at_point: dict = {}

    def coeffs_at(g: int, tt):   # each grid point's coefficients computed once per step
        if g not in at_point:
            at_point[g] = tape.call(fc, (tt, g, tape.value("UNC"), tape.value("j"), tape.value("SC")),
                                    len(UNCERTAIN_COEFFICIENTS))
        return at_point[g]
    stages = iter(_stage_grid(dt, substeps))
    coeffs = lambda tt: coeffs_at(next(stages), tt)  # noqa: E731
    f = lambda xx, uu, cc, _p: tape.call(fd, (*xx, *uu, *cc), 9)  # noqa: E731
    # the state's segment: its angle of attack and the envelope test
    alpha = x[3] - x[2]
    out = outside_envelope(alpha, x[2], x[3])
    seg_state = (list(tape.lines), tape.ref(alpha), tape.ref(out))
    tape.lines.clear()
    # what the laws see: the State message of x_k, the sensors' readings with each run's errors
    c_t = coeffs_at(0, t)
    readings = list(true_readings(x, (Pa, da), c_t, p, TRACED_EQUATIONS))
    if layout.noisy:
        readings = [v + tape.value(f"bz{i}") + tape.value(f"nz{i}") for i, v in enumerate(readings)]
    meas = measurement(readings, p.g)
    qbar = TRACED_EQUATIONS.dynamic_pressure(x[0], x[1], p)
    state_args = [k, t, *x, alpha, qbar, Pa, da, *meas] + [tape.value(f"r{i}") for i in range(8)]
    seg_sense = list(tape.lines)
    tape.lines.clear()
    laws = []
    for ch, arr, sel in (("velocity", "SV", "gv"), ("altitude", "SA", "ga")):
        for i, e in enumerate(calls[ch]):
            args = ", ".join(tape.ref(v) for v in state_args + (list(c_t) if e.oracle else []))
            laws += [f"{'if' if i == 0 else 'elif'} {sel} == {i}:",
                     f"    cmd_{ch[0]}, sat_{ch[0]}, err_{ch[0]} = {e.fn}({args}, P, {e.param_first}, {arr}, {e.slot}, j)"]
    # the loop's rules and the plant's period
    cv, ca = tape.value("cmd_v"), tape.value("cmd_a")
    (nP, rv), (nd, ra) = hold(cv, gP), hold(ca, gd)
    aP, ad, _, _ = limits.limit(nP, nd)
    xn = TRACED_EQUATIONS.rk4_period(x, (aP, ad), coeffs, t, dt, substeps, p, f)
    div = diverged(xn)
    seg_step = (list(tape.lines), [tape.ref(v) for v in (nP, rv, nd, ra, aP, ad, div, *xn)])
    return _source(seg_state, seg_sense, laws, seg_step, ff, layout.noisy), functions, layout


_TEMPLATE = '''import math

import numba
{prelude}

{jit}
def block(k0, m, n, dt, alive, X, U, G, SV, SA, GV, GA, P, UNC, SC, REF, WHICH, BIAS, NOISE,
          OX, OA, OC, SMASK, CMASK, FAULTS, END, DIVX):
    for j in range(X.shape[1]):
        if not alive[j]:
            continue
{load}
        nf = 0
        for i in range(m):
            k = k0 + i
            t = k * dt
{state}
            SMASK[i, j] = True
            if {out}:
                END[0, j] = k
                END[1, j] = 1
                alive[j] = False
                break
            if k == n:
                break
{refs}
{sense}
            cmd_v = math.nan
            sat_v = False
            err_v = math.nan
            cmd_a = math.nan
            sat_a = False
            err_a = math.nan
{laws}
{step}
            OC[i, 0, j] = cmd_v
            OC[i, 1, j] = 1.0 if sat_v else 0.0
            OC[i, 2, j] = err_v
            OC[i, 3, j] = cmd_a
            OC[i, 4, j] = 1.0 if sat_a else 0.0
            OC[i, 5, j] = err_a
            CMASK[i, j] = True
            gP = {nP}
            gd = {nd}
            nf += 1 if {rv} else 0
            nf += 1 if {ra} else 0
            if {div}:
{divx}
                END[0, j] = k
                END[1, j] = 2
                alive[j] = False
                break
{advance}
{store}
        FAULTS[j] += nf
'''


def _source(seg_state, seg_sense, laws, seg_step, factors: str, noisy) -> str:
    load = [f"x{i} = X[{i}, j]" for i in range(9)] + ["Pa = U[0, j]", "da = U[1, j]", "gP = G[0, j]",
                                                       "gd = G[1, j]", "gv = GV[j]", "ga = GA[j]", "w = WHICH[j]"]
    if noisy:
        load += [f"bz{i} = BIAS[{i}, j]" for i in range(len(SENSORS))]
    store = [f"X[{i}, j] = x{i}" for i in range(9)] + ["U[0, j] = Pa", "U[1, j] = da", "G[0, j] = gP",
                                                        "G[1, j] = gd"]
    state_lines, alpha, out = seg_state
    state = state_lines + [f"alpha = {alpha}"] + [f"OX[i, {q}, j] = x{q}" for q in range(9)] + ["OA[i, j] = alpha"]
    refs = [f"r{q} = REF[w, k, {q}]" for q in range(8)]
    sense = [f"{factors}(k, t, dt, UNC, j, SC)"] + \
        ([f"nz{q} = NOISE[{q}, i, j]" for q in range(len(SENSORS))] if noisy else []) + list(seg_sense)
    step_lines, (nP, rv, nd, ra, aP, ad, div, *xn) = seg_step
    advance = [", ".join(f"x{q}" for q in range(9)) + " = " + ", ".join(xn), f"Pa = {aP}", f"da = {ad}"]
    divx = [f"DIVX[{q}, j] = {v}" for q, v in enumerate(xn)]
    return _TEMPLATE.format(prelude=PRELUDE, jit=_JIT, load=_indent(load, 8), state=_indent(state, 12), out=out,
                            refs=_indent(refs, 12), sense=_indent(sense, 12), laws=_indent(laws, 12),
                            step=_indent(step_lines, 12), nP=nP, nd=nd, rv=rv, ra=ra, div=div,
                            divx=_indent(divx, 16), advance=_indent(advance, 12), store=_indent(store, 8))


def _load(name: str, source: str, needs: dict):
    """The module ``name`` of ``source`` from CACHE/<name>.py (numba caches its machine code
    beside it), with the compiled functions ``needs`` (name -> function) in its namespace."""
    if name in sys.modules:
        return sys.modules[name]
    CACHE.mkdir(parents=True, exist_ok=True)
    path = CACHE / f"{name}.py"
    if not path.exists() or path.read_text() != source:
        tmp = path.with_name(f".{name}.{os.getpid()}.tmp")
        tmp.write_text(source)
        os.replace(tmp, path)
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    module.__dict__.update(needs)
    spec.loader.exec_module(module)
    sys.modules[name] = module
    return module


_HEADER = "import math\n\nimport numba\n" + PRELUDE + "\n"


def compile_flight(flight):
    """(kernel function, layout) for the batch ``flight`` (hfv_sim.batch._Flight), or
    NotCompiled with the reason. Each recorded function (the coefficients, eqs. 1-7, each law
    group's step) is a module of its own, named by the hash of its source, so batches that
    share a law or a plant share its compiled code; the loop is one more module."""
    try:
        import numba  # noqa: F401
    except ImportError:
        raise NotCompiled("numba is not installed") from None
    try:
        main, functions, layout = _record(flight)
    except NotCompiled:
        raise
    except Exception as exc:   # a law the trace cannot hold flies on the numpy engine
        raise NotCompiled(f"{type(exc).__name__}: {exc}") from None
    needs = {}
    for name, src in functions.items():
        kind = name.split("_")[0]
        needs[name] = getattr(_load(f"hfv_kernel_{name}", _HEADER + src, {}), kind if kind != "law" else "step")
    digest = hashlib.sha256(main.encode()).hexdigest()[:16]
    return _load(f"hfv_kernel_block_{digest}", main, needs).block, layout
