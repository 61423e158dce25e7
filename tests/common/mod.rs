//! Helpers shared by the integration tests.
#![allow(dead_code)]

use smclab::lab::{set_path, LabConfig};
use smclab::tracking::{TrackingConfig, TrackingSim, TrackingSummary};

/// The tracking preset `name` with `edits` (dotted path, JSON value) applied.
pub fn preset(name: &str, edits: &[(&str, serde_json::Value)]) -> TrackingConfig {
    let mut v = smclab::presets::find(name)
        .expect("preset exists")
        .config
        .to_value();
    for (path, value) in edits {
        set_path(&mut v, path, value.clone()).expect("path exists");
    }
    match LabConfig::from_value(v).expect("valid config") {
        LabConfig::Tracking(c) => c,
    }
}

/// Runs `config` to the end.
pub fn run(config: &TrackingConfig) -> (TrackingSim, TrackingSummary) {
    let mut sim = TrackingSim::new(config).expect("valid config");
    sim.run();
    let s = sim.summary();
    (sim, s)
}
