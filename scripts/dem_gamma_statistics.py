#!/usr/bin/python3
"""Gamma from the statistics of the DEM's long stress-controlled runs (issue 10, Γ fit).

    scripts/dem_gamma_statistics.py DATA [--work results/dem_gamma_statistics] [--rheochaos BIN]
        [--gamma-min 1e-6] [--gamma-max 1] [--scan-points 13]

DATA is data/dem_fit. For every long run of DATA/gamma/gamma_loop.json (written by
scripts/dem_gamma_analyse.py: its flowing window, fit B's a at its packing, b, c, the feedback
time and the model stress matched to the DEM's stationary rate) it cuts the window out of
DATA/gamma/<name>_rate.csv, runs

    rheochaos fit gamma WINDOW.csv --from statistics --phi PHI --a A --b B --c C --bc plate
        --length 0.05 --plate-mass TAU_F/0.05 --points 9 --sigma SIGMA_MODEL --transient 100

(the DEM's rate-feedback cell as in the step fits) and writes WORK/<name>/fit.json (with the
series: ~1 MB each, so not shipped), DATA/gamma/statistics_fit.json (the summary) and
DATA/gamma/statistics_fit.png (data vs model: γ̇(t), spectra, χ² profile).
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

LAYER = 0.05


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("data", type=Path)
    parser.add_argument("--work", type=Path, default=Path("results/dem_gamma_statistics"))
    parser.add_argument("--rheochaos", default="build/bin/rheochaos")
    parser.add_argument("--gamma-min", default="1e-6")
    parser.add_argument("--gamma-max", default="1")
    parser.add_argument("--scan-points", default="13")
    args = parser.parse_args()
    gamma_dir = args.data / "gamma"
    loop = json.loads((gamma_dir / "gamma_loop.json").read_text())
    b, c = loop["model"]["b"], loop["model"]["c"]
    out_dir = args.work
    summary = []
    for run in loop["long_runs"]:
        name = run["name"]
        lo, hi = run["window"]
        source = gamma_dir / f"{name}_rate.csv"
        lines = source.read_text().splitlines()
        header = next(i for i, line in enumerate(lines) if not line.startswith("#"))
        rows = [line for line in lines[header + 1:] if lo < float(line.split(",")[0]) <= hi]
        directory = out_dir / name
        directory.mkdir(parents=True, exist_ok=True)
        window = directory / "window.csv"
        window.write_text("\n".join(lines[:header + 1] + rows) + "\n")
        cmd = [args.rheochaos, "fit", "gamma", str(window), "--from", "statistics", "--json", "--phi", str(run["phi"]),
               "--a", repr(run["a"]), "--b", repr(b), "--c", repr(c), "--bc", "plate", "--length", str(LAYER),
               "--plate-mass", repr(run["feedback_time"] / LAYER), "--points", "9",
               "--sigma", repr(run["model_spectrum_sigma"]), "--transient", "100", "--gamma-min", args.gamma_min,
               "--gamma-max", args.gamma_max, "--scan-points", args.scan_points, "--output", str(directory)]
        out = subprocess.run(cmd, capture_output=True, text=True)
        if out.returncode not in (0, 1):
            sys.exit(f"failed ({out.returncode}): {' '.join(cmd)}\n{out.stderr}")
        window.unlink()  # the window is the shipped series' rows (lo, hi]
        fit = json.loads(out.stdout)
        entry = {k: fit[k] for k in ("gamma", "gamma_err", "gamma_at_bound", "gamma_profile_lo", "gamma_profile_hi",
                                     "delta_chi2", "rugged", "smoothed", "chi2", "chi2_dof", "dof", "converged", "why",
                                     "integrations", "statistics", "warnings", "profile_gamma", "profile_chi2")}
        entry.update(name=name, window=[lo, hi], sigma_model=run["model_spectrum_sigma"],
                     command=" ".join(cmd[1:]).replace(str(window), f"<{name}_rate.csv rows in ({lo:g}, {hi:g}]>"))
        summary.append(entry)
        print(f"{name}: Gamma = {fit['gamma']:.4g} +- {fit['gamma_err']}, chi2/dof = {fit['chi2_dof']}, "
              f"converged {fit['converged']} ({fit['why']})", flush=True)
    (gamma_dir / "statistics_fit.json").write_text(json.dumps(summary, indent=1) + "\n")
    plot = Path(__file__).resolve().parent.parent / "python" / "rheochaos_plot" / "gamma_statistics_fit.py"
    fits = [str(out_dir / e["name"] / "fit.json") for e in summary]
    subprocess.run([sys.executable, str(plot), *fits, "-o", str(gamma_dir / "statistics_fit.png"), "--window", "300"],
                   check=True)


if __name__ == "__main__":
    main()
