//! The split-friction trade-off: the same stop with no ABS, with ABS on every wheel, with
//! select-low at the rear, with the yaw-moment build-up delay at the front, and with both (as
//! production units combine them), each to its
//! stopping distance, peak yaw rate, heading change and the driver's steering correction
//! (UN R13-H's split-adhesion limits: at most 120 deg within 2 s and 240 deg in all).

use serde::Serialize;

use super::body::ix;
use super::config::{VehicleConfig, VehicleModel};
use super::driver::ManoeuvreKind;
use super::run::Run;
use super::series::status;
use crate::abs::config::AbsKind;
use crate::error::ConfigError;

/// The build-up time of the table's build-up row when the configuration has none, s (the
/// middle of the 0.5 to 1 s production ramps are said to take).
pub const DEFAULT_BUILDUP_S: f64 = 0.7;

/// UN R13-H's steering-correction limits, deg: within the first 2 s, and in all.
pub const R13H_LIMITS_DEG: [f64; 2] = [120.0, 240.0];

/// One row's setting: its name and its model.
#[derive(Clone, Debug)]
pub struct Variant {
    /// `no ABS`, `ABS`, `ABS + select-low`, `ABS + build-up`, `ABS + select-low + build-up`.
    pub name: &'static str,
    /// The model of the row's run.
    pub model: Box<VehicleModel>,
}

/// One row of the table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SplitMuRow {
    /// The setting.
    pub variant: &'static str,
    /// Distance from the pedal's start to the stop, m; null when the car did not stop.
    pub stopping_distance_m: Option<f64>,
    /// When the car stopped, s; null when it did not.
    pub stopped_at_s: Option<f64>,
    /// Largest |r|, rad/s.
    pub peak_yaw_rate: f64,
    /// Largest |psi - psi_0|, deg.
    pub max_heading_change_deg: f64,
    /// Largest |steering-wheel angle|, deg: the driver's correction.
    pub steering_correction_deg: f64,
    /// Largest |steering-wheel angle| within 2 s of the pedal's start, deg.
    pub steering_correction_2s_deg: f64,
    /// True when the corrections are within UN R13-H's 120 deg in 2 s and 240 deg in all.
    pub within_r13h: bool,
    /// How the run ended (`completed`, `stopped_at_limit`, ...).
    pub status: &'static str,
}

/// The five rows' models for the split-friction stop of `config`: the ABS rows run the
/// configuration's law (sliding mode when it has none).
pub fn variants(config: &VehicleConfig) -> Result<Vec<Variant>, ConfigError> {
    if config.manoeuvre.kind != ManoeuvreKind::SplitMuBrake {
        return Err(ConfigError::new(
            "split_mu_table",
            format!(
                "is for manoeuvre.kind split_mu_brake, got {}",
                config.manoeuvre.kind()
            ),
        ));
    }
    let mut law = config.abs.clone();
    if law.controller.kind == AbsKind::None {
        law.controller.kind = AbsKind::SlidingMode;
    }
    law.rear_select_low = false;
    law.buildup_s = 0.0;
    let buildup = if config.abs.buildup_s > 0.0 {
        config.abs.buildup_s
    } else {
        DEFAULT_BUILDUP_S
    };
    let mut rows = Vec::new();
    for (name, kind, select_low, tb) in [
        ("no ABS", AbsKind::None, false, 0.0),
        ("ABS", law.controller.kind, false, 0.0),
        ("ABS + select-low", law.controller.kind, true, 0.0),
        ("ABS + build-up", law.controller.kind, false, buildup),
        (
            "ABS + select-low + build-up",
            law.controller.kind,
            true,
            buildup,
        ),
    ] {
        let mut c = config.clone();
        c.split_mu_table = false;
        c.abs = law.clone();
        c.abs.controller.kind = kind;
        c.abs.rear_select_low = select_low;
        c.abs.buildup_s = tb;
        rows.push(Variant {
            name,
            model: Box::new(c.build()?),
        });
    }
    Ok(rows)
}

/// One row's run, to its measures.
pub fn run_row(v: &Variant) -> SplitMuRow {
    let model = &v.model;
    let mut run = Run::new(model, 0.0, None);
    let start = model.manoeuvre.brake_start().unwrap_or(0.0);
    let psi0 = run.s[ix::PSI];
    let (mut peak_r, mut heading, mut steer, mut steer_2s, mut distance) =
        (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64, 0.0);
    while !run.finished() {
        let v0 = run.s[ix::VX].hypot(run.s[ix::VY]);
        run.step(&model.body);
        let s = &run.s;
        peak_r = peak_r.max(s[ix::R].abs());
        heading = heading.max((s[ix::PSI] - psi0).abs().to_degrees());
        let sw = run.command.steering_wheel.abs().to_degrees();
        steer = steer.max(sw);
        if run.t <= start + 2.0 {
            steer_2s = steer_2s.max(sw);
        }
        if run.t > start {
            distance += 0.5 * (v0 + s[ix::VX].hypot(s[ix::VY])) * model.dt;
        }
    }
    SplitMuRow {
        variant: v.name,
        stopping_distance_m: run.stopped.then_some(distance),
        stopped_at_s: run.stopped.then_some(run.t),
        peak_yaw_rate: peak_r,
        max_heading_change_deg: heading,
        steering_correction_deg: steer,
        steering_correction_2s_deg: steer_2s,
        within_r13h: steer_2s <= R13H_LIMITS_DEG[0] && steer <= R13H_LIMITS_DEG[1],
        status: status(&run.outcome),
    }
}
