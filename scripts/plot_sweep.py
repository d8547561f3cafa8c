#!/usr/bin/python3
"""The class map of a `rheochaos sweep` (the nonlinear counterpart of the paper's Fig. 4).

Reads DIR/sweep.csv and writes DIR/sweep_map.png: one cell per grid point coloured by the class
of its run (seed 0); a point whose initial conditions reached different classes (coexisting
attractors) is marked with a cross. For a (phi, sigma) sweep the linear-stability boundaries of
`rheochaos phase-diagram --json` are drawn over it (the same model flags must be given with
--model-flags when the sweep used non-default ones; L, the boundary condition and Gamma are
taken from the sweep's rows when they are the same at every point):

    scripts/plot_sweep.py runs/map
    scripts/plot_sweep.py runs/map --rheochaos build/bin/rheochaos --model-flags "--b 1 --c 1"
    scripts/plot_sweep.py runs/map --annotate      # lambda_1 (+- error) written in every cell

For a (gamma, length) sweep the lines of constant L/sqrt(Gamma) are drawn (the model is invariant
under t -> t/Gamma, y -> y/sqrt(Gamma), so its class depends on L/sqrt(Gamma) alone and
lambda_1 * Gamma is a function of it), and DIR/sweep_scaling.png plots lambda_1 * Gamma against
L/sqrt(Gamma) for every row.
"""
import argparse
import json
import shlex
import subprocess
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.patches import Patch

CLASSES = ["stationary", "jammed", "periodic", "quasi-periodic", "chaotic", "failed"]
COLOURS = ["#dbe9f6", "#2b6cb0", "#fdae61", "#a6d96a", "#d7191c", "#7f7f7f"]
LABELS = {"phi": r"$\phi$", "sigma": r"$\sigma_0$", "gamma": r"$\Gamma$", "length": r"$L$"}


def read_sweep(path):
    """Metadata ('# key: value') and rows (a list of dicts of strings) of a sweep file."""
    meta, rows, columns = {}, [], None
    for line in Path(path).read_text().splitlines():
        if line.startswith("# "):
            key, _, value = line[2:].partition(": ")
            meta[key] = value
        elif columns is None:
            columns = line.split(",")
        elif line:
            rows.append(dict(zip(columns, line.split(","))))
    return meta, rows


def axes_of(meta):
    """[(name, spacing), ...] from the '# grid:' line, e.g. x=phi:0.79:0.82:32:lin y=sigma:…"""
    axes = []
    for part in meta["grid"].split():
        if part.startswith(("x=", "y=")):
            name, _first, _last, _points, spacing = part[2:].split(":")
            axes.append((name, spacing))
    return axes


def grid_values(meta):
    """Every axis's grid values from the '# grid:' line (FIRST:LAST:POINTS, lin or log)."""
    values = []
    for part in meta["grid"].split():
        if part.startswith(("x=", "y=")):
            _name, first, last, points, spacing = part[2:].split(":")
            first, last, points = float(first), float(last), int(points)
            if points == 1:
                values.append(np.array([first]))
            elif spacing == "log":
                values.append(np.geomspace(first, last, points))
            else:
                values.append(np.linspace(first, last, points))
    return values


def edges(values, log):
    """Cell edges around sorted grid values (midpoints; in log space for a log axis)."""
    v = np.log(values) if log else np.asarray(values, dtype=float)
    if len(v) == 1:
        half = 0.5 if not log else np.log(1.5)
        return np.exp([v[0] - half, v[0] + half]) if log else np.array([v[0] - half, v[0] + half])
    mid = 0.5 * (v[1:] + v[:-1])
    e = np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])
    return np.exp(e) if log else e


def constant(rows, column):
    values = {row[column] for row in rows}
    return float(values.pop()) if len(values) == 1 else None


def linear_boundaries(args, rows, phi_min, phi_max):
    """The phase diagram's boundaries over the sweep's phi range, or None if it cannot be run."""
    cmd = [args.rheochaos, "phase-diagram", "--json", "--no-plot", "--phi-min", repr(phi_min),
           "--phi-max", repr(phi_max), "--phi-points", "201"]
    length, gamma = constant(rows, "length"), constant(rows, "gamma")
    cmd += ["--length", repr(length)] if length is not None else ["--length"]
    if gamma is not None:
        cmd += ["--gamma", repr(gamma)]
    cmd += ["--bc", args.bc] + shlex.split(args.model_flags)
    try:
        return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    except (OSError, subprocess.CalledProcessError) as error:
        print(f"plot_sweep: no linear boundaries ({error})")
        return None


def draw_boundaries(ax, report, phi_is_x):
    phi = np.array([b["phi"] for b in report["boundaries"]])

    def curve(key, index, finite=False):
        values = []
        for b in report["boundaries"]:
            interval = b[key][0] if finite else b[key]
            values.append(np.nan if interval is None else interval[index])
        return np.array(values)

    styles = [("unstable", False, "k", "--", "flow unstable (L = inf)"),
              ("time_dependent_finite", True, "k", ":", "time-dependent at this L"),
              ("jammed", False, "#08306b", "-", "jammed (gdot < 0)")]
    for key, finite, colour, style, label in styles:
        if finite and not report.get("lengths"):
            continue
        for index in (0, 1):
            sigma = curve(key, index, finite)
            xy = (phi, sigma) if phi_is_x else (sigma, phi)
            ax.plot(*xy, color=colour, linestyle=style, linewidth=1.2, label=label if index == 0 else None)


def draw_scaling_lines(ax, xs, ys, gamma_is_x):
    """Lines of constant L/sqrt(Gamma) through the grid's points (the model's scaling invariant)."""
    gammas, lengths = (xs, ys) if gamma_is_x else (ys, xs)
    ells = sorted({round(float(L / np.sqrt(g)), 6) for g in gammas for L in lengths})
    g = np.geomspace(0.5 * np.min(gammas), 2 * np.max(gammas), 50)
    for ell in ells:
        L = ell * np.sqrt(g)
        ax.plot(*((g, L) if gamma_is_x else (L, g)), color="k", linewidth=0.5, alpha=0.4)
    ax.plot([], [], color="k", linewidth=0.5, alpha=0.4, label=r"constant $L/\sqrt{\Gamma}$")


def annotate(ax, rows, xname, yname, one_axis):
    """lambda_1 (and its error) in each cell of seed 0."""
    for r in rows:
        if r["seed"] != "0" and not one_axis:
            continue
        lam, err = float(r["lambda1"]), float(r["lambda1_err"])
        if np.isnan(lam):
            continue
        x = float(r[xname])
        y = float(r["seed"]) if one_axis else float(r[yname])
        text = f"{lam:.3g}" + ("" if np.isnan(err) else f"\n\u00b1{err:.2g}")
        ax.text(x, y, text, ha="center", va="center", fontsize=6)


def scaling_plot(rows, out):
    """lambda_1 * Gamma against L/sqrt(Gamma), one marker per row, coloured by class."""
    fig, ax = plt.subplots(figsize=(5.2, 3.6))
    for k, name in enumerate(CLASSES):
        sel = [r for r in rows if r["class"] == name and r["lambda1"] != "nan"]
        if not sel:
            continue
        ell = np.array([float(r["length"]) / np.sqrt(float(r["gamma"])) for r in sel])
        lam = np.array([float(r["lambda1"]) * float(r["gamma"]) for r in sel])
        err = np.array([float(r["lambda1_err"]) * float(r["gamma"]) for r in sel])
        ax.errorbar(ell, lam, yerr=np.nan_to_num(err), fmt="o", color=COLOURS[k], mec="k", ms=5,
                    capsize=2, label=name)
    ax.axhline(0, color="k", linewidth=0.5)
    ax.set_xscale("log")
    ax.set_xlabel(r"$L/\sqrt{\Gamma}$")
    ax.set_ylabel(r"$\lambda_1 \Gamma$")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    print(f"plot_sweep: wrote {out}")


def main():
    matplotlib.use("Agg")  # the script writes files; an importer (a notebook) keeps its backend
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory", help="the sweep's --output directory (holds sweep.csv)")
    parser.add_argument("--output", help="PNG to write (default DIR/sweep_map.png)")
    parser.add_argument("--rheochaos", default="build/bin/rheochaos", help="the rheochaos binary for the linear boundaries")
    parser.add_argument("--bc", default="walls", help="boundary condition of the sweep (for the finite-L window)")
    parser.add_argument("--model-flags", default="", help="model flags of the sweep, passed to phase-diagram")
    parser.add_argument("--no-boundaries", action="store_true", help="do not overlay the linear-stability boundaries")
    parser.add_argument("--annotate", action="store_true", help="write lambda_1 +- error in every cell")
    args = parser.parse_args()

    meta, rows = read_sweep(Path(args.directory) / "sweep.csv")
    axes = axes_of(meta)
    xname, xspacing = axes[0]
    yname, yspacing = axes[1] if len(axes) > 1 else ("seed", "lin")  # one axis: a row per seed
    one_axis = len(axes) == 1  # then the rows of the map are the seeds
    nx = 1 + max(int(r["ix"]) for r in rows)
    ny = 1 + max(int(r["seed"] if one_axis else r["iy"]) for r in rows)
    code = np.full((ny, nx), np.nan)
    mixed = np.zeros((ny, nx), dtype=bool)
    xs, ys = np.full(nx, np.nan), np.arange(ny, dtype=float)
    for r in rows:
        ix, iy = int(r["ix"]), int(r["seed"] if one_axis else r["iy"])
        xs[ix] = float(r[xname])
        if not one_axis:
            ys[iy] = float(r[yname])
        k = CLASSES.index(r["class"]) if r["class"] in CLASSES else len(CLASSES) - 1
        if one_axis or r["seed"] == "0":
            code[iy, ix] = k
    # A point whose initial conditions reached different classes: coexisting attractors.
    for r in rows:
        ix, iy = int(r["ix"]), int(r["iy"])
        if not one_axis and r["class"] in CLASSES and not np.isnan(code[iy, ix]) and CLASSES.index(r["class"]) != code[iy, ix]:
            mixed[iy, ix] = True
    # Points not computed yet have no value on their axis: take it from the '# grid:' line.
    grid = grid_values(meta)
    if len(grid[0]) >= nx:
        nx = len(grid[0])
        xs = np.where(np.isnan(np.resize(xs, nx)) | (np.arange(nx) >= len(xs)), grid[0], np.resize(xs, nx))
        code = np.pad(code, ((0, 0), (0, nx - code.shape[1])), constant_values=np.nan)
        mixed = np.pad(mixed, ((0, 0), (0, nx - mixed.shape[1])))
    if not one_axis and len(grid) > 1 and len(grid[1]) >= ny:
        ny = len(grid[1])
        ys = np.where(np.isnan(np.resize(ys, ny)) | (np.arange(ny) >= len(ys)), grid[1], np.resize(ys, ny))
        code = np.pad(code, ((0, ny - code.shape[0]), (0, 0)), constant_values=np.nan)
        mixed = np.pad(mixed, ((0, ny - mixed.shape[0]), (0, 0)))

    fig, ax = plt.subplots(figsize=(7.6, 4.8))
    ax.pcolormesh(edges(xs, xspacing == "log"), edges(ys, yspacing == "log" and not one_axis), code,
                  cmap=ListedColormap(COLOURS), vmin=-0.5, vmax=len(CLASSES) - 0.5, shading="flat")
    my, mx = np.nonzero(mixed)
    if len(mx):
        ax.plot(xs[mx], ys[my], "kx", markersize=5, label="seeds disagree")
    if xspacing == "log":
        ax.set_xscale("log")
    if yspacing == "log":
        ax.set_yscale("log")
    if not args.no_boundaries and {xname, yname} == {"phi", "sigma"}:
        phis = xs if xname == "phi" else ys
        report = linear_boundaries(args, rows, float(np.nanmin(phis)), float(np.nanmax(phis)))
        if report:
            limits = ax.get_xlim(), ax.get_ylim()
            draw_boundaries(ax, report, xname == "phi")
            ax.set_xlim(limits[0])
            ax.set_ylim(limits[1])
    if {xname, yname} == {"gamma", "length"}:
        limits = ax.get_xlim(), ax.get_ylim()
        draw_scaling_lines(ax, xs, ys, xname == "gamma")
        ax.set_xlim(limits[0])
        ax.set_ylim(limits[1])
        scaling_plot(rows, Path(args.directory) / "sweep_scaling.png")
    if args.annotate:
        annotate(ax, rows, xname, yname, one_axis)
    ax.set_xlabel(LABELS.get(xname, xname))
    ax.set_ylabel(LABELS.get(yname, yname))
    present = sorted({int(c) for c in code[~np.isnan(code)]})
    handles = [Patch(facecolor=COLOURS[k], edgecolor="k", label=CLASSES[k]) for k in present]
    handles += ax.get_legend_handles_labels()[0]
    ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1), framealpha=0.8)
    ax.set_title(f"sweep: {len(rows)} of {meta.get('tasks', '?')} runs", fontsize=9)
    out = Path(args.output) if args.output else Path(args.directory) / "sweep_map.png"
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    print(f"plot_sweep: wrote {out}")


if __name__ == "__main__":
    main()
