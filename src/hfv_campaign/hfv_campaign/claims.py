"""The paper's claims C1-C5 measured from campaign results (issue 13's claims table).

``claims(heldout_rows, stability_rows, claim2)`` -> one dict per claim: its measurements,
the verdict (holds / holds only when ... / does not hold) and why. HB and TBC are compared
on the same draws (paired by ``sample``; a law's rows are those that fly it on both
channels), on one plant:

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

A comparison "HB smaller" is decided at ``ALPHA``: smaller (median difference < 0 and
p < ALPHA), larger (> 0 and p < ALPHA), or not distinguishable.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from scipy import stats

ALPHA = 0.01
LAWS = ("hb", "tbc")
METRICS = {
    "C1": (("velocity_rms_uncertain", "RMS V error 50-100 s, ft/s"),
           ("altitude_rms_uncertain", "RMS h error 50-100 s, ft")),
    "C4": (("throttle_tv_uncertain", "total variation of Phi 50-100 s"),
           ("elevator_tv_uncertain", "total variation of delta_e 50-100 s, rad")),
    "C5": (("eta1_std_uncertain", "std of eta1 50-100 s"),
           ("eta2_std_uncertain", "std of eta2 50-100 s")),
}
TITLES = {"C1": "smaller tracking errors under uncertainty", "C2": "one learned scalar is cheaper",
          "C3": "larger stable region", "C4": "smooth inputs", "C5": "smoother flexible states"}


def read_rows(results_dir) -> list:
    """The rows of a campaign (DIR/results.parquet), as dicts."""
    import pyarrow.parquet as pq

    path = Path(results_dir) / "results.parquet"
    if not path.is_file():
        raise FileNotFoundError(f"no {path}: run the campaign first")
    return pq.read_table(path).to_pylist()


def law_rows(rows: list, law: str, plant: str = "flexible") -> dict:
    """sample -> the row of ``law`` (flying both channels) on ``plant``."""
    out = {}
    for r in rows:
        if r["velocity_law"] == law and r["altitude_law"] == law and r["plant"] == plant:
            if r["sample"] in out:
                raise ValueError(f"two {law} rows of sample {r['sample']} on the {plant} plant: "
                                 f"the claims need one pair of laws per sample")
            out[r["sample"]] = r
    return out


def _quartiles(x) -> dict:
    q1, med, q3 = np.percentile(x, [25, 50, 75]) if len(x) else (math.nan,) * 3
    return {"median": float(med), "iqr": [float(q1), float(q3)]}


def bounded_comparison(a: dict, b: dict) -> dict:
    """Fraction bounded of each law over the shared samples, the discordant samples and the
    exact two-sided sign test on them (binomial, p = 1/2)."""
    shared = sorted(set(a) & set(b))
    fa = [bool(a[s]["bounded"]) for s in shared]
    fb = [bool(b[s]["bounded"]) for s in shared]
    only_a = sum(x and not y for x, y in zip(fa, fb))
    only_b = sum(y and not x for x, y in zip(fa, fb))
    n = only_a + only_b
    p = float(stats.binomtest(only_a, n, 0.5).pvalue) if n else 1.0
    return {"samples": len(shared), "bounded": {LAWS[0]: float(np.mean(fa)) if fa else math.nan,
                                                LAWS[1]: float(np.mean(fb)) if fb else math.nan},
            "only_hb_bounded": only_a, "only_tbc_bounded": only_b, "p_sign": p}


def paired(a: dict, b: dict, metric: str) -> dict:
    """HB vs TBC on one metric over the samples both flew bounded (finite values)."""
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
    return {"metric": metric, "pairs": len(d), LAWS[0]: _quartiles(x), LAWS[1]: _quartiles(y),
            "diff": {**_quartiles(d), "hb_smaller": float(np.mean(d < 0)) if len(d) else math.nan},
            "p_wilcoxon": p, "outcome": outcome}


def _verdict(parts: list, labels: list) -> tuple:
    """(verdict, why) from the outcomes of a claim's metrics ('smaller' supports it)."""
    good = [lab for p, lab in zip(parts, labels) if p["outcome"] == "smaller"]
    if len(good) == len(parts):
        return "holds", "HB smaller on every measure"
    if not good:
        worse = [lab for p, lab in zip(parts, labels) if p["outcome"] == "larger"]
        return "does not hold", ("HB larger: " + "; ".join(worse)) if worse else "no measure distinguishes the laws"
    return f"holds only for {', '.join(good)}", "the other measures: " + "; ".join(
        f"{lab} {p['outcome']}" for p, lab in zip(parts, labels) if p["outcome"] != "smaller")


def paired_claim(rows: list, claim: str, plant: str = "flexible") -> dict:
    a, b = law_rows(rows, LAWS[0], plant), law_rows(rows, LAWS[1], plant)
    parts = [paired(a, b, m) for m, _ in METRICS[claim]]
    labels = [lab for _, lab in METRICS[claim]]
    verdict, why = _verdict(parts, labels)
    out = {"claim": claim, "title": TITLES[claim], "measures": dict(zip(labels, parts)),
           "verdict": verdict, "why": why}
    if claim == "C1":
        bc = bounded_comparison(a, b)
        out["bounded"] = bc
        if bc["p_sign"] < ALPHA and bc["only_tbc_bounded"] > bc["only_hb_bounded"]:
            out["verdict"] = "does not hold"
            out["why"] = f"HB departs more often; among the runs both keep bounded: {verdict} ({why})"
        elif bc["p_sign"] < ALPHA and bc["only_hb_bounded"] > bc["only_tbc_bounded"]:
            out["why"] += "; HB departs less often"
    return out


def stable_region(studies: dict) -> dict:
    """C3 from stability-grid studies ({name: rows}): per study and plant, the fraction of each
    law's grid points that stay bounded."""
    cells = {}
    for name, rows in studies.items():
        for r in rows:
            law = r["velocity_law"] if r["velocity_law"] == r["altitude_law"] else None
            if law in LAWS:
                cells.setdefault(f"{name}, {r['plant']}", {}).setdefault(law, []).append(bool(r["bounded"]))
    where = {k: {law: {"bounded": float(np.mean(v)), "points": len(v)} for law, v in d.items()}
             for k, d in cells.items() if all(law in d for law in LAWS)}
    larger = [k for k, d in where.items() if d[LAWS[0]]["bounded"] > d[LAWS[1]]["bounded"]]
    if where and len(larger) == len(where):
        verdict = "holds"
    elif larger:
        verdict = f"holds only for {'; '.join(larger)}"
    else:
        verdict = "does not hold"
    return {"claim": "C3", "title": TITLES["C3"], "grids": where, "verdict": verdict,
            "why": "HB's bounded fraction of its gain grid against TBC's, per study and plant"}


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
           plant: str = "flexible") -> list:
    """Every claim that the given results measure, in order C1-C5."""
    out = [paired_claim(heldout, "C1", plant)]
    if claim2:
        out.append(cheaper(claim2))
    if stability:
        out.append(stable_region(stability))
    out += [paired_claim(heldout, c, plant) for c in ("C4", "C5")]
    return out


def _fmt(v: float) -> str:
    return f"{v:.3g}"


def table(results: list, command: str) -> str:
    """The claims table (Markdown): claim, measurement, verdict."""
    lines = ["| claim | measurement (HB vs TBC) | verdict |", "|---|---|---|"]
    for c in results:
        if "measures" in c:
            cells = []
            for label, m in c["measures"].items():
                cells.append(f"{label}: median {_fmt(m['hb']['median'])} vs {_fmt(m['tbc']['median'])} "
                             f"(IQR {_fmt(m['hb']['iqr'][0])}-{_fmt(m['hb']['iqr'][1])} vs "
                             f"{_fmt(m['tbc']['iqr'][0])}-{_fmt(m['tbc']['iqr'][1])}), paired HB−TBC median "
                             f"{_fmt(m['diff']['median'])}, HB smaller in {m['diff']['hb_smaller']:.0%} of "
                             f"{m['pairs']}, Wilcoxon p = {m['p_wilcoxon']:.2g}")
            if "bounded" in c:
                b = c["bounded"]
                cells.append(f"bounded: HB {b['bounded']['hb']:.0%}, TBC {b['bounded']['tbc']:.0%} of "
                             f"{b['samples']} (only HB {b['only_hb_bounded']}, only TBC {b['only_tbc_bounded']}, "
                             f"sign test p = {b['p_sign']:.2g})")
            text = "; ".join(cells)
        elif c["claim"] == "C2":
            text = "; ".join(f"{ch}: HB {c['step_us'][ch]['hb']:.1f} µs, conventional "
                             f"{c['step_us'][ch]['conventional']:.1f} µs, ratio {r:.2f}"
                             for ch, r in c["ratios"].items())
        else:
            text = "; ".join(f"{k}: bounded HB {d['hb']['bounded']:.0%} of {d['hb']['points']}, TBC "
                             f"{d['tbc']['bounded']:.0%} of {d['tbc']['points']}" for k, d in c["grids"].items())
        lines.append(f"| {c['claim']} {c['title']} | {text} | **{c['verdict']}**: {c['why']} |")
    lines.append(f"\n`{command}`")
    return "\n".join(lines)
