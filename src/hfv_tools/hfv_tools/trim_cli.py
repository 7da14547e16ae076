"""Command line of scripts/trim.py: trim, poles and zeros at one flight condition."""
from __future__ import annotations

import argparse
import json
import math
import sys

from hfv_plant.linearize import linearize
from hfv_plant.params import ModelDataError, load_params
from hfv_plant.trim import TrimError, trim


PLACEHOLDER_NOTE = ("flexible-mode data (omega, zeta, psi, N fits) are PLACEHOLDERS, not published values; "
                    "eta and the flexible poles/zeros are illustrative")


def _pairs(z) -> list:
    return [[float(v.real), float(v.imag)] for v in z]


def _fmt(z) -> str:
    return ", ".join(f"{v.real:.5g}{v.imag:+.5g}j" if v.imag else f"{v.real:.5g}" for v in z) or "(none)"


def report(V: float, h: float, rigid: bool = False, model_data: str | None = None) -> tuple:
    """Trim and linearize: (the dict that --json prints, the TrimResult)."""
    p = load_params(model_data)
    tp = trim(V, h, params=p, rigid=rigid)
    lin = linearize(tp)
    out = {
        "V_ft_s": tp.V, "h_ft": tp.h, "gamma_deg": math.degrees(tp.gamma), "rigid": rigid,
        "alpha_deg": tp.alpha_deg, "theta_deg": math.degrees(tp.theta), "delta_e_deg": tp.delta_e_deg,
        "Phi": tp.Phi, "eta1": tp.eta1, "eta2": tp.eta2, "qbar_psf": tp.qbar, "residual": tp.residual,
        "states": list(lin.states),
        "poles": _pairs(lin.poles()),
        "zeros_delta_e_to_gamma": _pairs(lin.zeros(["delta_e"], ["gamma"])),
        "zeros_delta_e_to_h": _pairs(lin.zeros(["delta_e"], ["h"])),
        "zeros_Phi_delta_e_to_V_h": _pairs(lin.zeros(["Phi", "delta_e"], ["V", "h"])),
        "zeros_Phi_delta_e_to_V_gamma": _pairs(lin.zeros(["Phi", "delta_e"], ["V", "gamma"])),
        "model_data": p.source,
        "placeholders": list(p.placeholders),
    }
    if not rigid:
        out["note"] = PLACEHOLDER_NOTE
    return out, tp


def _human(r: dict) -> str:
    rows = [
        ("V", f"{r['V_ft_s']:.4f}", "ft/s"), ("h", f"{r['h_ft']:.2f}", "ft"),
        ("alpha = theta", f"{r['alpha_deg']:.6f}", "deg"), ("delta_e", f"{r['delta_e_deg']:.6f}", "deg"),
        ("Phi", f"{r['Phi']:.6f}", "-"), ("eta1", f"{r['eta1']:.6f}", "-"), ("eta2", f"{r['eta2']:.6f}", "-"),
        ("qbar", f"{r['qbar_psf']:.2f}", "lbf/ft^2"), ("residual (relative)", f"{r['residual']:.2e}", "-"),
    ]
    lines = [f"Trim ({'rigid' if r['rigid'] else 'flexible'} model, gamma = 0)"]
    lines += [f"  {n:<22}{v:>16}  {u}" for n, v, u in rows]
    c = lambda key: [complex(a, b) for a, b in r[key]]  # noqa: E731
    lines += [f"Linearization ({len(r['states'])} states: {', '.join(r['states'])}) [rad/s]",
              f"  poles                    {_fmt(c('poles'))}",
              f"  zeros delta_e -> gamma   {_fmt(c('zeros_delta_e_to_gamma'))}",
              f"  zeros delta_e -> h       {_fmt(c('zeros_delta_e_to_h'))}",
              f"  zeros (Phi,de) -> (V,h)  {_fmt(c('zeros_Phi_delta_e_to_V_h'))}",
              f"  zeros (Phi,de) -> (V,gamma) {_fmt(c('zeros_Phi_delta_e_to_V_gamma'))}"]
    rhp = [z for z in c("zeros_delta_e_to_gamma") if z.real > 1e-6]
    if rhp:
        lines.append(f"  right-half-plane zero(s) delta_e -> gamma: {_fmt(rhp)} (non-minimum phase)")
    lines.append("Note: " + (r.get("note") or "rigid model; flexible-mode data (placeholders) not used"))
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    """The command line (also read by scripts/docs.py for the reference pages)."""
    ap = argparse.ArgumentParser(prog="trim.py", description="Trim and linearize the hypersonic vehicle model.")
    ap.add_argument("--V", type=float, default=7846.4, help="speed [ft/s] (default 7846.4)")
    ap.add_argument("--h", type=float, default=85000.0, help="altitude [ft] (default 85000)")
    ap.add_argument("--rigid", action="store_true", help="rigid-body model (flexible modes decoupled)")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    ap.add_argument("--plot", metavar="FILE.png", help="write a pole-zero map (like the paper's Fig. 2)")
    ap.add_argument("--model-data", metavar="FILE", help="model data JSON (default: the shipped file)")
    return ap


def main(argv=None) -> int:
    ap = build_parser()
    args = ap.parse_args(argv)
    try:
        r, tp = report(args.V, args.h, args.rigid, args.model_data)
    except (TrimError, ModelDataError) as exc:
        print(f"trim.py: error: {exc}", file=sys.stderr)
        return 2
    if args.plot:
        from .polezero import plot_pole_zero
        try:
            r["plot"] = str(plot_pole_zero(tp, args.plot))
        except (OSError, ValueError) as exc:  # unwritable path, or a format matplotlib does not know
            print(f"trim.py: error: cannot write the plot {args.plot}: {exc}", file=sys.stderr)
            return 2
    print(json.dumps(r) if args.json else _human(r))
    return 0
