//! Sliding-mode optimum search (Drakunov et al., report [3]): steers the tire force to the
//! peak of the friction curve without knowing `lambda*`.

use super::sliding_mode::SlidingModeAbs;
use super::{AbsLaw, Measurement};
use crate::abs::brake::Command;

/// Extremum seeking by sliding mode. The measured friction `mu` must follow a rising ramp
/// `g' = rho`; with `s = mu - g`, the target slip moves as
/// `lambda*' = K sign(sin(pi s / alpha))`. Sliding on the lines `s = k alpha` makes `mu`
/// grow at the rate `rho` from either side of the peak; at the peak it cannot, `s` crosses
/// the lines and `lambda*` dithers around the optimum. A sliding-mode slip law tracks
/// `lambda*` (with its rate fed forward). The reference is kept within `alpha` below the
/// friction (`g >= mu - alpha`), so a sudden rise of the friction does not wind it up.
#[derive(Clone, Debug, PartialEq)]
pub struct OptimumSearch {
    /// The slip law that tracks the searched target.
    pub inner: SlidingModeAbs,
    /// Ramp rate `rho` of the friction reference, 1/s.
    pub ramp: f64,
    /// Spacing `alpha` of the switching lines, in `mu`.
    pub alpha: f64,
    /// Speed `K` of the target slip, 1/s.
    pub slip_rate: f64,
    /// Range the target slip stays in.
    pub range: [f64; 2],
    /// Time constant of the friction estimate's filter, s.
    pub filter: f64,
    g: f64,
    mu: f64,
}

impl OptimumSearch {
    /// The search from `initial` target slip.
    pub fn new(
        inner: SlidingModeAbs,
        ramp: f64,
        alpha: f64,
        slip_rate: f64,
        range: [f64; 2],
        filter: f64,
    ) -> Self {
        Self {
            inner,
            ramp,
            alpha,
            slip_rate,
            range,
            filter,
            g: 0.0,
            mu: 0.0,
        }
    }

    /// The filtered friction estimate.
    pub fn mu_filtered(&self) -> f64 {
        self.mu
    }

    /// Advances the search by one sample of `m`; returns the new target slip.
    pub fn search(&mut self, m: &Measurement) -> f64 {
        let h = m.period;
        self.mu += (h / (self.filter + h)) * (m.mu_estimate() - self.mu);
        // The reference never lags the friction by more than one line spacing: when the
        // friction jumps (the first apply), `s` would otherwise cross many lines in a row.
        self.g = (self.g + self.ramp * h).max(self.mu - self.alpha);
        let s = self.mu - self.g;
        let dir = libm::sin(std::f64::consts::PI * s / self.alpha).signum();
        let [lo, hi] = self.range;
        let old = self.inner.target;
        let new = (old + self.slip_rate * dir * h).clamp(lo, hi);
        self.inner.target = new;
        self.inner.target_rate = (new - old) / h;
        new
    }
}

impl AbsLaw for OptimumSearch {
    fn command(&mut self, m: &Measurement) -> Command {
        self.search(m);
        self.inner.command(m)
    }

    fn target_slip(&self) -> Option<f64> {
        Some(self.inner.target)
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::wheel;
    use super::*;
    use crate::abs::friction::{burckhardt, SURFACES};

    /// With the slip following the target at once, the search climbs the static curve; returns
    /// the mean friction over the last half of `steps` samples.
    fn climb(c: [f64; 3], steps: usize) -> f64 {
        let inner = SlidingModeAbs {
            target: 0.05,
            target_rate: 0.0,
            gain: 40.0,
            boundary: 0.05,
        };
        let mut s = OptimumSearch::new(inner, 1.0, 0.1, 1.0, [0.02, 0.6], 0.0);
        let mut m = wheel(20.0, 0.05);
        m.omega_dot = 0.0;
        let mut late = 0.0;
        for k in 0..steps {
            m.slip = s.inner.target;
            // A wheel in balance: the brake torque equals the tire torque.
            let mu = burckhardt(c, m.slip);
            m.pressure = mu * m.normal_load * m.radius / m.gain;
            s.search(&m);
            if k >= steps / 2 {
                late += mu / (steps - steps / 2) as f64;
            }
        }
        late
    }

    #[test]
    fn finds_the_peak_without_knowing_it() {
        // Dry asphalt, dry cobblestone (peak at 0.4) and snow (peak at 0.06).
        for (i, peak) in [(0, 1.170), (3, 1.000), (5, 0.190)] {
            let got = climb(SURFACES[i].coefficients, 4000);
            assert!(
                got > 0.97 * peak,
                "{}: mean mu {got} vs peak {peak}",
                SURFACES[i].name
            );
        }
    }
}
