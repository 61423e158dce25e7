//! The tracking run's step error, measured on what the page plots (issue 27, item 2): the
//! tracking error `e = x - x_d` and the control `u`, each against the largest value it has
//! reached, so that a tolerance `rtol` means `e(t)` within about `rtol max |e|` and `u(t)`
//! within about `rtol max |u|`. The rate `e'` is measured against its own peak only where
//! `u` does not follow `sigma` (held, saturated): there nothing else carries `sigma`'s
//! error. Elsewhere `u`'s measure holds `sigma`'s error at the scale it is plotted by; `e'`
//! against its own peak asked about a third more steps for no plotted accuracy (Example 1
//! 8,695 steps against 5,800, with `e` and `u` both within 4e-4 of their peak either way).
//!
//! The method integrates `z = [e, e', r_1, r_2, theta.., energy]` (`adaptive::rhs_tracking`),
//! so its error estimate falls on `e` and `e'` directly; the control's follows from them:
//!
//! ```text
//! err_u = (lambda / g) err_sigma,   err_sigma = err_e' + s_1 err_e
//! ```
//!
//! with `lambda` the gain of the sigma mode (`e'' = ... - lambda sigma`, the closed form of
//! `Controller::sigma_gain`) and `g` the plant's gain, so that `lambda / g` is `-du/dsigma`:
//! zero when `u` does not follow the state within a step (held, saturated, from the
//! estimator's held reading). Where the best fit `theta*` is known, the parameters' distance
//! to it, `p = ||theta - theta*||` (the trace's `param_error`), is measured too, against its
//! own value: `err_p = |(theta - theta*) . err_theta| / p` (a small difference of large
//! parameters, it was 5 % off at the end of Theorem 1(ii)'s run under the parameters' own
//! measure). The reference model's states, the parameters and the energy keep the textbook
//! measure ([`Rms`](crate::integrator::Rms)); the step's error is the largest of the plotted
//! ratios and that root mean square, so no plotted quantity is averaged away among the
//! parameters.

use crate::integrator::error_norm::sum_of_squares;
use crate::integrator::{ErrorNorm, Tolerances};

/// The measure, with the running peaks it scales by.
#[derive(Clone, Debug, Default, PartialEq)]
pub(super) struct TrackingErrorNorm {
    /// `lambda / g`, the control's change per unit `sigma`, at the step's start.
    pub(super) du_dsigma: f64,
    /// The surface's `s_1` (`sigma = e' + s_1 e`).
    pub(super) s1: f64,
    /// `max |e|`, `max |e'|` and `max |u|` so far.
    peak_e: f64,
    peak_e_dot: f64,
    peak_u: f64,
}

/// The measure of one step: the run's [`TrackingErrorNorm`] and the best fit `theta*` it
/// compares the parameters with, borrowed from the run for the step, by blocks of consecutive
/// parameters (the index in the state of a block's first, and the block's `theta*_i`; no
/// block, or empty ones, when it is not known).
pub(super) struct StepMeasure<'a> {
    pub(super) run: &'a TrackingErrorNorm,
    pub(super) star: [(usize, &'a [f64]); 2],
}

impl<'a> StepMeasure<'a> {
    /// `run`'s measure with no best fit.
    pub(super) fn without_star(run: &'a TrackingErrorNorm) -> Self {
        Self {
            run,
            star: [(0, &[]), (0, &[])],
        }
    }
}

impl TrackingErrorNorm {
    /// A measure for the surface coefficient `s1`.
    #[cfg(test)]
    pub(super) fn new(s1: f64) -> Self {
        Self {
            s1,
            ..Self::default()
        }
    }

    /// Takes in the tracking error `e`, its rate `e_dot` and the control `u` of an instant
    /// the run has reached.
    pub(super) fn reach(&mut self, e: f64, e_dot: f64, u: f64) {
        if e.is_finite() && e_dot.is_finite() {
            self.peak_e = self.peak_e.max(e.abs());
            self.peak_e_dot = self.peak_e_dot.max(e_dot.abs());
        }
        if u.is_finite() {
            self.peak_u = self.peak_u.max(u.abs());
        }
    }
}

/// `|err| / (atol + rtol max(|a|, |b|, peak))`.
fn ratio(tol: &Tolerances, err: f64, a: f64, b: f64, peak: f64) -> f64 {
    err.abs() / (tol.atol + tol.rtol * a.abs().max(b.abs()).max(peak))
}

impl ErrorNorm for StepMeasure<'_> {
    fn norm(&mut self, tol: &Tolerances, y: &[f64], y_new: &[f64], err: &[f64]) -> f64 {
        let run = self.run;
        let (err_e, err_e_dot) = (err[0], err[1]);
        let err_u = run.du_dsigma * (err_e_dot + run.s1 * err_e);
        let e = ratio(tol, err_e, y[0], y_new[0], run.peak_e);
        let e_dot = ratio(tol, err_e_dot, y[1], y_new[1], run.peak_e_dot);
        // The control's own scale is its peak alone: u is not a state, its values at the
        // step's ends are not at hand.
        let u = ratio(tol, err_u, 0.0, 0.0, run.peak_u);
        let p = self.param_ratio(tol, y, y_new, err);
        let rest = sum_of_squares(tol, &y[2..], &y_new[2..], &err[2..]);
        let rms = (rest / (y.len() - 2).max(1) as f64).sqrt();
        // e' on its own only where u does not carry sigma.
        let e_dot = if run.du_dsigma == 0.0 { e_dot } else { 0.0 };
        e.max(e_dot).max(u).max(p).max(rms)
    }
}

impl StepMeasure<'_> {
    /// The error of `||theta - theta*||` against its value (zero without `theta*`).
    fn param_ratio(&self, tol: &Tolerances, y: &[f64], y_new: &[f64], err: &[f64]) -> f64 {
        let (mut d0, mut d1, mut dot) = (0.0, 0.0, 0.0);
        for &(at, star) in &self.star {
            let range = at..at + star.len();
            let (y, y_new, err) = (&y[range.clone()], &y_new[range.clone()], &err[range]);
            for (((&s, &y), &y_new), &err) in star.iter().zip(y).zip(y_new).zip(err) {
                let (a, b) = (y - s, y_new - s);
                d0 += a * a;
                d1 += b * b;
                dot += b * err;
            }
        }
        if d1 == 0.0 {
            return 0.0;
        }
        let err_p = dot.abs() / d1.sqrt();
        err_p / (tol.atol + tol.rtol * d0.sqrt().max(d1.sqrt()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // An absolute part too small to move the ratios.
    const TOL: Tolerances = Tolerances {
        rtol: 1e-3,
        atol: 1e-30,
    };

    #[test]
    fn the_tracking_error_is_measured_against_its_own_peak_not_the_reference() {
        let mut n = TrackingErrorNorm::new(10.0);
        n.reach(1e-2, 0.0, 0.0);
        // e within 1e-3 of its 1e-2 peak: a whole tolerance, however large x_d (r_1) is.
        let z = [0.0, 0.0, 100.0, 0.0];
        let r = StepMeasure::without_star(&n).norm(&TOL, &z, &z, &[1e-5, 0.0, 0.0, 0.0]);
        assert!((r - 1.0).abs() < 1e-9, "{r}");
        // The reference model's own error is relative to its own size: 1e-1 on 100 is a
        // tolerance, in the mean square over r_1 and r_2.
        let r = StepMeasure::without_star(&n).norm(&TOL, &z, &z, &[0.0, 0.0, 1e-1, 0.0]);
        assert!((r - 0.5f64.sqrt()).abs() < 1e-9, "{r}");
    }

    #[test]
    fn the_control_weighs_the_sigma_error_by_lambda_over_g() {
        let mut n = TrackingErrorNorm::new(10.0);
        n.du_dsigma = 40.0;
        n.reach(0.0, 0.0, 2.0);
        // err_sigma = 1e-6 + 10 * 0 = 1e-6: err_u = 4e-5 against 1e-3 * 2, 0.02 (e' is 1e-3
        // of its own scale) ...
        let y = [0.0, 1.0, 0.0, 0.0];
        let r = StepMeasure::without_star(&n).norm(&TOL, &y, &y, &[0.0, 1e-6, 0.0, 0.0]);
        assert!((r - 0.02).abs() < 1e-12, "{r}");
        // ... and 5e-5 on e' is 2e-3 on u: twice the tolerance.
        let r = StepMeasure::without_star(&n).norm(&TOL, &y, &y, &[0.0, 5e-5, 0.0, 0.0]);
        assert!((r - 1.0).abs() < 1e-9, "{r}");
    }

    #[test]
    fn the_rate_is_measured_on_its_own_only_where_the_control_does_not_follow_sigma() {
        let mut n = TrackingErrorNorm::new(10.0);
        n.du_dsigma = 40.0;
        n.reach(0.0, 1.0, 2.0);
        let y = [0.0, 1.0, 0.0, 0.0];
        // 2e-3 on e' (two tolerances of its peak 1) is 8e-2 on u: u's 40 tolerances rule.
        let r = StepMeasure::without_star(&n).norm(&TOL, &y, &y, &[0.0, 2e-3, 0.0, 0.0]);
        assert!((r - 40.0).abs() < 1e-9, "{r}");
        // 2e-5 on e' is 8e-4 on u, 0.4 of a tolerance, though 2e-5 of e''s own peak is not
        // measured: the plotted u decides.
        let r = StepMeasure::without_star(&n).norm(&TOL, &y, &y, &[0.0, 2e-5, 0.0, 0.0]);
        assert!((r - 0.4).abs() < 1e-9, "{r}");
        // Held or saturated, u does not move with sigma: e' is measured against its peak.
        n.du_dsigma = 0.0;
        let r = StepMeasure::without_star(&n).norm(&TOL, &y, &y, &[0.0, 2e-3, 0.0, 0.0]);
        assert!((r - 2.0).abs() < 1e-9, "{r}");
    }

    #[test]
    fn the_distance_to_the_best_fit_is_measured_against_itself() {
        let mut n = TrackingErrorNorm::new(1.0);
        n.reach(1.0, 1.0, 1.0);
        let star = [100.0, 100.0];
        let mut with_star = StepMeasure {
            run: &n,
            star: [(4, &star), (0, &[])],
        };
        // theta = (103, 104): p = 5; an error of (3e-3, 4e-3) along theta - theta* moves p
        // by 5e-3, a tolerance of it, though only 4e-5 of the parameters themselves.
        let y = [0.0, 0.0, 0.0, 0.0, 103.0, 104.0];
        let r = with_star.norm(&TOL, &y, &y, &[0.0, 0.0, 0.0, 0.0, 3e-3, 4e-3]);
        assert!((r - 1.0).abs() < 1e-9, "{r}");
        // Across it, p does not move.
        let r = with_star.norm(&TOL, &y, &y, &[0.0, 0.0, 0.0, 0.0, 4e-3, -3e-3]);
        assert!(r < 0.1, "{r}");
    }

    #[test]
    fn the_parameters_keep_the_textbook_measure_and_a_plotted_ratio_is_not_averaged_away() {
        let mut n = TrackingErrorNorm::new(1.0);
        n.reach(1.0, 1.0, 1.0);
        let mut y = vec![0.0; 4 + 96];
        y[4..].fill(1.0);
        let mut err = vec![0.0; 100];
        // A whole tolerance on e among 100 components: still 1.
        err[0] = 1e-3;
        assert!((StepMeasure::without_star(&n).norm(&TOL, &y, &y, &err) - 1.0).abs() < 1e-9);
        // Every parameter a tolerance off: the mean square over the 98 others is about 1.
        err[0] = 0.0;
        err[4..].fill(1e-3);
        let r = StepMeasure::without_star(&n).norm(&TOL, &y, &y, &err);
        assert!((r - (96.0f64 / 98.0).sqrt()).abs() < 1e-9, "{r}");
    }
}
