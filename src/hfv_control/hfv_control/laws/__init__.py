"""Control laws: the shared interface and registry (base), HB (hb), TBC (tbc) and the oracle bound (bound).

Further law modules named in the environment variable HFV_LAW_MODULES (comma-separated
importable module names) are imported here too, so every process of a graph (and the
simulator) knows the same laws: e.g. a test's law that emits NaN on purpose.
"""
import importlib
import os

from .base import (CHANNELS, DIAGNOSTICS, Command, ControlLaw, Gain, PlantState, ReferenceSample,
                   available_laws, law_class, make_law, register_law)
from . import bound, hb, tbc  # noqa: F401  (registers the laws)
from .oracle import register_oracles
from .tuned import apply_tuned

apply_tuned()   # the tuning protocol's winners become the defaults (laws/tuned_gains.yaml)
register_oracles()   # hb_oracle, tbc_oracle: the same laws and gains on the plant's true model

#: environment variable naming extra law modules to import (see the module docstring)
LAW_MODULES_VARIABLE = "HFV_LAW_MODULES"
for _name in filter(None, (n.strip() for n in os.environ.get(LAW_MODULES_VARIABLE, "").split(","))):
    importlib.import_module(_name)

__all__ = ["CHANNELS", "DIAGNOSTICS", "Command", "ControlLaw", "Gain", "PlantState", "ReferenceSample",
           "available_laws", "law_class", "make_law", "register_law"]
