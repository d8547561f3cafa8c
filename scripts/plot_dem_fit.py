#!/usr/bin/python3
"""Figures of the DEM -> fit -> model -> DEM loop (data/dem_fit, README "Fitting").

    scripts/plot_dem_fit.py data/dem_fit

Reads DIR/fit/fit.json (rheochaos fit flowcurve --output DIR/fit), DIR/runs/*/flowcurve.csv
(rate scans phi*_N*, stress scans stress_phi*_N*) and DIR/windows.json (scripts/dem_fit_windows.py)
and writes DIR/flow_curves.png (data and fitted model), DIR/a_of_phi.png (per-phi a with the
power law) and DIR/stress_runs.png (relative rate fluctuation of the stress-controlled runs with
the model's predicted windows).
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def read_csv(path):
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(rows))


def col(rows, name):
    return np.array([float(r[name]) for r in rows])


def main(root):
    root = Path(root)
    fit = json.loads((root / "fit" / "fit.json").read_text())
    b, c = fit["b"], fit["c"]
    colors = plt.cm.viridis(np.linspace(0, 0.9, len(fit["phi"])))

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    sigma = np.logspace(-7, -0.5, 4000)
    for phi, a, color in zip(fit["phi"], fit["a"], colors):
        for run in sorted((root / "runs").glob(f"phi{phi:g}_N*/flowcurve.csv")):
            rows = read_csv(run)
            n = run.parent.name.split("_N")[1]
            ax.errorbar(col(rows, "rate"), col(rows, "sigma_xy"), yerr=col(rows, "sigma_err"), fmt="o" if n == "1000" else "s",
                        ms=4, color=color, mfc=color if n == "1000" else "none", label=f"DEM phi={phi:g} N={n}")
        g = a * np.sqrt(sigma) - b * sigma + c * sigma**2
        flowing = g > 0
        ax.plot(np.where(flowing, g, np.nan), sigma, "-", color=color, lw=1)
    for run in sorted((root / "runs").glob("stress_phi*/flowcurve.csv")):
        rows = read_csv(run)
        rate = col(rows, "rate")
        ax.plot(np.clip(rate, 1e-6, None), col(rows, "sigma_imposed"), "x", color="k", ms=5)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(5e-6, 0.5)
    ax.set_ylim(1e-6, 0.1)
    ax.set_xlabel("strain rate")
    ax.set_ylabel("shear stress sigma_xy")
    ax.set_title(f"DEM flow curves and the fit (b = {b:.3g}, c = {c:.3g}); x: stress control")
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(root / "flow_curves.png", dpi=120)

    fig, ax = plt.subplots(figsize=(5.2, 3.8))
    phi = np.array(fit["phi"])
    ax.errorbar(phi, fit["a"], yerr=fit["a_err"], fmt="o", color="C0", label="per-phi a (joint fit)")
    if "phi_eta" in fit and fit["phi_eta"] is not None:
        grid = np.linspace(phi.min() - 0.002, fit["phi_eta"], 200)
        ax.plot(grid, fit["law_K"] * (fit["phi_eta"] - grid) ** fit["beta"], "-", color="C1", label="power law")
        ax.axvline(fit["phi_c"], color="C3", ls="--", lw=1, label=f"phi_c = {fit['phi_c']:.4f}")
        ax.axhline(fit["a_c"], color="C3", ls=":", lw=1, label="a_c = 4b/3 (b/6c)^1/2")
    ax.set_xlabel("phi")
    ax.set_ylabel("a (data units)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(root / "a_of_phi.png", dpi=120)

    windows_file = root / "windows.json"
    runs = sorted((root / "runs").glob("stress_phi*/flowcurve.csv"))
    if runs:
        windows = json.loads(windows_file.read_text()) if windows_file.exists() else {}
        fig, axes = plt.subplots(len(runs), 1, figsize=(6.0, 2.0 * len(runs)), sharex=True, squeeze=False)
        for ax, run in zip(axes[:, 0], runs):
            rows = read_csv(run)
            s, rate, std = col(rows, "sigma_imposed"), col(rows, "rate"), col(rows, "std_gdot")
            name = run.parent.name
            phi_run = name.split("_phi")[1].split("_N")[0]
            ax.plot(s, std / np.maximum(np.abs(rate), 1e-12), "o-", ms=4, label="std/mean of the rate")
            ax.plot(s, np.abs(rate) / 1e-3, "s", ms=3, mfc="none", label="|mean rate| / 1e-3")
            w = windows.get(phi_run, {})
            for key, color in (("time_dependent", "C3"), ("jammed", "C7")):
                if w.get(key):
                    ax.axvspan(*w[key], color=color, alpha=0.25, label=f"model: {key}")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_ylabel(f"phi {phi_run}")
            ax.legend(fontsize=6)
        axes[-1, 0].set_xlabel("imposed stress")
        fig.tight_layout()
        fig.savefig(root / "stress_runs.png", dpi=120)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "data/dem_fit")
