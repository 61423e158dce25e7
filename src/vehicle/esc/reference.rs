//! The yaw-rate reference an ESC tracks: the steady turn of a single-track car at the driver's
//! steering and the car's speed, bounded by `0.85 mu g / v` (the friction the tyres have), and
//! pulled toward zero while the sideslip is past its bound `beta_max` (a car sliding sideways
//! is not to be turned further, whatever the steering asks).
//!
//! ```text
//! r_ref = clamp(v delta / (L + K_us v^2), +-0.85 mu g / v) + k_beta (beta - clamp(beta, +-beta_max))
//! ```

use crate::vehicle::car::G;
use crate::vehicle::single_track::SingleTrack;

/// The reference's settings, validated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YawReference {
    /// The single-track car of the reference (the car's nominal cornering stiffnesses).
    pub car: SingleTrack,
    /// The friction the reference assumes.
    pub mu: f64,
    /// The sideslip bound, rad.
    pub beta_max: f64,
    /// The pull of the sideslip past its bound, 1/s.
    pub beta_gain: f64,
}

/// The sideslip bound Rajamani gives for ESC references, `atan(0.02 mu g)`, rad.
pub fn sideslip_bound(mu: f64) -> f64 {
    libm::atan(0.02 * mu * G)
}

impl YawReference {
    /// The reference at speed `v`, road-wheel angle `delta` and sideslip `beta`, rad/s.
    pub fn at(&self, v: f64, delta: f64, beta: f64) -> f64 {
        let r = self.car.yaw_rate_target(v, delta, self.mu);
        let excess = beta - beta.clamp(-self.beta_max, self.beta_max);
        r + self.beta_gain * excess
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference() -> YawReference {
        YawReference {
            car: SingleTrack {
                mass: 1093.3,
                a: 1.156,
                b: 1.423,
                c_f: 1.2e5,
                c_r: 1.3e5,
            },
            mu: 1.0,
            beta_max: sideslip_bound(1.0),
            beta_gain: 5.0,
        }
    }

    #[test]
    fn the_reference_is_the_steady_turn_bounded_and_pulled_back_past_the_sideslip_bound() {
        let r = reference();
        let v = 22.0;
        // A small steer: the steady turn itself.
        assert_eq!(r.at(v, 0.01, 0.0), r.car.steady(v, 0.01).yaw_rate);
        // A large one: 0.85 g / v.
        assert!((r.at(v, 0.2, 0.0) - 0.85 * G / v).abs() < 1e-12);
        // Sliding out of a left turn (beta below -beta_max) lowers the reference.
        let b = r.beta_max;
        assert!((r.at(v, 0.01, -b - 0.1) - (r.at(v, 0.01, 0.0) - 0.5)).abs() < 1e-12);
        assert_eq!(r.at(v, 0.01, -b + 0.01), r.at(v, 0.01, 0.0));
        assert!((b - 0.1938).abs() < 1e-3, "{b}");
    }
}
