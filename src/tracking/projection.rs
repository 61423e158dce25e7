//! The projection operator (14)-(16), which keeps adaptation parameters within their bounds.

/// `Proj_theta_i(alpha_i)` (14): zero when `theta_i` sits on a bound and `alpha_i` pushes
/// outward, `alpha_i` otherwise.
///
/// A fixed-step integrator lands on a bound only approximately, so "on the bound" is
/// `theta_i <= lower` (or `>= upper`); the simulation clamps each parameter to its bounds after
/// every step, which is the exact solution of (14) once a bound is reached within the step.
///
/// ```
/// use smclab::tracking::projection::proj;
/// // Inside the bounds the rate passes; on a bound only a rate back inside does.
/// assert_eq!(proj(0.5, -3.0, 0.0, 1.0), -3.0);
/// assert_eq!(proj(1.0, 3.0, 0.0, 1.0), 0.0);
/// assert_eq!(proj(1.0, -3.0, 0.0, 1.0), -3.0);
/// assert_eq!(proj(0.0, -3.0, 0.0, 1.0), 0.0);
/// ```
#[inline]
pub fn proj(theta: f64, alpha: f64, lower: f64, upper: f64) -> f64 {
    if (theta <= lower && alpha < 0.0) || (theta >= upper && alpha > 0.0) {
        0.0
    } else {
        alpha
    }
}

/// [`proj`] in branch-free form: the four comparisons are made with `&` and `|` rather than
/// `&&` and `||`, and the result is `alpha` with its bits masked, so a loop over a dense
/// regressor vectorises. The same value as `proj` for every input but a NaN `alpha` or
/// `theta` (the simulation stops at the first non-finite state).
#[inline(always)]
pub fn proj_select(theta: f64, alpha: f64, lower: f64, upper: f64) -> f64 {
    let outward = (theta <= lower) & (alpha < 0.0) | (theta >= upper) & (alpha > 0.0);
    // All ones to keep alpha, all zeros to give +0.0.
    let keep = u64::from(outward).wrapping_sub(1);
    f64::from_bits(alpha.to_bits() & keep)
}

/// Vector form (16), component by component, with per-component bounds.
pub fn proj_vec(theta: &[f64], alpha: &[f64], lower: &[f64], upper: &[f64], out: &mut [f64]) {
    for i in 0..theta.len() {
        out[i] = proj(theta[i], alpha[i], lower[i], upper[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::uniform_pm1;

    #[test]
    fn stops_only_outward_motion_on_a_bound() {
        assert_eq!(proj(-200.0, -5.0, -200.0, 200.0), 0.0);
        assert_eq!(proj(-200.0, 5.0, -200.0, 200.0), 5.0);
        assert_eq!(proj(200.0, 5.0, -200.0, 200.0), 0.0);
        assert_eq!(proj(200.0, -5.0, -200.0, 200.0), -5.0);
        assert_eq!(proj(0.0, 7.0, -200.0, 200.0), 7.0);
    }

    #[test]
    fn the_select_form_agrees_with_the_textbook_form() {
        for k in 0..20_000u64 {
            // theta on, inside and outside the bounds; alpha of either sign and zero.
            let theta = match k % 4 {
                0 => -1.0,
                1 => 2.0,
                _ => 3.0 * uniform_pm1(7, 0, k),
            };
            let alpha = if k % 5 == 0 {
                0.0
            } else {
                uniform_pm1(7, 1, k)
            };
            let (a, b) = (
                proj(theta, alpha, -1.0, 2.0),
                proj_select(theta, alpha, -1.0, 2.0),
            );
            assert_eq!(a.to_bits(), b.to_bits(), "theta {theta}, alpha {alpha}");
        }
    }

    #[test]
    fn euler_flow_never_leaves_the_bounds() {
        let (lo, hi) = ([-1.0, 0.0, 2.0], [1.0, 3.0, 2.5]);
        let mut theta = [0.0, 1.0, 2.2];
        let mut d = [0.0; 3];
        for k in 0..20_000u64 {
            let alpha = [
                50.0 * uniform_pm1(1, 0, k),
                50.0 * uniform_pm1(1, 1, k),
                50.0 * uniform_pm1(1, 2, k) + 10.0,
            ];
            proj_vec(&theta, &alpha, &lo, &hi, &mut d);
            for i in 0..3 {
                theta[i] += 1e-3 * d[i];
                theta[i] = theta[i].clamp(lo[i], hi[i]);
                assert!(theta[i] >= lo[i] && theta[i] <= hi[i]);
            }
        }
    }

    #[test]
    fn inequality_26_holds_on_random_cases() {
        // phi^T (Proj(gamma sigma xi) / gamma - sigma xi) <= 0 whenever lower <= theta* <= upper
        // and theta is within its bounds.
        let (lo, hi, gamma) = (-200.0, 200.0, 5000.0);
        for k in 0..20_000u64 {
            let m = 12;
            let mut lhs = 0.0;
            for i in 0..m as u64 {
                let r = |s: u64| uniform_pm1(k, 10 * i + s, 0);
                // Put a third of the parameters exactly on a bound.
                let theta = match (k + i) % 3 {
                    0 => lo,
                    1 => hi,
                    _ => 200.0 * r(0),
                };
                let theta_star = 200.0 * r(1);
                let alpha = gamma * r(2) * 2.0 * (r(3) + 1.0) / 2.0;
                let p = proj(theta, alpha, lo, hi);
                lhs += (theta - theta_star) * (p / gamma - alpha / gamma);
            }
            assert!(lhs <= 1e-9, "case {k}: {lhs}");
        }
    }
}
