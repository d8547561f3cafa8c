#!/usr/bin/env bash
# The relaxation rates along path 2 (φ = 0.8035): for each σ₀, a jammed start and (where the flow
# curve has a flowing state) a flowing start, integrated with absolute, positive and braked;
# prints ⟨γ̇⟩ and its std over the second half, and the strain rate's extremes at the end.
# Usage: scripts/relaxation_study.sh [rheochaos binary] > table.txt   (L = 10, fd2, 64 points, t = 200)
set -euo pipefail
bin=${1:-build/bin/rheochaos}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%-6s %-7s %-9s %12s %12s %12s %12s\n' sigma start relax mean_gdot std_gdot min_gdot_end max_gdot_end
for sigma in 0.01 0.05 0.08 0.15 0.3 0.5 0.8; do
  for start in jammed flow; do
    for relax in absolute positive braked; do
      out="$tmp/$sigma-$start-$relax"
      if ! "$bin" integrate --phi 0.8035 --sigma "$sigma" --initial "$start" --relaxation "$relax" --scheme fd2 --points 64 \
          --t-end 200 --output-interval 0.05 --field-every 0 --progress never --output "$out" --json > "$out.json" 2> "$out.err"; then
        printf '%-6s %-7s %-9s %s\n' "$sigma" "$start" "$relax" "$(tail -c 120 "$out.err" | tr '\n' ' ')"
        continue
      fi
      /usr/bin/python3 - "$out.json" "$out/time_series.csv" "$sigma" "$start" "$relax" <<'PY'
import json, sys, csv
j = json.load(open(sys.argv[1]))
rows = [r for r in csv.reader(l for l in open(sys.argv[2]) if not l.startswith('#'))]
head, last = rows[0], rows[-1]
mn, mx = float(last[head.index('gdot_min')]), float(last[head.index('gdot_max')])
print(f"{sys.argv[3]:<6} {sys.argv[4]:<7} {sys.argv[5]:<9} {j['mean_gdot']:12.4e} {j['std_gdot']:12.4e} {mn:12.4e} {mx:12.4e}")
PY
    done
  done
done
