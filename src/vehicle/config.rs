//! Configuration of a vehicle run: one JSON document, every field validated into the model.

use serde::{Deserialize, Serialize};

use super::body::Body;
use super::car::CarParams;
use super::driver::{DriverConfig, ManoeuvreConfig, ManoeuvreKind, Path};
use super::esc::{EscConfig, EscUnit};
use super::four_wheel_abs::{AbsUnitConfig, FourWheelAbs};
use super::iso3888::LaneLayout;
use super::road::RoadConfig;
use super::sensing::SensingConfig;
use crate::abs::brake::BrakeParams;
use crate::error::{check, ConfigError};

/// A whole run of the vehicle lab.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleConfig {
    /// Integration step (classical RK4), s.
    pub dt: f64,
    /// A trace row every this many steps.
    pub record_every: usize,
    /// A braking run ends when the car's speed falls below this, m/s.
    pub v_stop: f64,
    /// Most RK4 sub-steps a step may take where the wheels' spin mode needs them (1: none;
    /// past it the run stops by name).
    #[serde(default = "default_substeps")]
    pub substeps_max: u32,
    /// The car.
    #[serde(default)]
    pub car: CarParams,
    /// The road's friction map.
    #[serde(default)]
    pub road: RoadConfig,
    /// Road grade, rad (uphill along x positive).
    #[serde(default)]
    pub grade: f64,
    /// The manoeuvre.
    #[serde(default)]
    pub manoeuvre: ManoeuvreConfig,
    /// The path-following driver.
    #[serde(default)]
    pub driver: DriverConfig,
    /// The four-wheel ABS.
    #[serde(default)]
    pub abs: AbsUnitConfig,
    /// What the ABS and ESC units measure.
    #[serde(default)]
    pub sensors: SensingConfig,
    /// The ESC.
    #[serde(default)]
    pub esc: EscConfig,
    /// Split friction: after the shown run, the trade-off table of no ABS, ABS, ABS with
    /// select-low and ABS with the build-up delay ([`super::split_mu`]).
    #[serde(default)]
    pub split_mu_table: bool,
}

fn default_substeps() -> u32 {
    64
}

impl Default for VehicleConfig {
    fn default() -> Self {
        Self {
            dt: 4e-3,
            record_every: 1,
            v_stop: 1.0,
            substeps_max: default_substeps(),
            car: CarParams::default(),
            road: RoadConfig::default(),
            grade: 0.0,
            manoeuvre: ManoeuvreConfig::default(),
            driver: DriverConfig::default(),
            abs: AbsUnitConfig::default(),
            sensors: SensingConfig::default(),
            esc: EscConfig::default(),
            split_mu_table: false,
        }
    }
}

/// A validated configuration: everything a run needs.
#[derive(Clone, Debug)]
pub struct VehicleModel {
    /// The body, its road and its brakes.
    pub body: Body,
    /// The step, s.
    pub dt: f64,
    /// Steps of the longest run.
    pub steps: u64,
    /// Most sub-steps a step may take.
    pub substeps_max: u32,
    /// A trace row every this many steps.
    pub record_every: usize,
    /// Brake transport delay in steps.
    pub delay_steps: usize,
    /// Braking ends below this speed, m/s.
    pub v_stop: f64,
    /// The manoeuvre.
    pub manoeuvre: ManoeuvreConfig,
    /// The path-following driver.
    pub driver: DriverConfig,
    /// The intended path.
    pub path: Path,
    /// The sine with dwell: `A`, deg (given or measured), the shown amplitude and the series.
    pub swd: Option<SwdPlan>,
    /// The four-wheel ABS, or None.
    pub abs: Option<FourWheelAbs>,
    /// The ESC, or None.
    pub esc: Option<EscUnit>,
    /// The sensors' settings.
    pub sensors: SensingConfig,
    /// The split-friction table's variants after the shown run (empty: none).
    pub split_mu: Vec<super::split_mu::Variant>,
}

impl VehicleModel {
    /// The ISO 3888-2 lanes, for a lane change.
    pub fn lanes(&self) -> Option<&LaneLayout> {
        match &self.path {
            Path::Lanes(l) => Some(l),
            _ => None,
        }
    }
}

/// The sine with dwell's runs.
#[derive(Clone, Debug, PartialEq)]
pub struct SwdPlan {
    /// `A`, deg.
    pub a_deg: f64,
    /// Whether `A` was measured on this car (else given).
    pub a_measured: bool,
    /// The shown run's amplitude, deg.
    pub shown_deg: f64,
    /// The series' runs `(amplitude, left first)`, without the shown one; empty when the
    /// series is off.
    pub others: Vec<(f64, bool)>,
}

impl VehicleConfig {
    /// Validates the configuration into the model, or the first error, naming its field.
    pub fn build(&self) -> Result<VehicleModel, ConfigError> {
        check::within("dt", self.dt, 1e-5, 5e-3)?;
        if self.record_every == 0 || self.record_every > 1_000_000 {
            return Err(ConfigError::new(
                "record_every",
                format!("must be in [1, 1000000], got {}", self.record_every),
            ));
        }
        check::within("v_stop", self.v_stop, 0.1, 20.0)?;
        if !(1..=1024).contains(&self.substeps_max) {
            return Err(ConfigError::new(
                "substeps_max",
                format!("must be in [1, 1024], got {}", self.substeps_max),
            ));
        }
        check::within("grade", self.grade, -0.5, 0.5)?;
        self.car.validate()?;
        self.manoeuvre.validate()?;
        check::within("driver.preview_s", self.driver.preview_s, 0.05, 5.0)?;
        check::within("driver.lag_s", self.driver.lag_s, 0.0, 2.0)?;
        check::within("driver.rate_deg_s", self.driver.rate_deg_s, 1.0, 5000.0)?;
        check::within("driver.yaw_gain_s", self.driver.yaw_gain_s, 0.0, 10.0)?;
        let road = self.road.build()?;
        self.sensors.validate("sensors")?;
        let abs = self.abs.build(
            self.car.brake_lag,
            self.car.brake_p_max,
            self.car.brake_delay,
        )?;
        let esc = self.esc.build(&self.car, self.car.brake_p_max)?;
        if esc.is_some() && abs.is_none() {
            return Err(ConfigError::new(
                "esc.kind",
                "needs abs.controller.kind other than none: the ESC brakes wheels one by one and \
                 each wheel's ABS keeps it within the tyre's friction (UN R140: ESC works while \
                 ABS acts)",
            ));
        }
        let body = Body {
            car: self.car.clone(),
            road: road.clone(),
            brake: BrakeParams {
                lag: self.car.brake_lag,
                p_max: self.car.brake_p_max,
                rate_limit: None,
            },
            brake_gain: self.car.brake_gain(),
            wheels: self.car.wheel_positions(),
            hold_gains: [4.0, 4.0],
            loads: super::load_transfer::LoadTransfer::new(&self.car, self.grade),
            uniform: road.uniform(),
            grade_sc: libm::sincos(self.grade),
        };
        let duration = self.manoeuvre.duration();
        let steps = (duration / self.dt).ceil();
        check::step_count("dt", steps, "the manoeuvre's length over dt", "")?;
        crate::error::check::trace_memory(
            "record_every",
            steps / self.record_every as f64,
            super::trace::COLUMNS.len(),
        )?;
        let m = &self.manoeuvre;
        let path = match m.kind {
            ManoeuvreKind::LaneChange => Path::Lanes(LaneLayout::for_width(self.car.width, 0.0)),
            ManoeuvreKind::SplitMuBrake => Path::Straight,
            _ => Path::None,
        };
        let swd = if m.kind == ManoeuvreKind::SineWithDwell {
            let (a, measured) = match m.a_deg {
                Some(a) => (a, false),
                None => (super::series::measure_a(self, m.speed_kmh)?, true),
            };
            let amps = super::fmvss::amplitudes(a);
            let shown = m.amplitude_deg.unwrap_or(*amps.last().unwrap_or(&a));
            check::within("manoeuvre.amplitude_deg", shown, 1.0, 720.0)?;
            let mut others = Vec::new();
            if m.series {
                for &amp in &amps {
                    for left in [true, false] {
                        if !(amp == shown && left == m.left_first) {
                            others.push((amp, left));
                        }
                    }
                }
            }
            Some(SwdPlan {
                a_deg: a,
                a_measured: measured,
                shown_deg: shown,
                others,
            })
        } else {
            None
        };
        Ok(VehicleModel {
            body,
            dt: self.dt,
            steps: (duration / self.dt).ceil() as u64,
            substeps_max: self.substeps_max,
            record_every: self.record_every,
            delay_steps: (self.car.brake_delay / self.dt).round() as usize,
            v_stop: self.v_stop,
            manoeuvre: self.manoeuvre.clone(),
            driver: self.driver,
            path,
            swd,
            abs,
            esc,
            sensors: self.sensors.clone(),
            split_mu: if self.split_mu_table {
                super::split_mu::variants(self)?
            } else {
                Vec::new()
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_builds_and_bad_fields_are_named() {
        assert!(VehicleConfig::default().build().is_ok());
        let bad = VehicleConfig {
            dt: 0.1,
            ..VehicleConfig::default()
        };
        assert_eq!(bad.build().unwrap_err().field, "dt");
        let mut c = VehicleConfig::default();
        c.car.mass = f64::NAN;
        assert_eq!(c.build().unwrap_err().field, "car.mass");
    }
}
