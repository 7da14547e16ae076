"""A campaign spec: the space of runs, checked in full before anything runs, expanded to runs.

A spec (YAML) names a scenario and lists law pairs; every pair is flown on every plant
(flexible, rigid), every point of the grid and every seeded sample, so the same sample seed
is flown by each pair (paired comparisons). The spec's keys are SPEC_KEYS; the varied
parameters are dotted paths (VARY_PATHS), each a number (fixed; a name for a choice gain such as HB's ``centres``), ``{uniform: [lo,
hi]}`` (drawn per sample), ``{grid: [v, ...]}``, ``{linspace: [lo, hi, n]}`` or
``{logspace: [lo, hi, n]}`` (grid axes); a gain's values are checked by the law's rule. ``uncertainty_mode:
independent`` draws the uncertainty's amplitude, frequency and phase once per coefficient
(hfv_plant.uncertainty overrides) instead of once per run: the run holds them as lists,
uncertainty.<amplitude|frequency|phase>_i, in UNCERTAIN_COEFFICIENTS order. A law pair may carry a ``vary``
of its own (its own gains' grid: a stability map per law).

A run is a plain dict (JSON): run_id, sample, seed, laws, plant and the value of every
varied parameter; it rebuilds from the spec and its seed alone (``expand``).
"""
from __future__ import annotations

import copy
import itertools
import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import yaml

from hfv_control.laws.base import CHANNELS, Gain, available_laws, law_class
from hfv_control.scenario import CONTROL_KEYS, DEFAULT_SCENARIO, parse_scenario
from hfv_plant.params import (FLEXIBLE_SCALES, UNCERTAIN_COEFFICIENTS, ModelDataError, check_flexible_scale,
                              load_params)
from hfv_plant.scenario import PLANT_KEYS, UNCERTAINTY_KEYS, Key

STUDIES_DIR = Path(__file__).with_name("studies")
PLANTS = ("flexible", "rigid")
MODES = ("common", "independent")
FORMS = ("uniform", "grid", "linspace", "logspace")
SCALAR_UNCERTAINTY = tuple(k for k in UNCERTAINTY_KEYS if k not in ("enabled", "coefficients", "per_coefficient"))
PER_COEFFICIENT = ("amplitude", "frequency", "phase")
FIGURES = ("robustness", "stability", "fwnn_size", "sampling", "flex_sweep", "noise", "readings", "none")
#: how a chunk flies (hfv_campaign.engine), the default first: as one batch, or run by run
#: (the scalar engine measures each run's control-step cost: fwnn_size needs it)
ENGINES = ("batch", "numpy", "scalar")   # batch: the compiled engine; numpy: the batch on numpy arrays
#: which sampled draws a spec keeps (``keep``): every one, or only those the oracle bound
#: flies (rejection sampling, hfv_campaign.families.resolve: the kept sample indices are
#: written into the spec as ``sample_ids``)
KEEPS = ("all", "flyable")
#: Every key of a spec, what it means and its default: parse_spec refuses any other key and
#: takes the defaults from here; docs/reference/campaign-spec.md is generated from it.
SPEC_KEYS = {
    "name": Key("the campaign's name (default: the file's stem)"),
    "description": Key("free text", ""),
    "family": Key("the uncertainty family its draws belong to (the rows' family column; default: the name)"),
    "keep": Key(f"which sampled draws fly: {' or '.join(KEEPS)} (flyable: seeded rejection sampling, only the "
                "draws the oracle bound keeps bounded)", KEEPS[0]),
    "sample_ids": Key("the kept sample indices (written by keep: flyable; a list of samples distinct "
                      "integers >= 0)"),
    "scenario": Key("'paper' (the shipped scenario) or a scenario file", "paper"),
    "duration": Key("s of every run (> 0; default: the scenario's)"),
    "seed": Key("the spec's seed (integer >= 0): every sample's seed derives from it", 0),
    "samples": Key("number of seeded samples (integer >= 1); every pair and plant flies each", 1),
    "laws": Key("list of law pairs {velocity: LAW, altitude: LAW[, vary: {PATH: VALUE}]} (a pair's own vary: "
                "its own gains' grid)", [{"velocity": "hb", "altitude": "hb"}]),
    "plants": Key(f"list of plants, of {', '.join(PLANTS)}", ["flexible"]),
    "vary": Key("PATH -> a number, {uniform: [lo, hi]}, {grid: [v, ...]}, {linspace: [lo, hi, n]} or "
                "{logspace: [lo, hi, n]} (PATH: the table below)"),
    "uncertainty_mode": Key(f"{' or '.join(MODES)}: independent draws the uncertainty's amplitude, frequency and "
                            "phase once per coefficient instead of once per run", MODES[0]),
    "figures": Key(f"which figures to draw: {', '.join(FIGURES)}", "none"),
    "engine": Key(f"how a chunk flies: {' or '.join(ENGINES)} (batch: the compiled batched engine; numpy: the "
                  "batch on numpy arrays; scalar: run by run, measuring each run's control-step cost)",
                  ENGINES[0]),
    "references": Key("true: every row carries what its draw allows (the oracle bound's and the authority screen's "
                      "columns, hfv_campaign.engine.REFERENCE_COLUMNS); false: the laws' rows only (the bound is "
                      "not flown)", True),
}
KEYS = tuple(SPEC_KEYS)
_STEP_KEYS = tuple(CONTROL_KEYS["reference.<channel>.steps[i]"])


class SpecError(ValueError):
    """A spec that cannot run: one line naming the key and what is allowed."""


@dataclass(frozen=True)
class Rule:
    """The check of a parameter that is not a law's gain (a Gain's interface: ``check``,
    ``validate``); unlike a gain's, a uniform range's bounds are checked too."""

    check: str
    test: object     # value -> None, or raise ValueError with the reason
    doc: str = ""

    def validate(self, where: str, name: str, value):
        self.test(value)


def _positive_rate(v):
    if not v > 0:
        raise ValueError(f"must be > 0 Hz, got {v:g}")


def _integer(low: int):
    def test(v):
        if v != int(v) or v < low:
            raise ValueError(f"must be an integer >= {low}, got {v:g}")
    return test


def _nonnegative(v):
    if not v >= 0:
        raise ValueError(f"must be >= 0, got {v:g}")


def _flexible_scale(name: str):
    def test(v):
        try:
            check_flexible_scale(name, v)
        except ModelDataError as exc:
            raise ValueError(str(exc)) from None
    return test


#: parameters of the scenario's top level, its sensors' errors (hfv_control.scenario: typical =
#: hfv_plant.sensors.TYPICAL_ERRORS times a factor, seed of their streams) and of the plant's
#: data: path -> its Rule
RULES = {"rate": Rule("number", _positive_rate, "the control rate, Hz (the plant steps at it too)"),
         "substeps": Rule("integer", _integer(1), "the plant's RK4 sub-steps per period (integer >= 1)"),
         "sensors.typical": Rule("number", _nonnegative,
                                 "the sensors' errors: hfv_plant.sensors.TYPICAL_ERRORS times this factor"),
         "sensors.seed": Rule("integer", _integer(0), "the seed of the sensors' error streams"),
         **{f"plant.{name}": Rule("number", _flexible_scale(name),
                                  f"the plant's {FLEXIBLE_SCALES[name][0]} scaled (ModelParams.scaled_flexible)")
            for name in FLEXIBLE_SCALES}}

#: The parameters a spec may vary (a dotted path into the run's scenario, or the plant's data).
VARY_PATHS = {
    "gains.<channel>.<law>.<gain>": "any numeric gain of a law, checked by the law's rule; channel * : the gain "
                                    "of every channel flying <law>",
    "gains.<channel>.<law>.gain_set": "one of the law's named gain sets (e.g. hb's paper)",
    **{path: rule.doc for path, rule in RULES.items()},
    f"initial.<{'|'.join(PLANT_KEYS['initial'])}>": "the trim condition",
    f"reference.<channel>.steps.<i>.<{'|'.join(_STEP_KEYS)}>": "a command step of the scenario's profile",
    f"uncertainty.<{'|'.join(SCALAR_UNCERTAINTY)}>": "the uncertainty schedule's numbers",
}


def studies() -> tuple:
    """Names of the built-in studies (studies/*.yaml)."""
    return tuple(sorted(p.stem for p in STUDIES_DIR.glob("*.yaml")))


@dataclass(frozen=True)
class Param:
    """One varied parameter: ``kind`` fixed | uniform | grid, ``values`` (grid), ``low``/``high``."""

    path: str
    kind: str
    values: tuple = ()
    low: float = math.nan
    high: float = math.nan


def _number(v, where: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise SpecError(f"{where}: must be a finite number, got {v!r}")
    return float(v)


def _parse_param(path: str, value, where: str, gain=None, law: str = "") -> Param:
    """``gain``: the law's Gain for a gains path, whose every fixed and grid value it checks."""
    if gain is not None and gain.check == "choice":
        values = value.get("grid") if isinstance(value, dict) and list(value) == ["grid"] else [value]
        if not isinstance(values, list) or not values:
            raise SpecError(f"{where}: a name or {{grid: [names]}} of {', '.join(gain.choices)}, got {value!r}")
        for v in values:
            if v not in gain.choices:
                raise SpecError(f"{where}: {v!r} unknown; allowed: {', '.join(gain.choices)}")
        return Param(path, "grid" if isinstance(value, dict) else "fixed", tuple(values))
    param = _parse_fixed_or_form(path, value, where)
    if gain is not None:
        if gain.check == "integer" and param.kind == "uniform":
            raise SpecError(f"{where}: an integer gain takes a number or a grid, not uniform")
        for v in param.values or ((param.low, param.high) if isinstance(gain, Rule) else ()):
            try:
                gain.validate(law, path.split(".")[-1], v)
            except ValueError as exc:
                raise SpecError(f"{where}: {exc}") from None
    return param


def _parse_fixed_or_form(path: str, value, where: str) -> Param:
    if not isinstance(value, dict):
        return Param(path, "fixed", (_number(value, where),))
    if len(value) != 1 or next(iter(value)) not in FORMS:
        raise SpecError(f"{where}: a number or one of {{{', '.join(f'{f}: ...' for f in FORMS)}}}, got {value!r}")
    form, args = next(iter(value.items()))
    if not isinstance(args, list) or not args:
        raise SpecError(f"{where}.{form}: must be a non-empty list")
    if form == "grid":
        return Param(path, "grid", tuple(_number(v, f"{where}.grid") for v in args))
    want = 2 if form == "uniform" else 3
    if len(args) != want:
        raise SpecError(f"{where}.{form}: needs [low, high{', n' if want == 3 else ''}], got {args!r}")
    lo, hi = _number(args[0], f"{where}.{form}[0]"), _number(args[1], f"{where}.{form}[1]")
    if lo > hi:
        raise SpecError(f"{where}.{form}: min {lo:g} > max {hi:g}")
    if form == "uniform":
        return Param(path, "uniform", (), lo, hi)
    n = args[2]
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise SpecError(f"{where}.{form}[2]: the number of points must be an integer >= 1, got {n!r}")
    if form == "logspace" and lo <= 0:
        raise SpecError(f"{where}.logspace: low must be > 0, got {lo:g}")
    pts = np.geomspace(lo, hi, n) if form == "logspace" else np.linspace(lo, hi, n)
    return Param(path, "grid", tuple(float(v) for v in pts), lo, hi)


def _check_path(path: str, laws: dict, where: str):
    """A dotted path the scenario knows; gains of a law flown under this pair only.
    Returns the law's Gain for a gains path (channel * : the first channel that has it)."""
    parts = path.split(".")
    head = parts[0]
    allowed = ", ".join(VARY_PATHS)
    if path in RULES:
        return RULES[path]
    if head == "plant":
        raise SpecError(f"{where}: unknown plant-data key '{path}'; allowed: "
                        f"{', '.join(k for k in RULES if k.startswith('plant.'))}")
    if head == "gains" and len(parts) == 4:
        _, ch, law, gain = parts
        if ch == "*":
            found = [c for c in CHANNELS if law in available_laws(c) and gain in law_class(c, law).GAINS
                     and (not laws or laws[c] == law)]
            if not found:
                raise SpecError(f"{where}: no channel{' of this pair' if laws else ''} flies a law '{law}' "
                                f"with a gain '{gain}'")
            return _check_path(f"gains.{found[0]}.{law}.{gain}", laws, where)
        if ch not in CHANNELS:
            raise SpecError(f"{where}: unknown channel '{ch}'; allowed: {', '.join(CHANNELS)}, *")
        if laws and laws.get(ch) != law:
            raise SpecError(f"{where}: the {ch} law of this pair is '{laws.get(ch)}', not '{law}'")
        try:
            cls = law_class(ch, law)
        except ValueError:
            raise SpecError(f"{where}: unknown {ch} law '{law}'; allowed: {', '.join(available_laws(ch))}") from None
        if gain == "gain_set" and cls.GAIN_SETS:
            return Gain("", "choice", choices=tuple(cls.GAIN_SETS))
        if gain not in cls.GAINS or cls.GAINS[gain].check == "bool":
            raise SpecError(f"{where}: {ch} law '{law}' has no numeric gain '{gain}'; allowed: "
                            f"{', '.join(sorted(k for k, g in cls.GAINS.items() if g.check != 'bool'))}")
        return cls.GAINS[gain]
    elif head == "initial" and len(parts) == 2:
        if parts[1] not in PLANT_KEYS["initial"]:
            raise SpecError(f"{where}: unknown key '{parts[1]}'; allowed: {', '.join(PLANT_KEYS['initial'])}")
    elif head == "reference" and len(parts) == 5 and parts[2] == "steps":
        if parts[1] not in CHANNELS or not parts[3].isdigit() or parts[4] not in _STEP_KEYS:
            raise SpecError(f"{where}: allowed: reference.<{'|'.join(CHANNELS)}>.steps.<i>.<{'|'.join(_STEP_KEYS)}>")
    elif head == "uncertainty" and len(parts) == 2:
        if parts[1] not in SCALAR_UNCERTAINTY:
            raise SpecError(f"{where}: unknown key '{parts[1]}'; allowed: {', '.join(SCALAR_UNCERTAINTY)}")
    else:
        raise SpecError(f"{where}: unknown parameter '{path}'; allowed: {allowed}")


def _parse_vary(raw, laws: dict, where: str) -> tuple:
    if raw is None:
        return ()
    if not isinstance(raw, dict):
        raise SpecError(f"{where}: must map parameter paths to values")
    out = []
    for path, value in raw.items():
        w = f"{where}.{path}"
        gain = _check_path(str(path), laws, w)
        _, ch, name, *_ = (*str(path).split("."), "", "")
        law = f"{'' if ch == '*' else ch + ' '}law '{name}'" if str(path).startswith("gains.") else ""
        out.append(_parse_param(str(path), value, w, gain, law))
    return tuple(out)


@dataclass(frozen=True)
class Pair:
    velocity: str
    altitude: str
    vary: tuple = ()

    @property
    def label(self) -> str:
        return self.velocity if self.velocity == self.altitude else f"{self.velocity}/{self.altitude}"


@dataclass(frozen=True)
class Spec:
    name: str
    description: str
    scenario: str
    duration: float | None
    seed: int
    samples: int
    pairs: tuple
    plants: tuple
    vary: tuple
    mode: str
    figures: str
    raw: dict
    engine: str = ENGINES[0]
    #: the distribution of draws this spec's runs belong to (the rows' ``family``; default its name)
    family: str = ""
    keep: str = KEEPS[0]
    #: the sample indices flown (None: 0 .. samples - 1), each drawing from sample_seed(seed, index)
    sample_ids: tuple | None = None
    #: whether every row carries REFERENCE_COLUMNS (hfv_campaign.engine.reference_columns)
    references: bool = True

    def axes(self, pair: Pair) -> tuple:
        """The grid axes (Params) of a pair's runs."""
        return tuple(p for p in (*self.vary, *pair.vary) if p.kind == "grid")


def parse_spec(data, source: str = "<spec>") -> Spec:
    """Check every key of the spec (SpecError, one line) and build it."""
    if not isinstance(data, dict):
        raise SpecError(f"{source}: a spec is a mapping of {', '.join(KEYS)}")
    unknown = sorted(set(map(str, data)) - set(KEYS))
    if unknown:
        raise SpecError(f"{source}: unknown key '{unknown[0]}'; allowed: {', '.join(KEYS)}")
    scenario = str(data.get("scenario", SPEC_KEYS["scenario"].default))
    scen_path = DEFAULT_SCENARIO if scenario == "paper" else Path(scenario)
    if not scen_path.is_file():
        raise SpecError(f"{source}: scenario '{scenario}' is neither 'paper' nor a readable file")
    duration = data.get("duration")
    if duration is not None:
        duration = _number(duration, f"{source}: duration")
        if duration <= 0:
            raise SpecError(f"{source}: duration must be > 0 s, got {duration:g}")
    seed = data.get("seed", SPEC_KEYS["seed"].default)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise SpecError(f"{source}: seed must be an integer >= 0, got {seed!r}")
    samples = data.get("samples", SPEC_KEYS["samples"].default)
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 1:
        raise SpecError(f"{source}: samples must be an integer >= 1, got {samples!r}")
    mode = data.get("uncertainty_mode", SPEC_KEYS["uncertainty_mode"].default)
    if mode not in MODES:
        raise SpecError(f"{source}: uncertainty_mode '{mode}' unknown; allowed: {', '.join(MODES)}")
    figures = data.get("figures", SPEC_KEYS["figures"].default)
    if figures not in FIGURES:
        raise SpecError(f"{source}: figures '{figures}' unknown; allowed: {', '.join(FIGURES)}")
    engine = data.get("engine", SPEC_KEYS["engine"].default)
    if engine not in ENGINES:
        raise SpecError(f"{source}: engine '{engine}' unknown; allowed: {', '.join(ENGINES)}")
    plants = data.get("plants", copy.deepcopy(SPEC_KEYS["plants"].default))
    if not isinstance(plants, list) or not plants or any(p not in PLANTS for p in plants):
        raise SpecError(f"{source}: plants must be a non-empty list of {', '.join(PLANTS)}, got {plants!r}")
    raw_pairs = data.get("laws", copy.deepcopy(SPEC_KEYS["laws"].default))
    if not isinstance(raw_pairs, list) or not raw_pairs:
        raise SpecError(f"{source}: laws must be a non-empty list of {{velocity: LAW, altitude: LAW[, vary: ...]}}")
    pairs = []
    for i, p in enumerate(raw_pairs):
        w = f"{source}: laws[{i}]"
        if not isinstance(p, dict) or set(p) - {"velocity", "altitude", "vary"} or not {"velocity", "altitude"} <= set(p):
            raise SpecError(f"{w}: must be a mapping with velocity, altitude and optionally vary")
        for ch in CHANNELS:
            if p[ch] not in available_laws(ch):
                raise SpecError(f"{w}.{ch}: unknown law '{p[ch]}'; allowed: {', '.join(available_laws(ch))}")
        pairs.append(Pair(p["velocity"], p["altitude"], _parse_vary(p.get("vary"), {c: p[c] for c in CHANNELS},
                                                                    f"{w}.vary")))
    vary = _parse_vary(data.get("vary"), {}, f"{source}: vary")
    for p in (*vary, *(q for pair in pairs for q in pair.vary)):
        if p.path.startswith("gains.") and not any(
                getattr(pair, ch) == p.path.split(".")[2] for pair in pairs
                for ch in (CHANNELS if p.path.split(".")[1] == "*" else (p.path.split(".")[1],))):
            raise SpecError(f"{source}: vary.{p.path}: no law pair flies {p.path.split('.')[2]}")
    keep = data.get("keep", SPEC_KEYS["keep"].default)
    if keep not in KEEPS:
        raise SpecError(f"{source}: keep '{keep}' unknown; allowed: {', '.join(KEEPS)}")
    ids = data.get("sample_ids")
    if ids is not None:
        if (not isinstance(ids, list) or len(ids) != samples or len(set(ids)) != len(ids)
                or any(isinstance(i, bool) or not isinstance(i, int) or i < 0 for i in ids)):
            raise SpecError(f"{source}: sample_ids must be a list of {samples} distinct integers >= 0 (samples)")
        ids = tuple(ids)
    references = data.get("references", SPEC_KEYS["references"].default)
    if not isinstance(references, bool):
        raise SpecError(f"{source}: references must be true or false, got {references!r}")
    name = str(data.get("name", Path(source).stem))
    spec = Spec(name, str(data.get("description", SPEC_KEYS["description"].default)), str(scen_path),
                duration, seed, samples, tuple(pairs), tuple(plants), vary, mode, figures, copy.deepcopy(data), engine,
                str(data.get("family", name)), keep, ids, references)
    first = next(expand(spec), None)   # the scenario with the first run's values must parse
    if first is not None:
        try:
            scenario_of(spec, first)
        except ValueError as exc:
            raise SpecError(f"{source}: the first run's scenario does not parse: {exc}") from None
    return spec


def load_spec(name_or_path: str) -> Spec:
    """A built-in study by name, or a YAML file."""
    path = Path(name_or_path)
    if not path.suffix and not path.exists():
        if name_or_path not in studies():
            raise SpecError(f"unknown study '{name_or_path}'; allowed: {', '.join(studies())} or a YAML file")
        path = STUDIES_DIR / f"{name_or_path}.yaml"
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as exc:
        raise SpecError(f"cannot read spec {path}: {exc.strerror or exc}") from None
    except yaml.YAMLError as exc:
        raise SpecError(f"spec {path} is not valid YAML: {str(exc).splitlines()[0]}") from None
    return parse_spec(data, str(path))


def rescaled(spec: Spec, runs: int) -> Spec:
    """``--runs N``: N samples of a sampled study, N points per axis of a grid study."""
    if not any(spec.axes(p) for p in spec.pairs):
        return parse_spec({**{k: v for k, v in spec.raw.items() if k != "sample_ids"}, "samples": runs}, spec.name)

    def scale(vary):
        out = {}
        for path, value in (vary or {}).items():
            if isinstance(value, dict) and next(iter(value)) in ("linspace", "logspace"):
                form, (lo, hi, _) = next(iter(value.items()))
                value = {form: [lo, hi, runs]}
            out[path] = value
        return out
    raw = dict(spec.raw)
    raw["vary"] = scale(raw.get("vary"))
    raw["laws"] = [{**p, "vary": scale(p.get("vary"))} if isinstance(p, dict) else p for p in raw.get("laws", [])]
    return parse_spec(raw, spec.name)


def sample_seed(spec_seed: int, sample: int) -> int:
    """The seed of one sample: every pair, plant and grid point of the sample draws from it."""
    return int(np.random.SeedSequence([spec_seed, sample]).generate_state(1)[0])


def _draws(spec: Spec, params: tuple, seed: int) -> dict:
    """The values of one run: fixed and grid values are given; uniform ones drawn in path order."""
    rng = np.random.default_rng(seed)
    out = {}
    for p in sorted((p for p in params if p.kind == "uniform"), key=lambda p: p.path):
        out[p.path] = float(rng.uniform(p.low, p.high))
    if spec.mode == "independent":
        base = {p.path.split(".")[1]: p for p in params if p.path.startswith("uncertainty.")}
        for what in PER_COEFFICIENT:
            p = base.get(what)
            if p is not None and p.kind == "uniform":
                out[f"uncertainty.{what}"] = None   # drawn per coefficient instead
                out[f"uncertainty.{what}_i"] = [float(v) for v in rng.uniform(p.low, p.high, len(UNCERTAIN_COEFFICIENTS))]
        out = {k: v for k, v in out.items() if v is not None}
    return out


def expand(spec: Spec):
    """Every run of the spec, in run_id order: sample, then pair, plant, grid point."""
    run_id = 0
    for sample in (spec.sample_ids if spec.sample_ids is not None else range(spec.samples)):
        seed = sample_seed(spec.seed, sample)
        for pair in spec.pairs:
            params = (*spec.vary, *pair.vary)
            fixed = {p.path: p.values[0] for p in params if p.kind == "fixed"}
            drawn = _draws(spec, params, seed)
            axes = spec.axes(pair)
            for plant in spec.plants:
                for point in itertools.product(*(a.values for a in axes)):
                    yield {"run_id": run_id, "sample": sample, "seed": seed, "velocity_law": pair.velocity,
                           "altitude_law": pair.altitude, "plant": plant, "family": spec.family,
                           "params": {**fixed, **drawn, **{a.path: v for a, v in zip(axes, point)}}}
                    run_id += 1


def _set(d: dict, parts: list, value) -> None:
    for key in parts[:-1]:
        key = int(key) if isinstance(d, list) else key
        d = d[key] if isinstance(d, list) else d.setdefault(key, {})
    last = int(parts[-1]) if isinstance(d, list) else parts[-1]
    d[last] = value


@lru_cache(maxsize=8)
def _scenario_text(path: str, mtime_ns: int) -> dict:
    return yaml.safe_load(Path(path).read_text())


@lru_cache(maxsize=64)
def _plant_data(plant: str, psi_scale: float, omega2_scale: float):
    p = load_params()
    p = p.rigid() if plant == "rigid" else p
    return p.scaled_flexible(psi_scale, omega2_scale) if (psi_scale, omega2_scale) != (1.0, 1.0) else p


def plant_of(run: dict):
    """The plant's model data of a run: the shipped (flexible) data, or ``rigid()``, with its
    ``plant.*`` scales applied (None: the shipped data unchanged, which the engines cache)."""
    psi, om2 = (float(run["params"].get(f"plant.{k}", 1.0)) for k in ("psi_scale", "omega2_scale"))
    if run["plant"] == "flexible" and (psi, om2) == (1.0, 1.0):
        return None
    return _plant_data(run["plant"], psi, om2)


def scenario_of(spec: Spec, run: dict):
    """The Scenario of one run: the spec's scenario file with the run's values written in
    (the file parsed once per process: a batched chunk builds hundreds of scenarios)."""
    data = copy.deepcopy(_scenario_text(spec.scenario, Path(spec.scenario).stat().st_mtime_ns))
    if spec.duration is not None:
        data["duration"] = spec.duration
    per = {}
    for path, value in run["params"].items():
        parts = path.split(".")
        if parts[0] == "plant":       # the plant's data (plant_of), not the scenario
            continue
        if path in RULES and RULES[path].check == "integer":
            value = int(value)        # a grid's values are floats; the scenario wants integers
        if parts[0] == "uncertainty" and parts[1].endswith("_i"):
            for name, v in zip(UNCERTAIN_COEFFICIENTS, value):
                per.setdefault(name, {})[parts[1][:-2]] = v
            continue
        if parts[:2] == ["gains", "*"]:
            for ch in CHANNELS:
                if run[f"{ch}_law"] == parts[2] and parts[3] in law_class(ch, parts[2]).GAINS:
                    _set(data, ["gains", ch, *parts[2:]], value)
            continue
        if parts[0] == "reference":
            steps = data["reference"][parts[1]]["steps"]
            if int(parts[3]) >= len(steps):
                raise SpecError(f"{path}: the scenario's {parts[1]} reference has {len(steps)} step(s)")
        _set(data, parts, value)
    if per:
        data.setdefault("uncertainty", {})["per_coefficient"] = per
    data["laws"] = {"velocity": run["velocity_law"], "altitude": run["altitude_law"]}
    return parse_scenario(data, f"{spec.name}#run{run['run_id']}")
