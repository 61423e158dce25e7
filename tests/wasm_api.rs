//! wasm-bindgen-test in node: the wasm API gives the native numbers and throws named errors.
//! Run with `cargo test --release --target wasm32-unknown-unknown --test wasm_api`.
#![cfg(target_arch = "wasm32")]

mod common;

use common::max_rel_diff;
use serde::Serialize;
use smclab::wasm::{presets, validate, Simulation};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

fn config_js(name: &str, edits: &[(&str, serde_json::Value)]) -> JsValue {
    let mut v = smclab::shell::presets::find(name)
        .unwrap()
        .config
        .to_value();
    for (path, value) in edits {
        smclab::shell::config::set_path(&mut v, path, value.clone()).unwrap();
    }
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap()
}

fn message(e: wasm_bindgen::JsError) -> String {
    js_sys::Error::from(JsValue::from(e)).message().into()
}

#[wasm_bindgen_test]
fn example1_through_wasm_matches_the_native_golden_summary() {
    let mut sim = Simulation::new(config_js("example1", &[])).unwrap();
    sim.run();
    assert!(sim.finished());
    let got: serde_json::Value = serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
    let want: serde_json::Value =
        serde_json::from_str(include_str!("golden/example1.summary.json")).unwrap();
    let d = max_rel_diff(&got, &want);
    assert!(d < 1e-9, "relative difference {d}: {got}");
}

#[wasm_bindgen_test]
fn abs_preset_through_wasm_matches_the_native_golden_summary() {
    let mut sim = Simulation::new(config_js("abs-dry-smc", &[])).unwrap();
    assert_eq!(sim.lab(), "abs");
    sim.run();
    assert!(sim.finished());
    let got: serde_json::Value = serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
    let want: serde_json::Value =
        serde_json::from_str(include_str!("golden/abs-dry-smc.summary.json")).unwrap();
    let d = max_rel_diff(&got, &want);
    assert!(d < 1e-9, "relative difference {d}: {got}");
    let xv = sim.position_speed();
    assert!((xv.get_index(0) - got["stopping_distance_m"].as_f64().unwrap()).abs() < 1e-12);
    let e = Simulation::new(config_js(
        "abs-dry-smc",
        &[("road.0.surface", "gravel".into())],
    ))
    .err()
    .map(message)
    .unwrap();
    assert!(e.starts_with("road.0.surface must be one of"), "{e}");
}

#[wasm_bindgen_test]
fn vss_preset_through_wasm_matches_the_native_run() {
    let cfg = || config_js("vss-dc-motor-gao", &[]);
    let mut sim = Simulation::new(cfg()).unwrap();
    assert_eq!(sim.lab(), "vss");
    sim.run();
    let got: serde_json::Value = serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
    // The native run's summary, committed by tests/golden_summary.rs.
    let want: serde_json::Value =
        serde_json::from_str(include_str!("golden/vss-dc-motor-gao.summary.json")).unwrap();
    let d = max_rel_diff(&got, &want);
    assert!(d < 1e-9, "relative difference {d}: {got}");
    assert_eq!(got["first_crossing_step"], 81);
    assert_eq!(sim.trace_count(), 2);
    assert_eq!(sim.trace_columns(1)[0], "t");
    assert_eq!(sim.trace_rows(0), 401);
    assert_eq!(
        sim.trace_column(1, 0, 0).length() as usize,
        sim.trace_rows(1)
    );
    let e = Simulation::new(config_js(
        "vss-dc-motor-gao",
        &[("controller.q", 200.0.into())],
    ))
    .err()
    .map(message)
    .unwrap();
    assert!(
        e.starts_with("controller.q must satisfy 1 - q T > 0"),
        "{e}"
    );
}

#[wasm_bindgen_test]
fn advance_steps_in_real_time_slices_and_columns_copy_out() {
    let mut sim = Simulation::new(config_js("example2", &[("t_end", 0.2.into())])).unwrap();
    let steps = sim.advance(0.05);
    assert_eq!(steps, 2500.0);
    assert!((sim.time() - 0.05).abs() < 1e-12);
    let cols = sim.columns();
    assert_eq!(cols[0], "t");
    let rows = sim.rows();
    assert_eq!(rows, 50);
    let t = sim.column(0, 10);
    assert_eq!(t.length() as usize, rows - 10);
    assert!((t.get_index(0) - 10.0 * 50.0 * 2e-5).abs() < 1e-12);
    sim.run();
    assert!(sim.finished());
    assert_eq!(sim.theta_g().length(), 12);
}

#[wasm_bindgen_test]
fn bad_config_throws_the_validation_message() {
    let cfg = config_js("example1", &[("controller.gamma_f", (-3).into())]);
    let e = Simulation::new(cfg.clone()).err().expect("rejected");
    assert_eq!(message(e), "controller.gamma_f must be > 0, got -3");
    let e = validate(cfg).expect_err("rejected");
    assert_eq!(message(e), "controller.gamma_f must be > 0, got -3");
    let e = Simulation::new(JsValue::from_str("not a config"))
        .err()
        .expect("rejected");
    assert!(message(e).contains("JSON object"));
    let e = Simulation::new(config_js("example1", &[("dt", "x".into())]))
        .err()
        .expect("rejected");
    assert!(message(e).starts_with("dt is invalid"));
}

#[wasm_bindgen_test]
fn presets_are_listed_with_their_configs() {
    let list: serde_json::Value = serde_wasm_bindgen::from_value(presets().unwrap()).unwrap();
    let names: Vec<&str> = list
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names[..3], ["example1", "example2", "pendulum"]);
    assert_eq!(names.len(), 117);
    assert_eq!(list[0]["config"]["lab"], "tracking");
    let abs = names.iter().position(|n| *n == "abs-dry-smc").unwrap();
    assert_eq!(list[abs]["config"]["lab"], "abs");
    assert_eq!(list[0]["config"]["controller"]["gamma_f"], 5000.0);
}
