//! Controller I (27): `f` unknown and approximated by a fuzzy system, `g` known.

use super::anti_windup::{AdaptationSigma, Limit, Unlimited};
use super::gains::KnownGGain;
use super::{
    AdaptationRates, AdaptiveLaw, ControlInput, ControlOutput, Params, RuleMarks, TrackingLaw,
};
use crate::basis::{Firing, NoRuleFires, Regressor};
use crate::tracking::approximator::Approximator;
use crate::tracking::plant::Plant;
use crate::tracking::sliding_surface::SlidingSurface;

/// Control law (27) with `u_s = -k_s sigma` (32) and `k_s` from (33); adaptation law (25)
/// `theta_f' = Proj(gamma_f sigma xi_f)`.
#[derive(Clone, Debug)]
pub struct FuzzyKnownG {
    /// Sliding surface `s`.
    pub surface: SlidingSurface,
    /// `mu > 0`.
    pub mu: f64,
    /// Adaptation gain `gamma_f > 0`.
    pub gamma_f: f64,
    /// Bounds `[theta_under, theta_bar]` of every component of `theta_f`.
    pub bounds_f: [f64; 2],
    /// The approximator of `f` (the fuzzy system, or a network).
    pub approx: Approximator,
    xi: Regressor,
    /// Scratch: `theta_f` whole, for a dense regressor.
    dense_theta: Vec<f64>,
    /// (33) folded from `d_f`, `eps1`, `eps2` and, with a disturbance, `(d, eps3)`.
    gain: KnownGGain,
    /// The actuator limit and its protection, when both are set.
    pub limit: Option<Limit>,
}

impl FuzzyKnownG {
    /// Controller I on `fuzzy`: `d_f` of (21), `eps = [eps1, eps2]` of (33), and
    /// `disturbance = Some((d, eps3))` when the disturbance term of (33) is in use.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        surface: SlidingSurface,
        mu: f64,
        gamma_f: f64,
        bounds_f: [f64; 2],
        d_f: f64,
        eps: [f64; 2],
        disturbance: Option<(f64, f64)>,
        approx: Approximator,
    ) -> Self {
        let xi = approx.regressor();
        // ||theta_bar - theta_under|| over all m components.
        let width = (approx.units() as f64).sqrt() * (bounds_f[1] - bounds_f[0]);
        let gain = KnownGGain::new(d_f, eps, width, disturbance);
        Self {
            surface,
            mu,
            gamma_f,
            bounds_f,
            dense_theta: vec![0.0; approx.capacity()],
            approx,
            xi,
            gain,
            limit: None,
        }
    }
}

impl FuzzyKnownG {
    /// A self-organising network has grown from `from` to `to` units: `||theta_bar -
    /// theta_under||` of (33)/(50) grows with it, so k_s is refolded.
    pub fn units_changed(&mut self, from: usize, to: usize) {
        self.gain = self.gain.with_width_scaled(to as f64 / from.max(1) as f64);
    }
}

impl TrackingLaw for FuzzyKnownG {
    #[inline(always)]
    fn evaluate<P: Params, M: RuleMarks>(
        &mut self,
        plant: &Plant,
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
    ) -> Result<ControlOutput, NoRuleFires> {
        match self.limit {
            None => self.evaluate_with::<false, P, M, _>(plant, input, rates, Unlimited),
            Some(l) => self.evaluate_with::<false, P, M, _>(plant, input, rates, l),
        }
    }
}

impl AdaptiveLaw for FuzzyKnownG {
    #[inline(always)]
    fn evaluate_with<const DENSE: bool, P: Params, M: RuleMarks, A: AdaptationSigma>(
        &mut self,
        plant: &Plant,
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
        adapt: A,
    ) -> Result<ControlOutput, NoRuleFires> {
        let sigma = self.surface.sigma(&input.e);
        // x_d^(n) - k^T e - mu sigma of (27).
        let known = input.xd_n - self.surface.k_dot_e(&input.e) - self.mu * sigma;
        let g = plant.g(&input.x);
        let (gain, gamma_f, bounds) = (self.gain, self.gamma_f, self.bounds_f);
        let law = |xi: &[(usize, f64)], rates: &mut AdaptationRates<M>| {
            let theta = &input.theta_f;
            // theta_f^T xi (13) and ||xi||^2 in one pass over the firing rules.
            // -0.0 is the exact identity of +, so the first addition compiles away.
            let (mut f_hat, mut norm_sq) = (-0.0, -0.0);
            for &(i, w) in xi {
                f_hat += theta.at(i) * w;
                norm_sq += w * w;
            }
            // (33) with h = ||xi|| ||theta_bar - theta_under||; u_s = -k_s sigma (32).
            let k_s = gain.at(norm_sq);
            let u = ((known - k_s * sigma) - f_hat) / g;
            // (25): theta_f' = Proj(gamma_f sigma xi), with sigma protected under a limit.
            let scale = gamma_f * adapt.of(sigma, u, input.chi);
            for &(i, w) in xi {
                if w > 0.0 {
                    rates.project_f(i, theta.at(i), scale * w, bounds);
                }
            }
            ControlOutput {
                u,
                sigma,
                k_s,
                g_hat: g,
            }
        };
        if DENSE {
            // The same law in loops without indexing: every rule, in order.
            // xi = k h: the sums run on h and are scaled by k once.
            let (h, k) = self.approx.fire_all(&input.x, &mut self.xi)?;
            let theta = &mut self.dense_theta[..h.len()];
            input.theta_f.gather(theta);
            let ([f], norm) = super::dense::dots(h, [theta]);
            let (f_hat, norm_sq) = (k * f, (k * k) * norm);
            let k_s = gain.at(norm_sq);
            let u = ((known - k_s * sigma) - f_hat) / g;
            let scale = gamma_f * adapt.of(sigma, u, input.chi);
            rates.project_f_dense(theta, scale * k, h, bounds);
            return Ok(ControlOutput {
                u,
                sigma,
                k_s,
                g_hat: g,
            });
        }
        Ok(match self.approx.fire(&input.x, &mut self.xi)? {
            Firing::Block(b) => law(&b.pairs(), rates),
            Firing::Sparse(xi) => law(xi.pairs(), rates),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::Bench;
    use super::*;
    use crate::tracking::plant::ElectricDrive;

    pub(crate) fn example_fuzzy() -> Approximator {
        Approximator::Fuzzy(crate::fuzzy::FuzzySystem::new(
            crate::fuzzy::example_partitions(),
        ))
    }

    #[test]
    fn hand_computed_law_and_rate() {
        let plant = Plant::ElectricDrive(ElectricDrive::new(0.1, 10.0));
        let mut c = FuzzyKnownG::new(
            SlidingSurface::new(vec![40.0]),
            250.0,
            5000.0,
            [-200.0, 200.0],
            50.0,
            [50.0, 50.0],
            None,
            example_fuzzy(),
        );
        // x = 0, x' = 2.75: rules 3, 4, 9, 10 fire at 0.25 each; ||xi|| = 0.5.
        let mut theta = vec![0.0; 12];
        theta[3] = 8.0;
        theta[4] = -4.0;
        theta[9] = 200.0; // on the upper bound
        let mut bench = Bench::new(theta, vec![]);
        let out = bench.evaluate(&mut c, &plant, [0.0, 2.75], [0.001, 0.02], 100.0);
        let d = &bench.rate_f;
        let sigma = 40.0 * 0.001 + 0.02;
        let f_hat = 0.25 * (8.0 - 4.0 + 200.0);
        let k_s = 2500.0 / 200.0 + (0.5 * 12f64.sqrt() * 400.0).powi(2) / 200.0;
        let u = (-f_hat - 250.0 * sigma + 100.0 - 40.0 * 0.02 - k_s * sigma) / 100.0;
        assert!((out.k_s - k_s).abs() < 1e-9);
        assert!((out.u - u).abs() < 1e-12);
        let rate = 5000.0 * sigma * 0.25;
        assert!((d[3] - rate).abs() < 1e-12 && (d[4] - rate).abs() < 1e-12);
        assert_eq!(d[9], 0.0, "projection stops theta_9 on its upper bound");
        assert!((d[10] - rate).abs() < 1e-12);
        assert_eq!(d.iter().filter(|v| **v != 0.0).count(), 3);
    }
}
