#!/usr/bin/env bash
# The flow-curve fit from LAMMPS logs against the same fit from our DEM, on the identical packing:
# for each rate, `rheochaos dem export-lammps` writes the deck (and configuration.txt), Debian's lmp
# runs it, and `rheochaos dem shear --input configuration.txt` runs the same shear with our DEM
# (fresh from the packing at every rate, as the deck does; same transient, blocks, sample
# interval). Then `fit flowcurve` on the logs (LAMMPS) and on a flowcurve.csv of our summaries.
# Prints per rate sigma_xy of both, and both fits (JSON to DIR/fit_lammps.json, DIR/fit_dem.json).
#
#   scripts/lammps_fit_check.sh [build/bin/rheochaos] [DIR] [N] [phi] [rates] [strain]
#   scripts/lammps_fit_check.sh build/bin/rheochaos /tmp/lammps-fit 2000 0.78 "0.002 0.005 0.01 0.02 0.05" 4
set -euo pipefail
cli=$(realpath "${1:-build/bin/rheochaos}")
dir=${2:-/tmp/rheochaos-lammps-fit}
n=${3:-2000}
phi=${4:-0.78}
rates=${5:-"0.002 0.005 0.01 0.02 0.05"}
strain=${6:-4}
every=20       # thermo / sample interval in steps
transient=0.3  # strain
blocks=10
command -v lmp > /dev/null || { echo "lammps_fit_check.sh: lmp not found (Debian package lammps)" >&2; exit 2; }
mkdir -p "$dir"
logs=()
{
  echo "# phi: $phi"
  echo "rate,rate_err,sigma_xy,sigma_err"
} > "$dir/flowcurve_dem.csv"
for r in $rates; do
  d="$dir/rate$r"
  "$cli" dem export-lammps --particles "$n" --phi "$phi" --rate "$r" --strain "$strain" --thermo-every "$every" \
    --output "$d" > /dev/null
  (cd "$d" && lmp -in in.dem -log log.lammps > /dev/null)
  logs+=("$d/log.lammps")
  "$cli" dem shear --input "$d/configuration.txt" --rate "$r" --strain "$strain" --transient "$transient" \
    --sample-every "$every" --blocks "$blocks" --threads 1 --json > "$d/dem.json"
  "$cli" dem lammps-thermo "$d/log.lammps" --transient "$transient" --blocks "$blocks" --json > "$d/lammps.json"
  python3 - "$r" "$d" "$dir/flowcurve_dem.csv" << 'PY'
import json, sys
rate, d, csv = sys.argv[1], sys.argv[2], sys.argv[3]
own, lmp = json.load(open(d + "/dem.json")), json.load(open(d + "/lammps.json"))
with open(csv, "a") as f:
    f.write(f"{rate},0,{own['sigma_xy']!r},{own['sigma_err']!r}\n")
print(f"rate {rate}: sigma_xy LAMMPS {lmp['sigma_xy']:.6g} +- {lmp['sigma_err']:.2g}, "
      f"ours {own['sigma_xy']:.6g} +- {own['sigma_err']:.2g}, "
      f"({(lmp['sigma_xy'] - own['sigma_xy']) / (lmp['sigma_err']**2 + own['sigma_err']**2) ** 0.5:+.2f} combined errors)")
PY
done
"$cli" fit flowcurve "${logs[@]}" --transient "$transient" --blocks "$blocks" --json > "$dir/fit_lammps.json" || true
"$cli" fit flowcurve "$dir/flowcurve_dem.csv" --json > "$dir/fit_dem.json" || true
python3 - "$dir" << 'PY'
import json, sys
for name in ("lammps", "dem"):
    j = json.load(open(f"{sys.argv[1]}/fit_{name}.json"))
    print(f"fit from {name:6s}: a = {j['a'][0]:.5g} +- {j['a_err'][0]:.2g}, b = {j['b']:.4g} +- {j['b_err']:.2g}, "
          f"c = {j['c']:.5g} +- {j['c_err']:.2g}, chi2/dof = {j['chi2_dof']:.3g} (dof {j['dof']}), "
          f"converged {j['converged']}")
PY
