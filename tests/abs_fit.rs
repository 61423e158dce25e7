//! Surface identification on any road (issue 11, part 2): the Burckhardt curve fitted online
//! steers the target slip to the fitted optimum, on roads outside the seven built-in surfaces
//! as well as on them, with ideal sensors (the fit alone) and with realistic ones (the issue's
//! target, docs/abs-sensors.md).

mod common;

use common::{abs_preset, run_abs};
use serde_json::{json, Value};
use smclab::abs::friction::burckhardt;
use smclab::shell::config::{set_path, LabConfig};

/// The road as a table of the Burckhardt curve `c` on the built-in slip grid.
fn road_of(c: [f64; 3]) -> Value {
    let grid = smclab::abs::friction::builtin_grid();
    json!(grid
        .iter()
        .map(|&s| [s, burckhardt(c, s)])
        .collect::<Vec<_>>())
}

/// Surface identification by `method` on the road `c`: the ratio to ideal and the fitted
/// optimum.
fn run_on(c: [f64; 3], method: &str) -> (f64, Option<f64>) {
    run_sensed(c, method, json!("ideal"))
}

/// The same with the sensors `sensors`.
fn run_sensed(c: [f64; 3], method: &str, sensors: Value) -> (f64, Option<f64>) {
    let config = abs_preset(
        "abs-dry-smc",
        &[
            ("controller.kind", json!("surface_id")),
            ("controller.id_method", json!(method)),
            ("road.0.surface", json!("table")),
            ("road.0.table", road_of(c)),
            ("sensors", sensors),
        ],
    );
    let (_, s) = run_abs(&config);
    (s.ratio_to_ideal.unwrap(), s.wheels[0].fitted_optimum_slip)
}

/// The five roads outside the catalogue: optimum slips 0.082, 0.184, 0.275 (the issue's
/// road), 0.381 and 0.476.
const ROADS: [[f64; 3]; 5] = [
    [1.0, 55.0, 0.6],
    [0.6, 20.0, 0.3],
    [0.9, 12.0, 0.4],
    [1.2, 9.0, 0.35],
    [1.0, 7.0, 0.25],
];

#[test]
fn with_realistic_sensors_the_fit_stops_within_3_percent_off_the_catalogue() {
    // Tone wheels, a biased accelerometer and the estimated speed, through the wheel filter:
    // every road, five noise seeds (the worst was 1.0297, on the road of optimum 0.184).
    for c in ROADS {
        for seed in 1..=5 {
            let sensors = json!({"mode": "realistic", "seed": seed});
            let (ratio, fitted) = run_sensed(c, "fit", sensors);
            assert!(ratio < 1.03, "{c:?}, seed {seed}: {ratio} x ideal");
            assert!(fitted.is_some());
        }
    }
}

#[test]
fn the_fit_stops_within_3_percent_on_roads_outside_the_catalogue() {
    for c in ROADS {
        let optimum = smclab::abs::curve_fit::optimum(c, [0.0, 1.0]);
        let (ratio, fitted) = run_on(c, "fit");
        assert!(ratio < 1.03, "{c:?}: {ratio} x ideal");
        let fitted = fitted.expect("a fitted optimum");
        assert!(
            (fitted - optimum).abs() < 0.01,
            "{c:?}: fitted {fitted}, true {optimum}"
        );
    }
    // On the road the catalogue match picks wet asphalt and loses 12.8 %.
    let (catalogue, none) = run_on([0.9, 12.0, 0.4], "catalogue");
    assert!(catalogue > 1.1 && none.is_none(), "{catalogue}");
}

#[test]
fn the_fit_stays_within_3_percent_on_the_built_in_surfaces() {
    for surface in [
        "asphalt_dry",
        "asphalt_wet",
        "cobblestone_dry",
        "snow",
        "ice",
    ] {
        let config = abs_preset(
            "abs-dry-smc",
            &[
                ("controller.kind", json!("surface_id")),
                ("controller.id_method", json!("fit")),
                ("road.0.surface", json!(surface)),
                ("sensors", json!("ideal")),
            ],
        );
        let (_, s) = run_abs(&config);
        let ratio = s.ratio_to_ideal.unwrap();
        assert!(ratio < 1.03, "{surface}: {ratio}");
        assert!(s.wheels[0].fitted_curve.is_some());
    }
}

#[test]
fn the_fit_settings_have_named_errors() {
    let refuse = |path: &str, value: Value| {
        let mut v = smclab::shell::presets::find("abs-dry-smc")
            .unwrap()
            .config
            .to_value();
        set_path(&mut v, "controller.kind", json!("surface_id")).unwrap();
        set_path(&mut v, "controller.id_method", json!("fit")).unwrap();
        set_path(&mut v, path, value).unwrap();
        LabConfig::from_value(v)
            .and_then(|c| c.validate())
            .expect_err("must be refused")
            .to_string()
    };
    assert_eq!(
        refuse("controller.id_dither", json!(0.5)),
        "controller.id_dither must be in [0, 0.2], got 0.5"
    );
    assert_eq!(
        refuse("controller.id_dither_hz", json!(0)),
        "controller.id_dither_hz must be in [0.01, 100], got 0"
    );
    assert!(refuse("controller.id_method", json!("guess"))
        .starts_with("controller.id_method is invalid: unknown variant `guess`"));
}

/// Issue 24, item 3: identification by fit is the default. On the Burckhardt road
/// (c1 0.7, c2 8, c3 0.1, outside the catalogue) `abs-dry-id` as it stands stops within 3 %
/// (1.015 on the true state, 1.022-1.027 over sensor seeds 1-5), where the catalogue alone
/// stops at 1.40-1.43.
#[test]
fn the_fit_is_the_default_and_stops_on_a_road_outside_the_catalogue() {
    let road = road_of([0.7, 8.0, 0.1]);
    let run = |edits: &[(&str, Value)]| {
        let mut e = vec![
            ("road.0.surface", json!("table")),
            ("road.0.table", road.clone()),
        ];
        e.extend_from_slice(edits);
        run_abs(&abs_preset("abs-dry-id", &e)).1
    };
    for seed in 1..=5 {
        let s = run(&[("sensors.seed", json!(seed))]);
        let ratio = s.ratio_to_ideal.unwrap();
        assert!(ratio < 1.03, "seed {seed}: {ratio}");
        assert_eq!(s.wheels[0].fit_steers, Some(true));
    }
    let catalogue = run(&[("controller.id_method", json!("catalogue"))]);
    assert!(catalogue.ratio_to_ideal.unwrap() > 1.3);
    assert_eq!(catalogue.wheels[0].fit_steers, None);
}

/// On the catalogue's own roads the fit leaves the steering to the table it cannot beat: every
/// identification preset (seven surfaces, quarter car and two-axle car) over sensor seeds 1-3
/// stops within half a per cent of the catalogue method (the largest gap, snow seed 1: 1.0081
/// against 1.0053) and keeps its wheels rolling.
#[test]
fn on_the_catalogue_roads_the_default_fit_keeps_the_catalogues_stops() {
    let surfaces = [
        "dry",
        "wet",
        "concrete",
        "cobble-dry",
        "cobble-wet",
        "snow",
        "ice",
    ];
    for surface in surfaces {
        for form in ["", "-2axle"] {
            let preset = format!("abs-{surface}-id{form}");
            for seed in 1..=3 {
                let run = |method: &str| {
                    let edits = [
                        ("sensors.seed", json!(seed)),
                        ("controller.id_method", json!(method)),
                    ];
                    run_abs(&abs_preset(&preset, &edits)).1
                };
                let (fit, catalogue) = (run("fit"), run("catalogue"));
                let (a, b) = (
                    fit.ratio_to_ideal.unwrap(),
                    catalogue.ratio_to_ideal.unwrap(),
                );
                assert!(
                    a < b + 0.005,
                    "{preset} seed {seed}: fit {a}, catalogue {b}"
                );
                assert!(
                    fit.lock_time_s.is_none_or(|t| t <= 0.01),
                    "{preset} seed {seed}: lock {:?}",
                    fit.lock_time_s
                );
            }
        }
    }
    assert_eq!(
        abs_preset("abs-dry-id", &[]).controller.id_method,
        smclab::abs::config::IdMethod::Fit
    );
}
