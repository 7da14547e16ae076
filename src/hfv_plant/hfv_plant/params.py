"""Model data of the Parker et al. (2007) vehicle, loaded from one JSON file.

The file keeps each number's unit, sources and confidence; the flexible-mode values are
placeholders (see its ``flexible.status``) and every consumer that shows them should say so
(`ModelParams.placeholders`). A user can point the plant at another file with the same keys.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path

DEFAULT_DATA_FILE = Path(__file__).with_name("model_data.json")

#: Coefficients that eq. 60 of the seed paper perturbs: every aerodynamic, propulsive and
#: generalized-force coefficient (the thrust fit is through the beta_j).
UNCERTAIN_COEFFICIENTS = (
    "CL_alpha", "CL_delta_e", "CL_0",
    "CD_alpha2", "CD_alpha", "CD_delta_e2", "CD_delta_e", "CD_0",
    "CM_alpha2", "CM_alpha", "CM_0", "c_e",
    "beta1", "beta2", "beta3", "beta4", "beta5", "beta6", "beta7", "beta8",
    "N1_alpha2", "N1_alpha", "N1_0",
    "N2_alpha2", "N2_alpha", "N2_delta_e", "N2_0",
)

_RIGID = ("m", "Iyy", "S", "cbar", "z_T", "h0", "rho0", "hs", "g")
_FLEX = ("zeta1", "zeta2", "omega1", "omega2", "psi1_tilde", "psi2_tilde")
#: sizes that are meaningless (or divide by zero in eqs. 1-7 and the trim) unless > 0
_POSITIVE = ("m", "Iyy", "S", "cbar", "rho0", "hs", "g", "omega1", "omega2")
#: factors of ``ModelParams.scaled_flexible`` (the placeholder flexible data's sweep):
#: name -> (what it scales, smallest allowed value, whether that value itself is allowed)
FLEXIBLE_SCALES = {"psi_scale": ("psi1_tilde and psi2_tilde (inertial coupling)", 0.0, True),
                   "omega2_scale": ("omega2 (second mode's frequency)", 0.0, False)}


class ModelDataError(ValueError):
    """The model data file is missing, unreadable, or lacks a required number."""


@dataclass(frozen=True)
class ModelParams:
    """All numbers of eqs. 1-7, in ft, slug, s, rad, lbf (per unit span)."""

    m: float
    Iyy: float
    S: float
    cbar: float
    z_T: float
    h0: float
    rho0: float
    hs: float
    g: float
    zeta1: float
    zeta2: float
    omega1: float
    omega2: float
    psi1_tilde: float
    psi2_tilde: float
    #: coefficient name -> nominal value (C0 of eq. 60); names in UNCERTAIN_COEFFICIENTS
    coefficients: dict = field(default_factory=dict)
    #: names of values that the data file marks as placeholders or recollections
    placeholders: tuple = ()
    source: str = ""

    @cached_property
    def modal_coupling(self) -> tuple:
        """(k1, k2, c12, det) of eqs. 6-7: k_i = 1 + psi_i^2 / Iyy (what makes eqs. 5-7
        consistent, see the data file), c12 = psi1 psi2 / Iyy, det = k1 k2 - c12^2
        = 1 + (psi1^2 + psi2^2) / Iyy > 0. Constants of the vehicle, computed once."""
        ps1, ps2, I = self.psi1_tilde, self.psi2_tilde, self.Iyy
        k1 = 1.0 + ps1 * ps1 / I
        k2 = 1.0 + ps2 * ps2 / I
        c12 = ps1 * ps2 / I
        return k1, k2, c12, k1 * k2 - c12 * c12

    @property
    def k1(self) -> float:
        return self.modal_coupling[0]

    @property
    def k2(self) -> float:
        return self.modal_coupling[1]

    def coefficient_vector(self) -> tuple:
        """Nominal coefficients in the order of UNCERTAIN_COEFFICIENTS."""
        return tuple(self.coefficients[name] for name in UNCERTAIN_COEFFICIENTS)

    def rigid(self) -> "ModelParams":
        """The same vehicle with the flexible modes decoupled (psi = 0, N = 0): the rigid-body model."""
        coeffs = dict(self.coefficients)
        for name in UNCERTAIN_COEFFICIENTS:
            if name.startswith("N"):
                coeffs[name] = 0.0
        return replace(self, psi1_tilde=0.0, psi2_tilde=0.0, coefficients=coeffs)

    def scaled_flexible(self, psi_scale: float = 1.0, omega2_scale: float = 1.0) -> "ModelParams":
        """The same vehicle with both couplings psi_i times ``psi_scale`` (0: inertially
        decoupled) and omega2 times ``omega2_scale``: how far a result depends on the
        placeholder flexible data. Bad factors: ModelDataError (``check_flexible_scale``)."""
        psi = check_flexible_scale("psi_scale", psi_scale)
        om2 = check_flexible_scale("omega2_scale", omega2_scale)
        return replace(self, psi1_tilde=self.psi1_tilde * psi, psi2_tilde=self.psi2_tilde * psi,
                       omega2=self.omega2 * om2)


def check_flexible_scale(name: str, value) -> float:
    """A factor of ``FLEXIBLE_SCALES`` as a float, or ModelDataError (one line)."""
    if name not in FLEXIBLE_SCALES:
        raise ModelDataError(f"unknown flexible-data scale '{name}'; allowed: {', '.join(FLEXIBLE_SCALES)}")
    what, low, inclusive = FLEXIBLE_SCALES[name]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or not (value >= low if inclusive else value > low):
        raise ModelDataError(f"{name} (scales {what}) must be a finite number {'>=' if inclusive else '>'} "
                             f"{low:g}, got {value!r}")
    return float(value)


def _value(section: dict, name: str, path: Path) -> float:
    try:
        entry = section[name]
        raw = entry["value"] if isinstance(entry, dict) else entry
        if isinstance(raw, bool):  # float(True) is 1.0: a typo, not a number
            raise TypeError(name)
        value = float(raw)
    except (KeyError, TypeError, ValueError) as exc:
        raise ModelDataError(f"{path}: missing or non-numeric value for '{name}'") from exc
    if not math.isfinite(value):
        raise ModelDataError(f"{path}: value of '{name}' is not finite")
    return value


def load_params(path: str | Path | None = None) -> ModelParams:
    """Load model data; ``path`` defaults to the file shipped with the package."""
    path = Path(path) if path is not None else DEFAULT_DATA_FILE
    try:
        data = json.loads(path.read_text())
    except OSError as exc:
        raise ModelDataError(f"cannot read model data file {path}: {exc.strerror}") from exc
    except json.JSONDecodeError as exc:
        raise ModelDataError(f"model data file {path} is not valid JSON: {exc}") from exc
    if not isinstance(data, dict):
        raise ModelDataError(f"model data file {path} must hold a JSON object, got a {type(data).__name__}")
    sections = {k: data.get(k, {}) for k in ("rigid", "aero", "thrust", "flexible")}
    merged = {}
    for sec in sections.values():
        if isinstance(sec, dict):
            merged.update(sec)
    kwargs = {name: _value(merged, name, path) for name in _RIGID + _FLEX}
    coefficients = {name: _value(merged, name, path) for name in UNCERTAIN_COEFFICIENTS}
    placeholders = tuple(
        name for name, entry in merged.items()
        if isinstance(entry, dict) and str(entry.get("confidence", "")).startswith(("low", "placeholder"))
    )
    for name in _POSITIVE:
        if kwargs[name] <= 0:
            raise ModelDataError(f"{path}: '{name}' must be positive, got {kwargs[name]}")
    for name in ("zeta1", "zeta2"):
        if kwargs[name] < 0:
            raise ModelDataError(f"{path}: '{name}' (structural damping) must be >= 0, got {kwargs[name]}")
    return ModelParams(**kwargs, coefficients=coefficients, placeholders=placeholders, source=str(path))
