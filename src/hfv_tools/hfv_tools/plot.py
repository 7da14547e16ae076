"""The paper's Figs. 3-8 from one or several bags, as PNG files (matplotlib, Agg).

Several bags are overlaid, labelled from their `laws` metadata. Every figure marks the
uncertainty onset and each law swap (/hfv/events, kind 'switch') with vertical lines.
Long runs are reduced to at most `max_points` per curve by keeping each bucket's
minimum and maximum, so chattering stays visible.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from hfv_sim.scoring import run_label, uncertainty_start

from .bag_io import BagError, open_bag

DEG = 180.0 / math.pi
STATE = ("header.stamp.sec", "header.stamp.nanosec", "step", "velocity", "altitude", "flight_path_angle", "pitch",
         "pitch_rate", "eta1", "eta2")
REFERENCE = ("header.stamp.sec", "header.stamp.nanosec", "step", "velocity", "altitude")
COMMANDS = {"/hfv/velocity/command": "throttle", "/hfv/altitude/command": "elevator"}
STYLES = ("-", "--", "-.", (0, (6, 2, 1, 2, 1, 2)))  # told apart even where curves coincide
FIGURES = ("fig3_velocity", "fig4_altitude", "fig5_controls", "fig6_attitude", "fig7_flexible", "fig8_weight_norms")


def load_run(path) -> dict:
    """Time series of one bag for plotting (arrays), its label, onset and swaps."""
    with open_bag(path) as bag:
        readers = {"/hfv/state": bag.field_reader("/hfv/state", STATE).read,
                   "/hfv/reference": bag.field_reader("/hfv/reference", REFERENCE).read}
        for topic, name in COMMANDS.items():
            readers[topic] = bag.field_reader(topic, ("header.stamp.sec", "header.stamp.nanosec", name,
                                                      "adaptive_estimate")).read
        rows = {topic: [] for topic in readers}
        laws, swaps = {}, []
        for topic, _, data in bag.raw([*readers, "/hfv/events"]):
            if topic == "/hfv/events":
                event = bag.store.deserialize_cdr(data, "hfv_msgs/msg/Event")
                if event.kind == "switch":
                    t = event.header.stamp.sec + event.header.stamp.nanosec * 1e-9
                    swaps.append((t, f"{event.channel}: {event.from_law}->{event.to_law}"))
                continue
            rows[topic].append(readers[topic](data))
            if topic in COMMANDS and topic not in laws:
                laws[topic] = bag.store.deserialize_cdr(data, bag.msgtype(topic)).law
        meta = bag.metadata
    arrays = {}
    for topic, values in rows.items():
        a = np.array(values, dtype=float).reshape(len(values), -1) if values else np.zeros((0, 5))
        arrays[topic] = a
    run = {"path": str(path), "meta": meta, "t_u": uncertainty_start(meta), "swaps": swaps,
           "label": run_label(meta, fallback={"velocity": laws.get("/hfv/velocity/command", ""),
                                              "altitude": laws.get("/hfv/altitude/command", "")}, path=path)}
    state, ref = arrays["/hfv/state"], arrays["/hfv/reference"]
    run["t"] = state[:, 0] + state[:, 1] * 1e-9 if len(state) else np.zeros(0)
    for j, name in enumerate(STATE[3:], 3):
        run[name] = state[:, j] if len(state) else np.zeros(0)
    if len(state) and len(ref):
        _, i_s, i_r = np.intersect1d(state[:, 2], ref[:, 2], return_indices=True)
        run["t_ref"] = run["t"][i_s]
        run["velocity_ref"], run["altitude_ref"] = ref[i_r, 3], ref[i_r, 4]
        run["velocity_error"] = state[i_s, 3] - ref[i_r, 3]
        run["altitude_error"] = state[i_s, 4] - ref[i_r, 4]
    else:
        run["t_ref"] = run["velocity_ref"] = run["altitude_ref"] = np.zeros(0)
        run["velocity_error"] = run["altitude_error"] = np.zeros(0)
    for topic, name in COMMANDS.items():
        a = arrays[topic]
        run[f"t_{name}"] = a[:, 0] + a[:, 1] * 1e-9 if len(a) else np.zeros(0)
        run[name] = a[:, 2] if len(a) else np.zeros(0)
        run[f"{name}_phi_hat"] = a[:, 3] if len(a) else np.zeros(0)
    return run


def reduce_points(t: np.ndarray, y: np.ndarray, max_points: int):
    """At most about max_points points: each bucket's min and max, in time order."""
    n = len(t)
    if n <= max_points or max_points < 4:
        return t, y
    buckets = max_points // 2
    size = int(math.ceil(n / buckets))
    pad = buckets * size - n
    yy = np.concatenate([y, np.full(pad, np.nan)]).reshape(buckets, size)
    tt = np.concatenate([t, np.full(pad, t[-1])]).reshape(buckets, size)
    valid = ~np.all(np.isnan(yy), axis=1)
    yy, tt = yy[valid], tt[valid]
    i_min = np.nanargmin(yy, axis=1)
    i_max = np.nanargmax(yy, axis=1)
    first, second = np.minimum(i_min, i_max), np.maximum(i_min, i_max)
    rows = np.arange(len(yy))
    t_out = np.column_stack([tt[rows, first], tt[rows, second]]).ravel()
    y_out = np.column_stack([yy[rows, first], yy[rows, second]]).ravel()
    return t_out, y_out


def _mark(ax, runs, colors):
    """Uncertainty onset (grey dashed) and swaps (dotted, in the run's colour)."""
    for t_u in sorted({run["t_u"] for run in runs}):
        ax.axvline(t_u, color="0.45", linestyle="--", linewidth=0.9)
    for run, color in zip(runs, colors):
        for t, _ in run["swaps"]:
            ax.axvline(t, color=color, linestyle=":", linewidth=1.3)


def _panel(ax, runs, colors, series, ylabel, max_points, scale=1.0, transform=None, ref=None):
    for i, (run, color) in enumerate(zip(runs, colors)):
        t_key, y_key = series
        y = run[y_key] * scale if transform is None else transform(run[y_key])
        t, y = reduce_points(run[t_key], y, max_points)
        ax.plot(t, y, color=color, linestyle=STYLES[i % len(STYLES)], linewidth=1.1, label=run["label"])
    if ref:
        run = runs[0]
        t, y = reduce_points(run["t_ref"], run[ref] * scale, max_points)
        ax.plot(t, y, color="k", linestyle="--", linewidth=0.9, label="reference")
    _mark(ax, runs, colors)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)


def _figure(plt, title, n_rows):
    fig, axes = plt.subplots(n_rows, 1, sharex=True, figsize=(8.5, 2.6 * n_rows + 1.2), squeeze=False)
    fig.suptitle(title, fontsize=12, y=1 - 0.06 / fig.get_figheight(), va="top")
    return fig, axes[:, 0]


def _finish(fig, axes, runs, colors, path: Path):
    from matplotlib.lines import Line2D

    axes[-1].set_xlabel("t (s)")
    handles, labels = axes[0].get_legend_handles_labels()
    handles.append(Line2D([], [], color="0.45", linestyle="--", linewidth=0.9))
    labels.append("uncertainty onset (eq. 60)")
    for run, color in zip(runs, colors):
        for t, what in run["swaps"]:
            handles.append(Line2D([], [], color=color, linestyle=":", linewidth=1.3))
            labels.append(f"swap in {run['label']}: {what} at t = {t:g} s")
    height = fig.get_figheight()
    fig.legend(handles, labels, loc="upper center", ncol=min(3, len(labels)), fontsize=8, frameon=False,
               bbox_to_anchor=(0.5, 1 - 0.3 / height))
    rows = math.ceil(len(labels) / min(3, len(labels)))
    fig.subplots_adjust(left=0.1, right=0.97, bottom=0.55 / height, top=1 - (0.45 + 0.2 * rows) / height,
                        hspace=0.12)
    fig.savefig(path, dpi=110)


def _specs() -> dict:
    """Each figure: its title and panels (series, y label, scale, transform, reference)."""
    sqrt_pos = lambda x: np.sqrt(np.maximum(x, 0.0))  # noqa: E731
    return {
        "fig3_velocity": ("Fig. 3 - velocity tracking", [
            (("t", "velocity"), "V (ft/s)", 1.0, None, "velocity_ref"),
            (("t_ref", "velocity_error"), "V - V_ref (ft/s)", 1.0, None, None)]),
        "fig4_altitude": ("Fig. 4 - altitude tracking", [
            (("t", "altitude"), "h (ft)", 1.0, None, "altitude_ref"),
            (("t_ref", "altitude_error"), "h - h_ref (ft)", 1.0, None, None)]),
        "fig5_controls": ("Fig. 5 - control inputs (law outputs, before limits)", [
            (("t_throttle", "throttle"), "Phi (-)", 1.0, None, None),
            (("t_elevator", "elevator"), "delta_e (deg)", DEG, None, None)]),
        "fig6_attitude": ("Fig. 6 - flight path angle, pitch angle, pitch rate", [
            (("t", "flight_path_angle"), "gamma (deg)", DEG, None, None),
            (("t", "pitch"), "theta (deg)", DEG, None, None),
            (("t", "pitch_rate"), "Q (deg/s)", DEG, None, None)]),
        "fig7_flexible": ("Fig. 7 - flexible modes (PLACEHOLDER flexible data, not the paper's)", [
            (("t", "eta1"), "eta1 (generalized, placeholder)", 1.0, None, None),
            (("t", "eta2"), "eta2 (generalized, placeholder)", 1.0, None, None)]),
        "fig8_weight_norms": ("Fig. 8 - weight-norm estimates sqrt(phi_hat) (0 for laws without one)", [
            (("t_throttle", "throttle_phi_hat"), "sqrt(phi_hat_V) (-)", 1.0, sqrt_pos, None),
            (("t_elevator", "elevator_phi_hat"), "sqrt(phi_hat_h) (-)", 1.0, sqrt_pos, None)]),
    }


#: The overview: one panel of each of Figs. 3-8 (figure, index of its panel), two columns.
OVERVIEW = (("fig3_velocity", 1), ("fig4_altitude", 1), ("fig5_controls", 1), ("fig6_attitude", 1),
            ("fig7_flexible", 0), ("fig8_weight_norms", 1))


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def plot_runs(runs: list, out_dir, max_points: int = 4000) -> list:
    """Write the six figures of the given runs (from load_run) into out_dir; their paths."""
    plt = _pyplot()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    colors = [plt.get_cmap("tab10")(i % 10) for i in range(len(runs))]
    specs = _specs()
    written = []
    for name in FIGURES:
        title, panels = specs[name]
        fig, axes = _figure(plt, title, len(panels))
        for ax, (series, ylabel, scale, transform, ref) in zip(axes, panels):
            _panel(ax, runs, colors, series, ylabel, max_points, scale, transform, ref)
        path = out / f"{name}.png"
        _finish(fig, axes, runs, colors, path)
        plt.close(fig)
        written.append(path)
    return written


def plot_overview(runs: list, path, max_points: int = 2000) -> Path:
    """One PNG with a panel of each of Figs. 3-8 (OVERVIEW): the front page's figure."""
    plt = _pyplot()
    colors = [plt.get_cmap("tab10")(i % 10) for i in range(len(runs))]
    specs = _specs()
    fig, axes = plt.subplots(3, 2, sharex=True, figsize=(11, 7.4), squeeze=False)
    fig.suptitle("Figs. 3-8, one panel each", fontsize=12, y=0.995)
    for ax, (name, i) in zip(axes.flat, OVERVIEW):
        series, ylabel, scale, transform, ref = specs[name][1][i]
        _panel(ax, runs, colors, series, ylabel, max_points, scale, transform, ref)
        ax.set_title(specs[name][0].split(" - ")[0], fontsize=9, loc="left")
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper right", ncol=len(labels), fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def build_parser() -> argparse.ArgumentParser:
    """The command line (also read by scripts/docs.py for the reference pages)."""
    parser = argparse.ArgumentParser(prog="plot_bag.py", description=(
        "Plot hfv bags as the paper's Figs. 3-8 (PNG): velocity, altitude, controls, attitude, flexible "
        "modes, weight-norm estimates; several bags overlaid."))
    parser.add_argument("bags", nargs="+", help="bag directories")
    parser.add_argument("--out", required=True, help="directory for the PNG files")
    parser.add_argument("--max-points", type=int, default=4000, help="points per curve (min/max reduction)")
    parser.add_argument("--overview", metavar="FILE.png",
                        help="also write one figure with a panel of each of Figs. 3-8 (the README's figure)")
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        runs = [load_run(path) for path in args.bags]
    except BagError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    for path in plot_runs(runs, args.out, args.max_points):
        print(path)
    if args.overview:
        print(plot_overview(runs, args.overview))
    return 0
