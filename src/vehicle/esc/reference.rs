//! The yaw-rate reference an ESC tracks: the steady turn of a single-track car at the driver's
//! steering and the car's speed, bounded by `0.85 mu g / v` (the friction the tyres have), and
//! pulled toward zero while the sideslip is past its bound `beta_max` (a car sliding sideways
//! is not to be turned further, whatever the steering asks).
//!
//! ```text
//! r_ref = clamp(v delta / (L + K_us v^2), +-0.85 mu g / v) + k_beta (b - clamp(b, +-beta_max))
//! b     = beta + tau_beta beta',   beta' = a_y / v - r
//! ```
//!
//! The lead `tau_beta beta'` is the phase plane's (Inagaki's `|beta' + B1 beta| <= B2` with
//! `B1 = 1/tau_beta`, `B2 = beta_max / tau_beta`): a car whose sideslip grows fast is sliding
//! before its sideslip is large. `beta'` is measured, not differentiated: the lateral
//! acceleration over the speed is the turn rate of the velocity, the yaw rate that of the body.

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
    /// The sideslip rate's lead `tau_beta`, s (0: the sideslip alone).
    pub beta_rate_s: f64,
}

/// The sideslip bound Rajamani gives for ESC references, `atan(0.02 mu g)`, rad.
pub fn sideslip_bound(mu: f64) -> f64 {
    libm::atan(0.02 * mu * G)
}

impl YawReference {
    /// The reference at speed `v`, road-wheel angle `delta`, sideslip `beta` and sideslip rate
    /// `beta_dot`, rad/s.
    pub fn at(&self, v: f64, delta: f64, beta: f64, beta_dot: f64) -> f64 {
        let r = self.car.yaw_rate_target(v, delta, self.mu);
        let lead = beta + self.beta_rate_s * beta_dot;
        let excess = lead - lead.clamp(-self.beta_max, self.beta_max);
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
            beta_rate_s: 0.0,
        }
    }

    #[test]
    fn the_reference_is_the_steady_turn_bounded_and_pulled_back_past_the_sideslip_bound() {
        let r = reference();
        let v = 22.0;
        // A small steer: the steady turn itself.
        assert_eq!(r.at(v, 0.01, 0.0, 0.0), r.car.steady(v, 0.01).yaw_rate);
        // A large one: 0.85 g / v.
        assert!((r.at(v, 0.2, 0.0, 0.0) - 0.85 * G / v).abs() < 1e-12);
        // Sliding out of a left turn (beta below -beta_max) lowers the reference.
        let b = r.beta_max;
        let straight = r.at(v, 0.01, 0.0, 0.0);
        assert!((r.at(v, 0.01, -b - 0.1, 0.0) - (straight - 0.5)).abs() < 1e-12);
        assert_eq!(r.at(v, 0.01, -b + 0.01, 0.0), straight);
        // Without a lead the sideslip's rate is ignored.
        assert_eq!(r.at(v, 0.01, -b + 0.01, -1.0), straight);
        assert!((b - 0.1938).abs() < 1e-3, "{b}");
    }

    #[test]
    fn the_lead_wakes_the_bound_while_the_sideslip_is_still_small() {
        let r = YawReference {
            beta_rate_s: 1.0,
            beta_max: 0.03,
            ..reference()
        };
        let v = 16.7;
        let straight = r.at(v, 0.05, 0.0, 0.0);
        // The snow step's car at 0.8 s: beta -0.005, beta' -0.06 rad/s. The lead is -0.065,
        // 0.035 past the bound, and the reference falls by k_beta times that.
        let led = r.at(v, 0.05, -0.005, -0.06);
        assert!((led - (straight - 5.0 * 0.035)).abs() < 1e-12, "{led}");
        // A sideslip that shrinks back toward zero (beta' of the other sign) is no slide.
        assert_eq!(r.at(v, 0.05, -0.02, 0.02), straight);
        // The phase plane's form: |beta' + B1 beta| <= B2 with B1 = 1/tau, B2 = beta_max/tau.
        for (beta, rate) in [(0.01, 0.01), (-0.02, -0.005), (0.0, 0.029), (0.02, 0.02)] {
            let inside = (rate + beta / r.beta_rate_s).abs() <= r.beta_max / r.beta_rate_s;
            assert_eq!(
                r.at(v, 0.05, beta, rate) == straight,
                inside,
                "{beta} {rate}"
            );
        }
    }
}
