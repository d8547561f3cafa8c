#!/usr/bin/env bash
# What rounding braked's corners does to the largest Lyapunov exponent and to its cost: one
# `rheochaos lyapunov` run per brake width at one point, each to the same relative tolerance;
# appends a CSV row per run (width, lambda1 and its batch-means error, averaging time, steps,
# CPU seconds of the run) to OUT. Runs are serial: CPU time is per run on one core.
#
#   scripts/brake_width_study.sh OUT.csv PHI SIGMA LENGTH POINTS SCHEME "WIDTHS" [TOLERANCE]
#   e.g. scripts/brake_width_study.sh data/brake_width/lambda.csv 0.7993333 0.2511886 10 256 fd4 "0 1e-5 1e-4 1e-3" 0.02
#
# Environment: RHEOCHAOS (the binary, default build/bin/rheochaos), EXTRA (more flags).
set -euo pipefail
out=${1:?usage: $0 OUT.csv PHI SIGMA LENGTH POINTS SCHEME "WIDTHS" [TOLERANCE]}
phi=${2:?phi}; sigma=${3:?sigma}; length=${4:?length}; points=${5:?points}; scheme=${6:?scheme}
widths=${7:?widths}; tolerance=${8:-0.05}
bin=${RHEOCHAOS:-build/bin/rheochaos}
extra=${EXTRA:-}
if [[ ! -s $out ]]; then
  echo "phi,sigma,length,points,scheme,brake_width,tolerance,lambda1,lambda1_err,t_average,converged,steps,cpu_s,flags" > "$out"
fi
for width in $widths; do
  json=$(mktemp)
  # shellcheck disable=SC2086
  /usr/bin/time -f "%U %S" -o "$json.time" "$bin" lyapunov --phi "$phi" --sigma "$sigma" --length "$length" \
      --points "$points" --scheme "$scheme" --brake-width "$width" --transient 200 --tolerance "$tolerance" \
      $extra --json > "$json"
  cpu=$(awk '{print $1 + $2}' "$json.time")
  python3 - "$json" "$phi" "$sigma" "$length" "$points" "$scheme" "$width" "$tolerance" "$cpu" "$extra" >> "$out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
err = d["lambda_err"][0]
print(",".join(str(v) for v in sys.argv[2:9] + [d["lambda"][0], "nan" if err is None else err, d["t_average"],
                                                str(d["converged"]).lower(), d["steps"], sys.argv[9],
                                                '"' + sys.argv[10] + '"']))
PY
  rm -f "$json" "$json.time"
  tail -1 "$out"
done
