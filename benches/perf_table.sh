#!/bin/sh
# The README's Performance numbers for sweeps at scale, measured on this machine and printed as
# the README's markdown table. Run it on a quiet machine, from anywhere in the repository:
#
#   sh benches/perf_table.sh            # about 10 minutes on 2 cores
#   QUICK=1 sh benches/perf_table.sh    # skips the 10,000,000-span run (about 5 minutes less)
#
# Ratios (batch/plain, setup paths) come from one criterion run each (`cargo bench --bench
# simulator`, `--bench sweep`; medians read from target/criterion/*/new/estimates.json with jq);
# peak memory and CPU time of whole sweeps from /usr/bin/time (GNU time).
set -eu
cd "$(dirname "$0")/.."
command -v jq >/dev/null || { echo "perf_table.sh: needs jq" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "perf_table.sh: needs GNU time at /usr/bin/time" >&2; exit 1; }

cargo build --release -q
B=target/release/spanshade
C=target/criterion
cargo bench -q --bench simulator -- '^pixels' >/dev/null 2>&1
cargo bench -q --bench sweep >/dev/null 2>&1

# median ns per iteration, and elements per iteration, of a criterion benchmark
med() { jq '.median.point_estimate' "$C/$1/new/estimates.json"; }
elems() { jq '.throughput.Elements' "$C/$1/new/benchmark.json"; }
calc() { awk "BEGIN { printf \"$1\", $2 }"; }

# whole sweeps: "peak_MB cpu_s" of the command
measure() {
  /usr/bin/time -f "%M %U %S" -o /tmp/perf_table.$$ "$@" >/dev/null 2>&1
  read -r kb u s < /tmp/perf_table.$$
  rm -f /tmp/perf_table.$$
  calc "%.0f %.1f" "$kb / 1024, $u + $s"
}

V="--vary G.frac=8..=17 --vary P.frac=8..=17 --vary Q.frac=8..=17 --vary h.frac=8..=17 --vary S.frac=8..=17"
W="--spans 200 --max-len 16 --h exact"
points_mem() {
  args=$(echo "$V" | cut -d' ' -f1-$((2 * $1)))
  # shellcheck disable=SC2086
  measure "$B" sweep $W $args --format csv -q -j 2 --output /tmp/perf_table_rows.$$.csv
  rm -f /tmp/perf_table_rows.$$.csv
}
set -- $(points_mem 2) $(points_mem 3) $(points_mem 4) $(points_mem 5)
mem_points="$1 / $3 / $5 / $7 MB"
# shellcheck disable=SC2046
set -- $(measure "$B" sweep --spans 1000000 --frac 14 --h exact --format csv -q -j 2)
spans1m="$2 s CPU, $1 MB peak"
if [ -z "${QUICK:-}" ]; then
  # shellcheck disable=SC2046
  set -- $(measure "$B" sweep --spans 10000000 --frac 14 --h exact --format csv -q -j 2)
  spans10m="$2 s CPU, $1 MB peak"
else
  spans10m="(skipped: QUICK)"
fi

rate() { calc "%.1f M" "$(elems "$1") / $(med "$1") * 1000"; }
per_span() { calc "%.0f ns" "$(med "$1") / $(elems "$1")"; }
ratio() { calc "%.2f" "$(med "$2") / $(med "$1")"; }

cat <<EOF
| what | measured |
|---|---|
| design-point·pixels per second, default sweep, 1 / 2 threads (\`cargo bench --bench sweep\`) | $(rate sweep_default/threads/1) / $(rate sweep_default/threads/2) |
| the same, 10 000 design points × 20 short spans | $(rate sweep_many_points_10000/threads/1) / $(rate sweep_many_points_10000/threads/2) |
| the same, one design point × 50 000 spans | $(rate sweep_many_spans_50000/threads/1) / $(rate sweep_many_spans_50000/threads/2) |
| peak memory, 100 / 1 000 / 10 000 / 100 000 points (200 spans, len 2..16, \`-j 2\`) | $mem_points |
| \`sweep --spans 1000000 --frac 14 --h exact\` (one point, 129 M pixels, \`-j 2\`) | $spans1m |
| \`sweep --spans 10000000 --frac 14 --h exact\` | $spans10m |
| setup per span, default design point: batch driver's path / general i128 steps, spans 2..256 | $(per_span pixels_setup/setup_only) / $(per_span pixels_setup/setup_general_i128) (general / narrow: $(ratio pixels_setup/setup_only pixels_setup/setup_general_i128)×) |
| the same, short spans 2..16 | $(per_span pixels_short_setup/setup_only) / $(per_span pixels_short_setup/setup_general_i128) |
| batch driver / plain-integer loop, spans 2..256 (\`pixels\`) | $(ratio pixels/batch_driver_default pixels/plain_integer_fdiff)× |
| batch driver / plain-integer loop, spans 2..16 (\`pixels_short\`) | $(ratio pixels_short/batch_driver_default pixels_short/plain_integer_fdiff)× |
EOF
