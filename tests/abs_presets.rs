//! The ABS lab's claims (issue 3 section 6), each checked on its preset.

mod common;

use common::{abs_preset, run_abs};
use serde_json::json;
use smclab::abs::AbsSim;
use smclab::shell::config::LabConfig;

const G: f64 = 9.81;

fn v0() -> f64 {
    100.0 / 3.6
}

/// A constant friction table with no ABS, no drag: every wheel locks at once.
fn constant_mu(mu: f64, form: &str) -> Vec<(&'static str, serde_json::Value)> {
    vec![
        ("road.0.surface", json!("table")),
        ("road.0.table", json!([[0.0, mu], [1.0, mu]])),
        ("vehicle.form", json!(form)),
        ("brake.delay", json!(0.0)),
        ("stop_speed", json!(STOP)),
    ]
}

/// The speed at which a run counts as stopped, m/s.
const STOP: f64 = 0.05;

#[test]
fn locked_wheels_on_constant_mu_stop_in_v0_squared_over_2_mu_g() {
    for form in ["quarter_car", "two_axle"] {
        for mu in [0.3, 0.8] {
            let (_, s) = run_abs(&abs_preset("abs-dry-none", &constant_mu(mu, form)));
            let expect = v0() * v0() / (2.0 * mu * G);
            let err = (s.stopping_distance_m.unwrap() - expect).abs() / expect;
            assert!(
                s.stopped && err < 0.01,
                "{form} mu {mu}: {} vs {expect}",
                s.stopping_distance_m.unwrap()
            );
            // The ideal runs to the same stop speed.
            let ideal = (v0() * v0() - STOP * STOP) / (2.0 * mu * G);
            assert!((s.ideal_distance_m - ideal).abs() < 1e-9 * ideal);
        }
    }
}

#[test]
fn sliding_mode_and_fuzzy_near_ideal_on_dry_without_delay() {
    let locked = run_abs(&abs_preset("abs-dry-none", &[("brake.delay", json!(0.0))])).1;
    // The published locked-wheel distance from 100 km/h on dry asphalt is 51.7 m.
    assert!(
        (locked.stopping_distance_m.unwrap() - 51.7).abs() < 0.5,
        "{}",
        locked.stopping_distance_m.unwrap()
    );
    for name in ["abs-dry-smc", "abs-dry-fuzzy"] {
        let (_, s) = run_abs(&abs_preset(name, &[("brake.delay", json!(0.0))]));
        assert!(
            s.ratio_to_ideal.unwrap() < 1.05,
            "{name}: ratio {}",
            s.ratio_to_ideal.unwrap()
        );
        assert!(
            s.stopping_distance_m.unwrap() <= 0.75 * locked.stopping_distance_m.unwrap(),
            "{name}: {} vs locked {}",
            s.stopping_distance_m.unwrap(),
            locked.stopping_distance_m.unwrap()
        );
        assert_eq!(s.lock_time_s, None, "{name} locks a wheel");
    }
}

#[test]
fn every_controller_beats_locked_wheels_with_a_20_ms_delay() {
    let delay = [("brake.delay", json!(0.02))];
    for surface in ["dry", "wet", "snow"] {
        let locked = run_abs(&abs_preset(&format!("abs-{surface}-none"), &delay)).1;
        for c in ["bang-bang", "rules", "fuzzy", "smc", "search", "id"] {
            let name = format!("abs-{surface}-{c}");
            let (_, s) = run_abs(&abs_preset(&name, &delay));
            assert!(
                s.stopped && s.stopping_distance_m.unwrap() < locked.stopping_distance_m.unwrap(),
                "{name}: {} vs locked {}",
                s.stopping_distance_m.unwrap(),
                locked.stopping_distance_m.unwrap()
            );
        }
    }
}

#[test]
fn the_delay_costs_distance() {
    // The report: the transport delay "severely impacts" the controller's performance.
    let d = |ms: f64| {
        run_abs(&abs_preset(
            "abs-dry-smc",
            &[("brake.delay", json!(ms / 1000.0))],
        ))
        .1
        .stopping_distance_m
        .unwrap()
    };
    let (d0, d20, d50) = (d(0.0), d(20.0), d(50.0));
    assert!(d0 < d20 && d20 < d50, "{d0} {d20} {d50}");
}

#[test]
fn surface_identification_finds_snow_before_the_stop() {
    let (sim, s) = run_abs(&abs_preset("abs-snow-id", &[]));
    let optimum = sim.road().segments()[0].table.peak().0;
    let w = &s.wheels[0];
    assert_eq!(w.identified_surface.as_deref(), Some("snow"));
    let target = w.final_target_slip.unwrap();
    assert!(
        (target - optimum).abs() <= 0.03,
        "target {target} vs optimum {optimum}"
    );
    // It settled early: the target column holds the optimum well before the stop.
    let t = sim.trace().column_by_name("t").unwrap();
    let tg = sim.trace().column_by_name("wheel_target").unwrap();
    let settled = t
        .iter()
        .zip(tg)
        .find(|(_, g)| (**g - optimum).abs() <= 0.03)
        .map(|(t, _)| *t);
    assert!(
        settled.unwrap() < 0.5 * s.stopping_time_s.unwrap(),
        "settled at {settled:?}"
    );
}

#[test]
fn surface_identification_adapts_on_dry_to_ice() {
    let (sim, s) = run_abs(&abs_preset("dry-to-ice", &[]));
    let x = sim.trace().column_by_name("x").unwrap();
    let tg = sim.trace().column_by_name("wheel_target").unwrap();
    let ice = smclab::abs::friction::FrictionTable::builtin(6).peak().0;
    let dry = smclab::abs::friction::FrictionTable::builtin(0).peak().0;
    let at = |pos: f64| tg[x.iter().position(|&v| v >= pos).unwrap()];
    assert!(
        (at(12.0) - dry).abs() < 0.03,
        "on dry the target is {}",
        at(12.0)
    );
    assert!(
        (at(40.0) - ice).abs() < 0.03,
        "on ice the target is {}",
        at(40.0)
    );
    assert_eq!(s.wheels[0].identified_surface.as_deref(), Some("ice"));
    let fixed = run_abs(&abs_preset("dry-to-ice-fixed", &[])).1;
    assert!(s.stopped && fixed.stopped);
    assert!(
        s.ratio_to_ideal.unwrap() < 1.05,
        "{}",
        s.ratio_to_ideal.unwrap()
    );
}

/// `dry-to-ice` takes twice the lab's usual step (its runs are 44-50 s long, mostly on ice):
/// every lane's stopping distance stays within 0.2 % of a twentieth of that step (measured:
/// 0.07 % at most; at the usual 1e-4 s up to 0.15 %), and the identification still ends on
/// ice. (The stopping time is no measure of the step: the switching laws' times differ by up
/// to 0.7 % between 1e-5 and 2e-5 s themselves.)
#[test]
fn dry_to_ice_at_its_step_stops_where_a_twentieth_of_it_does() {
    use rayon::prelude::*;
    let preset = abs_preset("dry-to-ice", &[]);
    assert_eq!(preset.dt, 2e-4);
    // Every law, as the presets name them (the lab's own list).
    let kinds = smclab::abs::presets::CONTROLLER_NAMES.map(|(_, kind)| kind);
    kinds.par_iter().for_each(|kind| {
        let at = |dt: f64, every: usize| {
            let edits = [
                ("controller.kind", json!(kind)),
                ("dt", json!(dt)),
                ("record_every", json!(every)),
            ];
            run_abs(&abs_preset("dry-to-ice", &edits)).1
        };
        let (got, fine) = (
            at(preset.dt, preset.record_every),
            at(preset.dt / 20.0, 200),
        );
        let rel = |a: Option<f64>, b: Option<f64>| (a.unwrap() - b.unwrap()).abs() / b.unwrap();
        let d = rel(got.stopping_distance_m, fine.stopping_distance_m);
        assert!(d < 2e-3, "{kind:?}: distance {d:.2e} off");
        assert_eq!(
            got.wheels[0].identified_surface, fine.wheels[0].identified_surface,
            "{kind:?}"
        );
    });
}

#[test]
fn no_nan_at_any_speed() {
    for v in [0.2, 1.0, 5.0, 30.0, 250.0] {
        for name in [
            "abs-dry-smc",
            "abs-ice-fuzzy-2axle",
            "abs-wet-rules",
            "abs-snow-search",
            "abs-dry-smc-sensed",
        ] {
            let edits = [("v0_kmh", json!(v)), ("t_max", json!(600.0))];
            let (sim, s) = run_abs(&abs_preset(name, &edits));
            assert!(s.stopped, "{name} from {v} km/h did not stop");
            assert!(
                s.stopping_distance_m.unwrap().is_finite() && s.ratio_to_ideal.unwrap().is_finite()
            );
            let trace = sim.trace();
            for (i, n) in trace.names().iter().enumerate() {
                // target and mu_hat are NaN where a law has none; everything else is finite
                // (the sensed signals all NaN with ideal sensors, all finite with real ones).
                if n.ends_with("_target") || n.ends_with("_mu_hat") {
                    continue;
                }
                let col = trace.column(i).unwrap();
                if (n.ends_with("_sensed") || n == "v_est") && col.iter().all(|v| v.is_nan()) {
                    assert!(!name.ends_with("-sensed"), "{name}: {n} not sensed");
                    continue;
                }
                assert!(
                    trace.column(i).unwrap().iter().all(|v| v.is_finite()),
                    "{name} {v}: {n}"
                );
            }
        }
    }
}

#[test]
fn bad_tables_and_roads_give_named_errors() {
    let cases: &[(&[(&str, serde_json::Value)], &str)] = &[
        (
            &[("road.0.surface", json!("gravel"))],
            "road.0.surface must be one of asphalt_dry",
        ),
        (
            &[
                ("road.0.surface", json!("table")),
                ("road.0.table", json!([[0.0, 0.5], [0.0, 0.6]])),
            ],
            "road.0.table.1.0 must be sorted",
        ),
        (
            &[
                ("road.0.surface", json!("table")),
                ("road.0.table", json!([[0.0, 0.5], [1.0, 3.0]])),
            ],
            "road.0.table.1.1 must be a friction coefficient in [0, 2], got 3",
        ),
        (
            &[("road.0.from_m", json!(5.0))],
            "road.0.from_m must be 0 for the first segment",
        ),
        (
            &[("road", json!([]))],
            "road must list 1 to 1000 segments, got 0",
        ),
        (
            &[("brake.lag", json!(-0.01))],
            "brake.lag must be > 0, got -0.01",
        ),
        (
            &[("controller_period", json!(0.00125))],
            "controller_period must be a whole multiple of dt",
        ),
        (
            &[("controller.kind", json!("magic"))],
            "controller.kind is invalid",
        ),
        (
            &[("vehicle.cg_to_front", json!(3.0))],
            "vehicle.cg_to_front must be < vehicle.wheelbase",
        ),
        (
            &[("vehicle.cg_height", json!(1.0))],
            "vehicle.cg_height must be < a quarter of vehicle.wheelbase",
        ),
        (
            &[("controller_period", json!(1e-12))],
            "controller_period must be a whole multiple of dt",
        ),
    ];
    for (edits, want) in cases {
        let mut v = smclab::shell::presets::find("abs-dry-smc")
            .unwrap()
            .config
            .to_value();
        for (p, val) in edits.iter() {
            smclab::shell::config::set_path(&mut v, p, val.clone()).unwrap();
        }
        let got = match LabConfig::from_value(v) {
            Err(e) => e.to_string(),
            Ok(LabConfig::Abs(c)) => AbsSim::new(&c).expect_err("must be rejected").to_string(),
            Ok(other) => panic!("not an ABS config: {other:?}"),
        };
        assert!(got.starts_with(want), "got `{got}`, want `{want}`");
    }
}

#[test]
fn mathworks_abs_on_stops_shorter_and_faster_and_only_off_locks() {
    let (on_sim, on) = run_abs(&abs_preset("mathworks-absbrake", &[]));
    let (off_sim, off) = run_abs(&abs_preset("mathworks-absbrake-off", &[]));
    assert!(on.stopped && off.stopped);
    assert!(on.stopping_distance_m.unwrap() < off.stopping_distance_m.unwrap());
    assert!(on.stopping_time_s.unwrap() < off.stopping_time_s.unwrap());
    // Locked wheel before the final low-speed phase (above a tenth of v0).
    let v_low = 0.1 * 88.0 * 0.3048;
    let locked_above = |sim: &AbsSim| {
        let tr = sim.trace();
        let v = tr.column_by_name("v").unwrap();
        let slip = tr.column_by_name("wheel_slip").unwrap();
        v.iter()
            .zip(slip)
            .filter(|(v, s)| **v > v_low && **s >= 0.99)
            .count()
    };
    assert_eq!(locked_above(&on_sim), 0, "ABS on locks the wheel");
    assert!(locked_above(&off_sim) > 0, "ABS off never locks");
}

#[test]
fn best_controller_within_3_percent_of_ideal_on_every_surface() {
    // With the presets' ideal sensing; realistic sensors are short of it yet on dry
    // cobblestone and snow (tests/abs_sensors.rs, docs/abs-sensors.md).
    let rows = smclab::abs::table::abs_table(smclab::abs::sensors::SensorMode::Ideal, false);
    for (_, surface) in smclab::abs::presets::SURFACE_NAMES {
        let best = rows
            .iter()
            .filter(|r| r.surface == surface && r.controller != "none")
            .map(|r| r.ratio_to_ideal.unwrap())
            .fold(f64::INFINITY, f64::min);
        assert!(best <= 1.03, "{surface}: best ratio {best}");
    }
}
