"""Pole-zero map of the Jacobian linearization, after Fig. 2 of the seed paper.

Inputs (Phi, delta_e), outputs (V, gamma): poles of A and the transmission zeros of that
2x2 system, for the flexible (9-state) and the rigid (5-state) model, with the SISO
delta_e -> gamma zeros as well (the right-half-plane one is what limits the altitude loop).
Left panel: everything, including the flexible modes; right panel: the rigid-body region.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from hfv_plant.linearize import linearize


def plot_pole_zero(trim_point, path: str | Path) -> Path:
    """Write the map to ``path`` (PNG) and return the path. Uses matplotlib's Agg backend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    flex = None if trim_point.rigid else linearize(trim_point, rigid=False)
    rig = linearize(trim_point, rigid=True)
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.8))
    series = []
    if flex is not None:
        series += [
            (flex.poles(), "x", "tab:red", "poles, flexible (9 states)"),
            (flex.zeros(("Phi", "delta_e"), ("V", "gamma")), "o", "tab:red",
             "zeros (Phi, delta_e) -> (V, gamma), flexible"),
        ]
    series += [
        (rig.poles(), "+", "tab:blue", "poles, rigid (5 states)"),
        (rig.zeros(("Phi", "delta_e"), ("V", "gamma")), "s", "tab:blue",
         "zeros (Phi, delta_e) -> (V, gamma), rigid"),
        ((flex or rig).zeros(("delta_e",), ("gamma",)), "D", "tab:green",
         f"zeros delta_e -> gamma, {'flexible' if flex is not None else 'rigid'}"),
    ]
    for ax, zoom in zip(axes, (False, True)):
        for z, marker, color, label in series:
            if zoom:
                z = z[np.abs(z) < 6.0]
            if marker in "x+":  # line markers take one colour
                ax.scatter(z.real, z.imag, marker=marker, s=60, c=color, label=label)
            else:
                ax.scatter(z.real, z.imag, marker=marker, s=45, facecolors="none", edgecolors=color, label=label)
        ax.axhline(0, color="0.6", lw=0.6)
        ax.axvline(0, color="0.6", lw=0.6)
        ax.set_xlabel("real part [rad/s]")
        ax.set_ylabel("imaginary part [rad/s]")
        ax.grid(alpha=0.3)
        if zoom:
            ax.set_xlim(-5, 5)
            ax.set_ylim(-0.1, 0.1)
            ax.set_title("rigid-body region (note the imaginary-axis scale)")
        else:
            ax.set_title("all poles and finite zeros")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, bbox_to_anchor=(0.5, 0.05))
    tp = trim_point
    fig.suptitle(f"Pole-zero map at trim V = {tp.V:.1f} ft/s, h = {tp.h:.0f} ft "
                 f"(alpha = {tp.alpha_deg:.3f} deg, delta_e = {tp.delta_e_deg:.3f} deg, Phi = {tp.Phi:.4f})",
                 fontsize=10)
    fig.text(0.5, 0.015, "Flexible-mode data (omega_i, zeta_i, psi_i, N_i) are PLACEHOLDERS, not published "
             "values: the flexible poles and zeros are illustrative only.",
             ha="center", fontsize=8, color="tab:red")
    fig.tight_layout(rect=(0, 0.14, 1, 0.95))
    path = Path(path)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
