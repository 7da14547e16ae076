"""Fuzzy wavelet neural network of eqs. 10-11, with fixed centres and dilations.

psi_j(l) = prod_i g_ji(l_i) * phi_j / sum_k phi_k, with the Mexican-hat wavelet
g_ji = 1 - b_ji^2 (l_i - c_ji)^2 and the Gaussian firing strength
phi_j = prod_i exp(-b_ji^2 (l_i - c_ji)^2). HB learns only one scalar, the estimate of
||W*||^2, so the control step needs only psi' psi.

Choice of centres and dilations (ours; the paper gives only the input ranges and N = 10):

* every input is scaled affinely from its physical range [lo, hi] to [-1, 1], and clipped
  there, so psi stays bounded whatever the state does (outside the range the nearest rule
  would dominate and its wavelet factor grows without bound);
* the N centres are a Latin-hypercube lattice: along every input the N values are the
  evenly spaced points -1 + 2 j/(N-1), and input i takes them in the order
  (j * p_i) mod N with p_i = 1, 3, 7, 9, ... (coprime with N), so each input's projection is
  evenly covered and, for n > 1, the rules are spread over the cube instead of lying on its
  diagonal; for n = 1 this is the plain even grid;
* other layouts (``centre_layout``, the HB laws' ``centres`` option): ``halton``, the first N
  points of the Halton sequence (bases 2, 3, 5, ...: radical inverses of 1..N) mapped to
  [-1, 1]^n, low-discrepancy for any N; ``random``, N points drawn uniformly in [-1, 1]^n
  from numpy's default_rng(seed) (the ``centre_seed`` option);
* one dilation b for all rules and inputs, set from the median nearest-neighbour distance d
  between centres (scaled units) by b^2 (d/2)^2 = ln 2: half-way between two neighbouring
  rules each fires at half its peak, so neighbouring rules overlap (N = 10: b = 7.49 for
  n = 1, d = 2/9; b = 2.26 for the 3-input lattice).

The normalised firing strengths are computed from exponents shifted by their minimum (a
log-sum-exp guard), so no input underflows all rules to 0/0.

``scale`` and ``psi_sq`` are array-generic (``xp``, hfv_plant.backend): the batched engine
evaluates them on (B,) arrays of inputs, one entry per run.
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from hfv_plant.backend import SCALAR

# multipliers coprime with 10 (N = 10): 1, 3, 7, 9; more inputs are not needed here
_LATTICE = (1, 3, 7, 9, 11, 13, 17, 19)
#: centre layouts of ``centre_layout`` (the first one is the default)
LAYOUTS = ("lattice", "halton", "random")
_PRIMES = (2, 3, 5, 7, 11, 13, 17, 19)


def lattice_centres(N: int, n: int) -> np.ndarray:
    """(N, n) centres in [-1, 1]^n: the Latin-hypercube lattice described above."""
    if N < 2:
        raise ValueError(f"FWNN needs N >= 2 rules, got {N}")
    grid = np.linspace(-1.0, 1.0, N)
    mult = [p for p in _LATTICE if math.gcd(p, N) == 1][:n]
    if len(mult) < n:
        raise ValueError(f"no lattice for n = {n} inputs with N = {N} rules")
    return np.array([[grid[(j * p) % N] for p in mult] for j in range(N)])


def _radical_inverse(j: int, base: int) -> float:
    """j's digits in ``base`` mirrored about the point: the Halton sequence's coordinate."""
    x, f = 0.0, 1.0 / base
    while j:
        j, d = divmod(j, base)
        x += d * f
        f /= base
    return x


def centre_layout(layout: str, N: int, n: int, seed: int = 0) -> np.ndarray:
    """(N, n) centres in [-1, 1]^n of a named layout (LAYOUTS; see the module docstring)."""
    if layout == "lattice":
        return lattice_centres(N, n)
    if N < 2:
        raise ValueError(f"FWNN needs N >= 2 rules, got {N}")
    if layout == "halton":
        if n > len(_PRIMES):
            raise ValueError(f"no Halton layout for n = {n} inputs (at most {len(_PRIMES)})")
        return np.array([[2.0 * _radical_inverse(j, b) - 1.0 for b in _PRIMES[:n]] for j in range(1, N + 1)])
    if layout == "random":
        return np.random.default_rng(seed).uniform(-1.0, 1.0, (N, n))
    raise ValueError(f"unknown FWNN centre layout {layout!r}; allowed: {', '.join(LAYOUTS)}")


def overlap_dilation(centres: np.ndarray) -> float:
    """b with b^2 (d/2)^2 = ln 2, d the median nearest-neighbour distance of the centres."""
    diff = centres[:, None, :] - centres[None, :, :]
    dist = np.sqrt((diff ** 2).sum(axis=2))
    np.fill_diagonal(dist, np.inf)
    d = float(np.median(dist.min(axis=1)))
    return 2.0 * math.sqrt(math.log(2.0)) / d


class FWNN:
    """Fixed-structure FWNN over a box of physical input ranges.

    ``ranges``: sequence of (lo, hi) per input. ``psi(l)`` returns the basis vector (numpy),
    ``psi_sq(l)`` the scalar psi' psi through a pure-Python fast path (the hot path).
    """

    def __init__(self, ranges: Sequence[tuple[float, float]], N: int = 10,
                 centres: np.ndarray | None = None, dilation: float | None = None, xp=SCALAR):
        self.xp = xp
        try:
            ranges = [(float(lo), float(hi)) for lo, hi in ranges]
        except (TypeError, ValueError):
            raise ValueError(f"FWNN input ranges must be (lo, hi) pairs of numbers, got {ranges!r}") from None
        if not ranges:
            raise ValueError("FWNN needs at least one input range")
        if isinstance(N, bool) or not isinstance(N, int):
            raise ValueError(f"FWNN number of rules N must be an integer, got {N!r}")
        for lo, hi in ranges:
            if not (math.isfinite(lo) and math.isfinite(hi) and hi > lo):
                raise ValueError(f"FWNN input range must be finite with hi > lo, got ({lo}, {hi})")
        self.n = len(ranges)
        self.N = N
        self.ranges = tuple(ranges)
        self.centres = lattice_centres(self.N, self.n) if centres is None else np.asarray(centres, float)
        if self.centres.shape != (self.N, self.n):
            raise ValueError(f"centres must have shape ({self.N}, {self.n}), got {self.centres.shape}")
        b = overlap_dilation(self.centres) if dilation is None else float(dilation)
        if not (math.isfinite(b) and b > 0):
            raise ValueError(f"FWNN dilation must be positive, got {b}")
        self.dilation = b
        self.dilations = np.full((self.N, self.n), b)
        self._mid = tuple(0.5 * (lo + hi) for lo, hi in ranges)
        self._half = tuple(0.5 * (hi - lo) for lo, hi in ranges)
        self._b2 = b * b
        self._c = tuple(tuple(float(v) for v in row) for row in self.centres)
        self._cT = tuple(tuple(float(self.centres[j, i]) for j in range(self.N)) for i in range(self.n))

    def scale(self, l: Sequence[float]) -> tuple:
        """Inputs mapped to [-1, 1] and clipped."""
        clip = self.xp.clip
        return tuple([clip((v - m) / s, -1.0, 1.0) for v, m, s in zip(l, self._mid, self._half)])

    def psi(self, l: Sequence[float]) -> np.ndarray:
        """The basis vector of eq. 11 (explicit numpy form, the reference implementation)."""
        z = np.asarray(self.scale(l))
        u = self.dilations ** 2 * (z[None, :] - self.centres) ** 2     # (N, n)
        g = np.prod(1.0 - u, axis=1)                                   # wavelet factors
        e = u.sum(axis=1)
        phi = np.exp(-(e - e.min()))                                   # shifted firing strengths
        return g * phi / phi.sum()

    def psi_sq(self, l: Sequence[float]) -> float:
        """psi' psi, pure Python on floats (faster than numpy on these small sizes), or
        elementwise on (B,) arrays with the numpy backend."""
        b2 = self._b2
        exp, minimum = self.xp.exp, self.xp.minimum
        if self.n == 1:
            z = self.scale(l)[0]
            us = [b2 * (z - c) * (z - c) for c in self._cT[0]]
            emin = minimum(us)
            num = den = 0.0
            for u in us:
                f = exp(emin - u)
                den += f
                gf = (1.0 - u) * f
                num += gf * gf
            return num / (den * den)
        z = self.scale(l)
        es, gs = [], []
        if self.n == 3:   # the altitude laws' inputs, unrolled (the same operations in the same order)
            z0, z1, z2 = z
            for c0, c1, c2 in self._c:
                u0, u1, u2 = b2 * (z0 - c0) * (z0 - c0), b2 * (z1 - c1) * (z1 - c1), b2 * (z2 - c2) * (z2 - c2)
                es.append(u0 + u1 + u2)
                gs.append((1.0 - u0) * (1.0 - u1) * (1.0 - u2))
        else:
            for row in self._c:
                e, g = 0.0, 1.0
                for zi, ci in zip(z, row):
                    u = b2 * (zi - ci) * (zi - ci)
                    e += u
                    g *= 1.0 - u
                es.append(e)
                gs.append(g)
        emin = minimum(es)
        num = den = 0.0
        for e, g in zip(es, gs):
            f = exp(emin - e)
            den += f
            gf = g * f
            num += gf * gf
        return num / (den * den)


class ConventionalFWNN:
    """The conventional adaptive FWNN that the paper's claim 2 compares against.

    Output y = W' psi(l; c, b), with W (N), c (N x n) and b (N x n) all adapted online by the
    Taylor-linearised gradient laws of the FWNN literature (e.g. Lin's adaptive FWNN
    controllers): with the error signal s and the Jacobians A = dpsi/dc, B = dpsi/db,
        W_dot = gW * (psi - A c - B b) s,   c_dot = gc * A' W s,   b_dot = gb * B' W s,
    integrated with explicit Euler per control step. Used by benchmarks/control_step.py; the
    Jacobians are exact (tests compare them with finite differences).
    """

    def __init__(self, net: FWNN, gain_W: float = 1.0, gain_c: float = 0.01, gain_b: float = 0.01):
        self.net = net
        self.W = np.zeros(net.N)
        self.c = net.centres.copy()
        self.b = net.dilations.copy()
        self.gW, self.gc, self.gb = float(gain_W), float(gain_c), float(gain_b)

    def evaluate(self, l: Sequence[float]):
        """(psi, dpsi/dc, dpsi/db) at the current c, b; Jacobians of shape (N, N, n)."""
        z = np.asarray(self.net.scale(l))
        d = z[None, :] - self.c                 # (N, n)
        b2 = self.b ** 2
        u = b2 * d * d
        one_u = 1.0 - u
        g = np.prod(one_u, axis=1)
        e = u.sum(axis=1)
        phi = np.exp(-(e - e.min()))
        S = phi.sum()
        nphi = phi / S
        psi = g * nphi
        # du/dc = -2 b^2 d, du/db = 2 b d^2
        du_dc = -2.0 * b2 * d
        du_db = 2.0 * self.b * d * d
        # product of the wavelet factors over the *other* inputs (prefix x suffix products)
        ones = np.ones((one_u.shape[0], 1))
        pre = np.cumprod(np.hstack([ones, one_u[:, :-1]]), axis=1)
        suf = np.cumprod(np.hstack([ones, one_u[:, :0:-1]]), axis=1)[:, ::-1]
        g_over = pre * suf
        # own-rule derivative of g_j: -g_j/(1-u_ji) du_ji; of phi_j/S: -(nphi_j - nphi_j^2) du_ji
        # cross-rule (k != j) derivative of phi_j/S: + nphi_j nphi_k du_ki
        N, n = self.c.shape
        A = np.empty((N, N, n))
        B = np.empty((N, N, n))
        for du, J in ((du_dc, A), (du_db, B)):
            cross = (psi[:, None, None] * nphi[None, :, None]) * du[None, :, :]
            J[:] = cross
            own = (-g_over * nphi[:, None] - psi[:, None] * (1.0 - nphi[:, None])) * du
            idx = np.arange(N)
            J[idx, idx, :] = own
        return psi, A, B

    def output(self, l: Sequence[float]) -> float:
        psi, _, _ = self.evaluate(l)
        return float(self.W @ psi)

    def step(self, l: Sequence[float], s: float, dt: float) -> float:
        """One control step: the output y = W' psi, then the Euler update of W, c, b."""
        psi, A, B = self.evaluate(l)
        y = float(self.W @ psi)
        N, n = self.c.shape
        Af = A.reshape(N, N * n)
        Bf = B.reshape(N, N * n)
        cf = self.c.reshape(-1)
        bf = self.b.reshape(-1)
        Ws = self.W * s
        self.W = self.W + dt * self.gW * (psi - Af @ cf - Bf @ bf) * s
        self.c = (cf + dt * self.gc * (Af.T @ Ws)).reshape(N, n)
        self.b = (bf + dt * self.gb * (Bf.T @ Ws)).reshape(N, n)
        return y
