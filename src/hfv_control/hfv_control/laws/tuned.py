"""The tuned defaults: the common tuning protocol's winners (tuned_gains.yaml) as the laws' defaults.

``python scripts/tune.py`` (hfv_campaign.tune) writes ``tuned_gains.yaml``; ``apply_tuned``
(called once by the package, after the laws register) makes its gains the defaults of the
laws it names, and keeps the hand-set defaults those gains replace as the gain set
``untuned`` (the paper's gains stay in their own gain sets), and registers the file's other
named gain sets (``gain_sets``: the winners a later run of the protocol replaced, e.g.
``tuned_2026_12_16``). No file, or a law it does not name: the law's defaults are its own.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import yaml

from .base import law_class, registered_class

TUNED_FILE = Path(__file__).with_name("tuned_gains.yaml")
UNTUNED = "untuned"


def read_tuned(path: Path = TUNED_FILE) -> dict:
    """{(channel, law): {gain: value}} of the file ({} if there is none)."""
    if not Path(path).is_file():
        return {}
    doc = yaml.safe_load(Path(path).read_text()) or {}
    return {(ch, law): dict(entry["gains"]) for law, chans in (doc.get("laws") or {}).items()
            for ch, entry in chans.items()}


def read_gain_sets(path: Path = TUNED_FILE) -> dict:
    """{name: {(channel, law): {gain: value}}} of the file's named gain sets ({} if none)."""
    if not Path(path).is_file():
        return {}
    doc = yaml.safe_load(Path(path).read_text()) or {}
    return {name: {(ch, law): dict(gains) for law, chans in laws.items() for ch, gains in chans.items()
                   if ch in ("velocity", "altitude")}
            for name, laws in (doc.get("gain_sets") or {}).items()}


def _checked(path, cls, channel: str, law: str, gains: dict) -> dict:
    unknown = sorted(set(gains) - set(cls.GAINS))
    if unknown:
        raise ValueError(f"{path}: {channel} law '{law}' has no gain '{unknown[0]}'")
    return {k: cls.GAINS[k].validate(law, k, v) for k, v in gains.items()}


def apply_tuned(path: Path = TUNED_FILE) -> None:
    for (channel, law), gains in read_tuned(path).items():
        cls = registered_class(channel, law)
        gains = _checked(path, cls, channel, law, gains)
        untuned = {k: cls.GAINS[k].default for k in gains}
        cls.GAINS = {k: dataclasses.replace(g, default=gains[k]) if k in gains else g for k, g in cls.GAINS.items()}
        cls.GAIN_SETS = {**cls.GAIN_SETS, UNTUNED: untuned}
    for name, sets in read_gain_sets(path).items():
        for (channel, law), gains in sets.items():
            cls = registered_class(channel, law)
            cls.GAIN_SETS = {**cls.GAIN_SETS, name: _checked(path, cls, channel, law, gains)}


def untuned_gains(channel: str, law: str) -> dict:
    """The law's hand-set defaults (before tuning), every gain."""
    cls = law_class(channel, law)
    return {k: g.default for k, g in cls.GAINS.items()} | dict(cls.GAIN_SETS.get(UNTUNED, {}))
