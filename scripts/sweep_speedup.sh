#!/usr/bin/env bash
# Speed-up of `rheochaos sweep` from 1 to 2 workers, threads and MPI ranks (issue 9,
# "Performance"), on a 4 x 4 subset of the 32 x 32 settings (L = 10, Gamma = 1e-3,
# 128 points, classify's default run lengths: transient 200, averaging 500-2000). Measure on an
# idle machine (the quiet lock); prints wall and CPU seconds per run and checks that the four
# files are identical.
#
#   scripts/sweep_speedup.sh OUTDIR
set -euo pipefail
out=${1:?usage: $0 OUTDIR}
bin=${RHEOCHAOS:-build/bin/rheochaos}
flags=(--x phi:0.795:0.7975:4 --y sigma:0.06:0.3:4:log --length 10 --points 128 --gamma 1e-3 --scheme fd2 --json)
mkdir -p "$out"
run() {  # name, command...
  local name=$1; shift
  rm -rf "${out:?}/$name"
  /usr/bin/time -f "$name wall %e s, user %U s, sys %S s" -a -o "$out/times.txt" "$@" --output "$out/$name" > "$out/$name.json"
  echo "$name: load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/times.txt"
}
: > "$out/times.txt"
echo "start $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/times.txt"
run threads1 "$bin" sweep "${flags[@]}" --threads 1
run threads2 "$bin" sweep "${flags[@]}" --threads 2
run mpi1 mpirun -n 1 --allow-run-as-root --oversubscribe "$bin" sweep "${flags[@]}"
run mpi2 mpirun -n 2 --allow-run-as-root --oversubscribe "$bin" sweep "${flags[@]}"
for f in threads2 mpi1 mpi2; do
  if cmp -s "$out/threads1/sweep.csv" "$out/$f/sweep.csv"; then echo "$f: file identical to threads1" >> "$out/times.txt"
  else echo "$f: file DIFFERS from threads1" >> "$out/times.txt"; fi
done
cat "$out/times.txt"
