//! Sliding-mode state estimation (the report's next stage: "sliding mode state estimators"):
//! only the position `x` is measured, by a sampled, quantised and noisy sensor, and the
//! controllers get `[x, x']` from an estimator instead of the truth.
//!
//! Two estimators of `x'`, both second-order sliding modes on `sigma = z0 - y`:
//!
//! - Levant's robust exact differentiator of first order (the order the second-order plants
//!   need), Levant, "Robust exact differentiation via sliding mode technique", Automatica 34(3),
//!   1998: `z0' = -lambda1 L^(1/2) |sigma|^(1/2) sgn(sigma) + z1`, `z1' = -lambda0 L sgn(sigma)`,
//!   exact for `|x''| <= L` without noise, and with noise of magnitude `a` accurate to
//!   `O((L a)^(1/2))` in `x'`; `lambda1 = 1.5`, `lambda0 = 1.1`.
//! - The super-twisting sliding-mode observer of Davila, Fridman and Levant, "Second-order
//!   sliding-mode observer for mechanical systems", IEEE Trans. Automatic Control 50(11), 2005:
//!   the same injections with the known part of the model, `z1' = g_hat u - lambda0 L sgn(sigma)`,
//!   so `L` only bounds the unknown `f + eta`, not the whole acceleration.
//!
//! Both run at the sensor's rate with the implicit Euler discretisation of the set-valued sign
//! (Acary and Brogliato, "Implicit Euler numerical scheme and chattering-free implementation of
//! sliding mode systems", Systems & Control Letters 59, 2010): each step solves for the new
//! `sigma` and chooses `sgn(sigma)` in [-1, 1] when it is zero, so the discrete estimator does
//! not chatter and, on a signal the differentiator is exact for, reaches it to round-off in
//! finitely many steps.

use serde::{Deserialize, Serialize};

/// Levant's `lambda1` (the `|sigma|^(1/2)` injection).
pub const LAMBDA1: f64 = 1.5;
/// Levant's `lambda0` (the `sgn(sigma)` injection).
pub const LAMBDA0: f64 = 1.1;

/// What the controllers see.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeasurementKind {
    /// The exact state `[x, x']`, as in the report's examples.
    #[default]
    State,
    /// Only the position, through the sensor; `x'` from the estimator.
    Position,
}

/// Which estimator of `x'`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EstimatorKind {
    /// Levant's first-order robust exact differentiator.
    #[default]
    Differentiator,
    /// The super-twisting sliding-mode observer with the known `g_hat u`.
    Observer,
}

/// The measurement: what the controllers see, and the sensor and estimator when they see only
/// the position. Fields of the other kind are kept.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeasurementConfig {
    /// `state` (the truth) or `position` (through the sensor and the estimator).
    pub kind: MeasurementKind,
    /// `differentiator` or `observer`.
    pub estimator: EstimatorKind,
    /// Sensor period, s: a whole multiple of `dt`.
    pub period: f64,
    /// Encoder resolution, rad (0 for none).
    pub resolution: f64,
    /// Standard deviation of the sensor's white noise, rad (0 for none).
    pub noise: f64,
    /// The estimator's `L`: a bound on `|x''|` (differentiator) or on the unknown `|f + eta|`
    /// (observer).
    pub gain: f64,
    /// `max_abs_estimation_error` counts from this time on, s.
    pub settle_time: f64,
}

impl Default for MeasurementConfig {
    fn default() -> Self {
        Self {
            kind: MeasurementKind::State,
            estimator: EstimatorKind::Differentiator,
            period: 1e-4,
            resolution: 0.0,
            noise: 0.0,
            gain: 2000.0,
            settle_time: 0.5,
        }
    }
}

/// The validated estimation of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimation {
    /// The sensor.
    pub sensor: Sensor,
    /// Which estimator.
    pub estimator: EstimatorKind,
    /// Its gain `L`.
    pub gain: f64,
    /// Sensor period, s.
    pub tau: f64,
    /// Start of `max_abs_estimation_error`, s.
    pub settle_time: f64,
}

impl MeasurementConfig {
    /// The estimation of a run with step `dt` and `seed`; None when the controllers see the
    /// state.
    pub fn build(&self, dt: f64, seed: u64) -> Result<Option<Estimation>, crate::ConfigError> {
        use crate::error::check;
        if self.kind == MeasurementKind::State {
            return Ok(None);
        }
        let f = |n: &str| format!("measurement.{n}");
        let tau = check::positive(&f("period"), self.period)?;
        let n = (tau / dt).round();
        if n < 1.0 || (n * dt - tau).abs() > 1e-9 * tau {
            return Err(crate::ConfigError::new(
                f("period"),
                format!("must be a whole multiple of dt ({dt}), got {tau}"),
            ));
        }
        Ok(Some(Estimation {
            sensor: Sensor {
                period_steps: n as u64,
                resolution: check::non_negative(&f("resolution"), self.resolution)?,
                noise: check::non_negative(&f("noise"), self.noise)?,
                seed,
            },
            estimator: self.estimator,
            gain: check::positive(&f("gain"), self.gain)?,
            tau,
            settle_time: check::non_negative(&f("settle_time"), self.settle_time)?,
        }))
    }
}

/// A position sensor: sampled every `period_steps` integration steps, quantised to
/// `resolution` (an encoder; 0 for none), with seeded Gaussian noise of standard deviation
/// `noise`.
#[derive(Clone, Debug, PartialEq)]
pub struct Sensor {
    /// Integration steps between two samples (at least 1).
    pub period_steps: u64,
    /// Quantisation step, rad (0 for none).
    pub resolution: f64,
    /// Standard deviation of the noise, rad.
    pub noise: f64,
    /// Seed of the noise.
    pub seed: u64,
}

impl Sensor {
    /// The reading of sample `k` of the true position `x`.
    pub fn read(&self, x: f64, k: u64) -> f64 {
        let noisy = x + self.noise * gaussian(self.seed, k);
        if self.resolution > 0.0 {
            (noisy / self.resolution).round() * self.resolution
        } else {
            noisy
        }
    }
}

/// A standard normal value for sample `k`, by the Box-Muller transform of two seeded uniforms.
pub fn gaussian(seed: u64, k: u64) -> f64 {
    crate::rng::normal(seed, 11, k)
}

/// The estimator's state `[z0, z1]` (position and velocity estimates) and its gain `L`.
#[derive(Clone, Debug, PartialEq)]
pub struct SlidingEstimator {
    /// `z0`, the position estimate.
    pub z0: f64,
    /// `z1`, the velocity estimate.
    pub z1: f64,
    /// `L`: a bound on `|x''|` (differentiator) or on the unknown `|f + eta|` (observer).
    pub l: f64,
}

impl SlidingEstimator {
    /// An estimator started at `[z0, z1]` with gain `l`.
    pub fn new(z0: f64, z1: f64, l: f64) -> Self {
        Self { z0, z1, l }
    }

    /// One implicit Euler step of length `tau` to the reading `y`, with the known
    /// acceleration `known` (the observer's `g_hat u`; 0 for the differentiator).
    pub fn step(&mut self, y: f64, tau: f64, known: f64) {
        let (a1, a0) = (tau * LAMBDA1 * self.l.sqrt(), tau * tau * LAMBDA0 * self.l);
        // sigma + a1 |sigma|^(1/2) sgn(sigma) + a0 sgn(sigma) = w, sgn(0) in [-1, 1].
        let w = self.z0 + tau * self.z1 + tau * tau * known - y;
        let (sigma, sgn) = if w.abs() <= a0 {
            (0.0, if a0 > 0.0 { w / a0 } else { 0.0 })
        } else {
            // sigma = sgn(w) r^2 with r^2 + a1 r + a0 - |w| = 0, r >= 0.
            let r = 0.5 * (-a1 + (a1 * a1 + 4.0 * (w.abs() - a0)).sqrt());
            (w.signum() * r * r, w.signum())
        };
        self.z1 += tau * known - tau * LAMBDA0 * self.l * sgn;
        self.z0 = y + sigma;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_noise_a_ramp_is_differentiated_to_round_off_in_finite_time() {
        // f = 0.3 + 2 t: f'' = 0 <= L, the differentiator's exactness.
        let tau = 1e-3;
        let mut d = SlidingEstimator::new(0.0, 0.0, 50.0);
        let mut exact_from = None;
        for k in 1..=4000u64 {
            let t = k as f64 * tau;
            d.step(0.3 + 2.0 * t, tau, 0.0);
            let err = (d.z1 - 2.0).abs();
            if err < 1e-12 && exact_from.is_none() {
                exact_from = Some(t);
            }
            if exact_from.is_some() {
                assert!(err < 1e-9, "it stays exact: {err} at {t}");
            }
        }
        let t = exact_from.expect("reached in finite time");
        assert!(t < 2.0, "after {t} s");
    }

    #[test]
    fn on_a_smooth_signal_the_error_falls_with_the_step() {
        // f = sin t, |f''| <= 1 <= L: the error is O(tau).
        let err = |tau: f64| {
            let mut d = SlidingEstimator::new(0.0, 0.0, 2.0);
            let mut worst: f64 = 0.0;
            let n = (10.0 / tau) as u64;
            for k in 1..=n {
                let t = k as f64 * tau;
                d.step(t.sin(), tau, 0.0);
                if t > 5.0 {
                    worst = worst.max((d.z1 - t.cos()).abs());
                }
            }
            worst
        };
        let (coarse, fine) = (err(1e-2), err(1e-3));
        assert!(fine < coarse / 5.0, "{coarse} -> {fine}");
        assert!(fine < 5e-3, "{fine}");
    }

    #[test]
    fn the_observer_uses_the_known_acceleration() {
        // x'' = 40 (known) + 0 (unknown): with the known term the observer needs only a small L.
        let tau = 1e-3;
        let mut obs = SlidingEstimator::new(0.0, 0.0, 0.5);
        let mut diff = SlidingEstimator::new(0.0, 0.0, 0.5);
        for k in 1..=3000u64 {
            let t = k as f64 * tau;
            let y = 20.0 * t * t;
            obs.step(y, tau, 40.0);
            diff.step(y, tau, 0.0);
        }
        let v = 40.0 * 3.0;
        // Within the implicit step's own lag, tau x'' / 2.
        assert!(
            (obs.z1 - v).abs() <= 0.5 * tau * 40.0 + 1e-9,
            "observer {}",
            obs.z1
        );
        assert!(
            (diff.z1 - v).abs() > 1.0,
            "an L below |x''| is not enough without the model"
        );
    }

    #[test]
    fn the_sensor_quantises_and_its_noise_is_standard_normal() {
        let s = Sensor {
            period_steps: 1,
            resolution: 0.01,
            noise: 0.0,
            seed: 3,
        };
        assert_eq!(s.read(0.123456, 0), 0.12);
        let n = 200_000;
        let (mut m, mut v) = (0.0, 0.0);
        for k in 0..n {
            let g = gaussian(5, k);
            m += g;
            v += g * g;
        }
        let (m, v) = (m / n as f64, v / n as f64);
        assert!(
            m.abs() < 0.01 && (v - 1.0).abs() < 0.02,
            "mean {m}, variance {v}"
        );
    }
}

#[cfg(test)]
mod noise {
    use super::*;

    /// The largest velocity error after 5 s on `sin t` with bounded noise of amplitude `a`.
    pub(super) fn error_with_noise(a: f64, tau: f64) -> f64 {
        let mut d = SlidingEstimator::new(0.0, 0.0, 2.0);
        let mut worst: f64 = 0.0;
        let n = (10.0 / tau) as u64;
        for k in 1..=n {
            let t = k as f64 * tau;
            d.step(t.sin() + a * crate::rng::uniform_pm1(9, 1, k), tau, 0.0);
            if t > 5.0 {
                worst = worst.max((d.z1 - t.cos()).abs());
            }
        }
        worst
    }

    /// With noise of amplitude `a` the first-order differentiator's error stays within
    /// `c a^(1/2)`: measured here (L = 2, tau = 1e-4) `c` = 1.59, 1.28, 1.15, 1.01 for
    /// `a` = 1e-5 .. 1e-2 (the discretisation adds to it at the smallest `a`); the test allows 2.
    #[test]
    fn with_noise_the_error_grows_as_the_square_root_of_its_amplitude() {
        let errors: Vec<f64> = [1e-5, 1e-4, 1e-3, 1e-2]
            .iter()
            .map(|&a| {
                let e = error_with_noise(a, 1e-4);
                assert!(e <= 2.0 * a.sqrt(), "a {a}: error {e}");
                e
            })
            .collect();
        let ratio = errors[3] / errors[1];
        assert!(
            ratio > 5.0 && ratio < 15.0,
            "100 x the noise, {ratio} x the error (sqrt: 10)"
        );
    }
}
