//! Controller II (44): `f` and `g` both unknown, each approximated by a fuzzy system.

use super::anti_windup::{AdaptationSigma, Limit, Unlimited};
use super::gains::UnknownGGain;
use super::{
    AdaptationRates, AdaptiveLaw, ControlInput, ControlOutput, Params, RuleMarks, TrackingLaw,
};
use crate::basis::{Firing, NoRuleFires, Regressor};
use crate::tracking::approximator::Approximator;
use crate::tracking::plant::Plant;
use crate::tracking::sliding_surface::SlidingSurface;

/// Control law (44), i.e. `u = u_a - (1/g_lower) mu sigma + u_s` (47) with `u_a` from (42),
/// `u_s = -k_s sigma` and `k_s` from (50); adaptation laws `theta_f' = Proj(gamma_f sigma xi_f)`
/// and `theta_g' = Proj(gamma_g sigma xi_g u_a)`, as in (48).
///
/// `theta_f` and `theta_g` use the same fuzzy sets (as in the report's Example 2), so one
/// regressor serves both: `xi_f = xi_g = xi`.
#[derive(Clone, Debug)]
pub struct FuzzyUnknownG {
    /// Sliding surface `s`.
    pub surface: SlidingSurface,
    /// Adaptation gains `gamma_f`, `gamma_g`.
    pub gamma: [f64; 2],
    /// Bounds of every component of `theta_f`.
    pub bounds_f: [f64; 2],
    /// Bounds of every component of `theta_g`; the lower one is positive.
    pub bounds_g: [f64; 2],
    /// The approximator of `f` and `g` (the fuzzy system, or a network).
    pub approx: Approximator,
    xi: Regressor,
    /// (50) folded from `d_f`, `d_g`, `eps1..eps3`, `g_lower` and `(d, eps4)`.
    gain: UnknownGGain,
    /// `mu / g_lower` of (44).
    mu_over_g_lower: f64,
    /// Scratch: `[theta_f, theta_g]` at the firing rules.
    theta_at: Vec<[f64; 2]>,
    /// Scratch: `theta_f` and `theta_g` whole, for a dense regressor.
    dense_theta: [Vec<f64>; 2],
    /// The actuator limit and its protection, when both are set.
    pub limit: Option<Limit>,
}

impl FuzzyUnknownG {
    /// `mu / g_lower` of (44).
    pub fn mu_over_g_lower(&self) -> f64 {
        self.mu_over_g_lower
    }

    /// Controller II on `fuzzy`: `d_fg = [d_f, d_g]` of (21), (40), `eps = [eps1, eps2, eps3]`
    /// of (50), `disturbance = Some((d, eps4))` when its term is in use, and `g_lower`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        surface: SlidingSurface,
        mu: f64,
        gamma: [f64; 2],
        bounds_f: [f64; 2],
        bounds_g: [f64; 2],
        d_fg: [f64; 2],
        eps: [f64; 3],
        disturbance: Option<(f64, f64)>,
        g_lower: f64,
        approx: Approximator,
    ) -> Self {
        let xi = approx.regressor();
        let root_m = (approx.units() as f64).sqrt();
        let widths = [
            root_m * (bounds_f[1] - bounds_f[0]),
            root_m * (bounds_g[1] - bounds_g[0]),
        ];
        let gain = UnknownGGain::new(d_fg, eps, widths, g_lower, disturbance);
        Self {
            surface,
            gamma,
            bounds_f,
            bounds_g,
            theta_at: vec![[0.0; 2]; approx.capacity()],
            dense_theta: [vec![0.0; approx.capacity()], vec![0.0; approx.capacity()]],
            approx,
            xi,
            gain,
            mu_over_g_lower: mu / g_lower,
            limit: None,
        }
    }
}

impl FuzzyUnknownG {
    /// A self-organising network has grown from `from` to `to` units: `||theta_bar -
    /// theta_under||` of (33)/(50) grows with it, so k_s is refolded.
    pub fn units_changed(&mut self, from: usize, to: usize) {
        self.gain = self.gain.with_width_scaled(to as f64 / from.max(1) as f64);
    }
}

impl TrackingLaw for FuzzyUnknownG {
    #[inline(always)]
    fn evaluate<P: Params, M: RuleMarks>(
        &mut self,
        _plant: &Plant,
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
    ) -> Result<ControlOutput, NoRuleFires> {
        match self.limit {
            None => self.evaluate_with::<false, P, M, _>(_plant, input, rates, Unlimited),
            Some(l) => self.evaluate_with::<false, P, M, _>(_plant, input, rates, l),
        }
    }
}

impl AdaptiveLaw for FuzzyUnknownG {
    #[inline(always)]
    fn evaluate_with<const DENSE: bool, P: Params, M: RuleMarks, A: AdaptationSigma>(
        &mut self,
        _plant: &Plant,
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
        adapt: A,
    ) -> Result<ControlOutput, NoRuleFires> {
        self.learnt_with::<DENSE, P, M, A>(input, rates, adapt)
    }
}

impl FuzzyUnknownG {
    /// Control law (44) and adaptation (48) on a plant outside the tracking lab: controller II
    /// reads neither `f` nor `g` of its plant (both are learnt), so the vehicle's ESC (issue
    /// 30) calls it with the yaw's tracking error. Over the dense regressor when the
    /// approximator is a network.
    pub fn evaluate_learnt<P: Params, M: RuleMarks>(
        &mut self,
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
    ) -> Result<ControlOutput, NoRuleFires> {
        match (self.limit, self.approx.dense()) {
            (None, false) => self.learnt_with::<false, P, M, _>(input, rates, Unlimited),
            (None, true) => self.learnt_with::<true, P, M, _>(input, rates, Unlimited),
            (Some(l), false) => self.learnt_with::<false, P, M, _>(input, rates, l),
            (Some(l), true) => self.learnt_with::<true, P, M, _>(input, rates, l),
        }
    }

    #[inline(always)]
    fn learnt_with<const DENSE: bool, P: Params, M: RuleMarks, A: AdaptationSigma>(
        &mut self,
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
        adapt: A,
    ) -> Result<ControlOutput, NoRuleFires> {
        let sigma = self.surface.sigma(&input.e);
        let kte = self.surface.k_dot_e(&input.e);
        let Self {
            approx,
            xi,
            theta_at,
            dense_theta,
            ..
        } = self;
        let law = Law {
            sigma,
            // x_d^(n) - k^T e of (42).
            reference: input.xd_n - kte,
            gamma: self.gamma,
            bounds: [self.bounds_f, self.bounds_g],
            gain: &self.gain,
            mu_over_g_lower: self.mu_over_g_lower,
            adapt,
        };
        if DENSE {
            let (g, k) = approx.fire_all(&input.x, xi)?;
            return Ok(law.dense(g, k, dense_theta, input, rates));
        }
        Ok(match approx.fire(&input.x, xi)? {
            Firing::Block(b) => law.at(&b.pairs(), &mut [[0.0; 2]; 4], input, rates),
            Firing::Sparse(xi) => law.at(xi.pairs(), theta_at, input, rates),
        })
    }
}

/// (44) and (48) at one instant, given `sigma`.
struct Law<'a, A: AdaptationSigma> {
    sigma: f64,
    reference: f64,
    gamma: [f64; 2],
    bounds: [[f64; 2]; 2],
    gain: &'a UnknownGGain,
    mu_over_g_lower: f64,
    adapt: A,
}

impl<A: AdaptationSigma> Law<'_, A> {
    /// The law on the firing rules `xi` (pairs with `xi = 0` write no rate); `theta_at` holds
    /// room for the parameters at those rules.
    #[inline(always)]
    fn at<P: Params, M: RuleMarks>(
        &self,
        xi: &[(usize, f64)],
        theta_at: &mut [[f64; 2]],
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
    ) -> ControlOutput {
        let (tf, tg) = (&input.theta_f, &input.theta_g);
        // theta_f^T xi, theta_g^T xi (13) and ||xi||^2 in one pass over the firing rules.
        // -0.0 is the exact identity of +, so the first addition compiles away.
        let (mut f_hat, mut g_hat, mut norm_sq) = (-0.0, -0.0, -0.0);
        for (&(i, w), a) in xi.iter().zip(theta_at.iter_mut()) {
            *a = [tf.at(i), tg.at(i)];
            f_hat += a[0] * w;
            g_hat += a[1] * w;
            norm_sq += w * w;
        }
        let (out, [scale_f, scale_g]) = self.output(f_hat, g_hat, norm_sq, input.chi);
        for (&(i, w), &a) in xi.iter().zip(theta_at.iter()) {
            if w > 0.0 {
                rates.project_fg(i, a, [scale_f * w, scale_g * w], self.bounds);
            }
        }
        out
    }

    /// The law on a dense regressor `xi = k g` (every rule, in order); `theta` holds room for
    /// `theta_f` and `theta_g` whole. The same values as [`Self::at`] on `xi`'s positive
    /// entries to round-off, in loops without indexing; the sums run on `g` and are scaled by
    /// `k` once.
    #[inline(always)]
    fn dense<P: Params, M: RuleMarks>(
        &self,
        g: &[f64],
        k: f64,
        theta: &mut [Vec<f64>; 2],
        input: &ControlInput<P>,
        rates: &mut AdaptationRates<M>,
    ) -> ControlOutput {
        let [tf, tg] = theta;
        let (tf, tg) = (&mut tf[..g.len()], &mut tg[..g.len()]);
        input.theta_f.gather(tf);
        input.theta_g.gather(tg);
        // theta_f^T xi, theta_g^T xi (13) and ||xi||^2, as k times the sums on g.
        let ([f, gg], norm) = super::dense::dots(g, [tf, tg]);
        let (out, [scale_f, scale_g]) = self.output(k * f, k * gg, (k * k) * norm, input.chi);
        rates.project_fg_dense([tf, tg], [scale_f * k, scale_g * k], g, self.bounds);
        out
    }

    /// (44) from `theta_f^T xi`, `theta_g^T xi` and `||xi||^2`, with the scales of (48)'s
    /// rates, `[gamma_f sigma, gamma_g sigma u_a]` (sigma protected under a limit).
    #[inline(always)]
    fn output(&self, f_hat: f64, g_hat: f64, norm_sq: f64, chi: f64) -> (ControlOutput, [f64; 2]) {
        let sigma = self.sigma;
        // (50) with h_f = ||xi|| ||theta_f_bar - theta_f_under||, h_g = ||xi|| ||..|| |u_a|, as
        // k_s = p + q u_a^2; so u = u_a - (mu/g_lower + p) sigma - q sigma u_a^2.
        let [p, q] = self.gain.in_u_a(norm_sq);
        let (lin, quad) = ((self.mu_over_g_lower + p) * sigma, q * sigma);
        let u_a = (self.reference - f_hat) / g_hat;
        let ua2 = u_a * u_a;
        let u = (u_a - lin) - quad * ua2;
        let k_s = p + q * ua2;
        // (48): theta_f' = Proj(gamma_f sigma xi), theta_g' = Proj(gamma_g sigma xi u_a), with
        // sigma protected under a limit.
        let sigma_a = self.adapt.of(sigma, u, chi);
        let scale = [self.gamma[0] * sigma_a, self.gamma[1] * sigma_a * u_a];
        let out = ControlOutput {
            u,
            sigma,
            k_s,
            g_hat,
        };
        (out, scale)
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::Bench;
    use super::*;
    use crate::tracking::plant::ElectricDrive;

    #[test]
    fn hand_computed_law_and_rates() {
        let mut c = FuzzyUnknownG::new(
            SlidingSurface::new(vec![40.0]),
            250.0,
            [5000.0, 1000.0],
            [-200.0, 200.0],
            [50.0, 150.0],
            [50.0, 10.0],
            [50.0, 100.0, 50.0],
            Some((100.0, 50.0)),
            50.0,
            Approximator::Fuzzy(crate::fuzzy::FuzzySystem::new(
                crate::fuzzy::example_partitions(),
            )),
        );
        let plant = Plant::ElectricDrive(ElectricDrive::new(0.1, 10.0));
        let mut bench = Bench::new(vec![4.0; 12], vec![150.0; 12]);
        let out = bench.evaluate(&mut c, &plant, [0.0, 2.75], [0.001, 0.02], 100.0);
        let (df, dg) = (&bench.rate_f, &bench.rate_g);
        let sigma = 0.06;
        let u_a = (-4.0 + 100.0 - 0.8) / 150.0;
        let (hf, hg) = (0.5 * 12f64.sqrt() * 400.0, 0.5 * 12f64.sqrt() * 100.0 * u_a);
        let k_s = ((2500.0 + u_a * u_a * 100.0) / 100.0
            + hf * hf / 400.0
            + hg * hg / 200.0
            + 10000.0 / 200.0)
            / 50.0;
        assert!((out.k_s - k_s).abs() < 1e-9);
        assert!((out.u - (u_a - 250.0 * sigma / 50.0 - k_s * sigma)).abs() < 1e-12);
        assert!((df[3] - 5000.0 * sigma * 0.25).abs() < 1e-12);
        // theta_g sits on its upper bound and sigma u_a > 0 pushes it outward.
        assert!(dg.iter().all(|v| *v == 0.0));
    }
}
