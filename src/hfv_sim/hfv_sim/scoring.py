"""Scores of closed-loop runs, pure (no ROS, no bag library): tracking errors, control
effort, chattering, boundedness, folded into running sums by phase.

Phases: `nominal` is t <= t_u (the uncertainty onset, from the run's metadata, else 50 s),
`uncertain` is t > t_u, `whole` is the run. Tracking errors are state minus reference at
the same plant step (the ground truth; the commands' own tracking_error is used only if a
bag has no references). Total variation sums |u_(k+1) - u_k| over consecutive commands; an
increment counts in the phase of its later sample, so nominal + uncertain = whole.

``score_result`` scores an in-memory run (SimResult), the batched engine feeds ``Signals``
itself; the bag scorer (hfv_tools.score.score_bag) reads a bag's fields into the same sums.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

PHASES = ("nominal", "uncertain", "whole")
DEFAULT_UNCERTAINTY_START = 50.0
DEG = math.pi / 180.0
# The "bounded" verdict: every state finite and inside this envelope (a generous box
# around the paper's flight condition and FWNN input ranges, V 7700-8700 ft/s, |gamma| <=
# 5 deg, |theta| <= 10 deg, |Q| <= 10 deg/s), and every command finite.
ENVELOPE = {
    "velocity": (7000.0, 9500.0),           # ft/s
    "altitude": (75000.0, 95000.0),         # ft
    "flight_path_angle": (-10 * DEG, 10 * DEG),  # rad
    "pitch": (-20 * DEG, 20 * DEG),         # rad
    "pitch_rate": (-30 * DEG, 30 * DEG),    # rad/s
    "angle_of_attack": (-15 * DEG, 15 * DEG),  # rad
}
STATE_FIELDS = ("header.stamp.sec", "header.stamp.nanosec", "step", "velocity", "altitude", "eta1", "eta2",
                *[k for k in ENVELOPE if k not in ("velocity", "altitude")])
REF_FIELDS = ("step", "velocity", "altitude")
STAMP = ("header.stamp.sec", "header.stamp.nanosec")
CHANNELS = {"velocity": ("ft/s", "throttle", "/hfv/velocity/command", "-"),
            "altitude": ("ft", "elevator", "/hfv/altitude/command", "rad")}
BLOCK = 8192          # rows buffered per signal before a numpy reduction
MAX_PENDING = 10_000  # unmatched states/references kept while waiting for their partner


def _max_abs(old: np.ndarray, m: np.ndarray) -> np.ndarray:
    """Running max |x| per run that keeps a NaN once it has seen one (a diverged run);
    ``m`` is the block's max |x| (-inf for a run with no sample in the block)."""
    return np.where(old != old, old, np.where((m > old) | (m != m), m, old))


def stamp_time(step, dt: float):
    """Time of plant step ``step`` as a bag stamp gives it: ns = round(k 1e9 dt), then
    sec + nanosec 1e-9 (the scorer's reading of a header), so in-memory scores phase
    their samples exactly as the bag's do."""
    ns = np.rint(np.asarray(step, dtype=float) * 1e9 * dt).astype(np.int64)
    return (ns // 1_000_000_000).astype(float) + (ns % 1_000_000_000).astype(float) * 1e-9


def _columns(value, cols):
    """The entries ``cols`` (last axis) of a Signals state value (see Signals.STATE)."""
    if isinstance(value, dict):
        return {k: _columns(v, cols) for k, v in value.items()}
    if isinstance(value, list) and value and isinstance(value[0], np.ndarray):
        return [v[..., cols] for v in value]
    if isinstance(value, list):
        return [value[j] for j in cols]
    return value[..., cols]


def _put(value, cols, part) -> None:
    """Write ``part`` (``_columns`` of ``value``) back into ``value`` at ``cols``, in place."""
    if isinstance(value, dict):
        for k, v in value.items():
            _put(v, cols, part[k])
    elif isinstance(value, list) and value and isinstance(value[0], np.ndarray):
        for v, p in zip(value, part):
            v[..., cols] = p
    elif isinstance(value, list):
        for j, p in zip(cols, part):
            value[j] = p
    else:
        value[..., cols] = part


class Signals:
    """Running sums of some signals, by phase, for ``width`` independent runs at once.

    Keeps per signal, phase and run n, sum, sum of squares and max |x|, the total
    variation of the signals listed in ``tv``, and the first sample outside ``limits``
    (earliest in time; ties go to the signal listed first). Two ways in, one reduction:
    ``add(t, columns, mask)`` takes a block of rows for all runs (the batched engine,
    ``score_result``); ``append(row)``/``flush()`` buffer rows (sec, nanosec, x1, x2, ...)
    of one run and reduce them every BLOCK rows (the bag scorer).
    """

    def __init__(self, t_u: float, names: tuple, tv: tuple = (), limits: dict | None = None, width: int = 1):
        self.t_u, self.names, self.tv, self.limits = t_u, names, tv, limits or {}
        self.width = width
        self.rows = []
        self.append = self.rows.append
        zeros = lambda: np.zeros(width)  # noqa: E731
        self.acc = {(name, p): [zeros(), zeros(), zeros(), zeros()] for name in names for p in PHASES[:2]}
        self.tv_sum = {(name, p): zeros() for name in tv for p in PHASES[:2]}
        self.last = {name: np.full(width, np.nan) for name in tv}   # each run's last sample of a tv signal
        self.started = np.zeros(width, dtype=bool)                     # ... once it has had a block
        self.t_first = np.full(width, np.nan)
        self.t_last = np.full(width, np.nan)
        self.v_t = np.full(width, np.inf)      # time of the first sample outside the limits
        self.v_what = [None] * width           # (name, value) of that sample

    def flush(self) -> None:
        if not self.rows:
            return
        a = np.array(self.rows, dtype=float)
        self.rows.clear()
        self.add(a[:, 0] + a[:, 1] * 1e-9, {name: a[:, j, None] for j, name in enumerate(self.names, 2)})

    def add(self, t: np.ndarray, columns: dict, mask: np.ndarray | None = None, cols=None) -> None:
        """Fold a block in: ``t`` (n,) times, ``columns`` name -> (n, k) values, ``mask``
        (n, k) True where a run has a sample (None: every run at every row); ``cols`` the
        positions among ``width`` of the k runs (None: all of them, k = width): the batched
        engine's active runs, so that runs that have ended cost nothing."""
        if cols is None:
            self._add(t, columns, mask)
            return
        sub = Signals(self.t_u[cols] if np.ndim(self.t_u) else self.t_u, self.names, self.tv, self.limits, width=len(cols))
        for name in self.STATE:
            setattr(sub, name, _columns(getattr(self, name), cols))
        sub._add(t, columns, mask)
        for name in self.STATE:
            _put(getattr(self, name), cols, getattr(sub, name))

    #: the per-run state (arrays, lists of arrays, dicts of them, a list), in ``add(cols=...)``
    STATE = ("acc", "tv_sum", "last", "started", "t_first", "t_last", "v_t", "v_what")

    def _fold(self, name: str, x: np.ndarray, phase: str, sel) -> None:
        """n, sum, sum of squares and max |x| of one signal's rows ``sel`` (None: every row,
        the common block of active runs, without the masking)."""
        acc = self.acc[name, phase]
        if sel is None:
            xs, peak = x, np.abs(x).max(axis=0)
            acc[0] += x.shape[0]
        else:
            xs, peak = np.where(sel, x, 0.0), np.where(sel, np.abs(x), -np.inf).max(axis=0)
            acc[0] += sel.sum(axis=0)
        acc[1] += xs.sum(axis=0)
        with np.errstate(over="ignore"):   # a run that diverged within the block: inf, as it is
            acc[2] += (xs * xs).sum(axis=0)
        acc[3] = _max_abs(acc[3], peak)

    def _add(self, t: np.ndarray, columns: dict, mask: np.ndarray | None) -> None:
        n = t.shape[0]
        if n == 0:
            return
        every = mask is None or bool(mask.all())
        valid = None if every else mask
        if every:
            self.t_first = np.where(np.isnan(self.t_first), t[0], self.t_first)
            self.t_last = np.full(self.width, t[-1])
        else:
            seen = mask.any(axis=0)
            first, lastrow = np.argmax(valid, axis=0), n - 1 - np.argmax(valid[::-1], axis=0)
            self.t_first = np.where(np.isnan(self.t_first) & seen, t[first], self.t_first)
            self.t_last = np.where(seen, t[lastrow], self.t_last)
        per_run = np.ndim(self.t_u) > 0
        nominal = t[:, None] <= self.t_u if per_run else t <= self.t_u
        if every and (nominal.all() or not nominal.any()):   # one phase, every sample: no masking
            masks = [("nominal" if nominal.all() else "uncertain", None)]
        else:
            nominal = nominal if per_run else nominal[:, None]
            valid = np.ones((n, self.width), dtype=bool) if every else mask
            masks = [(phase, rows & valid) for phase, rows in (("nominal", nominal), ("uncertain", ~nominal))
                     if rows.any()]   # a block within one phase reduces once
        v_idx, v_name = np.full(self.width, n), [None] * self.width
        for name in self.names:
            x = columns[name]
            if x.dtype != np.float64:
                x = x.astype(float)
            for phase, sel in masks:
                self._fold(name, x, phase, sel)
            if name in self.tv:
                prev = np.where(self.started, self.last[name], x[0])
                d = np.abs(np.diff(x, axis=0, prepend=prev[None, :]))
                self.last[name] = np.array(x[-1])   # a copy: x may be a view of a reused buffer
                for phase, sel in masks:
                    self.tv_sum[name, phase] += d.sum(axis=0) if sel is None else np.where(sel, d, 0.0).sum(axis=0)
            if name in self.limits:
                lo, hi = self.limits[name]
                bad = ~((x >= lo) & (x <= hi))   # NaN is outside too
                if not every:
                    bad &= valid
                idx = np.where(bad.any(axis=0), np.argmax(bad, axis=0), n)
                for j in np.flatnonzero(idx < v_idx):
                    v_idx[j], v_name[j] = idx[j], name
        self.started[:] = True
        for j in np.flatnonzero(v_idx < n):
            tj = float(t[v_idx[j]])
            if tj < self.v_t[j]:
                self.v_t[j] = tj
                self.v_what[j] = (v_name[j], float(columns[v_name[j]][v_idx[j], j]))

    def violation(self, j: int = 0) -> str:
        """The first sample of run ``j`` outside the limits, as one line ('' if none)."""
        if self.v_what[j] is None:
            return ""
        name, value = self.v_what[j]
        lo, hi = self.limits[name]
        return f"{name} = {value:.6g} outside [{lo:.6g}, {hi:.6g}] at t = {self.v_t[j]:.3f} s"

    def count(self, phase: str = "whole", j: int = 0) -> int:
        return int(sum(self.acc[self.names[0], p][0][j] for p in PHASES[:2] if phase in (p, "whole")))

    def period(self, j: int = 0) -> float:
        """Mean sample spacing of run ``j`` (0 with fewer than two samples)."""
        n = self.count(j=j)
        return float(self.t_last[j] - self.t_first[j]) / (n - 1) if n > 1 else 0.0

    def stat(self, name: str, what: str, j: int = 0) -> dict:
        """{phase: rms | mean | peak | sum | tv} of one signal of run ``j`` (None for an empty phase)."""
        out = {}
        for phase in PHASES:
            parts = [[float(v[j]) for v in self.acc[name, p]] for p in PHASES[:2] if phase in (p, "whole")]
            n = sum(x[0] for x in parts)
            if not n:
                out[phase] = None
            elif what == "rms":
                out[phase] = math.sqrt(sum(x[2] for x in parts) / n)
            elif what == "mean":
                out[phase] = sum(x[1] for x in parts) / n
            elif what == "sum":
                out[phase] = sum(x[1] for x in parts)
            elif what == "tv":
                out[phase] = sum(float(self.tv_sum[name, p][j]) for p in PHASES[:2] if phase in (p, "whole"))
            else:
                peaks = [x[3] for x in parts if x[0]]
                out[phase] = math.nan if any(v != v for v in peaks) else max(peaks)
        return out


#: chattering (``chattering``): the part of a command above this frequency, Hz. Above both
#: bending modes of the shipped data (3.4 and 8.6 Hz) and far above the rigid-body and
#: reference bandwidths (< 1 Hz), below the slowest Nyquist flown (50 Hz at 100 Hz)
CHATTER_CUTOFF_HZ = 10.0


def chattering(u, dt: float, t_start: float = -math.inf, t_end: float = math.inf,
               cutoff_hz: float = CHATTER_CUTOFF_HZ) -> dict:
    """Chattering of a command u_k sampled at t_k = k dt (stamped as a bag stamps them), over
    the samples with t_start < t_k <= t_end: ``tv_per_s``, its total variation per second
    (sum |u_k - u_(k-1)| over the window's samples with k >= 1, as the score counts a phase's
    increments, divided by their number times dt: rate-independent for a smooth command, 2A/dt
    for one that alternates +-A every step), and ``hf_rms``, the RMS of its part above
    ``cutoff_hz`` (Parseval on the FFT of the window, after removing the line through its end
    points so that the window's wrap-around adds no step). NaN where the window is too short."""
    u = np.asarray(u, dtype=float)
    t = stamp_time(np.arange(u.size), dt)
    sel = np.flatnonzero((t > t_start) & (t <= t_end))
    inc = sel[sel >= 1]
    tv = float(np.sum(np.abs(u[inc] - u[inc - 1])) / (inc.size * dt)) if inc.size else math.nan
    if sel.size < 3 or not np.all(np.isfinite(u[sel])):
        return {"tv_per_s": tv, "hf_rms": math.nan}
    x = u[sel]
    x = x - (x[0] + (x[-1] - x[0]) * np.arange(x.size) / (x.size - 1))
    with np.errstate(over="ignore"):       # a diverged command: inf, as it is
        power = np.abs(np.fft.rfft(x)) ** 2
    weight = np.full(power.size, 2.0)
    weight[0] = 1.0
    if x.size % 2 == 0:
        weight[-1] = 1.0           # the Nyquist bin is its own mirror
    above = np.fft.rfftfreq(x.size, dt) >= cutoff_hz
    return {"tv_per_s": tv, "hf_rms": float(math.sqrt(np.sum(weight[above] * power[above]) / x.size ** 2))}


def uncertainty_start(metadata: dict) -> float:
    """t_u from the bag's metadata (top level or inside a scenario dict), else 50 s."""
    for source in (metadata, metadata.get("scenario") if isinstance(metadata.get("scenario"), dict) else {}):
        for key in ("uncertainty_start", "uncertainty_onset"):
            value = source.get(key)
            if isinstance(value, (int, float)) and math.isfinite(value):
                return float(value)
        unc = source.get("uncertainty")
        if isinstance(unc, dict) and isinstance(unc.get("start"), (int, float)):
            return float(unc["start"])
    return DEFAULT_UNCERTAINTY_START


def new_signals(t_u: float, width: int = 1) -> tuple:
    """(states, errors, commands) accumulators of one score, for ``width`` runs: the signals
    and column names that ``summarize`` reads (errors: channel -> 'error'; commands:
    channel -> (command field, 'saturated', 'tracking_error'))."""
    states = Signals(t_u, STATE_FIELDS[2:], limits=ENVELOPE, width=width)
    errors = {channel: Signals(t_u, ("error",), width=width) for channel in CHANNELS}
    commands = {channel: Signals(t_u, (command, "saturated", "tracking_error"), tv=(command,), width=width)
                for channel, (_, command, _, _) in CHANNELS.items()}
    return states, errors, commands


def summarize(t_u: float, states: Signals, errors: dict, commands: dict, laws: dict, events: dict,
              use_refs: bool = True, j: int = 0) -> dict:
    """The score of run ``j`` from its accumulators (``new_signals``): every key of
    score_bag's result but bag, metadata and label."""
    n_states = states.count(j=j)
    result = {"uncertainty_start": t_u, "states": n_states, "events": dict(events)}
    violation = states.violation(j)
    for channel, (unit, command, _, _) in CHANNELS.items():
        result[channel] = {"unit": unit, "rms_error": errors[channel].stat("error", "rms", j),
                           "max_abs_error": errors[channel].stat("error", "peak", j),
                           "error_source": "state - reference" if use_refs else "command tracking_error"}
        c = commands[channel]
        period = c.period(j)
        tv = c.stat(command, "tv", j)
        result[command] = {
            "law": laws.get(channel, ""), "count": c.count(j=j), "rms": c.stat(command, "rms", j),
            "mean": c.stat(command, "mean", j), "total_variation": tv["whole"], "total_variation_by_phase": tv,
            "time_saturated": {p: (v * period if v is not None else None)
                               for p, v in c.stat("saturated", "sum", j).items()},
        }
        peak = c.stat(command, "peak", j)["whole"]
        if not violation and peak is not None and not math.isfinite(peak):
            violation = f"{command} command not finite"
    result["flexible"] = {name: states.stat(name, "peak", j) for name in ("eta1", "eta2")}
    result["flexible_rms"] = {name: states.stat(name, "rms", j) for name in ("eta1", "eta2")}
    result["flexible_mean"] = {name: states.stat(name, "mean", j) for name in ("eta1", "eta2")}
    if not violation and any(v is not None and not math.isfinite(v)
                             for f in result["flexible"].values() for v in f.values()):
        violation = "flexible state not finite"
    result["bounded"] = {"ok": n_states > 0 and not violation,
                         "reason": violation or ("" if n_states else "no states in the bag"),
                         "envelope": {k: list(v) for k, v in ENVELOPE.items()}}
    return result


def score_result(res, metadata: dict | None = None) -> dict:
    """The score of an in-memory run (hfv_sim.simulator.SimResult): the dict score_bag
    gives for that run's bag, with ``bag`` None and ``metadata`` the given one (default:
    the run's laws, swaps and uncertainty onset, which is what the label is made from)."""
    t_u = float(res.scenario.uncertainty.start)
    meta = metadata if metadata is not None else {
        "laws": dict(res.laws), "uncertainty_start": t_u, "diverged": res.diverged,
        "swaps": [f"{e['t']:g}:{e['channel']}={e['to_law']}" for e in res.events]}
    states, errors, commands = new_signals(t_u)
    ns = len(res.t)
    t = stamp_time(np.arange(ns), res.dt)
    col = lambda v: np.asarray(v, dtype=float).reshape(-1, 1)  # noqa: E731
    x = res.x
    states.add(t, {"step": col(np.arange(ns)), "velocity": col(x[:, 0]), "altitude": col(x[:, 1]),
                   "eta1": col(x[:, 5]), "eta2": col(x[:, 7]), "flight_path_angle": col(x[:, 2]),
                   "pitch": col(x[:, 3]), "pitch_rate": col(x[:, 4]), "angle_of_attack": col(res.alpha)})
    errors["velocity"].add(t, {"error": col(res.V_error)})
    errors["altitude"].add(t, {"error": col(res.h_error)})
    laws = {}
    for channel, (_, command, _, _) in CHANNELS.items():
        nc = len(res.command[channel])
        commands[channel].add(t[:nc], {command: col(res.command[channel]), "saturated": col(res.saturated[channel]),
                                       "tracking_error": col(res.diagnostics[channel]["tracking_error"])})
        laws[channel] = res.law_name[channel][0] if nc else ""
    events = {"switch": len(res.events)}
    for e in res.plant_events:      # the loop's 'fault' and 'departure' Events, as a bag holds them
        events[e.kind] = events.get(e.kind, 0) + 1
    result = {"bag": None, "metadata": meta}
    result.update(summarize(t_u, states, errors, commands, laws, events))
    result["label"] = run_label(meta, fallback=laws)
    return result

def run_label(metadata: dict, fallback: dict | None = None, path=None) -> str:
    """Short name of a run for legends and tables, from its `laws` metadata.

    `laws` may be a {channel: law} dict or a string; without it, the laws named in the
    commands (fallback), else the bag's directory name. A run with swaps gets "+swap".
    """
    laws = metadata.get("laws") or {k: v for k, v in (fallback or {}).items() if v}
    if isinstance(laws, dict) and laws:
        names = {str(v) for v in laws.values()}
        label = names.pop() if len(names) == 1 else " ".join(
            f"{'V' if k == 'velocity' else 'h' if k == 'altitude' else k}:{v}" for k, v in sorted(laws.items(),
                                                                                                  reverse=True))
    elif isinstance(laws, (list, tuple)) and laws:
        label = "/".join(map(str, laws))
    elif laws:
        label = str(laws)
    else:
        label = Path(str(path)).name if path else "run"
    return label + (" +swap" if metadata.get("swaps") else "")
