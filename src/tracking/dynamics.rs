//! The closed loop's right-hand side: plant (9), reference model, disturbance and the law
//! evaluated at one RK4 stage, and one RK4 step of it.

use super::controller::{ControlInput, ControlOutput, TrackingLaw};
use super::plant::Plant;
use super::reference::Reference;
use super::summary::Sample;
use crate::fuzzy::NoRuleFires;
use crate::integrator::{SparseTailRk4, Touched};
use crate::signals::{HeldLevel, Signal};
use crate::sliding_surface::SlidingSurface;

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
}

/// Offset of `theta_f` in the state vector `[x, x', x_d, x_d', theta_f.., theta_g..]`.
pub(super) const THETA: usize = 4;

impl Dynamics {
    /// Reads the piecewise-constant inputs for the step whose midpoint is `t_mid`.
    #[inline]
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

    /// Writes `y'` at stage time `t` (inside the step set up by [`Self::begin_step`]) and
    /// returns the sample at that instant. The adaptation rates are written and marked in
    /// `touched` only where they may be non-zero (the rules that fire); the other entries of
    /// `dy` are left alone. With `held`, `u` and the adaptation rates are the held ones.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn eval<L: TrackingLaw>(
        &mut self,
        law: &mut L,
        t: f64,
        y: &[f64],
        dy: &mut [f64],
        touched: &mut Touched,
        held: Option<&Held>,
    ) -> Result<Sample, NoRuleFires> {
        let x = [y[0], y[1]];
        // The plant's f and g depend on the state alone: issued first, they overlap with the
        // controller's dependency chain.
        let (f, g) = (self.plant.f(&x), self.plant.g(&x));
        let w = self.step_w.unwrap_or_else(|| self.reference.input(t));
        let xd = self.reference.desired(t, [y[2], y[3]], w);
        let e = [x[0] - xd[0], x[1] - xd[1]];
        let (head, rates) = dy.split_at_mut(THETA);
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
                let theta = &y[THETA..];
                let input = ControlInput {
                    x,
                    e,
                    xd_n: xd[2],
                    theta_f: &theta[..self.m_f],
                    theta_g: &theta[self.m_f..],
                };
                let out = law.evaluate(&self.plant, &input, df, dg)?;
                if let Some(xi) = law.regressor() {
                    for (i, _) in xi.firing() {
                        touched.mark(i);
                    }
                }
                out
            }
        };
        let u = match self.u_max {
            Some(m) => out.u.clamp(-m, m),
            None => out.u,
        };
        let eta = self.step_eta.unwrap_or_else(|| self.disturbance.value(t));
        head[0] = x[1];
        head[1] = f + g * u + eta; // (9)
        let dr = self.reference.state_derivative(xd);
        head[2] = dr[0];
        head[3] = dr[1];
        Ok(Sample {
            t,
            x: x[0],
            x_dot: x[1],
            x_d: xd[0],
            e: e[0],
            sigma: match held {
                Some(_) => self.surface.sigma(&e),
                None => out.sigma,
            },
            u,
            k_s: out.k_s,
            eta,
        })
    }

    /// Computes a fresh controller output and rates at the current state, for the hold.
    pub(super) fn sample_controller<L: TrackingLaw>(
        &mut self,
        law: &mut L,
        t: f64,
        y: &[f64],
        dy: &mut [f64],
        scratch: &mut Touched,
        held: &mut Held,
    ) -> Result<(), NoRuleFires> {
        dy.fill(0.0);
        scratch.clear();
        let s = self.eval(law, t, y, dy, scratch, None)?;
        held.rates.copy_from_slice(&dy[THETA..]);
        held.moving.clear();
        held.moving.extend_from_slice(scratch.indices());
        held.out = ControlOutput {
            u: s.u,
            sigma: s.sigma,
            k_s: s.k_s,
        };
        Ok(())
    }
}

/// One RK4 step of the closed loop under `law`: keeps the stage-0 sample in `first` and the
/// first failure in `failure` (zeroing that stage's derivative).
#[inline]
#[allow(clippy::too_many_arguments)]
pub(super) fn integrate<L: TrackingLaw>(
    dyn_: &mut Dynamics,
    law: &mut L,
    rk: &mut SparseTailRk4,
    t0: f64,
    dt: f64,
    y: &mut [f64],
    held: Option<&Held>,
    first: &mut Option<Sample>,
    failure: &mut Option<NoRuleFires>,
) {
    // Two instances, so that the continuous one has no hold test in its stages.
    match held {
        Some(h) => rk.step(t0, dt, y, |stage, t, y, dy, touched| {
            keep(
                stage,
                dyn_.eval(law, t, y, dy, touched, Some(h)),
                dy,
                first,
                failure,
            )
        }),
        None => rk.step(t0, dt, y, |stage, t, y, dy, touched| {
            keep(
                stage,
                dyn_.eval(law, t, y, dy, touched, None),
                dy,
                first,
                failure,
            )
        }),
    }
}

/// Keeps a stage's result: the sample of stage 0, or the first failure (zeroing the head of
/// that stage's derivative; the fuzzy system failed before any rate was written).
#[inline(always)]
fn keep(
    stage: usize,
    result: Result<Sample, NoRuleFires>,
    dy: &mut [f64],
    first: &mut Option<Sample>,
    failure: &mut Option<NoRuleFires>,
) {
    match result {
        Ok(s) => {
            if stage == 0 {
                *first = Some(s);
            }
        }
        Err(e) => {
            dy[..THETA].fill(0.0);
            failure.get_or_insert(e);
        }
    }
}
