#!/usr/bin/env python3
"""Figures of `rheochaos dem ...` output directories.

  dem_plots.py map DIR/stress_map_<k>.csv [OUT.png]   local shear stress, like the paper's Video 1
  dem_plots.py flowcurve DIR                           DIR/flowcurve.csv -> DIR/flowcurve.png
  dem_plots.py series DIR                              DIR/time_series.csv -> DIR/gamma_dot.png

Reads only the CSV files (metadata lines start with '#').
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    lines = [line for line in Path(path).read_text().splitlines() if not line.startswith("#")]
    return np.genfromtxt(lines, delimiter=",", names=True, dtype=float, encoding="utf-8")


def stress_map(path, out=None):
    d = read_csv(path)
    xs, ys = np.unique(d["x"]), np.unique(d["y"])
    field = d["sigma_xy"].reshape(len(ys), len(xs))
    fig, ax = plt.subplots(figsize=(5, 5 * (ys[-1] - ys[0] + 1e-9) / (xs[-1] - xs[0] + 1e-9)))
    dx = xs[1] - xs[0] if len(xs) > 1 else 1.0
    dy = ys[1] - ys[0] if len(ys) > 1 else 1.0
    extent = (xs[0] - dx / 2, xs[-1] + dx / 2, ys[0] - dy / 2, ys[-1] + dy / 2)
    im = ax.imshow(field, origin="lower", extent=extent, cmap="inferno", aspect="equal")
    fig.colorbar(im, ax=ax, label=r"local $\sigma_{xy}$")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    out = Path(out) if out else Path(path).with_suffix(".png")
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    return out


def flowcurve(directory):
    d = read_csv(Path(directory) / "flowcurve.csv")
    fig, ax = plt.subplots(figsize=(4.5, 3.5))
    ax.errorbar(d["rate"], d["sigma_xy"], yerr=d["sigma_err"], fmt="o-", capsize=3)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\dot\gamma$")
    ax.set_ylabel(r"$\sigma_{xy}$")
    fig.tight_layout()
    out = Path(directory) / "flowcurve.png"
    fig.savefig(out, dpi=150)
    return out


def series(directory):
    d = read_csv(Path(directory) / "time_series.csv")
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.plot(d["t"], d["mean_gdot"], lw=0.8)
    ax.set_xlabel("t")
    ax.set_ylabel(r"$\dot\gamma(t)$")
    fig.tight_layout()
    out = Path(directory) / "gamma_dot.png"
    fig.savefig(out, dpi=150)
    return out


if __name__ == "__main__":
    if len(sys.argv) < 3 or sys.argv[1] not in ("map", "flowcurve", "series"):
        print(__doc__)
        sys.exit(2)
    kind, arg = sys.argv[1], sys.argv[2]
    if kind == "map":
        print(stress_map(arg, sys.argv[3] if len(sys.argv) > 3 else None))
    elif kind == "flowcurve":
        print(flowcurve(arg))
    else:
        print(series(arg))
