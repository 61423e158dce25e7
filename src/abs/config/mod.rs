//! Configuration of an ABS-lab run: one JSON document, every field validated. The run and
//! its model here; the controller's settings in `controller.rs`, the vehicle, road, brake
//! and driver in `vehicle_road.rs`.

use serde::{Deserialize, Serialize};

use super::brake::BrakeParams;
use super::controller::AbsController;
use super::road::Road;
use super::sensors::SensorsConfig;
use super::vehicle::{Form, Vehicle};
use crate::error::{check, ConfigError};
pub use controller::{AbsControllerConfig, AbsKind, IdMethod, InnerKind};
pub use vehicle_road::{BrakeConfig, Driver, DriverConfig, SegmentConfig, VehicleConfig};

mod controller;
mod vehicle_road;
use vehicle_road::build_road;

/// A whole braking run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AbsConfig {
    /// Initial speed, km/h.
    pub v0_kmh: f64,
    /// Integration step, s.
    pub dt: f64,
    /// Controller sample period, s (a whole multiple of `dt`).
    pub controller_period: f64,
    /// The run gives up (as not stopped) after this time, s.
    pub t_max: f64,
    /// Record one trace row every `record_every` steps.
    pub record_every: usize,
    /// Below this speed ABS hands back to plain braking, m/s.
    pub cut_out_speed: f64,
    /// The car counts as stopped below this speed, m/s.
    pub stop_speed: f64,
    /// The vehicle.
    pub vehicle: VehicleConfig,
    /// Road segments, by start position.
    pub road: Vec<SegmentConfig>,
    /// The brake actuator.
    pub brake: BrakeConfig,
    /// The driver's pedal.
    pub driver: DriverConfig,
    /// The ABS controller of every wheel unit.
    pub controller: AbsControllerConfig,
    /// What the controllers sense: `"ideal"` (the true state), `"realistic"` or the realistic
    /// sensors' settings. A config without it measures the truth.
    #[serde(
        default = "super::sensors::settings::default_ideal",
        deserialize_with = "super::sensors::settings::deserialize"
    )]
    pub sensors: SensorsConfig,
    /// Fixed-step RK4 at `dt`, or the error-controlled Dormand-Prince 5(4).
    #[serde(default)]
    pub integrator: crate::integrator::IntegratorConfig,
    /// How the controller's model of the plant is wrong, and whether it has pressure sensors
    /// (absent: exact, with sensors).
    #[serde(default)]
    pub model_error: super::model_error::ModelErrorConfig,
}

/// The complete, validated model of a braking run: everything the simulation reads. Built by
/// [`AbsConfig::build`]; the simulation never looks at the configuration again.
#[derive(Clone, Debug)]
pub struct AbsModel {
    /// The vehicle.
    pub vehicle: Vehicle,
    /// The road.
    pub road: Road,
    /// The actuator.
    pub brake: BrakeParams,
    /// Brake torque per bar of one wheel, `[front, rear]`, N m/bar.
    pub brake_gain: [f64; 2],
    /// The driver's pedal.
    pub driver: Driver,
    /// One controller per wheel unit.
    pub controllers: Vec<AbsController>,
    /// Initial speed, m/s.
    pub v0: f64,
    /// Integration step, s.
    pub dt: f64,
    /// Controller sample period, s.
    pub controller_period: f64,
    /// Integration steps per controller sample.
    pub hold_steps: usize,
    /// Transport delay in integration steps (`brake.delay / dt`, a whole number).
    pub delay_steps: usize,
    /// The run gives up after this time, s.
    pub t_max: f64,
    /// Steps per recorded trace row.
    pub record_every: usize,
    /// Below this speed ABS hands back to plain braking, m/s.
    pub cut_out_speed: f64,
    /// The car counts as stopped below this speed, m/s.
    pub stop_speed: f64,
    /// Tire relaxation length, m (0 for none).
    pub relaxation_length: f64,
    /// Largest wheel speed, rad/s.
    pub omega_max: f64,
    /// The laws see the wheel predicted over the transport delay.
    pub predictor: bool,
    /// The predictor's slope dF/dlambda before any sample, per newton of load.
    pub predictor_slope: f64,
    /// The predictor's slope regression window, s (0: successive differences).
    pub predictor_slope_window: f64,
    /// The anticipating start's friction guess, when on.
    pub start_mu: Option<f64>,
    /// The low-speed pressure hold, when on.
    pub hold: Option<super::low_speed_hold::HoldSettings>,
    /// What the laws sense.
    pub sensors: SensorsConfig,
    /// The error-controlled integrator's tolerances; None for fixed-step RK4.
    pub tolerances: Option<crate::integrator::Tolerances>,
    /// What the controller believes of the plant.
    pub model_error: super::model_error::ModelError,
}

/// Most road segments.
pub const MAX_SEGMENTS: usize = 1000;

/// Most points of a user friction table.
pub const MAX_TABLE_POINTS: usize = 10_000;

/// Trace columns of the run before the wheels, and per wheel unit.
pub const TRACE_COLUMNS: [usize; 2] = [6, 7];

/// `n = period / dt` when it is a whole number (within 1e-6), for `field`.
fn whole_multiple(field: &str, period: f64, dt: f64) -> Result<usize, ConfigError> {
    let n = period / dt;
    if n.round() < 1.0 || (n - n.round()).abs() > 1e-6 * n.max(1.0) {
        return Err(ConfigError::new(
            field,
            format!(
                "must be a whole multiple of dt ({}), got {}",
                crate::error::num(dt),
                crate::error::num(period)
            ),
        ));
    }
    Ok(n.round() as usize)
}

impl AbsConfig {
    /// Validates every field and builds the complete model of the run.
    pub fn build(&self) -> Result<AbsModel, ConfigError> {
        let v0 = check::within("v0_kmh", self.v0_kmh, 0.1, 400.0)? / 3.6;
        check::within("dt", self.dt, 1e-6, 1e-3)?;
        check::positive("t_max", self.t_max)?;
        let steps = self.t_max / self.dt;
        let fits = format!(
            "t_max at most {} s fits at dt = {} s",
            crate::error::num(check::fitting_time(self.dt)),
            crate::error::num(self.dt)
        );
        check::step_count("t_max", steps, "t_max/dt", &fits)?;
        if self.record_every == 0 {
            return Err(ConfigError::new("record_every", "must be >= 1, got 0"));
        }
        let wheel_units = if self.vehicle.form == Form::TwoAxle {
            2
        } else {
            1
        };
        check::trace_memory(
            "record_every",
            (steps / self.record_every as f64).ceil() + 2.0,
            TRACE_COLUMNS[0] + TRACE_COLUMNS[1] * wheel_units,
        )?;
        check::non_negative("cut_out_speed", self.cut_out_speed)?;
        check::within("stop_speed", self.stop_speed, 1e-6, v0)?;
        check::positive("controller_period", self.controller_period)?;
        if self.controller_period > self.t_max {
            return Err(ConfigError::new(
                "controller_period",
                format!(
                    "must be at most t_max ({} s), got {}: the controller would never act",
                    crate::error::num(self.t_max),
                    crate::error::num(self.controller_period)
                ),
            ));
        }
        let hold_steps = whole_multiple("controller_period", self.controller_period, self.dt)?;
        let vehicle = self.vehicle.build()?;
        let road = build_road(&self.road)?;
        let b = &self.brake;
        check::within("brake.delay", b.delay, 0.0, 1.0)?;
        // The delay line holds whole steps: a delay between two steps is refused, never
        // rounded silently.
        let delay_steps = if b.delay == 0.0 {
            0
        } else {
            whole_multiple("brake.delay", b.delay, self.dt)?
        };
        let brake = BrakeParams {
            lag: check::positive("brake.lag", b.lag)?,
            p_max: check::positive("brake.p_max", b.p_max)?,
            rate_limit: match b.rate_limit {
                None => None,
                Some([rise, fall]) => Some([
                    check::positive("brake.rate_limit.0", rise)?,
                    check::positive("brake.rate_limit.1", fall)?,
                ]),
            },
        };
        check::positive("brake.gain.0", b.gain[0])?;
        check::positive("brake.gain.1", b.gain[1])?;
        check::positive("brake.apply_rate", b.apply_rate)?;
        check::positive("brake.release_rate", b.release_rate)?;
        check::non_negative("driver.pressure", self.driver.pressure)?;
        check::non_negative("driver.ramp_time", self.driver.ramp_time)?;
        let controllers = (0..vehicle.wheels())
            .map(|_| self.controller.build(&self.brake))
            .collect::<Result<_, _>>()?;
        let v = &self.vehicle;
        check::non_negative("vehicle.relaxation_length", v.relaxation_length)?;
        check::positive("vehicle.omega_max", v.omega_max)?;
        if self.integrator.method == crate::integrator::Method::Rosenbrock {
            return Err(ConfigError::new(
                "integrator.method",
                "must be rk4 or dormand_prince in the ABS lab, got rosenbrock (the linearly implicit method is the tracking lab's, for its stiff sigma mode)",
            ));
        }
        let tolerances = self.integrator.build()?;
        Ok(AbsModel {
            tolerances,
            model_error: self.model_error.build()?,
            driver: Driver {
                pressure: self.driver.pressure,
                ramp_time: self.driver.ramp_time,
                p_max: brake.p_max,
            },
            vehicle,
            road,
            brake,
            brake_gain: b.gain,
            controllers,
            v0,
            dt: self.dt,
            controller_period: self.controller_period,
            hold_steps,
            delay_steps,
            t_max: self.t_max,
            record_every: self.record_every,
            cut_out_speed: self.cut_out_speed,
            stop_speed: self.stop_speed,
            relaxation_length: v.relaxation_length,
            omega_max: v.omega_max,
            predictor: self.controller.predictor()?,
            predictor_slope: self.controller.predictor_slope()?,
            predictor_slope_window: match self.controller.predictor_slope_window {
                Some(w) => check::within("controller.predictor_slope_window", w, 0.0, 10.0)?,
                None if self.sensors.is_ideal() => 0.0,
                None => SENSED_SLOPE_WINDOW,
            },
            start_mu: self.controller.start_mu(self.brake.delay)?,
            hold: self.controller.hold()?,
            sensors: {
                self.sensors.validate()?;
                self.sensors.clone()
            },
        })
    }
}

/// The predictor's slope regression window with realistic sensors, s: over 0.03 to 0.1 s the
/// stops at T_d = 50 ms differ by about their seed-to-seed spread (docs/abs-sensors.md).
const SENSED_SLOPE_WINDOW: f64 = 0.03;
