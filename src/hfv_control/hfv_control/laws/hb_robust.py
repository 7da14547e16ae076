"""``hb_robust``: HB's altitude law with its synthetic output's gain k chosen by a margin
screen of the C_L^de / c_e ratio. This project's extension (issue 21), not the paper's: the
paper's HB (``hb``) stays as printed, with its documented readings.

Why. HB regulates y = gamma - k Q with k = C_L^de Iyy / (m V cbar c_e) of the *nominal* model
(hb.py, docs/controllers.md §5). On measured rates, y_dot_m = gamma_dot_m - k Q_dot_m keeps an
elevator feedthrough of (r - 1) qbar S C_L^de / (m V) when the plant's ratio is r times the
nominal one, and the sampled loop is unstable from r ~ 1.1 (docs/questions.md §4). The window
of ratios it flies is lopsided: under-cancelling (r > 1) brings the non-minimum-phase zero of
delta_e -> gamma back, over-cancelling (r < 1) only slows y; the margin screen
(``python -m hfv_sim.stability --ratio``: the sampled loop at the trim, C_L^de alone scaled,
frozen) finds HB's tuned law (the 2026-12-22 re-tuning) stable for r in 0.41-1.29.

What. The same law, same signals, same gains, with k = ``k_scale`` x the nominal k. A larger k
moves the window up (HB's re-tuned gains, rel_tol 0.02-0.05: k_scale 1.3: r in 0.60-1.63;
1.4: 0.67-1.72; 1.75: 0.93-2.05; 2.0: unstable at r = 1). The default 1.3 is the k_scale whose
window is centred on the nominal ratio on a log scale (sqrt(lo hi) = 0.99), as the
per-coefficient families' ratio f_CLde/f_ce is; HB's is centred at 0.72. (On the gains before
the re-tuning the centring k_scale was 1.75.) k_scale = 1 is ``hb``.

``ratio: true`` (a diagnostic oracle, built with the plant's Truth like ``hb_oracle``): k
from the plant's instantaneous C_L^de / c_e instead of the nominal one, and nothing else of
the model changed: what the nominal ratio alone costs HB (docs/questions.md §4). It reads the
truth through the same door as the oracles (ModelChoice) and flies on the numpy engine.
"""
from __future__ import annotations

from hfv_plant.params import UNCERTAIN_COEFFICIENTS

from .base import Gain, registered_class, register_law
from .hb import HBAltitude

#: where k's ratio comes from (gain ``ratio``)
RATIOS = ("nominal", "true")
_CL, _CE = UNCERTAIN_COEFFICIENTS.index("CL_delta_e"), UNCERTAIN_COEFFICIENTS.index("c_e")

#: the gains hb_robust adds to HB's
OWN_GAINS = {
    "k_scale": Gain(1.3, "positive", "synthetic output gain k as a multiple of its ratio's k (1: HB's); "
                    "default: centres the ratio margin screen's window (hfv_sim.stability.ratio_window)"),
    "ratio": Gain(RATIOS[0], "choice", "the C_L^de/c_e ratio in k: the nominal one, or the plant's true one at "
                  "each instant (a diagnostic oracle: needs the plant's Truth)", choices=RATIOS),
}


class HBRobustAltitude(HBAltitude):
    """HB's altitude law with k = k_scale x k(ratio) (module docstring): this project's extension."""

    name = "hb_robust"
    GAIN_SETS: dict = {}

    @classmethod
    def needs_truth(cls, gains: dict) -> bool:
        return super().needs_truth(gains) or gains.get("ratio", cls.GAINS["ratio"].default) == "true"

    def _validate(self):
        super()._validate()
        g = self.gains
        if not (g["synthetic_output"] and g["derivatives"] == "measured"):
            raise ValueError("altitude law 'hb_robust' scales the synthetic output's gain on measured rates: "
                             "it needs synthetic_output: true and derivatives: measured")
        if g["ratio"] == "true" and g["model"] == "true":
            raise ValueError("altitude law 'hb_robust': ratio: true replaces the ratio alone; with model: true "
                             "k is already the plant's (fly hb_oracle)")

    def _configure(self):
        super()._configure()
        self._ratio_true = self.gains["ratio"] == "true"
        c = self.params.coefficients
        self._nominal = (c["CL_delta_e"], c["c_e"])

    def _true_model(self, t, model):
        """The model stays nominal under ``ratio: true`` (the Truth is there for the ratio alone)."""
        if not self._ratio_true:
            super()._true_model(t, model)

    def _model_at(self, m, Phi, de0, t):
        """HB's, with k times k_scale and (``ratio: true``) the plant's ratio at t over the nominal one."""
        d, k = super()._model_at(m, Phi, de0, t)
        k = self.gains["k_scale"] * k
        if self._ratio_true:
            c = self.truth.coefficients(t)
            cl, ce = (c[_CL], c[_CE]) if self.xp.name == "numpy" else (float(c[_CL][0]), float(c[_CE][0]))
            k = k * (cl / self._nominal[0]) * (self._nominal[1] / ce)
        return d, k


def register_robust() -> None:
    """Register hb_robust with HB's gains as they are now (the tuned defaults applied) plus its own."""
    HBRobustAltitude.GAINS = {**registered_class("altitude", "hb").GAINS, **OWN_GAINS}
    register_law(HBRobustAltitude)
