#!/usr/bin/env python3
"""Figures of `rheochaos dem ...` output directories.

  dem_plots.py map DIR|DIR/stress_maps.h5 [K] [OUT.png]  frame K (default: the last) of the local
                                                       shear stress maps, like the paper's Video 1
                                                       -> DIR/stress_map_<K>.png
  dem_plots.py flowcurve DIR                           DIR/flowcurve.csv -> DIR/flowcurve.png
  dem_plots.py series DIR                              DIR/time_series.csv -> DIR/gamma_dot.png

Reads the CSV files (metadata lines start with '#') and, for maps, stress_maps.h5 with h5py
(format in notes/io-formats.md: /x, /y cell centres, /t, /sigma_xy and /pressure as t x y x x).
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


def stress_map(path, frame=-1, out=None, quantity="sigma_xy"):
    import h5py

    path = Path(path)
    if path.is_dir():
        path = path / "stress_maps.h5"
    with h5py.File(path, "r") as f:
        t = f["t"][:]
        if len(t) == 0:
            raise SystemExit(f"{path}: no complete map yet")
        k = int(frame) % len(t)
        xs, ys = f["x"][:], f["y"][:]
        field = f[quantity][k]  # ny x nx
        attrs = dict(f.attrs)
    dx = xs[1] - xs[0] if len(xs) > 1 else 1.0
    dy = ys[1] - ys[0] if len(ys) > 1 else 1.0
    extent = (xs[0] - dx / 2, xs[-1] + dx / 2, ys[0] - dy / 2, ys[-1] + dy / 2)
    aspect = (extent[3] - extent[2]) / (extent[1] - extent[0])
    fig, ax = plt.subplots(figsize=(5.6, 4.6 * aspect + 0.4))
    im = ax.imshow(field, origin="lower", extent=extent, cmap="inferno", aspect="equal", interpolation="nearest")
    label = {"sigma_xy": r"local shear stress $\sigma_{xy}$", "pressure": r"local pressure $p$"}.get(quantity, quantity)
    fig.colorbar(im, ax=ax, label=label, shrink=0.9)
    ax.set_xlabel("x (flow direction)")
    ax.set_ylabel("y (gradient direction)")
    clock = "strain" if "strain" in str(attrs.get("time_axis", "")) else "t"
    title = str(attrs.get("command", "dem"))
    if "phi" in attrs:
        title += f", $\\phi$ = {attrs['phi']}"
    ax.set_title(f"{title}: {clock} = {t[k]:.4g} (frame {k})", fontsize=9)
    out = Path(out) if out else path.parent / f"stress_map_{k}.png"
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)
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
        frame = int(sys.argv[3]) if len(sys.argv) > 3 else -1
        print(stress_map(arg, frame, sys.argv[4] if len(sys.argv) > 4 else None))
    elif kind == "flowcurve":
        print(flowcurve(arg))
    else:
        print(series(arg))
