#!/usr/bin/python3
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
import matplotlib.pyplot as plt
import numpy as np


def read_csv(path):
    lines = [line for line in Path(path).read_text().splitlines() if not line.startswith("#")]
    return np.genfromtxt(lines, delimiter=",", names=True, dtype=float, encoding="utf-8")


def read_metadata(path):
    """The '# key: value' lines of a rheochaos CSV file."""
    metadata = {}
    for line in Path(path).read_text().splitlines():
        if line.startswith("#"):
            key, sep, value = line[1:].strip().partition(": ")
            if sep:
                metadata[key] = value
    return metadata


def label_log_axis(axis, at=None):
    """Every tick labelled: at the given values (e.g. the imposed ones), or at 1, 2 and 5 times
    each power of ten, so that an axis spanning a decade or less still shows several numbers."""
    from matplotlib.ticker import FixedLocator, FuncFormatter, LogLocator, NullFormatter

    axis.set_major_locator(FixedLocator(sorted(set(at))) if at is not None else LogLocator(subs=(1.0, 2.0, 5.0)))
    axis.set_major_formatter(FuncFormatter(lambda value, _: f"{value:g}"))
    axis.set_minor_formatter(NullFormatter())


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
    if quantity == "sigma_xy":  # changes sign: a diverging map centred on 0
        vmax = float(np.nanmax(np.abs(field))) or 1.0
        im = ax.imshow(field, origin="lower", extent=extent, cmap="RdBu_r", vmin=-vmax, vmax=vmax, aspect="equal",
                       interpolation="nearest")
    else:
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
    path = Path(directory) / "flowcurve.csv"
    d, meta = read_csv(path), read_metadata(path)
    d = np.atleast_1d(d)
    stress_control = meta.get("control") == "stress"
    fig, ax = plt.subplots(figsize=(5, 3.8))
    # Rate scans impose the rate and measure sigma (error in sigma); stress scans impose sigma and
    # measure the rate (error in the rate). nan errors (too few samples) are drawn without a bar.
    xerr = np.nan_to_num(d["rate_err"], nan=0.0) if stress_control else None
    yerr = None if stress_control else np.nan_to_num(d["sigma_err"], nan=0.0)
    y = d["sigma_imposed"] if stress_control else d["sigma_xy"]
    ax.errorbar(d["rate"], y, xerr=xerr, yerr=yerr, fmt="o-", capsize=3)
    ax.set_xscale("log")
    ax.set_yscale("log")
    imposed = np.asarray(y if stress_control else d["rate"])
    imposed = imposed[np.isfinite(imposed)]
    label_log_axis(ax.yaxis if stress_control else ax.xaxis, at=imposed if imposed.size <= 12 else None)
    label_log_axis(ax.xaxis if stress_control else ax.yaxis)
    ax.set_xlabel(r"$\dot\gamma$" + (" (measured)" if stress_control else " (imposed)"))
    ax.set_ylabel(r"$\sigma$ (imposed)" if stress_control else r"$\sigma_{xy}$ (measured)")
    title = "DEM flow curve"
    if "particles" in meta:
        title += f", N = {meta['particles']}"
    if "phi" in meta:
        title += f", $\\phi$ = {meta['phi']}"
    title += ", stress control" if stress_control else ", rate control"
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    out = Path(directory) / "flowcurve.png"
    fig.savefig(out, dpi=150)
    plt.close(fig)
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
    plt.close(fig)
    return out


if __name__ == "__main__":
    matplotlib.use("Agg")  # a script writes files; the functions leave a caller's backend (Jupyter's inline) alone
    if len(sys.argv) > 1 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0)
    if len(sys.argv) < 3 or sys.argv[1] not in ("map", "flowcurve", "series"):
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    kind, arg = sys.argv[1], sys.argv[2]
    if kind == "map":
        frame = int(sys.argv[3]) if len(sys.argv) > 3 else -1
        print(stress_map(arg, frame, sys.argv[4] if len(sys.argv) > 4 else None))
    elif kind == "flowcurve":
        print(flowcurve(arg))
    else:
        print(series(arg))
