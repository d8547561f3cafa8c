#!/usr/bin/python3
"""Draws the PDE integration's cost per time step against the number of unknowns.

Reads the CSV of bench/bench_pde_cost.cpp (columns scheme, bc, linear_solver, integrator,
points, unknowns, steps, rhs_per_step, instructions_per_step, cpu_us_per_step,
wall_us_per_step, load_average) and writes one PNG with two panels: instructions per step
(callgrind; independent of the machine's load) and CPU µs per step, log-log, one line per
scheme / linear solver / integrator, with guides ∝ n and ∝ n log n.

    build/bin/bench_pde_cost --instructions --output data/benchmarks/cost_per_step.csv
    /usr/bin/python3 scripts/plot_cost_per_step.py data/benchmarks/cost_per_step.csv figures/cost_per_step.png
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        rows = [line for line in f if not line.startswith("#")]
    table = list(csv.DictReader(rows))
    if not table:
        raise ValueError(f"{path}: no rows")
    for column in ("scheme", "linear_solver", "integrator", "unknowns", "instructions_per_step", "cpu_us_per_step"):
        if column not in table[0]:
            raise ValueError(f"{path}: no column '{column}'")
    return table


def number(text):
    try:
        value = float(text)
    except ValueError:
        return math.nan
    return value


def series(table):
    groups = {}
    for row in table:
        key = f"{row['scheme']} {row['linear_solver']} {row['integrator']}"
        groups.setdefault(key, []).append(row)
    for rows in groups.values():
        rows.sort(key=lambda r: int(r["unknowns"]))
    return groups


def guide(ax, xs, y0, shape, label, style):
    x0 = xs[0]
    ys = [y0 * shape(x) / shape(x0) for x in xs]
    ax.plot(xs, ys, style, color="grey", linewidth=1, label=label)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", help="bench_pde_cost's CSV")
    p.add_argument("png", help="figure to write")
    args = p.parse_args(argv)
    try:
        table = read_rows(args.csv)
    except (OSError, ValueError) as e:
        print(f"plot_cost_per_step: {e}", file=sys.stderr)
        return 2
    groups = series(table)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, column, ylabel in ((axes[0], "instructions_per_step", "instructions per step (callgrind)"),
                               (axes[1], "cpu_us_per_step", "CPU µs per step")):
        for key, rows in groups.items():
            pts = [(int(r["unknowns"]), number(r[column])) for r in rows]
            pts = [(x, y) for x, y in pts if y > 0 and math.isfinite(y)]
            if pts:
                ax.plot(*zip(*pts), "o-", label=key, markersize=4)
        xs = sorted({int(r["unknowns"]) for r in table})
        values = [number(r[column]) for r in table if number(r[column]) > 0]
        if values and len(xs) > 1:
            y0 = min(values)
            guide(ax, xs, y0, lambda x: x, "∝ n", "--")
            guide(ax, xs, y0, lambda x: x * math.log(x), "∝ n log n", ":")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("unknowns n")
        ax.set_ylabel(ylabel)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    loads = [number(r.get("load_average", "nan")) for r in table]
    loads = [x for x in loads if math.isfinite(x)]
    if loads:
        axes[1].set_title(f"load average {min(loads):.1f}–{max(loads):.1f}", fontsize=9)
    fig.suptitle("rheochaos PDE: cost per CVODE/IDA step (φ = 0.7975, L = 10, rtol 1e-6)", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"wrote {args.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
