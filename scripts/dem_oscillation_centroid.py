#!/usr/bin/python3
"""The DEM oscillation check of the README's loop item 6, with the library's frequency statistic.

DEM (data/dem_fit/oscillation/rate_osc_phi0.80_N32000_sigma0.00015*.csv: seed 1 and any further
seeds, rows of 10-time-unit means, each run's window as in oscillation.txt, t ≥ 0.4 t_end)
against the model for the same cell (fit B's b, c in the model's units, the packing's own a, Γ and
its 1σ ends from data/dem_fit/gamma; the cell's gap and wall mass are each seed's own), both
through rheochaos.series_statistics. The statistic is the spectral centroid of ⟨γ̇⟩ (and the
DEM's σ_xy) below ω = 0.01 in DEM units. Both samplings cover that band: the DEM's Nyquist
frequency is 0.31, the model's (output every 0.1 model time units) 0.041. Errors come from
8 blocks.

Usage: PYTHONPATH=build/python python3 scripts/dem_oscillation_centroid.py   (about 10 s)
"""
import json
import math
from pathlib import Path

import numpy as np

import rheochaos

ROOT = Path(__file__).resolve().parent.parent
OSC = ROOT / "data/dem_fit/oscillation"
RUN = "osc_phi0.80_N32000_sigma0.00015"  # seed 1; seed k is RUN + "_seedk"
OMEGA_MAX = 0.01  # DEM units


def seed_of(name):
    return int(name.rsplit("_seed", 1)[1]) if "_seed" in name else 1


def main():
    fit = json.loads((ROOT / "data/dem_fit/fit_constrained/fit.json").read_text())
    record = json.loads((OSC / "oscillation.json").read_text())
    runs = sorted((n for n in record["runs"] if n == RUN or n.startswith(RUN + "_seed")), key=seed_of)
    print(f"band: omega <= {OMEGA_MAX:g} (DEM units); errors from 8 blocks")
    for name in runs:
        model = record["runs"][name]["model"]
        units = model["units"]
        window_start = record["runs"][name]["dem"]["t_start"]
        lines = [line for line in (OSC / f"rate_{name}.csv").read_text().splitlines() if not line.startswith("#")]
        assert lines[0].startswith("t,mean_gdot,sigma_xy"), lines[0]
        dem = np.loadtxt(lines[1:], delimiter=",")
        t = dem[:, 0]
        print(f"seed {seed_of(name)} (window t >= {window_start:.0f}):")
        for column, label in ((1, "mean_gdot"), (2, "sigma_xy")):
            s = rheochaos.series_statistics(dem[:, column], t=t, t_min=window_start, omega_max=OMEGA_MAX)
            print(f"DEM   {label:9s} centroid {s['omega_centroid']:.3e} +- {s['omega_centroid_err']:.2e}"
                  f"  ({s['samples']} rows)")
        a = model["a_own"] * math.sqrt(fit["c"]) / fit["b"] ** 1.5  # the packing's own a, model units
        gamma = record["gamma"]
        for label, g in (("Gamma - err", gamma["lo"]), ("Gamma", gamma["value"]), ("Gamma + err", gamma["hi"])):
            run = rheochaos.integrate(phi=0.8, sigma=model["sigma_model"], bc="plate", length=model["length_model"],
                                      plate_mass=model["plate_mass_model"], a=a, gamma=g, t_end=1500, points=100,
                                      output_interval=0.1, initial="flow")
            tm, x = np.asarray(run["series"]["t"]), np.asarray(run["series"]["mean_gdot"])
            keep = tm > 300.0
            s = rheochaos.series_statistics(x[keep], t=tm[keep], omega_max=OMEGA_MAX * units["time_unit"])
            print(f"model mean_gdot centroid {s['omega_centroid'] / units['time_unit']:.3e}"
                  f" +- {s['omega_centroid_err'] / units['time_unit']:.1e}  ({label} = {g:.4g})")


if __name__ == "__main__":
    main()
