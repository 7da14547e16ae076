"""The one interface every control law implements, and the registry that names them.

A law belongs to one channel ('velocity' -> Phi, 'altitude' -> delta_e). Per step it gets
the plant state x_k and the reference r_k and returns its command u_k (timing convention
of docs/architecture.md); its internal states (integrals, adaptive estimates, filters)
then advance by dt. ``initialize`` prepares a bumpless switch: it sets the incoming law's
internal state so that its first command equals the last one applied.

Adding a law: write one subclass with ``channel``, ``name``, ``GAINS`` and the three
methods ``reset``, ``_match`` and ``_step``, decorate it with ``@register_law``, and make
its module known: an entry point of the group ``hfv.laws`` in its distribution (installed:
every process finds it), or the environment variable ``HFV_LAW_MODULES`` (a quick
experiment). ``load_plugins`` imports both, once, at the first lookup (``available_laws``,
``law_class``, ``make_law``), so every process that looks a law up (the nodes, the
simulator, the batch engine, Dask workers) sees the same laws.

One law, two backends: a law's ``_configure``/``reset``/``_step`` are written against the
math namespace ``self.xp`` (hfv_plant.backend), so ``ControlLaw.batched`` steps B runs at
once with the very same code, its gains and states then (B,) arrays (hfv_sim.batch).
Checks between gains go in ``_validate`` (run on every run's scalar gains).

The one door to the plant's truth: a law with ``TRUTH = True`` (an oracle: ``laws.bound``,
``hb``/``tbc`` with ``model: true``) is built with ``truth=Truth(params, uncertainty)``, the
plant's own model data and schedule (``batched``: one Truth per run), and evaluates the
coefficients in force at t with ``Truth.coefficients`` (hfv_plant.uncertainty's one formula).
``simulate`` and ``run_batch`` hand it over; every other law never sees it.
"""
from __future__ import annotations

import importlib
import math
import os
from abc import ABC, abstractmethod
from importlib import metadata
from dataclasses import dataclass
from typing import ClassVar, NamedTuple

import numpy as np

from hfv_plant.actuators import ActuatorLimits
from hfv_plant.backend import NUMPY, SCALAR
from hfv_plant.params import ModelParams, load_params
from hfv_plant.sensors import Measurement
from hfv_plant.uncertainty import Uncertainty, coefficient_table

CHANNELS = ("velocity", "altitude")

#: diagnostics keys per channel: the field names of VelocityCommand.msg / AltitudeCommand.msg
DIAGNOSTICS = {
    "velocity": ("tracking_error", "integral_error", "pseudo_control", "adaptive_estimate"),
    "altitude": ("tracking_error", "flight_path_error", "flight_path_command",
                 "flight_path_command_clipped", "error_function", "pseudo_control",
                 "adaptive_estimate"),
}


class PlantState(NamedTuple):
    """x_k as the controllers see it (the State message's content), SI-like units of the paper.

    ``Phi_applied``/``delta_e_applied`` are the inputs held over the step that led to x_k;
    the nominal models evaluate drag and lift at them. At the first step (no input held
    yet) the caller passes the trim inputs the vehicle was flying with. ``measurement``:
    what the sensors read at x_k (hfv_plant.sensors.Measurement: the plant's StepResult, or
    the State message's sensor fields); a law reading ``derivatives: measured`` needs it.
    """

    step: int
    t: float
    V: float
    h: float
    gamma: float
    theta: float
    Q: float
    eta1: float
    eta1_dot: float
    eta2: float
    eta2_dot: float
    alpha: float
    qbar: float
    factor: float
    Phi_applied: float
    delta_e_applied: float
    measurement: Measurement | None = None

    @classmethod
    def from_step_result(cls, r, inputs_before=(math.nan, math.nan)) -> "PlantState":
        """From hfv_plant.plant.StepResult; NaN applied inputs are replaced by ``inputs_before``."""
        Pa = r.Phi_applied if math.isfinite(r.Phi_applied) else inputs_before[0]
        da = r.de_applied if math.isfinite(r.de_applied) else inputs_before[1]
        return cls(r.step, r.t, *r.x, r.alpha, r.qbar, r.factor, Pa, da, r.measurement)


def sensed_state(s: PlantState):
    """What a law reads of x_k: the sensors' readings when the state carries them (a
    Measurement has the same V, h, gamma, theta, Q, alpha fields; noise-free they are the
    state's own values, bit for bit), else the state itself."""
    return s if s.measurement is None else s.measurement


class ReferenceSample(NamedTuple):
    """r_k: V_ref and h_ref with their analytic derivatives (the Reference message)."""

    step: int
    t: float
    V: float
    V_dot: float
    V_ddot: float
    h: float
    h_dot: float
    h_ddot: float
    h_dddot: float
    h_ddddot: float


class Truth(NamedTuple):
    """What an oracle law knows of the plant: its model data and its uncertainty schedule."""

    params: ModelParams
    uncertainty: Uncertainty


class TruthTable:
    """The coefficients in force at t for a list of Truths sharing one ModelParams (a batch's
    runs; one Truth for a scalar law): 27 rows of (B,) arrays (``coefficient_table``)."""

    def __init__(self, truths: list):
        self.params = truths[0].params
        self.truths = list(truths)
        self._at = coefficient_table(self.params, [t.uncertainty for t in truths])

    def coefficients(self, t: float) -> tuple:
        return self._at(t)


class Command(NamedTuple):
    """u_k of one channel: the law's value (before the plant's limits) and its diagnostics."""

    value: float
    saturated: bool
    diagnostics: dict


@dataclass(frozen=True)
class Gain:
    """A tunable number of a law: default, what values are allowed, and what it is."""

    default: float
    check: str = "positive"   # positive | nonnegative | bool | probability | integer | choice
    doc: str = ""
    low: int = 0              # integer: the smallest value allowed
    choices: tuple = ()       # choice: the names allowed
    #: a number the law's constants are built from (an estimator's discretisation), so one
    #: value per batched law, as a structural choice: the batched engine groups runs by it
    per_batch: bool = False

    @property
    def structural(self) -> bool:
        """A choice of the law's structure (bool, integer, choice) or a ``per_batch`` number:
        one value per batched law."""
        return self.check in ("bool", "integer", "choice") or self.per_batch

    def describe(self) -> str:
        """The values ``validate`` allows, in words (python scripts/laws.py)."""
        return {"bool": "true | false", "positive": "> 0", "nonnegative": ">= 0", "probability": "in (0, 1)",
                "integer": f"integer >= {self.low}", "choice": " | ".join(self.choices)}[self.check]

    def validate(self, law: str, name: str, value):
        if self.check == "bool":
            if not isinstance(value, bool):
                raise ValueError(f"{law}: gain '{name}' must be true or false, got {value!r}")
            return value
        if self.check == "choice":
            if value not in self.choices:
                raise ValueError(f"{law}: gain '{name}' must be one of {', '.join(self.choices)}, got {value!r}")
            return value
        if self.check == "integer":
            # integral floats too (10.0: a campaign grid's value)
            if (isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value)
                    or value != int(value) or value < self.low):
                raise ValueError(f"{law}: gain '{name}' must be an integer >= {self.low}, got {value!r}")
            return int(value)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"{law}: gain '{name}' must be a number, got {value!r}")
        value = float(value)
        if not math.isfinite(value):
            raise ValueError(f"{law}: gain '{name}' must be finite, got {value}")
        if self.check == "positive" and not value > 0.0:
            raise ValueError(f"{law}: gain '{name}' must be > 0, got {value}")
        if self.check == "nonnegative" and not value >= 0.0:
            raise ValueError(f"{law}: gain '{name}' must be >= 0, got {value}")
        if self.check == "probability" and not 0.0 < value < 1.0:
            raise ValueError(f"{law}: gain '{name}' must be in (0, 1), got {value}")
        return value


class ControlLaw(ABC):
    """Base class of all laws; see the module docstring for the contract."""

    channel: ClassVar[str]
    name: ClassVar[str]
    GAINS: ClassVar[dict]
    #: named alternative gain sets, e.g. {'paper': {...}}; chosen with gain_set=...
    GAIN_SETS: ClassVar[dict] = {}
    #: names of the float attributes that hold the law's internal state (for analyses such as
    #: hfv_sim.stability, which linearises the closed loop through them)
    STATE: ClassVar[tuple] = ()
    #: the math namespace of the law's equations (``batched`` laws: hfv_plant.backend.NUMPY)
    xp = SCALAR
    #: an oracle: built with the plant's Truth (module docstring)
    TRUTH: ClassVar[bool] = False

    def __init__(self, dt: float, params: ModelParams | None = None,
                 limits: ActuatorLimits | None = None, gain_set: str | None = None, truth: Truth | None = None,
                 **gains):
        label = f"{self.channel} law '{self.name}'"
        self.truth = self._truth_table(label, [truth] if truth is not None else None, gains)
        if isinstance(dt, bool) or not isinstance(dt, (int, float)) or not (math.isfinite(dt) and dt > 0):
            raise ValueError(f"{label}: dt must be a positive number of seconds, got {dt!r}")
        self.dt = float(dt)
        self.params = params if params is not None else load_params()
        self.limits = limits if limits is not None else ActuatorLimits()
        values = {k: g.default for k, g in self.GAINS.items()}
        if gain_set is not None:
            if gain_set not in self.GAIN_SETS:
                raise ValueError(f"{label}: unknown gain set '{gain_set}'; "
                                 f"known: {', '.join(sorted(self.GAIN_SETS)) or 'none'}")
            values.update(self.GAIN_SETS[gain_set])
        unknown = sorted(set(gains) - set(self.GAINS))
        if unknown:
            raise ValueError(f"{label}: unknown gain(s) {', '.join(unknown)}; "
                             f"known: {', '.join(sorted(self.GAINS))}")
        values.update(gains)
        self.gains = {k: self.GAINS[k].validate(label, k, v) for k, v in values.items()}
        self.gain_set = gain_set
        self._validate()
        self._configure()
        self.reset()

    def _truth_table(self, label: str, truths: list | None, gains: dict):
        """The Truth of an oracle law as a TruthTable (None for the others); refused when missing."""
        if not self.needs_truth(gains):
            return None
        if not truths or any(t is None for t in truths):
            raise ValueError(f"{label} knows the plant's true model: build it with truth=Truth(params, "
                             "uncertainty) (simulate and run_batch do)")
        return TruthTable(truths)

    @classmethod
    def needs_truth(cls, gains: dict) -> bool:
        """Whether a law with these gains is an oracle (``TRUTH``; a law may decide by a gain)."""
        return cls.TRUTH

    @classmethod
    def batched(cls, dt: float, gains_per_run: list, params: ModelParams | None = None,
                limits: ActuatorLimits | None = None, truths: list | None = None) -> "ControlLaw":
        """One law stepping len(gains_per_run) runs at once: each run's gains (a dict, may hold
        ``gain_set``) are validated as a scalar law's would be (same errors), then its numeric
        gains become (B,) arrays; structural gains (bool, integer, choice) must be the same
        for every run."""
        if not gains_per_run:
            raise ValueError(f"{cls.channel} law '{cls.name}': a batch needs at least one run")
        built = {}
        scalars = []
        for i, g in enumerate(gains_per_run):
            key = repr(sorted(g.items()))
            if key not in built:
                built[key] = cls(dt, params=params, limits=limits, truth=truths[i] if truths else None, **g)
            scalars.append(built[key])
        law = cls.__new__(cls)
        first = scalars[0]
        law.dt, law.params, law.limits, law.gain_set, law.xp = first.dt, first.params, first.limits, None, NUMPY
        law.truth = first._truth_table(f"{cls.channel} law '{cls.name}'", truths, gains_per_run[0])
        law.gains = {}
        for name, gain in cls.GAINS.items():
            values = [s.gains[name] for s in scalars]
            if gain.structural:
                if len(set(values)) > 1:
                    raise ValueError(f"{cls.channel} law '{cls.name}': structural gain '{name}' differs between "
                                     "runs of one batch; group the runs by it")
                law.gains[name] = values[0]
            else:
                law.gains[name] = np.array(values, dtype=float)
        law._configure()
        law.reset()
        return law

    def _validate(self) -> None:
        """Rules between gains (scalar gains; raise ValueError naming the law)."""

    def _configure(self) -> None:
        """Derived constants from self.gains (called once, after validation; array-generic)."""

    @abstractmethod
    def reset(self) -> None:
        """Internal states to their initial values."""

    def initialize(self, state: PlantState, ref: ReferenceSample, last_command: float | None) -> None:
        """Bumpless start/switch: reset, then (if given) match ``last_command`` at (state, ref)."""
        self.reset()
        if last_command is not None and math.isfinite(last_command):
            self._match(state, ref, float(last_command))

    @abstractmethod
    def _match(self, state: PlantState, ref: ReferenceSample, value: float) -> None:
        """Set internal states so that the next ``step(state, ref)`` returns ``value``."""

    def step(self, state: PlantState, ref: ReferenceSample) -> Command:
        value, diagnostics = self._step(state, ref)
        return Command(value, self._saturated(value), diagnostics)

    @abstractmethod
    def _step(self, state: PlantState, ref: ReferenceSample) -> tuple[float, dict]:
        """u_k and its diagnostics from (x_k, r_k); then advance the internal states by dt."""

    def _saturated(self, value: float) -> bool:
        lim = self.limits
        lo, hi = (lim.Phi_min, lim.Phi_max) if self.channel == "velocity" else (lim.delta_e_min, lim.delta_e_max)
        return self.xp.not_((lo <= value) & (value <= hi))   # NaN counts as saturated


_REGISTRY: dict[str, dict[str, type]] = {c: {} for c in CHANNELS}
#: channel -> law name -> where it came from (BUILT_IN, an entry point, HFV_LAW_MODULES)
_ORIGIN: dict[str, dict[str, str]] = {c: {} for c in CHANNELS}
BUILT_IN = "built-in"
#: what a law registered now comes from (load_plugins sets it around each import)
_origin = BUILT_IN
#: the entry point group of law plug-ins, and the variable of quick experiments' modules
ENTRY_POINT_GROUP = "hfv.laws"
LAW_MODULES_VARIABLE = "HFV_LAW_MODULES"
_plugins_loaded = False


class LawPluginError(ValueError):
    """A law plug-in that cannot be loaded, named with its entry point and distribution."""


def register_law(cls: type) -> type:
    """Class decorator: make ``cls`` available to ``make_law(cls.channel, cls.name, ...)``."""
    channel = getattr(cls, "channel", None)
    name = getattr(cls, "name", None)
    if channel not in CHANNELS:
        raise ValueError(f"{cls.__name__}: channel must be one of {CHANNELS}, got {channel!r}")
    if not isinstance(name, str) or not name.isidentifier():
        raise ValueError(f"{cls.__name__}: name must be an identifier string, got {name!r}")
    existing = _REGISTRY[channel].get(name)
    if existing is not None and existing is not cls:
        raise ValueError(f"a {channel} law named '{name}' is already registered ({existing.__name__})")
    if not isinstance(getattr(cls, "GAINS", None), dict):
        raise ValueError(f"{cls.__name__}: GAINS must be a dict of Gain")
    _REGISTRY[channel][name] = cls
    _ORIGIN[channel].setdefault(name, _origin)
    return cls


def _entry_points() -> list:
    """The group's entry points, of each distribution its first copy on sys.path (as
    ``importlib.metadata.entry_points`` gives them). Only the distributions whose
    entry_points.txt names the group are parsed: half the time of ``entry_points(group=...)``
    over the environment's 200 distributions (14-21 ms against 37-49 ms per process, load 5.7),
    paid by every node process at its first lookup."""
    header = f"[{ENTRY_POINT_GROUP}]"
    found, dists = {}, set()
    for dist in metadata.distributions():
        text = dist.read_text("entry_points.txt")
        if not text or header not in text:
            continue
        name = (dist.metadata["Name"] or "").lower().replace("_", "-")
        if name in dists:
            continue   # a copy further down sys.path (e.g. installed and on PYTHONPATH)
        dists.add(name)
        for ep in dist.entry_points.select(group=ENTRY_POINT_GROUP):
            found.setdefault((ep.name, ep.value), ep)
    return sorted(found.values(), key=lambda ep: ep.name)


def _load_entry_point(ep) -> None:
    dist = getattr(ep, "dist", None)
    where = (f"law plug-in '{ep.name} = {ep.value}' (entry point group {ENTRY_POINT_GROUP}, distribution "
             f"{dist.name + ' ' + dist.version if dist is not None else 'unknown'})")
    try:
        obj = ep.load()
        if isinstance(obj, type):
            if not issubclass(obj, ControlLaw):
                raise TypeError(f"{obj.__name__} is not a subclass of hfv_control.laws.ControlLaw")
            if _REGISTRY.get(getattr(obj, "channel", None), {}).get(getattr(obj, "name", None)) is not obj:
                register_law(obj)
    except Exception as exc:
        raise LawPluginError(f"{where} failed to load: {type(exc).__name__}: {exc}. Fix it, or remove the "
                             f"distribution (python scripts/pip.py uninstall "
                             f"{dist.name if dist is not None else '<name>'})") from exc


def load_plugins() -> None:
    """Import every law plug-in once: the entry points of group ``hfv.laws`` (a module, whose
    ``@register_law`` classes register on import, or one ``module:Class``), then the modules
    named in ``HFV_LAW_MODULES`` (comma-separated). Each law keeps where it came from."""
    global _plugins_loaded, _origin
    if _plugins_loaded:
        return
    _plugins_loaded = True
    try:
        for ep in _entry_points():
            _origin = f"entry point {ep.name} = {ep.value}" + (f" ({ep.dist.name} {ep.dist.version})"
                                                                if getattr(ep, "dist", None) else "")
            _load_entry_point(ep)
        for module in filter(None, (n.strip() for n in os.environ.get(LAW_MODULES_VARIABLE, "").split(","))):
            _origin = f"{LAW_MODULES_VARIABLE} module {module}"
            try:
                importlib.import_module(module)
            except Exception as exc:
                raise LawPluginError(f"{LAW_MODULES_VARIABLE}: module '{module}' failed to import: "
                                     f"{type(exc).__name__}: {exc} (is its folder on PYTHONPATH?)") from exc
    finally:
        _origin = BUILT_IN


def law_origin(channel: str, name: str) -> str:
    """Where a registered law came from: 'built-in', 'entry point ...', 'HFV_LAW_MODULES module ...'."""
    law_class(channel, name)
    return _ORIGIN[channel][name]


def available_laws(channel: str) -> tuple[str, ...]:
    """The laws of ``channel`` (the plug-ins are loaded at the first lookup)."""
    if channel not in CHANNELS:
        raise ValueError(f"unknown channel '{channel}'; known: {', '.join(CHANNELS)}")
    load_plugins()
    return tuple(sorted(_REGISTRY[channel]))


def law_class(channel: str, name: str) -> type:
    laws = available_laws(channel)
    if name not in laws:
        raise ValueError(f"unknown {channel} law '{name}'; available: {', '.join(laws)}")
    return _REGISTRY[channel][name]


def registered_class(channel: str, name: str) -> type:
    """A law registered so far, without loading the plug-ins (the tuned defaults are applied
    to the built-in laws before any plug-in, which may subclass them, is imported)."""
    try:
        return _REGISTRY[channel][name]
    except KeyError:
        raise ValueError(f"unknown {channel} law '{name}'; registered so far: "
                         f"{', '.join(sorted(_REGISTRY.get(channel, {})))}") from None


def make_law(channel: str, name: str, dt: float, **kwargs) -> ControlLaw:
    """Instantiate a registered law; kwargs are params=, limits=, gain_set= and gains."""
    return law_class(channel, name)(dt, **kwargs)
