#!/usr/bin/env bash
# Regenerates the LAMMPS logs of this directory (tests/fit/test_lammps_fit_input.cpp and
# tests/integration/test_cli_fit.cpp read them): decks written by `rheochaos dem export-lammps`,
# run by Debian's lmp (LAMMPS 29 Sep 2021 - Update 2 when they were made), the machine-dependent
# timing block after "Loop time" cut out. Usage: bash tests/data/lammps/make_logs.sh [build/bin/rheochaos]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cli=$(realpath "${1:-build/bin/rheochaos}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
trim() { sed '/^Performance:/,/^Dangerous builds/d' "$1"; }
# Rate control: one packing (N 200, phi 0.78, seed 1), five rates, strain 2, 41 thermo rows each.
for rate in 0.002 0.005 0.01 0.02 0.05; do
  every=$(python3 -c "print(round(1 / $rate))")
  "$cli" dem export-lammps --particles 200 --phi 0.78 --seed 1 --rate "$rate" --strain 2 --thermo-every "$every" \
    --output "$work/rate$rate" > /dev/null
  (cd "$work/rate$rate" && lmp -in in.dem -log log.lammps > /dev/null)
  trim "$work/rate$rate/log.lammps" > "$here/rate_$rate.log"
done
# Stress control with a step: walls, N 200, phi 0.8, seed 2, sigma 0.01 -> 0.02 at t = 50, t_end 150,
# a thermo row every time unit.
"$cli" dem export-lammps --particles 200 --phi 0.8 --seed 2 --sigma 0.01 --sigma-final 0.02 --t-change 50 --t-end 150 \
  --thermo-every 20 --output "$work/step" > /dev/null
(cd "$work/step" && lmp -in in.dem -log log.lammps > /dev/null)
trim "$work/step/log.lammps" > "$here/stress_step.log"
