//! The error-controlled path of a tracking run (issue 14): Dormand-Prince 5(4) steps between
//! the model's breakpoints, the trace at fixed times by the dense output.
//!
//! The right-hand side is smooth between breakpoints, where something the law or the plant
//! reads jumps: a level of the reference input `w`, a level of the held disturbance `eta`, a
//! controller sample (sampled mode) and a sensor reading (position measurement). A step never
//! straddles one: each smooth segment runs from one breakpoint to the next, and the first
//! stage after a breakpoint is evaluated afresh. The time is kept apart from the step count,
//! and the trace rows sit at `k record_every dt` as with the fixed step, their states from the
//! step's continuous extension; the summary's maxima and energy are read at those rows (and
//! at the steps' ends), so they do not depend on where the steps fell.

use super::error_coordinates::{StepMeasure, TrackingErrorNorm};
use super::stepper::{Matrix, Stepper, EXTRA};
use super::{TrackingSim, THETA};
use crate::basis::NoRuleFires;
use crate::integrator::dormand_prince::Failure;
use crate::integrator::rosenbrock::Ros34pw2;
use crate::integrator::{DormandPrince, Tolerances, Touched};
use crate::tracking::controller::{TrackingLaw, WithLaw};
use crate::tracking::dynamics::{Dynamics, Held};
use crate::tracking::reference::Reference;
use crate::tracking::signals::Signal;
use crate::tracking::summary::Sample;

/// The state of the error-controlled integration.
#[derive(Clone, Debug)]
pub(super) struct Adaptive {
    pub(super) dp: Stepper,
    /// The time, s.
    pub(super) t: f64,
    /// The end of the smooth segment being integrated (the next breakpoint), s.
    pub(super) seg_end: f64,
    /// The next trace row, and the time between rows, s.
    next_row: u64,
    row_dt: f64,
    /// The next controller sample (sampled mode) and sensor reading, by number.
    next_sample: u64,
    next_reading: u64,
    /// Scratch: a state from the dense output (with `chi` and the energy last).
    pub(super) y_row: Vec<f64>,
    /// The state the method integrates: the run's in tracking-error coordinates, then the
    /// modified sliding variable's `chi` and the control energy `int u^2 dt` as two more
    /// components, so that the error control keeps them to its tolerance too.
    y_e: Vec<f64>,
    /// The control energy so far, never falling.
    energy: f64,
    /// How a step's error is measured: on `e` and `u` (issue 27, item 2).
    norm: TrackingErrorNorm,
}

/// A time as a whole number of `period`s from zero, and the next such time after `t`.
fn next_multiple(t: f64, period: f64) -> f64 {
    let k = (t / period * (1.0 + 1e-12)).floor() + 1.0;
    k * period
}

/// The next instant after `t` at which `signal` changes level; infinite when it never does
/// (and for a sine, which has no levels and is read in every stage).
fn next_switch(signal: &Signal, t: f64) -> f64 {
    match signal {
        Signal::Levels { period, .. } => next_multiple(t, *period),
        Signal::Step { at, .. } if t < *at * (1.0 - 1e-12) => *at,
        _ => f64::INFINITY,
    }
}

impl Adaptive {
    /// The integration of a state of `len` components from `t = 0` with tolerances `tol`,
    /// first trying a step of `dt`; rows every `row_dt` seconds. (A growing network's growth
    /// is found inside a step: `growth_event.rs`.)
    pub(super) fn new(
        len: usize,
        implicit: bool,
        tol: Tolerances,
        dt: f64,
        row_dt: f64,
        t_end: f64,
    ) -> Self {
        let h_max = t_end;
        Self {
            dp: if implicit {
                Stepper::Implicit(Box::new(Ros34pw2::new(len + EXTRA, tol, dt, h_max)))
            } else {
                Stepper::Explicit(Box::new(DormandPrince::new(len + EXTRA, tol, dt, h_max)))
            },
            t: 0.0,
            seg_end: 0.0,
            next_row: 0,
            row_dt,
            next_sample: 0,
            next_reading: 1,
            y_row: vec![0.0; len + EXTRA],
            y_e: vec![0.0; len + EXTRA],
            energy: 0.0,
            norm: TrackingErrorNorm::default(),
        }
    }

    fn row_time(&self) -> f64 {
        self.next_row as f64 * self.row_dt
    }
}

/// The derivative of the closed loop at `(t, y)` into `dy` under `law`, and its sample: the
/// whole tail written (zero where no rule fires).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn rhs<L: TrackingLaw>(
    dyn_: &mut Dynamics,
    law: &mut L,
    rest: &crate::integrator::SparseTailRk4<THETA>,
    t: f64,
    y: &[f64],
    dy: &mut [f64],
    touched: &mut Touched,
    held: Option<&Held>,
) -> Result<Sample, NoRuleFires> {
    let (head, rates) = dy.split_at_mut(THETA);
    rates.fill(0.0);
    touched.clear();
    let (y_head, theta) = rest.at_rest(y);
    dyn_.eval(
        law,
        t,
        y_head,
        theta,
        head.try_into().expect("the derivative has its head"),
        rates,
        touched,
        held,
    )
}

/// [`rhs`] in the tracking-error coordinates the error-controlled methods integrate (issue 27,
/// item 2): `z = [e, e', r_1, r_2, theta..]` with `e = x - x_d(t, r)`, so `e'' = x'' - x_d''`.
/// A method's error then falls on `e` itself: for a reference given in closed form (a sine),
/// `x` is a large oscillation and `e` a small one, and the step is set by the small one.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn rhs_tracking<L: TrackingLaw>(
    dyn_: &mut Dynamics,
    law: &mut L,
    rest: &crate::integrator::SparseTailRk4<THETA>,
    t: f64,
    z: &[f64],
    dz: &mut [f64],
    touched: &mut Touched,
    held: Option<&Held>,
) -> Result<Sample, NoRuleFires> {
    let xd = dyn_.desired_at(t, [z[2], z[3]]);
    let head = [z[0] + xd[0], z[1] + xd[1], z[2], z[3]];
    let (dhead, rates) = dz.split_at_mut(THETA);
    rates.fill(0.0);
    touched.clear();
    let (_, theta) = rest.at_rest(z);
    let dhead: &mut [f64; THETA] = dhead.try_into().expect("the derivative has its head");
    let s = dyn_.eval_desired(law, t, head, xd, theta, dhead, rates, touched, held)?;
    dhead[0] -= xd[1];
    dhead[1] -= xd[2];
    Ok(s)
}

/// `[x, x']` of the tracking-error coordinates `[e, e', r_1, r_2]` at `t`, in place, or back.
pub(super) fn to_state(dyn_: &Dynamics, t: f64, z: &mut [f64]) {
    let xd = dyn_.desired_at(t, [z[2], z[3]]);
    z[0] += xd[0];
    z[1] += xd[1];
}

/// `[e, e']` of the state `[x, x', r_1, r_2]` at `t`, in place.
pub(super) fn to_error(dyn_: &Dynamics, t: f64, y: &mut [f64]) {
    let xd = dyn_.desired_at(t, [y[2], y[3]]);
    y[0] -= xd[0];
    y[1] -= xd[1];
}

/// A controller sample at `(t, y, theta)` under a law (sampled mode).
struct SampleController<'a> {
    dyn_: &'a mut Dynamics,
    t: f64,
    y: crate::integrator::StageHead<'a, THETA>,
    theta: crate::integrator::StageTail<'a>,
    scratch: &'a mut Touched,
    held: &'a mut Held,
}

impl WithLaw for SampleController<'_> {
    type Out = Result<(), NoRuleFires>;
    fn with<L: TrackingLaw>(self, law: &mut L) -> Self::Out {
        self.dyn_
            .sample_controller(law, self.t, self.y, self.theta, self.scratch, self.held)
    }
}

/// The right-hand side [`rhs`] at `(t, y)` under a law, and its sample.
struct Evaluate<'a> {
    dyn_: &'a mut Dynamics,
    rk: &'a crate::integrator::SparseTailRk4<THETA>,
    t: f64,
    y: &'a [f64],
    dy: &'a mut [f64],
    scratch: &'a mut Touched,
    held: Option<&'a Held>,
}

impl WithLaw for Evaluate<'_> {
    type Out = Result<Sample, NoRuleFires>;
    fn with<L: TrackingLaw>(self, law: &mut L) -> Self::Out {
        rhs(
            self.dyn_,
            law,
            self.rk,
            self.t,
            self.y,
            self.dy,
            self.scratch,
            self.held,
        )
    }
}

/// One Dormand-Prince step from `t` towards `seg_end` under a law, keeping the first and last
/// samples and `u` at the last six evaluations (after an accepted step, its stages 2 to 7).
/// The step itself is compiled once, for a right-hand side behind a pointer; each law
/// compiles only its evaluation.
struct DpStep<'a> {
    dyn_: &'a mut Dynamics,
    rk: &'a crate::integrator::SparseTailRk4<THETA>,
    scratch: &'a mut Touched,
    held: Option<&'a Held>,
    seg_end: f64,
    dp: &'a mut Stepper,
    /// The implicit method's matrix (see [`Stepper::step`]).
    w: Matrix,
    /// `mu`, for `chi`'s decay rate `mu + k_s`; None without the modified sliding variable.
    chi_mu: Option<f64>,
    norm: &'a mut StepMeasure<'a>,
    t: &'a mut f64,
    y: &'a mut [f64],
    end_sample: &'a mut Option<Sample>,
}

impl WithLaw for DpStep<'_> {
    type Out = Result<f64, Failure<NoRuleFires>>;
    fn with<L: TrackingLaw>(self, law: &mut L) -> Self::Out {
        let DpStep {
            dyn_,
            rk,
            scratch,
            held,
            seg_end,
            dp,
            w,
            chi_mu,
            norm,
            t,
            y,
            end_sample,
        } = self;
        let n = y.len() - EXTRA;
        let mut f = |t: f64, z: &[f64], dz: &mut [f64]| {
            if chi_mu.is_some() {
                dyn_.chi = z[n];
            }
            let s = rhs_tracking(dyn_, &mut *law, rk, t, &z[..n], &mut dz[..n], scratch, held)?;
            // The saturation's part of sigma, anti-windup's (chi) (the fixed step's
            // `chi_step` holds its input over a step; here it is a state of the method):
            // chi' = -(mu + k_s) chi + g_hat (u_applied - u_commanded).
            dz[n] = match chi_mu {
                Some(mu) => -(mu + s.k_s) * z[n] + s.g_hat * (s.u - s.u_cmd),
                None => 0.0,
            };
            // The energy's own derivative: (int u^2 dt)' = u^2.
            dz[n + 1] = s.u * s.u;
            *end_sample = Some(s);
            Ok(())
        };
        dp.step(t, y, seg_end, &mut f, w, norm)
    }
}

impl TrackingSim {
    /// Sets up the next smooth segment at the current time: the sensor's reading and the
    /// controller's sample when one is due, the levels of `w` and `eta` over the segment, and
    /// where it ends.
    fn begin_segment(&mut self) {
        let Some(a) = self.adaptive.as_deref() else {
            return;
        };
        let (t, mut next_reading, mut next_sample) = (a.t, a.next_reading, a.next_sample);
        let dt = self.run.dt;
        let mut end = self.run.t_end;
        if let Some((e, _)) = self.estimation.as_ref() {
            let period = e.sensor.period_steps as f64 * dt;
            if t >= next_reading as f64 * period * (1.0 - 1e-12) {
                self.take_reading(next_reading);
                next_reading += 1;
            }
            end = end.min(next_reading as f64 * period);
        }
        if let Some(n) = self.hold_steps {
            let period = n as f64 * dt;
            let due = next_sample as f64 * period;
            if t >= due * (1.0 - 1e-12) - 1e-15 {
                let (y_head, theta) = self.rk.at_rest(&self.y);
                let result = self.controller.with_law_once(SampleController {
                    dyn_: &mut self.dyn_,
                    t,
                    y: y_head,
                    theta,
                    scratch: &mut self.scratch,
                    held: &mut self.held,
                });
                if let Err(e) = result {
                    self.diverge_no_rule(e);
                    return;
                }
                next_sample += 1;
            }
            end = end.min(next_sample as f64 * period);
        }
        if let Reference::Model { w, .. } = &self.dyn_.reference {
            end = end.min(next_switch(w, t));
        }
        end = end.min(next_switch(&self.dyn_.disturbance, t));
        self.dyn_.held_w = Default::default();
        self.dyn_.held_eta = Default::default();
        self.dyn_.begin_step(0.5 * (t + end));
        if let Some(a) = self.adaptive.as_deref_mut() {
            (a.next_reading, a.next_sample, a.seg_end) = (next_reading, next_sample, end);
            a.dp.restart();
        }
    }

    /// One accepted error-controlled step (with a new segment first when one is due).
    pub(super) fn step_adaptive(&mut self) {
        let at_break = self.adaptive.as_ref().is_some_and(|a| a.t >= a.seg_end);
        if at_break {
            self.begin_segment();
            if self.diverged.is_some() {
                return;
            }
        }
        let Some(mut a) = self.adaptive.take() else {
            return;
        };
        let t0 = a.t;
        // A row due now is recorded from the state itself.
        if a.row_time() <= t0 * (1.0 + 1e-12) + 1e-15 && t0 < self.run.t_end {
            if let Ok(s) = self.observe_at(t0, None) {
                let mut z = [self.y[0], self.y[1], self.y[2], self.y[3]];
                to_error(&self.dyn_, t0, &mut z);
                a.norm.reach(z[0], z[1], s.u);
                self.keep_row_theta(None);
                self.record(&s);
                self.metrics.on_step_maxima(&s);
            }
            a.next_row += 1;
        }
        let (row, du_dsigma) = self.sigma_row();
        a.norm.du_dsigma = du_dsigma;
        a.norm.s1 = self.surface_s1();
        // The step's measure: the run's, with theta* by groups, borrowed for the step.
        let mut measure = StepMeasure::without_star(&a.norm);
        if let Some(star) = &self.theta_star {
            for (g, (block, star)) in measure.star.iter_mut().zip(star).enumerate() {
                if g < self.dyn_.groups {
                    *block = (THETA + g * self.m[0], star);
                }
            }
        }
        let held = self.hold_steps.map(|_| &self.held);
        let n = self.y.len();
        a.y_e[..n].copy_from_slice(&self.y);
        to_error(&self.dyn_, t0, &mut a.y_e);
        a.y_e[n] = self.dyn_.chi;
        a.y_e[n + 1] = a.energy;
        let chi_mu = self.run.modified_sigma.then_some(self.mu);
        let chi_rate = chi_mu.map_or(0.0, |mu| mu + self.last.k_s);
        let (dyn_, rk, scratch) = (&mut self.dyn_, &self.rk, &mut self.scratch);
        let y = &mut a.y_e;
        let seg_end = a.seg_end;
        let mut end_sample = None;
        let dp = &mut a.dp;
        let t = &mut a.t;
        let result = self.controller.with_law_once(DpStep {
            w: Matrix { row, chi_rate },
            chi_mu,
            norm: &mut measure,
            dyn_,
            rk,
            scratch,
            held,
            seg_end,
            dp,
            t,
            y,
            end_sample: &mut end_sample,
        });
        match result {
            Ok(_) => {
                self.y.copy_from_slice(&a.y_e[..n]);
                to_state(&self.dyn_, a.t, &mut self.y);
                if chi_mu.is_some() {
                    self.dyn_.chi = a.y_e[n];
                }
                if self.run.grows {
                    if let Some(ts) = self.first_growth(&mut a, t0) {
                        self.cut_back(&mut a, ts, &mut end_sample);
                    }
                }
            }
            Err(Failure::Rhs(e)) => {
                // A self-organising network covers only where the state has been: a long
                // step's stages may leave it before the growth at a step's end can follow.
                // Such a try is redone shorter, down to the fixed step `dt`.
                let h = a.dp.next_step();
                let retry = self.run.grows && h > self.run.dt;
                if retry {
                    a.dp.limit_next_step((0.25 * h).max(self.run.dt));
                }
                self.adaptive = Some(a);
                if !retry {
                    self.diverge_no_rule(e);
                }
                return;
            }
            Err(Failure::StepTooSmall { t }) => {
                self.adaptive = Some(a);
                self.diverged = Some(super::Divergence {
                    at_s: t,
                    variable: "step (below the smallest the tolerances allow)".to_string(),
                    step: None,
                });
                return;
            }
        };
        self.step += 1;
        // The rows inside the step, from its continuous extension.
        while a.row_time() < a.t * (1.0 - 1e-12) && a.row_time() < self.run.t_end {
            let tr = a.row_time();
            let mut y_row = std::mem::take(&mut a.y_row);
            if a.dp.dense(tr, &mut y_row) {
                to_state(&self.dyn_, tr, &mut y_row);
                // The projection keeps theta in its box; an interpolant's overshoot past a
                // bound between two steps that rest on it is not shown.
                self.clamp_theta(&mut y_row[..n]);
                if let Ok(s) = self.observe_at(tr, Some(&y_row[..n])) {
                    self.keep_row_theta(Some(&y_row[..n]));
                    self.record(&s);
                    self.metrics.on_step_maxima(&s);
                }
            }
            a.y_row = y_row;
            a.next_row += 1;
        }
        // The projection keeps theta inside its box in continuous time; a step's overshoot
        // of a bound does not stay.
        let mut y = std::mem::take(&mut self.y);
        let clamped = self.clamp_theta(&mut y);
        self.y = y;
        if clamped {
            a.dp.restart();
        }
        if let Some(mut s) = end_sample {
            s.t = a.t;
            // The control energy, integrated as a state of the method under its error
            // control. Its fifth-order update h sum_i b_i u_i^2 has a negative weight (b_5),
            // so a step is not kept from lowering it: a fall, within the tolerance, is
            // dropped, and the energy never falls nor goes below zero.
            let e = a.y_e[n + 1].max(a.energy);
            self.metrics.add_energy(e - a.energy);
            a.energy = e;
            a.norm.reach(a.y_e[0], a.y_e[1], s.u);
            self.metrics.on_step_maxima(&s);
            self.last = s;
        }
        let done = a.t >= self.run.t_end * (1.0 - 1e-12);
        if done {
            a.t = self.run.t_end;
        }
        self.adaptive = Some(a);
        if self.check_divergence(true) {
            return;
        }
        if self.run.grows {
            let units = self.units();
            self.grow();
            if self.units() != units {
                if let Some(a) = self.adaptive.as_mut() {
                    a.dp.restart();
                }
            }
        }
        if done {
            self.finish();
        }
    }

    /// Puts the parameters of the state `y` back inside their projection box; whether any
    /// was outside.
    fn clamp_theta(&self, y: &mut [f64]) -> bool {
        let mut clamped = false;
        for g in 0..self.dyn_.groups {
            let [lo, hi] = self.bounds[g];
            for v in &mut y[THETA + g * self.m[0]..][..self.m[0]] {
                let c = v.clamp(lo, hi);
                if c != *v {
                    *v = c;
                    clamped = true;
                }
            }
        }
        clamped
    }

    /// Cuts the step just taken back to `ts` inside it (where a network grows): the state,
    /// `chi` and the energy from the continuous extension, and the sample there.
    fn cut_back(&mut self, a: &mut Adaptive, ts: f64, end_sample: &mut Option<Sample>) {
        let n = self.y.len();
        let mut z = std::mem::take(&mut a.y_row);
        if a.dp.dense(ts, &mut z) {
            a.y_e.copy_from_slice(&z);
            a.t = ts;
            self.y.copy_from_slice(&z[..n]);
            to_state(&self.dyn_, ts, &mut self.y);
            if self.run.modified_sigma {
                self.dyn_.chi = z[n];
            }
            *end_sample = self.observe_at(ts, None).ok();
            // The method's last slope is at the step's end, not here.
            a.dp.restart();
        }
        a.y_row = z;
    }

    /// The Jacobian row of `e''` over `(e, e')` through the sigma feedback, at the last
    /// sample: `e'' = ... - lambda sigma`, `sigma = e' + s_1 e`; and `lambda / g`, the
    /// control's change per unit sigma. Zero where `u` does not follow the state within a
    /// step (a held sample, the estimator's held reading).
    fn sigma_row(&self) -> ([f64; 2], f64) {
        if self.hold_steps.is_some() || self.estimation.is_some() {
            return ([0.0; 2], 0.0);
        }
        let s = &self.last;
        let g = self.dyn_.plant.g(&[s.x, s.x_dot]);
        let lambda = self.controller.sigma_gain(s.k_s, g, s.u != s.u_cmd);
        let du_dsigma = if g != 0.0 { (lambda / g).abs() } else { 0.0 };
        ([-lambda * self.surface_s1(), -lambda], du_dsigma)
    }

    /// The sliding surface's `s_1` (`sigma = e' + s_1 e`).
    fn surface_s1(&self) -> f64 {
        self.dyn_
            .surface
            .coefficients()
            .first()
            .copied()
            .unwrap_or(0.0)
    }

    /// The sample at `(t, y)` (the current state when `y` is None) under the current
    /// segment's levels, without the fixed step's reading of the levels.
    pub(super) fn observe_at(&mut self, t: f64, y: Option<&[f64]>) -> Result<Sample, NoRuleFires> {
        let held = self.hold_steps.map(|_| &self.held);
        let y = y.unwrap_or(&self.y);
        let (dyn_, rk, scratch, dy) = (&mut self.dyn_, &self.rk, &mut self.scratch, &mut self.dy);
        self.controller.with_law_once(Evaluate {
            dyn_,
            rk,
            t,
            y,
            dy,
            scratch,
            held,
        })
    }
}
