#!/usr/bin/env python3
"""Phase diagram of the sigma-w model (paper Fig. 4) from `rheochaos phase-diagram --output DIR`.

Reads DIR/phase_diagram.csv, DIR/paths.csv and DIR/summary.json; writes DIR/phase_diagram.png
(and .pdf). Usage: phase_diagram.py DIR
"""
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = {
    "inertial-flow": "#dbe9f6",
    "plastic-flow": "#fdf0d5",
    "time-dependent": "#ef6548",
    "jammed": "#2b6cb0",
    "finite-size-stable-flow": "#f4a582",
}


def read_csv(path):
    """A rheochaos CSV: '# key: value' metadata lines, a header row, then rows."""
    lines = [line for line in Path(path).read_text().splitlines() if not line.startswith("#")]
    return np.genfromtxt(lines, delimiter=",", names=True, dtype=None, encoding="utf-8")


def main(directory):
    directory = Path(directory)
    summary = json.loads((directory / "summary.json").read_text())
    pd = read_csv(directory / "phase_diagram.csv")
    paths = read_csv(directory / "paths.csv")
    phi = pd["phi"]
    s_lo, s_hi = summary["sigma_range"]

    plt.rcParams.update({"font.size": 10, "axes.linewidth": 0.8, "font.family": "serif",
                         "mathtext.fontset": "cm"})
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10.5, 4.4), gridspec_kw={"width_ratios": [1.35, 1]})

    # --- main panel: regimes in (phi, sigma) ---
    ax.set_yscale("log")
    ax.set_xlim(phi[0], phi[-1])
    ax.set_ylim(s_lo, s_hi)
    unstable_lo = pd["unstable_lo"]
    # Below the window (or everywhere below phi_c): inertial flow; above: plastic flow.
    split = np.where(np.isnan(unstable_lo), summary["sigma_c"], unstable_lo)
    ax.fill_between(phi, s_lo, np.clip(split, s_lo, s_hi), color=COLOURS["inertial-flow"], lw=0)
    ax.fill_between(phi, np.clip(split, s_lo, s_hi), s_hi, color=COLOURS["plastic-flow"], lw=0)
    td_lo, td_hi = pd["time_dependent_lo"], pd["time_dependent_hi"]
    ok = ~np.isnan(td_lo)
    ax.fill_between(phi, np.clip(td_lo, s_lo, s_hi), np.clip(td_hi, s_lo, s_hi), where=ok,
                    color=COLOURS["time-dependent"], lw=0, alpha=0.85, label="time-dependent flow")
    j_lo, j_hi = pd["jammed_lo"], pd["jammed_hi"]
    okj = ~np.isnan(j_lo)
    ax.fill_between(phi, np.clip(j_lo, s_lo, s_hi), np.clip(j_hi, s_lo, s_hi), where=okj,
                    color=COLOURS["jammed"], lw=0, alpha=0.85, label="jammed (stable)")
    # dγ̇/dσ < 0 extends into the jammed region: mark its upper edge.
    ax.plot(phi, pd["unstable_hi"], color="k", lw=0.6, ls=":", label=r"$\partial\dot\gamma/\partial\sigma=0$")

    # finite system sizes: contour of the window that survives k >= k_min(L)
    styles = ["--", "-.", (0, (1, 1)), (0, (5, 1, 1, 1))]
    for i, length in enumerate(summary["lengths"]):
        name = "time_dependent_L" + format_length(length)
        lo, hi = pd[name + "_lo"], pd[name + "_hi"]
        good = ~np.isnan(lo)
        if not good.any():
            continue
        xs = np.concatenate([phi[good], phi[good][::-1]])
        ys = np.concatenate([lo[good], hi[good][::-1]])
        ax.plot(xs, ys, color="k", lw=1.0, ls=styles[i % len(styles)],
                label=f"unstable at $L={length:g}$ ({summary['boundary_condition']})")

    # characteristic points
    pc, ps, pe = summary["phi_c"], summary["phi_sigma"], summary["phi_eta"]
    if pc is not None:
        ax.plot([pc], [summary["sigma_c"]], "o", ms=6, mfc="white", mec="k", zorder=5)
        ax.annotate(r"$(\phi_c,\sigma_c)$", (pc, summary["sigma_c"]), textcoords="offset points",
                    xytext=(-48, 8), fontsize=9)
    if ps is not None:
        ax.plot([ps], [summary["sigma_yield"]], "s", ms=5, mfc="white", mec="k", zorder=5)
        ax.annotate(r"$\phi_\sigma$", (ps, summary["sigma_yield"]), textcoords="offset points",
                    xytext=(-16, 8), fontsize=9)
    if pe is not None:
        ax.axvline(pe, color="k", lw=0.6, ls="--")
        ax.annotate(r"$\phi_\eta$", (pe, s_lo), textcoords="offset points", xytext=(3, 6), fontsize=9)
    for number, path_phi in enumerate(summary["paths"], start=1):
        ax.axvline(path_phi, color="k", lw=1.0)
        ax.annotate(str(number), (path_phi, s_hi), textcoords="offset points", xytext=(3, -14),
                    fontsize=11, fontweight="bold")
    ax.text(phi[0] + 0.12 * (phi[-1] - phi[0]), s_lo * 3, "inertial flow", fontsize=9)
    ax.text(phi[0] + 0.12 * (phi[-1] - phi[0]), s_hi / 4, "plastic flow", fontsize=9)
    ax.set_xlabel(r"packing fraction $\phi$")
    ax.set_ylabel(r"shear stress $\sigma$")
    ax.set_title("linear stability of the $\\sigma$–$w$ model", fontsize=10)
    ax.legend(loc="lower right", fontsize=7.5, framealpha=0.9)

    # --- second panel: flow curves along the two paths ---
    path_handles = []
    for number, style in ((1, "-"), (2, "--")):
        rows = paths[paths["path"] == number]
        sigma, gdot, regime = rows["sigma"], rows["gdot"], rows["regime"]
        (line,) = ax2.plot(gdot, sigma, color="k", lw=1.0, ls=style, zorder=2,
                           label=f"path {number}: $\\phi={rows['phi'][0]:g}$")
        path_handles.append(line)
        for name, colour in (("time-dependent", COLOURS["time-dependent"]), ("jammed", COLOURS["jammed"])):
            mask = regime == name
            if mask.any():
                ax2.plot(np.where(mask, gdot, np.nan), np.where(mask, sigma, np.nan), color=colour, lw=3.0,
                         zorder=3, solid_capstyle="butt")
    ax2.axvline(0, color="0.5", lw=0.6)
    ax2.set_xlabel(r"strain rate $\dot\gamma$")
    ax2.set_ylabel(r"shear stress $\sigma$")
    ax2.set_xlim(-0.12, 0.45)
    ax2.set_ylim(0, 1.2)
    ax2.set_title("flow curves along paths 1 and 2", fontsize=10)
    from matplotlib.lines import Line2D
    ax2.legend(handles=path_handles + [Line2D([], [], color=COLOURS["time-dependent"], lw=3, label="unstable flow"),
                        Line2D([], [], color=COLOURS["jammed"], lw=3, label="stable jammed state")],
               loc="lower right", fontsize=8)

    fig.tight_layout()
    fig.savefig(directory / "phase_diagram.png", dpi=200)
    fig.savefig(directory / "phase_diagram.pdf")


def format_length(length):
    """The L suffix the C++ writer uses (shortest round-trip text of the double)."""
    text = repr(float(length))
    return text[:-2] if text.endswith(".0") else text


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: phase_diagram.py RESULTS_DIR")
    main(sys.argv[1])
