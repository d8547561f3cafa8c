#!/usr/bin/python3
"""Figures of the DEM -> fit -> model -> DEM loop (data/dem_fit, README "Fitting").

    scripts/plot_dem_fit.py data/dem_fit

Reads the two fits DIR/fit_rate (rate scans only) and DIR/fit_constrained (rate and stress
scans, jammed points as constraints) — fit.json and windows.json (scripts/dem_fit_windows.py) of
each — and DIR/runs/*/flowcurve.csv (rate scans phi*_N*, stress scans stress_phi*_N*, single
stress runs single_phi*), and writes DIR/flow_curves.png (data and both fitted models),
DIR/a_of_phi.png (per-phi a with the power laws) and DIR/stress_runs.png (mean rate and its
relative fluctuation in the stress-controlled runs, with both models' predicted windows) and
DIR/series.png and DIR/series.txt (the rate of the long stress-controlled runs series_*,
rate_series.csv: their time_series.csv thinned by `dem_fit_loop.sh thin`).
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


def phi_of(path):
    with open(path) as f:
        for line in f:
            if line.startswith("# phi:"):
                return float(line.split(":", 1)[1])
    return None


def runs_at(root, pattern, phi):
    return [r for r in sorted((root / "runs").glob(pattern)) if phi_of(r) is not None and abs(phi_of(r) - phi) < 1e-9]


def col(rows, name):
    return np.array([float(r[name]) for r in rows])


FITS = (("fit_rate", "rate scans only", "-"), ("fit_constrained", "with stress scans, jammed = constraints", "--"))


def main(root):
    root = Path(root)
    fits = {name: json.loads((root / name / "fit.json").read_text()) for name, _, _ in FITS}
    phis = sorted({p for f in fits.values() for p in f["phi"]})
    colors = dict(zip(phis, plt.cm.viridis(np.linspace(0, 0.9, len(phis)))))

    fig, ax = plt.subplots(figsize=(7.0, 5.2))
    sigma = np.logspace(-7, -0.5, 4000)
    for phi in phis:
        color = colors[phi]
        for run in runs_at(root, "phi*_N*/flowcurve.csv", phi):
            rows = read_csv(run)
            n = run.parent.name.split("_N")[1]
            ax.errorbar(col(rows, "rate"), col(rows, "sigma_xy"), yerr=col(rows, "sigma_err"), fmt="o" if n == "1000" else "s",
                        ms=4, color=color, mfc=color if n == "1000" else "none", label=f"rate control phi={phi:g} N={n}")
        for run in runs_at(root, "stress_phi*_N*/flowcurve.csv", phi):
            rows = read_csv(run)
            ax.plot(np.clip(col(rows, "rate"), 2e-6, None), col(rows, "sigma_imposed"), "x", color=color, ms=6)
        for name, _, style in FITS:
            f = fits[name]
            if phi in f["phi"]:
                a = f["a"][f["phi"].index(phi)]
                g = a * np.sqrt(sigma) - f["b"] * sigma + f["c"] * sigma**2
                ax.plot(np.where(g > 0, g, np.nan), sigma, style, color=color, lw=1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(1.5e-6, 0.5)
    ax.set_ylim(1e-6, 0.1)
    ax.set_xlabel("strain rate (x at 2e-6: stress control, at rest)")
    ax.set_ylabel("shear stress")
    ax.set_title("DEM flow curves (N = 1000 filled, 4000 open; x: stress control)\n"
                 "fits: solid rate scans only, dashed with stress scans (jammed = constraints)", fontsize=8)
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(root / "flow_curves.png", dpi=120)

    fig, ax = plt.subplots(figsize=(5.6, 4.0))
    for k, (name, label, style) in enumerate(FITS):
        f = fits[name]
        phi = np.array(f["phi"])
        ax.errorbar(phi + 0.0003 * k, f["a"], yerr=f["a_err"], fmt="o", color=f"C{k}", label=f"a per phi, {label}")
        if f.get("phi_eta") is not None:
            grid = np.linspace(phi.min() - 0.002, f["phi_eta"], 200)
            ax.plot(grid, f["law_K"] * (f["phi_eta"] - grid) ** f["beta"], style, color=f"C{k}")
            ax.axvline(f["phi_c"], color=f"C{k}", ls=":", lw=1)
            ax.axhline(f["a_c"], color=f"C{k}", ls=":", lw=0.7)
    ax.set_xlabel("phi (dotted: phi_c, a_c of each fit)")
    ax.set_ylabel("a (data units)")
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(root / "a_of_phi.png", dpi=120)

    runs = sorted((root / "runs").glob("stress_phi*/flowcurve.csv"),
                  key=lambda r: (phi_of(r), int(r.parent.name.split("_N")[1])))
    if runs:
        windows = {name: json.loads((root / name / "windows.json").read_text()) for name, _, _ in FITS
                   if (root / name / "windows.json").exists()}
        fig, axes = plt.subplots(len(runs), 1, figsize=(6.4, 2.3 * len(runs)), sharex=True, squeeze=False)
        for ax, run in zip(axes[:, 0], runs):
            phi_run = run.parent.name.split("_phi")[1].split("_N")[0]
            rows = read_csv(run)
            s, rate, std = col(rows, "sigma_imposed"), col(rows, "rate"), col(rows, "std_gdot")
            ax.plot(s, np.clip(np.abs(rate), 1e-8, None), "o-", ms=4, color="k", label="|mean rate| (scan)")
            ax.plot(s, np.clip(std, 1e-8, None), "v:", ms=4, color="0.4", label="std of the rate (scan)")
            for single in sorted((root / "runs").glob(f"single_phi{phi_run}_N*/flowcurve.csv")):
                r = read_csv(single)
                ax.plot(col(r, "sigma_imposed"), np.clip(np.abs(col(r, "rate")), 1e-8, None), "D", ms=6, mfc="none",
                        color="C2", label="fresh run" if single == sorted((root / "runs").glob(f"single_phi{phi_run}_N*/flowcurve.csv"))[0] else None)
            for k, (name, label, _) in enumerate(FITS):
                w = windows.get(name, {}).get(phi_run) or windows.get(name, {}).get(f"{float(phi_run):g}") or {}
                w = w.get("per_phi", w)  # the packing's own (or interpolated) a; else the law's
                for key, color in (("time_dependent", "C3"), ("jammed", "C0")):
                    if w.get(key) and w[key][1] > 3e-5:
                        lo, hi = w[key]
                        ax.axvspan(max(lo, 3e-5), hi, ymin=0.5 * k, ymax=0.5 * (k + 1), color=color, alpha=0.25,
                                   label=f"{key} ({'A' if k == 0 else 'B'})")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_ylim(1e-8, 0.05)
            ax.set_xlim(3e-5, 1.5e-2)
            ax.set_ylabel(f"phi {phi_run}, N {run.parent.name.split('_N')[1]}", fontsize=8)
            ax.legend(fontsize=5, loc="upper left", ncol=2)
        axes[-1, 0].set_xlabel("imposed stress; model windows from the packing's own (or interpolated) a:\n"
                               "lower half fit A (rate scans only), upper half fit B (with stress scans at 0.79, 0.80, 0.81)",
                               fontsize=8)
        fig.tight_layout()
        fig.savefig(root / "stress_runs.png", dpi=120)

    series = sorted((root / "runs").glob("series_*/rate_series.csv"))
    if series:
        fig, ax = plt.subplots(figsize=(7.0, 4.2))
        for k, run in enumerate(series):
            rows = read_csv(run)
            label = run.parent.name.replace("series_", "").replace("_", " ")
            ax.plot(col(rows, "t"), np.clip(np.abs(col(rows, "mean_gdot")), 1e-9, None), lw=0.7, color=f"C{k % 10}", label=label)
        ax.set_yscale("log")
        ax.set_ylim(1e-9, 0.05)
        lines = ["run  mean_rate(t>T/2)  std/mean(t>T/2)  time_at_rest_fraction  first_rest_t  dips_below_median/10"]
        for run in series:
            rows = read_csv(run)
            t, g = col(rows, "t"), col(rows, "mean_gdot")
            late = g[t > t[-1] / 2]
            rest = np.abs(g) < 1e-6
            flowing = g[~rest]
            median = np.median(flowing) if flowing.size else np.nan
            dips = int(np.sum(np.diff((g < 0.1 * median).astype(int)) == 1)) if flowing.size else 0
            first = t[rest][0] if rest.any() else np.nan
            lines.append(f"{run.parent.name}  {late.mean():.3g}  {late.std() / abs(late.mean()) if late.mean() else np.nan:.3g}  "
                         f"{rest.mean():.3f}  {first:.0f}  {dips}")
        (root / "series.txt").write_text("\n".join(lines) + "\n")
        ax.set_xlabel("time (DEM units)")
        ax.set_ylabel("|strain rate| (clipped at 1e-9: at rest)")
        ax.set_title("stress-controlled DEM runs (rate feedback), fresh start at rate 1e-3", fontsize=9)
        ax.legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(root / "series.png", dpi=120)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "data/dem_fit")
