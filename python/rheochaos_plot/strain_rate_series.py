#!/usr/bin/python3
"""Spatially averaged strain rate <gdot>(t) of one or more runs (paper Fig. 3, model part).

Reads the time-series CSV of each run (`rheochaos integrate --output DIR` writes
DIR/time_series.csv; the format is in notes/io-formats.md) and draws one panel per run, stacked
with a shared time axis, in order of the imposed stress. Each panel is labelled with sigma_0 and
the time average and standard deviation of <gdot> over the second half of the run.

Usage:
    strain_rate_series.py RUN [RUN ...] [-o OUT.png] [--t-min T] [--title TEXT]

RUN is a run directory or a time-series CSV file. Without -o, a single run directory gets
DIR/strain_rate.png, several runs ./strain_rate_series.png. A PDF is written next to the PNG.
Uses only numpy and matplotlib (Debian python3-numpy, python3-matplotlib).
"""
import argparse
import sys
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np


def read_time_series(path):
    """A rheochaos time series: ('# key: value' metadata dict, {column: array})."""
    metadata, rows, names = {}, [], None
    for line in Path(path).read_text().splitlines():
        if line.startswith("#"):
            key, sep, value = line[1:].strip().partition(": ")
            if sep:
                metadata[key] = value
            continue
        if not line.strip():
            continue
        fields = line.split(",")
        if names is None:
            names = fields
            continue
        if len(fields) != len(names):
            break  # a row torn by a killed run
        try:
            rows.append([float(x) for x in fields])
        except ValueError:
            break
    if names is None or "mean_gdot" not in names:
        raise SystemExit(f"{path}: not a rheochaos time series (no mean_gdot column)")
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    return metadata, {name: data[:, i] for i, name in enumerate(names)}


def csv_of(run):
    path = Path(run)
    return path / "time_series.csv" if path.is_dir() else path


# The figure's style, applied only while main() draws: a notebook that calls it keeps its rcParams.
STYLE = {"font.size": 9, "axes.linewidth": 0.7, "font.family": "serif", "mathtext.fontset": "cm",
         "xtick.direction": "in", "ytick.direction": "in", "xtick.top": True, "ytick.right": True}


@plt.rc_context(STYLE)
def main(argv=None):
    matplotlib.use("Agg")  # a script writes files; the functions leave a caller's backend (Jupyter's inline) alone
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+", help="run directories or time-series CSV files")
    parser.add_argument("-o", "--output", help="PNG file to write")
    parser.add_argument("--t-min", type=float, default=None, help="hide t < T (transient)")
    parser.add_argument("--title", default=None)
    args = parser.parse_args(argv)

    runs = []
    for run in args.runs:
        meta, cols = read_time_series(csv_of(run))
        if len(cols["t"]) == 0:
            print(f"strain_rate_series: {run}: no rows, skipped", file=sys.stderr)
            continue
        sigma = float(meta.get("sigma", "nan"))
        runs.append((sigma, meta, cols))
    if not runs:
        raise SystemExit("strain_rate_series: nothing to plot")
    runs.sort(key=lambda r: r[0])

    if args.output:
        out = Path(args.output)
    elif len(args.runs) == 1 and Path(args.runs[0]).is_dir():
        out = Path(args.runs[0]) / "strain_rate.png"
    else:
        out = Path("strain_rate_series.png")

    n = len(runs)
    fig, axes = plt.subplots(n, 1, figsize=(6.4, 0.95 * n + 0.9 + (0.6 if n == 1 else 0.0)), sharex=True, squeeze=False)
    axes = axes[:, 0]
    colours = plt.cm.viridis(np.linspace(0.0, 0.85, n))
    t_lo = min(c["t"][0] for _, _, c in runs) if args.t_min is None else args.t_min
    t_hi = max(c["t"][-1] for _, _, c in runs)
    for ax, (sigma, meta, cols), colour in zip(axes, runs, colours):
        t, g = cols["t"], cols["mean_gdot"]
        keep = t >= t_lo
        ax.plot(t[keep], g[keep], color=colour, lw=0.6)
        half = t >= 0.5 * (t[0] + t[-1])
        mean, std = g[half].mean(), g[half].std()
        ax.axhline(mean, color="0.55", lw=0.5, ls=(0, (4, 3)), zorder=0)
        lo, hi = g[keep].min(), g[keep].max()
        span = max(hi - lo, 0.04 * abs(mean), 1e-6)
        if hi - lo < 0.04 * abs(mean):  # (nearly) stationary: centre the line
            lo = hi = g[keep][-1]
            lo -= 0.35 * span
        ax.set_ylim(lo - 0.08 * span, hi + 0.55 * span)  # headroom for the labels
        ax.text(0.012, 0.93, rf"$\sigma_0 = {sigma:g}$", transform=ax.transAxes, va="top", ha="left",
                fontsize=8.5)
        std_text = f"{std:.4f}"
        if std < 1e-4:
            base, exponent = f"{std:.0e}".split("e")
            std_text = rf"{base}\times 10^{{{int(exponent)}}}" if std > 0 else "0"
        ax.text(0.988, 0.93, rf"$\overline{{\langle\dot\gamma\rangle}} = {mean:.4f} \pm {std_text}$",
                transform=ax.transAxes, va="top", ha="right", fontsize=7.5, color="0.3")
        ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(3))
        ax.tick_params(labelsize=7.5)
    axes[-1].set_xlim(t_lo, t_hi)
    axes[-1].set_xlabel(r"time $t$")
    if n == 1:  # one panel: its own label, which fits its height
        axes[0].set_ylabel(r"$\langle\dot\gamma\rangle(t)$", fontsize=9)
    else:
        fig.supylabel(r"spatial mean strain rate $\langle\dot\gamma\rangle(t)$", fontsize=9, x=0.015)
    first = runs[0][1]
    title = args.title
    if title is None:
        parts = []
        for key, label in (("phi", r"\phi"), ("gamma", r"\Gamma"), ("length", "L")):
            if key in first:
                parts.append(rf"${label} = {float(first[key]):g}$")
        for key in ("bc", "scheme"):
            if key in first:
                parts.append(f"{key} {first[key]}")
        title = ",  ".join(parts)
    if title:
        axes[0].set_title(title, fontsize=9)
    fig.tight_layout(h_pad=0.25)
    fig.subplots_adjust(left=0.13)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=200)
    fig.savefig(out.with_suffix(".pdf"))
    print(out)


if __name__ == "__main__":
    main()
