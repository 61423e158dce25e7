//! What a running tracking simulation shows: its time, state, parameters, trace, outcome and
//! summary metrics.

use super::{Divergence, TrackingSim, THETA};
use crate::outcome::Outcome;
use crate::trace::Trace;
use crate::tracking::controller::Controller;
use crate::tracking::plant::Plant;
use crate::tracking::summary::{Sample, TrackingSummary};

impl TrackingSim {
    /// `||theta - theta*||` over the units in use (`theta_f` and `theta_g` together); None
    /// when `theta*` is not known (the ideal law, more than 256 units).
    pub fn param_error(&self) -> Option<f64> {
        self.param_error_of(&self.y[THETA..])
    }

    /// `||theta - theta*||` of the parameters `params` (a state's part from `THETA` on).
    pub(super) fn param_error_of(&self, params: &[f64]) -> Option<f64> {
        let star = self.theta_star.as_ref()?;
        let units = star[0].len();
        let mut sum = 0.0;
        for (g, star) in star.iter().enumerate().take(self.dyn_.groups) {
            let theta = &params[g * self.m[0]..][..units];
            sum += theta
                .iter()
                .zip(star)
                .map(|(t, s)| (t - s) * (t - s))
                .sum::<f64>();
        }
        Some(sum.sqrt())
    }

    /// `[theta_f*, theta_g*]` over the units in use, when known.
    pub fn theta_star(&self) -> Option<&[Vec<f64>; 2]> {
        self.theta_star.as_ref()
    }

    /// Final time `T`, s.
    pub fn t_end(&self) -> f64 {
        self.run.t_end
    }

    /// Integration step, s.
    pub fn dt(&self) -> f64 {
        self.run.dt
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        match &self.adaptive {
            Some(a) => a.t,
            None => self.step as f64 * self.run.dt,
        }
    }

    /// True when the run reached its end time.
    fn at_end(&self) -> bool {
        match &self.adaptive {
            Some(a) => a.t >= self.run.t_end,
            None => self.step >= self.total_steps,
        }
    }

    /// True when the run reached `t_end` or diverged.
    pub fn finished(&self) -> bool {
        self.at_end() || self.diverged.is_some()
    }

    /// The divergence, if the run stopped early.
    pub fn divergence(&self) -> Option<&Divergence> {
        self.diverged.as_ref()
    }

    /// The recorded trace.
    pub fn trace(&self) -> &Trace {
        &self.trace
    }

    /// The latest sample (the current state).
    pub fn last_sample(&self) -> &Sample {
        &self.last
    }

    /// Current `theta_f` (empty for the ideal law).
    pub fn theta_f(&self) -> &[f64] {
        &self.y[THETA..THETA + self.m[0]]
    }

    /// Current `theta_g` (empty unless controller II).
    pub fn theta_g(&self) -> &[f64] {
        &self.y[THETA + self.m[0]..]
    }

    /// The plant.
    pub fn plant(&self) -> &Plant {
        &self.dyn_.plant
    }

    /// The controller.
    pub fn controller_mut(&mut self) -> &mut Controller {
        &mut self.controller
    }

    /// Plant state `[x, x']`.
    pub fn state(&self) -> [f64; 2] {
        [self.y[0], self.y[1]]
    }

    /// How the run ended, or `Running`.
    pub fn outcome(&self) -> Outcome {
        match &self.diverged {
            Some(Divergence {
                at_s,
                step: Some(p),
                ..
            }) => Outcome::StepPastStabilityLimit {
                at_s: *at_s,
                method: "rk4".to_string(),
                mode: "sigma".to_string(),
                lambda_dt: p.lambda_dt,
                limit: super::RK4_REAL_LIMIT,
                dt_max: p.dt_max,
            },
            Some(d) => Outcome::Diverged {
                at_s: d.at_s,
                variable: d.variable.clone(),
            },
            None if self.at_end() => Outcome::Completed,
            None => Outcome::Running,
        }
    }

    /// The summary metrics so far.
    pub fn summary(&self) -> TrackingSummary {
        let mut s = self.metrics.summary();
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite()).then(|| v.to_vec());
        s.outcome = self.outcome();
        s.theta_f_final = (self.m[0] > 0).then(|| finite(self.theta_f())).flatten();
        s.theta_g_final = (self.m[1] > 0).then(|| finite(self.theta_g())).flatten();
        s.steps = self.step;
        match &self.adaptive {
            Some(a) => {
                s.integrator = a.dp.method();
                let stats = a.dp.stats();
                s.rejected_steps = stats.rejected;
                s.smallest_step_s = stats.smallest.is_finite().then_some(stats.smallest);
            }
            None => s.smallest_step_s = (self.step > 0).then_some(self.run.dt),
        }
        s.sim_time_s = self.time();
        // A step past its limit is not a divergence of the model: the outcome names it.
        let diverged = self.diverged.as_ref().filter(|d| d.step.is_none());
        s.diverged_at_s = diverged.map(|d| d.at_s);
        s.diverged_variable = diverged.map(|d| d.variable.clone());
        s.max_lambda_dt = (self.adaptive.is_none() && self.hold_steps.is_none() && self.step > 0)
            .then_some(self.max_lambda_dt);
        s.units_final = self.run.grows.then(|| self.units());
        s.param_error_initial = self.param_error_initial;
        s.param_error_final = self.param_error();
        s.max_abs_estimation_error = self.max_estimation_error;
        self.fill_fit_quality(&mut s);
        if matches!(self.controller, Controller::Ideal(_)) {
            // The ideal law has no envelope to keep: its bound is its own exact solution.
            s.envelope_violations = None;
            s.envelope_min_margin = None;
            s.envelope_peak_ratio = None;
        }
        s
    }
}
