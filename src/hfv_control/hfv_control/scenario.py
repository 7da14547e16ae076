"""Scenarios: one YAML file fixes a run (initial trim, rate, duration, uncertainty, limits,
reference profile, default laws and their gains, scheduled swaps).

``sensors`` (optional): the sensors' errors, ``{seed: N, typical: F, errors: {NAME: {noise:,
bias:, bias_std:}}}`` (NAME one of hfv_plant.sensors.SENSORS, in the sensor's unit; ``typical``:
hfv_plant.sensors.TYPICAL_ERRORS times F, which ``errors`` then override per sensor);
noise-free by default.

``load_scenario(path=None)`` reads the file (default: the paper's, ``scenarios/paper.yaml``
shipped as package data) and checks it; every problem is a ``ScenarioError`` (a
ValueError) naming the file and the key.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from hfv_plant.actuators import ActuatorLimits
from hfv_plant.sensors import TYPICAL_ERRORS, SensorConfig, SensorError
from hfv_plant.uncertainty import Uncertainty

from .laws.base import CHANNELS, law_class

DEFAULT_SCENARIO = Path(__file__).with_name("scenarios") / "paper.yaml"
DEG = math.pi / 180.0


@dataclass(frozen=True)
class Key:
    """One key of a scenario file: what it means, and its default (None: required, or a
    section that may be left out)."""

    doc: str
    default: object = None


_LIM = ActuatorLimits()
#: Every key of a scenario file, per section (``<channel>``, ``<name>``: any channel, any
#: coefficient or sensor; ``[i]``: an item of a list). The loader refuses a key that is not
#: here, takes its defaults from here, and docs/reference/scenario.md is generated from it.
KEYS = {
    "": {"name": Key("the scenario's name (default: the file's stem)"),
         "description": Key("free text", ""),
         "initial": Key("section: the trimmed start (required)"),
         "rate": Key("plant and control rate, Hz (> 0)", 100.0),
         "duration": Key("length of the run, s (> 0, at least one period; required)"),
         "substeps": Key("RK4 sub-steps per period (integer >= 1)", 2),
         "uncertainty": Key("section: the plant's uncertainty (default: eq. 60 with its defaults)"),
         "limits": Key("section: actuator limits (default: hfv_plant.actuators.ActuatorLimits)"),
         "reference": Key("section: the command profile of each channel (required)"),
         "laws": Key("section: the law of each channel (required)"),
         "gains": Key("section: gain overrides, channel -> law -> gain -> value"),
         "swaps": Key("list of scheduled swaps (default none)"),
         "sensors": Key("section: the sensors' errors (default noise-free)")},
    "initial": {"velocity": Key("V, ft/s (> 0; required)"),
                "altitude": Key("h, ft (required)"),
                "flight_path_deg": Key("gamma, deg", 0.0)},
    "limits": {"Phi_min": Key("lowest throttle Phi, -", _LIM.Phi_min),
               "Phi_max": Key("highest throttle Phi, -", _LIM.Phi_max),
               "delta_e_min_deg": Key("lowest elevator delta_e, deg", round(_LIM.delta_e_min / DEG, 9)),
               "delta_e_max_deg": Key("highest elevator delta_e, deg", round(_LIM.delta_e_max / DEG, 9))},
    "reference": {"<channel>": Key("section: that channel's profile (velocity and altitude both required)")},
    "reference.<channel>": {"order": Key("order of the smooth-step prefilter (>= 2 for velocity, >= 4 for "
                                         "altitude; default the minimum)"),
                            "steps": Key("list of commanded changes (default none: hold the trim)")},
    "reference.<channel>.steps[i]": {"start": Key("when the change starts, s (>= 0; required)"),
                                     "change": Key("the change, ft/s or ft (required)"),
                                     "duration": Key("over how long it is shaped, s (> 0; required)")},
    "uncertainty": {"enabled": Key("eq. 60 on or off", True),
                    "start": Key("onset, s (>= 0)", Uncertainty.start),
                    "amplitude": Key("relative amplitude of every factor (>= 0)", Uncertainty.amplitude),
                    "frequency": Key("rad/s (>= 0)", Uncertainty.frequency),
                    "phase": Key("rad", Uncertainty.phase),
                    "ramp": Key("smooth onset over this many s (0: a step)", Uncertainty.ramp),
                    "coefficients": Key("list of the perturbed coefficients' names (default all the paper lists)"),
                    "per_coefficient": Key("section: coefficient name -> a factor of its own")},
    "uncertainty.per_coefficient.<name>": {
        "amplitude": Key("that coefficient's amplitude (default the common one)"),
        "frequency": Key("its frequency, rad/s (default the common one)"),
        "phase": Key("its phase, rad (default the common one)")},
    "laws": {"<channel>": Key("the law's name (hb, tbc or any registered law; velocity and altitude both "
                              "required)")},
    "gains.<channel>.<law>": {"<gain>": Key("any of the law's GAINS (checked by its rule)"),
                              "gain_set": Key("one of the law's named gain sets (e.g. untuned, paper)")},
    "swaps[i]": {"t": Key("sim time of the swap, s (>= 0): the first step with t_k >= t"),
                 "channel": Key("velocity or altitude"),
                 "law": Key("the incoming law")},
    "sensors": {"seed": Key("seed of the error streams (integer >= 0)", 0),
                "typical": Key("hfv_plant.sensors.TYPICAL_ERRORS times this factor (>= 0)", 0.0),
                "errors": Key("section: sensor name (hfv_plant.sensors.SENSORS) -> its errors, overriding typical")},
    "sensors.errors.<name>": {"noise": Key("white noise std per sample, the sensor's unit (>= 0)", 0.0),
                              "bias": Key("constant bias, the sensor's unit", 0.0),
                              "bias_std": Key("std of a random bias drawn per seed (>= 0)", 0.0)},
}


def _check_keys(d: dict, section: str, where: str) -> None:
    """Refuse a key of ``d`` that KEYS[section] does not list."""
    known = [k for k in KEYS[section] if not k.startswith("<")]
    unknown = sorted(set(map(str, d)) - set(known))
    if unknown:
        raise ScenarioError(f"{where}: unknown key(s) {', '.join(unknown)}; known: {', '.join(known)}")


def _check_channels(d: dict, where: str) -> None:
    """A section keyed by channel (``<channel>`` in KEYS): refuse any other key."""
    unknown = sorted(set(map(str, d)) - set(CHANNELS))
    if unknown:
        raise ScenarioError(f"{where}: unknown key(s) {', '.join(unknown)}; known: {', '.join(CHANNELS)}")


def _default(section: str, key: str):
    return KEYS[section][key].default


class ScenarioError(ValueError):
    """A scenario file that cannot be used, with the file and the offending key."""


@dataclass(frozen=True)
class Initial:
    """Trimmed start: V (ft/s), h (ft), gamma (rad)."""

    V: float
    h: float
    gamma: float = 0.0


@dataclass(frozen=True)
class UncertaintySettings:
    """The plant's uncertainty (hfv_plant.uncertainty): eq. 60 by default, C = C0 (1 + amplitude
    sin(frequency t + phase) s(t)) for t > start, s a smooth onset over ``ramp`` s (0: a step);
    ``coefficients``: the perturbed names (empty: all); ``overrides``: (name, amplitude, frequency,
    phase) of coefficients with a factor of their own."""

    enabled: bool = True
    start: float = Uncertainty.start          # eq. 60's defaults: hfv_plant.uncertainty
    amplitude: float = Uncertainty.amplitude
    frequency: float = Uncertainty.frequency
    phase: float = Uncertainty.phase
    ramp: float = Uncertainty.ramp
    coefficients: tuple = ()
    overrides: tuple = ()

    def make(self, enabled: bool | None = None) -> Uncertainty:
        on = self.enabled if enabled is None else bool(enabled)
        extra = {"coefficients": frozenset(self.coefficients)} if self.coefficients else {}
        return Uncertainty(start=self.start, amplitude=self.amplitude, frequency=self.frequency, enabled=on,
                           phase=self.phase, ramp=self.ramp, overrides=self.overrides, **extra)


#: keys of a scenario's ``uncertainty`` section
UNCERTAINTY_KEYS = tuple(KEYS["uncertainty"])


def _uncertainty(u: dict, where: str) -> UncertaintySettings:
    _check_keys(u, "uncertainty", where)
    enabled = u.get("enabled", _default("uncertainty", "enabled"))
    if not isinstance(enabled, bool):
        raise ScenarioError(f"{where}.enabled must be true or false, got {enabled!r}")
    names = u.get("coefficients", [])
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise ScenarioError(f"{where}.coefficients must be a list of coefficient names")
    common = {k: _num(u, k, where, default=_default("uncertainty", k), nonneg=k != "phase")
              for k in ("start", "amplitude", "frequency", "phase", "ramp")}
    per = _section(u, "per_coefficient", where, required=False)
    overrides = []
    for name, o in per.items():
        w = f"{where}.per_coefficient.{name}"
        if not isinstance(o, dict):
            raise ScenarioError(f"{w}: must be a mapping of amplitude, frequency, phase")
        _check_keys(o, "uncertainty.per_coefficient.<name>", w)
        overrides.append((name, *(_num(o, k, w, default=common[k]) for k in ("amplitude", "frequency", "phase"))))
    unc = UncertaintySettings(enabled, common["start"], common["amplitude"], common["frequency"], common["phase"],
                              common["ramp"], tuple(names), tuple(overrides))
    try:
        unc.make()
    except ValueError as exc:
        raise ScenarioError(f"{where}: {exc}") from None
    return unc


@dataclass(frozen=True)
class Step:
    """A commanded change ``change`` starting at ``start`` s, shaped over ``duration`` s."""

    start: float
    change: float
    duration: float


@dataclass(frozen=True)
class ChannelProfile:
    order: int
    steps: tuple


@dataclass(frozen=True)
class ReferenceProfile:
    velocity: ChannelProfile
    altitude: ChannelProfile


@dataclass(frozen=True)
class Swap:
    """Switch ``channel`` to ``law`` at the first step boundary with t_k >= t."""

    t: float
    channel: str
    law: str


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str
    initial: Initial
    rate: float
    duration: float
    substeps: int
    uncertainty: UncertaintySettings
    limits: ActuatorLimits
    reference: ReferenceProfile
    laws: dict
    #: channel -> law name -> {gain: value} (overrides of the law's defaults)
    gains: dict = field(default_factory=dict)
    swaps: tuple = ()
    source: str = ""
    #: the sensors' errors (hfv_plant.sensors; default noise-free)
    sensors: SensorConfig = field(default_factory=SensorConfig)


def _num(d: dict, key: str, where: str, default=None, positive=False, nonneg=False) -> float:
    if key not in d:
        if default is None:
            raise ScenarioError(f"{where}: missing '{key}'")
        return default
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ScenarioError(f"{where}: '{key}' must be a finite number, got {v!r}")
    if positive and v <= 0:
        raise ScenarioError(f"{where}: '{key}' must be > 0, got {v}")
    if nonneg and v < 0:
        raise ScenarioError(f"{where}: '{key}' must be >= 0, got {v}")
    return float(v)


#: keys of a scenario's ``sensors`` section and of one sensor's errors
SENSOR_KEYS = tuple(KEYS["sensors"])
SENSOR_ERROR_KEYS = tuple(KEYS["sensors.errors.<name>"])


def _sensors(d: dict, where: str) -> SensorConfig:
    _check_keys(d, "sensors", where)
    seed = d.get("seed", _default("sensors", "seed"))
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ScenarioError(f"{where}.seed must be an integer >= 0, got {seed!r}")
    typical = _num(d, "typical", where, default=_default("sensors", "typical"), nonneg=True)
    errors = {n: SensorError(e.noise * typical, e.bias * typical, e.bias_std * typical)
              for n, e in TYPICAL_ERRORS.items()} if typical else {}
    for name, e in _section(d, "errors", where, required=False).items():
        w = f"{where}.errors.{name}"
        if not isinstance(e, dict):
            raise ScenarioError(f"{w} must be a mapping with {', '.join(SENSOR_ERROR_KEYS)}")
        _check_keys(e, "sensors.errors.<name>", w)
        errors[name] = {k: _num(e, k, w, default=_default("sensors.errors.<name>", k), nonneg=k != "bias")
                        for k in SENSOR_ERROR_KEYS}
    try:
        return SensorConfig(errors, seed)
    except ValueError as exc:
        raise ScenarioError(f"{where}: {exc}") from None


def _section(d: dict, key: str, where: str, required=True) -> dict:
    v = d.get(key)
    if v is None:
        if required:
            raise ScenarioError(f"{where}: missing section '{key}'")
        return {}
    if not isinstance(v, dict):
        raise ScenarioError(f"{where}: '{key}' must be a mapping, got {type(v).__name__}")
    return v


def _profile(d: dict, where: str, min_order: int) -> ChannelProfile:
    _check_keys(d, "reference.<channel>", where)
    order = d.get("order", min_order)
    if isinstance(order, bool) or not isinstance(order, int) or order < min_order:
        raise ScenarioError(f"{where}: 'order' must be an integer >= {min_order}, got {order!r}")
    raw = d.get("steps", [])
    if not isinstance(raw, list):
        raise ScenarioError(f"{where}: 'steps' must be a list")
    steps = []
    for i, s in enumerate(raw):
        w = f"{where}.steps[{i}]"
        if not isinstance(s, dict):
            raise ScenarioError(f"{w}: must be a mapping with start, change, duration")
        _check_keys(s, "reference.<channel>.steps[i]", w)
        steps.append(Step(_num(s, "start", w, nonneg=True), _num(s, "change", w),
                          _num(s, "duration", w, positive=True)))
    return ChannelProfile(order, tuple(steps))


def parse_scenario(data, source: str = "<scenario>") -> Scenario:
    """Scenario from the YAML's content (a dict)."""
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: the file must hold a mapping")
    _check_keys(data, "", source)
    ini = _section(data, "initial", source)
    _check_keys(ini, "initial", f"{source}: initial")
    initial = Initial(_num(ini, "velocity", f"{source}: initial", positive=True),
                      _num(ini, "altitude", f"{source}: initial"),
                      _num(ini, "flight_path_deg", f"{source}: initial", default=_default("initial", "flight_path_deg")) * DEG)
    rate = _num(data, "rate", source, default=_default("", "rate"), positive=True)
    duration = _num(data, "duration", source, positive=True)
    if round(duration * rate) < 1:
        raise ScenarioError(f"{source}: 'duration' {duration:g} s is shorter than one period (1/rate = {1 / rate:g} s)")
    substeps = data.get("substeps", _default("", "substeps"))
    if isinstance(substeps, bool) or not isinstance(substeps, int) or substeps < 1:
        raise ScenarioError(f"{source}: 'substeps' must be an integer >= 1, got {substeps!r}")
    unc = _uncertainty(_section(data, "uncertainty", source, required=False), f"{source}: uncertainty")
    lim = _section(data, "limits", source, required=False)
    w = f"{source}: limits"
    _check_keys(lim, "limits", w)
    lims = {k: _num(lim, k, w, default=_default("limits", k)) for k in KEYS["limits"]}
    try:
        limits = ActuatorLimits(lims["Phi_min"], lims["Phi_max"], lims["delta_e_min_deg"] * DEG,
                                lims["delta_e_max_deg"] * DEG)
    except ValueError as exc:
        raise ScenarioError(f"{w}: {exc}") from None
    ref = _section(data, "reference", source)
    _check_channels(ref, f"{source}: reference")
    reference = ReferenceProfile(_profile(_section(ref, "velocity", f"{source}: reference"),
                                          f"{source}: reference.velocity", 2),
                                 _profile(_section(ref, "altitude", f"{source}: reference"),
                                          f"{source}: reference.altitude", 4))
    laws_raw = _section(data, "laws", source)
    _check_channels(laws_raw, f"{source}: laws")
    laws = {}
    for ch in CHANNELS:
        name = laws_raw.get(ch)
        if not isinstance(name, str):
            raise ScenarioError(f"{source}: laws.{ch} must name a law, got {name!r}")
        try:
            law_class(ch, name)
        except ValueError as exc:
            raise ScenarioError(f"{source}: laws.{ch}: {exc}") from None
        laws[ch] = name
    gains_raw = _section(data, "gains", source, required=False)
    gains = {}
    for ch, per_law in gains_raw.items():
        if ch not in CHANNELS or not isinstance(per_law, dict):
            raise ScenarioError(f"{source}: gains must map a channel ({', '.join(CHANNELS)}) to law -> gains")
        gains[ch] = {}
        for name, g in per_law.items():
            try:
                cls = law_class(ch, name)
            except ValueError as exc:
                raise ScenarioError(f"{source}: gains.{ch}: {exc}") from None
            if not isinstance(g, dict):
                raise ScenarioError(f"{source}: gains.{ch}.{name} must be a mapping of gain -> value")
            bad = sorted(set(g) - set(cls.GAINS) - {"gain_set"})
            if bad:
                raise ScenarioError(f"{source}: gains.{ch}.{name}: unknown gain(s) {', '.join(bad)}; "
                                    f"known: {', '.join(sorted(cls.GAINS))}")
            if "gain_set" in g and g["gain_set"] not in cls.GAIN_SETS:
                raise ScenarioError(f"{source}: gains.{ch}.{name}.gain_set: unknown gain set {g['gain_set']!r}; "
                                    f"known: {', '.join(sorted(cls.GAIN_SETS)) or 'none'}")
            for gain, value in g.items():
                if gain != "gain_set":
                    try:
                        cls.GAINS[gain].validate(f"{ch} law '{name}'", gain, value)
                    except ValueError as exc:
                        raise ScenarioError(f"{source}: gains.{ch}.{name}: {exc}") from None
            gains[ch][name] = dict(g)
    raw_swaps = data.get("swaps") or []
    if not isinstance(raw_swaps, list):
        raise ScenarioError(f"{source}: 'swaps' must be a list of mappings with t, channel, law")
    swaps = []
    for i, s in enumerate(raw_swaps):
        w = f"{source}: swaps[{i}]"
        if not isinstance(s, dict) or set(s) != set(KEYS["swaps[i]"]):
            raise ScenarioError(f"{w}: must be a mapping with exactly t, channel, law")
        if not isinstance(s["law"], str):
            raise ScenarioError(f"{w}: law must name a law, got {s['law']!r}")
        if s["channel"] not in CHANNELS:
            raise ScenarioError(f"{w}: channel must be one of {', '.join(CHANNELS)}, got {s['channel']!r}")
        try:
            law_class(s["channel"], s["law"])
        except ValueError as exc:
            raise ScenarioError(f"{w}: {exc}") from None
        swaps.append(Swap(_num(s, "t", w, nonneg=True), s["channel"], s["law"]))
    name = str(data.get("name", Path(source).stem))
    sensors = _sensors(_section(data, "sensors", source, required=False), f"{source}: sensors")
    return Scenario(name, str(data.get("description", _default("", "description"))), initial, rate, duration, substeps, unc, limits,
                    reference, laws, gains, tuple(sorted(swaps, key=lambda s: s.t)), source, sensors)


def load_scenario(path: str | Path | None = None) -> Scenario:
    """Read and check a scenario file (default: the paper's)."""
    path = Path(path) if path else DEFAULT_SCENARIO
    try:
        text = path.read_text()
    except OSError as exc:
        raise ScenarioError(f"cannot read scenario file {path}: {exc.strerror or exc}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ScenarioError(f"scenario file {path} is not valid YAML: {exc}") from None
    return parse_scenario(data, str(path))
