//! Tracking controllers: the ideal law (17), controller I (27) and controller II (44).

mod fuzzy_known_g;
mod fuzzy_unknown_g;
pub mod gains;
mod ideal;

pub use fuzzy_known_g::FuzzyKnownG;
pub use fuzzy_unknown_g::FuzzyUnknownG;
pub use ideal::IdealLaw;

use super::plant::Plant;
use crate::fuzzy::{NoRuleFires, Regressor};

/// What a controller reads at one instant.
#[derive(Clone, Copy, Debug)]
pub struct ControlInput<'a> {
    /// Plant state `[x, x']`.
    pub x: [f64; 2],
    /// Tracking error `e = x - x_d`, `[e, e']`.
    pub e: [f64; 2],
    /// `x_d^(n)`, here `x_d''`.
    pub xd_n: f64,
    /// Current `theta_f` (empty for the ideal law).
    pub theta_f: &'a [f64],
    /// Current `theta_g` (empty unless the law adapts `g`).
    pub theta_g: &'a [f64],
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
    /// Computes `u`, and writes `theta_f'` and `theta_g'` (as long as the parameter vectors)
    /// at the entries of the rules that fire (see [`Controller::regressor`]); the other
    /// entries are zero on entry and are left alone.
    fn evaluate(
        &mut self,
        plant: &Plant,
        input: &ControlInput,
        dtheta_f: &mut [f64],
        dtheta_g: &mut [f64],
    ) -> Result<ControlOutput, NoRuleFires>;

    /// The regressor of the last evaluation, whose firing rules are the entries of `theta_f'`
    /// and `theta_g'` it wrote; `None` for a law that adapts nothing.
    fn regressor(&self) -> Option<&Regressor> {
        None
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
        dtheta_f: &mut [f64],
        dtheta_g: &mut [f64],
    ) -> Result<ControlOutput, NoRuleFires> {
        match self {
            Controller::Ideal(c) => c.evaluate(plant, input, dtheta_f, dtheta_g),
            Controller::FuzzyKnownG(c) => c.evaluate(plant, input, dtheta_f, dtheta_g),
            Controller::FuzzyUnknownG(c) => c.evaluate(plant, input, dtheta_f, dtheta_g),
        }
    }

    #[inline]
    fn regressor(&self) -> Option<&Regressor> {
        match self {
            Controller::Ideal(_) => None,
            Controller::FuzzyKnownG(c) => Some(c.regressor()),
            Controller::FuzzyUnknownG(c) => Some(c.regressor()),
        }
    }
}

/// Writes `Proj_theta(scale * xi)` (14)-(16) into `out` for the adaptation laws (25) and
/// (42), at the rules that fire only: elsewhere the rate is zero, and `out` is left as it is.
#[inline]
pub(crate) fn projected_rate(
    xi: &Regressor,
    scale: f64,
    theta: &[f64],
    bounds: [f64; 2],
    out: &mut [f64],
) {
    for (i, w) in xi.firing() {
        out[i] = crate::projection::proj(theta[i], scale * w, bounds[0], bounds[1]);
    }
}
