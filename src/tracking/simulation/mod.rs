//! The tracking-lab simulation: fixed-step RK4 over plant, reference model and adaptation
//! states, deterministic for a given configuration.

use super::config::{TrackingConfig, TrackingModel};
use super::controller::{ControlOutput, Controller};
use super::dynamics::{Dynamics, Held, Rk4Step, THETA};
use super::summary::{Metrics, Sample};
use crate::basis::NoRuleFires;
use crate::error::ConfigError;
use crate::integrator::{SparseTailRk4, Touched};
use crate::trace::Trace;
use crate::tracking::estimation::{Estimation, EstimatorKind, SlidingEstimator};
use crate::tracking::signals::HeldLevel;

mod adaptive;
mod error_coordinates;
mod fit_quality;
mod growth_event;
mod learning;
mod reading;
mod retune;
mod stability;
mod stepper;
mod trace_rows;
pub use fit_quality::defer_fits;
pub use learning::LearnedCurve;
pub use stability::{StepPastLimit, RK4_REAL_LIMIT};
use trace_rows::trace_columns;

/// The fixed steps of `dt` that reach `t_end` (at least one).
fn steps_for(t_end: f64, dt: f64) -> u64 {
    (t_end / dt).round().max(1.0) as u64
}

/// Where and why a run stopped early.
#[derive(Clone, Debug, PartialEq)]
pub struct Divergence {
    /// Time of detection, s.
    pub at_s: f64,
    /// The variable (`x`, `x'`, `regressor`, `state`).
    pub variable: String,
    /// Set when it was not the state but the fixed step that left its range: `|lambda| dt`
    /// past RK4's stability limit on the sigma mode.
    pub step: Option<StepPastLimit>,
}

/// What the run reads besides the dynamics and the controller (from [`TrackingModel`]).
#[derive(Clone, Debug)]
struct RunSettings {
    t_end: f64,
    dt: f64,
    record_every: u64,
    divergence_limit: f64,
    input_names: Vec<String>,
    x_dot_domain: [f64; 2],
    grows: bool,
    domains: [[f64; 2]; 2],
    modified_sigma: bool,
}

/// A tracking-lab run in progress.
#[derive(Clone, Debug)]
pub struct TrackingSim {
    run: RunSettings,
    dyn_: Dynamics,
    controller: Controller,
    rk: SparseTailRk4<THETA>,
    y: Vec<f64>,
    /// The parameters of the next trace row's state (a row's own instant, not the step's end).
    row_theta: Vec<f64>,
    /// Scratch derivative and marks for evaluations outside a step.
    dy: Vec<f64>,
    scratch: Touched,
    step: u64,
    total_steps: u64,
    next_record: u64,
    next_sample: u64,
    hold_steps: Option<u64>,
    held: Held,
    bounds: [[f64; 2]; 2],
    m: [usize; 2],
    mu: f64,
    eps_total: f64,
    sigma0: f64,
    trace: Trace,
    metrics: Metrics,
    last: Sample,
    diverged: Option<Divergence>,
    /// Scratch regressor for estimates outside a step (learned curves, a new unit's start).
    xi: Option<crate::basis::Regressor>,
    /// Times at which a self-organising network added a unit, s.
    added: Vec<f64>,
    /// `[theta_f*, theta_g*]` over the units in use (see [`crate::tracking::best_fit`]).
    theta_star: Option<[Vec<f64>; 2]>,
    /// `||theta(0) - theta*||`.
    param_error_initial: Option<f64>,
    /// The key of a best fit put off by [`fit_quality::defer_fits`], until it is computed.
    fit_due: Option<String>,
    /// The best fit's worst-case errors of `f` and `g` (see [`crate::tracking::worst_case_fit`]).
    worst_case: Option<(
        crate::tracking::worst_case_fit::WorstCase,
        Option<crate::tracking::worst_case_fit::WorstCase>,
    )>,
    /// The final learned `f` over the visited states, at the end.
    learned: Option<fit_quality::Learned>,
    /// `d_f` of (21), `d_g` of (40).
    d_fg: [f64; 2],
    /// The sensor, the estimator and its state, when the controllers see only the position.
    estimation: Option<(Estimation, SlidingEstimator)>,
    /// The latest sensor reading.
    reading: f64,
    /// Largest `|x'_hat - x'|` from the settling time on.
    max_estimation_error: Option<f64>,
    /// Time from which the Theorem envelope runs (0, or the last live change of mu or eps).
    bound_from: f64,
    /// Largest `|lambda| dt` of the sigma mode over the fixed steps so far.
    max_lambda_dt: f64,
    /// The error-controlled integration, when the run uses it (None: fixed-step RK4).
    adaptive: Option<Box<adaptive::Adaptive>>,
}

/// The state vector at `t = 0`: `[x, x', (chi, integrals...)]` of the head, then every
/// component of `theta_f` and of `theta_g` at its start value.
fn initial_state(x0: [f64; 2], params: [usize; 2], theta0: [f64; 2]) -> Vec<f64> {
    // theta_f and theta_g share the fuzzy sets, so both are as long as the rule count.
    debug_assert!(params[1] == 0 || params[1] == params[0]);
    let mut y = vec![0.0; THETA + params[0] + params[1]];
    y[0] = x0[0];
    y[1] = x0[1];
    y[THETA..THETA + params[0]].fill(theta0[0]);
    y[THETA + params[0]..].fill(theta0[1]);
    y
}

impl TrackingSim {
    /// Validates `config` and sets up the run at `t = 0`: [`Self::from_model`] of its model.
    pub fn new(config: &TrackingConfig) -> Result<Self, ConfigError> {
        Ok(Self::from_model(config.build()?))
    }

    /// Sets up the run of a validated model at `t = 0`.
    pub fn from_model(model: TrackingModel) -> Self {
        let TrackingModel {
            t_end,
            dt,
            record_every,
            divergence_limit,
            x0,
            plant,
            reference,
            disturbance,
            controller,
            surface,
            mu,
            u_max,
            hold_steps,
            params,
            theta0,
            theta_bounds,
            eps_total,
            d_fg,
            input_names,
            x_dot_domain,
            grows,
            domains,
            modified_sigma,
            estimation,
            tolerances,
            implicit,
            fit_key,
        } = model;
        let y = initial_state(x0, params, theta0);
        let len = y.len();
        let groups = usize::from(params[0] > 0) + usize::from(params[1] > 0);
        let mut controller = controller;
        let theta_star = match controller.approximator_mut() {
            Some(a) => {
                crate::tracking::best_fit::best_fit_kept(&fit_key, a, &plant, domains, theta_bounds)
            }
            None => None,
        };
        let total_steps = steps_for(t_end, dt);
        let columns = trace_columns(theta_star.is_some(), estimation.is_some(), grows, params);
        let mut trace = Trace::new(columns);
        trace.reserve((total_steps / record_every as u64 + 2) as usize);
        let mut sim = Self {
            run: RunSettings {
                t_end,
                dt,
                record_every: record_every as u64,
                divergence_limit,
                input_names,
                x_dot_domain,
                grows,
                domains,
                modified_sigma,
            },
            xi: controller.approximator().map(|a| a.regressor()),
            added: Vec::new(),
            theta_star,
            param_error_initial: None,
            fit_due: None,
            worst_case: None,
            learned: None,
            d_fg,
            reading: x0[0],
            max_estimation_error: None,
            bound_from: 0.0,
            max_lambda_dt: 0.0,
            adaptive: tolerances.map(|tol| {
                Box::new(adaptive::Adaptive::new(
                    len,
                    // Where u is held between samples or readings the loop has no stiff
                    // sigma mode (the matrix row is zero): Dormand-Prince, of order 5, is
                    // then the better method for the same tolerances.
                    implicit && hold_steps.is_none() && estimation.is_none(),
                    tol,
                    dt,
                    dt * record_every as f64,
                    t_end,
                ))
            }),
            estimation: estimation.map(|e| {
                let est = SlidingEstimator::new(e.sensor.read(x0[0], 0), 0.0, e.gain);
                (e, est)
            }),
            controller,
            dyn_: Dynamics {
                plant,
                reference,
                disturbance,
                surface,
                u_max,
                m_f: params[0],
                groups,
                step_w: None,
                step_eta: None,
                held_w: HeldLevel::default(),
                held_eta: HeldLevel::default(),
                chi: 0.0,
                estimate: None,
            },
            rk: SparseTailRk4::new(groups, params[0]),
            dy: vec![0.0; len],
            scratch: Touched::new(params[0]),
            row_theta: Vec::new(),
            y,
            step: 0,
            total_steps,
            next_record: 0,
            next_sample: 0,
            hold_steps: hold_steps.map(|n| n as u64),
            held: Held {
                out: ControlOutput::default(),
                rates: vec![0.0; params[0] + params[1]],
                moving: Vec::with_capacity(params[0]),
            },
            bounds: theta_bounds,
            m: params,
            mu,
            eps_total,
            sigma0: 0.0,
            trace,
            metrics: Metrics::default(),
            last: Sample::default(),
            diverged: None,
        };
        sim.at_start(&fit_key);
        sim
    }

    /// What the run knows at `t = 0` once built: the first sample (sigma_0 of the envelope),
    /// the initial parameter error, the estimator's first reading and, but for a growing
    /// network (whose best fit is over the units it ends with), the best fit's worst case.
    fn at_start(&mut self, fit_key: &str) {
        match self.observe() {
            Ok(s) => {
                self.sigma0 = s.sigma;
                self.last = s;
            }
            Err(e) => self.diverge_no_rule(e),
        }
        self.param_error_initial = self.param_error();
        if let Some((_, est)) = &self.estimation {
            self.reading = est.z0;
            self.dyn_.estimate = Some([est.z0, est.z1]);
        }
        if !self.run.grows {
            self.compute_worst_case_for(fit_key);
        }
    }

    /// The sensor's next reading and the estimator's step, at the sensor's period: the
    /// controllers then see `[z0, z1]` instead of the state.
    fn estimate(&mut self) {
        let Some((e, _)) = self.estimation.as_ref() else {
            return;
        };
        let n = e.sensor.period_steps;
        if self.step == 0 || self.step % n != 0 {
            return;
        }
        self.take_reading(self.step / n);
    }

    /// The sensor's reading number `index`, of the current position, and the estimator's
    /// step on it: the controllers then see `[z0, z1]`.
    fn take_reading(&mut self, index: u64) {
        let Some((e, est)) = self.estimation.as_mut() else {
            return;
        };
        let y = e.sensor.read(self.y[0], index);
        let known = match e.estimator {
            EstimatorKind::Differentiator => 0.0,
            EstimatorKind::Observer => self.last.g_hat * self.last.u,
        };
        est.step(y, e.tau, known);
        self.reading = y;
        self.dyn_.estimate = Some([est.z0, est.z1]);
        // `max_abs_estimation_error`: the new estimate against the truth at the sample, from
        // the settling time on (the hold between two samples is the sampling's, not the
        // estimator's).
        let t = index as f64 * e.tau;
        if t >= e.settle_time * (1.0 - 1e-12) {
            let err = (est.z1 - self.y[1]).abs();
            self.max_estimation_error = Some(self.max_estimation_error.map_or(err, |m| m.max(err)));
        }
    }

    fn observe(&mut self) -> Result<Sample, NoRuleFires> {
        let t = self.time();
        self.dyn_.begin_step(t + 0.5 * self.run.dt);
        let held = self.hold_steps.map(|_| &self.held);
        self.scratch.clear();
        let (head, rates) = self.dy.split_at_mut(THETA);
        let (y_head, theta) = self.rk.at_rest(&self.y);
        self.dyn_.eval(
            &mut self.controller,
            t,
            y_head,
            theta,
            head.try_into().expect("the derivative has its head"),
            rates,
            &mut self.scratch,
            held,
        )
    }

    // The failure paths are cold and kept out of the step's body, which stays small.
    #[cold]
    #[inline(never)]
    fn diverge_no_rule(&mut self, e: NoRuleFires) {
        let name = self
            .run
            .input_names
            .get(e.input)
            .map_or("input", String::as_str);
        self.diverged = Some(Divergence {
            at_s: self.time(),
            variable: format!("regressor (no rule fires at {name} = {})", e.value),
            step: None,
        });
    }

    /// Takes one integration step; does nothing once finished.
    pub fn step(&mut self) {
        if self.finished() {
            return;
        }
        if self.adaptive.is_some() {
            self.step_adaptive();
            return;
        }
        let dt = self.run.dt;
        let t0 = self.time();
        if self.estimation.is_some() {
            self.estimate();
        }
        self.dyn_.begin_step(t0 + 0.5 * dt);
        if let Some(n) = self.hold_steps {
            if self.step == self.next_sample {
                self.next_sample += n;
                let (y_head, theta) = self.rk.at_rest(&self.y);
                if let Err(e) = self.dyn_.sample_controller(
                    &mut self.controller,
                    t0,
                    y_head,
                    theta,
                    &mut self.scratch,
                    &mut self.held,
                ) {
                    self.diverge_no_rule(e);
                    return;
                }
            }
        }
        if self.step == self.next_record {
            // The row is this instant's: its parameters before the step moves them.
            self.keep_row_theta(None);
        }
        let (mut first, mut failure, mut u2) = (None, None, 0.0);
        // One match a step, then the law's own type in every stage (RK4 (the integrator's
        // `step`) on the closed loop of `Dynamics::eval`).
        let tail_finite = self.controller.with_law::<true, _>(Rk4Step {
            dyn_: &mut self.dyn_,
            rk: &mut self.rk,
            t0,
            dt,
            y: &mut self.y,
            held: self.hold_steps.map(|_| &self.held),
            bounds: &self.bounds,
            first: &mut first,
            failure: &mut failure,
            u2: &mut u2,
        });
        if let Some(s) = first {
            if self.hold_steps.is_none() && self.past_stability_limit(&s, t0) {
                return;
            }
            if self.run.modified_sigma {
                // chi' = -(mu + k_s) chi + g_hat (u_applied - u_commanded), held over the step.
                self.dyn_.chi = crate::tracking::controller::anti_windup::chi_step(
                    self.dyn_.chi,
                    self.mu + s.k_s,
                    dt,
                    s.g_hat,
                    s.u - s.u_cmd,
                );
            }
            self.metrics.on_step_maxima(&s);
            // The step's control energy by RK4's own quadrature on its stages.
            self.metrics.add_energy(dt * u2);
            if self.step == self.next_record {
                self.next_record += self.run.record_every;
                self.record(&s);
            }
            self.last = s;
        }
        self.step += 1;
        if let Some(e) = failure {
            self.diverge_no_rule(e);
            return;
        }
        if self.check_divergence(tail_finite) {
            return;
        }
        if self.run.grows {
            self.grow();
        }
        if self.step == self.total_steps {
            self.finish();
        }
    }

    /// Stops the run as diverged when `x` or `x'` left the limit or the state is not finite
    /// (`tail_finite`: the parameters that moved were); true when it did.
    fn check_divergence(&mut self, tail_finite: bool) -> bool {
        // Only the parameters of rules that fired moved, and the step clamped them into their
        // bounds; the others stay within them.
        let finite = tail_finite && self.y[..THETA].iter().all(|v| v.is_finite());
        let limit = self.run.divergence_limit;
        let bad = if !(self.y[0].is_finite() && self.y[0].abs() <= limit) {
            Some("x")
        } else if !(self.y[1].is_finite() && self.y[1].abs() <= limit) {
            Some("x'")
        } else if !finite {
            Some("state")
        } else {
            None
        };
        if let Some(v) = bad {
            self.diverge(v);
            return true;
        }
        false
    }

    fn diverge(&mut self, variable: &str) {
        self.diverged = Some(Divergence {
            at_s: self.time(),
            variable: variable.to_string(),
            step: None,
        });
    }

    /// Records the final state as the last trace row (the steps record their start states).
    #[cold]
    #[inline(never)]
    fn finish(&mut self) {
        let t = self.time();
        // The sensor's last sample, when the run ends on one: the last row sees it, as every
        // row on a sample instant does.
        if let Some((e, _)) = self.estimation.as_ref() {
            let index = (t / e.tau).round();
            if index >= 1.0 && (index * e.tau - t).abs() <= 1e-9 * e.tau {
                self.take_reading(index as u64);
            }
        }
        let s = if self.adaptive.is_some() {
            // The levels at t_end as the fixed step's last row and every row on a level's
            // start read them (the new level: they hold from their start on), not the last
            // segment's.
            self.dyn_.held_w = Default::default();
            self.dyn_.held_eta = Default::default();
            self.dyn_.begin_step(t + 0.5 * self.run.dt);
            self.observe_at(t, None)
        } else {
            self.observe()
        };
        if let Ok(s) = s {
            self.keep_row_theta(None);
            self.record(&s);
            self.last = s;
        }
        if self.run.grows {
            self.compute_worst_case();
        }
        self.compute_learned();
    }

    /// Steps until the simulated time has grown by `seconds` (or the run ends); returns the
    /// number of steps taken.
    pub fn advance(&mut self, seconds: f64) -> u64 {
        if self.adaptive.is_some() {
            let until = self.time() + seconds.max(0.0);
            let start = self.step;
            while self.time() < until * (1.0 - 1e-12) && !self.finished() {
                self.step();
            }
            return self.step - start;
        }
        let target = self.step + (seconds.max(0.0) / self.run.dt).round() as u64;
        let start = self.step;
        while self.step < target && !self.finished() {
            self.step();
        }
        self.step - start
    }

    /// Runs to `t_end` (or divergence).
    pub fn run(&mut self) {
        while !self.finished() {
            self.step();
        }
    }
}
