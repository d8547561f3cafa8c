#!/usr/bin/python3
"""Data against the fitted model of `rheochaos fit gamma --from statistics` (issue 10, Γ fit).

Reads one or more fit.json files (written by `fit gamma --from statistics --output DIR`, or its
--json saved to a file: fields t, gdot, gdot_model, dt, gamma, profile_gamma, profile_chi2,
statistics) and draws one row per fit: the mean strain rate of the data and of the model run at
the fitted Gamma over a window (sampled alike), their spectra (Welch: Hann segments of an eighth
of the series, half overlap; one-sided density per unit angular frequency), and chi2 over every
Gamma the fit evaluated, with the profile interval shaded.

Usage:
    gamma_statistics_fit.py FIT.json [FIT.json ...] -o OUT.png [--window T] [--labels A B ...]

Uses only numpy and matplotlib (Debian python3-numpy, python3-matplotlib).
"""
import argparse
import json
import math
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np


def welch(x, dt, segments=8):
    """(omega, density): mean of Hann-windowed periodograms of half-overlapping segments."""
    x = np.asarray(x, dtype=float)
    m = max(16, len(x) // segments)
    window = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(m) / m)
    spectra = []
    for start in range(0, len(x) - m + 1, m // 2):
        piece = x[start:start + m] - x[start:start + m].mean()
        spectra.append(np.abs(np.fft.rfft(piece * window)) ** 2 * dt / np.sum(window ** 2))
    omega = 2 * np.pi * np.fft.rfftfreq(m, dt)
    density = np.mean(spectra, axis=0) / np.pi
    return omega[1:], density[1:]


def label(fit):
    g, e = fit["gamma"], fit.get("gamma_err")
    text = f"Gamma = {g:.4g}" + (f" ± {e:.2g}" if e is not None else " (no interval)")
    return text + f", chi2/dof = {fit['chi2_dof']:.3g}" if fit.get("chi2_dof") is not None else text


def row(axes, fit, name, window):
    t, data, model = np.array(fit["t"]), np.array(fit["gdot"]), np.array(fit["gdot_model"])
    dt = fit["dt"]
    shown = t <= t[0] + window
    ax = axes[0]
    ax.plot(t[shown], data[shown], lw=0.8, label="data")
    if len(model):
        ax.plot(t[shown], model[shown], lw=0.8, label="model at fitted Gamma")
    ax.set_xlabel("t")
    ax.set_ylabel(r"$\langle\dot\gamma\rangle$")
    ax.set_title(name, fontsize=9)
    ax.legend(fontsize=7)
    ax = axes[1]
    for series, what in ((data, "data"), (model, "model")):
        if len(series) and np.std(series) > 0:
            omega, density = welch(series, dt)
            ax.loglog(omega, np.maximum(density, 1e-300), lw=0.8, label=what)
    ax.set_xlabel(r"$\omega$")
    ax.set_ylabel("spectral density")
    ax.set_title(label(fit), fontsize=9)
    ax.legend(fontsize=7)
    ax = axes[2]
    gamma = np.array(fit["profile_gamma"], dtype=float)
    chi2 = np.array([math.inf if c is None else c for c in fit["profile_chi2"]], dtype=float)
    finite = np.isfinite(chi2)
    ax.loglog(gamma[finite], chi2[finite] - np.min(chi2[finite]) + 1e-3, ".-", lw=0.6, ms=3)
    lo, hi = fit.get("gamma_profile_lo"), fit.get("gamma_profile_hi")
    if lo is not None and hi is not None:
        ax.axvspan(lo, hi, color="C1", alpha=0.3, label=f"chi2_min + {fit.get('delta_chi2', 1):.3g}")
        ax.legend(fontsize=7)
    ax.axvline(fit["gamma"], color="C1", lw=0.8)
    ax.set_xlabel(r"$\Gamma$")
    ax.set_ylabel(r"$\chi^2 - \chi^2_{min}$ (+0.001)")
    terms = ", ".join(f"{s['name']} {s['pull']:+.2g}" for s in fit["statistics"])
    ax.set_title("pulls: " + terms, fontsize=8)


def main(argv=None):
    matplotlib.use("Agg")  # a script writes files; the functions leave a caller's backend (Jupyter's inline) alone
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("fits", nargs="+", type=Path)
    parser.add_argument("-o", "--output", type=Path, required=True)
    parser.add_argument("--window", type=float, default=100.0, help="time shown of the series")
    parser.add_argument("--labels", nargs="*", help="one title per fit (default: the file's directory)")
    args = parser.parse_args(argv)
    fits = [json.loads(p.read_text()) for p in args.fits]
    names = args.labels or [p.parent.name for p in args.fits]
    fig, axes = plt.subplots(len(fits), 3, figsize=(13, 3.2 * len(fits)), squeeze=False)
    for k, (fit, name) in enumerate(zip(fits, names)):
        row(axes[k], fit, name, args.window)
    fig.tight_layout()
    fig.savefig(args.output, dpi=90)
    print(args.output)


if __name__ == "__main__":
    main()
