//! `theta*`: the parameters with which the approximator comes closest to the true `f` (and
//! `g`) on the operating region, so that a run can report how far its `theta(t)` is from them.
//! The report's `theta*` (20), (39) minimises the largest error over the region; here it is the
//! least-squares fit on a dense grid of the region (the fuzzy inputs' domains), which can be
//! computed, and which a persistently exciting reference drives the adaptation towards. Like
//! the report's (22), (41), it lies within the projection bounds: the fit is the least-squares
//! solution constrained to them (coordinate descent on the normal equations from the clamped
//! unconstrained solution).

use super::approximator::Approximator;
use super::kept::Kept;
use super::plant::Plant;

/// Grid points per input of the fit.
pub const GRID: usize = 41;

/// Most units the fit is computed for (the normal equations are units x units).
pub const MAX_UNITS: usize = 256;

/// Sweeps of the bounded coordinate descent.
const SWEEPS: usize = 500;

/// A `theta*` of [`best_fit`], or none.
pub type ThetaStar = Option<[Vec<f64>; 2]>;

/// The `theta*` of the last 16 configurations, by what it depends on (the fit key: the plant,
/// the sets, the approximator, the law and the parameters' bounds). A re-run on the page, a
/// sweep or a tuning that changes only gains or the reference fits the same `theta*` every
/// time (about a twentieth of a bare run of Example 1).
static KEPT: Kept<ThetaStar> = Kept::new(16);

/// [`best_fit`] for a configuration whose `theta*` depends on `key` alone, from the kept
/// ones when it was computed before (an empty key is never kept).
pub fn best_fit_kept(
    key: &str,
    approx: &mut Approximator,
    plant: &Plant,
    domains: [[f64; 2]; 2],
    bounds: [[f64; 2]; 2],
) -> ThetaStar {
    if let Some(star) = KEPT.get(key) {
        return star;
    }
    let star = best_fit(approx, plant, domains, bounds);
    KEPT.keep(key, star.clone());
    star
}

/// `[theta_f*, theta_g*]` over the approximator's units in use, by least squares of `f` and `g`
/// on a `GRID x GRID` grid of `domains` within `bounds` (of `theta_f`, `theta_g`); None when
/// there are too many units or a point has no regressor (a normalised network far from every
/// unit).
pub fn best_fit(
    approx: &mut Approximator,
    plant: &Plant,
    domains: [[f64; 2]; 2],
    bounds: [[f64; 2]; 2],
) -> Option<[Vec<f64>; 2]> {
    let m = approx.units();
    if m == 0 || m > MAX_UNITS {
        return None;
    }
    let mut reg = approx.regressor();
    let mut a = vec![0.0; m * m];
    let mut b = [vec![0.0; m], vec![0.0; m]];
    let at = |d: [f64; 2], k: usize| d[0] + (d[1] - d[0]) * k as f64 / (GRID - 1) as f64;
    for i in 0..GRID {
        for k in 0..GRID {
            let x = [at(domains[0], i), at(domains[1], k)];
            approx.evaluate(&x, &mut reg).ok()?;
            let (f, g) = (plant.f(&x), plant.g(&x));
            let pairs = reg.pairs();
            for &(p, wp) in pairs {
                b[0][p] += wp * f;
                b[1][p] += wp * g;
                for &(q, wq) in pairs {
                    a[p * m + q] += wp * wq;
                }
            }
        }
    }
    // A small ridge keeps the solve defined where a unit barely reaches the grid.
    let ridge = 1e-10 * (0..m).map(|i| a[i * m + i]).sum::<f64>() / m as f64;
    for i in 0..m {
        a[i * m + i] += ridge.max(1e-300);
    }
    let l = cholesky(&a, m)?;
    let fit = |b: &[f64], [lo, hi]: [f64; 2]| {
        // The bounds of a group the law does not use are not validated: no box then.
        let (lo, hi) = if lo <= hi {
            (lo, hi)
        } else {
            (f64::NEG_INFINITY, f64::INFINITY)
        };
        let mut x: Vec<f64> = solve(&l, m, b)
            .into_iter()
            .map(|v| v.clamp(lo, hi))
            .collect();
        for _ in 0..SWEEPS {
            for i in 0..m {
                let r: f64 = (0..m)
                    .filter(|&j| j != i)
                    .map(|j| a[i * m + j] * x[j])
                    .sum();
                x[i] = ((b[i] - r) / a[i * m + i]).clamp(lo, hi);
            }
        }
        x
    };
    Some([fit(&b[0], bounds[0]), fit(&b[1], bounds[1])])
}

/// `x` with `a x = b` for the symmetric positive definite `m x m` matrix `a` (row major); None
/// when the factorisation fails.
pub(crate) fn solve_spd(a: &[f64], m: usize, b: &[f64]) -> Option<Vec<f64>> {
    cholesky(a, m).map(|l| solve(&l, m, b))
}

/// The lower Cholesky factor of the symmetric positive definite `m x m` matrix `a` (row major).
fn cholesky(a: &[f64], m: usize) -> Option<Vec<f64>> {
    let mut l = vec![0.0; m * m];
    for i in 0..m {
        for j in 0..=i {
            let s: f64 = (0..j).map(|k| l[i * m + k] * l[j * m + k]).sum();
            if i == j {
                let d = a[i * m + i] - s;
                if d.is_nan() || d <= 0.0 {
                    return None;
                }
                l[i * m + i] = d.sqrt();
            } else {
                l[i * m + j] = (a[i * m + j] - s) / l[j * m + j];
            }
        }
    }
    Some(l)
}

/// `x` with `L L^T x = b`.
fn solve(l: &[f64], m: usize, b: &[f64]) -> Vec<f64> {
    let mut y = vec![0.0; m];
    for i in 0..m {
        let s: f64 = (0..i).map(|k| l[i * m + k] * y[k]).sum();
        y[i] = (b[i] - s) / l[i * m + i];
    }
    let mut x = vec![0.0; m];
    for i in (0..m).rev() {
        let s: f64 = (i + 1..m).map(|k| l[k * m + i] * x[k]).sum();
        x[i] = (y[i] - s) / l[i * m + i];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fuzzy::FuzzySystem;
    use crate::tracking::plant::ElectricDrive;

    #[test]
    fn a_function_in_the_basis_is_recovered() {
        // f = theta^T xi exactly: the fit returns theta.
        let partitions = crate::fuzzy::example_partitions();
        let theta: Vec<f64> = (0..12).map(|i| (i as f64 - 5.5) * 7.0).collect();
        let plant = Plant::FuzzyBasis(crate::tracking::plant::FuzzyBasis::new(
            &partitions,
            theta.clone(),
            100.0,
        ));
        let mut approx = Approximator::Fuzzy(FuzzySystem::new(partitions));
        let wide = [[-1e3, 1e3], [1.0, 1e3]];
        let [tf, tg] = best_fit(&mut approx, &plant, [[-2.0, 2.0], [-30.0, 30.0]], wide).unwrap();
        for (a, b) in tf.iter().zip(&theta) {
            assert!((a - b).abs() < 1e-6, "{a} vs {b}");
        }
        assert!(
            tg.iter().all(|g| (g - 100.0).abs() < 1e-6),
            "g = 100 is constant: {tg:?}"
        );
    }

    #[test]
    fn the_drive_fit_follows_its_friction_curve() {
        let plant = Plant::ElectricDrive(ElectricDrive::new(0.1, 10.0));
        let mut approx = Approximator::Fuzzy(FuzzySystem::new(crate::fuzzy::example_partitions()));
        let bounds = [[-200.0, 200.0], [50.0, 150.0]];
        let [tf, tg] = best_fit(&mut approx, &plant, [[-2.0, 2.0], [-30.0, 30.0]], bounds).unwrap();
        // f = -50 atan(5 x') is odd in x' and does not depend on x: rule (N, LN) mirrors (P, LP)
        // and is the same for N and P.
        assert!(
            (tf[0] + tf[11]).abs() < 1e-6 && (tf[0] - tf[6]).abs() < 1e-6,
            "{tf:?}"
        );
        assert!(
            tf[0] > 70.0 && tf[0] < 80.0,
            "near +78.5 at large negative x': {}",
            tf[0]
        );
        assert!(tg.iter().all(|g| (g - 100.0).abs() < 1e-6));
        // Tight bounds hold the fit inside them, at the best point there.
        let tight = [[-10.0, 10.0], [50.0, 150.0]];
        let [tf, _] = best_fit(&mut approx, &plant, [[-2.0, 2.0], [-30.0, 30.0]], tight).unwrap();
        assert!(tf.iter().all(|t| t.abs() <= 10.0));
        assert!(
            (tf[0] - 10.0).abs() < 1e-9 && (tf[11] + 10.0).abs() < 1e-9,
            "{tf:?}"
        );
    }
}
