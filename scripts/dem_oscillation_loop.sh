#!/usr/bin/env bash
# The DEM's oscillations under the paper's wall-driven stress control, against the model's
# prediction (issue 10, "Gamma fitted from a DEM stress step predicts the DEM's oscillation
# frequency"; data/dem_fit/README.md, section "Oscillations"; README, loop item 6).
#
#   scripts/dem_oscillation_loop.sh run OUT N PHI SIGMA T_END [BIN]
#                  one long `dem stress` run (frozen rough bottom, rigid top layer driven by
#                  sigma*Lx, its disks' mass; no rate feedback), seed 1 (SEED=k in the
#                  environment: seed k, directory suffix _seedk), dt 0.05, sampled every
#                  time unit, checkpoint every 2000: resumable — a run that stopped (or a
#                  later T_END) continues from OUT/NAME/checkpoint.h5, a finished one is skipped
#   scripts/dem_oscillation_loop.sh runs OUT [BIN]
#                  the runs data/dem_fit/oscillation holds, one after the other
#   scripts/dem_oscillation_loop.sh analyse DATA OUT [BIN]
#                  rate series (every 10 time units) of the runs in OUT into DATA, then spectra,
#                  the model's prediction and the figure (dem_oscillation_analyse.py)
#   scripts/dem_oscillation_loop.sh tables DATA [BIN]
#                  the analysis from the shipped tables in DATA alone (no DEM run needed)
#
# One thread, nice 19 (the machine is shared).
set -euo pipefail
stage=${1:?stage: run, runs, analyse or tables}
here=$(dirname "$0")

run() {  # run OUT N PHI SIGMA T_END [BIN]
  local out=$1 n=$2 phi=$3 sigma=$4 t_end=$5 bin=${6:-build/bin/rheochaos}
  local seed=${SEED:-1}
  local dir=$out/osc_phi${phi}_N${n}_sigma$sigma
  [[ $seed == 1 ]] || dir=${dir}_seed$seed
  mkdir -p "$out"
  if [[ -f $dir/summary.json ]] && grep -q '"stopped": *false' "$dir/summary.json" &&
     /usr/bin/python3 -c "import json,sys; sys.exit(0 if json.load(open('$dir/summary.json'))['t_end'] >= $t_end else 1)"; then
    echo "done: $dir"; return 0
  fi
  local mode=(--force)
  [[ -f $dir/checkpoint.h5 ]] && mode=(--resume)
  echo "$(date -u +%H:%M:%S) start $dir ${mode[*]}"
  nice -n 19 "$bin" dem stress --threads 1 "${mode[@]}" --output "$dir" --particles "$n" --phi "$phi" \
    --seed "$seed" --dt 0.05 --sigma "$sigma" --t-end "$t_end" --sample-every 20 --checkpoint-time 2000 \
    --json > "$dir.json" 2> "$dir.stderr" || { echo "failed $dir (see $dir.stderr)" >&2; return 1; }
  echo "$(date -u +%H:%M:%S) end $dir"
}

case $stage in
run) shift; run "$@" ;;
runs)
  out=${2:?output directory}; bin=${3:-build/bin/rheochaos}
  # phi = 0.80 (a fitted packing; fit B's own a puts the time-dependent window at
  # 6.0e-5 .. 2.7e-4 and the jammed one at 2.7e-4 .. 2.0e-3): inside, above, in the jammed window
  run "$out" 32000 0.80 0.00015 50000 "$bin"
  run "$out" 32000 0.80 0.003 20000 "$bin"
  run "$out" 32000 0.80 0.00045 20000 "$bin"
  # then the first one extended (bit for bit from its checkpoint) for more periods of its peak
  run "$out" 32000 0.80 0.00015 80000 "$bin"
  # the same at half the size (gap 0.71x): does the DEM's period scale with the cell?
  run "$out" 16000 0.80 0.00015 30000 "$bin"
  run "$out" 16000 0.80 0.00015 50000 "$bin"
  # phi = 0.798 (between the law's phi_c and phi_sigma; the paper's path 1), inside the law's
  # time-dependent window: stopped (SIGINT) at t = 5809, resumed and stopped again at 6849
  # (extend with `run OUT 32000 0.798 0.00045 T_END`)
  ;;
analyse)
  data=${2:?data directory}; out=${3:?run directory}; bin=${4:-build/bin/rheochaos}
  /usr/bin/python3 "$here/dem_oscillation_analyse.py" --data "$data" --runs "$out" --bin "$bin"
  ;;
tables)
  data=${2:?data directory}; bin=${3:-build/bin/rheochaos}
  /usr/bin/python3 "$here/dem_oscillation_analyse.py" --data "$data" --bin "$bin"
  ;;
*) echo "unknown stage $stage (run, runs, analyse or tables)" >&2; exit 2 ;;
esac
