//! Summary metrics of a tracking run, accumulated step by step.

use serde::Serialize;

use crate::outcome::Outcome;

/// The state of the closed loop at one instant, as the summary and the trace see it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// `x`.
    pub x: f64,
    /// `x'`.
    pub x_dot: f64,
    /// `x_d`.
    pub x_d: f64,
    /// `e = x - x_d`.
    pub e: f64,
    /// `sigma = s e` as the law sees it: of the estimate (`sigma_hat`) when only the
    /// position is measured.
    pub sigma: f64,
    /// `sigma = s e` of the true state, about which Theorems 1 and 2 bound.
    pub sigma_true: f64,
    /// Control applied, after the actuator limit.
    pub u: f64,
    /// Robust gain `k_s` in use.
    pub k_s: f64,
    /// Disturbance `eta`.
    pub eta: f64,
    /// The law's command before the actuator limit.
    pub u_cmd: f64,
    /// The law's value of `g` (known, or `theta_g^T xi`).
    pub g_hat: f64,
}

/// The summary a run reports: one JSON object on the CLI, a JS object from the wasm API.
///
/// Maxima and the control energy use every integration step; `rms_e` and the envelope
/// statistics use the recorded samples (every `record_every` steps), as the trace shows them.
///
/// A metric the run did not reach is null, never a made-up zero: `max_abs_e_after_0_5s` of a
/// run that stopped before 0.5 s, the final parameters of a run whose state is not finite.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrackingSummary {
    /// How the run ended (or `running`).
    pub outcome: Outcome,
    /// `max |e|` over the run, rad.
    pub max_abs_e: f64,
    /// `max |e|` for `t >= 0.5 s`, after the first reference level, rad; null when the run
    /// did not reach 0.5 s.
    pub max_abs_e_after_0_5s: Option<f64>,
    /// Root mean square of `e` over the recorded samples, rad; null before the first.
    pub rms_e: Option<f64>,
    /// `max |u|` of the applied control.
    pub max_abs_u: f64,
    /// `integral of u^2 dt`.
    pub control_energy: f64,
    /// `max |sigma|`.
    pub max_abs_sigma: f64,
    /// Recorded samples with `sigma^2` above the Theorem 1/2 bound (31)/(49); null before the
    /// first, and for the ideal law (17) with the other envelope statistics: the Theorems bound
    /// controllers I and II, and with no epsilon the ideal law's bound is its own exact
    /// solution `sigma_0^2 e^(-2 mu t)`, which round-off alone crosses (876 rows of example1).
    pub envelope_violations: Option<usize>,
    /// Smallest `bound - sigma^2` over the recorded samples (negative when violated); null
    /// before the first.
    pub envelope_min_margin: Option<f64>,
    /// Largest `sigma^2 / bound` over the recorded samples: how close the run comes to the
    /// Theorem envelope (1 touches it); null before the first.
    pub envelope_peak_ratio: Option<f64>,
    /// Largest robust gain `k_s` of (33)/(50) over the run (0 for the ideal law).
    pub max_k_s: f64,
    /// Largest `|lambda| dt` of the loop's stiff sigma mode over the fixed steps, against
    /// RK4's stability limit 2.785 (`lambda`: `mu + k_s` for controller I, `g (mu / g_lower +
    /// k_s)` for controller II); null under the error-controlled integrator or in sampled
    /// mode, where the fixed step does not set it.
    pub max_lambda_dt: Option<f64>,
    /// Final `theta_f` (null for the ideal law, or when a component is not finite).
    pub theta_f_final: Option<Vec<f64>>,
    /// Final `theta_g` (null unless controller II, or when a component is not finite).
    pub theta_g_final: Option<Vec<f64>>,
    /// The integrator that ran: `rk4`, `rosenbrock`, or `dormand_prince` (also where
    /// `rosenbrock` was asked for a loop whose `u` is held between samples or readings: it
    /// has no stiff sigma mode there).
    pub integrator: crate::integrator::Method,
    /// Integration steps taken (accepted, under the error-controlled method).
    pub steps: u64,
    /// Steps the error control rejected and redid shorter (0 under fixed-step RK4).
    pub rejected_steps: u64,
    /// The smallest step taken, s (`dt` under RK4; a step cut short by a breakpoint is not
    /// counted; null before the first).
    pub smallest_step_s: Option<f64>,
    /// Simulated time reached, s.
    pub sim_time_s: f64,
    /// Units of a self-organising network at the end (null for the other approximators).
    pub units_final: Option<usize>,
    /// `||theta(0) - theta*||`, with `theta*` the least-squares best fit of `f` (and `g`) on the
    /// operating region (null for the ideal law or when it is not computed).
    pub param_error_initial: Option<f64>,
    /// `||theta - theta*||` at the end (the best fit over the units then in use).
    pub param_error_final: Option<f64>,
    /// Largest `|x'_hat - x'|` of the estimator from `measurement.settle_time` on (null when
    /// the controllers see the state).
    pub max_abs_estimation_error: Option<f64>,
    /// The best fit's worst-case error `max |f - theta^T xi|` over the operating region (the
    /// fuzzy inputs' domains, on a 401 x 401 grid) of the parameters Lawson's algorithm finds
    /// (see [`crate::tracking::worst_case_fit`]): the `d_f` that (21) needs at least; null for
    /// the ideal law, a network of more than 64 units, and a growing network before its end.
    pub best_fit_max_error: Option<f64>,
    /// A lower bound of the same: no parameters within the bounds do better.
    pub best_fit_max_error_lower: Option<f64>,
    /// The same for `g` against `d_g` of (40) (controller II only).
    pub best_fit_max_error_g: Option<f64>,
    /// Assumption (21) (and (40) under controller II): `holds` when the best fit is within
    /// `d_f` (`d_g`), `fails` when even the lower bound exceeds it, so that the bound (31)/(49)
    /// is not guaranteed, `not_shown` between; null with `best_fit_max_error`.
    pub assumption_21: Option<crate::tracking::worst_case_fit::Assumption>,
    /// True while the best fit's keys above are null because the fit is still to be computed
    /// (put off by [`crate::tracking::defer_fits`], as the page does, until
    /// [`crate::lab::Lab::complete`]); false once they are known or do not apply.
    pub best_fit_pending: bool,
    /// RMS of the final `theta_f^T xi - f` over the recorded states (null before the end).
    pub learned_f_rms_error: Option<f64>,
    /// RMS of `f` over the same states.
    pub f_rms_visited: Option<f64>,
    /// Time at which the run diverged, s; null when it did not.
    pub diverged_at_s: Option<f64>,
    /// What diverged (`x`, `x'`, `regressor`, ...); null when the run did not diverge.
    pub diverged_variable: Option<String>,
}

/// Running maxima and sums behind [`TrackingSummary`].
#[derive(Clone, Debug)]
pub struct Metrics {
    max_abs_e: f64,
    max_abs_e_after: f64,
    /// True once a step at or after [`SETTLE_TIME`] was taken.
    settled: bool,
    sum_e2: f64,
    recorded: usize,
    max_abs_u: f64,
    energy: f64,
    max_abs_sigma: f64,
    violations: usize,
    min_margin: f64,
    peak_ratio: f64,
    max_k_s: f64,
}

impl Default for Metrics {
    fn default() -> Self {
        Self {
            max_abs_e: 0.0,
            max_abs_e_after: 0.0,
            settled: false,
            sum_e2: 0.0,
            recorded: 0,
            max_abs_u: 0.0,
            energy: 0.0,
            max_abs_sigma: 0.0,
            violations: 0,
            min_margin: f64::INFINITY,
            peak_ratio: 0.0,
            max_k_s: 0.0,
        }
    }
}

/// Start of the window of `max_abs_e_after_0_5s`, s.
pub const SETTLE_TIME: f64 = 0.5;

impl Metrics {
    /// Accounts for one integration step that starts at sample `s` and lasts `dt`, its
    /// energy by the left rectangle rule (the integrators add theirs by
    /// [`Metrics::add_energy`]).
    #[inline]
    pub fn on_step(&mut self, s: &Sample, dt: f64) {
        self.on_step_maxima(s);
        self.energy += s.u * s.u * dt;
    }

    /// Adds `amount` to the control energy `int u^2 dt`.
    pub fn add_energy(&mut self, amount: f64) {
        self.energy += amount;
    }

    /// Accounts for the maxima of one sample (the error-controlled integration reads them at
    /// the steps' ends as well as at the rows).
    pub fn on_step_maxima(&mut self, s: &Sample) {
        let ae = s.e.abs();
        self.max_abs_e = self.max_abs_e.max(ae);
        if s.t >= SETTLE_TIME - 1e-12 {
            self.max_abs_e_after = self.max_abs_e_after.max(ae);
            self.settled = true;
        }
        self.max_abs_u = self.max_abs_u.max(s.u.abs());
        self.max_abs_sigma = self.max_abs_sigma.max(s.sigma.abs());
        self.max_k_s = self.max_k_s.max(s.k_s);
    }

    /// Accounts for one recorded sample, with the Theorem bound on `sigma^2` at that time.
    pub fn on_record(&mut self, s: &Sample, bound: f64) {
        self.sum_e2 += s.e * s.e;
        self.recorded += 1;
        let margin = bound - s.sigma * s.sigma;
        if margin < 0.0 {
            self.violations += 1;
        }
        self.min_margin = self.min_margin.min(margin);
        self.peak_ratio = self.peak_ratio.max(s.sigma * s.sigma / bound);
    }

    /// Number of recorded samples so far.
    pub fn recorded(&self) -> usize {
        self.recorded
    }

    /// The summary fields that come from the metrics; the caller fills in the rest.
    pub fn summary(&self) -> TrackingSummary {
        let any = self.recorded > 0;
        TrackingSummary {
            outcome: Outcome::Running,
            max_abs_e: self.max_abs_e,
            max_abs_e_after_0_5s: self.settled.then_some(self.max_abs_e_after),
            rms_e: any.then(|| (self.sum_e2 / self.recorded as f64).sqrt()),
            max_abs_u: self.max_abs_u,
            control_energy: self.energy,
            max_abs_sigma: self.max_abs_sigma,
            envelope_violations: any.then_some(self.violations),
            envelope_min_margin: any.then_some(self.min_margin),
            envelope_peak_ratio: any.then_some(self.peak_ratio),
            max_k_s: self.max_k_s,
            max_lambda_dt: None,
            theta_f_final: None,
            theta_g_final: None,
            integrator: crate::integrator::Method::Rk4,
            steps: 0,
            rejected_steps: 0,
            smallest_step_s: None,
            sim_time_s: 0.0,
            units_final: None,
            param_error_initial: None,
            param_error_final: None,
            max_abs_estimation_error: None,
            best_fit_max_error: None,
            best_fit_max_error_lower: None,
            best_fit_max_error_g: None,
            assumption_21: None,
            best_fit_pending: false,
            learned_f_rms_error: None,
            f_rms_visited: None,
            diverged_at_s: None,
            diverged_variable: None,
        }
    }
}

/// The Theorem 1/2 bound (31)/(49): `sigma^2(t) <= e^(-2 mu t) sigma^2(0) + eps/mu`.
#[inline]
pub fn theorem_bound(t: f64, mu: f64, sigma0: f64, eps: f64) -> f64 {
    libm::exp(-2.0 * mu * t) * sigma0 * sigma0 + eps / mu
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bound_values() {
        assert!((theorem_bound(0.0, 250.0, 0.3, 100.0) - (0.09 + 0.4)).abs() < 1e-15);
        assert!((theorem_bound(1.0, 250.0, 0.3, 100.0) - 0.4).abs() < 1e-15);
    }

    #[test]
    fn accumulates() {
        let mut m = Metrics::default();
        let empty = m.summary();
        assert_eq!(
            empty.max_abs_e_after_0_5s, None,
            "not reached is null, never 0"
        );
        assert_eq!(empty.rms_e, None);
        assert_eq!(empty.envelope_min_margin, None);
        let s = |t: f64, e: f64, u: f64| Sample {
            t,
            e,
            u,
            sigma: 2.0 * e,
            ..Sample::default()
        };
        m.on_step(&s(0.0, 0.3, 2.0), 0.1);
        m.on_step(&s(0.6, -0.1, -1.0), 0.1);
        m.on_record(&s(0.0, 0.3, 2.0), 1.0);
        m.on_record(&s(0.6, -0.1, -1.0), 0.01);
        let r = m.summary();
        assert_eq!(r.max_abs_e, 0.3);
        assert_eq!(r.max_abs_e_after_0_5s, Some(0.1));
        assert!((r.control_energy - 0.5).abs() < 1e-15);
        assert!((r.rms_e.unwrap() - (0.05f64).sqrt()).abs() < 1e-15);
        assert_eq!(r.envelope_violations, Some(1));
        assert!((r.envelope_min_margin.unwrap() - (0.01 - 0.04)).abs() < 1e-15);
        // sigma^2 / bound: 0.36 / 1 and 0.04 / 0.01.
        assert!((r.envelope_peak_ratio.unwrap() - 4.0).abs() < 1e-12);
    }
}
