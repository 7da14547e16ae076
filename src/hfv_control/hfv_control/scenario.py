"""Scenarios: one YAML file fixes a run; this module reads it whole.

The file's parts each have one loader in the package they belong to: the plant's part
(initial trim, rate, duration, sub-steps, uncertainty, limits, sensors) is hfv_plant.scenario's
(``parse_plant_part``, which the plant node uses alone); the laws' part (reference profile,
default laws and their gains, scheduled swaps) is read here, and ``parse_scenario`` joins
the two into a ``Scenario`` (and refuses keys of neither part).

``load_scenario(path=None)`` reads the file (default: the paper's, hfv_plant's
``scenarios/paper.yaml``) and checks it; every problem is a ``ScenarioError`` (a ValueError)
naming the file and the key.
"""
from __future__ import annotations

from dataclasses import dataclass, field, fields
from pathlib import Path

from hfv_plant.scenario import (DEFAULT_SCENARIO, PLANT_KEYS, UNCERTAINTY_KEYS, Initial, PlantPart,  # noqa: F401
                                ScenarioError, UncertaintySettings, parse_plant_part, read_number, read_scenario_file,
                                read_section)

from .laws.base import CHANNELS, law_class

#: the keys of a scenario file that are the laws' part (read here)
CONTROL_KEYS = ("reference", "laws", "gains", "swaps")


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


@dataclass(frozen=True, kw_only=True)
class Scenario(PlantPart):
    """A whole scenario: the plant's part (hfv_plant.scenario.PlantPart's fields) and the laws' part."""

    reference: ReferenceProfile
    laws: dict
    #: channel -> law name -> {gain: value} (overrides of the law's defaults)
    gains: dict = field(default_factory=dict)
    swaps: tuple = ()


def _profile(d: dict, where: str, min_order: int) -> ChannelProfile:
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
        unknown = set(s) - {"start", "change", "duration"}
        if unknown:
            raise ScenarioError(f"{w}: unknown key(s) {', '.join(sorted(unknown))}")
        steps.append(Step(read_number(s, "start", w, nonneg=True), read_number(s, "change", w),
                          read_number(s, "duration", w, positive=True)))
    return ChannelProfile(order, tuple(steps))


def parse_scenario(data, source: str = "<scenario>") -> Scenario:
    """Scenario from the YAML's content (a dict)."""
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: the file must hold a mapping")
    known = set(PLANT_KEYS) | set(CONTROL_KEYS)
    unknown = set(data) - known
    if unknown:
        raise ScenarioError(f"{source}: unknown key(s) {', '.join(sorted(unknown))}; known: {', '.join(sorted(known))}")
    plant = parse_plant_part(data, source)
    ref = read_section(data, "reference", source)
    reference = ReferenceProfile(_profile(read_section(ref, "velocity", f"{source}: reference"),
                                          f"{source}: reference.velocity", 2),
                                 _profile(read_section(ref, "altitude", f"{source}: reference"),
                                          f"{source}: reference.altitude", 4))
    laws_raw = read_section(data, "laws", source)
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
    gains_raw = read_section(data, "gains", source, required=False)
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
        if not isinstance(s, dict) or set(s) != {"t", "channel", "law"}:
            raise ScenarioError(f"{w}: must be a mapping with exactly t, channel, law")
        if not isinstance(s["law"], str):
            raise ScenarioError(f"{w}: law must name a law, got {s['law']!r}")
        if s["channel"] not in CHANNELS:
            raise ScenarioError(f"{w}: channel must be one of {', '.join(CHANNELS)}, got {s['channel']!r}")
        try:
            law_class(s["channel"], s["law"])
        except ValueError as exc:
            raise ScenarioError(f"{w}: {exc}") from None
        swaps.append(Swap(read_number(s, "t", w, nonneg=True), s["channel"], s["law"]))
    return Scenario(**{f.name: getattr(plant, f.name) for f in fields(plant)}, reference=reference, laws=laws,
                    gains=gains, swaps=tuple(sorted(swaps, key=lambda s: s.t)))


def load_scenario(path: str | Path | None = None) -> Scenario:
    """Read and check a scenario file (default: the paper's)."""
    return parse_scenario(*read_scenario_file(path))
