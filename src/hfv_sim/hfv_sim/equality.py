"""When two flights of one run are the same flight: the one equality rule between engines.

The batched engines and ``simulate()`` evaluate the same equations, but numpy's exp, sin and
arcsin round differently from libm's in the last bit for some inputs (hfv_plant.backend), and
both engines evaluate the uncertainty's sines by angle addition (hfv_plant.uncertainty's
GridFactors formulas, in numpy and in the compiled kernel), which differs from a sine by a
few EPS growing at most linearly over the SPAN steps between two exact evaluations, so the
two flights part at rounding level. Each step can add such a difference, relative
EPS = 2^-52, to the states. In a run that stays bounded the closed loop does not amplify it
exponentially, but the integrating states (the plant's V and h, the laws' integrals and
adaptive estimates) accumulate it, at most linearly: after n steps a state differs by about
n EPS of its size. A score is a function of states, often of a difference of them (an error
RMS of 0.01 ft/s from states near 8000 ft/s), which multiplies the relative difference by the
ratio of the sizes: ``AMPLIFICATION`` bounds that factor. So two numbers of a run flown for
n steps are equal when

    |a - b| <= AMPLIFICATION * n * EPS * max(|a|, |b|, FLOOR)

(NaN equals NaN, inf equals inf of the same sign; texts have the same words and their numbers
equal by the same rule, a departure's verdict quotes states). Measured worst cases, in units of
n EPS: 1.2 (the altitude RMS of a 100 s HB run, 2.6e-12 relative at n = 10^4), 83 (a velocity
RMS of 0.0136 ft/s under sensor noise, 1.1e-11 at 600 steps), 15 (HB's tuned velocity gains,
a total variation, 2e-12 at 600 steps), 12 (a run that departs, 1.3e-12 at 500 steps), 15
(the compiled engine's angle additions against the oracle laws' numpy sines, the final state
of a 10 s run under eq. 60 and per-coefficient draws); 1024
keeps an order of magnitude of margin and is still 2e-9 of the number at 100 s, far below any
difference between two flights that are not the same one (a different draw, gain or law
changes a score in its third digit).

Used by the tests of batch against simulate() (tests/test_batch.py, test_campaign.py) and by
``campaign.py --rerun``.
"""
from __future__ import annotations

import math
import re

EPS = 2.0 ** -52
#: the largest amplification of a per-step rounding difference a compared number may show
AMPLIFICATION = 1024.0
#: magnitudes below this are compared absolutely, at the tolerance times FLOOR
FLOOR = 1e-3

_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?|nan|inf")


def tolerance(steps: int) -> float:
    """The relative tolerance after ``steps`` steps."""
    return AMPLIFICATION * max(int(steps), 1) * EPS


def same(a, b, steps: int) -> bool:
    """a and b equal under the rule (numbers, texts with numbers, lists, tuples, dicts)."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k], steps) for k in a)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(same(x, y, steps) for x, y in zip(a, b))
    if isinstance(a, str) and isinstance(b, str):
        return _NUMBER.split(a) == _NUMBER.split(b) and all(
            same(float(x), float(y), steps) for x, y in zip(_NUMBER.findall(a), _NUMBER.findall(b)))
    if _is_float(a) and _is_float(b):
        a, b = float(a), float(b)
        if math.isnan(a) or math.isnan(b):
            return math.isnan(a) and math.isnan(b)
        if math.isinf(a) or math.isinf(b):
            return a == b
        return abs(a - b) <= tolerance(steps) * max(abs(a), abs(b), FLOOR)
    return a == b


def differences(a: dict, b: dict, steps: int, path: str = "") -> list:
    """The paths of the entries where ``a`` and ``b`` differ under the rule (for messages)."""
    if not (isinstance(a, dict) and isinstance(b, dict)):
        return [] if same(a, b, steps) else [f"{path}: {a!r} vs {b!r}"]
    if a.keys() != b.keys():
        return [f"{path}: keys {sorted(a)} vs {sorted(b)}"]
    return [d for k in a for d in differences(a[k], b[k], steps, f"{path}.{k}" if path else str(k))]


def _is_float(v) -> bool:
    return isinstance(v, float) or (hasattr(v, "dtype") and getattr(v, "shape", None) == () and v.dtype.kind == "f")
