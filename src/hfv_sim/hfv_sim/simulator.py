"""The offline closed loop: plant + reference + both channels, deterministic, no ROS.

It performs the timing convention of docs/architecture.md literally, in the order the
graph does (the controller nodes call the same functions):

    x_0 = trim;  for k = 0, 1, ...:  r_k = reference(k, t_k);  due swaps of each channel
    (first step with t_k >= T, bumpless: new.initialize(x_k, r_k, u_{k-1}));
    u_k = (velocity.step(x_k, r_k), altitude.step(x_k, r_k));  x_{k+1} = plant.step(u_k)

At k = 0 the inputs "held before" are the trim inputs the vehicle was trimmed with (the
plant reports them as x_0's applied inputs, as the plant node does). A run that diverges
stops at the last finite state and says so.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from hfv_plant.loop import FALLBACK_LAW, PlantLoop
# the plant of a scenario and its trim are the plant part's (hfv_plant.scenario), used here as the plant node uses them
from hfv_plant.scenario import default_params, initial_condition, initial_inputs, initial_state, make_plant  # noqa: F401
from hfv_plant.sensors import SENSORS

from hfv_control.channel import ChannelRunner, ChannelStep, Switch, law_factory
from hfv_control.laws import CHANNELS, DIAGNOSTICS, PlantState
from hfv_control.laws.base import Command, Truth
from hfv_control.reference import ReferenceGenerator
from hfv_control.scenario import Scenario, Swap



@dataclass
class SimResult:
    """Per-step arrays of one run. States and references have N+1 entries (steps 0..N),
    commands N (u_k for k < N). A departed run (``diverged``: its verdict) ends at its last
    state, which gets no command; if the integration itself left the model's domain, the
    last state's command was sent (as in the graph) and is kept."""

    scenario: Scenario
    laws: dict
    uncertainty: bool
    dt: float
    t: np.ndarray
    x: np.ndarray
    alpha: np.ndarray
    qbar: np.ndarray
    factor: np.ndarray
    Phi_applied: np.ndarray
    de_applied: np.ndarray
    Phi_clipped: np.ndarray
    de_clipped: np.ndarray
    ref: np.ndarray               # (N+1, 8): V, V', V'', h, h', h'', h''', h''''
    sensed: np.ndarray            # (N+1, 9): the sensors' readings (hfv_plant.sensors.SENSORS order)
    command: dict                 # channel -> (N,) values before limits
    saturated: dict               # channel -> (N,) bool
    law_name: dict                # channel -> list of N names
    diagnostics: dict             # channel -> key -> (N,)
    compute_time: dict            # channel -> (N,) s (wall time; not deterministic)
    events: list = field(default_factory=list)     # switches (ChannelRunner's Switch as dicts)
    diverged: str = ""                              # the departure verdict ('' if none)
    plant_events: list = field(default_factory=list)  # hfv_plant.loop.LoopEvent: faults, departure
    faults: int = 0
    wall_time: float = 0.0

    @property
    def V(self):
        return self.x[:, 0]

    @property
    def h(self):
        return self.x[:, 1]

    @property
    def V_error(self):
        return self.x[:, 0] - self.ref[:, 0]

    @property
    def h_error(self):
        return self.x[:, 1] - self.ref[:, 3]

    def phase_errors(self, start: float, end: float) -> dict:
        """RMS and max |error| of V (ft/s) and h (ft) over start < t <= end (t = 0 included if start = 0)."""
        sel = (self.t > start) | ((self.t == 0.0) & (start <= 0.0))
        sel &= self.t <= end + 1e-9
        out = {}
        for name, err in (("V", self.V_error), ("h", self.h_error)):
            e = err[sel]
            out[name] = (float(np.sqrt(np.mean(e * e))) if e.size else math.nan,
                         float(np.max(np.abs(e))) if e.size else math.nan)
        return out

    def summary(self) -> dict:
        """Errors in the nominal phase (0..start) and the uncertain phase (start..end)."""
        split = self.scenario.uncertainty.start
        end = float(self.t[-1])
        return {"nominal": self.phase_errors(0.0, min(split, end)),
                "uncertain": self.phase_errors(split, end) if end > split else None}


def _fallen(loop: PlantLoop, channel: str, k: int):
    """The fallback's command of step k as a channel's output, or None (not fallen back)."""
    fb = loop.fallbacks.get(channel)
    if fb is None:
        return None
    return ChannelStep(Command(loop.fallback_command(channel), False, {}), FALLBACK_LAW, None)


def simulate(scenario: Scenario, velocity_law: str | None = None, altitude_law: str | None = None,
             uncertainty: bool | None = None, duration: float | None = None, swaps=None,
             gains: dict | None = None, plant_params=None, fallback: dict | None = None) -> SimResult:
    """Run the scenario offline. ``swaps``: iterable of Swap or (t, channel, law), replacing
    the scenario's; ``gains``: channel -> law -> {gain: value} overrides; ``plant_params``: the plant's model
    data (default: the shipped data; the laws always use the nominal model of the latter);
    ``fallback``: channel -> step at which its controller is lost and the plant's fallback
    rule (hfv_plant.loop.Fallback) gives its commands to the end, as the plant node does.
    Its bag: hfv_tools.sim_bag.write_bag(result, path)."""
    rate = scenario.rate
    dt = 1.0 / rate
    T = scenario.duration if duration is None else float(duration)
    if not (T > 0 and math.isfinite(T)):
        raise ValueError(f"duration must be a positive number of seconds, got {duration!r}")
    n = int(round(T * rate))
    if n < 1:
        raise ValueError(f"duration {T:g} s is shorter than one period (1/rate = {dt:g} s)")
    unc_on = scenario.uncertainty.enabled if uncertainty is None else bool(uncertainty)
    names = {"velocity": velocity_law or scenario.laws["velocity"],
             "altitude": altitude_law or scenario.laws["altitude"]}
    swaps = [s if isinstance(s, Swap) else Swap(float(s[0]), s[1], s[2])
             for s in (scenario.swaps if swaps is None else swaps)]
    for s in swaps:
        if s.channel not in CHANNELS:
            raise ValueError(f"swap {s}: unknown channel '{s.channel}'")

    plant = make_plant(scenario, unc_on, plant_params)
    x0, inputs_before = initial_condition(scenario, plant_params)
    truth = Truth(plant.params, plant.uncertainty)
    runners = {ch: ChannelRunner(ch, law_factory(scenario, ch, dt, (gains or {}).get(ch), truth), names[ch], n,
                                 [(s.t, s.law) for s in swaps if s.channel == ch], lambda: inputs_before)
               for ch in CHANNELS}
    refgen = ReferenceGenerator(scenario)
    loop = PlantLoop(plant, n)
    r = loop.reset(x0, inputs_before)

    X = np.full((n + 1, 9), np.nan)
    aux = np.full((n + 1, 5), np.nan)          # alpha, qbar, factor, Phi_applied, de_applied
    sensed = np.full((n + 1, len(SENSORS)), np.nan)
    clip = np.zeros((n + 1, 2), dtype=bool)
    ref = np.full((n + 1, 8), np.nan)
    cmd = {ch: np.full(n, np.nan) for ch in CHANNELS}
    sat = {ch: np.zeros(n, dtype=bool) for ch in CHANNELS}
    diag = {ch: {k: np.full(n, np.nan) for k in DIAGNOSTICS[ch]} for ch in CHANNELS}
    ctime = {ch: np.full(n, np.nan) for ch in CHANNELS}
    law_name = {ch: [] for ch in CHANNELS}
    events, plant_events = [], []
    vel, alt = runners["velocity"], runners["altitude"]
    clock = time.perf_counter
    wall0 = clock()
    last_k = n_cmd = n
    for k in range(n + 1):
        X[k] = r.x
        aux[k] = (r.alpha, r.qbar, r.factor, r.Phi_applied, r.de_applied)
        clip[k] = (r.Phi_clipped, r.de_clipped)
        sensed[k] = r.measurement[:len(SENSORS)]
        s = PlantState.from_step_result(r)
        rk = refgen.sample(k, r.t)
        ref[k] = rk[2:]
        if loop.over:
            last_k = n_cmd = k
            break
        for ch, at in (fallback or {}).items():
            if at == k:
                plant_events.append(loop.fall_back(ch, f"{ch} controller lost at step {k} (simulate's fallback)"))
        c0 = clock()
        cv = _fallen(loop, "velocity", k) or vel.step(s, rk)
        c1 = clock()
        ca = _fallen(loop, "altitude", k) or alt.step(s, rk)
        c2 = clock()
        for ch, c, dtc in (("velocity", cv, c1 - c0), ("altitude", ca, c2 - c1)):
            cmd[ch][k] = c.command.value
            sat[ch][k] = c.command.saturated
            ctime[ch][k] = dtc
            law_name[ch].append(c.law)
            d = diag[ch]
            for key, v in c.command.diagnostics.items():
                d[key][k] = v
            if c.switch is not None:
                events.append(c.switch._asdict())
        r, ev = loop.advance(cv.command.value, ca.command.value, (cv.law, ca.law))
        plant_events += ev
        if r is None:  # left the model's domain while integrating: x_k is the last state, u_k was sent
            last_k, n_cmd = k, k + 1
            break
    wall = clock() - wall0
    m = last_k + 1
    res = SimResult(
        scenario=scenario, laws={ch: law_name[ch][0] if law_name[ch] else names[ch] for ch in CHANNELS},
        uncertainty=unc_on, dt=dt, t=np.arange(m) * dt, x=X[:m], alpha=aux[:m, 0], qbar=aux[:m, 1],
        factor=aux[:m, 2], Phi_applied=aux[:m, 3], de_applied=aux[:m, 4], Phi_clipped=clip[:m, 0],
        de_clipped=clip[:m, 1], ref=ref[:m], sensed=sensed[:m],
        command={ch: cmd[ch][:n_cmd] for ch in CHANNELS}, saturated={ch: sat[ch][:n_cmd] for ch in CHANNELS},
        law_name={ch: law_name[ch][:n_cmd] for ch in CHANNELS},
        diagnostics={ch: {k: v[:n_cmd] for k, v in diag[ch].items()} for ch in CHANNELS},
        compute_time={ch: ctime[ch][:n_cmd] for ch in CHANNELS}, events=events, diverged=loop.verdict,
        plant_events=plant_events, faults=loop.faults, wall_time=wall)
    return res
