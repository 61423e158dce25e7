//! Online fit of the Burckhardt friction curve `mu(lambda) = c1 (1 - exp(-c2 lambda)) - c3 lambda`
//! from the friction in use and the slip a wheel reports, for surface identification on any
//! road (issue 11, part 2), not only on the seven built-in surfaces.
//!
//! The curve is linear in `(c1, c3)` once `c2` is fixed, so a bank of recursive least-squares
//! estimators, one for each `c2` on a logarithmic grid, each with exponential forgetting, fits
//! `(c1, c3)`; the estimator with the smallest forgetting sum of squared prediction errors names
//! the curve. Fixing the nonlinear parameter on a grid and solving the rest by least squares is
//! the separable least-squares idea (Golub and Pereyra, "The differentiation of pseudo-inverses
//! and nonlinear least squares problems whose variables separate", SIAM J. Numer. Anal. 10(2),
//! 1973); recursive least squares on friction-curve models for tire-road identification is
//! the approach of Tanelli, Piroddi and Savaresi, "Real-time identification of tire-road
//! friction conditions", IET Control Theory & Applications 3(7), 2009.

/// One recursive least-squares estimator of `theta = (c1, c3)` for a fixed `c2`, on the
/// regressor `phi = (1 - exp(-c2 lambda), -lambda)`.
#[derive(Clone, Debug)]
struct Rls {
    c2: f64,
    theta: [f64; 2],
    /// The 2 x 2 covariance, `[p11, p12, p22]`.
    p: [f64; 3],
    /// Forgetting sum of squared a-priori errors.
    misfit: f64,
}

impl Rls {
    fn new(c2: f64) -> Self {
        Self {
            c2,
            theta: [0.5, 0.2],
            p: [1e3, 0.0, 1e3],
            misfit: 0.0,
        }
    }

    /// One sample `(lambda, mu)` with forgetting factor `beta` in (0, 1].
    fn update(&mut self, slip: f64, mu: f64, beta: f64) {
        let phi = [1.0 - libm::exp(-self.c2 * slip), -slip];
        let [p11, p12, p22] = self.p;
        // P phi, and phi^T P phi.
        let pp = [p11 * phi[0] + p12 * phi[1], p12 * phi[0] + p22 * phi[1]];
        let denom = beta + phi[0] * pp[0] + phi[1] * pp[1];
        let gain = [pp[0] / denom, pp[1] / denom];
        let error = mu - (self.theta[0] * phi[0] + self.theta[1] * phi[1]);
        self.misfit = beta * self.misfit + error * error;
        self.theta[0] += gain[0] * error;
        self.theta[1] += gain[1] * error;
        // P = (P - k phi^T P) / beta.
        self.p = [
            (p11 - gain[0] * pp[0]) / beta,
            (p12 - gain[0] * pp[1]) / beta,
            (p22 - gain[1] * pp[1]) / beta,
        ];
    }
}

/// The fitted curve of the best estimator so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FittedCurve {
    /// `[c1, c2, c3]`.
    pub coefficients: [f64; 3],
    /// The slip of the curve's peak within `[lo, hi]` of [`CurveFit::new`].
    pub optimum_slip: f64,
    /// The curve's value there.
    pub peak_mu: f64,
}

/// A bank of estimators over `c2` from 3 to 400, 48 values on a logarithmic grid.
#[derive(Clone, Debug)]
pub struct CurveFit {
    bank: Vec<Rls>,
    /// The slip range the optimum is sought in.
    range: [f64; 2],
    samples: usize,
    /// The best fit after the last sample ([`Self::best_of_bank`], kept: a controller sample
    /// reads it more than once).
    best: Option<FittedCurve>,
}

impl CurveFit {
    /// Grid of `c2`: 48 values from 3 to 400, evenly spaced in `ln c2` (the built-in surfaces
    /// span 6.5 to 306).
    pub const C2_RANGE: [f64; 2] = [3.0, 400.0];
    const GRID: usize = 48;

    /// A fit whose optimum is sought in the slip range `range` (for example `[0.03, 0.6]`).
    pub fn new(range: [f64; 2]) -> Self {
        let [lo, hi] = Self::C2_RANGE.map(f64::ln);
        let bank = (0..Self::GRID)
            .map(|k| Rls::new((lo + (hi - lo) * k as f64 / (Self::GRID - 1) as f64).exp()))
            .collect();
        Self {
            bank,
            range,
            samples: 0,
            best: None,
        }
    }

    /// One sample of the friction `mu` in use at slip `slip`, with forgetting factor `beta`
    /// (`exp(-period / forgetting time)`).
    pub fn update(&mut self, slip: f64, mu: f64, beta: f64) {
        if !(slip.is_finite() && mu.is_finite()) {
            return;
        }
        for r in &mut self.bank {
            r.update(slip, mu, beta);
        }
        self.samples += 1;
        self.best = self.best_of_bank();
    }

    /// Samples taken.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The best fit so far (None before any sample).
    pub fn best(&self) -> Option<FittedCurve> {
        self.best
    }

    /// The estimator with the smallest misfit, its curve and the curve's optimum.
    fn best_of_bank(&self) -> Option<FittedCurve> {
        if self.samples == 0 {
            return None;
        }
        let r = self
            .bank
            .iter()
            .min_by(|a, b| a.misfit.total_cmp(&b.misfit))?;
        let c = [r.theta[0], r.c2, r.theta[1]];
        let optimum_slip = optimum(c, self.range);
        Some(FittedCurve {
            coefficients: c,
            optimum_slip,
            peak_mu: crate::abs::friction::burckhardt(c, optimum_slip),
        })
    }
}

/// The slip of the highest point of the Burckhardt curve `c` within `[lo, hi]`: where
/// `mu' = c1 c2 exp(-c2 lambda) - c3 = 0`, `lambda* = ln(c1 c2 / c3) / c2`, clamped to the
/// range; the upper end when the curve still rises there (`c3 <= 0`).
pub fn optimum(c: [f64; 3], [lo, hi]: [f64; 2]) -> f64 {
    let [c1, c2, c3] = c;
    if c3 <= 0.0 || c1 * c2 <= c3 {
        return if c1 * c2 > c3 { hi } else { lo };
    }
    (libm::log(c1 * c2 / c3) / c2).clamp(lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::abs::friction::{burckhardt, SURFACES};
    use crate::rng::uniform_pm1;

    /// Samples of curve `c` along a slip sweep up and down over `[0.02, 0.5]` (a wheel pushed
    /// through its peak and back), with uniform noise of `noise` in mu.
    fn fit(c: [f64; 3], noise: f64, seed: u64) -> FittedCurve {
        let mut f = CurveFit::new([0.03, 0.6]);
        let beta = (-1e-3f64 / 0.5).exp();
        for k in 0..3000u64 {
            let phase = (k as f64 * 0.004).sin().abs();
            let slip = 0.02 + 0.48 * phase;
            let mu = burckhardt(c, slip) + noise * uniform_pm1(seed, 0, k);
            f.update(slip, mu, beta);
        }
        f.best().unwrap()
    }

    #[test]
    fn recovers_every_built_in_surface_and_curves_outside_the_catalogue() {
        let mut curves: Vec<[f64; 3]> = SURFACES.iter().map(|s| s.coefficients).collect();
        // Outside the catalogue: the road (optimum 0.275) and optima from 0.08 to 0.5.
        curves.extend([
            [0.9, 12.0, 0.4],
            [1.0, 40.0, 0.5],
            [0.7, 6.0, 0.3],
            [1.1, 4.5, 0.2],
        ]);
        for c in curves {
            let want = optimum(c, [0.03, 0.6]);
            let got = fit(c, 0.005, 1);
            let peak = burckhardt(c, want);
            // The fitted optimum may sit off the true one where the curve is flat: judge it
            // by the friction it gives, within 1 % of the peak.
            let at_fit = burckhardt(c, got.optimum_slip);
            assert!(
                at_fit >= 0.99 * peak,
                "{c:?}: fitted optimum {} gives {at_fit}, peak {peak} at {want}",
                got.optimum_slip
            );
            assert!(
                (got.peak_mu - peak).abs() <= 0.03 * peak.max(0.05),
                "{c:?}: {got:?}"
            );
        }
    }

    #[test]
    fn forgets_an_old_surface() {
        let mut f = CurveFit::new([0.03, 0.6]);
        let beta = (-1e-3f64 / 0.2).exp();
        for (c, steps) in [
            ([1.2801, 23.99, 0.52], 2000u64),
            ([0.1946, 94.129, 0.0646], 2000),
        ] {
            for k in 0..steps {
                let slip = 0.02 + 0.48 * (k as f64 * 0.004).sin().abs();
                f.update(slip, burckhardt(c, slip), beta);
            }
        }
        let got = f.best().unwrap();
        let snow_peak = burckhardt(
            [0.1946, 94.129, 0.0646],
            optimum([0.1946, 94.129, 0.0646], [0.03, 0.6]),
        );
        assert!(
            (got.peak_mu - snow_peak).abs() < 0.01,
            "{got:?} against snow's {snow_peak}"
        );
    }

    #[test]
    fn the_optimum_formula() {
        let c = [0.9, 12.0, 0.4];
        let l = optimum(c, [0.0, 1.0]);
        assert!((l - (0.9f64 * 12.0 / 0.4).ln() / 12.0).abs() < 1e-15);
        assert!((l - 0.275).abs() < 1e-3);
        // The derivative vanishes there.
        let d = (burckhardt(c, l + 1e-6) - burckhardt(c, l - 1e-6)) / 2e-6;
        assert!(d.abs() < 1e-6);
        // Ice (c3 = 0) rises all the way: the upper end.
        assert_eq!(optimum([0.05, 306.39, 0.0], [0.03, 0.6]), 0.6);
        assert!(CurveFit::new([0.03, 0.6]).best().is_none());
    }
}
