#!/usr/bin/python3
"""Phase diagram of the sigma-w model (paper Fig. 4).

From the files of `rheochaos phase-diagram --output DIR` (DIR/summary.json, phase_diagram.csv,
paths.csv) it writes DIR/phase_diagram.png and .pdf:

    phase_diagram.py DIR

From Python, `figure(from_report(rheochaos.phase_diagram(...), rheochaos.flowcurve(...), ...))`
draws the same figure from the module's dicts (the notebooks do this).
"""
import argparse
import json
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

COLOURS = {
    "inertial-flow": "#dbe9f6",
    "plastic-flow": "#fdf0d5",
    "time-dependent": "#ef6548",
    "jammed": "#2b6cb0",
    "finite-size-stable-flow": "#f4a582",
}
LENGTH_STYLES = ["--", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (8, 2))]


def read_csv(path):
    """A rheochaos CSV: '# key: value' metadata lines, a header row, then rows."""
    lines = [line for line in Path(path).read_text().splitlines() if not line.startswith("#")]
    return np.genfromtxt(lines, delimiter=",", names=True, dtype=None, encoding="utf-8")


def format_length(length):
    """The L suffix the C++ writer uses (shortest round-trip text of the double)."""
    text = repr(float(length))
    return text[:-2] if text.endswith(".0") else text


def from_directory(directory):
    """The figure's data from a `phase-diagram --output` directory."""
    directory = Path(directory)
    summary = json.loads((directory / "summary.json").read_text())
    pd = read_csv(directory / "phase_diagram.csv")
    paths = read_csv(directory / "paths.csv")
    data = dict(summary=summary, phi=pd["phi"], windows={}, finite={}, paths=[])
    for name in ("unstable", "jammed", "time_dependent"):
        data["windows"][name] = (pd[name + "_lo"], pd[name + "_hi"])
    for length in summary["lengths"]:
        key = "time_dependent_L" + format_length(length)
        data["finite"][length] = (pd[key + "_lo"], pd[key + "_hi"])
    for number, phi in enumerate(summary["paths"], start=1):
        rows = paths[paths["path"] == number]
        data["paths"].append(dict(phi=phi, sigma=rows["sigma"], gdot=rows["gdot"], regime=rows["regime"]))
    return data


def _window(rows, name):
    lo = np.array([r[name][0] if r[name] else np.nan for r in rows], dtype=float)
    hi = np.array([r[name][1] if r[name] else np.nan for r in rows], dtype=float)
    return lo, hi


def from_report(diagram, path_flow_curves):
    """The figure's data from rheochaos.phase_diagram(...) and one rheochaos.flowcurve(...)
    per reference path (diagram['paths'])."""
    rows = diagram["boundaries"]
    data = dict(summary=diagram, phi=np.array([r["phi"] for r in rows]), windows={}, finite={}, paths=[])
    for name in ("unstable", "jammed", "time_dependent"):
        data["windows"][name] = _window(rows, name)
    for i, length in enumerate(diagram["lengths"]):
        per = [{"w": r["time_dependent_finite"][i]} for r in rows]
        data["finite"][length] = _window(per, "w")
    for fc in path_flow_curves:
        r = fc["rows"]
        data["paths"].append(dict(phi=fc["phi"], sigma=np.array([x["sigma"] for x in r]),
                                  gdot=np.array([x["gdot"] for x in r]),
                                  regime=np.array([x["regime"] for x in r])))
    return data


# The figure's style, applied only while it is drawn: a notebook's own rcParams stay as they were.
STYLE = {"font.size": 10, "axes.linewidth": 0.8, "font.family": "serif", "mathtext.fontset": "cm"}


@plt.rc_context(STYLE)
def figure(data):
    """Fig. 4: regimes in (phi, sigma) and the flow curves along the two reference paths."""
    summary, phi = data["summary"], data["phi"]
    s_lo, s_hi = summary["sigma_range"]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11.5, 4.6), gridspec_kw={"width_ratios": [1.45, 1]})

    ax.set_yscale("log")
    ax.set_xlim(phi[0], phi[-1])
    ax.set_ylim(s_lo, s_hi)
    unstable_lo, unstable_hi = data["windows"]["unstable"]
    # Below the window (or everywhere below phi_c): inertial flow; above: plastic flow.
    split = np.where(np.isnan(unstable_lo), summary["sigma_c"], unstable_lo)
    ax.fill_between(phi, s_lo, np.clip(split, s_lo, s_hi), color=COLOURS["inertial-flow"], lw=0)
    ax.fill_between(phi, np.clip(split, s_lo, s_hi), s_hi, color=COLOURS["plastic-flow"], lw=0)
    td_lo, td_hi = data["windows"]["time_dependent"]
    ax.fill_between(phi, np.clip(td_lo, s_lo, s_hi), np.clip(td_hi, s_lo, s_hi), where=~np.isnan(td_lo),
                    color=COLOURS["time-dependent"], lw=0, alpha=0.85, label="time-dependent flow")
    j_lo, j_hi = data["windows"]["jammed"]
    ax.fill_between(phi, np.clip(j_lo, s_lo, s_hi), np.clip(j_hi, s_lo, s_hi), where=~np.isnan(j_lo),
                    color=COLOURS["jammed"], lw=0, alpha=0.85, label="jammed (stable)")
    # dγ̇/dσ < 0 extends into the jammed region: its upper edge, solid grey (the finite-L
    # contours are black and dashed, so the two cannot be confused).
    ax.plot(phi, unstable_hi, color="0.35", lw=0.9, ls="-", label=r"$\partial\dot\gamma/\partial\sigma=0$")
    for i, (length, (lo, hi)) in enumerate(data["finite"].items()):
        good = ~np.isnan(lo)
        if not good.any():
            continue
        xs = np.concatenate([phi[good], phi[good][::-1]])
        ys = np.concatenate([lo[good], hi[good][::-1]])
        ax.plot(xs, ys, color="k", lw=1.0, ls=LENGTH_STYLES[i % len(LENGTH_STYLES)],
                label=f"unstable at $L={length:g}$ ({summary['boundary_condition']})")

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
        ax.axvline(pe, color="k", lw=0.8, ls=":", label=r"$\phi_\eta$: $a(\phi)=0$")
        ax.annotate(r"$\phi_\eta$", (pe, s_hi), textcoords="offset points", xytext=(3, -28), fontsize=10)
    for number, path_phi in enumerate(summary["paths"], start=1):
        ax.axvline(path_phi, color="k", lw=1.0)
        ax.annotate(str(number), (path_phi, s_hi), textcoords="offset points", xytext=(3, -14),
                    fontsize=11, fontweight="bold")
    ax.text(phi[0] + 0.04 * (phi[-1] - phi[0]), s_lo * 3, "inertial flow", fontsize=9)
    ax.text(phi[0] + 0.04 * (phi[-1] - phi[0]), s_hi / 4, "plastic flow", fontsize=9)
    ax.set_xlabel(r"packing fraction $\phi$")
    ax.set_ylabel(r"shear stress $\sigma$")
    ax.set_title("linear stability of the $\\sigma$–$w$ model", fontsize=10)
    # Outside the axes: inside, it hid the tail of the unstable band at small σ and large φ.
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7.5, framealpha=0.9, borderaxespad=0)

    path_handles = []
    for number, (path, style) in enumerate(zip(data["paths"], ("-", "--")), start=1):
        sigma, gdot, regime = path["sigma"], path["gdot"], path["regime"]
        flowing = gdot >= 0
        (line,) = ax2.plot(np.where(flowing, gdot, np.nan), sigma, color="k", lw=1.0, ls=style, zorder=2,
                           label=f"path {number}: $\\phi={path['phi']:g}$")
        path_handles.append(line)
        # γ̇(σ) < 0 is no state of the system: grey, thin.
        ax2.plot(np.where(flowing, np.nan, gdot), sigma, color="0.6", lw=0.7, ls=style, zorder=1)
        unstable = regime == "time-dependent"
        if unstable.any():
            ax2.plot(np.where(unstable, gdot, np.nan), sigma, color=COLOURS["time-dependent"], lw=3.0,
                     zorder=3, solid_capstyle="butt")
        # The stable jammed state has γ̇ = 0: drawn on the σ axis, not along the γ̇ < 0 branch.
        jammed = regime == "jammed"
        if jammed.any():
            ax2.plot(np.where(jammed, 0.0, np.nan), sigma, color=COLOURS["jammed"], lw=4.0, zorder=4,
                     solid_capstyle="butt")
    ax2.axvline(0, color="0.5", lw=0.6)
    ax2.set_xlabel(r"strain rate $\dot\gamma$")
    ax2.set_ylabel(r"shear stress $\sigma$")
    ax2.set_xlim(-0.12, 0.45)
    ax2.set_ylim(0, 1.2)
    ax2.set_title("flow curves along paths 1 and 2", fontsize=10)
    ax2.legend(handles=path_handles + [
        Line2D([], [], color=COLOURS["time-dependent"], lw=3, label="unstable flow"),
        Line2D([], [], color=COLOURS["jammed"], lw=4, label=r"stable jammed state ($\dot\gamma=0$)"),
        Line2D([], [], color="0.6", lw=0.7, label=r"$\dot\gamma(\sigma)<0$: no flow")],
        loc="lower right", fontsize=8)
    fig.tight_layout()
    return fig


def main(argv=None):
    matplotlib.use("Agg")  # a script writes files; the functions leave a caller's backend (Jupyter's inline) alone
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("directory", help="output directory of `rheochaos phase-diagram --output`")
    args = parser.parse_args(argv)
    directory = Path(args.directory)
    fig = figure(from_directory(directory))
    fig.savefig(directory / "phase_diagram.png", dpi=200)
    fig.savefig(directory / "phase_diagram.pdf")


if __name__ == "__main__":
    main()
