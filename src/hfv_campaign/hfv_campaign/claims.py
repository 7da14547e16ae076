"""Paired comparisons of two laws from campaign results, and the paper's claims C1-C5 as one
use of them (issue 13's claims table).

``compare(rows, law, baseline)``: any law against any other on the same draws (paired by
``sample``; a law's rows are those that fly it on both channels), on one plant: per measure
the medians, IQRs, paired differences and Wilcoxon test below, and the bounded fractions with
the sign test; ``split`` by a row column when the rows have it (``groups``: all draws, and
for a boolean column such as ``flyable`` the draws where it holds, for a categorical one such
as ``family`` one group per value). The scorecard (hfv_campaign.scorecard) reports these.

``claims(heldout_rows, stability_rows, claim2)`` -> one dict per claim: its measurements,
the verdict (holds / holds only when ... / does not hold) and why, for the pair ``LAWS``
(HB, the paper's law, against TBC):

* C1 smaller tracking errors under uncertainty: uncertain-phase RMS errors of V and h;
* C4 smooth inputs: uncertain-phase total variation of Phi and delta_e;
* C5 smoother flexible states: uncertain-phase standard deviation of eta1, eta2;
  for each: medians and IQRs of each law over the runs both flew bounded, the paired
  differences HB - TBC (median, fraction HB smaller) and the two-sided Wilcoxon
  signed-rank p-value; and the fraction bounded of each law, with the exact two-sided
  sign test on the samples where one law stays bounded and the other departs;
* C3 larger stable region: the fraction of each law's gain grid that stays bounded
  (stability_altitude / stability_velocity studies), per study and plant;
* C2 one learned scalar is cheaper: the control-step cost ratio, conventional FWNN
  (W, c, b adapted) over HB, per channel (benchmarks/control_step.py).

A comparison "HB smaller" (the first law's) is decided at ``ALPHA``: smaller (median
difference < 0 and p < ALPHA), larger (> 0 and p < ALPHA), or not distinguishable.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from scipy import stats

ALPHA = 0.01
#: the claims table's pair: the paper's law, then the baseline it is claimed to beat
LAWS = ("hb", "tbc")
METRICS = {
    "C1": (("velocity_rms_uncertain", "RMS V error under uncertainty, ft/s"),
           ("altitude_rms_uncertain", "RMS h error under uncertainty, ft")),
    "C4": (("throttle_tv_uncertain", "total variation of Phi under uncertainty"),
           ("elevator_tv_uncertain", "total variation of delta_e under uncertainty, rad")),
    "C5": (("eta1_std_uncertain", "std of eta1 under uncertainty"),
           ("eta2_std_uncertain", "std of eta2 under uncertainty")),
}
#: every paired measure of the claims: row column -> what it is
MEASURES = {m: label for claim in ("C1", "C4", "C5") for m, label in METRICS[claim]}
#: the same, short, for the tables that put several measures in one cell
SHORT = {"velocity_rms_uncertain": "V RMS", "altitude_rms_uncertain": "h RMS", "throttle_tv_uncertain": "TV Phi",
         "elevator_tv_uncertain": "TV delta_e", "eta1_std_uncertain": "std eta1", "eta2_std_uncertain": "std eta2"}
#: the row column that splits the draws a reference can fly from the others (hfv_campaign.engine)
SPLIT = "flyable"
TITLES = {"C1": "smaller tracking errors under uncertainty", "C2": "one learned scalar is cheaper",
          "C3": "larger stable region", "C4": "smooth inputs", "C5": "smoother flexible states"}


def read_rows(results_dir) -> list:
    """The rows of a campaign (DIR/results.parquet), as dicts."""
    import pyarrow.parquet as pq

    path = Path(results_dir) / "results.parquet"
    if not path.is_file():
        raise FileNotFoundError(f"no {path}: run the campaign first")
    return pq.read_table(path).to_pylist()


def pair_label(row: dict) -> str:
    """The name a row's law pair goes by: the law, when it flies both channels, else
    "velocity/altitude" (e.g. ``hb/hb_robust``: HB's velocity law, hb_robust's altitude law)."""
    v, h = row["velocity_law"], row["altitude_law"]
    return v if v == h else f"{v}/{h}"


def law_rows(rows: list, law: str, plant: str = "flexible") -> dict:
    """sample -> the row of ``law`` (a ``pair_label``: one law on both channels, or a pair) on ``plant``."""
    out = {}
    for r in rows:
        if pair_label(r) == law and r["plant"] == plant:
            if r["sample"] in out:
                raise ValueError(f"two {law} rows of sample {r['sample']} on the {plant} plant: "
                                 f"the claims need one pair of laws per sample")
            out[r["sample"]] = r
    return out


def groups(rows: list, by: str | None = None) -> dict:
    """label -> the rows of a group: 'all' draws, and if the rows have a column ``by``: for a
    boolean column the rows where it is true (label ``by``), for any other one group per value
    (label the value). Without ``by``, or if no row has it: all draws only."""
    out = {"all": rows}
    if not by or not any(by in r for r in rows):
        return out
    values = [r.get(by) for r in rows]
    if all(isinstance(v, bool) or v is None for v in values):
        out[by] = [r for r in rows if r.get(by) is True]
    else:
        for v in sorted({v for v in values if v is not None}, key=str):
            out[str(v)] = [r for r in rows if r.get(by) == v]
    return out


def _quartiles(x) -> dict:
    q1, med, q3 = np.percentile(x, [25, 50, 75]) if len(x) else (math.nan,) * 3
    return {"median": float(med), "iqr": [float(q1), float(q3)]}


def bounded_comparison(a: dict, b: dict, laws: tuple = LAWS) -> dict:
    """Fraction bounded of each law (``a`` flies laws[0], ``b`` laws[1]) over the shared
    samples, the discordant samples and the exact two-sided sign test on them (binomial, p = 1/2)."""
    shared = sorted(set(a) & set(b))
    fa = [bool(a[s]["bounded"]) for s in shared]
    fb = [bool(b[s]["bounded"]) for s in shared]
    only_a = sum(x and not y for x, y in zip(fa, fb))
    only_b = sum(y and not x for x, y in zip(fa, fb))
    n = only_a + only_b
    p = float(stats.binomtest(only_a, n, 0.5).pvalue) if n else 1.0
    return {"samples": len(shared), "bounded": {laws[0]: float(np.mean(fa)) if fa else math.nan,
                                                laws[1]: float(np.mean(fb)) if fb else math.nan},
            f"only_{laws[0]}_bounded": only_a, f"only_{laws[1]}_bounded": only_b, "p_sign": p}


def paired(a: dict, b: dict, metric: str, laws: tuple = LAWS) -> dict:
    """laws[0] (rows ``a``) vs laws[1] (``b``) on one metric over the samples both flew
    bounded (finite values)."""
    shared = [s for s in sorted(set(a) & set(b)) if a[s]["bounded"] and b[s]["bounded"]
              and math.isfinite(a[s][metric]) and math.isfinite(b[s][metric])]
    x = np.array([a[s][metric] for s in shared], dtype=float)
    y = np.array([b[s][metric] for s in shared], dtype=float)
    d = x - y
    p = float(stats.wilcoxon(d).pvalue) if len(d) and np.any(d != 0) else 1.0
    med = float(np.median(d)) if len(d) else math.nan
    if len(d) and p < ALPHA and med < 0:
        outcome = "smaller"
    elif len(d) and p < ALPHA and med > 0:
        outcome = "larger"
    else:
        outcome = "not distinguishable"
    return {"metric": metric, "pairs": len(d), laws[0]: _quartiles(x), laws[1]: _quartiles(y),
            "diff": {**_quartiles(d), f"{laws[0]}_smaller": float(np.mean(d < 0)) if len(d) else math.nan},
            "p_wilcoxon": p, "outcome": outcome}


def compare(rows: list, law: str, baseline: str, metrics, plant: str = "flexible", split: str | None = None) -> dict:
    """``law`` against ``baseline`` on the same draws, per group of ``groups(rows, split)``:
    {group: {"bounded": bounded_comparison, "measures": {column: paired}}}; ``metrics`` the
    row columns compared."""
    laws = (law, baseline)
    out = {}
    for label, grp in groups(rows, split).items():
        a, b = law_rows(grp, law, plant), law_rows(grp, baseline, plant)
        out[label] = {"bounded": bounded_comparison(a, b, laws),
                      "measures": {m: paired(a, b, m, laws) for m in metrics}}
    return out


def _name(law: str) -> str:
    return law.upper()


def _verdict(parts: list, labels: list, law: str = LAWS[0]) -> tuple:
    """(verdict, why) from the outcomes of a claim's metrics ('smaller' supports it)."""
    good = [lab for p, lab in zip(parts, labels) if p["outcome"] == "smaller"]
    if len(good) == len(parts):
        return "holds", f"{_name(law)} smaller on every measure"
    if not good:
        worse = [lab for p, lab in zip(parts, labels) if p["outcome"] == "larger"]
        return "does not hold", (f"{_name(law)} larger: " + "; ".join(worse)) if worse else \
            "no measure distinguishes the laws"
    return f"holds only for {', '.join(good)}", "the other measures: " + "; ".join(
        f"{lab} {p['outcome']}" for p, lab in zip(parts, labels) if p["outcome"] != "smaller")


def paired_claim(rows: list, claim: str, plant: str = "flexible", laws: tuple = LAWS) -> dict:
    a, b = law_rows(rows, laws[0], plant), law_rows(rows, laws[1], plant)
    parts = [paired(a, b, m, laws) for m, _ in METRICS[claim]]
    labels = [lab for _, lab in METRICS[claim]]
    verdict, why = _verdict(parts, labels, laws[0])
    out = {"claim": claim, "title": TITLES[claim], "measures": dict(zip(labels, parts)),
           "verdict": verdict, "why": why}
    if claim == "C1":
        bc = bounded_comparison(a, b, laws)
        only_a, only_b = bc[f"only_{laws[0]}_bounded"], bc[f"only_{laws[1]}_bounded"]
        out["bounded"] = bc
        if bc["p_sign"] < ALPHA and only_b > only_a:
            out["verdict"] = "does not hold"
            out["why"] = f"{_name(laws[0])} departs more often; among the runs both keep bounded: {verdict} ({why})"
        elif bc["p_sign"] < ALPHA and only_a > only_b:
            out["why"] += f"; {_name(laws[0])} departs less often"
    return out


def stable_region(studies: dict, laws: tuple = LAWS) -> dict:
    """C3 from stability-grid studies ({name: rows}): per study and plant, the fraction of each
    law's grid points that stay bounded."""
    cells = {}
    for name, rows in studies.items():
        for r in rows:
            law = r["velocity_law"] if r["velocity_law"] == r["altitude_law"] else None
            if law in laws:
                cells.setdefault(f"{name}, {r['plant']}", {}).setdefault(law, []).append(bool(r["bounded"]))
    where = {k: {law: {"bounded": float(np.mean(v)), "points": len(v)} for law, v in d.items()}
             for k, d in cells.items() if all(law in d for law in laws)}
    larger = [k for k, d in where.items() if d[laws[0]]["bounded"] > d[laws[1]]["bounded"]]
    if where and len(larger) == len(where):
        verdict = "holds"
    elif larger:
        verdict = f"holds only for {'; '.join(larger)}"
    else:
        verdict = "does not hold"
    return {"claim": "C3", "title": TITLES["C3"], "grids": where, "verdict": verdict,
            "why": f"{_name(laws[0])}'s bounded fraction of its gain grid against {_name(laws[1])}'s, per study and plant"}


def cheaper(claim2: dict) -> dict:
    """C2 from benchmarks/control_step.py's ``claim2``: {channel: {hb, conventional, ratio}}."""
    ratios = {ch: float(c["ratio"]) for ch, c in claim2.items()}
    ok = [ch for ch, r in ratios.items() if r > 1.0]
    verdict = "holds" if len(ok) == len(ratios) and ratios else (
        f"holds only for {', '.join(ok)}" if ok else "does not hold")
    return {"claim": "C2", "title": TITLES["C2"], "ratios": ratios,
            "step_us": {ch: {"hb": c["hb"]["median_us"], "conventional": c["conventional"]["median_us"]}
                        for ch, c in claim2.items()},
            "verdict": verdict, "why": "median control step, conventional FWNN (W, c, b adapted) / HB"}


def claims(heldout: list, stability: dict | None = None, claim2: dict | None = None,
           plant: str = "flexible", laws: tuple = LAWS) -> list:
    """Every claim that the given results measure, in order C1-C5 (C2 is HB's own)."""
    out = [paired_claim(heldout, "C1", plant, laws)]
    if claim2:
        out.append(cheaper(claim2))
    if stability:
        out.append(stable_region(stability, laws))
    out += [paired_claim(heldout, c, plant, laws) for c in ("C4", "C5")]
    return out


def _fmt(v: float) -> str:
    return f"{v:.3g}"


def measure_text(m: dict, laws: tuple = LAWS) -> str:
    """One paired measure (``paired``) in words."""
    (x, y), (A, B) = laws, map(_name, laws)
    if not m["pairs"]:  # no statistic of an empty set: say so, not "median nan"
        return f"no draw that {A} and {B} both keep bounded: nothing to pair"
    return (f"median {_fmt(m[x]['median'])} vs {_fmt(m[y]['median'])} (IQR {_fmt(m[x]['iqr'][0])}-"
            f"{_fmt(m[x]['iqr'][1])} vs {_fmt(m[y]['iqr'][0])}-{_fmt(m[y]['iqr'][1])}), paired {A}−{B} median "
            f"{_fmt(m['diff']['median'])}, {A} smaller in {m['diff'][f'{x}_smaller']:.0%} of {m['pairs']}, "
            f"Wilcoxon p = {m['p_wilcoxon']:.2g}")


def bounded_text(b: dict, laws: tuple = LAWS) -> str:
    """One bounded comparison (``bounded_comparison``) in words."""
    (x, y), (A, B) = laws, map(_name, laws)
    return (f"bounded: {A} {b['bounded'][x]:.0%}, {B} {b['bounded'][y]:.0%} of {b['samples']} (only {A} "
            f"{b[f'only_{x}_bounded']}, only {B} {b[f'only_{y}_bounded']}, sign test p = {b['p_sign']:.2g})")


def table(results: list, command: str, laws: tuple = LAWS) -> str:
    """The claims table (Markdown): claim, measurement, verdict."""
    (x, y), (A, B) = laws, map(_name, laws)
    lines = [f"| claim | measurement ({A} vs {B}) | verdict |", "|---|---|---|"]
    for c in results:
        if "measures" in c:
            cells = [f"{label}: {measure_text(m, laws)}" for label, m in c["measures"].items()]
            if "bounded" in c:
                cells.append(bounded_text(c["bounded"], laws))
            text = "; ".join(cells)
        elif c["claim"] == "C2":
            text = "; ".join(f"{ch}: HB {c['step_us'][ch]['hb']:.1f} µs, conventional "
                             f"{c['step_us'][ch]['conventional']:.1f} µs, ratio {r:.2f}"
                             for ch, r in c["ratios"].items())
        else:
            text = "; ".join(f"{k}: bounded {A} {d[x]['bounded']:.0%} of {d[x]['points']}, {B} "
                             f"{d[y]['bounded']:.0%} of {d[y]['points']}" for k, d in c["grids"].items())
        lines.append(f"| {c['claim']} {c['title']} | {text} | **{c['verdict']}**: {c['why']} |")
    lines.append(f"\n`{command}`")
    return "\n".join(lines)


def comparison_table(by_group: dict, law: str, base: str, labels: dict) -> list:
    """Markdown lines: one ``compare`` of ``law`` against ``base``, a row per measure (``labels``:
    column -> what it is) and one for the bounded fractions, a column per group of draws."""
    lines = ["| measure | " + " | ".join(f"{g} draws" for g in by_group) + " |", "|---" * (1 + len(by_group)) + "|"]
    for m, what in labels.items():
        lines.append(f"| {what} | " + " | ".join(
            f"**{c['measures'][m]['outcome']}**: {measure_text(c['measures'][m], (law, base))}" if m in c["measures"]
            else "-" for c in by_group.values()) + " |")
    lines.append("| bounded | " + " | ".join(bounded_text(c["bounded"], (law, base)) for c in by_group.values()) + " |")
    return lines


def laws_of(rows: list) -> list:
    """The law pairs of the rows (``pair_label``), in the rows' order (the spec's)."""
    return list(dict.fromkeys(map(pair_label, rows)))


def oracle_of(law: str, laws: list) -> str | None:
    """The name of ``law``'s oracle version (hfv_control.laws.oracle) if ``laws`` has it."""
    from hfv_control.laws.oracle import SUFFIX

    return law + SUFFIX if not law.endswith(SUFFIX) and law + SUFFIX in laws else None


def bound_rows(rows: list) -> list:
    """The oracle bound as a law of its own: one row per draw (sample, plant) from the bound's
    columns that every row carries (hfv_campaign.engine.BOUND_COLUMNS: bounded = flyable, its
    RMS errors under their plain names), so that ``compare`` pairs any law with it."""
    from .engine import BOUND_COLUMNS, BOUND_LAW

    out = {}
    for r in rows:
        if SPLIT in r and (r["sample"], r["plant"]) not in out:
            out[r["sample"], r["plant"]] = {
                "sample": r["sample"], "plant": r["plant"], "velocity_law": BOUND_LAW, "altitude_law": BOUND_LAW,
                "bounded": bool(r[SPLIT]), SPLIT: r[SPLIT],
                **{c[len("bound_"):]: r[c] for c in BOUND_COLUMNS if c.startswith("bound_") and c in r}}
    return list(out.values())


def family_report(rows: list, plant: str = "flexible", pair: tuple = LAWS) -> dict:
    """One family's campaign (every law on the same draws) against what its draws allow, on all
    draws and on the flyable ones (``SPLIT``): the draws, how many are flyable and how many
    the authority screen calls within authority; each law's bounded count; each law against
    its oracle version (every measure) and against the bound (the measures the bound's
    columns have); the claims C1, C4, C5 for ``pair`` (when the rows fly both). JSON-ready."""
    from .engine import BOUND_COLUMNS, BOUND_LAW

    mine = [r for r in rows if r["plant"] == plant]
    every = laws_of(mine)
    ref = bound_rows(mine)
    plain = groups(mine, SPLIT)
    report = {"family": ", ".join(sorted({str(r.get("family")) for r in mine})), "plant": plant, "laws": every,
              "bound_law": BOUND_LAW,
              "draws": {g: len(_one_per_draw(grp)) for g, grp in plain.items()},
              "within_authority": {g: sum(map(_within, _one_per_draw(grp))) for g, grp in plain.items()},
              "bounded": {g: {law: _count(grp, law, plant) for law in every + ([BOUND_LAW] if ref else [])}
                          for g, grp in groups(mine + ref, SPLIT).items()}}
    report["oracle"] = {law: {"oracle": oracle_of(law, every),
                              "compare": compare(mine, law, oracle_of(law, every), list(MEASURES), plant, SPLIT)}
                        for law in every if oracle_of(law, every)}
    reach = [m for m in MEASURES if "bound_" + m in BOUND_COLUMNS]
    report["bound"] = {law: compare(mine + ref, law, BOUND_LAW, reach, plant, SPLIT) for law in every} if ref else {}
    report["pair"] = list(pair)
    report["claims"] = {g: [paired_claim(grp, c, plant, pair) for c in ("C1", "C4", "C5")]
                        for g, grp in plain.items()} if all(p in every for p in pair) else {}
    return report


def _one_per_draw(rows: list) -> list:
    return list({(r["sample"], r["plant"]): r for r in rows}.values())


def _within(row: dict) -> bool:
    """The authority screen finds a trim inside the limits at every instant (no first instant beyond)."""
    t = row.get("screen_beyond_t")
    return t is not None and math.isnan(t)


def _count(rows: list, law: str, plant: str) -> dict:
    mine = law_rows(rows, law, plant)
    return {"bounded": sum(bool(r["bounded"]) for r in mine.values()), "runs": len(mine)}
