"""Figures of a campaign's table (PNG, matplotlib Agg): robustness distributions, stability maps."""
from __future__ import annotations

import math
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
    if len(laws) >= 2:   # the study's first two pairs (HB and TBC in the held-out studies)
        written.append(_paired(c, labels, laws[:2], spec, out))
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


# --- the open questions of issue 13 (studies sampling, flex_sweep, noise; docs/questions.md) ---

def _save(fig, path: Path, rect=None) -> Path:
    fig.tight_layout(**({"rect": rect} if rect else {}))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


#: a run whose delta_e varies faster than this (rad/s of total variation, in either phase)
#: oscillates: smooth runs of the paper scenario give 0.003 (0-50 s) and, under eq. 60
#: (50-100 s), 0.014-0.016 rad/s with the model's rates and 0.28-0.36 with the measured ones
#: (their estimator's activity); runs with an unstable bending mode or sampling chatter 0.5-30
#: (studies flex_sweep, sampling)
SMOOTH_TV_PER_S = 0.5


def _gain_label(c: dict, i: int) -> str:
    """The altitude law, its gain set (or 'defaults') and, where the spec varies it, its rates' reading."""
    law = c["altitude_law"][i]
    name = c.get(f"gains.altitude.{law}.gain_set", [None] * (i + 1))[i]
    reading = c.get(f"gains.altitude.{law}.derivatives", [None] * (i + 1))[i]
    return f"{law} {name or 'defaults'}" + (f" ({reading} rates)" if reading else "")


def sampling(table, spec: Spec, out: Path) -> list:
    """delta_e's chattering and the altitude error against the control rate, per gain set,
    plant and eq. 60 off/on, both phases; the 100 Hz runs with finer plant sub-steps as
    hollow markers; runs that left the envelope listed instead of drawn."""
    c = columns(table)
    n = len(c["run_id"])
    labels = [_gain_label(c, i) for i in range(n)]
    amp = c["uncertainty.amplitude"].astype(float)
    rate, sub = c["rate"].astype(float), c["substeps"].astype(float)
    panels = (("elevator_tv_per_s", "TV of delta_e per second (rad/s)"),
              ("elevator_hf_rms", "RMS of delta_e above 10 Hz (rad)"),
              ("altitude_rms", "RMS |h - h_ref| (ft)"))
    fig, axes = plt.subplots(2, 3, figsize=(16, 8.5), squeeze=False)
    curves = sorted({(labels[i], c["plant"][i], amp[i]) for i in range(n)})
    colours = {k: f"C{j}" for j, k in enumerate(sorted({(lab, pl) for lab, pl, _ in curves}))}
    departed = []
    for (lab, plant, a) in curves:
        sel = np.array([labels[i] == lab for i in range(n)]) & (c["plant"] == plant) & (amp == a)
        base = sel & (sub == np.min(sub[sel]))
        ok = base & c["bounded"]
        if (base & ~c["bounded"]).any():
            t = c["departure_time"][base & ~c["bounded"]].astype(float)
            departed.append(f"{lab}, {plant} plant, eq. 60 {'on' if a else 'off'}: left the envelope at "
                            f"{int(np.sum(base & ~c['bounded']))} of {int(base.sum())} rates "
                            f"(t = {np.nanmin(t):.2f}-{np.nanmax(t):.2f} s)")
        fine = sel & (sub > np.min(sub[sel])) & c["bounded"]
        order = np.argsort(rate[ok])
        for row, phase in enumerate(("nominal", "uncertain")):
            for col, (metric, title) in enumerate(panels):
                ax = axes[row, col]
                y = c[f"{metric}_{phase}"].astype(float)
                if ok.any():
                    ax.plot(rate[ok][order], np.maximum(y[ok][order], 1e-12), marker="o", color=colours[lab, plant],
                            ls="-" if a else "--", label=f"{lab}, {plant}, eq. 60 {'on' if a else 'off'}")
                    if np.isfinite(y[ok]).any():
                        ax.set_yscale("log")
                if fine.any():
                    ax.scatter(rate[fine], np.maximum(y[fine], 1e-12), s=120, facecolor="none",
                               edgecolor=colours[lab, plant], zorder=3)
                ax.set_xscale("log")
                ax.set_title(f"{'0-50 s (climb, nominal)' if phase == 'nominal' else '50-100 s (eq. 60 phase)'}: "
                             f"{title}", fontsize=9)
                ax.set_xticks(sorted(set(rate)), [f"{r:g}" for r in sorted(set(rate))])
                ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
                ax.grid(alpha=0.3)
                if row == 1:
                    ax.set_xlabel("control rate (Hz) = plant step rate")
    axes[0, 0].axhline(SMOOTH_TV_PER_S, color="k", lw=0.6, ls=":")
    axes[1, 0].axhline(SMOOTH_TV_PER_S, color="k", lw=0.6, ls=":")
    axes[0, 2].legend(fontsize=7, loc="center right", title="solid: eq. 60 on, dashed: off", title_fontsize=7)
    fig.suptitle(f"{spec.name}: bounded runs; hollow = 100 Hz control with the plant integrated in 20 sub-steps "
                 f"(as finely as at 1000 Hz); dotted = {SMOOTH_TV_PER_S:g} rad/s", fontsize=9)
    fig.text(0.01, 0.005, "\n".join(departed) if departed else "every run bounded", fontsize=7, va="bottom")
    path = _save(fig, out / "sampling.png", rect=(0, 0.015 * (len(departed) + 1), 1, 0.97))
    trace = sampling_trace(table, spec, out)
    return [path] + ([trace] if trace else [])


#: the reading of the paper's gains that flies on the rigid plant (docs/controllers.md)
PAPER_FLYING = "hb paper_synthetic (model rates)"


def sampling_trace(table, spec: Spec, out: Path, until: float = 40.0):
    """delta_e of the rigid plant's PAPER_FLYING runs (eq. 60 on, the coarsest sub-steps)
    re-flown to ``until`` s (at most the runs' duration) at the slowest rate and at the slowest
    rate whose climb is smooth; None if the table has no such run."""
    from hfv_sim.simulator import simulate

    from .spec import expand, plant_of, scenario_of

    c = columns(table)
    labels = np.array([_gain_label(c, i) for i in range(len(c["run_id"]))])
    sel = (c["plant"] == "rigid") & (labels == PAPER_FLYING) & (c["uncertainty.amplitude"].astype(float) > 0)
    if not sel.any():
        return None
    sel &= c["substeps"].astype(float) == np.min(c["substeps"][sel].astype(float))
    rates = c["rate"][sel].astype(float)
    smooth = rates[_smooth(c)[sel]]
    picked = [float(np.min(rates))] + ([float(np.min(smooth))] if smooth.size else [])
    ids = {float(r): int(i) for r, i in zip(rates, c["run_id"][sel])}
    runs = {r["run_id"]: r for r in expand(spec) if r["run_id"] in {ids[x] for x in picked}}
    fig, ax = plt.subplots(figsize=(11, 4))
    for rate in picked:
        run = runs[ids[rate]]
        scenario = scenario_of(spec, run)
        res = simulate(scenario, plant_params=plant_of(run), duration=min(until, scenario.duration))
        t = np.arange(len(res.command["altitude"])) * res.dt
        ax.plot(t, np.degrees(res.command["altitude"]), lw=0.6, label=f"{rate:g} Hz")
    ax.axhline(20.0, color="k", lw=0.6, ls=":")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("delta_e as computed (deg); dotted: the 20 deg limit")
    ax.set_title(f"{spec.name}: {PAPER_FLYING}, rigid plant, eq. 60 on", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    path = _save(fig, out / "sampling_trace.png")
    return path


def _smooth(c: dict) -> np.ndarray:
    """Bounded, and delta_e's total variation per second below SMOOTH_TV_PER_S in both phases."""
    tv = np.nan_to_num(np.vstack([c[f"elevator_tv_per_s_{p}"].astype(float) for p in ("nominal", "uncertain")]),
                       nan=np.inf)
    return c["bounded"].astype(bool) & np.all(tv < SMOOTH_TV_PER_S, axis=0)


def flex_limits(psi_values, omega2_values, reading: str | None = None) -> dict:
    """Per (psi_scale, omega2_scale): the largest HB K_h (mu_h at its default) and mu_h (K_h at
    its default) at which the sampled closed loop at trim is stable (hfv_sim.stability),
    HB's rates read as ``reading`` (None: its default)."""
    from hfv_sim.stability import largest_stable_gain
    from hfv_plant.params import load_params

    gains = {"derivatives": reading} if reading else {}
    out = {}
    for psi in psi_values:
        for om in omega2_values:
            p = load_params().scaled_flexible(psi, om)
            out[psi, om] = {g: largest_stable_gain(g, plant_params=p, altitude_gains=gains) for g in ("K_h", "mu_h")}
    return out


def _reading(c: dict, law: str) -> np.ndarray:
    """The rates' reading of each row's ``law`` altitude law (None where not varied)."""
    col = c.get(f"gains.altitude.{law}.derivatives")
    return col if col is not None else np.full(len(c["run_id"]), None, dtype=object)


def _flex_cells(c: dict, reading, psi_v, om_v, K_default: float) -> dict:
    """Per cell, for one reading: the sampled-loop limits, the largest flown K_h at and below
    which every run is smooth, and HB (K_h default) and TBC's uncertain-phase altitude RMS."""
    k_col = "gains.altitude.hb.K_h"
    limits = flex_limits(psi_v, om_v, reading)
    smooth = _smooth(c)
    hb = (c["altitude_law"] == "hb") & (_reading(c, "hb") == reading)
    tbc = (c["altitude_law"] == "tbc") & (_reading(c, "tbc") == reading)
    bounded = c["bounded"].astype(bool)
    cells = {}
    for psi in psi_v:
        for om in om_v:
            at = (c["plant.psi_scale"].astype(float) == psi) & (c["plant.omega2_scale"].astype(float) == om)
            Ks = c[k_col][hb & at].astype(float)
            ok = smooth[hb & at]
            order = np.argsort(Ks)
            flown = 0.0
            for K, good in zip(Ks[order], ok[order]):
                if not good:
                    break
                flown = float(K)
            at_default = hb & at & (c[k_col].astype(float) == K_default)
            h_hb, h_tbc = (float(np.mean(c["altitude_rms_uncertain"][sel].astype(float))) if (sel & bounded).any()
                           else math.nan for sel in (at_default, tbc & at))
            d_ok = bool(smooth[at_default].all() and smooth[tbc & at].all() and at_default.any() and (tbc & at).any())
            cells[psi, om] = {**limits[psi, om], "K_h_flown": flown if Ks.size else math.nan, "hb_rms": h_hb,
                              "tbc_rms": h_tbc, "hb_minus_tbc": h_hb - h_tbc, "both_smooth": d_ok}
    return cells


def flex_sweep(table, spec: Spec, out: Path) -> list:
    """Per rates' reading flown (a row of maps each) four maps over (psi_scale, omega2_scale):
    the sampled-loop K_h and mu_h limits, the largest K_h of the flown grid at and below which
    every run flies smoothly (``_smooth``), and HB minus TBC in uncertain-phase altitude RMS at
    the default gains; the numbers also to flex_sweep_limits.json."""
    import json

    from hfv_control.laws.base import law_class

    c = columns(table)
    psi_v = sorted(set(c["plant.psi_scale"].astype(float)))
    om_v = sorted(set(c["plant.omega2_scale"].astype(float)))
    K_default = float(law_class("altitude", "hb").GAINS["K_h"].default)
    mu_default = float(law_class("altitude", "hb").GAINS["mu_h"].default)
    grid = sorted(set(c["gains.altitude.hb.K_h"][c["altitude_law"] == "hb"].astype(float)))
    readings = list(dict.fromkeys(_reading(c, "hb")[c["altitude_law"] == "hb"]))
    fig, axes = plt.subplots(len(readings), 4, figsize=(22, 5 * len(readings)), squeeze=False)
    records = []
    for row, reading in enumerate(readings):
        cells = _flex_cells(c, reading, psi_v, om_v, K_default)
        rates = f"{reading} rates" if reading else "default rates"
        maps = (("K_h", f"{rates}: sampled loop at trim,\nlargest stable K_h (mu_h {mu_default:g})", "viridis"),
                ("mu_h", f"{rates}: sampled loop at trim,\nlargest stable mu_h (K_h {K_default:g})", "viridis"),
                ("K_h_flown", f"{rates}, flown (eq. 60), K_h in {', '.join(f'{k:g}' for k in grid)}:\n"
                              f"largest at and below which all are bounded, TV < {SMOOTH_TV_PER_S:g} rad/s", "viridis"),
                ("hb_minus_tbc", f"{rates}: HB (K_h {K_default:g}) - TBC, RMS |h - h_ref| 50-100 s (ft)\n"
                                 "* = a law not smooth; 'X left': X left the envelope", "RdBu_r"))
        for ax, (key, title, cmap) in zip(axes[row], maps):
            v = np.array([[cells[psi, om][key] for psi in psi_v] for om in om_v], dtype=float)
            shown = np.where(np.isfinite(v), v, np.nan)
            lim = (np.nanmax(np.abs(shown)) if np.isfinite(shown).any() else 1.0) if key == "hb_minus_tbc" else None
            im = ax.imshow(shown, origin="lower", cmap=cmap, aspect="auto",
                           **({"vmin": -lim, "vmax": lim} if lim else {}))
            for i, om in enumerate(om_v):
                for j, psi in enumerate(psi_v):
                    val = cells[psi, om][key]
                    txt = ">1000" if val == math.inf else f"{val:.3g}"
                    if val == 0:
                        txt = "<0.1" if key in ("K_h", "mu_h") else f"<{grid[0]:g}"
                    if key == "hb_minus_tbc" and not math.isfinite(val):
                        gone = [law for law in ("hb", "tbc") if math.isnan(cells[psi, om][f"{law}_rms"])]
                        txt = "both left" if len(gone) == 2 else f"{gone[0].upper()} left"
                    if key == "hb_minus_tbc" and not cells[psi, om]["both_smooth"]:
                        txt += "*"
                    ax.text(j, i, txt, ha="center", va="center", fontsize=8,
                            color="w" if key != "hb_minus_tbc" else "k")
            ax.set_xticks(range(len(psi_v)), [f"{x:g}" for x in psi_v])
            ax.set_yticks(range(len(om_v)), [f"{x:g}" for x in om_v])
            ax.set_xlabel("psi_scale (both couplings psi_i)")
            ax.set_ylabel("omega2_scale")
            ax.set_title(title, fontsize=9)
            fig.colorbar(im, ax=ax)
        records += [{"reading": reading, "psi_scale": psi, "omega2_scale": om,
                     **{k: (None if v == math.inf else v) for k, v in cell.items()}} for (psi, om), cell in cells.items()]
    fig.suptitle(f"{spec.name}: placeholder flexible data scaled; shipped data at (1, 1)", fontsize=10)
    path = _save(fig, out / "flex_sweep.png")
    data = out / "flex_sweep_limits.json"
    data.write_text(json.dumps(records, indent=1))
    return [path, data]


def noise(table, spec: Spec, out: Path) -> list:
    """Per law against the sensors' error level (x TYPICAL_ERRORS): the median over the seeds
    of the uncertain-phase errors and delta_e's total variation per second (bars: min-max;
    bounded runs), the fraction bounded, and HB - TBC per seed (paired, both bounded)."""
    c = columns(table)
    labels = np.array([_label(c, i) for i in range(len(c["run_id"]))])
    laws = list(dict.fromkeys(labels))
    level, seed = c["sensors.typical"].astype(float), c["sensors.seed"].astype(float)
    levels = sorted(set(level))
    x = np.arange(len(levels))
    panels = (("altitude_rms_uncertain", "RMS |h - h_ref|, 50-100 s (ft)"),
              ("velocity_rms_uncertain", "RMS |V - V_ref|, 50-100 s (ft/s)"),
              ("elevator_tv_per_s_uncertain", "TV of delta_e per second, 50-100 s (rad/s)"))
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.5))
    for ax, (metric, title) in zip(axes.ravel(), panels):
        for j, law in enumerate(laws):
            med, lo, hi, frac = [], [], [], []
            for lev in levels:
                sel = (labels == law) & (level == lev)
                v = c[metric][sel & c["bounded"]].astype(float)
                med.append(np.median(v) if v.size else np.nan)
                lo.append(np.min(v) if v.size else np.nan)
                hi.append(np.max(v) if v.size else np.nan)
                frac.append(np.mean(c["bounded"][sel]) if sel.any() else math.nan)
            med, lo, hi = map(np.array, (med, lo, hi))
            ax.errorbar(x + 0.06 * (j - 0.5), med, yerr=[med - lo, hi - med], marker="o", capsize=3,
                        label=f"{law} (bounded: {', '.join(f'{100 * f:.0f}%' for f in frac)})")
        ax.set_xticks(x, [f"{lev:g}" for lev in levels])
        if (c[metric][c["bounded"]].astype(float) > 0).any():
            ax.set_yscale("log")
        ax.set_xlabel("sensor errors (x TYPICAL_ERRORS)")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    ax = axes[1, 1]
    if len(laws) == 2:
        for lev_i, lev in enumerate(levels):
            d = []
            for sd in sorted(set(seed)):
                pair = [(labels == law) & (level == lev) & (seed == sd) for law in laws]
                if all(np.sum(p & c["bounded"]) == 1 for p in pair):
                    d.append(float(c["altitude_rms_uncertain"][pair[0]][0] - c["altitude_rms_uncertain"][pair[1]][0]))
            ax.scatter(np.full(len(d), lev_i), d, color="k", s=18)
        ax.axhline(0, color="k", lw=0.6)
        ax.set_xticks(x, [f"{lev:g}" for lev in levels])
        ax.set_xlabel("sensor errors (x TYPICAL_ERRORS)")
        ax.set_title(f"{laws[0]} - {laws[1]}: RMS |h - h_ref|, 50-100 s (ft), per seed (both bounded)", fontsize=9)
        ax.grid(alpha=0.3)
    fig.suptitle(f"{spec.name}: median over {len(set(seed))} seeds of the sensors' streams (bars: min-max), "
                 "bounded runs", fontsize=10)
    path = _save(fig, out / "noise.png")
    return [path]


#: C_L^de factors of the readings figure's linear panel (the other coefficients nominal)
LIFT_FACTORS = tuple(round(0.8 + 0.05 * i, 2) for i in range(13))


def elevator_ratio_excess(c: dict, start: float, end: float, samples: int = 2001) -> np.ndarray:
    """Per row: the largest f_CL_de(t) / f_c_e(t) - 1 its draws reach over the uncertain phase
    (``start`` to ``end``, whether or not the run departed: a property of the draw, the same
    for every law flying it), evaluated by hfv_plant.uncertainty.sine_factor. Why: the
    synthetic output's gain k = C_L^de I_yy / (m V c_bar c_e) is the nominal ratio; above it the
    measured y_dot keeps part of the elevator's lift, a one-step loop (docs/questions.md §4)."""
    from hfv_plant.params import UNCERTAIN_COEFFICIENTS
    from hfv_plant.uncertainty import sine_factor

    i_lift, i_moment = UNCERTAIN_COEFFICIENTS.index("CL_delta_e"), UNCERTAIN_COEFFICIENTS.index("c_e")
    t = np.linspace(start, max(end, start), samples)
    out = np.empty(len(c["run_id"]))
    for r in range(len(out)):
        a, w, p = (c[f"uncertainty.{k}_i"][r] for k in ("amplitude", "frequency", "phase"))
        ramp = float(c["uncertainty.ramp"][r])
        f = [sine_factor(t, start, a[i], w[i], p[i], ramp) for i in (i_lift, i_moment)]
        out[r] = float(np.max(f[0] / f[1])) - 1.0
    return out


def readings(table, spec: Spec, out: Path) -> list:
    """Each law on each reading of its rates (``gains.altitude.<law>.derivatives``): the
    fraction bounded against the run's largest C_L^de / c_e excess (elevator_ratio_excess,
    binned); the sampled closed loop's max Re s at the trim against C_L^de alone scaled
    (hfv_sim.stability; the laws keep the nominal model); and, measured, the fraction
    bounded against the observers' bandwidth (``gains.altitude.<law>.omega_d``)."""
    import dataclasses

    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import default_params
    from hfv_sim.stability import closed_loop_modes, max_real

    c = columns(table)
    sc = load_scenario(spec.scenario)
    excess = elevator_ratio_excess(c, sc.uncertainty.start, spec.duration or sc.duration)
    edges = np.array([0.0, 0.1, 0.2, 0.3, 0.4, 0.5])
    names = ["<= 0", "0-0.1", "0.1-0.2", "0.2-0.3", "0.3-0.4", "0.4-0.5", "> 0.5"]
    bins = np.digitize(excess, edges, right=True)
    draw_bin = dict(zip(c["sample"], bins))   # a draw's bin is the same for every law flying it
    bandwidths: set = set()
    counts = [sum(1 for v in draw_bin.values() if v == b) for b in range(len(names))]
    fig, axes = plt.subplots(1, 3, figsize=(17, 5))
    base = default_params()
    for law in dict.fromkeys(c["altitude_law"]):
        reading, sel_law = _reading(c, law), c["altitude_law"] == law
        for rd in sorted({r for r in reading[sel_law] if r is not None}):
            sel = sel_law & (reading == rd)
            frac = [np.mean(c["bounded"][sel & (bins == b)]) if np.any(sel & (bins == b)) else np.nan
                    for b in range(len(names))]
            style = "-" if rd == "measured" else "--"
            axes[0].plot(range(len(names)), frac, style, marker="o",
                         label=f"{law}, {rd} rates: bounded {np.mean(c['bounded'][sel]):.0%} of {int(sel.sum())}")
            lift = [max_real(closed_loop_modes(law, law, altitude_gains={"derivatives": rd}, plant_params=dataclasses.replace(
                base, coefficients=dict(base.coefficients, CL_delta_e=base.coefficients["CL_delta_e"] * f))))
                for f in LIFT_FACTORS]
            axes[1].plot(LIFT_FACTORS, lift, style, marker=".", label=f"{law}, {rd} rates")
        omega = c.get(f"gains.altitude.{law}.omega_d")
        if omega is not None:
            omega = np.array([np.nan if v is None else float(v) for v in omega])
            omega[sel_law & (reading == "measured")] = _default(f"gains.altitude.{law}.omega_d")
            values = sorted({v for v in omega[sel_law] if np.isfinite(v)})
            frac = [np.mean(c["bounded"][sel_law & (omega == v)]) for v in values]
            axes[2].plot(values, frac, marker="o", label=f"{law}, measured rates")
            bandwidths |= set(values)
    axes[0].set_xticks(range(len(names)), [f"{t}\n({k} draws)" for t, k in zip(names, counts)], fontsize=8)
    axes[0].set_xlabel("largest f_CL_de / f_c_e - 1 of the draw over the uncertain phase")
    axes[0].set_ylabel("fraction bounded")
    axes[0].set_title("Held-out draws: departures against the elevator's lift / moment ratio", fontsize=9)
    axes[1].axhline(0, color="k", lw=0.6)
    axes[1].set_xlabel("C_L^de factor (the other coefficients nominal), frozen")
    axes[1].set_ylabel("max Re s of the sampled closed loop at the trim (1/s)")
    axes[1].set_title("Linearised loop: the measured y_dot's elevator feedthrough", fontsize=9)
    axes[2].set_xscale("log")
    axes[2].set_xticks(sorted(bandwidths), [f"{v:g}" for v in sorted(bandwidths)])
    axes[2].minorticks_off()
    axes[2].set_xlabel("omega_d, the derivative observers' bandwidth (rad/s)")
    axes[2].set_ylabel("fraction bounded")
    axes[2].set_title("Held-out draws, measured rates: the observers' bandwidth", fontsize=9)
    for ax in axes:
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    return [_save(fig, out / "readings.png")]


def draw(table, spec: Spec, out: Path) -> list:
    """The spec's figures (``figures`` key): robustness, stability, fwnn_size, sampling,
    flex_sweep, noise, readings or none."""
    if len(table) == 0 or spec.figures == "none":
        return []
    return {"robustness": robustness, "stability": stability, "fwnn_size": fwnn_size, "sampling": sampling,
            "flex_sweep": flex_sweep, "noise": noise, "readings": readings}[spec.figures](table, spec, Path(out))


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
    return _save(fig, Path(out) / "claims_paired.png")
