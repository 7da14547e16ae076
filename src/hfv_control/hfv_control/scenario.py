"""Scenarios: one YAML file fixes a run; this module reads it whole.

The file's parts each have one loader in the package they belong to: the plant's part
(initial trim, rate, duration, sub-steps, uncertainty, limits, sensors) is hfv_plant.scenario's
(``parse_plant_part``, which the plant node uses alone); the laws' part (reference profile,
default laws and their gains, scheduled swaps) is read here, and ``parse_scenario`` joins
the two into a ``Scenario`` (and refuses keys of neither part). Each part has its key table
in its own package, which its loader checks against and takes its defaults from:
hfv_plant.scenario.PLANT_KEYS and ``CONTROL_KEYS`` here (docs/reference/scenario.md is
generated from both).

``load_scenario(path=None)`` reads the file (default: the paper's, hfv_plant's
``scenarios/paper.yaml``) and checks it; every problem is a ``ScenarioError`` (a ValueError)
naming the file and the key.
"""
from __future__ import annotations

from dataclasses import dataclass, field, fields
from pathlib import Path

from hfv_plant.scenario import (DEFAULT_SCENARIO, PLANT_KEYS, UNCERTAINTY_KEYS, Initial, Key, PlantPart,  # noqa: F401
                                ScenarioError, UncertaintySettings, check_keys, parse_plant_part, read_number,
                                read_scenario_file, read_section)

from .laws.base import CHANNELS, law_class

#: Every key of the laws' part of a scenario file, per section (``<channel>``: any channel;
#: ``[i]``: an item of a list), as hfv_plant.scenario.PLANT_KEYS is the plant's part's.
CONTROL_KEYS = {
    "": {"reference": Key("section: the command profile of each channel (required)"),
         "laws": Key("section: the law of each channel (required)"),
         "gains": Key("section: gain overrides, channel -> law -> gain -> value"),
         "swaps": Key("list of scheduled swaps (default none)")},
    "reference": {"<channel>": Key("section: that channel's profile (velocity and altitude both required)")},
    "reference.<channel>": {"order": Key("order of the smooth-step prefilter (>= 2 for velocity, >= 4 for "
                                         "altitude; default the minimum)"),
                            "steps": Key("list of commanded changes (default none: hold the trim)")},
    "reference.<channel>.steps[i]": {"start": Key("when the change starts, s (>= 0; required)"),
                                     "change": Key("the change, ft/s or ft (required)"),
                                     "duration": Key("over how long it is shaped, s (> 0; required)")},
    "laws": {"<channel>": Key("the law's name (hb, tbc or any registered law; velocity and altitude both "
                              "required)")},
    "gains.<channel>.<law>": {"<gain>": Key("any of the law's GAINS (checked by its rule)"),
                              "gain_set": Key("one of the law's named gain sets (e.g. untuned, paper)")},
    "swaps[i]": {"t": Key("sim time of the swap, s (>= 0): the first step with t_k >= t"),
                 "channel": Key("velocity or altitude"),
                 "law": Key("the incoming law")},
}


def _check_channels(d: dict, where: str) -> None:
    """A section keyed by channel (``<channel>`` in CONTROL_KEYS): refuse any other key."""
    unknown = sorted(set(map(str, d)) - set(CHANNELS))
    if unknown:
        raise ScenarioError(f"{where}: unknown key(s) {', '.join(unknown)}; known: {', '.join(CHANNELS)}")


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
    check_keys(d, CONTROL_KEYS, "reference.<channel>", where)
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
        check_keys(s, CONTROL_KEYS, "reference.<channel>.steps[i]", w)
        steps.append(Step(read_number(s, "start", w, nonneg=True), read_number(s, "change", w),
                          read_number(s, "duration", w, positive=True)))
    return ChannelProfile(order, tuple(steps))


def parse_scenario(data, source: str = "<scenario>") -> Scenario:
    """Scenario from the YAML's content (a dict)."""
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: the file must hold a mapping")
    check_keys(data, {"": {**PLANT_KEYS[""], **CONTROL_KEYS[""]}}, "", source)
    plant = parse_plant_part(data, source)
    ref = read_section(data, "reference", source)
    _check_channels(ref, f"{source}: reference")
    reference = ReferenceProfile(_profile(read_section(ref, "velocity", f"{source}: reference"),
                                          f"{source}: reference.velocity", 2),
                                 _profile(read_section(ref, "altitude", f"{source}: reference"),
                                          f"{source}: reference.altitude", 4))
    laws_raw = read_section(data, "laws", source)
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
        if not isinstance(s, dict) or set(s) != set(CONTROL_KEYS["swaps[i]"]):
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
