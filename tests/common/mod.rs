//! Helpers shared by the integration tests.
#![allow(dead_code)]

use smclab::abs::{AbsConfig, AbsSim, AbsSummary};
use smclab::shell::config::{set_path, LabConfig};
use smclab::tracking::{TrackingConfig, TrackingSim, TrackingSummary};

/// The configuration of preset `name` with `edits` (dotted path, JSON value) applied.
pub fn lab_preset(name: &str, edits: &[(&str, serde_json::Value)]) -> LabConfig {
    let mut v = smclab::shell::presets::find(name)
        .expect("preset exists")
        .config
        .to_value();
    for (path, value) in edits {
        set_path(&mut v, path, value.clone()).expect("path exists");
    }
    LabConfig::from_value(v).expect("valid config")
}

/// The vehicle preset `name`.
pub fn vehicle_preset(name: &str) -> smclab::vehicle::VehicleConfig {
    match lab_preset(name, &[]) {
        LabConfig::Vehicle(c) => c,
        _ => panic!("{name} is not a vehicle preset"),
    }
}

/// The tracking preset `name` with `edits` applied.
pub fn preset(name: &str, edits: &[(&str, serde_json::Value)]) -> TrackingConfig {
    match lab_preset(name, edits) {
        LabConfig::Tracking(c) => c,
        other => panic!("{name} is not a tracking preset: {other:?}"),
    }
}

/// The ABS preset `name` with `edits` applied.
pub fn abs_preset(name: &str, edits: &[(&str, serde_json::Value)]) -> AbsConfig {
    match lab_preset(name, edits) {
        LabConfig::Abs(c) => c,
        other => panic!("{name} is not an ABS preset: {other:?}"),
    }
}

/// Runs an ABS `config` to the stop.
pub fn run_abs(config: &AbsConfig) -> (AbsSim, AbsSummary) {
    let mut sim = AbsSim::new(config).expect("valid config");
    sim.run();
    let s = sim.summary();
    (sim, s)
}

/// Runs `config` to the end.
pub fn run(config: &TrackingConfig) -> (TrackingSim, TrackingSummary) {
    let mut sim = TrackingSim::new(config).expect("valid config");
    sim.run();
    let s = sim.summary();
    (sim, s)
}

/// Path of the golden example1 summary.
pub const GOLDEN_EXAMPLE1: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/golden/example1.summary.json"
);

/// Path of the golden abs-dry-smc summary.
pub const GOLDEN_ABS: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/golden/abs-dry-smc.summary.json"
);

/// Path of the golden vss-dc-motor-gao summary.
pub const GOLDEN_VSS: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/golden/vss-dc-motor-gao.summary.json"
);

/// Largest relative difference between two summaries' numbers, over every number in them.
pub fn max_rel_diff(a: &serde_json::Value, b: &serde_json::Value) -> f64 {
    use serde_json::Value::*;
    match (a, b) {
        (Number(x), Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            if x == y {
                0.0
            } else {
                (x - y).abs() / x.abs().max(y.abs())
            }
        }
        (Array(x), Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .map(|(p, q)| max_rel_diff(p, q))
            .fold(0.0, f64::max),
        (Object(x), Object(y)) if x.len() == y.len() => x
            .iter()
            .map(|(k, v)| y.get(k).map_or(f64::INFINITY, |w| max_rel_diff(v, w)))
            .fold(0.0, f64::max),
        _ if a == b => 0.0,
        _ => f64::INFINITY,
    }
}

/// Dotted paths of every number in `v`.
pub fn numeric_paths(v: &serde_json::Value, prefix: &str, out: &mut Vec<String>) {
    use serde_json::Value;
    let join = |k: String| {
        if prefix.is_empty() {
            k
        } else {
            format!("{prefix}.{k}")
        }
    };
    match v {
        Value::Number(_) => out.push(prefix.to_string()),
        Value::Object(m) => m
            .iter()
            .for_each(|(k, x)| numeric_paths(x, &join(k.clone()), out)),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| numeric_paths(x, &join(i.to_string()), out)),
        _ => {}
    }
}

/// Preset `name` as JSON, with the dotted paths of every number in it.
pub fn preset_numbers(name: &str) -> (serde_json::Value, Vec<String>) {
    let v = smclab::shell::presets::find(name)
        .expect("preset exists")
        .config
        .to_value();
    let mut paths = Vec::new();
    numeric_paths(&v, "", &mut paths);
    (v, paths)
}

/// Path of the golden summary of example2 under Dormand-Prince.
pub const GOLDEN_EXAMPLE2_DP: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/golden/example2-dormand-prince.summary.json"
);

/// Path of the golden summary of abs-dry-smc-sensed under Dormand-Prince.
pub const GOLDEN_ABS_DP: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/golden/abs-dry-smc-sensed-dormand-prince.summary.json"
);

/// The names of every preset of `lab` (`tracking`, `abs`, `vss`).
pub fn preset_names(lab: &str) -> Vec<String> {
    smclab::shell::presets::all()
        .into_iter()
        .filter(|p| p.config.lab() == lab)
        .map(|p| p.name)
        .collect()
}

/// Every dotted path of `v`, leaves and inner nodes (the property tests' edit targets).
pub fn paths(v: &serde_json::Value, prefix: &str, out: &mut Vec<String>) {
    use serde_json::Value;
    let mut visit = |k: String, x: &Value| {
        let p = if prefix.is_empty() {
            k
        } else {
            format!("{prefix}.{k}")
        };
        out.push(p.clone());
        paths(x, &p, out);
    };
    match v {
        Value::Object(m) => m.iter().for_each(|(k, x)| visit(k.clone(), x)),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| visit(i.to_string(), x)),
        _ => {}
    }
}
