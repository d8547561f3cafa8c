#!/usr/bin/python3
"""Power spectra C(omega) at increasing stress, shifted vertically (like the paper's Fig. 6).

Reads the spectrum.csv that `rheochaos spectrum FILE --output DIR` writes into DIR (columns
omega, c, density; '# key: value' metadata naming the input series) and draws C(omega) on log
axes, one curve per DIR, from the lowest imposed stress (bottom) to the highest (top). Each curve
is divided by its largest value and shifted by a factor SHIFT from the one below; a dashed
omega^-2 line shows the background the paper reports for its particle simulations. Curves of
stationary series (fluctuations at round-off) are left out with a note: they have no spectrum.

Usage:
    spectra.py DIR [DIR ...] [-o OUT.png] [--shift 1e8] [--floor 1e-8] [--omega-min W]
               [--omega-max W]
               [--title TEXT]

sigma_0 is read from the input time series' metadata ("sigma"); without it the curve is labelled
with its directory name. Without -o: ./spectra.png. Uses numpy and matplotlib only.
"""
import argparse
import sys
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np


def read_csv(path):
    """('# key: value' metadata dict, names, 2-d array) of a rheochaos CSV file."""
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
        rows.append([float(x) for x in fields])
    return metadata, names, np.array(rows, dtype=float).reshape(-1, len(names or []))


def read_metadata(path):
    """Only the '# key: value' lines at the top of a CSV file (an input series may be long)."""
    metadata = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            key, sep, value = line[1:].strip().partition(": ")
            if sep:
                metadata[key] = value
    return metadata


def input_sigma(metadata):
    """sigma_0 of the series a spectrum was computed from, if its file says."""
    source = metadata.get("input")
    if not source or not Path(source).exists():
        return None
    try:
        return float(read_metadata(source)["sigma"])
    except (KeyError, ValueError):
        return None


def main(argv=None):
    matplotlib.use("Agg")  # a script writes files; the functions leave a caller's backend (Jupyter's inline) alone
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dirs", nargs="+", help="output directories of `rheochaos spectrum`")
    parser.add_argument("-o", "--output", default="spectra.png", help="PNG file to write")
    parser.add_argument("--shift", type=float, default=1e8, help="factor between curves")
    parser.add_argument("--floor", type=float, default=1e-8, help="hide C below FLOOR x its maximum")
    parser.add_argument("--omega-min", type=float, default=None, help="smallest omega shown")
    parser.add_argument("--omega-max", type=float, default=None, help="largest omega shown")
    parser.add_argument("--title", default=None)
    args = parser.parse_args(argv)

    curves = []
    for d in args.dirs:
        path = Path(d) / "spectrum.csv" if Path(d).is_dir() else Path(d)
        meta, names, data = read_csv(path)
        if names is None or "c" not in names or len(data) == 0:
            raise SystemExit(f"spectra: {path}: not a spectrum.csv of rheochaos spectrum")
        if meta.get("stationary") == "true":
            print(f"spectra: {d}: stationary series (no fluctuations), left out", file=sys.stderr)
            continue
        sigma = input_sigma(meta)
        label = rf"$\sigma_0 = {sigma:g}$" if sigma is not None else Path(d).name
        curves.append((sigma if sigma is not None else np.inf, label, meta, data[:, names.index("omega")], data[:, names.index("c")]))
    if not curves:
        raise SystemExit("spectra: nothing to plot")
    curves.sort(key=lambda c: c[0])

    fig, ax = plt.subplots(figsize=(6.0, 1.2 + 1.1 * len(curves)))
    colors = plt.cm.viridis(np.linspace(0.1, 0.85, len(curves)))
    omega_hi = 0
    for i, (sigma, label, meta, omega, c) in enumerate(curves):
        keep = omega > 0
        if args.omega_min:
            keep &= omega >= args.omega_min
        if args.omega_max:
            keep &= omega <= args.omega_max
        omega, c = omega[keep], c[keep]
        top = c.max()
        y = np.where(c > args.floor * top, c / top, np.nan) * args.shift**i
        ax.loglog(omega, y, lw=0.8, color=colors[i])
        ax.text(omega[-1] * 1.05, args.shift**i * args.floor**0.25, label, va="center", fontsize=9, color=colors[i])
        omega_hi = max(omega_hi, omega[-1])
        if "fundamental" in meta and meta["fundamental"] not in ("", "none"):
            w = float(meta["fundamental"])
            ax.plot([w], [1.5 * args.shift**i], marker="v", ms=4, color=colors[i])
    # omega^-2 guide through the top curve's range
    lo, hi = ax.get_xlim()
    guide = np.geomspace(lo * 3, hi / 3, 10)
    ax.loglog(guide, 10 * args.shift ** (len(curves) - 1) * (guide / guide[0]) ** -2.0, "k--", lw=0.8)
    ax.text(guide[2], 10 * args.shift ** (len(curves) - 1) * (guide[2] / guide[0]) ** -2.0 * 3, r"$\omega^{-2}$", fontsize=9)
    ax.set_xlim(lo, omega_hi * 2.5)
    ax.set_xlabel(r"angular frequency $\omega$")
    ax.set_ylabel(r"$C(\omega)/C_{\max}$, shifted by $10^{%g}$ per curve" % round(np.log10(args.shift), 2))
    ax.set_title(args.title or "power spectrum of the strain rate (triangles: fundamental)", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"spectra: wrote {args.output}")


if __name__ == "__main__":
    main()
