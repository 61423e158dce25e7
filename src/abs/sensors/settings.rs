//! The `sensors` setting of an ABS run: `"ideal"`, or the realistic sensors' parameters
//! (`"realistic"` alone takes every default).

use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::{Deserialize, Serialize};

use crate::error::{check, ConfigError};

/// Ideal or realistic sensing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SensorMode {
    /// The controllers see the true state.
    Ideal,
    /// Tone wheels, an accelerometer, a pressure sensor and the estimated speed.
    Realistic,
}

/// The sensors' parameters (used in realistic mode).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensorsConfig {
    /// Ideal or realistic.
    pub mode: SensorMode,
    /// Teeth of each tone wheel.
    pub teeth: u32,
    /// Standard deviation of a tooth edge's time, s.
    pub edge_jitter: f64,
    /// Time constant of the wheel-acceleration filter, s.
    pub wheel_accel_filter: f64,
    /// Standard deviation of the accelerometer's noise per sample, m/s^2.
    pub accel_noise: f64,
    /// The accelerometer's uncalibrated bias, m/s^2.
    pub accel_bias: f64,
    /// Standard deviation of the pressure sensor's noise, bar.
    pub pressure_noise: f64,
    /// The rate at which a wheel faster than the estimate (or any wheel while none is braked)
    /// pulls the reference speed to its reading, 1/s.
    pub estimator_gain: f64,
    /// Below this pressure reading on every wheel, the wheels count as rolling freely and the
    /// reference speed follows them both ways, bar.
    pub free_rolling_pressure: f64,
    /// The laws read each wheel through a Kalman filter of its speed and tyre torque
    /// ([`super::WheelObserver`]) rather than the tone wheel's last interval and its
    /// differenced acceleration.
    pub wheel_observer: bool,
    /// The filter's random-walk intensity of the tyre torque, N m / s^(1/2).
    pub observer_torque_noise: f64,
    /// With the wheel observer: the time constant with which the reference speed learns the
    /// accelerometer's bias from the car's deceleration under the observed tyre forces, s
    /// (0: not learnt).
    pub bias_filter: f64,
    /// Tooth-spacing error of the tone wheels: each tooth's edge sits off its nominal angle by
    /// a fixed pattern (the same every revolution, seeded per wheel) of at most this share of
    /// the pitch; the unit still divides the nominal pitch by the interval.
    pub tooth_spacing_error: f64,
    /// The accelerometer is fixed to the body, so it reads gravity's share along the road's
    /// grade and the body's pitch as deceleration (false: it reads the deceleration alone).
    pub accel_sees_grade: bool,
    /// The body's pitch under braking, rad per m/s^2 of deceleration (nose down; about 0.01
    /// rad at 1 g for a passenger car): with `accel_sees_grade`, `g sin(pitch)` more.
    pub pitch_per_decel: f64,
    /// Seed of the sensors' noise.
    pub seed: u64,
}

impl Default for SensorsConfig {
    fn default() -> Self {
        Self::realistic()
    }
}

impl SensorsConfig {
    /// The realistic defaults: 48 teeth, 2 us edge jitter, a 5 ms acceleration filter, an
    /// accelerometer with 0.05 m/s^2 noise and 0.05 m/s^2 bias, 0.5 bar pressure noise; the
    /// wheel observer on (3000 N m/s^(1/2)) and the bias learnt over 0.3 s; evenly spaced
    /// teeth and an accelerometer that sees neither grade nor pitch.
    pub fn realistic() -> Self {
        Self {
            mode: SensorMode::Realistic,
            teeth: 48,
            edge_jitter: 2e-6,
            wheel_accel_filter: 0.005,
            accel_noise: 0.05,
            accel_bias: 0.05,
            pressure_noise: 0.5,
            estimator_gain: 200.0,
            free_rolling_pressure: 1.0,
            wheel_observer: true,
            observer_torque_noise: 3e3,
            bias_filter: 0.3,
            tooth_spacing_error: 0.0,
            accel_sees_grade: false,
            pitch_per_decel: 0.0,
            seed: 1,
        }
    }

    /// Ideal sensing (the other fields keep their defaults).
    pub fn ideal() -> Self {
        Self {
            mode: SensorMode::Ideal,
            ..Self::realistic()
        }
    }

    /// True in ideal mode.
    pub fn is_ideal(&self) -> bool {
        self.mode == SensorMode::Ideal
    }

    /// Checks every field (in either mode, so a switch to realistic never meets a bad value).
    pub fn validate(&self) -> Result<(), ConfigError> {
        let f = |n: &str| format!("sensors.{n}");
        if !(4..=1000).contains(&self.teeth) {
            return Err(ConfigError::new(
                f("teeth"),
                format!("must be in [4, 1000], got {}", self.teeth),
            ));
        }
        check::within(&f("edge_jitter"), self.edge_jitter, 0.0, 1e-3)?;
        check::within(&f("wheel_accel_filter"), self.wheel_accel_filter, 1e-4, 1.0)?;
        check::within(&f("accel_noise"), self.accel_noise, 0.0, 10.0)?;
        check::within(&f("accel_bias"), self.accel_bias, -5.0, 5.0)?;
        check::within(&f("pressure_noise"), self.pressure_noise, 0.0, 50.0)?;
        check::within(&f("estimator_gain"), self.estimator_gain, 0.0, 1e5)?;
        check::within(
            &f("observer_torque_noise"),
            self.observer_torque_noise,
            1.0,
            1e8,
        )?;
        check::within(&f("bias_filter"), self.bias_filter, 0.0, 100.0)?;
        check::within(
            &f("tooth_spacing_error"),
            self.tooth_spacing_error,
            0.0,
            0.4,
        )?;
        check::within(&f("pitch_per_decel"), self.pitch_per_decel, 0.0, 0.01)?;
        check::within(
            &f("free_rolling_pressure"),
            self.free_rolling_pressure,
            0.0,
            1000.0,
        )?;
        Ok(())
    }
}

/// `"ideal"` or `"realistic"` (every default), or the object of settings.
pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<SensorsConfig, D::Error> {
    struct Either;
    impl<'de> Visitor<'de> for Either {
        type Value = SensorsConfig;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("\"ideal\", \"realistic\" or an object of sensor settings")
        }
        fn visit_str<E: de::Error>(self, s: &str) -> Result<SensorsConfig, E> {
            match s {
                "ideal" => Ok(SensorsConfig::ideal()),
                "realistic" => Ok(SensorsConfig::realistic()),
                other => Err(E::custom(format!(
                    "must be \"ideal\", \"realistic\" or an object of sensor settings, got \
                     \"{other}\""
                ))),
            }
        }
        fn visit_map<M: MapAccess<'de>>(self, map: M) -> Result<SensorsConfig, M::Error> {
            SensorsConfig::deserialize(de::value::MapAccessDeserializer::new(map))
        }
    }
    d.deserialize_any(Either)
}

/// A config that does not name its sensors measures the truth.
pub fn default_ideal() -> SensorsConfig {
    SensorsConfig::ideal()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Deserialize)]
    struct Holder {
        #[serde(deserialize_with = "deserialize")]
        sensors: SensorsConfig,
    }

    fn parse(v: serde_json::Value) -> Result<SensorsConfig, String> {
        serde_json::from_value::<Holder>(serde_json::json!({ "sensors": v }))
            .map(|h| h.sensors)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn names_and_objects_parse() {
        assert_eq!(parse("ideal".into()).unwrap(), SensorsConfig::ideal());
        assert_eq!(
            parse("realistic".into()).unwrap(),
            SensorsConfig::realistic()
        );
        let c = parse(serde_json::json!({"teeth": 60})).unwrap();
        assert_eq!((c.mode, c.teeth), (SensorMode::Realistic, 60));
        assert!(parse("perfect".into())
            .unwrap_err()
            .contains("got \"perfect\""));
        assert!(parse(serde_json::json!({"tooth": 3}))
            .unwrap_err()
            .contains("unknown field"));
    }

    #[test]
    fn bad_values_are_named() {
        let mut c = SensorsConfig::realistic();
        c.teeth = 2;
        assert_eq!(
            c.validate().unwrap_err().to_string(),
            "sensors.teeth must be in [4, 1000], got 2"
        );
        let mut c = SensorsConfig::ideal();
        c.accel_noise = -1.0;
        assert!(c
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("sensors.accel_noise must be in [0, 10]"));
    }
}
