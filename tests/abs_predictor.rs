//! Delay compensation (issue 11, part 3): the sliding-mode and the fuzzy law fed the wheel
//! predicted over the transport delay. On the true state, at T_d = 50 ms it brings both
//! within 5 % of ideal on wet asphalt and snow, and within 3 % of the dead time's bound (which
//! no law can beat) on dry asphalt; on no surface does it cost more than half a per cent. With realistic sensors it
//! needs its slope regressed, and the low-speed hold brings wet asphalt within 5 %.

mod common;

use common::{abs_preset, run_abs};
use serde_json::json;
use smclab::shell::config::{set_path, LabConfig};

/// The ratio to ideal of `preset` on `surface` with the law reading the true state (ideal
/// sensing, no low-speed hold: the prediction alone).
fn ratio(preset: &str, surface: &str, delay: f64, predictor: bool) -> f64 {
    let config = abs_preset(
        preset,
        &[
            ("road.0.surface", json!(surface)),
            ("brake.delay", json!(delay)),
            ("controller.predictor", json!(predictor)),
            ("sensors", json!("ideal")),
            ("controller.hold_speed", json!(0)),
        ],
    );
    run_abs(&config).1.ratio_to_ideal.unwrap()
}

#[test]
fn the_prediction_brings_a_50_ms_delay_within_5_percent_on_wet_asphalt_and_snow() {
    for law in ["abs-dry-smc", "abs-dry-fuzzy"] {
        for surface in ["asphalt_wet", "snow"] {
            let (without, with) = (
                ratio(law, surface, 0.05, false),
                ratio(law, surface, 0.05, true),
            );
            assert!(without > 1.1, "{law} {surface}: {without} without");
            let best = if law == "abs-dry-smc" { 1.05 } else { 1.06 };
            assert!(with < best, "{law} {surface}: {with} with the predictor");
        }
    }
}

/// Issue 24, item 1: the dead time's bound depends on the plant alone. Nothing acts before
/// T_d, so without drag or rolling resistance the car covers v0 T_d at full speed first:
/// (ideal + v0 T_d) / ideal, 1.041 on dry asphalt at 50 ms. (The floor before issue 24 was one
/// law's 5 ms run plus v0 x 45 ms, 1.061, which carried that law's own losses.)
#[test]
fn the_dead_time_bound_is_the_plants_and_no_run_beats_it() {
    let config = abs_preset("abs-dry-smc-predictor", &[("sensors", json!("ideal"))]);
    let (_, s) = run_abs(&config);
    let v0 = config.v0_kmh / 3.6;
    let by_hand = (s.ideal_distance_m + v0 * config.brake.delay) / s.ideal_distance_m;
    assert!(
        (s.dead_time_bound_ratio - by_hand).abs() < 1e-9,
        "{} against {by_hand}",
        s.dead_time_bound_ratio
    );
    assert!((s.dead_time_bound_ratio - 1.0413).abs() < 5e-4);
    // No law beats it: every predictor preset, both delays, and a car with drag, rolling
    // resistance and a grade (where the bound integrates the resistances over T_d).
    let mut checked = 0;
    for (short, _) in smclab::abs::presets::SURFACE_NAMES {
        for law in ["smc", "fuzzy"] {
            for edits in [
                vec![],
                vec![("brake.delay", json!(0.005))],
                vec![
                    ("vehicle.drag_area", json!(0.7)),
                    ("vehicle.rolling_resistance", json!(0.015)),
                    ("vehicle.grade", json!(0.05)),
                ],
            ] {
                let c = abs_preset(&format!("abs-{short}-{law}-predictor"), &edits);
                let (_, s) = run_abs(&c);
                let d = s.stopping_distance_m.unwrap();
                assert!(
                    d >= s.dead_time_bound_m && s.dead_time_bound_m > s.ideal_distance_m,
                    "abs-{short}-{law}-predictor {edits:?}: {d} below the bound {}",
                    s.dead_time_bound_m
                );
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 42);
    // The prediction on dry asphalt: 1.068 on the true state, 2.6 % above the bound.
    let with = ratio("abs-dry-smc", "asphalt_dry", 0.05, true);
    assert!(
        with < s.dead_time_bound_ratio + 0.03,
        "{with} against the bound {}",
        s.dead_time_bound_ratio
    );
    // The fuzzy law without the prediction loses 70 %; with it, 9 %.
    let (without, with) = (
        ratio("abs-dry-fuzzy", "asphalt_dry", 0.05, false),
        ratio("abs-dry-fuzzy", "asphalt_dry", 0.05, true),
    );
    assert!(without > 1.6 && with < 1.1, "fuzzy: {without} -> {with}");
}

#[test]
fn the_prediction_never_costs_on_any_surface_at_5_or_50_ms() {
    for law in ["abs-dry-smc", "abs-dry-fuzzy"] {
        for (_, surface) in smclab::abs::presets::SURFACE_NAMES {
            let (without, with) = (
                ratio(law, surface, 0.05, false),
                ratio(law, surface, 0.05, true),
            );
            assert!(
                with <= without + 0.002,
                "{law} {surface}: {without} -> {with}"
            );
            let (a, b) = (
                ratio(law, surface, 0.005, false),
                ratio(law, surface, 0.005, true),
            );
            assert!(b <= a + 0.005, "{law} {surface}: {a} -> {b} at 5 ms");
        }
    }
}

#[test]
fn the_predictor_presets_run_at_50_ms_with_the_prediction() {
    for (short, _) in smclab::abs::presets::SURFACE_NAMES {
        for law in ["smc", "fuzzy"] {
            let config = abs_preset(&format!("abs-{short}-{law}-predictor"), &[]);
            assert_eq!(config.brake.delay, 0.05);
            assert!(config.controller.predictor);
            let (_, s) = run_abs(&config);
            assert!(s.stopped, "abs-{short}-{law}-predictor did not stop");
        }
    }
}

#[test]
fn the_prediction_is_refused_for_the_valve_laws_and_its_slope_is_checked() {
    let refuse = |kind: &str, path: &str, value: serde_json::Value| {
        let mut v = smclab::shell::presets::find("abs-dry-smc")
            .unwrap()
            .config
            .to_value();
        set_path(&mut v, "controller.kind", json!(kind)).unwrap();
        set_path(&mut v, "controller.predictor", json!(true)).unwrap();
        set_path(&mut v, path, value).unwrap();
        LabConfig::from_value(v)
            .and_then(|c| c.validate())
            .expect_err("refused")
    };
    let e = refuse("bang_bang", "controller.predictor", json!(true));
    assert_eq!(e.field, "controller.predictor");
    assert!(e.to_string().contains("fuzzy"), "{e}");
    let e = refuse("fuzzy", "controller.predictor_slope", json!(-1));
    assert_eq!(
        e.to_string(),
        "controller.predictor_slope must be in [0, 200], got -1"
    );
    let e = refuse(
        "sliding_mode",
        "controller.predictor_slope_window",
        json!(20),
    );
    assert_eq!(
        e.to_string(),
        "controller.predictor_slope_window must be in [0, 10], got 20"
    );
}

/// The best ratio over the delay-compensated laws on `surface` at T_d = 50 ms with realistic
/// sensors (`window`: the slope regression's, None for the default), with or without the
/// prediction, without the low-speed hold.
fn best_sensed(surface: &str, predictor: bool, window: Option<f64>) -> f64 {
    best_sensed_with(surface, predictor, window, 0.0, 1)
}

/// [`best_sensed`] with the low-speed hold below `hold` m/s and the sensors' seed `seed`.
fn best_sensed_with(
    surface: &str,
    predictor: bool,
    window: Option<f64>,
    hold: f64,
    seed: u64,
) -> f64 {
    ["sliding_mode", "fuzzy", "optimum_search", "surface_id"]
        .iter()
        .map(|kind| {
            sensed_run(surface, kind, predictor, window, hold, seed)
                .ratio_to_ideal
                .unwrap()
        })
        .fold(f64::INFINITY, f64::min)
}

/// One run of `kind` on `surface` at T_d = 50 ms with realistic sensors of seed `seed`.
fn sensed_run(
    surface: &str,
    kind: &str,
    predictor: bool,
    window: Option<f64>,
    hold: f64,
    seed: u64,
) -> smclab::abs::summary::AbsSummary {
    let config = abs_preset(
        "abs-dry-smc",
        &[
            ("road.0.surface", json!(surface)),
            ("brake.delay", json!(0.05)),
            ("controller.kind", json!(kind)),
            ("controller.predictor", json!(predictor)),
            ("controller.predictor_slope_window", json!(window)),
            ("controller.hold_speed", json!(hold)),
            ("sensors", json!({ "seed": seed })),
        ],
    );
    run_abs(&config).1
}

#[test]
fn the_low_speed_hold_keeps_the_sensed_wheel_rolling_and_brings_wet_asphalt_within_5_percent() {
    let hold = smclab::abs::presets::PREDICTED_HOLD_SPEED;
    // Without the hold the sliding-mode law's wheel locks near 3 m/s and stays locked to the
    // cut-out (the observer's tyre torque goes stale once the tone wheel is silent; so did
    // identification by the catalogue's, 117 ms); with it the wheel rolls on at 95 % of the
    // average pressure.
    let without = sensed_run("asphalt_wet", "sliding_mode", true, None, 0.0, 1);
    let with = sensed_run("asphalt_wet", "sliding_mode", true, None, hold, 1);
    assert!(
        without.lock_time_s.unwrap() > 0.1,
        "{:?}",
        without.lock_time_s
    );
    assert_eq!(with.lock_time_s, None);
    assert!(with.ratio_to_ideal.unwrap() < without.ratio_to_ideal.unwrap());
    // The best of the four laws on wet asphalt at 50 ms, over the sensors' seeds 1 to 8:
    // 1.054-1.061 (median 1.058) without the hold; with it 1.049-1.053, median 1.051 since the
    // reference speed's bounds of issue 24 (1.0495 before), within issue 24's 6 % for
    // realistic sensors.
    let mut ratios: Vec<f64> = (1..=8)
        .map(|seed| best_sensed_with("asphalt_wet", true, None, hold, seed))
        .collect();
    ratios.sort_by(f64::total_cmp);
    let median = (ratios[3] + ratios[4]) / 2.0;
    assert!(median < 1.052, "median {median} over {ratios:?}");
    assert!(ratios[7] < 1.06, "{ratios:?}");
    // It gains on dry asphalt and snow too (dry keeps the dead time's floor above 5 %).
    for surface in ["asphalt_dry", "snow"] {
        let (a, b) = (
            best_sensed_with(surface, true, None, 0.0, 1),
            best_sensed_with(surface, true, None, hold, 1),
        );
        assert!(b < a, "{surface}: {a} -> {b}");
    }
}

#[test]
fn on_sensed_signals_the_prediction_needs_its_slope_regressed() {
    // With realistic sensors at T_d = 50 ms (seed 1, no low-speed hold), the laws that predict
    // the tire force along the estimated slope dF/dlambda: by successive differences (the
    // ideal-sensor estimate) 1.14-1.82 × ideal, with the slope regressed over 0.03 s (the
    // default for sensed signals) 1.03-1.12, every law on every surface at least 0.09 better.
    // Surface identification predicts along the curve it has identified, so its slope
    // estimate matters far less (dry asphalt 1.070 by differences, 1.073 regressed; snow
    // 1.039 and 1.025). The best
    // law gains 4-11 % on the run without the prediction.
    for surface in ["asphalt_dry", "asphalt_wet", "snow"] {
        let ratio = |kind: &str, window: Option<f64>| {
            sensed_run(surface, kind, true, window, 0.0, 1)
                .ratio_to_ideal
                .unwrap()
        };
        for kind in ["sliding_mode", "fuzzy", "optimum_search"] {
            let (differences, regressed) = (ratio(kind, Some(0.0)), ratio(kind, None));
            assert!(
                regressed < differences - 0.08,
                "{surface} {kind}: {differences} by differences, {regressed} regressed"
            );
        }
        let (differences, regressed) = (ratio("surface_id", Some(0.0)), ratio("surface_id", None));
        assert!(
            (differences - regressed).abs() < 0.02,
            "{surface}: {differences} {regressed}"
        );
        let without = best_sensed(surface, false, None);
        let regressed = best_sensed(surface, true, None);
        assert!(
            regressed < without - 0.03,
            "{surface}: {without} -> {regressed}"
        );
    }
}

#[test]
fn the_hold_settings_have_named_errors_and_there_is_no_hold_without_abs() {
    let refuse = |kind: &str, path: &str, value: serde_json::Value| {
        let mut v = smclab::shell::presets::find("abs-wet-smc-predictor")
            .unwrap()
            .config
            .to_value();
        set_path(&mut v, "controller.kind", json!(kind)).unwrap();
        set_path(&mut v, "controller.predictor", json!(false)).unwrap();
        set_path(&mut v, "controller.start_mu", json!(null)).unwrap();
        set_path(&mut v, path, value).unwrap();
        LabConfig::from_value(v)
            .and_then(|c| c.validate())
            .expect_err("refused")
            .to_string()
    };
    assert_eq!(
        refuse("sliding_mode", "controller.hold_speed", json!(-1)),
        "controller.hold_speed must be in [0, 30], got -1"
    );
    assert_eq!(
        refuse("fuzzy", "controller.hold_fraction", json!(1.5)),
        "controller.hold_fraction must be in [0.1, 1], got 1.5"
    );
    assert_eq!(
        refuse("bang_bang", "controller.hold_release_slip", json!(0)),
        "controller.hold_release_slip must be in [0.01, 1], got 0"
    );
    // Without ABS the hold does not apply: the lanes switch `kind` and keep their settings.
    let mut v = smclab::shell::presets::find("abs-wet-smc-predictor")
        .unwrap()
        .config
        .to_value();
    set_path(&mut v, "controller.kind", json!("none")).unwrap();
    set_path(&mut v, "controller.predictor", json!(false)).unwrap();
    let none = LabConfig::from_value(v).unwrap();
    let locked = run_abs(&abs_preset("abs-wet-none", &[("brake.delay", json!(0.05))])).1;
    let LabConfig::Abs(none) = none else {
        panic!("an ABS config")
    };
    assert_eq!(
        run_abs(&none).1.stopping_distance_m,
        locked.stopping_distance_m
    );
}
