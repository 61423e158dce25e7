//! What the controller believes of the plant (issue 24, item 5): every law, the predictor and
//! the sensors' filters were given the plant's own wheel radius, wheel inertia, brake gain,
//! brake lag, transport delay and mass, and a pressure sensor on every wheel. Here each can be
//! wrong by a given share, and the pressure sensor absent: the unit then reads its own model
//! of the brake (the commands it sent through its believed delay and lag), never the plant's
//! pressure.

use serde::{Deserialize, Serialize};

use crate::error::{check, ConfigError};

/// The controller's errors, per cent of the plant's value (0: exact), and its pressure sensor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ModelErrorConfig {
    /// Wheel radius `R`, per cent.
    pub radius: f64,
    /// Wheel inertia `J`, per cent.
    pub inertia: f64,
    /// Brake gain `K_b` (torque per bar), per cent.
    pub brake_gain: f64,
    /// Brake lag `tau`, per cent.
    pub lag: f64,
    /// Transport delay `T_d`, per cent.
    pub delay: f64,
    /// Vehicle mass (the normal loads the laws compute), per cent.
    pub mass: f64,
    /// Each wheel has a pressure sensor (false: the unit reads its own brake model).
    pub pressure_sensor: bool,
}

impl Default for ModelErrorConfig {
    fn default() -> Self {
        Self {
            radius: 0.0,
            inertia: 0.0,
            brake_gain: 0.0,
            lag: 0.0,
            delay: 0.0,
            mass: 0.0,
            pressure_sensor: true,
        }
    }
}

/// The validated errors as factors on the plant's values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelError {
    /// `R` believed / `R`.
    pub radius: f64,
    /// `J` believed / `J`.
    pub inertia: f64,
    /// `K_b` believed / `K_b`.
    pub brake_gain: f64,
    /// `tau` believed / `tau`.
    pub lag: f64,
    /// `T_d` believed / `T_d`.
    pub delay: f64,
    /// Mass believed / mass.
    pub mass: f64,
    /// Each wheel has a pressure sensor.
    pub pressure_sensor: bool,
}

impl ModelError {
    /// No error, and a pressure sensor.
    pub const EXACT: Self = Self {
        radius: 1.0,
        inertia: 1.0,
        brake_gain: 1.0,
        lag: 1.0,
        delay: 1.0,
        mass: 1.0,
        pressure_sensor: true,
    };
}

impl ModelErrorConfig {
    /// Each error within [-50, 100] per cent.
    pub fn build(&self) -> Result<ModelError, ConfigError> {
        let f = |name: &str, v: f64| -> Result<f64, ConfigError> {
            Ok(1.0 + check::within(&format!("model_error.{name}"), v, -50.0, 100.0)? / 100.0)
        };
        Ok(ModelError {
            radius: f("radius", self.radius)?,
            inertia: f("inertia", self.inertia)?,
            brake_gain: f("brake_gain", self.brake_gain)?,
            lag: f("lag", self.lag)?,
            delay: f("delay", self.delay)?,
            mass: f("mass", self.mass)?,
            pressure_sensor: self.pressure_sensor,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_are_exact_and_bad_errors_are_named() {
        assert_eq!(
            ModelErrorConfig::default().build().unwrap(),
            ModelError::EXACT
        );
        let c = ModelErrorConfig {
            radius: 10.0,
            mass: -20.0,
            ..Default::default()
        };
        let m = c.build().unwrap();
        assert!((m.radius - 1.1).abs() < 1e-15 && (m.mass - 0.8).abs() < 1e-15);
        let e = ModelErrorConfig {
            lag: -60.0,
            ..Default::default()
        }
        .build()
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "model_error.lag must be in [-50, 100], got -60"
        );
    }
}
