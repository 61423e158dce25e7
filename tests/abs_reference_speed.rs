//! Issue 24, item 2: with realistic sensors the reference speed holds in every ABS preset.
//! Before, 28 of the 57 quarter-car presets with ABS either locked a wheel above the cut-out
//! speed or lost the car's speed by more than 0.3 m/s (`abs-ice-rules`: 25.6 m/s): the
//! wheel filter's tyre torque ran away on a wheel spinning up between edges, a locked wheel
//! taught the accelerometer's bias the brake's torque, and a brake released for a sample
//! passed for free rolling while the wheel was still far below the car.

mod common;

use common::{abs_preset, run_abs};
use rayon::prelude::*;
use serde_json::json;
use smclab::abs::config::AbsKind;

/// The quarter-car presets with ABS on and realistic sensors (the `-ideal` preset reads
/// the true state, the MathWorks pair too), but for the mismatch presets, which show what a
/// controller's model 10 % off costs (tests/abs_model_error.rs): with the wheel radius 10 %
/// high the reference speed from the wheels is 10 % high too.
fn sensed_presets() -> Vec<String> {
    common::preset_names("abs")
        .into_iter()
        .filter(|n| !n.ends_with("-mismatch"))
        .filter(|n| {
            let c = abs_preset(n, &[]);
            c.controller.kind != AbsKind::None
                && !c.sensors.is_ideal()
                && c.vehicle.form == smclab::abs::vehicle::Form::QuarterCar
                && c.road.len() == 1
        })
        .collect()
}

#[test]
fn every_sensed_preset_keeps_the_cars_speed_and_its_wheels_rolling() {
    let names = sensed_presets();
    assert_eq!(names.len(), 57, "{names:?}");
    let runs: Vec<(String, u64)> = names
        .iter()
        .flat_map(|n| (1..=3).map(move |seed| (n.clone(), seed)))
        .collect();
    let failures: Vec<String> = runs
        .par_iter()
        .filter_map(|(name, seed)| {
            let config = abs_preset(name, &[("sensors.seed", json!(seed))]);
            let valve = matches!(
                config.controller.kind,
                AbsKind::BangBang | AbsKind::RuleBased
            );
            let s = run_abs(&config).1;
            let err = s.estimated_speed_max_error.expect("sensed runs estimate");
            // The valve laws lock their wheel at their own settings on the true state too
            // (bang-bang in its first cycle, the driver's 150 bar passed through against a 400
            // bar/s release; the rules there and at low speed): for them the estimate alone is
            // checked here, and their lock is the law's (docs/abs-sensors.md).
            let lock = if valve {
                0.0
            } else {
                s.lock_time_s.unwrap_or(0.0)
            };
            (err > 0.3 || lock > 0.0)
                .then(|| format!("{name} seed {seed}: speed error {err:.3} m/s, lock {lock:.4} s"))
        })
        .collect();
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn the_worst_preset_of_before_now_stops_with_the_estimate_on_the_car() {
    // abs-ice-rules lost 25.6 m/s of the car's speed and abs-dry-fuzzy locked for 0.26 s.
    let ice = run_abs(&abs_preset("abs-ice-rules", &[])).1;
    assert!(ice.estimated_speed_max_error.unwrap() < 0.3, "{ice:?}");
    let dry = run_abs(&abs_preset("abs-dry-fuzzy", &[])).1;
    assert_eq!(dry.lock_time_s, None);
    assert!(dry.ratio_to_ideal.unwrap() < 1.07, "{dry:?}");
}
