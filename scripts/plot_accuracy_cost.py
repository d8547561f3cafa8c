#!/usr/bin/python3
"""Draws the PDE integration's accuracy per cost from bench/bench_pde_accuracy.cpp's CSV.

Panels: relative error of the limit cycle's period and orbit-averaged ⟨γ̇⟩ at L = 10 and of
the lowest mode's growth rate, against CPU seconds of the run (t = 400), one line per scheme
and tolerance (points: grid resolutions), with the 1e-4 target; and for the L = 60 statistics
the deviation from the finest run in their combined standard error, with the
2-standard-error target.

    build/bin/bench_pde_accuracy --output data/benchmarks/accuracy_cost.csv
    /usr/bin/python3 scripts/plot_accuracy_cost.py data/benchmarks/accuracy_cost.csv figures/accuracy_cost.png
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = ("study", "scheme", "points", "rtol", "quantity", "value", "reference", "relative_error",
           "standard_error", "cpu_s")


def read_rows(path):
    with open(path, newline="") as f:
        table = list(csv.DictReader(line for line in f if not line.startswith("#")))
    if not table:
        raise ValueError(f"{path}: no rows")
    missing = [c for c in COLUMNS if c not in table[0]]
    if missing:
        raise ValueError(f"{path}: missing columns {', '.join(missing)}")
    return table


def panel(ax, rows, title):
    groups = {}
    for r in rows:
        if float(r["relative_error"]) == 0.0:
            continue  # the reference itself
        groups.setdefault((r["scheme"], r["rtol"]), []).append(r)
    for (scheme, rtol), rs in sorted(groups.items()):
        rs.sort(key=lambda r: int(r["points"]))
        xs = [float(r["cpu_s"]) for r in rs]
        ys = [max(float(r["relative_error"]), 1e-12) for r in rs]
        line, = ax.plot(xs, ys, "o-", markersize=4, label=f"{scheme} rtol {rtol}")
        for x, y, r in zip(xs, ys, rs):
            ax.annotate(r["points"], (x, y), fontsize=6, color=line.get_color(), xytext=(2, 2),
                        textcoords="offset points")
    ax.axhline(1e-4, color="grey", linestyle="--", linewidth=1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("CPU s (t = 400)")
    ax.set_ylabel("relative error")
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="both", alpha=0.3)


def stats_panel(ax, rows):
    for quantity, marker in (("mean_gdot", "o"), ("std_gdot", "s")):
        rs = [r for r in rows if r["quantity"] == quantity]
        # the reference (finest) run's own standard error: compare in the combined one
        ref_se = [float(r["standard_error"]) for r in rs if float(r["value"]) == float(r["reference"])]
        ref_se = ref_se[0] if ref_se else 0.0
        for scheme in sorted({r["scheme"] for r in rs}):
            sel = sorted((r for r in rs if r["scheme"] == scheme), key=lambda r: int(r["points"]))
            xs, ys = [], []
            for r in sel:
                se = math.hypot(float(r["standard_error"]), ref_se)
                if float(r["value"]) != float(r["reference"]) and se > 0 and math.isfinite(se):
                    xs.append(float(r["cpu_s"]))
                    ys.append(abs(float(r["value"]) - float(r["reference"])) / se)
            if xs:
                line, = ax.plot(xs, ys, marker + "-", markersize=4, label=f"{scheme} {quantity}")
                for x, y, r in zip(xs, ys, sel):
                    ax.annotate(r["points"], (x, y), fontsize=6, color=line.get_color(), xytext=(2, 2),
                                textcoords="offset points")
    ax.axhline(2.0, color="grey", linestyle="--", linewidth=1)
    ax.set_xscale("log")
    ax.set_xlabel("CPU s (t = 400)")
    ax.set_ylabel("|value − finest| / combined standard error")
    ax.set_title("L = 60 statistics of ⟨γ̇⟩ (t ∈ [200, 400])", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", help="bench_pde_accuracy's CSV")
    p.add_argument("png", help="figure to write")
    args = p.parse_args(argv)
    try:
        table = read_rows(args.csv)
    except (OSError, ValueError) as e:
        print(f"plot_accuracy_cost: {e}", file=sys.stderr)
        return 2
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5))
    panel(axes[0, 0], [r for r in table if r["quantity"] == "period"], "limit cycle period, L = 10, σ₀ = 0.15")
    panel(axes[0, 1], [r for r in table if r["quantity"] == "orbit_average"], "orbit-averaged ⟨γ̇⟩, L = 10")
    panel(axes[1, 0], [r for r in table if r["quantity"] == "growth_rate"],
          "lowest mode's growth rate (cost: the grid's cycle run)")
    stats_panel(axes[1, 1], [r for r in table if r["study"] == "stats"])
    axes[0, 0].legend(fontsize=6)
    fig.suptitle("rheochaos PDE: accuracy per cost (φ = 0.7975, Γ = 1e-3, walls, CVODE)", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"wrote {args.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
