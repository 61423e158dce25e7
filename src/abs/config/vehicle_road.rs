//! The vehicle, the road's segments, the brake and the driver of an ABS-lab run, and how
//! they are checked and built.

use serde::{Deserialize, Serialize};

use super::{MAX_SEGMENTS, MAX_TABLE_POINTS};
use crate::abs::friction::{FrictionTable, SURFACES};
use crate::abs::road::{Road, Segment};
use crate::abs::vehicle::{Form, Vehicle};
use crate::error::{check, ConfigError};

/// Vehicle parameters; the fields a form does not use are kept.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleConfig {
    /// `quarter_car`, `two_axle` or `mathworks`.
    pub form: Form,
    /// Total mass, kg.
    pub mass: f64,
    /// Gravity, m/s^2.
    pub g: f64,
    /// Rolling radius, m.
    pub wheel_radius: f64,
    /// Inertia of one wheel, kg m^2.
    pub wheel_inertia: f64,
    /// Centre-of-gravity height, m (two-axle).
    pub cg_height: f64,
    /// Wheelbase, m (two-axle).
    pub wheelbase: f64,
    /// Front axle to centre of gravity, m (two-axle).
    pub cg_to_front: f64,
    /// Drag area `C_d A`, m^2; 0 for none.
    pub drag_area: f64,
    /// Air density, kg/m^3.
    pub air_density: f64,
    /// Rolling-resistance coefficient; 0 for none.
    pub rolling_resistance: f64,
    /// Grade, rise over run, positive uphill.
    pub grade: f64,
    /// Tire relaxation length, m: first-order slip dynamics `lambda_t' = (v / L)(lambda -
    /// lambda_t)`; 0 for none.
    pub relaxation_length: f64,
    /// Largest wheel speed, rad/s (the MathWorks example clamps at 1000).
    pub omega_max: f64,
}

/// One road segment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentConfig {
    /// Start position, m (the first segment starts at 0).
    pub from_m: f64,
    /// A built-in surface name, or `table` for `table`.
    pub surface: String,
    /// `[slip, mu]` points when `surface` is `table`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub table: Vec<[f64; 2]>,
}

/// Brake actuator parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BrakeConfig {
    /// Transport delay `T_d`, s.
    pub delay: f64,
    /// Hydraulic lag `tau`, s.
    pub lag: f64,
    /// Largest pressure, bar.
    pub p_max: f64,
    /// Brake torque per bar of one wheel, N m/bar: `[front, rear]` (the quarter car uses the
    /// first).
    pub gain: [f64; 2],
    /// Valve apply rate, bar/s (apply mode).
    pub apply_rate: f64,
    /// Valve release rate, bar/s (release mode).
    pub release_rate: f64,
    /// Largest rise and fall rates of the pressure on the pressure path, bar/s; null for none.
    pub rate_limit: Option<[f64; 2]>,
}

/// The driver's pedal: a pressure demand from `t = 0`, reached at once or along a ramp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriverConfig {
    /// Demanded pressure, bar.
    pub pressure: f64,
    /// Time to reach it, s (0 for a step).
    pub ramp_time: f64,
}

/// The driver's demand as the model reads it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Driver {
    /// Demanded pressure, bar.
    pub pressure: f64,
    /// Time to reach it, s (0 for a step).
    pub ramp_time: f64,
    /// The actuator's largest pressure, bar.
    pub p_max: f64,
}

impl Driver {
    /// The driver's demand at `t`, bar, never above `P_max`.
    pub fn pressure_at(&self, t: f64) -> f64 {
        let p = if self.ramp_time > 0.0 {
            self.pressure * (t / self.ramp_time).clamp(0.0, 1.0)
        } else {
            self.pressure
        };
        p.min(self.p_max)
    }
}

impl VehicleConfig {
    pub(super) fn build(&self) -> Result<Vehicle, ConfigError> {
        let f = |name: &str| format!("vehicle.{name}");
        let v = Vehicle {
            form: self.form,
            mass: check::positive(&f("mass"), self.mass)?,
            g: check::positive(&f("g"), self.g)?,
            wheel_radius: check::positive(&f("wheel_radius"), self.wheel_radius)?,
            wheel_inertia: check::positive(&f("wheel_inertia"), self.wheel_inertia)?,
            cg_height: check::non_negative(&f("cg_height"), self.cg_height)?,
            wheelbase: check::positive(&f("wheelbase"), self.wheelbase)?,
            cg_to_front: check::positive(&f("cg_to_front"), self.cg_to_front)?,
            drag_area: check::non_negative(&f("drag_area"), self.drag_area)?,
            air_density: check::non_negative(&f("air_density"), self.air_density)?,
            rolling_resistance: check::within(
                &f("rolling_resistance"),
                self.rolling_resistance,
                0.0,
                0.5,
            )?,
            grade: check::within(&f("grade"), self.grade, -1.0, 1.0)?,
        };
        if v.cg_to_front >= v.wheelbase {
            return Err(ConfigError::new(
                f("cg_to_front"),
                format!(
                    "must be < vehicle.wheelbase ({}), got {}",
                    v.wheelbase, v.cg_to_front
                ),
            ));
        }
        // With friction up to 2 the load-transfer balance m - (m h / L)(mu_f - mu_r) stays
        // positive for h < L / 4; a taller car would pitch over before it braked.
        if v.cg_height >= 0.25 * v.wheelbase {
            return Err(ConfigError::new(
                f("cg_height"),
                format!(
                    "must be < a quarter of vehicle.wheelbase ({}), got {}",
                    0.25 * v.wheelbase,
                    v.cg_height
                ),
            ));
        }
        Ok(v)
    }
}

/// Builds and checks the road: at least one segment, the first at 0, starts increasing.
pub(super) fn build_road(segments: &[SegmentConfig]) -> Result<Road, ConfigError> {
    if segments.is_empty() || segments.len() > MAX_SEGMENTS {
        return Err(ConfigError::new(
            "road",
            format!(
                "must list 1 to {MAX_SEGMENTS} segments, got {}",
                segments.len()
            ),
        ));
    }
    // Counts first, so that a huge table is refused before it is read.
    for (i, s) in segments.iter().enumerate() {
        if s.table.len() > MAX_TABLE_POINTS {
            return Err(ConfigError::new(
                format!("road.{i}.table"),
                format!(
                    "must have at most {MAX_TABLE_POINTS} points, got {}",
                    s.table.len()
                ),
            ));
        }
    }
    let mut out = Vec::with_capacity(segments.len());
    for (i, s) in segments.iter().enumerate() {
        let field = format!("road.{i}");
        let from = check::non_negative(&format!("{field}.from_m"), s.from_m)?;
        if i == 0 && from != 0.0 {
            return Err(ConfigError::new(
                format!("{field}.from_m"),
                format!("must be 0 for the first segment, got {from}"),
            ));
        }
        if i > 0 && from <= segments[i - 1].from_m {
            return Err(ConfigError::new(
                format!("{field}.from_m"),
                format!(
                    "must be greater than the previous segment's start ({}), got {from}",
                    segments[i - 1].from_m
                ),
            ));
        }
        let table = if s.surface == "table" {
            FrictionTable::new(&s.table, &format!("{field}.table"))?
        } else if let Some(k) = SURFACES.iter().position(|b| b.name == s.surface) {
            FrictionTable::builtin(k)
        } else {
            let names: Vec<&str> = SURFACES.iter().map(|b| b.name).collect();
            return Err(ConfigError::new(
                format!("{field}.surface"),
                format!(
                    "must be one of {} or \"table\", got \"{}\"",
                    names.join(", "),
                    s.surface
                ),
            ));
        };
        out.push(Segment {
            from_m: from,
            name: s.surface.clone(),
            table,
        });
    }
    Ok(Road::new(out))
}
