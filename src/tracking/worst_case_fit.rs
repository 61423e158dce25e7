//! The smallest worst-case error of the approximator over the operating region: the report's
//! `theta*` of (20) minimises `sup |f - theta^T xi|`, and assumption (21) asks that this
//! minimum lie within `d_f` (and (40) within `d_g` for `g`). Bounds (31) and (49) hold only
//! when it does.
//!
//! The discrete Chebyshev problem `min_theta max_p |f_p - theta^T xi_p|` is solved by Lawson's
//! algorithm (C. L. Lawson, "Contributions to the theory of linear least maximum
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
//!
//! The summary reports the upper one as `best_fit_max_error`, and assumption (21) as holding
//! when it is within `d_f`, failing when even the lower one exceeds `d_f`, and not shown when
//! `d_f` lies between the two.

use serde::Serialize;

use super::approximator::Approximator;
use super::plant::Plant;

/// Points per input of the grid the weights are fitted on.
pub const FIT_GRID: usize = 41;
/// Points per input of the grid the worst-case error is evaluated on.
pub const EVAL_GRID: usize = 201;
/// Most units the fit is computed for (its regressors are stored densely).
pub const MAX_UNITS: usize = 64;
/// Most Lawson passes.
const PASSES: usize = 30;
/// The passes stop early when the bounds are this close (relative).
const GAP: f64 = 1e-3;
/// Rounds of the exchange, and the points each adds to the fitting set.
const ROUNDS: usize = 5;
const EXCHANGED: usize = 100;
/// Of the exchanged points, the worst this many are climbed from to a local maximum.
const CLIMBS: usize = 16;
/// A budget of multiply-adds for the normal equations of all passes together: a large network
/// gets fewer passes (its bounds are then further apart, still bounds).
const WORK: f64 = 4e8;

/// The two bounds on the smallest worst-case error of one function.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct WorstCase {
    /// No parameters do better than this over the region.
    pub lower: f64,
    /// The fit found reaches this over the region (on the evaluation grid).
    pub upper: f64,
}

/// Whether assumption (21) (with (40) for `g`) holds for the approximator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Assumption {
    /// The best fit's worst-case error is within `d_f` (and `d_g`).
    Holds,
    /// Even the lower bound exceeds `d_f` (or `d_g`): bounds (31)/(49) are not guaranteed.
    Fails,
    /// `d_f` (or `d_g`) lies between the two bounds.
    NotShown,
}

impl WorstCase {
    /// Assumption (21) against the bound `d`.
    pub fn against(&self, d: f64) -> Assumption {
        if self.upper <= d {
            Assumption::Holds
        } else if self.lower > d {
            Assumption::Fails
        } else {
            Assumption::NotShown
        }
    }
}

/// Of two assumptions, the weaker: one that fails makes the whole fail.
pub fn both(a: Assumption, b: Assumption) -> Assumption {
    use Assumption::*;
    match (a, b) {
        (Fails, _) | (_, Fails) => Fails,
        (NotShown, _) | (_, NotShown) => NotShown,
        _ => Holds,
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
fn lawson_from(
    xi: &[f64],
    y: &[f64],
    m: usize,
    bounds: [f64; 2],
    passes: usize,
    w: &mut [f64],
) -> (Vec<f64>, f64) {
    let n = y.len();
    let total: f64 = w.iter().sum();
    for w in w.iter_mut() {
        *w /= total;
    }
    let mut best: Option<(f64, Vec<f64>)> = None;
    let mut lower: f64 = 0.0;
    let mut r = vec![0.0; n];
    let mut theta = None;
    for _ in 0..passes.max(1) {
        let Some((t, bound)) = weighted_box_least_squares(xi, y, w, m, bounds, theta.as_deref())
        else {
            break;
        };
        lower = lower.max(bound);
        for p in 0..n {
            r[p] = y[p] - dot(&xi[p * m..][..m], &t);
        }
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

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

/// Sweeps of the box-constrained coordinate descent.
const SWEEPS: usize = 400;

/// `argmin sum_p w_p (y_p - theta^T xi_p)^2` over the box (`sum w = 1`), from `start` (or the
/// clamped unconstrained solution), by coordinate descent on the normal equations; with a
/// lower bound of the square root of the minimum that holds however far the descent got: by
/// convexity `q(theta) >= q(t) + grad q(t)^T (theta - t)`, whose least value over the box is
/// `q(t) + sum_i min(g_i (lo - t_i), g_i (hi - t_i))`.
fn weighted_box_least_squares(
    xi: &[f64],
    y: &[f64],
    w: &[f64],
    m: usize,
    [lo, hi]: [f64; 2],
    start: Option<&[f64]>,
) -> Option<(Vec<f64>, f64)> {
    let mut a = vec![0.0; m * m];
    let mut b = vec![0.0; m];
    for (p, (&yp, &wp)) in y.iter().zip(w).enumerate() {
        if wp == 0.0 {
            continue;
        }
        let row = &xi[p * m..][..m];
        for i in 0..m {
            let wi = wp * row[i];
            if wi == 0.0 {
                continue;
            }
            b[i] += wi * yp;
            for j in 0..=i {
                a[i * m + j] += wi * row[j];
            }
        }
    }
    for i in 0..m {
        for j in 0..i {
            a[j * m + i] = a[i * m + j];
        }
    }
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
    let q: f64 = (0..y.len())
        .map(|p| {
            let r = y[p] - dot(&xi[p * m..][..m], &t);
            w[p] * r * r
        })
        .sum();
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

/// The regressor of `approx` at `x`, dense over its `m` units, added to `out`.
fn regressor_into(
    approx: &mut Approximator,
    reg: &mut crate::basis::Regressor,
    x: &[f64; 2],
    m: usize,
    out: &mut Vec<f64>,
) -> Option<()> {
    approx.evaluate(x, reg).ok()?;
    let at = out.len();
    out.resize(at + m, 0.0);
    for &(p, v) in reg.pairs() {
        if p < m {
            out[at + p] += v;
        }
    }
    Some(())
}

/// The `n x n` grid of `domains`, evenly spaced, ends included, row by row.
fn grid(domains: [[f64; 2]; 2], n: usize) -> impl Iterator<Item = [f64; 2]> {
    let along = move |d: [f64; 2], k: usize| d[0] + (d[1] - d[0]) * k as f64 / (n - 1) as f64;
    (0..n).flat_map(move |i| (0..n).map(move |k| [along(domains[0], i), along(domains[1], k)]))
}

/// The bounds on the smallest worst-case error of `f`, and of `g` when `with_g`, by `approx`
/// over `domains`, the parameters within `bounds` (of `theta_f`, `theta_g`); None when the
/// approximator has more than [`MAX_UNITS`] units or a point has no regressor.
///
/// The weights are fitted on a `FIT_GRID x FIT_GRID` grid; each round then evaluates the fit
/// on an `EVAL_GRID x EVAL_GRID` grid, climbs from its worst points to the local maxima of
/// the error between the grid's points (halving steps down to 1e-6 of the domain), and adds
/// those points to the fitting set: an exchange in the manner of Remez's, so that a sharp `f`
/// bending between the coarse grid's points is fitted where it bends.
pub fn worst_case_fit(
    approx: &mut Approximator,
    plant: &Plant,
    domains: [[f64; 2]; 2],
    bounds: [[f64; 2]; 2],
    with_g: bool,
) -> Option<(WorstCase, Option<WorstCase>)> {
    let m = approx.units();
    if m == 0 || m > MAX_UNITS {
        return None;
    }
    let mut reg = approx.regressor();
    let mut fit_xi = Vec::with_capacity(FIT_GRID * FIT_GRID * m);
    let mut fit_points = Vec::with_capacity(FIT_GRID * FIT_GRID);
    for x in grid(domains, FIT_GRID) {
        regressor_into(approx, &mut reg, &x, m, &mut fit_xi)?;
        fit_points.push(x);
    }
    let n = (fit_points.len() + ROUNDS * (EXCHANGED + CLIMBS)) as f64;
    let passes = ((WORK / (n * (m * (m + 1) / 2) as f64)) as usize).clamp(3, PASSES);
    let mut one = |value: &dyn Fn(&[f64; 2]) -> f64, [lo, hi]: [f64; 2]| -> Option<WorstCase> {
        // The bounds of a group the law does not use are not validated: no box then.
        let bounds = if lo <= hi {
            [lo, hi]
        } else {
            [f64::NEG_INFINITY, f64::INFINITY]
        };
        let mut xi = fit_xi.clone();
        let mut y: Vec<f64> = fit_points.iter().map(value).collect();
        let scale = y.iter().fold(1.0, |a: f64, v| a.max(v.abs()));
        let mut found = WorstCase {
            lower: 0.0,
            upper: f64::INFINITY,
        };
        let mut row = Vec::with_capacity(m);
        let mut w: Vec<f64> = Vec::new();
        for _ in 0..ROUNDS {
            // New points join at the mean weight.
            let mean = if w.is_empty() {
                1.0
            } else {
                w.iter().sum::<f64>() / w.len() as f64
            };
            w.resize(y.len(), mean);
            let (theta, lower) = lawson_from(&xi, &y, m, bounds, passes, &mut w);
            let mut error = |x: &[f64; 2]| -> Option<f64> {
                row.clear();
                regressor_into(approx, &mut reg, x, m, &mut row)?;
                Some((value(x) - dot(&row, &theta)).abs())
            };
            let mut grid: Vec<(f64, [f64; 2])> = grid(domains, EVAL_GRID)
                .map(|x| error(&x).map(|e| (e, x)))
                .collect::<Option<_>>()?;
            let worst_first = |a: &(f64, [f64; 2]), b: &(f64, [f64; 2])| b.0.total_cmp(&a.0);
            let take = EXCHANGED.min(grid.len() - 1);
            grid.select_nth_unstable_by(take, worst_first);
            grid.truncate(take);
            grid.sort_unstable_by(worst_first);
            // Climb from the worst grid points to the error's local maxima between them.
            let steps = [0, 1].map(|j| (domains[j][1] - domains[j][0]) / (EVAL_GRID - 1) as f64);
            let mut climbed = Vec::with_capacity(CLIMBS);
            for &(e0, x0) in grid.iter().take(CLIMBS) {
                let (mut e, mut x, mut h) = (e0, x0, 0.5);
                while h > 1e-6 / (EVAL_GRID - 1) as f64 {
                    let mut better = false;
                    for (j, sign) in [(0, 1.0), (0, -1.0), (1, 1.0), (1, -1.0)] {
                        let mut c = x;
                        c[j] = (c[j] + sign * h * steps[j]).clamp(domains[j][0], domains[j][1]);
                        let ec = error(&c)?;
                        if ec > e {
                            (e, x, better) = (ec, c, true);
                        }
                    }
                    if !better {
                        h *= 0.5;
                    }
                }
                climbed.push((e, x));
            }
            let upper = climbed
                .iter()
                .chain(&grid)
                .fold(0.0, |a: f64, (e, _)| a.max(*e));
            found.lower = found.lower.max(lower);
            found.upper = found.upper.min(upper);
            // Close enough, or exact to round-off (a function in the basis).
            if found.upper - found.lower <= GAP * found.upper || found.upper <= 1e-9 * scale {
                break;
            }
            for (_, x) in climbed.iter().chain(&grid) {
                regressor_into(approx, &mut reg, x, m, &mut xi)?;
                y.push(value(x));
            }
        }
        found.upper = found.upper.max(found.lower);
        Some(found)
    };
    let f = one(&|x| plant.f(x), bounds[0])?;
    let g = if with_g {
        Some(one(&|x| plant.g(x), bounds[1])?)
    } else {
        None
    };
    Some((f, g))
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
    fn the_assumption_is_read_from_both_bounds() {
        let w = WorstCase {
            lower: 40.0,
            upper: 60.0,
        };
        assert_eq!(w.against(70.0), Assumption::Holds);
        assert_eq!(w.against(50.0), Assumption::NotShown);
        assert_eq!(w.against(30.0), Assumption::Fails);
        assert_eq!(
            both(Assumption::Holds, Assumption::Fails),
            Assumption::Fails
        );
    }
}
