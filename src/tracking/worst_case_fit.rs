//! The smallest worst-case error of the approximator over the operating region: the report's
//! `theta*` of (20) minimises `sup |f - theta^T xi|`, and assumption (21) asks that this
//! minimum lie within `d_f` (and (40) within `d_g` for `g`). Bounds (31) and (49) hold only
//! when it does.
//!
//! The discrete Chebyshev problem `min_theta max_p |f_p - theta^T xi_p|` on a coarse grid is
//! solved by Lawson's algorithm ([`super::lawson`]), whose every pass bounds the minimum from
//! below and gives parameters whose error, evaluated here on a finer grid with an exchange of
//! the worst points, bounds it from above.
//!
//! The summary reports the upper one as `best_fit_max_error`, and assumption (21) as holding
//! when it is within `d_f`, failing when even the lower one exceeds `d_f`, and not shown when
//! `d_f` lies between the two.

use serde::Serialize;

use super::approximator::Approximator;
use super::lawson::{dot, lawson_from, SparseRows, GAP};
use super::plant::Plant;

/// Points per input of the grid the weights are fitted on.
pub const FIT_GRID: usize = 41;
/// Points per input of the grid the worst-case error is evaluated on.
pub const EVAL_GRID: usize = 201;
/// Most units the fit is computed for (its regressors are stored densely).
pub const MAX_UNITS: usize = 64;
/// Most Lawson passes.
const PASSES: usize = 30;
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

/// Most stored entries of the evaluation grid's regressors (16 bytes each): beyond them
/// (a large dense network) each round evaluates them afresh.
pub(crate) const EVAL_ENTRIES: usize = 1 << 20;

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
    fit_keeping(approx, plant, domains, bounds, with_g, EVAL_ENTRIES)
}

/// [`worst_case_fit`], keeping the evaluation grid's regressors when they have at most
/// `eval_entries` non-zero entries.
pub(crate) fn fit_keeping(
    approx: &mut Approximator,
    plant: &Plant,
    domains: [[f64; 2]; 2],
    bounds: [[f64; 2]; 2],
    with_g: bool,
    eval_entries: usize,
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
    // The evaluation grid's regressors, the same in every round and for f and g: kept, when
    // they are few enough.
    let eval_points: Vec<[f64; 2]> = grid(domains, EVAL_GRID).collect();
    let mut eval_rows = Some(SparseRows::new());
    let mut row = Vec::with_capacity(m);
    for x in &eval_points {
        let Some(rows) = eval_rows.as_mut() else {
            break;
        };
        row.clear();
        regressor_into(approx, &mut reg, x, m, &mut row)?;
        rows.push(&row);
        if rows.entries() > eval_entries {
            eval_rows = None;
        }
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
        let eval_y: Vec<f64> = match eval_rows {
            Some(_) => eval_points.iter().map(value).collect(),
            None => Vec::new(),
        };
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
            let mut grid: Vec<(f64, [f64; 2])> = match &eval_rows {
                Some(rows) => eval_points
                    .iter()
                    .zip(&eval_y)
                    .enumerate()
                    .map(|(p, (x, y))| ((y - rows.dot(p, &theta)).abs(), *x))
                    .collect(),
                None => eval_points
                    .iter()
                    .map(|x| error(x).map(|e| (e, *x)))
                    .collect::<Option<_>>()?,
            };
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
