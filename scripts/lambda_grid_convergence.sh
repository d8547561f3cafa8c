#!/usr/bin/env bash
# Convergence of the largest Lyapunov exponent in the number of grid points (issue 9, "What it
# must show"): rheochaos lyapunov at the paper's setting (phi = 0.7975, Gamma = 1e-3, walls) for
# each L, scheme and grid size given, one run each; appends one CSV row per run (lambda1, its
# batch-means error, the averaging time, steps, CPU seconds of the run) to OUT.
#
#   scripts/lambda_grid_convergence.sh OUT.csv [SIGMA] [LENGTHS] [SCHEMES] [POINTS]
#   e.g. scripts/lambda_grid_convergence.sh data/sweep_convergence/lambda_grid.csv 0.17 "10 40" "fd2 fd4 spectral" "64 128 256"
#
# Environment: RHEOCHAOS (the binary, default build/bin/rheochaos), EXTRA (more flags, e.g.
# "--tangent-atol 1e-5"). Runs are serial: CPU time is per run on one core.
set -euo pipefail
out=${1:?usage: $0 OUT.csv [SIGMA] [LENGTHS] [SCHEMES] [POINTS]}
sigma=${2:-0.17}
lengths=${3:-10 40}
schemes=${4:-fd2 fd4 spectral}
points=${5:-64 128 256}
bin=${RHEOCHAOS:-build/bin/rheochaos}
extra=${EXTRA:-}
if [[ ! -s $out ]]; then
  echo "phi,sigma,gamma,length,scheme,points,lambda1,lambda1_err,t_average,converged,steps,cpu_s,flags" > "$out"
fi
for L in $lengths; do
  for scheme in $schemes; do
    for n in $points; do
      json=$(mktemp)
      t0=$(date +%s.%N)
      # shellcheck disable=SC2086
      if /usr/bin/time -f "%U %S" -o "$json.time" "$bin" lyapunov --phi 0.7975 --sigma "$sigma" --gamma 1e-3 \
          --length "$L" --points "$n" --scheme "$scheme" --transient 200 --t-min 500 --t-max 2000 $extra --json > "$json" 2> "$json.err"; then
        cpu=$(awk '{print $1 + $2}' "$json.time")
        python3 - "$json" "$sigma" "$L" "$scheme" "$n" "$cpu" "$extra" >> "$out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
err = d["lambda_err"][0]
print(",".join(str(v) for v in [0.7975, sys.argv[2], 1e-3, sys.argv[3], sys.argv[4], sys.argv[5], d["lambda"][0],
                                "nan" if err is None else err, d["t_average"], str(d["converged"]).lower(), d["steps"],
                                sys.argv[6], '"' + sys.argv[7] + '"']))
PY
      else
        echo "0.7975,$sigma,1e-3,$L,$scheme,$n,nan,nan,nan,false,nan,nan,\"failed: $(tail -1 "$json.err" | tr ',"' ';;')\"" >> "$out"
      fi
      rm -f "$json" "$json.time" "$json.err"
      echo "L=$L $scheme n=$n: $(tail -1 "$out") ($(echo "$(date +%s.%N) - $t0" | bc) s wall)" >&2
    done
  done
done
