"""Control laws: the shared interface and registry (base), HB (hb), TBC (tbc), the oracle bound (bound)
and this project's hb_robust (hb_robust).

At the first lookup of a law the plug-ins are loaded (``base.load_plugins``): the entry
points of group ``hfv.laws`` of every installed distribution, then the modules named in the
environment variable HFV_LAW_MODULES (comma-separated importable names: quick experiments,
e.g. a test's law that emits NaN on purpose). So every process that looks a law up (the
nodes of a graph, the simulator, the batch engine, Dask workers) knows the same laws. The
tuned defaults are applied before: a plug-in subclassing a built-in law inherits its tuned
gains.
"""
from .base import (CHANNELS, DIAGNOSTICS, ENTRY_POINT_GROUP, LAW_MODULES_VARIABLE, Command, ControlLaw, Gain,
                   LawPluginError, PlantState, ReferenceSample, available_laws, law_class, law_origin, load_plugins,
                   make_law, register_law)
from . import bound, hb, tbc  # noqa: F401  (registers the laws)
from .hb_robust import register_robust
from .oracle import register_oracles
from .tuned import apply_tuned

apply_tuned()   # the tuning protocol's winners become the defaults (laws/tuned_gains.yaml)
register_robust()   # hb_robust: HB's altitude law (tuned gains) with k from the ratio margin screen
register_oracles()   # hb_oracle, tbc_oracle: the same laws and gains on the plant's true model

__all__ = ["CHANNELS", "DIAGNOSTICS", "ENTRY_POINT_GROUP", "LAW_MODULES_VARIABLE", "Command", "ControlLaw", "Gain",
           "LawPluginError", "PlantState", "ReferenceSample", "available_laws", "law_class", "law_origin",
           "load_plugins", "make_law", "register_law"]
