//! The sideslip the ESC reads (issue 30, item 3), from what an ESC unit measures: the gyro's
//! yaw rate `r`, the lateral accelerometer's `a_y`, the steering-wheel angle and the reference
//! speed `v` from the wheels.
//!
//! - `kinematic`: `v_y' = a_y - r v`, integrated. Exact with exact sensors, it drifts with the
//!   accelerometer's and the gyro's biases (van Zanten's kinematic relation).
//! - `sliding_mode`: the kinematic integration corrected by a sliding-mode term on the lateral
//!   acceleration's innovation. The single-track model with the car's nominal (linear)
//!   cornering stiffnesses predicts `a_y` from the estimate,
//!   `a_y_hat = (C_f alpha_f + C_r alpha_r) / m` with `alpha_f = delta - (v_y + a r)/v` and
//!   `alpha_r = -(v_y - b r)/v`. Since `d a_y_hat / d v_y = -(C_f + C_r)/(m v) < 0`, an
//!   estimate too high predicts too little `a_y`, and
//!
//!   ```text
//!   v_y_hat' = a_y - r v - k w sat((a_y - a_y_hat) / phi),   w = max(0, 1 - |a_y| / (s mu g))
//!   ```
//!
//!   drives the innovation to its boundary layer `phi` in finite time, as a sliding-mode
//!   observer does. The linear model holds only while the tyres are far from their friction,
//!   so the correction fades out as `|a_y|` nears the share `s` of `mu g` (the blend production
//!   estimators make). Past it, the estimate runs on the kinematic relation alone.
//!
//!   On a road whose friction is far below the model's `mu` (snow under a model of a dry road)
//!   the fade does not come, `|a_y|` staying small, and the model pulls the estimate toward
//!   the small sideslip that makes its stiff tyres give the measured `a_y`: off by 0.7 rad in
//!   `vehicle-step-steer-snow-esc`. What shows it is the correction held at its bound: on dry
//!   asphalt the innovation stays past `phi`, with the correction in force (`w > 0.3`), for at
//!   most 0.62 s at a time over the whole FMVSS series; on snow for 5 s. So after
//!   `lost_after_s` of it the model is **lost**: the correction is off and the estimate runs
//!   on the kinematic relation, until the innovation has been back inside `phi` for as long.
//!   The summary reports the time lost (`esc.sideslip_model_lost_s`).
//! - `true_state`: the true sideslip (for teaching the laws alone).
//!
//! Levant's differentiator is not used here: the observer needs no derivative of a measured
//! signal (the accelerometer gives `v_y'`'s driving term directly).

use serde::{Deserialize, Serialize};

use crate::error::{check, ConfigError};
use crate::vehicle::car::G;
use crate::vehicle::single_track::SingleTrack;

/// Below this speed, m/s, the estimate is held at zero (no sideslip at a standstill).
pub const V_MIN: f64 = 2.0;

/// Where the ESC's sideslip comes from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SideslipSource {
    /// The sliding-mode observer.
    #[default]
    SlidingMode,
    /// The kinematic relation alone.
    Kinematic,
    /// The true state.
    TrueState,
}

/// The observer's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SideslipConfig {
    /// Where the sideslip comes from.
    pub source: SideslipSource,
    /// The sliding-mode gain `k`, m/s^2.
    pub gain: f64,
    /// The boundary layer `phi` of the innovation, m/s^2.
    pub boundary: f64,
    /// The share `s` of `mu g` where the linear model's correction is gone.
    pub trust: f64,
    /// After this long with the correction at its bound the model is lost, s.
    pub lost_after_s: f64,
}

impl Default for SideslipConfig {
    fn default() -> Self {
        Self {
            source: SideslipSource::SlidingMode,
            gain: 2.0,
            boundary: 0.5,
            trust: 0.6,
            lost_after_s: 1.0,
        }
    }
}

impl SideslipConfig {
    /// Checks the fields, naming them under `esc.sideslip.`.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check::within("esc.sideslip.gain", self.gain, 0.0, 100.0)?;
        check::within("esc.sideslip.boundary", self.boundary, 1e-3, 10.0)?;
        check::within("esc.sideslip.trust", self.trust, 0.05, 1.0)?;
        check::within("esc.sideslip.lost_after_s", self.lost_after_s, 0.01, 100.0)?;
        Ok(())
    }
}

/// The observer in a run.
#[derive(Clone, Debug, PartialEq)]
pub struct SideslipObserver {
    /// The settings.
    pub config: SideslipConfig,
    /// The nominal single-track car.
    pub car: SingleTrack,
    /// The friction of the trust's `mu g`.
    pub mu: f64,
    vy: f64,
    /// How long the correction has been at its bound (or, while lost, the innovation back
    /// inside its boundary layer), s.
    held: f64,
    /// True while the model is lost.
    lost: bool,
    /// The time spent lost, s.
    lost_s: f64,
}

/// Above this weight the correction is in force for the lost-model test.
const IN_FORCE: f64 = 0.3;

impl SideslipObserver {
    /// The observer at rest (`v_y = 0`).
    pub fn new(config: SideslipConfig, car: SingleTrack, mu: f64) -> Self {
        Self {
            config,
            car,
            mu,
            vy: 0.0,
            held: 0.0,
            lost: false,
            lost_s: 0.0,
        }
    }

    /// The time the model has been lost so far, s.
    pub fn lost_s(&self) -> f64 {
        self.lost_s
    }

    /// True while the model is lost and the estimate runs on the kinematic relation.
    pub fn is_lost(&self) -> bool {
        self.lost
    }

    /// The lateral acceleration the nominal model predicts at `v_y`, m/s^2.
    pub fn predicted_ay(&self, vy: f64, v: f64, r: f64, delta: f64) -> f64 {
        let c = &self.car;
        let alpha_f = delta - (vy + c.a * r) / v;
        let alpha_r = -(vy - c.b * r) / v;
        (c.c_f * alpha_f + c.c_r * alpha_r) / c.mass
    }

    /// One sample of period `dt`: the sideslip estimate, rad (`true_beta` for the true
    /// state's source).
    pub fn update(&mut self, dt: f64, v: f64, r: f64, ay: f64, delta: f64, true_beta: f64) -> f64 {
        let c = &self.config;
        if c.source == SideslipSource::TrueState {
            return true_beta;
        }
        if v < V_MIN {
            self.vy = 0.0;
            return 0.0;
        }
        let mut rate = ay - r * v;
        if c.source == SideslipSource::SlidingMode {
            let innovation = ay - self.predicted_ay(self.vy, v, r, delta);
            let weight = (1.0 - ay.abs() / (c.trust * self.mu * G)).max(0.0);
            let inside = innovation.abs() <= c.boundary;
            // Lost: the correction held at its bound; found again: the innovation back inside.
            let counts = if self.lost {
                inside
            } else {
                !inside && weight > IN_FORCE
            };
            self.held = if counts { self.held + dt } else { 0.0 };
            if self.held >= c.lost_after_s {
                self.lost = !self.lost;
                self.held = 0.0;
            }
            if self.lost {
                self.lost_s += dt;
            } else {
                rate -= c.gain * weight * (innovation / c.boundary).clamp(-1.0, 1.0);
            }
        }
        self.vy += dt * rate;
        libm::atan2(self.vy, v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn car() -> SingleTrack {
        SingleTrack {
            mass: 1093.3,
            a: 1.156,
            b: 1.423,
            c_f: 6.5e4,
            c_r: 5.3e4,
        }
    }

    /// The linear single-track car in a steady turn at `v`, `delta`: `(v_y, r, a_y)`.
    fn steady(v: f64, delta: f64) -> (f64, f64, f64) {
        let t = car().steady(v, delta);
        (v * libm::tan(t.sideslip), t.yaw_rate, t.lateral_accel)
    }

    #[test]
    fn the_nominal_model_predicts_the_steady_turns_lateral_acceleration() {
        let o = SideslipObserver::new(SideslipConfig::default(), car(), 1.0);
        let (vy, r, ay) = steady(20.0, 0.02);
        assert!(
            (o.predicted_ay(vy, 20.0, r, 0.02) - ay).abs() < 0.02 * ay.abs(),
            "{ay}"
        );
    }

    #[test]
    fn a_biased_accelerometer_makes_the_kinematic_estimate_drift_and_the_observer_holds() {
        // A steady turn at 0.3 g, the accelerometer 0.1 m/s^2 off, for 5 s.
        let (v, delta) = (20.0, 0.02);
        let (vy, r, ay) = steady(v, delta);
        let beta = libm::atan2(vy, v);
        let run = |source| {
            let config = SideslipConfig {
                source,
                ..SideslipConfig::default()
            };
            let mut o = SideslipObserver::new(config, car(), 1.0);
            o.vy = vy;
            let mut b = 0.0;
            for _ in 0..5000 {
                b = o.update(1e-3, v, r, ay + 0.1, delta, beta);
            }
            b - beta
        };
        let drift = run(SideslipSource::Kinematic);
        // 0.1 m/s^2 for 5 s at 20 m/s: 0.025 rad.
        assert!((drift - 0.5 / 20.0).abs() < 1e-3, "{drift}");
        let held = run(SideslipSource::SlidingMode);
        assert!(held.abs() < 0.2 * drift.abs(), "{held} against {drift}");
        assert_eq!(run(SideslipSource::TrueState), 0.0);
    }

    #[test]
    fn a_model_whose_correction_stays_at_its_bound_is_lost_and_found_again() {
        // A car spinning on snow: the tyres give 1.6 m/s^2 while the yaw rate is 0.4 rad/s,
        // so the sideslip grows at (a_y - r v)/v; the model of a dry road's stiff tyres holds
        // that a_y comes with a small sideslip, and its correction (at most k w = 1.46 m/s^2)
        // stays at its bound against the kinematic 5.1 m/s^2.
        let (v, delta, r, ay) = (16.7, 0.05, 0.4, 1.6);
        let beta = -0.05;
        let mut o = SideslipObserver::new(SideslipConfig::default(), car(), 1.0);
        o.vy = v * libm::tan(beta);
        let dt = 4e-3;
        let steps = |s: f64| (s / dt).round() as usize;
        for _ in 0..steps(0.9) {
            o.update(dt, v, r, ay, delta, beta);
        }
        assert!(!o.is_lost() && o.lost_s() == 0.0, "not yet, {}", o.lost_s());
        for _ in 0..steps(0.2) {
            o.update(dt, v, r, ay, delta, beta);
        }
        assert!(o.is_lost(), "lost after 1 s at the bound");
        // Lost, the estimate follows the kinematic relation.
        let vy = o.vy;
        o.update(dt, v, r, ay, delta, beta);
        assert!((o.vy - (vy + dt * (ay - r * v))).abs() < 1e-12);
        // Driving straight again, the model agrees (innovation inside phi) and is found after
        // as long.
        o.vy = 0.0;
        for _ in 0..steps(1.1) {
            o.update(dt, v, 0.0, 0.0, 0.0, 0.0);
        }
        assert!(!o.is_lost(), "found again");
        let lost = o.lost_s();
        assert!(lost > 1.0 && lost < 1.3, "{lost}");
    }
}
