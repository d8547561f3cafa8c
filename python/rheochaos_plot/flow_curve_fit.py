#!/usr/bin/python3
"""Residual plot of `rheochaos fit flowcurve` (issue 10, flow-curve fit).

Reads the directory that `fit flowcurve … --output DIR` (or `rheochaos.fit_flowcurve(…,
output=DIR)`) writes — fit.json (a per set, b, c, chi2_dof) and residuals.csv (set, phi, sigma,
gdot, gdot_fit, residual, jammed) — and draws two panels over the stress, in the data's units:
the data with the fitted flow curves g(σ) = a σ^½ − b σ + c σ², one colour per set (jammed points,
which enter as constraints g(σ) ≤ 0, as open markers at the bottom edge), and the normalised
residuals (γ̇ − g(σ))/s with the bands |r| < 1 and < 2 (s is the effective error the fit used,
so a good fit scatters inside them). Writes DIR/residuals.png, or -o OUT, and prints its path.

Usage:
    flow_curve_fit.py DIR [-o OUT.png]

Uses only numpy and matplotlib (Debian python3-numpy, python3-matplotlib).
"""
import argparse
import csv
import json
import sys
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np


def read_residuals(path):
    """residuals.csv as a dict of numpy columns (its '#' metadata lines skipped)."""
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    if not rows:
        raise ValueError(f"{path}: no residual rows")
    return {name: np.array([float(r[name]) for r in rows]) for name in rows[0]}


def flow_curve(sigma, a, b, c):
    return a * np.sqrt(sigma) - b * sigma + c * sigma ** 2


def draw(fit, res, axes):
    """Data with fitted curves on axes[0], normalised residuals on axes[1]."""
    top, bottom = axes
    sets = fit["a"] if isinstance(fit["a"], list) else [fit["a"]]
    phis = fit["phi"] if isinstance(fit["phi"], list) else [fit["phi"]]
    colors = plt.cm.viridis(np.linspace(0, 0.9, max(len(sets), 1)))
    flowing = res["jammed"] == 0
    positive = res["sigma"][res["sigma"] > 0]
    grid = np.logspace(np.log10(positive.min()) - 0.2, np.log10(positive.max()) + 0.2, 400)
    floor = 0.5 * res["gdot"][flowing & (res["gdot"] > 0)].min()
    any_jammed = False
    for k, (a, phi) in enumerate(zip(sets, phis)):
        mine = res["set"] == k
        keep = mine & flowing
        error = np.abs((res["gdot"] - res["gdot_fit"]) / res["residual"])
        top.errorbar(res["sigma"][keep], res["gdot"][keep], yerr=np.where(np.isfinite(error[keep]), error[keep], 0),
                     fmt="o", ms=3.5, color=colors[k], label=f"φ = {phi:g}")
        jammed = mine & ~flowing
        if jammed.any():
            top.plot(res["sigma"][jammed], np.full(jammed.sum(), floor), "v", mfc="none", color=colors[k], ms=5,
                     label="jammed: g(σ) ≤ 0" if not any_jammed else None)
            any_jammed = True
        curve = flow_curve(grid, a, fit["b"], fit["c"])
        top.plot(grid, np.where(curve > 0, curve, np.nan), "-", lw=1, color=colors[k])  # broken where g <= 0
        bottom.plot(res["sigma"][keep], res["residual"][keep], "o", ms=3.5, color=colors[k])
    top.set_xscale("log")
    top.set_yscale("log")
    top.set_ylabel(r"$\dot\gamma$")
    top.legend(fontsize=7, ncol=2)
    top.set_title(f"b = {fit['b']:.4g} ± {fit['b_err']:.2g}, c = {fit['c']:.4g} ± {fit['c_err']:.2g}, "
                  f"χ²/dof = {fit['chi2_dof']:.3g}", fontsize=9)
    bottom.axhspan(-2, 2, color="0.92", lw=0)
    bottom.axhspan(-1, 1, color="0.82", lw=0)
    bottom.axhline(0, color="k", lw=0.6)
    bottom.set_xscale("log")
    bottom.set_xlabel(r"$\sigma$")
    bottom.set_ylabel(r"$(\dot\gamma - g(\sigma))/s$")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("directory", type=Path, help="output directory of `fit flowcurve --output`")
    parser.add_argument("-o", "--output", type=Path, help="PNG to write (default DIR/residuals.png)")
    args = parser.parse_args(argv)
    try:
        fit = json.loads((args.directory / "fit.json").read_text())
        res = read_residuals(args.directory / "residuals.csv")
    except (OSError, ValueError, KeyError) as e:
        parser.exit(2, f"flow_curve_fit.py: error: {e}\n")
    matplotlib.use("Agg")
    fig, axes = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=True, gridspec_kw=dict(height_ratios=(2, 1)))
    draw(fit, res, axes)
    fig.tight_layout()
    out = args.output or args.directory / "residuals.png"
    fig.savefig(out, dpi=130)
    print(out)


if __name__ == "__main__":
    sys.exit(main())
