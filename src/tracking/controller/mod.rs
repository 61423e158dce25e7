//! Tracking controllers: the ideal law (17), controller I (27) and controller II (44).

mod fuzzy_known_g;
mod fuzzy_unknown_g;
pub mod gains;
mod ideal;

pub use fuzzy_known_g::FuzzyKnownG;
pub use fuzzy_unknown_g::FuzzyUnknownG;
pub use ideal::IdealLaw;

use super::plant::Plant;
use crate::fuzzy::NoRuleFires;
use crate::integrator::{StageTail, Touched};
use crate::tracking::projection::proj;

/// What a controller reads at one instant.
#[derive(Clone, Copy, Debug)]
pub struct ControlInput<'a> {
    /// Plant state `[x, x']`.
    pub x: [f64; 2],
    /// Tracking error `e = x - x_d`, `[e, e']`.
    pub e: [f64; 2],
    /// `x_d^(n)`, here `x_d''`.
    pub xd_n: f64,
    /// Current `theta_f` (empty for the ideal law), read at the rules that fire.
    pub theta_f: StageTail<'a>,
    /// Current `theta_g` (empty unless the law adapts `g`).
    pub theta_g: StageTail<'a>,
}

/// Where a law writes its adaptation rates `theta_f'` and `theta_g'`: at the rules that fire
/// only, each marked in `touched`. Every other entry is zero on entry and stays so.
#[derive(Debug)]
pub struct AdaptationRates<'a> {
    /// `theta_f'`, as long as `theta_f`.
    pub theta_f: &'a mut [f64],
    /// `theta_g'`, as long as `theta_g` (empty unless the law adapts `g`).
    pub theta_g: &'a mut [f64],
    /// The rules whose rates were written.
    pub touched: &'a mut Touched,
}

impl AdaptationRates<'_> {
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
}

/// One interface for every tracking controller.
pub trait TrackingLaw {
    /// Computes `u`, and writes `theta_f'` and `theta_g'` at the rules that fire.
    fn evaluate(
        &mut self,
        plant: &Plant,
        input: &ControlInput,
        rates: &mut AdaptationRates,
    ) -> Result<ControlOutput, NoRuleFires>;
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
    /// The fuzzy system of the law, if it has one.
    pub fn fuzzy_mut(&mut self) -> Option<&mut crate::fuzzy::FuzzySystem> {
        match self {
            Controller::Ideal(_) => None,
            Controller::FuzzyKnownG(c) => Some(&mut c.fuzzy),
            Controller::FuzzyUnknownG(c) => Some(&mut c.fuzzy),
        }
    }
}

/// Static dispatch to the law in use; the simulation matches once per step instead and calls
/// the law's own type.
impl TrackingLaw for Controller {
    #[inline]
    fn evaluate(
        &mut self,
        plant: &Plant,
        input: &ControlInput,
        rates: &mut AdaptationRates,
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
        zeros: Vec<f64>,
        pub rate_f: Vec<f64>,
        pub rate_g: Vec<f64>,
        pub touched: Touched,
    }

    impl Bench {
        pub(crate) fn new(theta_f: Vec<f64>, theta_g: Vec<f64>) -> Self {
            let n = theta_f.len().max(theta_g.len());
            Self {
                rate_f: vec![0.0; theta_f.len()],
                rate_g: vec![0.0; theta_g.len()],
                zeros: vec![0.0; n],
                touched: Touched::new(n),
                theta_f,
                theta_g,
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
                theta_f: StageTail::new(&self.theta_f, &self.zeros[..self.theta_f.len()], 0.0),
                theta_g: StageTail::new(&self.theta_g, &self.zeros[..self.theta_g.len()], 0.0),
            };
            let mut rates = AdaptationRates {
                theta_f: &mut self.rate_f,
                theta_g: &mut self.rate_g,
                touched: &mut self.touched,
            };
            law.evaluate(plant, &input, &mut rates).unwrap()
        }
    }
}
