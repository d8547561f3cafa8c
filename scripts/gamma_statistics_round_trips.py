#!/usr/bin/python3
"""Round trips of `fit gamma --from statistics` over data seeds (issue 10, Γ fit): pulls.

    PYTHONPATH=build/python scripts/gamma_statistics_round_trips.py CASE [SEEDS] [--workers W] [--frequency F] [--blocks B]
        [--independent] [--csv FILE]

The model's own runs at Γ = 10⁻³ (walls, L = 10, default rounded brake), data from perturbation
seeds 2, 3, … and the fits' runs from seed 1, scan [5·10⁻⁴, 2·10⁻³] × 5:
- periodic: φ = 0.7975, σ₀ = 0.17, 32 nodes, data t = 100 … 199.9 at Δt = 0.1, transient 100
  (the round-trip test's case), 12 seeds by default (≈ 18 s CPU);
- chaotic: φ = 0.7993333, σ₀ = 0.2511886 (the sweep's chaotic point), 64 nodes, data
  t = 200 … 699.9, transient 200, 6 seeds by default (≈ 2.5 min CPU);
- chaotic16: the same point on 16 nodes (still chaotic: λ₁ = 0.59 ± 0.04 over t = 200 … 700),
  cheap enough for 200 seeds (≈ 6 s CPU per fit, ≈ 20 min CPU in all).
--fit-seed 0 gives each fit its own model realisation (seed + 1000): with the default (all fits
from seed 1) the chaotic cases' pulls share the model run's finite-time noise. With --csv, each seed's fit is appended to FILE as it finishes and seeds already in FILE are
skipped, so an interrupted study resumes; --workers runs seeds in that many processes.
Prints each fit and the pulls (Γ − 10⁻³)/gamma_err. Measured numbers: notes/fit.md.
"""
import argparse
import csv
import multiprocessing
import os
import time

import numpy as np

import rheochaos

# case: (model keywords, transient, data duration after it, default seed count)
CASES = {
    "periodic": (dict(phi=0.7975, sigma=0.17, points=32), 100.0, 99.9, 12),
    "chaotic": (dict(phi=0.7993333, sigma=0.2511886, points=64), 200.0, 499.9, 6),
    "chaotic16": (dict(phi=0.7993333, sigma=0.2511886, points=16), 200.0, 499.9, 200),
}
FIELDS = ["seed", "fit_seed", "gamma", "gamma_err", "pull", "chi2_dof", "converged", "rugged", "smoothed", "integrations",
          "statistics", "cpu_s", "model_variance_ratio", "interval_narrowing"]


def round_trip(case, seed, fit_seed, frequency="peak", blocks=8, correlated=True):
    kw, transient, duration, _ = CASES[case]
    start = time.process_time()
    run = rheochaos.integrate(seed=seed, gamma=1e-3, t_end=transient + duration, output_interval=0.1, **kw)
    t, gdot = np.array(run["series"]["t"]), np.array(run["series"]["mean_gdot"])
    try:
        fit = rheochaos.fit_gamma_statistics(t=t, gdot=gdot, t_start=transient - 0.05, transient=transient,
                                             gamma_min=5e-4, gamma_max=2e-3, scan_points=5, seed=fit_seed, frequency=frequency,
                                             blocks=blocks, correlated=correlated, **kw)
    except rheochaos.FitError as e:
        fit = e.result
    pull = (fit["gamma"] - 1e-3) / fit["gamma_err"] if fit["gamma_err"] else float("nan")
    terms = "; ".join(f"{s['name']} {s['data']:.5g}/{s['model']:.5g} ({s['pull']:+.2f})" for s in fit["statistics"])
    return dict(seed=seed, fit_seed=fit_seed, gamma=fit["gamma"], gamma_err=fit["gamma_err"], pull=pull, chi2_dof=fit["chi2_dof"],
                converged=fit["converged"], rugged=fit["rugged"], smoothed=fit["smoothed"],
                integrations=fit["integrations"], statistics=terms, cpu_s=time.process_time() - start,
                model_variance_ratio=fit.get("model_variance_ratio"), interval_narrowing=fit.get("interval_narrowing"))


def done_seeds(path):
    if not path or not os.path.exists(path):
        return {}
    with open(path) as f:
        return {int(r["seed"]): r for r in csv.DictReader(f)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("case", nargs="?", default="periodic", choices=sorted(CASES))
    parser.add_argument("seeds", nargs="?", type=int)
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--fit-seed", type=int, default=1,
                        help="perturbation seed of the fit's model runs; 0: the data seed + 1000 (independent "
                             "realisations, so that a chaotic run's finite-time noise is not shared by all fits)")
    parser.add_argument("--frequency", default="peak", choices=["peak", "centroid", "none"],
                        help="the frequency statistic of the fits (default peak)")
    parser.add_argument("--blocks", type=int, default=8, help="batch-means blocks of the mean and std (default 8)")
    parser.add_argument("--independent", action="store_true", help="chi2 without the statistics' correlations")
    parser.add_argument("--csv", help="append each seed's fit here; seeds already in it are skipped")
    args = parser.parse_args()
    seeds = args.seeds or CASES[args.case][3]
    if seeds < 2 or args.workers < 1:
        parser.error(f"need at least 2 seeds and 1 worker, got {seeds} and {args.workers}")
    rows = done_seeds(args.csv)
    todo = [s for s in range(2, 2 + seeds) if s not in rows]
    out = None
    if args.csv:
        fresh = not os.path.exists(args.csv)
        out = open(args.csv, "a", newline="")
        writer = csv.DictWriter(out, fieldnames=FIELDS)
        if fresh:
            writer.writeheader()
    with multiprocessing.Pool(args.workers) as pool:
        for i, r in enumerate(pool.imap_unordered(_round_trip, [(args.case, s, args.fit_seed or s + 1000, args.frequency, args.blocks,
                                                       not args.independent) for s in todo])):
            rows[r["seed"]] = r
            print(f"[{len(rows)}/{seeds}] seed {r['seed']}: Gamma = {r['gamma']:.6g} +- {r['gamma_err']:.2g}, "
                  f"chi2/dof {r['chi2_dof']:.3g}, smoothed {r['smoothed']}, {r['integrations']} runs; "
                  f"{r['statistics']}; pull {r['pull']:+.2f}", flush=True)
            if out:
                writer.writerow(r)
                out.flush()
    if out:
        out.close()
    pulls = np.array([float(rows[s]["pull"]) for s in range(2, 2 + seeds)])
    cpu = sum(float(rows[s]["cpu_s"]) for s in range(2, 2 + seeds))
    finite = pulls[np.isfinite(pulls)]
    print(f"{args.case}: pulls mean {finite.mean():+.3f}, rms {np.sqrt((finite ** 2).mean()):.3f}, "
          f"width {finite.std(ddof=1):.3f}, median |pull| {np.median(np.abs(finite)):.3f} (0.674 for unit width), "
          f"inside one error {np.mean(np.abs(finite) < 1):.3f}, over {len(finite)} of {seeds} seeds "
          f"({seeds - len(finite)} without an error); {cpu:.1f} s CPU")


def _round_trip(args):
    return round_trip(*args)


if __name__ == "__main__":
    main()
