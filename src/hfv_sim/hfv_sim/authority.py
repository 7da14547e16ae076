"""The quasi-static authority screen: can the actuators hold a trim along the reference?

At every ``STEP`` s of a run (0, 0.5, ..., the duration) the vehicle is trimmed at the
reference's V, h and flight-path angle gamma_ref = arcsin(h_ref_dot / V_ref), with the plant's
coefficients at that instant (the draw's factors, ``Uncertainty.coefficients_at``), by
``hfv_plant.trim.trim_arrays`` (no limits imposed); the trims' Phi and delta_e are then held
against the scenario's actuator limits. Its outputs: the smallest margin to each of the
four limits along the reference (negative: beyond it) and the first instant at which the
trim lies beyond authority (outside a limit, or no trim at all), None if never.

An explanation, not a verdict: a steady trim ignores the reference's accelerations and the
time the vehicle spends beyond it; a controller can ride a short excursion through, and a
draw inside authority everywhere may still be lost to the dynamics (the oracle bound,
``laws.bound``, is the dynamic judge).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hfv_plant.actuators import ActuatorLimits
from hfv_plant.params import ModelParams
from hfv_plant.trim import trim, trim_arrays
from hfv_plant.uncertainty import Uncertainty

from hfv_control.reference import ReferenceGenerator

#: seconds between the screen's instants
STEP = 0.5
#: the screen's columns on a campaign row: the smallest margin to each limit (Phi's in its
#: own unit, delta_e's in degrees) and the first instant beyond authority (NaN: never)
COLUMNS = ("screen_phi_low_margin", "screen_phi_high_margin", "screen_elevator_low_margin_deg",
           "screen_elevator_high_margin_deg", "screen_beyond_t")


@dataclass(frozen=True)
class Screen:
    """The screen of one draw: per instant t the trim inputs (NaN where no trim converged),
    and the summary (``columns``)."""

    t: np.ndarray
    Phi: np.ndarray
    delta_e: np.ndarray
    converged: np.ndarray
    limits: ActuatorLimits

    @property
    def margins(self) -> dict:
        """Smallest margin to each limit over the instants that trimmed (Phi, delta_e in deg)."""
        lim, ok = self.limits, self.converged
        de = np.degrees(self.delta_e[ok])
        if not ok.any():
            return dict.fromkeys(COLUMNS[:4], math.nan)
        return {"screen_phi_low_margin": float(np.min(self.Phi[ok] - lim.Phi_min)),
                "screen_phi_high_margin": float(np.min(lim.Phi_max - self.Phi[ok])),
                "screen_elevator_low_margin_deg": float(np.min(de - math.degrees(lim.delta_e_min))),
                "screen_elevator_high_margin_deg": float(np.min(math.degrees(lim.delta_e_max) - de))}

    @property
    def beyond(self) -> np.ndarray:
        """Instants beyond authority: no trim, or a trim outside a limit."""
        lim = self.limits
        inside = ((lim.Phi_min <= self.Phi) & (self.Phi <= lim.Phi_max)
                  & (lim.delta_e_min <= self.delta_e) & (self.delta_e <= lim.delta_e_max))
        return ~(self.converged & inside)

    @property
    def beyond_t(self) -> float | None:
        """The first instant beyond authority, None if the trim stays inside every limit."""
        where = np.flatnonzero(self.beyond)
        return float(self.t[where[0]]) if where.size else None

    def columns(self) -> dict:
        out = self.margins
        out["screen_beyond_t"] = math.nan if self.beyond_t is None else self.beyond_t
        return out


def reference_path(scenario, t: np.ndarray) -> tuple:
    """(V_ref, h_ref, gamma_ref) at the times ``t``: gamma_ref = arcsin(h_ref_dot / V_ref)."""
    gen = ReferenceGenerator(scenario)
    samples = [gen.sample(0, float(ti)) for ti in t]
    V = np.array([s.V for s in samples])
    h = np.array([s.h for s in samples])
    gamma = np.arcsin(np.array([s.h_dot for s in samples]) / V)
    return V, h, gamma


def trims_at(V, h, gamma, coefficients: np.ndarray, params: ModelParams, start) -> tuple:
    """(Phi, delta_e, converged) of the trims at (V, h, gamma) with the coefficient columns
    ``coefficients`` (27, N), from the trim ``start`` (a TrimResult)."""
    z0 = np.array([start.alpha, start.delta_e, start.Phi, start.eta1, start.eta2])[:, None]
    res = trim_arrays(V, h, gamma, tuple(coefficients), params, z0)
    Phi = np.where(res.converged, res.z[2], math.nan)
    de = np.where(res.converged, res.z[1], math.nan)
    return Phi, de, res.converged


def screen(scenario, uncertainty: Uncertainty, params: ModelParams, duration: float | None = None,
           step: float = STEP) -> Screen:
    """The screen of one draw (see the module docstring): the scenario's reference and limits,
    the plant's data ``params`` and its ``uncertainty``, from 0 to ``duration`` (default the
    scenario's) every ``step`` s."""
    T = scenario.duration if duration is None else float(duration)
    t = np.arange(0.0, T + 0.5 * step, step)
    V, h, gamma = reference_path(scenario, t)
    c = np.array([uncertainty.coefficients_at(params, float(ti)) for ti in t]).T
    ini = scenario.initial
    start = trim(ini.V, ini.h, params, gamma=ini.gamma, limits=ActuatorLimits.unlimited())
    Phi, de, ok = trims_at(V, h, gamma, c, params, start)
    return Screen(t, Phi, de, ok, scenario.limits)
