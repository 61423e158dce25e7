//! The closed loop's right-hand side: plant (9), reference model, disturbance and the law
//! evaluated at one RK4 stage, and one RK4 step of it.

use super::controller::{
    AdaptationRates, ControlInput, ControlOutput, Params, RuleMarks, TrackingLaw, WithLaw,
};
use super::plant::Plant;
use super::reference::Reference;
use super::summary::Sample;
use crate::basis::NoRuleFires;
use crate::integrator::{SparseTailRk4, StageHead, StageTail, Touched};
use crate::tracking::signals::{HeldLevel, Signal};
use crate::tracking::sliding_surface::SlidingSurface;

/// Values held between two controller samples in sampled mode.
#[derive(Clone, Debug, Default)]
pub(super) struct Held {
    pub(super) out: ControlOutput,
    /// The adaptation rates, dense, and the entries where they may be non-zero.
    pub(super) rates: Vec<f64>,
    pub(super) moving: Vec<usize>,
}

/// Everything the right-hand side needs; separate from the integrator and the trace so the
/// RK4 closure can borrow it while the simulation records.
#[derive(Clone, Debug)]
pub(super) struct Dynamics {
    pub(super) plant: Plant,
    pub(super) reference: Reference,
    pub(super) disturbance: Signal,
    pub(super) surface: SlidingSurface,
    pub(super) u_max: Option<f64>,
    /// Rules `m`: the length of `theta_f`, and of `theta_g` when it is adapted.
    pub(super) m_f: usize,
    /// Adapted parameter vectors: 0 (ideal law), 1 (`theta_f`) or 2 (`theta_f`, `theta_g`).
    pub(super) groups: usize,
    /// `w` and `eta` of the current step, when they are piecewise constant (read once per
    /// step at its midpoint instead of in every stage).
    pub(super) step_w: Option<f64>,
    pub(super) step_eta: Option<f64>,
    pub(super) held_w: HeldLevel,
    pub(super) held_eta: HeldLevel,
    /// The saturation's part of `sigma` (the modified sliding variable), held over a step.
    pub(super) chi: f64,
    /// `[x, x']` as the estimator gives it, when the controllers see only the position; held
    /// over a step.
    pub(super) estimate: Option<[f64; 2]>,
}

/// Offset of `theta_f` in the state vector `[x, x', x_d, x_d', theta_f.., theta_g..]`.
pub(super) const THETA: usize = 4;

impl Dynamics {
    /// Reads the piecewise-constant inputs for the step whose midpoint is `t_mid`.
    #[inline(always)]
    pub(super) fn begin_step(&mut self, t_mid: f64) {
        self.step_w = match &self.reference {
            Reference::Model { w, .. } if w.is_piecewise_constant() => {
                Some(self.held_w.at(w, t_mid))
            }
            _ => None,
        };
        self.step_eta = self
            .disturbance
            .is_piecewise_constant()
            .then(|| self.held_eta.at(&self.disturbance, t_mid));
    }

    /// `[x_d, x_d', x_d'']` at stage time `t` from the reference model's state `r`, under
    /// the step's input level.
    #[inline(always)]
    pub(super) fn desired_at(&self, t: f64, r: [f64; 2]) -> [f64; 3] {
        let w = self.step_w.unwrap_or_else(|| self.reference.input(t));
        self.reference.desired(t, r, w)
    }

    /// Writes the state derivative at stage time `t` (inside the step set up by
    /// [`Self::begin_step`]) and returns the sample at that instant. The stage state is `y`
    /// (`[x, x', x_d, x_d']`) with the parameters in `theta`; its derivative is `head`, and
    /// `rates` (`theta_f'` then `theta_g'`), which is written and marked in `touched` only
    /// where it may be non-zero (the rules that fire); its other entries are left alone.
    /// With `held`, `u` and the adaptation rates are the held ones.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn eval<L: TrackingLaw>(
        &mut self,
        law: &mut L,
        t: f64,
        y: StageHead<THETA>,
        theta: StageTail,
        head: &mut [f64; THETA],
        rates: &mut [f64],
        touched: &mut Touched,
        held: Option<&Held>,
    ) -> Result<Sample, NoRuleFires> {
        let y = y.get();
        let xd = self.desired_at(t, [y[2], y[3]]);
        self.eval_desired(law, t, y, xd, theta, head, rates, touched, held)
    }

    /// [`Self::eval`] on the stage state `y` with `[x_d, x_d', x_d'']` already read at `t`
    /// (the error-controlled methods read it once to leave their tracking-error coordinates).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn eval_desired<L: TrackingLaw>(
        &mut self,
        law: &mut L,
        t: f64,
        y: [f64; THETA],
        xd: [f64; 3],
        theta: StageTail,
        head: &mut [f64; THETA],
        rates: &mut [f64],
        touched: &mut Touched,
        held: Option<&Held>,
    ) -> Result<Sample, NoRuleFires> {
        let x = [y[0], y[1]];
        // The plant's f and g depend on the state alone: issued first, they overlap with the
        // controller's dependency chain.
        let (f, g) = (self.plant.f(&x), self.plant.g(&x));
        let e = [x[0] - xd[0], x[1] - xd[1]];
        // What the controller sees: the state, or the estimate (the plant moves on the truth).
        let (xc, ec) = match self.estimate {
            None => (x, e),
            Some(z) => (z, [z[0] - xd[0], z[1] - xd[1]]),
        };
        let out = match held {
            Some(h) => {
                for &s in &h.moving {
                    for g in 0..self.groups {
                        let i = g * self.m_f + s;
                        rates[i] = h.rates[i];
                    }
                    touched.mark(s);
                }
                h.out
            }
            None => {
                let (df, dg) = rates.split_at_mut(self.m_f);
                let (theta_f, theta_g) = theta.split_at(self.m_f);
                let input = ControlInput {
                    x: xc,
                    e: ec,
                    xd_n: xd[2],
                    theta_f,
                    theta_g,
                    chi: self.chi,
                };
                let mut rates = AdaptationRates {
                    theta_f: df,
                    theta_g: dg,
                    touched,
                };
                law.evaluate(&self.plant, &input, &mut rates)?
            }
        };
        let u = match self.u_max {
            Some(m) => out.u.clamp(-m, m),
            None => out.u,
        };
        let eta = self.step_eta.unwrap_or_else(|| self.disturbance.value(t));
        head[0] = x[1];
        head[1] = (f + eta) + g * u; // (9)
        let dr = self.reference.state_derivative(xd);
        head[2] = dr[0];
        head[3] = dr[1];
        Ok(Sample {
            t,
            x: x[0],
            x_dot: x[1],
            x_d: xd[0],
            e: e[0],
            // What the law sees (sigma_hat of the estimate under position measurement);
            // under a hold, of the current state as the law would see it.
            sigma: match held {
                Some(_) => self.surface.sigma(&ec),
                None => out.sigma,
            },
            sigma_true: self.surface.sigma(&e),
            u,
            k_s: out.k_s,
            eta,
            u_cmd: out.u,
            g_hat: out.g_hat,
        })
    }

    /// Computes a fresh controller output and rates at the current state `[head, theta]`, for
    /// the hold.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn sample_controller<L: TrackingLaw>(
        &mut self,
        law: &mut L,
        t: f64,
        y: StageHead<THETA>,
        theta: StageTail,
        scratch: &mut Touched,
        held: &mut Held,
    ) -> Result<(), NoRuleFires> {
        held.rates.fill(0.0);
        scratch.clear();
        let s = self.eval(
            law,
            t,
            y,
            theta,
            &mut [0.0; THETA],
            &mut held.rates,
            scratch,
            None,
        )?;
        held.moving.clear();
        held.moving.extend_from_slice(scratch.indices());
        held.out = ControlOutput {
            u: s.u_cmd,
            sigma: s.sigma,
            k_s: s.k_s,
            g_hat: s.g_hat,
        };
        Ok(())
    }
}

/// The laws read the RK4 stage parameters `y + c k` at the firing rules only.
impl Params for StageTail<'_> {
    #[inline(always)]
    fn at(&self, i: usize) -> f64 {
        StageTail::at(self, i)
    }

    #[inline(always)]
    fn gather(&self, out: &mut [f64]) {
        StageTail::gather(self, out)
    }
}

/// The laws mark the rules they wrote rates for; the sparse RK4 updates only those.
impl RuleMarks for Touched {
    #[inline(always)]
    fn mark(&mut self, i: usize) {
        Touched::mark(self, i)
    }

    #[inline(always)]
    fn mark_first(&mut self, n: usize) {
        Touched::mark_first(self, n)
    }
}

/// One RK4 step of the closed loop from `t0` over `dt`, run on a law by
/// [`crate::tracking::controller::Controller::with_law`]: keeps the stage-0 sample in `first`
/// and the first failure in `failure` (zeroing that stage's derivative), and clamps the
/// parameters that moved into `bounds` (one box a group). Its result is false when a
/// parameter that moved was not finite.
pub(super) struct Rk4Step<'a> {
    pub dyn_: &'a mut Dynamics,
    pub rk: &'a mut SparseTailRk4<THETA>,
    pub t0: f64,
    pub dt: f64,
    pub y: &'a mut [f64],
    /// The held controller output, in sampled mode.
    pub held: Option<&'a Held>,
    pub bounds: &'a [[f64; 2]],
    pub first: &'a mut Option<Sample>,
    pub failure: &'a mut Option<NoRuleFires>,
    /// `sum_i b_i u_i^2` over the step's four stages (RK4's weights `1/6, 1/3, 1/3, 1/6`):
    /// the control energy of the step is `dt` times it, by the method's own quadrature.
    pub u2: &'a mut f64,
}

impl WithLaw for Rk4Step<'_> {
    type Out = bool;

    #[inline(always)]
    fn with<L: TrackingLaw>(self, law: &mut L) -> bool {
        integrate(
            self.dyn_,
            law,
            self.rk,
            self.t0,
            self.dt,
            self.y,
            self.held,
            self.bounds,
            self.first,
            self.failure,
            self.u2,
        )
    }
}

/// [`Rk4Step`] on `law`: one function a law, called once a step.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn integrate<L: TrackingLaw>(
    dyn_: &mut Dynamics,
    law: &mut L,
    rk: &mut SparseTailRk4<THETA>,
    t0: f64,
    dt: f64,
    y: &mut [f64],
    held: Option<&Held>,
    bounds: &[[f64; 2]],
    first: &mut Option<Sample>,
    failure: &mut Option<NoRuleFires>,
    u2: &mut f64,
) -> bool {
    // Two instances, so that the continuous one has no hold test in its stages. The stage
    // evaluation stays one function called four times: inlined four times it ran slower
    // (most likely the step then no longer fits the processor's decoded-instruction cache).
    match held {
        Some(h) => rk.step(
            t0,
            dt,
            y,
            L::DENSE,
            bounds,
            |stage, t, y, theta, dh, rates, touched| {
                let result = dyn_.eval(law, t, y, theta, dh, rates, touched, Some(h));
                keep(stage, result, dh, rates, first, failure, u2)
            },
        ),
        None => rk.step(
            t0,
            dt,
            y,
            L::DENSE,
            bounds,
            |stage, t, y, theta, dh, rates, touched| {
                let result = dyn_.eval(law, t, y, theta, dh, rates, touched, None);
                keep(stage, result, dh, rates, first, failure, u2)
            },
        ),
    }
}

/// RK4's weights `b_i`, all positive: its quadrature of `u^2` never falls.
const RK4_WEIGHTS: [f64; 4] = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0];

/// Keeps a stage's result (and its `b_i u_i^2`): the sample of stage 0, or the first failure (zeroing that stage's
/// derivative, head and tail: a dense stage writes its whole tail, and a failed one wrote
/// none of it).
#[inline(always)]
fn keep(
    stage: usize,
    result: Result<Sample, NoRuleFires>,
    dy: &mut [f64; THETA],
    rates: &mut [f64],
    first: &mut Option<Sample>,
    failure: &mut Option<NoRuleFires>,
    u2: &mut f64,
) {
    match result {
        Ok(s) => {
            *u2 += RK4_WEIGHTS[stage] * s.u * s.u;
            if stage == 0 {
                *first = Some(s);
            }
        }
        Err(e) => {
            *dy = [0.0; THETA];
            rates.fill(0.0);
            failure.get_or_insert(e);
        }
    }
}
