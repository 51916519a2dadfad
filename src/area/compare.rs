//! How well the bits model predicts a synthesized cost: Spearman's rank correlation over a set
//! of design points, and the points whose ranks disagree most.

/// Ranks 1..=n of `v`, ties sharing their average rank.
pub fn ranks(v: &[u64]) -> Vec<f64> {
    let mut idx: Vec<usize> = (0..v.len()).collect();
    idx.sort_by_key(|&i| v[i]);
    let mut r = vec![0.0; v.len()];
    let mut i = 0;
    while i < idx.len() {
        let mut j = i;
        while j + 1 < idx.len() && v[idx[j + 1]] == v[idx[i]] {
            j += 1;
        }
        let avg = (i + j) as f64 / 2.0 + 1.0;
        for &k in &idx[i..=j] {
            r[k] = avg;
        }
        i = j + 1;
    }
    r
}

/// Spearman's ρ of `a` and `b` (the Pearson correlation of their ranks); `None` for fewer than
/// two points or a constant side.
pub fn spearman(a: &[u64], b: &[u64]) -> Option<f64> {
    assert_eq!(a.len(), b.len());
    let n = a.len();
    if n < 2 {
        return None;
    }
    let (ra, rb) = (ranks(a), ranks(b));
    let mean = (n as f64 + 1.0) / 2.0;
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (x, y) = (ra[i] - mean, rb[i] - mean);
        sab += x * y;
        saa += x * x;
        sbb += y * y;
    }
    (saa > 0.0 && sbb > 0.0).then(|| sab / (saa * sbb).sqrt())
}

/// The report: ρ and the `top` points whose ranks differ most (label, rank by bits, rank by
/// the synthesized cost, both costs).
pub fn report(model: &str, labels: &[String], bits: &[u64], synth: &[u64], top: usize) -> String {
    let rho = match spearman(bits, synth) {
        Some(r) => format!("{r:.4}"),
        None => "undefined".into(),
    };
    let (ra, rb) = (ranks(bits), ranks(synth));
    let mut order: Vec<usize> = (0..bits.len()).collect();
    order.sort_by(|&i, &j| {
        let d = |k: usize| (ra[k] - rb[k]).abs();
        d(j).total_cmp(&d(i)).then(i.cmp(&j))
    });
    let mut s = format!(
        "bits vs {model}: Spearman rank correlation {rho} over {} design points; largest rank disagreements:\n",
        bits.len()
    );
    for &i in order.iter().take(top) {
        s.push_str(&format!(
            "  {}: rank {} by bits ({} bits), {} by {model} ({} {model})\n",
            labels[i], ra[i], bits[i], rb[i], synth[i]
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranks_average_ties_and_rho_is_one_for_the_same_order() {
        assert_eq!(ranks(&[10, 30, 20, 30]), vec![1.0, 3.5, 2.0, 3.5]);
        assert_eq!(spearman(&[1, 2, 3, 4], &[10, 20, 30, 40]), Some(1.0));
        assert_eq!(spearman(&[1, 2, 3, 4], &[40, 30, 20, 10]), Some(-1.0));
        let r = spearman(&[1, 2, 3, 4, 5], &[2, 1, 3, 4, 5]).unwrap();
        assert!((r - 0.9).abs() < 1e-12, "{r}");
        assert_eq!(spearman(&[1], &[1]), None);
        assert_eq!(spearman(&[1, 1], &[1, 2]), None);
        let rep = report(
            "gates",
            &["a".into(), "b".into(), "c".into()],
            &[1, 2, 3],
            &[30, 20, 10],
            1,
        );
        assert!(
            rep.contains("-1.0000") && rep.contains("a: rank 1 by bits"),
            "{rep}"
        );
    }
}
