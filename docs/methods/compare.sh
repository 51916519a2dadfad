#!/bin/sh
# The README's "Which h is cheapest" numbers and pictures: every h method over --frac 6..=22 on
# the default workload (spans up to 30 deg) and on spans up to 90 deg; the rows go to a
# temporary folder (sweep_30.json, sweep_90.json), the Pareto plots to docs/img/methods_30.png and
# methods_90.png, and the cheapest design point per h at 1, 0.5 and 0.25 8-bit levels to stdout.
# Usage (from the repository root): docs/methods/compare.sh [path/to/spanshade]
set -eu
S=${1:-spanshade}
D=$(mktemp -d)
mkdir -p docs/img
for ang in 30 90; do
  "$S" sweep --max-angle "$ang" --frac 6..=22 \
    --h "exact,cheb2,cheb3,minimax2@$ang,minimax3@$ang,rsqrt:4,2,rsqrt:6,1,rsqrt:8,1" \
    --format json --output "$D/sweep_$ang.json" --plot "docs/img/methods_$ang.png" \
    >/dev/null 2>&1
  for level in 1 0.5 0.25; do
    jq -r --arg ang "$ang" --argjson lv "$level" '
      group_by(.h) | sort_by(.[0].config) | .[] | . as $g
      | (map(select(.max_err_lsb8 <= $lv)) | min_by(.cost_bits)) as $b
      | "\($ang) deg, <= \($lv) levels: \($g[0].h | .+ " " * (14 - length)) "
        + (if $b then "\($b.cost_bits) bits (\($b.label))" else "not met at frac <= 22" end)
    ' "$D/sweep_$ang.json"
  done
done
echo "rows: $D"
