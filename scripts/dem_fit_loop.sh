#!/usr/bin/env bash
# DEM runs of the loop DEM -> fit -> model -> DEM (issue 10; README "Fitting", data/dem_fit/).
#
#   scripts/dem_fit_loop.sh flowcurves OUT [BIN]   rate-controlled flow curves at several phi and N
#   scripts/dem_fit_loop.sh stress OUT PHI N SIGMA... [BIN]
#                                                  stress-controlled (feedback) runs at one phi
#   scripts/dem_fit_loop.sh single OUT PHI N SIGMA... [BIN]
#                                                  one fresh stress-controlled run per SIGMA
#                                                  (no history from a scan), 4000 time units
#   scripts/dem_fit_loop.sh series OUT PHI N T_END SIGMA... [BIN]
#                                                  long stress-controlled runs (dem stress, rate
#                                                  feedback) with their time series
#   scripts/dem_fit_loop.sh thin TIME_SERIES.csv OUT.csv
#                                                  a run's time_series.csv cut to t, mean_gdot,
#                                                  sigma_xy, coordination, 4 digits (what
#                                                  data/dem_fit keeps)
#   scripts/dem_fit_loop.sh fit DIR [BIN]          the fits and figures of DIR (data/dem_fit) from
#                                                  the runs in DIR/runs
#   scripts/dem_fit_loop.sh all DIR [BIN]          everything data/dem_fit holds: the runs into
#                                                  DIR/runs (rate scans; stress scans at 0.79 …
#                                                  0.81; fresh and long stress-controlled runs;
#                                                  N = 4000 scans and runs), then `fit DIR`
#
# Every run is one `dem flowcurve` directory under OUT; a directory whose summary.json says the
# run ended is skipped, one with a checkpoint is resumed (bit for bit), so the script can be
# stopped (SIGINT/SIGTERM, or kill -STOP/-CONT to pause) and started again at any time.
# One thread, nice 19: the machine is shared.
set -euo pipefail
stage=${1:?stage: flowcurves, stress, single, series, thin, fit or all}
out=${2:?output directory}
[[ $stage == thin ]] || mkdir -p "$out"

run() {  # run DIR ARGS...: start, resume or skip one flow-curve run
  local dir=$1; shift
  if [[ -f $dir/summary.json ]] && grep -q '"stopped": *false' "$dir/summary.json"; then
    echo "skip $dir (done)"; return 0
  fi
  local mode=()
  if [[ -f $dir/checkpoint.h5 ]]; then mode=(--resume); fi
  echo "$(date -u +%H:%M:%S) start $dir ${mode[*]:-}"
  nice -n 19 "$BIN" dem flowcurve --threads 1 --output "$dir" "${mode[@]}" "$@" --json \
    > "$dir.json.tmp" 2> "$dir.stderr" || { echo "failed $dir (see $dir.stderr)"; return 1; }
  mv "$dir.json.tmp" "$dir.json"
  echo "$(date -u +%H:%M:%S) done  $dir"
}

case $stage in
flowcurves)
  BIN=${3:-build/bin/rheochaos}
  # Rates from the Bagnold branch (sigma ~ rate^2 at small phi) to the plastic one (sigma ~
  # rate^(1/2)), scanned upwards, each continuing the last; strain 4 per rate, 1 discarded.
  rates=(0.0001 0.0002 0.0005 0.001 0.002 0.005 0.01 0.02 0.05 0.1 0.2)
  common=(--seed 1 --dt 0.05 --strain 4 --transient 1 --rates "${rates[@]}")
  for phi in 0.78 0.79 0.80 0.805 0.81 0.82; do
    run "$out/phi${phi}_N1000" --particles 1000 --phi "$phi" "${common[@]}"
  done
  for phi in 0.80 0.81; do
    run "$out/phi${phi}_N4000" --particles 4000 --phi "$phi" "${common[@]}"
  done
  ;;
stress)
  phi=${3:?phi}; n=${4:?particles}; shift 4
  sigmas=(); BIN=build/bin/rheochaos
  for s in "$@"; do if [[ $s == */* ]]; then BIN=$s; else sigmas+=("$s"); fi; done
  # Rate feedback (d rate/dt = (sigma - sigma_xy)/2), 2000 time units per stress, second half
  # averaged; a point whose rate falls to ~0 is on the jammed side.
  run "$out/stress_phi${phi}_N${n}" --particles "$n" --phi "$phi" --seed 1 --dt 0.05 \
    --sigmas "${sigmas[@]}" --feedback-time 2 --time-per-point 2000 --initial-rate 0.001
  ;;
single)
  phi=${3:?phi}; n=${4:?particles}; shift 4
  sigmas=(); BIN=build/bin/rheochaos
  for s in "$@"; do if [[ $s == */* ]]; then BIN=$s; else sigmas+=("$s"); fi; done
  for s in "${sigmas[@]}"; do
    run "$out/single_phi${phi}_N${n}_sigma$s" --particles "$n" --phi "$phi" --seed 1 --dt 0.05 \
      --sigmas "$s" --feedback-time 2 --time-per-point 4000 --initial-rate 0.001
  done
  ;;
series)
  phi=${3:?phi}; n=${4:?particles}; t_end=${5:?t_end}; shift 5
  sigmas=(); BIN=build/bin/rheochaos
  for s in "$@"; do if [[ $s == */* ]]; then BIN=$s; else sigmas+=("$s"); fi; done
  for s in "${sigmas[@]}"; do
    dir="$out/series_phi${phi}_N${n}_sigma$s"
    if [[ -f $dir/summary.json ]] && grep -q '"stopped": *false' "$dir/summary.json"; then echo "skip $dir (done)"; continue; fi
    mode=(); [[ -f $dir/checkpoint.h5 ]] && mode=(--resume)
    echo "$(date -u +%H:%M:%S) start $dir ${mode[*]:-}"
    nice -n 19 "$BIN" dem stress --threads 1 --output "$dir" "${mode[@]}" --particles "$n" --phi "$phi" --seed 1 \
      --dt 0.05 --sigma "$s" --feedback-time 2 --initial-rate 0.001 --t-end "$t_end" --checkpoint-time 2000 \
      --sample-every 100 --json > "$dir.json" 2> "$dir.stderr" || { echo "failed $dir"; exit 1; }
    echo "$(date -u +%H:%M:%S) done  $dir"
  done
  ;;
thin)
  dest=${3:?output file}
  awk -F, 'BEGIN{OFS=","} /^#/ {print; next}
           !h {for (i = 1; i <= NF; i++) c[$i] = i; h = 1; print "t,mean_gdot,sigma_xy,coordination"; next}
           {printf "%.6g,%.4g,%.4g,%.4g\n", $c["t"], $c["mean_gdot"], $c["sigma_xy"], $c["coordination"]}' "$out" > "$dest"
  ;;
fit)
  BIN=${3:-build/bin/rheochaos}
  R=$out/runs
  for ts in "$R"/series_*/time_series.csv; do  # what plot_dem_fit.py reads
    [[ -f $ts ]] && "$0" thin "$ts" "$(dirname "$ts")/rate_series.csv"
  done
  rho=1.386  # DEM mass density phi/(pi <r^2>) at phi = 0.80 (unit masses, <r^2> = 0.18375)
  # A: the rate scans (N = 1000) alone -- the loop's prediction uses no stress-controlled data.
  files=(); for phi in 0.78 0.79 0.80 0.805 0.81 0.82; do
    [[ -f $R/phi${phi}_N1000/flowcurve.csv ]] && files+=("$R/phi${phi}_N1000/flowcurve.csv"); done
  mkdir -p "$out/fit_rate" "$out/fit_constrained"
  "$BIN" fit flowcurve "${files[@]}" --density $rho --output "$out/fit_rate" > "$out/fit_rate/fit.txt" || true
  # B: rate and stress scans of each phi in one file; stress points at rest (rate <= 1e-5, a
  # tenth of the smallest imposed rate) are constraints g(sigma) <= 0.
  mkdir -p "$out/merged"; files=()
  for phi in 0.78 0.79 0.80 0.805 0.81 0.82; do
    ins=("$R/phi${phi}_N1000/flowcurve.csv")
    # the stress scans at 0.8005 and 0.805 stay out of the fits: they test the predictions
    [[ $phi == 0.79 || $phi == 0.80 || $phi == 0.81 ]] && ins+=("$R/stress_phi${phi}_N1000/flowcurve.csv")
    [[ -f ${ins[0]} ]] || continue
    "$(dirname "$0")/dem_fit_merge.py" "$out/merged/phi$phi.csv" "${ins[@]}"; files+=("$out/merged/phi$phi.csv")
  done
  "$BIN" fit flowcurve "${files[@]}" --jammed-below 1e-5 --density $rho --output "$out/fit_constrained" \
    > "$out/fit_constrained/fit.txt" || true
  for f in fit_rate fit_constrained; do
    "$(dirname "$0")/dem_fit_windows.py" "$out/$f" --rheochaos "$BIN" > "$out/$f/windows.txt"
  done
  "$(dirname "$0")/plot_dem_fit.py" "$out"
  ;;
all)
  bin=${3:-build/bin/rheochaos}
  "$0" flowcurves "$out/runs" "$bin"
  for phi in 0.79 0.80 0.81; do
    "$0" stress "$out/runs" "$phi" 1000 0.0001 0.0003 0.0006 0.001 0.0015 0.002 0.003 0.005 0.01 "$bin"
  done
  "$0" stress "$out/runs" 0.8005 1000 0.00005 0.0001 0.0002 0.0004 0.0006 0.0009 0.0015 0.003 "$bin"
  "$0" stress "$out/runs" 0.805 1000 0.00005 0.0001 0.0002 0.0004 0.0006 0.0009 0.0015 0.003 "$bin"
  "$0" single "$out/runs" 0.8005 1000 0.0001 0.0004 0.001 0.003 "$bin"
  "$0" stress "$out/runs" 0.80 4000 0.0001 0.0003 0.0006 0.001 0.0015 0.002 0.003 0.005 0.01 "$bin"
  "$0" stress "$out/runs" 0.805 4000 0.00005 0.0001 0.0002 0.0004 0.0006 0.0009 0.0015 0.003 "$bin"
  "$0" series "$out/runs" 0.805 1000 20000 0.00002 0.00008 0.005 "$bin"
  "$0" series "$out/runs" 0.8005 1000 20000 0.0001 0.001 "$bin"
  "$0" series "$out/runs" 0.80 1000 20000 0.0001 "$bin"
  "$0" series "$out/runs" 0.79 1000 20000 0.001 "$bin"
  "$0" series "$out/runs" 0.805 4000 20000 0.00008 0.001 0.005 "$bin"
  "$0" series "$out/runs" 0.79 4000 20000 0.001 "$bin"
  "$0" fit "$out" "$bin"
  ;;
*) echo "unknown stage '$stage'" >&2; exit 2 ;;
esac
