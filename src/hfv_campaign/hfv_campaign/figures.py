"""Figures of a campaign's table (PNG, matplotlib Agg): robustness distributions, stability maps."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .spec import Spec  # noqa: E402

METRICS = (("altitude_rms", "RMS |h - h_ref| (ft)"), ("velocity_rms", "RMS |V - V_ref| (ft/s)"),
           ("altitude_max", "max |h - h_ref| (ft)"), ("velocity_max", "max |V - V_ref| (ft/s)"))


def columns(table) -> dict:
    """Column name -> numpy array (list columns as object arrays)."""
    import pyarrow as pa

    return {name: np.array(table.column(name).to_pylist(),
                           dtype=object if pa.types.is_list(table.schema.field(name).type) else None)
            for name in table.column_names}


def _label(c: dict, i: int) -> str:
    v, a = c["velocity_law"][i], c["altitude_law"][i]
    return v if v == a else f"{v}/{a}"


def robustness(table, spec: Spec, out: Path) -> list:
    """ECDF of each error metric per phase and law, fraction bounded, paired differences."""
    c = columns(table)
    labels = np.array([_label(c, i) for i in range(len(c["run_id"]))])
    laws = list(dict.fromkeys(labels))
    written = []
    fig, axes = plt.subplots(2, 4, figsize=(16, 7))
    for col, (metric, title) in enumerate(METRICS):
        for row, phase in enumerate(("nominal", "uncertain")):
            ax = axes[row, col]
            same = []
            for law in laws:
                sel = labels == law
                x = np.sort(c[f"{metric}_{phase}"][sel & c["bounded"]].astype(float))
                frac = np.mean(c["bounded"][sel])
                if x.size and x[-1] - x[0] <= 1e-9 * abs(x[-1]):   # no spread: the same in every run
                    same.append(f"{law}: {x[0]:.4g} in every bounded run")
                elif x.size:
                    ax.step(x, np.arange(1, x.size + 1) / sel.sum(), where="post",
                            label=f"{law} ({100 * frac:.0f} % bounded)")
            if same:
                ax.text(0.05, 0.5, "\n".join(same), transform=ax.transAxes, fontsize=8)
            if not same:
                ax.set_xscale("log")
            ax.set_ylim(0, 1)
            ax.set_title(f"{phase}: {title}", fontsize=9)
            ax.grid(alpha=0.3)
            if col == 0:
                ax.set_ylabel("fraction of realisations")
    for ax in axes.ravel():
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8, loc="lower right")
            break
    fig.suptitle(f"{spec.name}: ECDF over {len(set(c['sample']))} seeded realisations (bounded runs; "
                 f"a curve ending below 1 = the unbounded fraction)", fontsize=10)
    fig.tight_layout()
    path = out / "robustness_ecdf.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)
    if len(laws) == 2:
        written.append(_paired(c, labels, laws, spec, out))
    return written


def _paired(c: dict, labels, laws, spec: Spec, out: Path) -> Path:
    """Per realisation, law 0 minus law 1 (same seed, same plant)."""
    fig, axes = plt.subplots(1, 4, figsize=(16, 3.8))
    for ax, (metric, title) in zip(axes, METRICS[:2] + METRICS[2:]):
        for phase, colour in (("nominal", "tab:blue"), ("uncertain", "tab:red")):
            key = f"{metric}_{phase}"
            vals = {}
            for law in laws:
                sel = (labels == law) & c["bounded"]
                vals[law] = dict(zip(zip(c["sample"][sel], c["plant"][sel]), c[key][sel].astype(float)))
            common = sorted(set(vals[laws[0]]) & set(vals[laws[1]]))
            d = np.array([vals[laws[0]][k] - vals[laws[1]][k] for k in common])
            if d.size and np.ptp(d) <= 1e-9 * np.max(np.abs(d)):
                ax.text(0.02, 0.9, f"{phase}: {d[0]:+.3g} in every realisation", transform=ax.transAxes,
                        fontsize=7, color=colour)
            elif d.size:
                ax.hist(d, bins=30, alpha=0.6, color=colour,
                        label=f"{phase}: {laws[0]} better in {100 * np.mean(d < 0):.0f} % (n={d.size})")
        ax.axvline(0, color="k", lw=0.8)
        ax.set_title(f"{laws[0]} - {laws[1]}: {title}", fontsize=9)
        ax.legend(fontsize=7)
    fig.suptitle(f"{spec.name}: paired differences per realisation (both bounded)", fontsize=10)
    fig.tight_layout()
    path = out / "robustness_paired.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def stability(table, spec: Spec, out: Path) -> list:
    """Per law pair and plant: the grid of the pair's two axes, diverged cells marked, colour = RMS."""
    c = columns(table)
    metric = "velocity_rms_uncertain" if any(a.path.startswith("gains.velocity") for p in spec.pairs
                                             for a in spec.axes(p)) else "altitude_rms_uncertain"
    if np.all(np.isnan(c[metric].astype(float))):
        metric = metric.replace("uncertain", "nominal")
    panels = [(pair, plant) for pair in spec.pairs for plant in spec.plants]
    fig, axes = plt.subplots(len(spec.plants), len(spec.pairs), figsize=(5.5 * len(spec.pairs),
                                                                        4.5 * len(spec.plants)),
                             squeeze=False, constrained_layout=True)
    vals = c[metric].astype(float)
    good = c["bounded"] & np.isfinite(vals)
    lo, hi = (np.nanmin(vals[good]), np.nanmax(vals[good])) if good.any() else (1e-3, 1.0)
    norm = matplotlib.colors.LogNorm(vmin=max(lo, 1e-6), vmax=max(hi, lo * 1.01, 1e-5))
    for pair, plant in panels:
        ax = axes[spec.plants.index(plant), spec.pairs.index(pair)]
        xa, ya = spec.axes(pair)[:2]
        sel = (c["velocity_law"] == pair.velocity) & (c["altitude_law"] == pair.altitude) & (c["plant"] == plant)
        x, y = c[xa.path][sel].astype(float), c[ya.path][sel].astype(float)
        ok, v = c["bounded"][sel], vals[sel]
        sc = ax.scatter(x[ok], y[ok], c=v[ok], norm=norm, cmap="viridis", s=140, marker="s")
        ax.scatter(x[~ok], y[~ok], marker="x", color="red", s=80)
        ax.scatter(*(_default(a.path) for a in (xa, ya)), marker="*", facecolor="none", edgecolor="k", s=260)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(xa.path.split(".")[-1])
        ax.set_ylabel(ya.path.split(".")[-1])
        ax.set_title(f"{pair.label}, {plant} plant: {int(ok.sum())}/{ok.size} bounded", fontsize=10)
    fig.colorbar(sc, ax=axes.ravel().tolist(), label=metric.replace("_", " ") + " (bounded runs)")
    fig.suptitle(f"{spec.name}: red x = diverged or left the envelope, star = the law's default gains",
                 fontsize=10)
    path = out / f"{spec.name}_map.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return [path]


def _default(path: str) -> float:
    """The default of gains.<channel>.<law>.<gain>."""
    from hfv_control.laws.base import law_class

    _, ch, law, gain = path.split(".")
    return float(law_class(ch, law).GAINS[gain].default)


def fwnn_size(table, spec: Spec, out: Path) -> list:
    """Tracking error and control-step cost against the FWNN size N, one line per centre
    layout: the mean over its runs at each N (other axes, e.g. the random layout's seeds, and
    samples), shaded from their min to max when they differ; bounded runs only."""
    c = columns(table)
    n_col = next(p for p in c if p.startswith("gains.") and p.endswith(".N"))
    lay_col = next((p for p in c if p.startswith("gains.") and p.endswith(".centres")), None)
    layouts = list(dict.fromkeys(c[lay_col])) if lay_col else ["lattice"]
    panels = (("altitude_rms_uncertain", "RMS |h - h_ref|, 50-100 s (ft)"),
              ("velocity_rms_uncertain", "RMS |V - V_ref|, 50-100 s (ft/s)"),
              ("altitude_step_us", "altitude law step, median (us)"),
              ("velocity_step_us", "velocity law step, median (us)"))
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    for ax, (metric, title) in zip(axes.ravel(), panels):
        for layout in layouts:
            sel = c["bounded"] & (c[lay_col] == layout if lay_col else True)
            Ns = np.array(sorted(set(c[n_col][sel].astype(float))))
            v = [c[metric][sel & (c[n_col] == N)].astype(float) for N in Ns]
            runs = max(len(x) for x in v)
            label = layout + (f" ({runs} seeds)" if runs > 1 else "")
            line, = ax.plot(Ns, [x.mean() for x in v], marker="o", label=label)
            if runs > 1:
                ax.fill_between(Ns, [x.min() for x in v], [x.max() for x in v], color=line.get_color(), alpha=0.2)
        ax.axvline(10, color="k", lw=0.6, ls=":")
        ax.set_xscale("log")
        ax.set_xticks(Ns, [f"{N:g}" for N in Ns])
        ax.minorticks_off()
        ax.set_xlabel("FWNN rules N (both channels; dotted: the paper's 10)")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8, title="centres")
    fig.suptitle(f"{spec.name}: {int(np.sum(c['bounded']))}/{len(c['bounded'])} runs bounded; "
                 "step cost is wall time on the machine that ran it", fontsize=10)
    fig.tight_layout()
    path = out / "fwnn_size.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return [path]


def draw(table, spec: Spec, out: Path) -> list:
    """The spec's figures (``figures`` key): robustness, stability, fwnn_size or none."""
    if len(table) == 0 or spec.figures == "none":
        return []
    return {"robustness": robustness, "stability": stability, "fwnn_size": fwnn_size}[spec.figures](
        table, spec, Path(out))


def claims_differences(rows: list, out: Path, title: str) -> Path:
    """Histograms of the paired differences HB - TBC behind claims C1, C4 and C5 (runs both
    laws flew bounded; hfv_campaign.claims's measures), one panel per measure."""
    from .claims import LAWS, METRICS, law_rows

    a, b = law_rows(rows, LAWS[0]), law_rows(rows, LAWS[1])
    measures = [(claim, m, lab) for claim in ("C1", "C4", "C5") for m, lab in METRICS[claim]]
    fig, axes = plt.subplots(2, 3, figsize=(15, 7))
    for ax, (claim, metric, label) in zip(axes.T.ravel(), measures):
        d = np.array([a[s][metric] - b[s][metric] for s in sorted(set(a) & set(b))
                      if a[s]["bounded"] and b[s]["bounded"]], dtype=float)
        d = d[np.isfinite(d)]
        if d.size:
            ax.hist(d, bins=30, color="tab:blue", alpha=0.8)
            ax.axvline(0.0, color="k", lw=0.8)
            ax.axvline(float(np.median(d)), color="tab:red", lw=1.2, ls="--", label=f"median {np.median(d):.3g}")
            ax.legend(fontsize=8)
        ax.set_title(f"{claim}: {label}", fontsize=9)
        ax.set_xlabel("HB − TBC, same realisation (< 0: HB smaller)", fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path = Path(out) / "claims_paired.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
