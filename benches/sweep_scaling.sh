#!/bin/sh
# time per design-point x pixel, 100 .. 100,000 points over one workload (200 spans, len 2..16)
B=${B:-spanshade}
V="--vary G.frac=8..=17 --vary P.frac=8..=17 --vary Q.frac=8..=17 --vary h.frac=8..=17 --vary S.frac=8..=17"
W="--spans 200 --max-len 16 --h exact"
px=$($B sweep $W --frac 14 --format csv -q | tail -1 | awk -F, '{print $(NF-2)}')
for k in 2 3 4 5; do
  args=$(echo $V | cut -d' ' -f1-$((2*k)))
  /usr/bin/time -f "%U %S %e %M" -o /tmp/scale_t.txt $B sweep $W $args --format csv -q -j ${J:-2} > /tmp/scale_o.csv
  n=$(($(wc -l < /tmp/scale_o.csv)-1)); read u s e m < /tmp/scale_t.txt
  python3 -c "print('points=$n pixels=$px cpu=%.2fs wall=%.2fs peak=%dMB cpu_ns_per_point_pixel=%.1f' % ($u+$s, $e, $m/1024, ($u+$s)*1e9/($n*$px)))"
done
