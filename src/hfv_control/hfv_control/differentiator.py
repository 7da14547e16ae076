"""Derivatives of a sampled signal: a linear discrete high-gain observer (HGO).

HB's xi2 = e_h'' (and the jerk terms of gamma_d) need derivatives no sensor gives. The
estimator here models the signal as a chain of ``order`` integrators (its value and
order - 1 derivatives; the highest one held constant over a step), discretised exactly,
and corrects the prediction with each new sample ("current" form: the estimate at step k
already uses the sample of step k, no added delay):

    prior_k = Phi @ post_{k-1},   post_k = prior_k + L (y_k - prior_k[0]),
    Phi_ij = dt^(j-i) / (j-i)!  (j >= i),

with L placing every eigenvalue of the error map (I - L C) Phi at z = exp(-omega dt): the
sampled image of an observer with all poles at s = -omega (Ackermann on (Phi, C Phi)).

Why this one, and not a derivative filter or Levant's robust exact differentiator:
* it is linear and time-invariant, so the sampled closed loop's modes on the flexible plant
  (``hfv_sim.stability``, which linearises the loop through the laws' STATE attributes)
  include the estimator's states exactly; a sliding-mode differentiator has no linearisation
  (sign functions) and chatters at the sampling rate under noise and sampling;
* it is exact, after its transient, for every sampled polynomial of degree < order (a
  derivative filter omega s/(s + omega) lags a ramp by 1/omega for ever);
* one parameter, omega, trades lag against noise: the derivative-j estimate's error on a
  smooth signal scales as (w/omega)^(order-j) at frequency w, its noise gain as omega^j;
  ``noise_gain`` gives the latter exactly (discrete Lyapunov sum), docs/sensors.md the choice.

``Notch`` removes one bending mode from a measured signal before it is differentiated.
Arithmetic is array-generic: the state is a tuple of floats or of numpy arrays of one shape.
"""
from __future__ import annotations

import math

import numpy as np


class Differentiator:
    """Discrete HGO of ``order`` states (value, 1st, ..., (order-1)th derivative) at step ``dt``."""

    def __init__(self, order: int, omega: float, dt: float):
        if isinstance(order, bool) or not isinstance(order, int) or not 2 <= order <= 5:
            raise ValueError(f"Differentiator: order must be an integer in 2..5, got {order!r}")
        for name, v in (("omega", omega), ("dt", dt)):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v > 0):
                raise ValueError(f"Differentiator: {name} must be a positive number, got {v!r}")
        self.order, self.omega, self.dt = order, float(omega), float(dt)
        n = order
        Phi = np.array([[dt ** (j - i) / math.factorial(j - i) if j >= i else 0.0 for j in range(n)]
                        for i in range(n)])
        C = np.zeros((1, n))
        C[0, 0] = 1.0
        Cp = C @ Phi
        obs = np.vstack([Cp @ np.linalg.matrix_power(Phi, i) for i in range(n)])
        pole = math.exp(-self.omega * self.dt)
        poly = np.poly(np.full(n, pole))   # (z - pole)^n, highest power first
        alpha = sum(c * np.linalg.matrix_power(Phi, n - i) for i, c in enumerate(poly))
        e_n = np.zeros(n)
        e_n[-1] = 1.0
        L = alpha @ np.linalg.solve(obs, e_n)
        self.Phi, self.L, self.pole = Phi, L, pole
        #: Phi's superdiagonals dt^j / j! (j = 1..n-1; its diagonal is 1): Phi is Toeplitz
        self._c = tuple(float(Phi[0, j]) for j in range(1, n))
        self._predict = _PREDICT[n]
        self._L = tuple(float(v) for v in L)
        #: how a known input u (the rate of state order-2, besides the top, lumped state) enters
        self._gamma = tuple(dt ** (n - 1 - i) / math.factorial(n - 1 - i) for i in range(n - 1)) + (0.0,)

    def error_map(self) -> np.ndarray:
        """(I - L C) Phi: the estimation error's one-step map (eigenvalues all at ``pole``)."""
        C = np.zeros((1, self.order))
        C[0, 0] = 1.0
        return (np.eye(self.order) - np.outer(self.L, C)) @ self.Phi

    def seed(self, value, derivatives=()) -> tuple:
        """A prior at the current step: the value and known derivatives (missing ones 0)."""
        d = tuple(derivatives)[: self.order - 1]
        zero = value * 0.0
        return (value,) + d + (zero,) * (self.order - 1 - len(d))

    def correct(self, prior: tuple, y) -> tuple:
        """Posterior at step k (value and derivatives) from the prior and the sample y_k."""
        r = y - prior[0]
        return tuple([p + l * r for p, l in zip(prior, self._L)])

    def predict(self, post: tuple, u=None) -> tuple:
        """Prior of step k+1 from the posterior of step k. With a known input ``u`` (extended
        state observer), the signal model is z_{n-2}' = u + z_{n-1}: the top state is then the
        unknown part of that rate, and the input's effect is predicted instead of lagged."""
        prior = self._predict(post, self._c)
        if u is None:
            return prior
        return tuple([p + g * u for p, g in zip(prior, self._gamma)])

    def run(self, samples, derivatives=()) -> np.ndarray:
        """Posteriors (len(samples), order) of a whole sampled signal, seeded at its first sample."""
        prior = self.seed(samples[0], derivatives)
        out = []
        for y in samples:
            post = self.correct(prior, y)
            out.append(post)
            prior = self.predict(post)
        return np.array(out)

    def noise_gain(self) -> np.ndarray:
        """Standard deviation of each posterior component per unit white sample noise on y
        (steady state): sqrt of the diagonal of P = A P A' + b b' for the posterior's
        recursion post_k = (I - L C) Phi post_{k-1} + L y_k."""
        A = self.error_map()
        b = self.L.reshape(-1, 1)
        P = b @ b.T
        term = P.copy()
        for _ in range(100000):   # A's spectral radius is pole < 1: the series converges geometrically
            term = A @ term @ A.T
            P += term
            if np.max(np.abs(term)) < 1e-18 * np.max(np.abs(P)):
                break
        return np.sqrt(np.diag(P))


# Phi @ post per order, written out (the observer's hot path): row i is
# post_i + c_1 post_{i+1} + c_2 post_{i+2} + ..., summed left to right.
def _predict2(p, c):
    return (p[0] + c[0] * p[1], p[1])


def _predict3(p, c):
    c1, c2 = c
    p0, p1, p2 = p
    return (p0 + c1 * p1 + c2 * p2, p1 + c1 * p2, p2)


def _predict4(p, c):
    c1, c2, c3 = c
    p0, p1, p2, p3 = p
    return (p0 + c1 * p1 + c2 * p2 + c3 * p3, p1 + c1 * p2 + c2 * p3, p2 + c1 * p3, p3)


def _predict5(p, c):
    c1, c2, c3, c4 = c
    p0, p1, p2, p3, p4 = p
    return (p0 + c1 * p1 + c2 * p2 + c3 * p3 + c4 * p4, p1 + c1 * p2 + c2 * p3 + c3 * p4,
            p2 + c1 * p3 + c2 * p4, p3 + c1 * p4, p4)


_PREDICT = {2: _predict2, 3: _predict3, 4: _predict4, 5: _predict5}


class Notch:
    """Second-order notch (s^2 + w^2) / (s^2 + 2 zeta w s + w^2), bilinear with the notch
    frequency pre-warped, as a direct-form-II-transposed biquad: removes one bending mode
    from a measured signal at little phase cost well below it."""

    def __init__(self, omega: float, zeta: float, dt: float):
        for name, v in (("omega", omega), ("zeta", zeta)):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v > 0):
                raise ValueError(f"Notch: {name} must be a positive number, got {v!r}")
        c = omega / math.tan(omega * dt / 2.0)        # pre-warped bilinear constant
        w2 = omega * omega
        a0 = c * c + 2.0 * zeta * omega * c + w2
        self.b = ((c * c + w2) / a0, 2.0 * (w2 - c * c) / a0, (c * c + w2) / a0)
        self.a = (2.0 * (w2 - c * c) / a0, (c * c - 2.0 * zeta * omega * c + w2) / a0)

    def seed(self, value) -> tuple:
        """The state of a filter that has seen ``value`` for ever (unit DC gain)."""
        b0, b1, b2 = self.b
        a1, a2 = self.a
        s2 = (b2 - a2) * value
        return ((b1 - a1) * value + s2, s2)

    def update(self, state: tuple, u):
        """(new state, output) after sample u."""
        b0, b1, b2 = self.b
        a1, a2 = self.a
        y = b0 * u + state[0]
        return (b1 * u - a1 * y + state[1], b2 * u - a2 * y), y
