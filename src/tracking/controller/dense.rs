//! The laws' loops over a dense regressor (every unit of a Gaussian grid is active): the
//! sums of (13) and the projected rates of (25)/(48), in loops the compiler can keep free of
//! index checks and branches.

use crate::tracking::projection::proj_select;

/// `theta_k^T xi` for each of the `N` parameter vectors (13), and `||xi||^2`, in one pass
/// in rule order (the order of the sparse loop, so the same sums).
#[inline(always)]
pub(super) fn dots<const N: usize>(xi: &[f64], thetas: [&[f64]; N]) -> ([f64; N], f64) {
    let thetas = thetas.map(|t| &t[..xi.len()]);
    // -0.0 is the exact identity of +, so the first addition compiles away.
    let (mut acc, mut norm) = ([-0.0; N], -0.0);
    for (i, &w) in xi.iter().enumerate() {
        for (a, t) in acc.iter_mut().zip(&thetas) {
            *a += t[i] * w;
        }
        norm += w * w;
    }
    (acc, norm)
}

/// `out_i = Proj(scale xi_i)` (14) at `theta_i`, over equal-length slices.
#[inline(always)]
pub(super) fn project(out: &mut [f64], theta: &[f64], scale: f64, xi: &[f64], b: [f64; 2]) {
    for ((o, &t), &w) in out.iter_mut().zip(theta).zip(xi) {
        *o = proj_select(t, scale * w, b[0], b[1]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::uniform_pm1;

    #[test]
    fn the_sums_agree_with_the_plain_loop() {
        for n in 1..30 {
            let xi: Vec<f64> = (0..n)
                .map(|i| 0.5 + 0.5 * uniform_pm1(3, 0, i as u64))
                .collect();
            let tf: Vec<f64> = (0..n)
                .map(|i| 200.0 * uniform_pm1(3, 1, i as u64))
                .collect();
            let tg: Vec<f64> = (0..n)
                .map(|i| 100.0 + 50.0 * uniform_pm1(3, 2, i as u64))
                .collect();
            let ([f, g], norm) = dots(&xi, [&tf, &tg]);
            let plain = |t: &[f64]| t.iter().zip(&xi).map(|(a, w)| a * w).sum::<f64>();
            assert_eq!(f.to_bits(), plain(&tf).to_bits(), "n = {n}");
            assert_eq!(g.to_bits(), plain(&tg).to_bits(), "n = {n}");
            let norm_plain: f64 = xi.iter().map(|w| w * w).sum();
            assert_eq!(norm.to_bits(), norm_plain.to_bits(), "n = {n}");
        }
    }

    #[test]
    fn projected_rates_match_the_textbook_operator() {
        let theta = [-1.0, 2.0, 0.5, -1.0, 2.0];
        let xi = [0.1, 0.2, 0.3, 0.4, 0.0];
        for scale in [-3.0, 0.0, 3.0] {
            let mut out = [9.0; 5];
            project(&mut out, &theta, scale, &xi, [-1.0, 2.0]);
            for i in 0..5 {
                let p = crate::tracking::projection::proj(theta[i], scale * xi[i], -1.0, 2.0);
                assert_eq!(out[i].to_bits(), p.to_bits(), "rule {i}, scale {scale}");
            }
        }
    }
}
