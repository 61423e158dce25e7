//! Lawson's algorithm for the best fit of [`super::worst_case_fit`]: the discrete Chebyshev
//! problem `min_theta max_p |f_p - theta^T xi_p|`, the parameters within a box.
//!
//! The algorithm (C. L. Lawson, "Contributions to the theory of linear least maximum
//! approximation", PhD thesis, UCLA, 1961; see Rice and Usow, "The Lawson algorithm and
//! extensions", Math. Comp. 22, 1968): weighted least squares whose weights are multiplied by
//! the absolute residuals at each pass. Every pass gives two bounds on the minimum `E*`:
//!
//! - a lower one, `(sum_p w_p r_p^2)^(1/2)` with `sum w = 1` at the weighted least-squares
//!   solution: no `theta` has a smaller weighted mean square, and a mean never exceeds a
//!   maximum, so `E* >=` it; on the coarse fitting grid it is also a lower bound of the
//!   supremum over the whole region;
//! - an upper one, `max_p |r_p|` of the pass's `theta` (clamped into the projection bounds of
//!   (22), where the report's `theta*` lies), evaluated afterwards on a finer grid.

/// The passes stop early when the bounds are this close (relative).
pub(super) const GAP: f64 = 1e-3;

/// A matrix of `m` columns kept by rows, each with only its non-zero entries in column
/// order: a fuzzy system's regressor has the few firing rules among its `m`. Its products are
/// the dense ones to the bit (a zero entry adds nothing to a sum).
#[derive(Clone, Debug, Default)]
pub(super) struct SparseRows {
    /// Where each row starts in `col` and `val`, and where the last ends.
    start: Vec<usize>,
    col: Vec<usize>,
    val: Vec<f64>,
}

impl SparseRows {
    pub(super) fn new() -> Self {
        Self {
            start: vec![0],
            ..Self::default()
        }
    }

    /// The rows of the `n x m` row-major `xi`.
    pub(super) fn from_dense(xi: &[f64], m: usize) -> Self {
        let mut rows = Self::new();
        for row in xi.chunks_exact(m) {
            rows.push(row);
        }
        rows
    }

    /// Appends the dense row `row`.
    pub(super) fn push(&mut self, row: &[f64]) {
        for (j, &v) in row.iter().enumerate() {
            if v != 0.0 {
                self.col.push(j);
                self.val.push(v);
            }
        }
        self.start.push(self.col.len());
    }

    /// Row `p`'s columns and values.
    #[inline]
    pub(super) fn row(&self, p: usize) -> (&[usize], &[f64]) {
        let (a, b) = (self.start[p], self.start[p + 1]);
        (&self.col[a..b], &self.val[a..b])
    }

    /// `xi_p^T t`.
    #[inline]
    pub(super) fn dot(&self, p: usize, t: &[f64]) -> f64 {
        let (col, val) = self.row(p);
        col.iter().zip(val).map(|(&j, &v)| v * t[j]).sum()
    }

    /// The stored entries.
    pub(super) fn entries(&self) -> usize {
        self.col.len()
    }
}

/// Lawson's algorithm on the `n x m` regressors `xi` (row major) and targets `y`, the
/// parameters within `[lo, hi]` each: the best parameters found and a lower bound of the
/// smallest worst-case error; `passes` at most.
pub fn lawson(xi: &[f64], y: &[f64], m: usize, bounds: [f64; 2], passes: usize) -> (Vec<f64>, f64) {
    let mut w = vec![1.0 / y.len() as f64; y.len()];
    lawson_from(xi, y, m, bounds, passes, &mut w)
}

/// [`lawson`] from the weights `w` (positive, any sum), which it leaves where it stopped: a
/// later call on more points continues from them.
pub(super) fn lawson_from(
    xi: &[f64],
    y: &[f64],
    m: usize,
    bounds: [f64; 2],
    passes: usize,
    w: &mut [f64],
) -> (Vec<f64>, f64) {
    let n = y.len();
    let rows = SparseRows::from_dense(xi, m);
    let total: f64 = w.iter().sum();
    for w in w.iter_mut() {
        *w /= total;
    }
    let mut best: Option<(f64, Vec<f64>)> = None;
    let mut lower: f64 = 0.0;
    let mut r = vec![0.0; n];
    let mut theta = None;
    for _ in 0..passes.max(1) {
        let Some((t, bound)) =
            weighted_box_least_squares(&rows, y, w, m, bounds, theta.as_deref(), &mut r)
        else {
            break;
        };
        lower = lower.max(bound);
        let worst = r.iter().fold(0.0, |a: f64, r| a.max(r.abs()));
        if best.as_ref().is_none_or(|(b, _)| worst < *b) {
            best = Some((worst, t.clone()));
        }
        theta = Some(t);
        let upper = best.as_ref().map_or(f64::INFINITY, |b| b.0);
        if upper - lower <= GAP * upper {
            break;
        }
        // w_p <- w_p |r_p| / sum w |r|.
        let sum: f64 = w.iter().zip(&r).map(|(w, r)| w * r.abs()).sum();
        if sum <= 0.0 || !sum.is_finite() {
            break;
        }
        for (w, r) in w.iter_mut().zip(&r) {
            *w *= r.abs() / sum;
        }
    }
    let theta = best.map_or_else(|| vec![0.0; m], |b| b.1);
    (theta, lower)
}

pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

/// The normal equations `A = sum_p w_p xi_p xi_p^T` (`m x m`, row major) and `b = sum_p
/// w_p y_p xi_p` of the weighted least squares, over each row's non-zero entries (a zero one
/// adds nothing: the sums are [`normal_equations_dense`]'s to the bit).
fn normal_equations(xi: &SparseRows, y: &[f64], w: &[f64], m: usize) -> (Vec<f64>, Vec<f64>) {
    let mut a = vec![0.0; m * m];
    let mut b = vec![0.0; m];
    for (p, (&yp, &wp)) in y.iter().zip(w).enumerate() {
        if wp == 0.0 {
            continue;
        }
        // The lower triangle, then mirrored.
        let (col, val) = xi.row(p);
        for (k, (&i, &xi_i)) in col.iter().zip(val).enumerate() {
            let wi = wp * xi_i;
            if wi == 0.0 {
                continue;
            }
            b[i] += wi * yp;
            for (&j, &xi_j) in col[..=k].iter().zip(&val[..=k]) {
                a[i * m + j] += wi * xi_j;
            }
        }
    }
    mirror(&mut a, m);
    (a, b)
}

/// The lower triangle of the `m x m` `a` copied to the upper.
fn mirror(a: &mut [f64], m: usize) {
    for i in 0..m {
        for j in 0..i {
            a[j * m + i] = a[i * m + j];
        }
    }
}

/// The textbook twin of [`normal_equations`]: the sums over every entry of the dense `n x m`
/// rows `xi`, as written.
#[cfg(test)]
#[allow(clippy::needless_range_loop)] // the sums by index, as written
fn normal_equations_dense(xi: &[f64], y: &[f64], w: &[f64], m: usize) -> (Vec<f64>, Vec<f64>) {
    let mut a = vec![0.0; m * m];
    let mut b = vec![0.0; m];
    for p in 0..y.len() {
        if w[p] == 0.0 {
            continue;
        }
        let row = &xi[p * m..][..m];
        for i in 0..m {
            let wi = w[p] * row[i];
            if wi == 0.0 {
                continue;
            }
            b[i] += wi * y[p];
            for j in 0..=i {
                a[i * m + j] += wi * row[j];
            }
        }
    }
    mirror(&mut a, m);
    (a, b)
}

/// Sweeps of the box-constrained coordinate descent.
const SWEEPS: usize = 400;

/// `argmin sum_p w_p (y_p - theta^T xi_p)^2` over the box (`sum w = 1`), from `start` (or the
/// clamped unconstrained solution), by coordinate descent on the normal equations; with a
/// lower bound of the square root of the minimum that holds however far the descent got: by
/// convexity `q(theta) >= q(t) + grad q(t)^T (theta - t)`, whose least value over the box is
/// `q(t) + sum_i min(g_i (lo - t_i), g_i (hi - t_i))`. The residuals `y_p - t^T xi_p` are
/// left in `r`.
fn weighted_box_least_squares(
    xi: &SparseRows,
    y: &[f64],
    w: &[f64],
    m: usize,
    [lo, hi]: [f64; 2],
    start: Option<&[f64]>,
    r: &mut [f64],
) -> Option<(Vec<f64>, f64)> {
    let (a, b) = normal_equations(xi, y, w, m);
    let mut t: Vec<f64> = match start {
        Some(s) => s.to_vec(),
        None => {
            let mut ridged = a.clone();
            let ridge = 1e-12 * (0..m).map(|i| a[i * m + i]).sum::<f64>() / m as f64;
            for i in 0..m {
                ridged[i * m + i] += ridge.max(1e-300);
            }
            super::best_fit::solve_spd(&ridged, m, &b)?
        }
    };
    for v in &mut t {
        *v = v.clamp(lo, hi);
    }
    for _ in 0..SWEEPS {
        let mut moved: f64 = 0.0;
        for i in 0..m {
            if a[i * m + i] <= 0.0 {
                continue;
            }
            let r: f64 = (0..m)
                .filter(|&j| j != i)
                .map(|j| a[i * m + j] * t[j])
                .sum();
            let v = ((b[i] - r) / a[i * m + i]).clamp(lo, hi);
            moved = moved.max((v - t[i]).abs());
            t[i] = v;
        }
        if moved <= 1e-12 * (1.0 + t.iter().fold(0.0, |a: f64, v| a.max(v.abs()))) {
            break;
        }
    }
    // q(t) from the residuals, and the gradient 2 (A t - b).
    for (p, r) in r.iter_mut().enumerate() {
        *r = y[p] - xi.dot(p, &t);
    }
    let q: f64 = r.iter().zip(w).map(|(&r, &w)| w * r * r).sum();
    let mut below = q;
    for i in 0..m {
        let g = 2.0 * (dot(&a[i * m..][..m], &t) - b[i]);
        let reach = |edge: f64| {
            let d = edge - t[i];
            if d == 0.0 || !d.is_finite() && g == 0.0 {
                0.0
            } else {
                g * d
            }
        };
        below += reach(lo).min(reach(hi));
    }
    Some((t, below.max(0.0).sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` points of `[-1, 1]` with the regressors `[1, t]`.
    fn affine(n: usize) -> (Vec<f64>, Vec<f64>) {
        let t: Vec<f64> = (0..n)
            .map(|k| -1.0 + 2.0 * k as f64 / (n - 1) as f64)
            .collect();
        let xi = t.iter().flat_map(|t| [1.0, *t]).collect();
        (xi, t)
    }

    #[test]
    fn the_best_line_through_a_parabola_is_off_by_a_half() {
        // Chebyshev: t^2 - 1/2 equioscillates at -1, 0, 1, so the best line is 1/2 with error
        // 1/2.
        let (xi, t) = affine(201);
        let y: Vec<f64> = t.iter().map(|t| t * t).collect();
        let (theta, lower) = lawson(&xi, &y, 2, [-10.0, 10.0], 200);
        let worst = (0..t.len())
            .map(|p| (y[p] - theta[0] - theta[1] * t[p]).abs())
            .fold(0.0, f64::max);
        assert!(
            lower <= 0.5 + 1e-12 && worst >= 0.5 - 1e-12,
            "{lower} {worst}"
        );
        assert!(worst - lower < 1e-3, "{lower} .. {worst}");
        assert!(
            (theta[0] - 0.5).abs() < 1e-3 && theta[1].abs() < 1e-6,
            "{theta:?}"
        );
    }

    #[test]
    fn the_box_is_kept_and_both_bounds_know_it() {
        // |t| by a line with both coefficients in [0, 0.3]: the line can reach at most 0.3 at
        // t = -1, so the error there is at least 0.7, and theta = (0.3, 0) reaches exactly 0.7
        // (0.5 without the box).
        let (xi, t) = affine(101);
        let y: Vec<f64> = t.iter().map(|t| t.abs()).collect();
        let (theta, lower) = lawson(&xi, &y, 2, [0.0, 0.3], 100);
        assert!(theta.iter().all(|v| (0.0..=0.3).contains(v)), "{theta:?}");
        let worst = (0..t.len())
            .map(|p| (y[p] - theta[0] - theta[1] * t[p]).abs())
            .fold(0.0, f64::max);
        assert!(
            lower <= 0.7 + 1e-12 && worst >= 0.7 - 1e-12,
            "{lower} {worst}"
        );
        assert!(lower > 0.69 && worst < 0.71, "{lower} .. {worst}");
    }

    #[test]
    fn the_sparse_normal_equations_are_the_dense_ones_to_the_bit() {
        // Random rows with about a third of their entries zero, random weights (some zero).
        let mut k = 0u64;
        let mut uniform = || {
            k += 1;
            0.5 * (crate::rng::uniform_pm1(7, 0, k) + 1.0)
        };
        for trial in 0..50 {
            let (n, m) = (1 + trial % 40, 1 + trial % 9);
            let xi: Vec<f64> = (0..n * m)
                .map(|_| {
                    if uniform() < 0.35 {
                        0.0
                    } else {
                        uniform() * 2.0 - 1.0
                    }
                })
                .collect();
            let y: Vec<f64> = (0..n).map(|_| uniform() * 10.0 - 5.0).collect();
            let w: Vec<f64> = (0..n)
                .map(|_| if uniform() < 0.1 { 0.0 } else { uniform() })
                .collect();
            let rows = SparseRows::from_dense(&xi, m);
            let (a, b) = normal_equations(&rows, &y, &w, m);
            let (a_dense, b_dense) = normal_equations_dense(&xi, &y, &w, m);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&a), bits(&a_dense), "trial {trial}");
            assert_eq!(bits(&b), bits(&b_dense), "trial {trial}");
            let t: Vec<f64> = (0..m).map(|_| uniform() * 4.0 - 2.0).collect();
            // The products too (as values: a row with no non-zero entry sums to -0.0 against
            // the dense +0.0).
            for p in 0..n {
                assert_eq!(rows.dot(p, &t), dot(&xi[p * m..][..m], &t));
            }
        }
    }
}
