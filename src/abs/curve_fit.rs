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

use super::exponential;

/// One recursive least-squares estimator of `theta = (c1, c3)` for a fixed `c2`, on the
/// regressor `phi = (1 - exp(-c2 lambda), -lambda)`: the update as the textbook writes it,
/// one estimator at a time. [`Bank`] runs the same arithmetic over all of them at once, and a
/// test holds the two to each other bit for bit.
#[cfg(test)]
#[derive(Clone, Debug)]
struct Rls {
    c2: f64,
    theta: [f64; 2],
    /// The 2 x 2 covariance, `[p11, p12, p22]`.
    p: [f64; 3],
    /// Forgetting sum of squared a-priori errors.
    misfit: f64,
}

#[cfg(test)]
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

/// The bank of estimators as columns, one entry an estimator (`Rls` of each `c2`): the
/// regressors' exponentials first (`exponential.rs`, libm's without its branches), then the
/// updates, which have no call and no branch, over the columns, so the compiler runs them two
/// estimators at a time. Each entry's arithmetic is `Rls::update`'s, in its order.
#[derive(Clone, Debug)]
struct Bank {
    c2: [f64; CurveFit::GRID],
    theta: [[f64; CurveFit::GRID]; 2],
    /// The covariances' `p11`, `p12`, `p22`.
    p: [[f64; CurveFit::GRID]; 3],
    misfit: [f64; CurveFit::GRID],
}

impl Bank {
    fn new(c2: [f64; CurveFit::GRID]) -> Self {
        Self {
            c2,
            theta: [[0.5; CurveFit::GRID], [0.2; CurveFit::GRID]],
            p: [
                [1e3; CurveFit::GRID],
                [0.0; CurveFit::GRID],
                [1e3; CurveFit::GRID],
            ],
            misfit: [0.0; CurveFit::GRID],
        }
    }

    /// One sample `(lambda, mu)` for every estimator, with forgetting factor `beta`.
    fn update(&mut self, slip: f64, mu: f64, beta: f64) {
        // `libm::exp` as the textbook's, without its branches where every argument is inside
        // their range (`exponential.rs`; the grid's largest `c2` is its last).
        // `phi_1 = 1 - exp(-c2 lambda)` of each estimator.
        let mut phi = [0.0; CurveFit::GRID];
        if (self.c2[CurveFit::GRID - 1] * slip).abs() < exponential::LIMIT {
            for (phi, &c2) in phi.iter_mut().zip(&self.c2) {
                *phi = 1.0 - exponential::exp(-c2 * slip);
            }
        } else {
            for (phi, &c2) in phi.iter_mut().zip(&self.c2) {
                *phi = 1.0 - libm::exp(-c2 * slip);
            }
        }
        let phi1 = -slip;
        let [t0, t1] = &mut self.theta;
        let [p11, p12, p22] = &mut self.p;
        let rows = t0.iter_mut().zip(t1.iter_mut());
        let covs = p11.iter_mut().zip(p12.iter_mut()).zip(p22.iter_mut());
        for ((((t0, t1), ((p11, p12), p22)), misfit), &phi0) in
            rows.zip(covs).zip(self.misfit.iter_mut()).zip(&phi)
        {
            let pp = [*p11 * phi0 + *p12 * phi1, *p12 * phi0 + *p22 * phi1];
            let denom = beta + phi0 * pp[0] + phi1 * pp[1];
            let gain = [pp[0] / denom, pp[1] / denom];
            let error = mu - (*t0 * phi0 + *t1 * phi1);
            *misfit = beta * *misfit + error * error;
            *t0 += gain[0] * error;
            *t1 += gain[1] * error;
            (*p11, *p12, *p22) = (
                (*p11 - gain[0] * pp[0]) / beta,
                (*p12 - gain[0] * pp[1]) / beta,
                (*p22 - gain[1] * pp[1]) / beta,
            );
        }
    }

    /// The estimator with the smallest misfit (the first of equals).
    fn best(&self) -> usize {
        let mut best = 0;
        for (k, m) in self.misfit.iter().enumerate() {
            if m.total_cmp(&self.misfit[best]).is_lt() {
                best = k;
            }
        }
        best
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
    bank: Box<Bank>,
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
        Self {
            bank: Box::new(Bank::new(Self::grid())),
            range,
            samples: 0,
            best: None,
        }
    }

    /// The grid of `c2`.
    fn grid() -> [f64; Self::GRID] {
        let [lo, hi] = Self::C2_RANGE.map(f64::ln);
        std::array::from_fn(|k| (lo + (hi - lo) * k as f64 / (Self::GRID - 1) as f64).exp())
    }

    /// One sample of the friction `mu` in use at slip `slip`, with forgetting factor `beta`
    /// (`exp(-period / forgetting time)`).
    pub fn update(&mut self, slip: f64, mu: f64, beta: f64) {
        if !(slip.is_finite() && mu.is_finite()) {
            return;
        }
        self.bank.update(slip, mu, beta);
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
        let (b, k) = (&self.bank, self.bank.best());
        let c = [b.theta[0][k], b.c2[k], b.theta[1][k]];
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
    fn the_bank_is_the_estimators_one_at_a_time_to_the_bit() {
        let grid = CurveFit::grid();
        let mut twins: Vec<Rls> = grid.iter().map(|&c2| Rls::new(c2)).collect();
        let mut bank = Bank::new(grid);
        let bits = |v: f64| v.to_bits();
        for k in 0..4000u64 {
            // Slips over [0, 1] (some exactly zero), frictions and forgetting factors at random.
            // (A few far outside it, where the bank takes libm's exp itself.)
            let slip = if k % 97 == 0 {
                0.0
            } else if k % 101 == 0 {
                3.0 * uniform_pm1(3, 3, k)
            } else {
                0.5 + 0.5 * uniform_pm1(3, 0, k)
            };
            let mu = 0.6 + 0.6 * uniform_pm1(3, 1, k);
            let beta = 0.99 + 0.01 * uniform_pm1(3, 2, k).abs();
            bank.update(slip, mu, beta);
            for (i, r) in twins.iter_mut().enumerate() {
                r.update(slip, mu, beta);
                assert_eq!(bits(bank.c2[i]), bits(r.c2));
                assert_eq!(
                    bits(bank.theta[0][i]),
                    bits(r.theta[0]),
                    "sample {k}, c2 {}",
                    r.c2
                );
                assert_eq!(
                    bits(bank.theta[1][i]),
                    bits(r.theta[1]),
                    "sample {k}, c2 {}",
                    r.c2
                );
                for j in 0..3 {
                    assert_eq!(bits(bank.p[j][i]), bits(r.p[j]), "sample {k}, c2 {}", r.c2);
                }
                assert_eq!(
                    bits(bank.misfit[i]),
                    bits(r.misfit),
                    "sample {k}, c2 {}",
                    r.c2
                );
            }
            // The best is the textbook's: the first of the smallest misfits.
            let first = twins
                .iter()
                .enumerate()
                .min_by(|a, b| a.1.misfit.total_cmp(&b.1.misfit))
                .unwrap()
                .0;
            assert_eq!(bank.best(), first, "sample {k}");
        }
        // Equal misfits (every estimator before its first sample): the first.
        assert_eq!(Bank::new(grid).best(), 0);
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
