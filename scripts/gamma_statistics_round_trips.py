#!/usr/bin/python3
"""Round trips of `fit gamma --from statistics` over data seeds (issue 10, Γ fit): pulls.

    PYTHONPATH=build/python scripts/gamma_statistics_round_trips.py periodic|chaotic [SEEDS]

The model's own runs at Γ = 10⁻³ (walls, L = 10, default rounded brake), data from perturbation
seeds 2, 3, … and the fits' runs from seed 1, scan [5·10⁻⁴, 2·10⁻³] × 5:
- periodic: φ = 0.7975, σ₀ = 0.17, 32 nodes, data t = 100 … 199.9 at Δt = 0.1, transient 100
  (the round-trip test's case), 12 seeds by default (≈ 18 s CPU);
- chaotic: φ = 0.7993333, σ₀ = 0.2511886 (the sweep's chaotic point), 64 nodes, data
  t = 200 … 699.9, transient 200, 6 seeds by default (≈ 2.5 min CPU).
Prints each fit and the pulls (Γ − 10⁻³)/gamma_err. Measured numbers: notes/fit.md.
"""
import sys
import time

import numpy as np

import rheochaos

CASES = {
    "periodic": (dict(phi=0.7975, sigma=0.17, points=32), 100.0, 12),
    "chaotic": (dict(phi=0.7993333, sigma=0.2511886, points=64), 200.0, 6),
}


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "periodic"
    kw, transient, seeds = CASES[case]
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else seeds
    start = time.process_time()
    pulls = []
    for seed in range(2, 2 + seeds):
        run = rheochaos.integrate(seed=seed, gamma=1e-3, t_end=transient + 499.9 if case == "chaotic" else 199.9,
                                  output_interval=0.1, **kw)
        t, gdot = np.array(run["series"]["t"]), np.array(run["series"]["mean_gdot"])
        try:
            fit = rheochaos.fit_gamma_statistics(t=t, gdot=gdot, t_start=transient - 0.05, transient=transient,
                                                 gamma_min=5e-4, gamma_max=2e-3, scan_points=5, **kw)
        except rheochaos.FitError as e:
            fit = e.result
        pull = (fit["gamma"] - 1e-3) / fit["gamma_err"] if fit["gamma_err"] else float("nan")
        pulls.append(pull)
        terms = ", ".join(f"{s['name']} {s['data']:.5g}/{s['model']:.5g} ({s['pull']:+.2f})" for s in fit["statistics"])
        print(f"seed {seed}: Gamma = {fit['gamma']:.6g} +- {fit['gamma_err']:.2g}, chi2/dof {fit['chi2_dof']:.3g}, "
              f"rugged {fit['rugged']}, smoothed {fit['smoothed']}, {fit['integrations']} runs; {terms}; pull {pull:+.2f}",
              flush=True)
    pulls = np.array(pulls)
    print(f"{case}: pulls mean {np.nanmean(pulls):+.3f}, rms {np.sqrt(np.nanmean(pulls ** 2)):.3f}, "
          f"width {np.nanstd(pulls, ddof=1):.3f} over {len(pulls)} seeds; {time.process_time() - start:.1f} s CPU")


if __name__ == "__main__":
    main()
