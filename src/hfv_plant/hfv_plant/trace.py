"""Record the scalar equations as straight-line Python source: the compiled engine's input.

The model, the laws and the loop's rules are written once against a math namespace
(hfv_plant.backend). Run on ``Sym`` values with the namespace ``TRACE``, the very same code
records each operation it performs, in order, as one line of Python on floats (``Tape``):
what one run's step computes, with no object, dict or call left. hfv_sim.kernel wraps
those lines in a loop over runs and steps and compiles it with numba, whose float arithmetic
and libm calls (exp, sin, asin...) are the scalar path's, operation for operation.

What cannot be recorded stops the trace with ``Untraceable`` (the law then flies on the
numpy engine): a Python branch on a value (``if x > 0``, ``max(x, y)``), a conversion to a
float (``math.exp(x)``, ``float(x)``) or a numpy function other than the element-wise ones
below. ``where`` evaluates both branches (numba's error model is numpy's: x / 0 is inf, not
an exception) and picks one, as the scalar conditional picks its branch's value.
"""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np


class Untraceable(Exception):
    """The code did something a straight-line trace cannot hold (see the module docstring)."""


def _literal(v) -> str:
    if isinstance(v, (bool, np.bool_)):
        return "True" if v else "False"
    if isinstance(v, (int, np.integer)):
        return repr(int(v))
    if isinstance(v, (float, np.floating)):
        v = float(v)
        if math.isnan(v):
            return "math.nan"
        if math.isinf(v):
            return "math.inf" if v > 0 else "-math.inf"
        return repr(v)
    raise Untraceable(f"a constant of type {type(v).__name__} in the equations")


class Tape:
    """The recorded lines, in order; ``value(name)`` makes an input.

    An expression recorded before is not recorded again: its earlier value is the same
    number (every recorded expression is a pure function of names assigned once), so the
    source is shorter (numba's compile time grows with it) and a call whose arguments repeat
    an earlier one's reads the same variables (``kernel`` memoises its calls on them)."""

    def __init__(self, prefix: str = "v"):
        self.lines: list = []
        self.prefix = prefix
        self.count = 0
        self.seen: dict = {}

    def value(self, name: str) -> "Sym":
        return Sym(self, name)

    def emit(self, expr: str) -> "Sym":
        name = self.seen.get(expr)
        if name is None:
            name = f"{self.prefix}{self.count}"
            self.count += 1
            self.lines.append(f"{name} = {expr}")
            self.seen[expr] = name
        return Sym(self, name)

    def call(self, fn: str, args, n: int) -> tuple:
        """``n`` values returned by the compiled function ``fn`` called on ``args``."""
        outs = [f"{self.prefix}{self.count + i}" for i in range(n)]
        self.count += n
        self.lines.append(f"{', '.join(outs)}, = {fn}({', '.join(self.ref(a) for a in args)})")
        return tuple(Sym(self, name) for name in outs)

    def ref(self, v) -> str:
        """The source of an operand: a Sym's name or a constant's literal."""
        if isinstance(v, Sym):
            return v.name
        if isinstance(v, np.ndarray) and v.ndim == 0:
            v = v[()]
        return _literal(v)


_BINARY = {"add": "+", "sub": "-", "mul": "*", "truediv": "/", "pow": "**",
           "lt": "<", "le": "<=", "gt": ">", "ge": ">=", "eq": "==", "ne": "!="}


def _binary(op: str, reflected: bool = False):
    sym = _BINARY[op]

    def method(self, other):
        if isinstance(other, np.ndarray) and other.ndim > 0:
            return NotImplemented
        a, b = (other, self) if reflected else (self, other)
        t = self.tape
        return t.emit(f"({t.ref(a)} {sym} {t.ref(b)})")
    return method


#: numpy ufuncs the traced code may call, as Python expressions of their operands
_UFUNCS = {
    "add": "({0} + {1})", "subtract": "({0} - {1})", "multiply": "({0} * {1})", "divide": "({0} / {1})",
    "true_divide": "({0} / {1})", "power": "({0} ** {1})", "negative": "(-{0})", "absolute": "abs({0})",
    "less": "({0} < {1})", "less_equal": "({0} <= {1})", "greater": "({0} > {1})",
    "greater_equal": "({0} >= {1})", "equal": "({0} == {1})", "not_equal": "({0} != {1})",
    "exp": "math.exp({0})", "sin": "math.sin({0})", "cos": "math.cos({0})", "sqrt": "math.sqrt({0})",
    "arcsin": "math.asin({0})", "tan": "math.tan({0})", "isnan": "math.isnan({0})",
    "isfinite": "math.isfinite({0})", "logical_not": "(not {0})", "logical_and": "({0} and {1})",
    "logical_or": "({0} or {1})", "bitwise_and": "({0} and {1})", "bitwise_or": "({0} or {1})",
    "invert": "(not {0})",
    # numpy's minimum and maximum propagate NaN (Python's min and max do not)
    "minimum": "_npmin({0}, {1})", "maximum": "_npmax({0}, {1})",
}


class Sym:
    """One float (or bool) of the traced run: its name in the recorded source."""

    __slots__ = ("tape", "name")
    __array_priority__ = 1000   # numpy scalars defer to Sym's operators

    def __init__(self, tape: Tape, name: str):
        self.tape, self.name = tape, name

    __add__, __radd__ = _binary("add"), _binary("add", True)
    __sub__, __rsub__ = _binary("sub"), _binary("sub", True)
    __mul__, __rmul__ = _binary("mul"), _binary("mul", True)
    __truediv__, __rtruediv__ = _binary("truediv"), _binary("truediv", True)
    __pow__, __rpow__ = _binary("pow"), _binary("pow", True)
    __lt__, __le__, __gt__, __ge__ = _binary("lt"), _binary("le"), _binary("gt"), _binary("ge")
    __eq__, __ne__ = _binary("eq"), _binary("ne")
    __hash__ = None

    def __neg__(self):
        return self.tape.emit(f"(-{self.name})")

    def __pos__(self):
        return self

    def __abs__(self):
        return self.tape.emit(f"abs({self.name})")

    def __and__(self, other):
        return self.tape.emit(f"({self.name} and {self.tape.ref(other)})")

    __rand__ = __and__

    def __or__(self, other):
        return self.tape.emit(f"({self.name} or {self.tape.ref(other)})")

    __ror__ = __or__

    def __invert__(self):   # on the bools of the numpy-path rules (~np.isfinite(s))
        return self.tape.emit(f"(not {self.name})")

    def __bool__(self):
        raise Untraceable("a Python branch on a value of the run (use the namespace's where)")

    def __float__(self):
        raise Untraceable("a value of the run converted to a float (math.* or float() instead of the namespace)")

    __int__ = __index__ = __float__

    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        form = _UFUNCS.get(ufunc.__name__)
        if method != "__call__" or form is None or kwargs:
            raise Untraceable(f"numpy's {ufunc.__name__}")
        tape = next(v.tape for v in inputs if isinstance(v, Sym))
        if any(isinstance(v, np.ndarray) and v.ndim > 0 for v in inputs):
            raise Untraceable(f"numpy's {ufunc.__name__} on an array")
        return tape.emit(form.format(*[tape.ref(v) for v in inputs]))

    def __array_function__(self, func, types, args, kwargs):
        if func is np.where and len(args) == 3 and not kwargs:
            return where(*args)
        raise Untraceable(f"numpy's {func.__name__}")


def _tape_of(*vs):
    return next((v.tape for v in vs if isinstance(v, Sym)), None)


def where(cond, a, b):
    tape = _tape_of(cond, a, b)
    if tape is None:
        return np.where(cond, a, b)[()]
    return tape.emit(f"({tape.ref(a)} if {tape.ref(cond)} else {tape.ref(b)})")


def _call(fn: str, const):
    def f(x):
        if not isinstance(x, Sym):
            return const(x)
        return x.tape.emit(f"{fn}({x.name})")
    return f


def _clip(x, lo, hi):   # SCALAR's: hi if x > hi else lo if x < lo else x
    return where(x > hi, hi, where(x < lo, lo, x))


def _minimum(xs):
    """SCALAR's min(xs): the first of the smallest, comparisons left to right."""
    m = xs[0]
    for v in xs[1:]:
        m = where(v < m, v, m)
    return m


#: the namespace of a traced law or model (hfv_plant.backend's functions, recorded). ``any``
#: answers True ("maybe"): the code it guards must be a shortcut that gives the same result either
#: way (hb._seeded); a takeover or any other state change under it is recorded into every step
#: (a law's first step: xp.where on isnan, docs/tutorials/own-law.md)
TRACE = SimpleNamespace(
    name="trace", sin=_call("math.sin", math.sin), cos=_call("math.cos", math.cos),
    exp=_call("math.exp", math.exp), sqrt=_call("math.sqrt", math.sqrt), asin=_call("math.asin", math.asin),
    where=where, clip=_clip, isnan=_call("math.isnan", math.isnan), not_=_call("not ", lambda v: not v),
    minimum=_minimum, any=lambda mask: True, uniform=bool,
)

#: the helpers the recorded source calls (numpy's NaN-propagating minimum and maximum)
PRELUDE = '''
@numba.njit(inline="always")
def _npmin(a, b):
    return a + b if a != a or b != b else (a if a <= b else b)


@numba.njit(inline="always")
def _npmax(a, b):
    return a + b if a != a or b != b else (a if a >= b else b)
'''
