//! The Pareto front of cost against max error, and the cheapest point meeting a target.

/// `true` for every point no other point beats: none is at most as costly and at most as wrong
/// and strictly better in one. Ties (same cost and error) are all on the front.
pub fn pareto_front(points: &[(u64, f64)]) -> Vec<bool> {
    points
        .iter()
        .map(|&(c, e)| {
            !points
                .iter()
                .any(|&(c2, e2)| c2 <= c && e2 <= e && (c2 < c || e2 < e))
        })
        .collect()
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

    #[test]
    fn front_and_cheapest() {
        let p = [(10, 0.5), (20, 0.1), (15, 0.6), (20, 0.1), (30, 0.2)];
        assert_eq!(pareto_front(&p), vec![true, true, false, true, false]);
        let meets: Vec<bool> = p.iter().map(|x| x.1 <= 0.2).collect();
        assert_eq!(cheapest(&p, &meets), Some(1));
    }
}
