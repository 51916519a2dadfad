//! The Pareto front of cost against max error, and the cheapest point meeting a target.

/// `true` for every point no other point beats: none is at most as costly and at most as wrong
/// and strictly better in one. Ties (same cost and error) are all on the front; a NaN error is
/// never beaten and beats nothing. O(n log n): by cost, then error, keeping the best error of
/// the strictly cheaper points.
pub fn pareto_front(points: &[(u64, f64)]) -> Vec<bool> {
    let n = points.len();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| {
        let (pa, pb) = (points[a], points[b]);
        pa.0.cmp(&pb.0)
            .then(pa.1.is_nan().cmp(&pb.1.is_nan()))
            .then(pa.1.total_cmp(&pb.1))
    });
    let mut front = vec![false; n];
    let mut cheaper_best = f64::INFINITY;
    let mut i = 0;
    while i < n {
        let cost = points[order[i]].0;
        let mut j = i;
        while j < n && points[order[j]].0 == cost {
            j += 1;
        }
        // the group's smallest error comes first (NaN last)
        let group_min = points[order[i]].1;
        for &k in &order[i..j] {
            let e = points[k].1;
            front[k] = e.is_nan() || (e == group_min && e < cheaper_best);
        }
        if !group_min.is_nan() {
            cheaper_best = cheaper_best.min(group_min);
        }
        i = j;
    }
    front
}

/// The index of the cheapest point that meets the target (lowest error, then first, on ties).
pub fn cheapest(points: &[(u64, f64)], meets: &[bool]) -> Option<usize> {
    (0..points.len()).filter(|&i| meets[i]).min_by(|&a, &b| {
        points[a]
            .0
            .cmp(&points[b].0)
            .then(points[a].1.total_cmp(&points[b].1))
            .then(a.cmp(&b))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The definition, pairwise.
    fn brute_front(points: &[(u64, f64)]) -> Vec<bool> {
        points
            .iter()
            .map(|&(c, e)| {
                !points
                    .iter()
                    .any(|&(c2, e2)| c2 <= c && e2 <= e && (c2 < c || e2 < e))
            })
            .collect()
    }

    proptest! {
        #[test]
        fn front_equals_the_pairwise_definition(
            p in prop::collection::vec((0u64..20, prop::sample::select(vec![0.0, 0.1, 0.2, 0.5, 1.0, f64::NAN])), 0..60)
        ) {
            prop_assert_eq!(pareto_front(&p), brute_front(&p));
        }
    }

    #[test]
    fn front_and_cheapest() {
        let p = [(10, 0.5), (20, 0.1), (15, 0.6), (20, 0.1), (30, 0.2)];
        assert_eq!(pareto_front(&p), vec![true, true, false, true, false]);
        let meets: Vec<bool> = p.iter().map(|x| x.1 <= 0.2).collect();
        assert_eq!(cheapest(&p, &meets), Some(1));
    }
}
