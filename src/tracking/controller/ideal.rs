//! The ideal law (17), which knows the true `f` and `g`: the baseline the fuzzy laws approach.

use super::{AdaptationRates, ControlInput, ControlOutput, Params, RuleMarks, TrackingLaw};
use crate::basis::NoRuleFires;
use crate::tracking::plant::Plant;
use crate::tracking::sliding_surface::SlidingSurface;

/// `u* = (1/g) (-f - mu sigma + x_d^(n) - k^T e)` (17); with `eta = 0` it gives
/// `V' = -mu sigma^2` (19).
#[derive(Clone, Debug)]
pub struct IdealLaw {
    /// Sliding surface `s`.
    pub surface: SlidingSurface,
    /// `mu > 0`.
    pub mu: f64,
}

impl TrackingLaw for IdealLaw {
    #[inline]
    fn evaluate<P: Params, M: RuleMarks>(
        &mut self,
        plant: &Plant,
        input: &ControlInput<P>,
        _rates: &mut AdaptationRates<M>,
    ) -> Result<ControlOutput, NoRuleFires> {
        let sigma = self.surface.sigma(&input.e);
        let kte = self.surface.k_dot_e(&input.e);
        let g = plant.g(&input.x);
        let u = (-plant.f(&input.x) - self.mu * sigma + input.xd_n - kte) / g;
        Ok(ControlOutput {
            u,
            sigma,
            k_s: 0.0,
            g_hat: g,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::Bench;
    use super::*;
    use crate::tracking::plant::ElectricDrive;

    #[test]
    fn hand_computed_value() {
        let plant = Plant::ElectricDrive(ElectricDrive::new(0.1, 10.0));
        let mut law = IdealLaw {
            surface: SlidingSurface::new(vec![40.0]),
            mu: 250.0,
        };
        let mut bench = Bench::new(vec![], vec![]);
        let out = bench.evaluate(&mut law, &plant, [0.1, 0.2], [0.01, -0.1], 30.0);
        let f = -50.0 * 1.0f64.atan();
        let sigma = 40.0 * 0.01 - 0.1;
        let expect = (-f - 250.0 * sigma + 30.0 - 40.0 * -0.1) / 100.0;
        assert!((out.sigma - sigma).abs() < 1e-15);
        assert!((out.u - expect).abs() < 1e-12);
        // Closed loop: sigma' = f + g u - x_d'' + k^T e = -mu sigma (19).
        let sigma_dot = f + 100.0 * out.u - 30.0 + 40.0 * -0.1;
        assert!((sigma_dot + 250.0 * sigma).abs() < 1e-9);
    }
}
