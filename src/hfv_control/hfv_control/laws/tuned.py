"""The tuned defaults: the common tuning protocol's winners (tuned_gains.yaml) as the laws' defaults.

``python scripts/tune.py`` (hfv_campaign.tune) writes ``tuned_gains.yaml``; ``apply_tuned``
(called once by the package, after the laws register) makes its gains the defaults of the
laws it names, and keeps the hand-set defaults those gains replace as the gain set
``untuned`` (the paper's gains stay in their own gain sets). No file, or a law it does not
name: the law's defaults are its own.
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


def apply_tuned(path: Path = TUNED_FILE) -> None:
    for (channel, law), gains in read_tuned(path).items():
        cls = registered_class(channel, law)
        unknown = sorted(set(gains) - set(cls.GAINS))
        if unknown:
            raise ValueError(f"{path}: {channel} law '{law}' has no gain '{unknown[0]}'")
        untuned = {k: cls.GAINS[k].default for k in gains}
        cls.GAINS = {k: dataclasses.replace(g, default=cls.GAINS[k].validate(law, k, gains[k])) if k in gains else g
                     for k, g in cls.GAINS.items()}
        cls.GAIN_SETS = {**cls.GAIN_SETS, UNTUNED: untuned}


def untuned_gains(channel: str, law: str) -> dict:
    """The law's hand-set defaults (before tuning), every gain."""
    cls = law_class(channel, law)
    return {k: g.default for k, g in cls.GAINS.items()} | dict(cls.GAIN_SETS.get(UNTUNED, {}))
