"""The oracle versions of HB and TBC: ``hb_oracle``, ``tbc_oracle`` (both channels).

The same laws, with the same gains (the tuned defaults, gain sets included), whose nominal
model is replaced by the plant's true, time-varying one (gain ``model: true``, hb.ModelChoice):
a law's gap to its oracle is what its model error costs; the oracle's own departures are the
law structure's limit. Registered after the tuned defaults are applied, so they inherit them, and before any
plug-in is loaded (a plug-in that fails must fail at its first lookup, where the callers
report it, not at this package's import).
"""
from __future__ import annotations

import dataclasses

from .base import CHANNELS, register_law, registered_class

#: the laws that get an oracle version, and the suffix of its name
BASES = ("hb", "tbc")
SUFFIX = "_oracle"


def register_oracles() -> None:
    for channel in CHANNELS:
        for name in BASES:
            cls = registered_class(channel, name)   # built-in: no plug-in loading at import
            gains = {**cls.GAINS, "model": dataclasses.replace(cls.GAINS["model"], default="true")}
            register_law(type(f"{cls.__name__}Oracle", (cls,), {
                "name": name + SUFFIX, "GAINS": gains, "__module__": __name__,
                "__doc__": f"{cls.__name__} with the plant's true model (model: true; module docstring)."}))
