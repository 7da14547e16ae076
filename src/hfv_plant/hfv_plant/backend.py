"""The two math namespaces the model and the laws are written against: one source, two speeds.

The equations (model.py, hfv_control's nominal model, FWNN and laws) use only arithmetic
and the functions below, so the same code runs on Python floats (``SCALAR``: ``math`` and
plain conditionals, the fast path of the plant and controller nodes, ~6x faster than
numpy at one run) and on numpy arrays of shape (B,), one entry per run (``NUMPY``: the
batched engine, hfv_sim.batch). Branches of the equations are written as ``where``;
choices that change the structure of a law (a boolean gain, tau_cross = 0) stay Python
branches and must be the same for every run of a batch (``uniform``).

numpy's exp and arcsin differ from libm's in the last bit for a few per cent of inputs
(measured on this machine, numpy 2.4 with AVX-512), so the two backends agree to rounding,
not bit for bit.
"""
from __future__ import annotations

import math
import operator
from types import SimpleNamespace

import numpy as np


def _where(cond, a, b):
    return a if cond else b


def _clip(x, lo, hi):
    return hi if x > hi else lo if x < lo else x


def _uniform_array(mask) -> bool:
    """True if every entry is True, False if none is; a mixed mask is an error."""
    mask = np.asarray(mask, dtype=bool)
    if mask.all():
        return True
    if not mask.any():
        return False
    raise ValueError("a structural choice (boolean gain, tau_cross = 0) differs between runs of one batch; "
                     "group the runs by it")


SCALAR = SimpleNamespace(
    name="scalar", sin=math.sin, cos=math.cos, exp=math.exp, sqrt=math.sqrt, asin=math.asin,
    where=_where, clip=_clip, isnan=math.isnan, not_=operator.not_, minimum=min, any=bool,
    uniform=bool,
)

NUMPY = SimpleNamespace(
    name="numpy", sin=np.sin, cos=np.cos, exp=np.exp, sqrt=np.sqrt, asin=np.arcsin,
    where=np.where, clip=lambda x, lo, hi: np.minimum(np.maximum(x, lo), hi), isnan=np.isnan,
    not_=np.logical_not,
    minimum=lambda xs: np.minimum.reduce(xs), any=lambda m: bool(np.any(m)), uniform=_uniform_array,
)
