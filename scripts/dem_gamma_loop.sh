#!/usr/bin/env bash
# Gamma from DEM stress steps, and the oscillation frequency it predicts (issue 10, "the loop
# that proves it works"; data/dem_fit/README.md, section "Gamma"; README "Fitting").
#
#   scripts/dem_gamma_loop.sh steps OUT N SEED... [tau=T] [BIN]
#                       stress steps up (0.007 -> 0.0095) and down (0.0095 -> 0.007) at
#                       phi = 0.805 in the Lees-Edwards cell with rate feedback (time 0.5, or
#                       T: run names then end in _feedbackT), one fresh packing per seed, step
#                       at t = 300, to t = 500, sampled (and the rate updated) every 0.2
#   scripts/dem_gamma_loop.sh long OUT N PHI SIGMA T_END [FEEDBACK] [seed=S] [BIN]
#                       one long stress-controlled run, seed 1 (or S), for spectra: feedback time 2
#                       (as data/dem_fit's series_* runs) sampled every time unit, or FEEDBACK
#                       (the steps' 0.5) sampled every 0.5
#   scripts/dem_gamma_loop.sh analyse DATA OUT [BIN]
#                       from the runs in OUT: the seed-averaged responses and the long runs'
#                       rate into DATA (data/dem_fit/gamma), then the Gamma fits, the model's
#                       predictions, the spectra and the figure (dem_gamma_analyse.py)
#   scripts/dem_gamma_loop.sh all DATA OUT [BIN]
#                       everything data/dem_fit/gamma holds: runs into OUT, then `analyse`
#
# A run whose summary.json says it ended is skipped. One thread, nice 19 (the machine is
# shared); a watcher pauses the DEM (SIGSTOP) while /work/QUIET exists, if that file is used.
set -euo pipefail
stage=${1:?stage: steps, long, analyse or all}
here=$(dirname "$0")
phi_step=0.805 sigma_lo=0.007 sigma_hi=0.0095 t_step=300 t_end_step=500 feedback_step=0.5

dem() {  # dem DIR ARGS...: one `dem stress` run, skipped when done
  local dir=$1; shift
  if [[ -f $dir/summary.json ]] && grep -q '"stopped": *false' "$dir/summary.json"; then return 0; fi
  nice -n 19 "$BIN" dem stress --threads 1 --force --output "$dir" "$@" --json > "$dir.json" 2> "$dir.stderr" ||
    { echo "failed $dir (see $dir.stderr)" >&2; return 1; }
}

case $stage in
steps)
  out=${2:?output directory}; n=${3:?particles}; shift 3
  seeds=(); BIN=build/bin/rheochaos; tau=$feedback_step
  for s in "$@"; do
    if [[ $s == */* ]]; then BIN=$s; elif [[ $s == tau=* ]]; then tau=${s#tau=}; else seeds+=("$s"); fi
  done
  suffix=; [[ $tau == "$feedback_step" ]] || suffix=_feedback$tau
  mkdir -p "$out"
  for seed in "${seeds[@]}"; do
    common=(--particles "$n" --phi $phi_step --seed "$seed" --dt 0.05 --drive step --t-change $t_step
            --t-end $t_end_step --feedback-time "$tau" --sample-every 4)
    dem "$out/step_up_N${n}${suffix}_seed$seed" "${common[@]}" --sigma $sigma_lo --sigma-final $sigma_hi --initial-rate 0.005
    dem "$out/step_down_N${n}${suffix}_seed$seed" "${common[@]}" --sigma $sigma_hi --sigma-final $sigma_lo --initial-rate 0.01
    echo "$(date -u +%H:%M:%S) seed $seed done (N $n, feedback time $tau)"
  done
  ;;
long)
  out=${2:?output directory}; n=${3:?particles}; phi=${4:?phi}; sigma=${5:?sigma}; t_end=${6:?t_end}; shift 6
  feedback=2 sample=20 seed=1 BIN=build/bin/rheochaos
  for s in "$@"; do
    if [[ $s == */* ]]; then BIN=$s; elif [[ $s == seed=* ]]; then seed=${s#seed=}; else feedback=$s sample=10; fi
  done
  mkdir -p "$out"
  name=long_phi${phi}_N${n}_sigma$sigma; [[ $feedback == 2 ]] || name=${name}_feedback$feedback
  [[ $seed == 1 ]] || name=${name}_seed$seed
  echo "$(date -u +%H:%M:%S) start $name"
  dem "$out/$name" --particles "$n" --phi "$phi" --seed "$seed" --dt 0.05 --sigma "$sigma" \
    --feedback-time "$feedback" --initial-rate 0.001 --t-end "$t_end" --sample-every $sample
  echo "$(date -u +%H:%M:%S) done  $name"
  ;;
analyse)
  data=${2:?data directory}; out=${3:?run directory}; BIN=${4:-build/bin/rheochaos}
  nice -n 19 /usr/bin/python3 "$here/dem_gamma_analyse.py" "$data" "$out" --rheochaos "$BIN"
  ;;
all)
  data=${2:?data directory}; out=${3:?run directory}; BIN=${4:-build/bin/rheochaos}
  "$0" steps "$out" 1000 $(seq 1 24) "$BIN"
  "$0" steps "$out" 4000 $(seq 1 12) "$BIN"
  "$0" steps "$out" 1000 $(seq 1 24) tau=2 "$BIN"   # the long runs' feedback: Gamma should not change
  "$0" long "$out" 4000 0.805 0.00008 20000 "$BIN"      # inside the predicted time-dependent window
  "$0" long "$out" 4000 0.805 0.00008 20000 seed=2 "$BIN"
  "$0" long "$out" 1000 0.8005 0.0001 20000 "$BIN"
  "$0" long "$out" 1000 0.8005 0.0001 20000 seed=2 "$BIN"
  "$0" long "$out" 4000 0.805 0.005 20000 "$BIN"        # plastic branch
  "$0" long "$out" 1000 0.805 0.0095 20000 0.5 "$BIN"   # the steps' stresses and feedback
  "$0" long "$out" 1000 0.805 0.007 20000 0.5 "$BIN"
  "$0" analyse "$data" "$out" "$BIN"
  ;;
*) echo "unknown stage '$stage'" >&2; exit 2 ;;
esac
