//! Road-surface identification (the report's "system enhancement"): estimate `mu(lambda)` on
//! line from what the car measures, identify the surface and move the target slip to its
//! optimum.

use super::fuzzy::FuzzyAbs;
use super::sliding_mode::SlidingModeAbs;
use super::{AbsLaw, Measurement};
use crate::abs::brake::Command;
use crate::abs::friction::{FrictionTable, SURFACES};

/// The slip law whose target the identification sets.
#[derive(Clone, Debug)]
pub enum InnerLaw {
    /// The fuzzy law.
    Fuzzy(Box<FuzzyAbs>),
    /// The sliding-mode law.
    SlidingMode(SlidingModeAbs),
}

/// From each sample the wheel balance gives the friction in use,
/// `mu = (J omega' + K_b P) / (R N)`, at the measured slip. Each candidate surface `k` keeps
/// a forgetting sum of squared misfits `r_k = beta r_k + (mu - mu_k(lambda))^2`; the best
/// fit (with a margin before switching) sets the target slip to its `lambda*`. The candidates
/// are the seven built-in surfaces; the true road table is never read.
#[derive(Clone, Debug)]
pub struct SurfaceId {
    /// The slip law.
    pub inner: InnerLaw,
    /// Forgetting time of the misfit sums, s.
    pub forgetting: f64,
    /// Least slip at which a sample is used (below it every curve is near zero).
    pub min_slip: f64,
    candidates: Vec<FrictionTable>,
    misfit: Vec<f64>,
    samples: usize,
    best: Option<usize>,
    mu: Option<f64>,
}

impl SurfaceId {
    /// Identification around `inner`, whose own target holds until a surface is identified.
    pub fn new(inner: InnerLaw, forgetting: f64, min_slip: f64) -> Self {
        let candidates: Vec<FrictionTable> =
            (0..SURFACES.len()).map(FrictionTable::builtin).collect();
        let misfit = vec![0.0; candidates.len()];
        Self {
            inner,
            forgetting,
            min_slip,
            candidates,
            misfit,
            samples: 0,
            best: None,
            mu: None,
        }
    }

    /// The surface identified so far.
    pub fn identified(&self) -> Option<&'static str> {
        self.best.map(|k| SURFACES[k].name)
    }

    /// The last friction estimate used.
    pub fn mu_filtered(&self) -> Option<f64> {
        self.mu
    }

    /// Takes in one sample; returns the identified surface's index.
    pub fn observe(&mut self, m: &Measurement) -> Option<usize> {
        if m.slip < self.min_slip || m.slip > 0.95 || m.v < 1.0 {
            return self.best;
        }
        let mu = m.mu_estimate();
        self.mu = Some(mu);
        let beta = libm::exp(-m.period / self.forgetting);
        for (r, table) in self.misfit.iter_mut().zip(&self.candidates) {
            let d = mu - table.mu(m.slip);
            *r = beta * *r + d * d;
        }
        self.samples += 1;
        if self.samples < 10 {
            return self.best;
        }
        let (k, r) = self
            .misfit
            .iter()
            .copied()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("candidates");
        let switch = match self.best {
            None => true,
            Some(b) => b != k && r < 0.7 * self.misfit[b],
        };
        if switch {
            self.best = Some(k);
            let target = self.candidates[k].peak().0;
            match &mut self.inner {
                InnerLaw::Fuzzy(f) => f.target = target,
                InnerLaw::SlidingMode(s) => s.target = target,
            }
        }
        self.best
    }
}

impl AbsLaw for SurfaceId {
    fn command(&mut self, m: &Measurement) -> Command {
        self.observe(m);
        match &mut self.inner {
            InnerLaw::Fuzzy(f) => f.command(m),
            InnerLaw::SlidingMode(s) => s.command(m),
        }
    }

    fn target_slip(&self) -> Option<f64> {
        match &self.inner {
            InnerLaw::Fuzzy(f) => f.target_slip(),
            InnerLaw::SlidingMode(s) => s.target_slip(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::wheel;
    use super::*;
    use crate::abs::friction::burckhardt;

    #[test]
    fn identifies_each_surface_from_a_slip_sweep() {
        for (i, s) in SURFACES.iter().enumerate() {
            let inner = SlidingModeAbs {
                target: 0.15,
                target_rate: 0.0,
                gain: 40.0,
                boundary: 0.05,
            };
            let mut id = SurfaceId::new(InnerLaw::SlidingMode(inner), 0.2, 0.02);
            let mut m = wheel(20.0, 0.05);
            m.omega_dot = 0.0;
            for k in 0..200 {
                m.slip = 0.03 + 0.0015 * (k % 100) as f64;
                m.pressure = burckhardt(s.coefficients, m.slip) * m.normal_load * m.radius / m.gain;
                id.observe(&m);
            }
            assert_eq!(id.identified(), Some(s.name));
            let peak = FrictionTable::builtin(i).peak().0;
            assert_eq!(id.target_slip(), Some(peak));
        }
    }
}
