"""The plant's part of a scenario file, and the plant of a scenario.

A scenario file (YAML) fixes a run. Its parts are read by the package each belongs to, each
with one loader: the plant's part here (``name``, ``description``, ``initial`` trim, ``rate``,
``duration``, ``substeps``, ``uncertainty``, ``limits``, ``sensors``: what the plant node
and the simulator's plant fly), the laws' part (``reference``, ``laws``, ``gains``, ``swaps``)
by hfv_control.scenario, which reads the whole file (and its unknown keys) with this loader
for the plant's part. ``load_plant_part(path=None)`` reads a file (default: the paper's,
``scenarios/paper.yaml``, shipped here as package data); every problem is a
``ScenarioError`` (a ValueError) naming the file and the key. ``PLANT_KEYS`` lists every key
of the plant's part: the loader's checks and defaults, and the generated reference.

``sensors`` (optional): the sensors' errors, ``{seed: N, typical: F, errors: {NAME: {noise:,
bias:, bias_std:}}}`` (NAME one of hfv_plant.sensors.SENSORS, in the sensor's unit; ``typical``:
hfv_plant.sensors.TYPICAL_ERRORS times F, which ``errors`` then override per sensor);
noise-free by default.

The plant of a scenario (``make_plant``) and its initial condition (``initial_condition``:
the trim at the scenario's V, h, gamma within its limits) take either part's dataclass (the
attributes ``initial``, ``limits``, ``uncertainty``, ``rate``, ``substeps``, ``sensors``).
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import yaml

from .actuators import ActuatorLimits
from .params import load_params
from .plant import Plant
from .sensors import TYPICAL_ERRORS, SensorConfig, SensorError
from .trim import trim
from .uncertainty import Uncertainty

DEFAULT_SCENARIO = Path(__file__).with_name("scenarios") / "paper.yaml"
DEG = math.pi / 180.0


@dataclass(frozen=True)
class Key:
    """One key of a scenario file: what it means, and its default (None: required, or a
    section that may be left out)."""

    doc: str
    default: object = None


_LIM = ActuatorLimits()
#: Every key of the plant's part of a scenario file, per section (``<name>``: any coefficient
#: or sensor). Its loader refuses a key that is not here and takes its defaults from here;
#: docs/reference/scenario.md is generated from it (and the laws' part from
#: hfv_control.scenario.CONTROL_KEYS).
PLANT_KEYS = {
    "": {"name": Key("the scenario's name (default: the file's stem)"),
         "description": Key("free text", ""),
         "initial": Key("section: the trimmed start (required)"),
         "rate": Key("plant and control rate, Hz (> 0)", 100.0),
         "duration": Key("length of the run, s (> 0, at least one period; required)"),
         "substeps": Key("RK4 sub-steps per period (integer >= 1)", 2),
         "uncertainty": Key("section: the plant's uncertainty (default: eq. 60 with its defaults)"),
         "limits": Key("section: actuator limits (default: hfv_plant.actuators.ActuatorLimits)"),
         "sensors": Key("section: the sensors' errors (default noise-free)")},
    "initial": {"velocity": Key("V, ft/s (> 0; required)"),
                "altitude": Key("h, ft (required)"),
                "flight_path_deg": Key("gamma, deg", 0.0)},
    "limits": {"Phi_min": Key("lowest throttle Phi, -", _LIM.Phi_min),
               "Phi_max": Key("highest throttle Phi, -", _LIM.Phi_max),
               "delta_e_min_deg": Key("lowest elevator delta_e, deg", round(_LIM.delta_e_min / DEG, 9)),
               "delta_e_max_deg": Key("highest elevator delta_e, deg", round(_LIM.delta_e_max / DEG, 9))},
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
    "sensors": {"seed": Key("seed of the error streams (integer >= 0)", 0),
                "typical": Key("hfv_plant.sensors.TYPICAL_ERRORS times this factor (>= 0)", 0.0),
                "errors": Key("section: sensor name (hfv_plant.sensors.SENSORS) -> its errors, overriding typical")},
    "sensors.errors.<name>": {"noise": Key("white noise std per sample, the sensor's unit (>= 0)", 0.0),
                              "bias": Key("constant bias, the sensor's unit", 0.0),
                              "bias_std": Key("std of a random bias drawn per seed (>= 0)", 0.0)},
}


class ScenarioError(ValueError):
    """A scenario file that cannot be used, with the file and the offending key."""


def check_keys(d: dict, table: dict, section: str, where: str) -> None:
    """Refuse a key of ``d`` that ``table[section]`` (a part's key table) does not list."""
    known = [k for k in table[section] if not k.startswith("<")]
    unknown = sorted(set(map(str, d)) - set(known))
    if unknown:
        raise ScenarioError(f"{where}: unknown key(s) {', '.join(unknown)}; known: {', '.join(known)}")


def _check(d: dict, section: str, where: str) -> None:
    check_keys(d, PLANT_KEYS, section, where)


def _default(section: str, key: str):
    return PLANT_KEYS[section][key].default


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
UNCERTAINTY_KEYS = tuple(PLANT_KEYS["uncertainty"])


def _uncertainty(u: dict, where: str) -> UncertaintySettings:
    _check(u, "uncertainty", where)
    enabled = u.get("enabled", _default("uncertainty", "enabled"))
    if not isinstance(enabled, bool):
        raise ScenarioError(f"{where}.enabled must be true or false, got {enabled!r}")
    names = u.get("coefficients", [])
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise ScenarioError(f"{where}.coefficients must be a list of coefficient names")
    common = {k: read_number(u, k, where, default=_default("uncertainty", k), nonneg=k != "phase")
              for k in ("start", "amplitude", "frequency", "phase", "ramp")}
    per = read_section(u, "per_coefficient", where, required=False)
    overrides = []
    for name, o in per.items():
        w = f"{where}.per_coefficient.{name}"
        if not isinstance(o, dict):
            raise ScenarioError(f"{w}: must be a mapping of amplitude, frequency, phase")
        _check(o, "uncertainty.per_coefficient.<name>", w)
        overrides.append((name, *(read_number(o, k, w, default=common[k]) for k in ("amplitude", "frequency", "phase"))))
    unc = UncertaintySettings(enabled, common["start"], common["amplitude"], common["frequency"], common["phase"],
                              common["ramp"], tuple(names), tuple(overrides))
    try:
        unc.make()
    except ValueError as exc:
        raise ScenarioError(f"{where}: {exc}") from None
    return unc


def read_number(d: dict, key: str, where: str, default=None, positive=False, nonneg=False) -> float:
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
SENSOR_KEYS = tuple(PLANT_KEYS["sensors"])
SENSOR_ERROR_KEYS = tuple(PLANT_KEYS["sensors.errors.<name>"])


def _sensors(d: dict, where: str) -> SensorConfig:
    _check(d, "sensors", where)
    seed = d.get("seed", _default("sensors", "seed"))
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ScenarioError(f"{where}.seed must be an integer >= 0, got {seed!r}")
    typical = read_number(d, "typical", where, default=_default("sensors", "typical"), nonneg=True)
    errors = {n: SensorError(e.noise * typical, e.bias * typical, e.bias_std * typical)
              for n, e in TYPICAL_ERRORS.items()} if typical else {}
    for name, e in read_section(d, "errors", where, required=False).items():
        w = f"{where}.errors.{name}"
        if not isinstance(e, dict):
            raise ScenarioError(f"{w} must be a mapping with {', '.join(SENSOR_ERROR_KEYS)}")
        _check(e, "sensors.errors.<name>", w)
        errors[name] = {k: read_number(e, k, w, default=_default("sensors.errors.<name>", k), nonneg=k != "bias")
                        for k in SENSOR_ERROR_KEYS}
    try:
        return SensorConfig(errors, seed)
    except ValueError as exc:
        raise ScenarioError(f"{where}: {exc}") from None


def read_section(d: dict, key: str, where: str, required=True) -> dict:
    v = d.get(key)
    if v is None:
        if required:
            raise ScenarioError(f"{where}: missing section '{key}'")
        return {}
    if not isinstance(v, dict):
        raise ScenarioError(f"{where}: '{key}' must be a mapping, got {type(v).__name__}")
    return v


@dataclass(frozen=True)
class PlantPart:
    """The plant's part of a scenario (the module docstring)."""

    name: str
    description: str
    initial: Initial
    rate: float
    duration: float
    substeps: int
    uncertainty: UncertaintySettings
    limits: ActuatorLimits
    source: str = ""
    sensors: SensorConfig = field(default_factory=SensorConfig)


def parse_plant_part(data, source: str = "<scenario>") -> PlantPart:
    """The plant's part of a scenario file's content (a dict; the other parts' keys are left
    to their loaders)."""
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: the file must hold a mapping")
    ini = read_section(data, "initial", source)
    _check(ini, "initial", f"{source}: initial")
    initial = Initial(read_number(ini, "velocity", f"{source}: initial", positive=True),
                      read_number(ini, "altitude", f"{source}: initial"),
                      read_number(ini, "flight_path_deg", f"{source}: initial",
                                  default=_default("initial", "flight_path_deg")) * DEG)
    rate = read_number(data, "rate", source, default=_default("", "rate"), positive=True)
    duration = read_number(data, "duration", source, positive=True)
    if round(duration * rate) < 1:
        raise ScenarioError(f"{source}: 'duration' {duration:g} s is shorter than one period (1/rate = {1 / rate:g} s)")
    substeps = data.get("substeps", _default("", "substeps"))
    if isinstance(substeps, bool) or not isinstance(substeps, int) or substeps < 1:
        raise ScenarioError(f"{source}: 'substeps' must be an integer >= 1, got {substeps!r}")
    unc = _uncertainty(read_section(data, "uncertainty", source, required=False), f"{source}: uncertainty")
    lim = read_section(data, "limits", source, required=False)
    w = f"{source}: limits"
    _check(lim, "limits", w)
    lims = {k: read_number(lim, k, w, default=_default("limits", k)) for k in PLANT_KEYS["limits"]}
    try:
        limits = ActuatorLimits(lims["Phi_min"], lims["Phi_max"], lims["delta_e_min_deg"] * DEG,
                                lims["delta_e_max_deg"] * DEG)
    except ValueError as exc:
        raise ScenarioError(f"{w}: {exc}") from None
    sensors = _sensors(read_section(data, "sensors", source, required=False), f"{source}: sensors")
    description = str(data.get("description", _default("", "description")))
    return PlantPart(str(data.get("name", Path(source).stem)), description, initial, rate, duration, substeps, unc,
                     limits, source, sensors)


def read_scenario_file(path: str | Path | None = None) -> tuple:
    """(content, path as text) of a scenario file (default: the paper's), its YAML checked."""
    path = Path(path) if path else DEFAULT_SCENARIO
    try:
        text = path.read_text()
    except OSError as exc:
        raise ScenarioError(f"cannot read scenario file {path}: {exc.strerror or exc}") from None
    try:
        return yaml.safe_load(text), str(path)
    except yaml.YAMLError as exc:
        raise ScenarioError(f"scenario file {path} is not valid YAML: {exc}") from None


def load_plant_part(path: str | Path | None = None) -> PlantPart:
    """Read and check the plant's part of a scenario file (default: the paper's)."""
    return parse_plant_part(*read_scenario_file(path))


@lru_cache(maxsize=1)
def default_params():
    """The shipped model data (cached): the plant's by default, and the laws' nominal model."""
    return load_params()


@lru_cache(maxsize=16)
def _trim_inputs(V: float, h: float, gamma: float, limits) -> tuple:
    tr = trim(V, h, default_params(), gamma=gamma, limits=limits)
    return tr.x, (tr.Phi, tr.delta_e)


def _trim_of(scenario) -> tuple:
    """(x_0, inputs) of the trim at the scenario's (V, h, gamma), within the scenario's limits
    (a trim outside them would start the run from a state the actuators cannot hold)."""
    ini = scenario.initial
    return _trim_inputs(ini.V, ini.h, ini.gamma, scenario.limits)


def initial_state(scenario) -> tuple:
    """x_0: the trim state at the scenario's (V, h, gamma)."""
    return _trim_of(scenario)[0]


def initial_inputs(scenario) -> tuple:
    """(Phi, delta_e) of the trim: what the vehicle held before t = 0."""
    return _trim_of(scenario)[1]


def initial_condition(scenario, plant_params=None) -> tuple:
    """(x_0, inputs held before t = 0): the trim of ``plant_params`` (default: the shipped
    model, cached) at the scenario's (V, h, gamma) within its limits."""
    if plant_params is None:
        return initial_state(scenario), initial_inputs(scenario)
    ini = scenario.initial
    tr = trim(ini.V, ini.h, plant_params, gamma=ini.gamma, limits=scenario.limits)
    return tr.x, (tr.Phi, tr.delta_e)


def make_plant(scenario, uncertainty: bool | None = None, plant_params=None, rate: float | None = None,
               coefficients=None) -> Plant:
    """The scenario's plant: its eq. 60 (on/off: ``uncertainty``, default the scenario's;
    ``coefficients``: the names it scales, default all), limits, rate, sub-steps and sensors."""
    unc = scenario.uncertainty.make(uncertainty)
    if coefficients:
        unc = dataclasses.replace(unc, coefficients=frozenset(coefficients))
    return Plant(plant_params or default_params(), uncertainty=unc, limits=scenario.limits,
                 rate=scenario.rate if rate is None else rate, substeps=scenario.substeps,
                 sensors=scenario.sensors)
