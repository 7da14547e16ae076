"""The verdict's figures per family, from the family reports (claims.family_report, as JSON):

* families_flyable.png: the share of each family's draws the bound flies (flyable), and the
  share the authority screen calls within authority;
* families_bounded.png: each law's bounded share per family beside the bound's, on all draws
  and on the flyable ones;
* families_gaps.png: each law's gap to its oracle and to the bound on the flyable draws: the
  bounded draws it is short of them, and its paired median RMS errors minus theirs.
"""
from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .claims import METRICS, SHORT, SPLIT  # noqa: E402


def _save(fig, path: Path, rect=None) -> Path:
    fig.tight_layout(**({"rect": rect} if rect else {}))
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def _group(r: dict) -> str:
    return SPLIT if SPLIT in r["draws"] else "all"


def _share(c: dict) -> float:
    return c["bounded"] / c["runs"] if c["runs"] else math.nan


def _bars(ax, names: list, series: dict, ylabel: str) -> None:
    """Grouped bars: one group per name, one bar per series (label -> values)."""
    x = np.arange(len(names))
    width = 0.8 / max(1, len(series))
    for i, (label, values) in enumerate(series.items()):
        ax.bar(x + (i - (len(series) - 1) / 2) * width, values, width, label=label,
               hatch="//" if label.startswith("bound") else None)
    ax.set_xticks(x, names, fontsize=8)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3, axis="y")
    ax.axhline(0.0, color="k", lw=0.6)


def _names(reports: dict) -> list:
    return [f"{r['family']}\n({s})" for s, r in reports.items()]


def flyable(reports: dict, out: Path) -> Path:
    fig, ax = plt.subplots(figsize=(8, 4))
    n = [r["draws"]["all"] for r in reports.values()]
    _bars(ax, _names(reports), {
        "flyable (the bound keeps it bounded)": [r["draws"].get(SPLIT, math.nan) / k for r, k in zip(reports.values(), n)],
        "within authority (the screen)": [r["within_authority"]["all"] / k for r, k in zip(reports.values(), n)]},
        "share of the family's draws")
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=8, loc="lower left")
    ax.set_title("What each family's draws allow", fontsize=10)
    return _save(fig, out / "families_flyable.png")


def bounded(reports: dict, out: Path) -> Path:
    laws = list(dict.fromkeys(law for r in reports.values() for law in (*r["laws"], r["bound_law"])
                              if law in r["bounded"]["all"]))
    fig, axes = plt.subplots(1, 2, figsize=(14, 4.5), sharey=True)
    for ax, g, title in ((axes[0], "all", "all draws"), (axes[1], SPLIT, "flyable draws")):
        _bars(ax, _names(reports), {law: [_share(r["bounded"][g][law]) if g in r["bounded"] and law in r["bounded"][g]
                                          else math.nan for r in reports.values()] for law in laws},
              f"bounded share, {title}")
        ax.set_ylim(0, 1.05)
        ax.set_title(f"Each law's bounded share per family, {title} (hatched: the bound)", fontsize=10)
    axes[0].legend(fontsize=8, loc="lower left")
    return _save(fig, out / "families_bounded.png")


def gaps(reports: dict, out: Path) -> Path:
    """Per law with an oracle, and per law against the bound: short-of counts and paired medians."""
    tracking = [m for m, _ in METRICS["C1"]]
    series = {}
    for study, r in reports.items():
        g = _group(r)
        for law in r["laws"]:
            o = r["oracle"].get(law)
            if o:
                c = o["compare"][g]
                series.setdefault(f"{law} − {o['oracle']}", {})[study] = (
                    c["bounded"][f"only_{o['oracle']}_bounded"], [c["measures"][m]["diff"]["median"] for m in tracking])
            b = r["bound"].get(law)
            if b:
                c = b[g]
                series.setdefault(f"{law} − {r['bound_law']}", {})[study] = (
                    c["bounded"][f"only_{r['bound_law']}_bounded"],
                    [c["measures"][m]["diff"]["median"] if m in c["measures"] else math.nan for m in tracking])
    fig, axes = plt.subplots(1, 1 + len(tracking), figsize=(6 * (1 + len(tracking)), 4.8))
    names = _names(reports)
    _bars(axes[0], names, {k: [v.get(s, (math.nan,))[0] for s in reports] for k, v in series.items()},
          "flyable draws it keeps bounded short of the other (count)")
    axes[0].set_title("Bounded draws short of the oracle / the bound (flyable draws)", fontsize=10)
    for i, m in enumerate(tracking):
        _bars(axes[1 + i], names, {k: [v[s][1][i] if s in v else math.nan for s in reports] for k, v in series.items()},
              f"paired median {SHORT[m]} difference")
        axes[1 + i].set_title(f"{SHORT[m]}: law minus oracle / bound, draws both keep bounded", fontsize=10)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 6), fontsize=8)
    return _save(fig, out / "families_gaps.png", rect=(0, 0.08, 1, 1))


def family_figures(reports: dict, out: Path) -> list:
    """The three figures of the module docstring, written to ``out``."""
    out = Path(out)
    return [flyable(reports, out), bounded(reports, out), gaps(reports, out)]
