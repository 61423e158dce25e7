//! Tracking controllers: the ideal law (17), controller I (27) and controller II (44).
//!
//! **Read [`textbook`] first.** It writes each law as the report does: the dense regressor
//! (12), `u_a` and the control law (27)/(42)-(44), `k_s` of (33)/(50) from [`gains`], the
//! adaptation laws (25)/(48) through the projection (14)-(16), in plain loops with no folding.
//! The files beside it are the same laws in the form the inner loop runs: `fuzzy_known_g.rs`
//! and `fuzzy_unknown_g.rs` fold the constants of `k_s` once, read only the rules that fire
//! (the sparse regressor or the 2 x 2 block of [`crate::basis`]) and write the adaptation
//! rates in the same pass; `dense.rs` is their loop over every unit for a network. A
//! randomized test in `textbook.rs` holds the fast laws to the textbook ones. This module
//! holds what they share: the [`TrackingLaw`] interface, the [`Controller`] that dispatches
//! to the law in use once a step ([`Controller::with_law`]) and the anti-windup protections.

pub mod anti_windup;
mod dense;
mod fuzzy_known_g;
mod fuzzy_unknown_g;
pub mod gains;
mod ideal;
pub mod textbook;

pub use fuzzy_known_g::FuzzyKnownG;
pub use fuzzy_unknown_g::FuzzyUnknownG;
pub use ideal::IdealLaw;

use super::plant::Plant;
use crate::basis::NoRuleFires;
use crate::tracking::projection::proj;

/// Read access to a parameter vector `theta`, one rule at a time: the laws read `theta_i`
/// only at the rules that fire. A plain slice is one; the simulation passes the RK4 stage
/// state `y + c k` without forming it.
pub trait Params {
    /// `theta_i`.
    fn at(&self, i: usize) -> f64;

    /// `theta_0 .. theta_(n-1)` into `out` of length `n`: a dense regressor reads them all.
    #[inline(always)]
    fn gather(&self, out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.at(i);
        }
    }
}

impl Params for &[f64] {
    #[inline(always)]
    fn at(&self, i: usize) -> f64 {
        self[i]
    }
}

/// Where a law notes the rules whose rates it wrote, so that the integrator updates only
/// those.
pub trait RuleMarks {
    /// Rule `i`'s rates were written.
    fn mark(&mut self, i: usize);

    /// Rules `0..n` are all written (a dense regressor).
    #[inline(always)]
    fn mark_first(&mut self, n: usize) {
        for i in 0..n {
            self.mark(i);
        }
    }
}

/// Marks nothing: for callers that read the dense rates.
impl RuleMarks for () {
    #[inline(always)]
    fn mark(&mut self, _: usize) {}
}

/// What a controller reads at one instant.
#[derive(Clone, Copy, Debug)]
pub struct ControlInput<P: Params> {
    /// Plant state `[x, x']`.
    pub x: [f64; 2],
    /// Tracking error `e = x - x_d`, `[e, e']`.
    pub e: [f64; 2],
    /// `x_d^(n)`, here `x_d''`.
    pub xd_n: f64,
    /// Current `theta_f` (empty for the ideal law), read at the rules that fire.
    pub theta_f: P,
    /// Current `theta_g` (empty unless the law adapts `g`).
    pub theta_g: P,
    /// The part of `sigma` caused by the actuator limit (the modified sliding variable's
    /// `chi`; zero unless that protection is on).
    pub chi: f64,
}

/// Where a law writes its adaptation rates `theta_f'` and `theta_g'`: at the rules that fire
/// only, each marked in `touched`. Every other entry is zero on entry and stays so.
#[derive(Debug)]
pub struct AdaptationRates<'a, M: RuleMarks> {
    /// `theta_f'`, as long as `theta_f`.
    pub theta_f: &'a mut [f64],
    /// `theta_g'`, as long as `theta_g` (empty unless the law adapts `g`).
    pub theta_g: &'a mut [f64],
    /// The rules whose rates were written.
    pub touched: &'a mut M,
}

impl<M: RuleMarks> AdaptationRates<'_, M> {
    /// Rule `i` of `theta_f'`: `Proj(alpha)` (14) at `theta_f_i = theta`.
    #[inline(always)]
    pub fn project_f(&mut self, i: usize, theta: f64, alpha: f64, bounds: [f64; 2]) {
        self.theta_f[i] = proj(theta, alpha, bounds[0], bounds[1]);
        self.touched.mark(i);
    }

    /// Rule `i` of `theta_f'` and `theta_g'`: `Proj(alpha)` (14) at `theta = [theta_f_i,
    /// theta_g_i]` for `alpha = [alpha_f, alpha_g]`.
    #[inline(always)]
    pub fn project_fg(&mut self, i: usize, theta: [f64; 2], alpha: [f64; 2], b: [[f64; 2]; 2]) {
        self.theta_f[i] = proj(theta[0], alpha[0], b[0][0], b[0][1]);
        self.theta_g[i] = proj(theta[1], alpha[1], b[1][0], b[1][1]);
        self.touched.mark(i);
    }

    /// Every rule `i < xi.len()` of `theta_f'`: `Proj(scale xi_i)` (14) at `theta[i]`, for a
    /// dense regressor `xi`; the same values as [`Self::project_f`] rule by rule.
    #[inline(always)]
    pub fn project_f_dense(&mut self, theta: &[f64], scale: f64, xi: &[f64], b: [f64; 2]) {
        self.touched.mark_first(xi.len());
        dense::project(&mut self.theta_f[..xi.len()], theta, scale, xi, b);
    }

    /// Every rule `i < xi.len()` of `theta_f'` and `theta_g'`: `Proj(scale_f xi_i)` and
    /// `Proj(scale_g xi_i)` (14) at `theta_f[i]`, `theta_g[i]`, for a dense regressor `xi`.
    #[inline(always)]
    pub fn project_fg_dense(
        &mut self,
        theta: [&[f64]; 2],
        scale: [f64; 2],
        xi: &[f64],
        b: [[f64; 2]; 2],
    ) {
        self.touched.mark_first(xi.len());
        dense::project(&mut self.theta_f[..xi.len()], theta[0], scale[0], xi, b[0]);
        dense::project(&mut self.theta_g[..xi.len()], theta[1], scale[1], xi, b[1]);
    }
}

/// What a controller computes at one instant, besides the adaptation rates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ControlOutput {
    /// Control `u` before any actuator limit.
    pub u: f64,
    /// Sliding variable `sigma = s e`.
    pub sigma: f64,
    /// Robust gain `k_s` in use (zero for the ideal law).
    pub k_s: f64,
    /// The law's value of `g`: the known `g` (the ideal law, controller I) or `theta_g^T xi`.
    pub g_hat: f64,
}

/// One interface for every tracking controller.
pub trait TrackingLaw {
    /// True when the law runs over the dense regressor of every unit
    /// ([`crate::tracking::approximator::Approximator::fire_all`]) and writes every rate: the
    /// integrator then updates the whole parameter tail.
    const DENSE: bool = false;

    /// Computes `u`, and writes `theta_f'` and `theta_g'` at the rules that fire.
    fn evaluate<P: Params, M: RuleMarks>(
        &mut self,
        plant: &Plant,
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
    ) -> Result<ControlOutput, NoRuleFires>;
}

/// A law whose adaptation reads `sigma` through an [`anti_windup::AdaptationSigma`]: the
/// simulation picks the reading once per step, so each stage runs one compiled version of the
/// law (with the limit, or without a test of it).
pub trait AdaptiveLaw {
    /// The law with the adaptation's `sigma` read through `adapt`; with `DENSE`, over the
    /// dense regressor (the same values, in loops over every unit).
    fn evaluate_with<const DENSE: bool, P: Params, M: RuleMarks, A: anti_windup::AdaptationSigma>(
        &mut self,
        plant: &Plant,
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
        adapt: A,
    ) -> Result<ControlOutput, NoRuleFires>;
}

/// A law with its adaptation's reading of `sigma` fixed for a step, and with `DENSE` its
/// choice of the dense regressor: each combination is its own compiled stage, so the fuzzy
/// system's stage carries no code of the networks'.
pub struct Adapted<'a, L, A, const DENSE: bool> {
    /// The law.
    pub law: &'a mut L,
    /// How its adaptation reads `sigma`.
    pub adapt: A,
}

impl<L: AdaptiveLaw, A: anti_windup::AdaptationSigma, const DENSE: bool> TrackingLaw
    for Adapted<'_, L, A, DENSE>
{
    const DENSE: bool = DENSE;

    #[inline(always)]
    fn evaluate<P: Params, M: RuleMarks>(
        &mut self,
        plant: &Plant,
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
    ) -> Result<ControlOutput, NoRuleFires> {
        self.law
            .evaluate_with::<DENSE, P, M, A>(plant, input, rates, self.adapt)
    }
}

/// The controllers, dispatched without a vtable in the inner loop.
#[derive(Clone, Debug)]
pub enum Controller {
    /// The ideal law (17), with the true `f` and `g`.
    Ideal(IdealLaw),
    /// Controller I (27): `f` unknown, `g` known.
    FuzzyKnownG(FuzzyKnownG),
    /// Controller II (44): `f` and `g` unknown.
    FuzzyUnknownG(FuzzyUnknownG),
}

impl Controller {
    /// The approximator of the law, if it has one.
    pub fn approximator_mut(&mut self) -> Option<&mut crate::tracking::approximator::Approximator> {
        match self {
            Controller::Ideal(_) => None,
            Controller::FuzzyKnownG(c) => Some(&mut c.approx),
            Controller::FuzzyUnknownG(c) => Some(&mut c.approx),
        }
    }

    /// The approximator of the law, if it has one.
    pub fn approximator(&self) -> Option<&crate::tracking::approximator::Approximator> {
        match self {
            Controller::Ideal(_) => None,
            Controller::FuzzyKnownG(c) => Some(&c.approx),
            Controller::FuzzyUnknownG(c) => Some(&c.approx),
        }
    }

    /// The actuator limit and its protection, for the adaptation laws.
    pub fn set_limit(&mut self, limit: Option<anti_windup::Limit>) {
        match self {
            Controller::Ideal(_) => {}
            Controller::FuzzyKnownG(c) => c.limit = limit,
            Controller::FuzzyUnknownG(c) => c.limit = limit,
        }
    }

    /// The rate `-lambda` at which the law pulls `sigma` back, `d(sigma')/d(sigma)` of the
    /// closed loop through `u`, at a sample with robust gain `k_s` on a plant whose `g` is
    /// `g`: the loop's one stiff mode, real. `mu` for the ideal law (17) (`sigma' = -mu
    /// sigma`), `mu + k_s` for controller I ((27) with (32): `g u` carries `-(mu + k_s)
    /// sigma`), `g (mu / g_lower + k_s)` for controller II ((44), (47)). Zero while the
    /// actuator saturates, when `u` does not follow `sigma`.
    pub fn sigma_gain(&self, k_s: f64, g: f64, saturated: bool) -> f64 {
        if saturated {
            return 0.0;
        }
        match self {
            Controller::Ideal(c) => c.mu,
            Controller::FuzzyKnownG(c) => c.mu + k_s,
            Controller::FuzzyUnknownG(c) => g * (c.mu_over_g_lower() + k_s),
        }
    }

    /// A self-organising network grew from `from` to `to` units: the law refolds k_s.
    pub fn units_changed(&mut self, from: usize, to: usize) {
        match self {
            Controller::Ideal(_) => {}
            Controller::FuzzyKnownG(c) => c.units_changed(from, to),
            Controller::FuzzyUnknownG(c) => c.units_changed(from, to),
        }
    }
}

/// An operation on the law in the form a step's stages evaluate it (one RK4 step, one
/// controller sample, one right-hand side): [`Controller::with_law`] runs it on the law's own
/// type, so each law compiles its own copy and the stages make no call through a vtable.
pub trait WithLaw {
    /// What the operation returns.
    type Out;
    /// Runs the operation on `law`.
    fn with<L: TrackingLaw>(self, law: &mut L) -> Self::Out;
}

impl Controller {
    /// Runs `op` on the law as its stages evaluate it: the ideal law as it is; an adaptive law
    /// with its adaptation's reading of `sigma` fixed (the anti-windup protection, or none)
    /// and, when `DENSE` and its approximator asks for it, over the dense regressor. One match
    /// a step, then the law's own type in every stage.
    #[inline(always)]
    pub fn with_law<const DENSE: bool, W: WithLaw>(&mut self, op: W) -> W::Out {
        match self {
            Controller::Ideal(c) => op.with(c),
            Controller::FuzzyKnownG(c) => {
                let (limit, dense) = (c.limit, DENSE && c.approx.dense());
                with_adapted(c, limit, dense, op)
            }
            Controller::FuzzyUnknownG(c) => {
                let (limit, dense) = (c.limit, DENSE && c.approx.dense());
                with_adapted(c, limit, dense, op)
            }
        }
    }
}

impl Controller {
    /// [`Self::with_law`] compiled once for each law: the law's own type, its limit tested
    /// where it is read (a branch an evaluation) and the sparse regressor, instead of one copy
    /// for each combination of limit and regressor. For the evaluations of a row, a sample and
    /// the error-controlled methods' right-hand side (whose step is itself compiled once);
    /// the fixed step's stages keep [`Self::with_law`] (the module's size, issue 27).
    pub fn with_law_once<W: WithLaw>(&mut self, op: W) -> W::Out {
        match self {
            Controller::Ideal(c) => op.with(c),
            Controller::FuzzyKnownG(c) => {
                let limit = c.limit;
                op.with(&mut Adapted::<_, _, false> {
                    law: c,
                    adapt: limit,
                })
            }
            Controller::FuzzyUnknownG(c) => {
                let limit = c.limit;
                op.with(&mut Adapted::<_, _, false> {
                    law: c,
                    adapt: limit,
                })
            }
        }
    }
}

/// `op` on the adaptive `law` with its reading of `sigma` (`limit`) and regressor (`dense`).
#[inline(always)]
fn with_adapted<L: AdaptiveLaw, W: WithLaw>(
    law: &mut L,
    limit: Option<anti_windup::Limit>,
    dense: bool,
    op: W,
) -> W::Out {
    use anti_windup::Unlimited;
    match (limit, dense) {
        (None, true) => op.with(&mut Adapted::<_, _, true> {
            law,
            adapt: Unlimited,
        }),
        (None, false) => op.with(&mut Adapted::<_, _, false> {
            law,
            adapt: Unlimited,
        }),
        (Some(l), true) => op.with(&mut Adapted::<_, _, true> { law, adapt: l }),
        (Some(l), false) => op.with(&mut Adapted::<_, _, false> { law, adapt: l }),
    }
}

/// Static dispatch to the law in use; the simulation matches once per step instead and calls
/// the law's own type ([`Controller::with_law`]).
impl TrackingLaw for Controller {
    #[inline]
    fn evaluate<P: Params, M: RuleMarks>(
        &mut self,
        plant: &Plant,
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
    ) -> Result<ControlOutput, NoRuleFires> {
        match self {
            Controller::Ideal(c) => c.evaluate(plant, input, rates),
            Controller::FuzzyKnownG(c) => c.evaluate(plant, input, rates),
            Controller::FuzzyUnknownG(c) => c.evaluate(plant, input, rates),
        }
    }
}

#[cfg(test)]
pub(crate) mod test_support {
    use super::*;

    /// Parameter vectors and rate buffers for calling a law outside a simulation.
    pub(crate) struct Bench {
        pub theta_f: Vec<f64>,
        pub theta_g: Vec<f64>,
        pub rate_f: Vec<f64>,
        pub rate_g: Vec<f64>,
        /// `chi` of the modified sliding variable.
        pub chi: f64,
    }

    impl Bench {
        pub(crate) fn new(theta_f: Vec<f64>, theta_g: Vec<f64>) -> Self {
            Self {
                rate_f: vec![0.0; theta_f.len()],
                rate_g: vec![0.0; theta_g.len()],
                theta_f,
                theta_g,
                chi: 0.0,
            }
        }

        /// Evaluates `law` at `x`, `e`, `xd_n` on these parameters.
        pub(crate) fn evaluate(
            &mut self,
            law: &mut impl TrackingLaw,
            plant: &Plant,
            x: [f64; 2],
            e: [f64; 2],
            xd_n: f64,
        ) -> ControlOutput {
            let input = ControlInput {
                x,
                e,
                xd_n,
                theta_f: self.theta_f.as_slice(),
                theta_g: self.theta_g.as_slice(),
                chi: self.chi,
            };
            let mut rates = AdaptationRates {
                theta_f: &mut self.rate_f,
                theta_g: &mut self.rate_g,
                touched: &mut (),
            };
            law.evaluate(plant, &input, &mut rates).unwrap()
        }
    }
}
