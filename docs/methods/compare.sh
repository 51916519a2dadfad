#!/bin/sh
# The README's methods comparison ("Which method is cheapest at 1, 0.5 and 0.25 8-bit levels?"):
# `spanshade compare` on the default workload (2000 random spans up to 30 deg, len 2..256, seed 1)
# and on the same spans up to 90 deg. For each it prints the table (the cheapest design of each
# method at each level, how it was found, its cost and the ratio to the cheapest method), redraws
# docs/img/methods_30.png and methods_90.png, and keeps every measured point in
# $OUT/compare_30.json and compare_90.json (OUT defaults to a temporary folder).
# Usage (from the repository root): docs/methods/compare.sh [path/to/spanshade]
# The optimizer takes minutes per method and level (the recurrence's about 5 minutes of wall time
# per level on a loaded 2-core machine); QUICK=1 skips it (uniform designs only, about 30 s).
set -eu
S=${1:-spanshade}
OUT=${OUT:-$(mktemp -d)}
mkdir -p docs/img "$OUT"
EXTRA=""
if [ "${QUICK:-}" = 1 ]; then EXTRA="--no-optimize"; fi
for ang in 30 90; do
  echo "spans up to $ang deg:"
  # shellcheck disable=SC2086
  "$S" compare -q --max-angle "$ang" --levels 1,0.5,0.25 --frac 6..=24 $EXTRA \
    --plot "docs/img/methods_$ang.png" --points "$OUT/compare_$ang.json"
  # each variant's cheapest uniform design per level (the h of the quadratic, the rsqrt unit of
  # the others), from the points compare measured
  if command -v jq >/dev/null; then
    for level in 1 0.5 0.25; do
      jq -r --argjson lv "$level" '
        .uniform | group_by([.method, .variant]) | .[] | . as $g
        | (map(select(.max_err_lsb8 <= $lv and .overflows == 0)) | min_by(.cost_bits)) as $b
        | "  <= \($lv) levels: \($g[0].method) \($g[0].variant): "
          + (if $b then "\($b.cost_bits) bits (--frac \($b.frac))"
             else "not met (floor \($g[0].floor_lsb8))" end)
      ' "$OUT/compare_$ang.json"
    done
  fi
done
echo "points: $OUT"
