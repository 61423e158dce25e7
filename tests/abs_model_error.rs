//! The controller's model of the plant against the plant (issue 24, item 5): per-cent errors
//! on R, J, K_b, tau, T_d and the mass, no pressure sensor, tone wheels with a tooth-spacing
//! error, and an accelerometer that sees the grade and the body's pitch. The costs are in
//! docs/abs-sensors.md.

mod common;

use common::{abs_preset, run_abs};
use serde_json::json;

/// The ratios to ideal of `preset` with `edits` over sensor seeds 1 to 3.
fn ratios(preset: &str, edits: &[(&str, serde_json::Value)]) -> Vec<f64> {
    (1..=3)
        .map(|seed| {
            let mut e = edits.to_vec();
            e.push(("sensors.seed", json!(seed)));
            run_abs(&abs_preset(preset, &e)).1.ratio_to_ideal.unwrap()
        })
        .collect()
}

#[test]
fn an_exact_model_is_the_run_without_one_and_bad_errors_are_named() {
    let (_, a) = run_abs(&abs_preset("abs-dry-smc", &[]));
    let (_, b) = run_abs(&abs_preset(
        "abs-dry-smc",
        &[("model_error", json!({"radius": 0, "pressure_sensor": true}))],
    ));
    assert_eq!(a.stopping_distance_m, b.stopping_distance_m);
    for (path, value, want) in [
        (
            "model_error.lag",
            json!(-60),
            "model_error.lag must be in [-50, 100], got -60",
        ),
        (
            "sensors.tooth_spacing_error",
            json!(0.5),
            "sensors.tooth_spacing_error must be in [0, 0.4], got 0.5",
        ),
        (
            "sensors.pitch_per_decel",
            json!(0.1),
            "sensors.pitch_per_decel must be in [0, 0.01], got 0.1",
        ),
    ] {
        let mut v = smclab::shell::presets::find("abs-dry-smc")
            .unwrap()
            .config
            .to_value();
        smclab::shell::config::set_path(&mut v, path, value).unwrap();
        let e = smclab::shell::config::LabConfig::from_value(v)
            .and_then(|c| c.validate())
            .unwrap_err();
        assert_eq!(e.to_string(), want);
    }
}

/// The mismatch presets: with every model parameter 10 % high, the optimum search, which
/// finds the friction peak itself, stays within 10 % of ideal; identification by fit (the
/// default), which learns the curve in the slip it computes, within 15 % (1.104-1.126); every
/// law that aims at a fixed or catalogued slip computed with the believed wheel radius loses
/// more than 30 % (identification by the catalogue alone 1.33-2.68).
#[test]
fn under_a_10_percent_mismatch_only_the_optimum_search_keeps_its_stop() {
    for (law, _) in smclab::abs::presets::CONTROLLER_NAMES.iter().skip(1) {
        let r = ratios(&format!("abs-dry-{law}-mismatch"), &[]);
        if *law == "search" {
            assert!(r.iter().all(|v| *v < 1.1), "{law}: {r:?}");
        } else if *law == "id" {
            assert!(r.iter().all(|v| *v > 1.05 && *v < 1.15), "{law}: {r:?}");
            let catalogue = ratios(
                "abs-dry-id-mismatch",
                &[("controller.id_method", json!("catalogue"))],
            );
            assert!(
                catalogue.iter().all(|v| *v > 1.3),
                "catalogue: {catalogue:?}"
            );
        } else {
            assert!(r.iter().all(|v| *v > 1.3), "{law}: {r:?}");
        }
    }
}

/// The wheel radius is the error that matters: the slip the laws aim at is computed with it.
/// The inertia, the brake's lag and the delay (without the predictor), and a missing pressure
/// sensor (the unit's own brake model instead) cost the sliding-mode law under half a per
/// cent; the radius 10 % high costs it over 40 %.
#[test]
fn the_wheel_radius_is_the_error_that_matters() {
    let median = |edits: &[(&str, serde_json::Value)]| {
        let mut r = ratios("abs-dry-smc", edits);
        r.sort_by(f64::total_cmp);
        r[1]
    };
    let exact = median(&[]);
    for (path, value) in [
        ("model_error.inertia", json!(10)),
        ("model_error.lag", json!(10)),
        ("model_error.delay", json!(10)),
        ("model_error.pressure_sensor", json!(false)),
    ] {
        let r = median(&[(path, value.clone())]);
        assert!(
            (r - exact).abs() < 0.005,
            "{path} {value}: {r} against {exact}"
        );
    }
    let r = median(&[("model_error.radius", json!(10))]);
    assert!(r > exact + 0.4, "radius: {r} against {exact}");
    // Behind the predictor (with the anticipating start) T_d 10 % short costs nothing
    // measurable (1.0655 against 1.0661, median of seeds 1-3; 0.3 % before the start planned
    // the build-up), the brake gain 10 % high 0.5 % (1.0709).
    let pred = |edits: &[(&str, serde_json::Value)]| {
        let mut r = ratios("abs-dry-smc-predictor", edits);
        r.sort_by(f64::total_cmp);
        r[1]
    };
    let base = pred(&[]);
    let short = pred(&[("model_error.delay", json!(-10))]);
    let gain = pred(&[("model_error.brake_gain", json!(10))]);
    assert!((short - base).abs() < 0.003, "{short} against {base}");
    assert!(
        gain > base + 0.003 && gain < base + 0.02,
        "{gain} against {base}"
    );
}

/// An accelerometer fixed to the body reads the hill: on a 10 % uphill the estimated speed
/// strays 0.36 m/s from the car's (0.08 when it reads the deceleration alone), and the stop
/// is 1 % longer.
#[test]
fn an_accelerometer_that_sees_the_grade_strays_on_a_hill() {
    let run = |sees: bool| {
        let (_, s) = run_abs(&abs_preset(
            "abs-dry-smc",
            &[
                ("vehicle.grade", json!(0.1)),
                ("sensors.accel_sees_grade", json!(sees)),
            ],
        ));
        (
            s.estimated_speed_max_error.unwrap(),
            s.ratio_to_ideal.unwrap(),
        )
    };
    let (blind, sees) = (run(false), run(true));
    assert!(blind.0 < 0.1 && sees.0 > 0.3, "{blind:?} {sees:?}");
    assert!(sees.1 > blind.1 + 0.005, "{blind:?} {sees:?}");
}

/// Tooth-spacing errors of 2 % of the pitch, a pattern repeating each revolution, make the
/// wheel filter's speed stray by several tenths of a m/s (its edges are trusted to 2 us; a
/// 2 % spacing error is 28 us at 100 km/h): found here, not mended (docs/abs-sensors.md).
#[test]
fn tooth_spacing_errors_make_the_speed_estimate_stray() {
    let err = |e: f64| {
        let (_, s) = run_abs(&abs_preset(
            "abs-dry-smc",
            &[("sensors.tooth_spacing_error", json!(e))],
        ));
        s.estimated_speed_max_error.unwrap()
    };
    let (clean, spaced) = (err(0.0), err(0.02));
    assert!(clean < 0.1 && spaced > 0.3, "{clean} -> {spaced}");
}
