#!/usr/bin/env bash
# Speed of our DEM against Debian's LAMMPS on the identical system, through the CLI:
# `rheochaos dem export-lammps` writes the deck (data.dem, in.dem) and the same packing
# (configuration.txt); `rheochaos dem shear --input configuration.txt` runs it with our DEM on 1
# and 2 threads (its summary's particle_steps_per_s, the stepping loop only), `lmp` serial and
# `mpirun -n 2 lmp` run the deck (LAMMPS' own "Loop time", setup excluded). Same steps, same
# output interval (thermo / samples). Prints one CSV row per (N, rate, cores).
#
#   scripts/dem_vs_lammps.sh [build/bin/rheochaos] [N list] [rate list] [steps]
#   scripts/dem_vs_lammps.sh build/bin/rheochaos "2000 8000" "0.001 0.01" 2000
#
# Needs /usr/bin/lmp and /usr/bin/mpirun (Debian lammps, openmpi-bin). Timing needs idle cores.
set -euo pipefail

cli=${1:-build/bin/rheochaos}
sizes=${2:-"2000 8000 32000 100000"}
rates=${3:-"0.001 0.01"}
steps=${4:-2000}
dt=0.05
every=100  # thermo / sample interval in steps

for tool in "$cli" /usr/bin/lmp /usr/bin/mpirun python3; do
  command -v "$tool" > /dev/null || { echo "dem_vs_lammps.sh: '$tool' not found" >&2; exit 2; }
done
work=$(mktemp -d /tmp/rheochaos-dem-vs-lammps.XXXXXX)
trap 'rm -rf "$work"' EXIT

# particle-steps per second from a LAMMPS log: "Loop time of T on P procs for S steps with N atoms"
lammps_rate() {
  python3 - "$1" << 'EOF'
import re, sys
for line in open(sys.argv[1]):
    m = re.match(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", line)
    if m:
        t, steps, atoms = float(m.group(1)), int(m.group(3)), int(m.group(4))
        print(f"{steps * atoms / t:.6g}")
        sys.exit(0)
sys.exit("no Loop time in " + sys.argv[1])
EOF
}

ours_rate() {  # JSON summary on stdin → particle_steps_per_s
  python3 -c 'import json, sys; print("%.6g" % json.load(sys.stdin)["particle_steps_per_s"])'
}

echo "# $(date -u +%FT%TZ) $(uname -n) nproc=$(nproc) load=$(cut -d' ' -f1-3 /proc/loadavg) steps=$steps dt=$dt phi=0.80"
echo "particles,rate,cores,ours,lammps,ratio"
for n in $sizes; do
  for rate in $rates; do
    strain=$(python3 -c "print(repr($steps * $rate * $dt))")
    dir="$work/n$n-r$rate"
    "$cli" dem export-lammps --particles "$n" --phi 0.80 --seed 1 --rate "$rate" --strain "$strain" \
      --thermo-every "$every" --output "$dir" > /dev/null
    for cores in 1 2; do
      ours=$("$cli" dem shear --input "$dir/configuration.txt" --rate "$rate" --strain "$strain" --transient 0 \
               --sample-every "$every" --threads "$cores" --json 2> /dev/null | ours_rate)
      if [ "$cores" = 1 ]; then
        (cd "$dir" && OMP_NUM_THREADS=1 /usr/bin/lmp -in in.dem -log log.lammps -screen none > /dev/null 2>&1)
      else
        (cd "$dir" && OMP_NUM_THREADS=1 /usr/bin/mpirun -n "$cores" --allow-run-as-root /usr/bin/lmp -in in.dem \
           -log log.lammps -screen none > /dev/null 2>&1)
      fi
      lmp=$(lammps_rate "$dir/log.lammps")
      echo "$n,$rate,$cores,$ours,$lmp,$(python3 -c "print('%.2f' % ($ours / $lmp))")"
    done
  done
done
