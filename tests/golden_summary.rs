//! The native example1 and abs-dry-smc summaries against the committed golden files, which
//! the wasm test (tests/wasm_api.rs) checks too: together they show that wasm and native agree.
//!
//! After an intended change of the model, regenerate it with
//! `SMCLAB_BLESS=1 cargo test --release --test golden_summary`.

mod common;

use common::{max_rel_diff, GOLDEN_EXAMPLE1};
use smclab::shell::run::LabRun;

/// The summary of preset `name` run through the shared path (config -> run -> summary).
fn summary_of(name: &str) -> serde_json::Value {
    let mut run = LabRun::new(&common::lab_preset(name, &[])).unwrap();
    run.run();
    run.summary()
}

/// `got` against the golden file at `path` (rewritten first under `SMCLAB_BLESS`).
fn assert_golden(path: &str, got: &serde_json::Value) {
    if std::env::var_os("SMCLAB_BLESS").is_some() {
        std::fs::write(path, serde_json::to_string_pretty(got).unwrap() + "\n").unwrap();
    }
    let want: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let d = max_rel_diff(got, &want);
    assert!(d < 1e-9, "{path}: relative difference {d}");
}

#[test]
fn example1_matches_the_golden_summary() {
    assert_golden(GOLDEN_EXAMPLE1, &summary_of("example1"));
}

#[test]
fn the_vehicle_presets_match_their_golden_summaries() {
    for name in ["vehicle-step-steer", "vehicle-split-mu-brake"] {
        let path = format!(
            "{}/tests/golden/{name}.summary.json",
            env!("CARGO_MANIFEST_DIR")
        );
        assert_golden(&path, &summary_of(name));
    }
}

#[test]
fn vss_dc_motor_gao_matches_the_golden_summary() {
    assert_golden(common::GOLDEN_VSS, &summary_of("vss-dc-motor-gao"));
}

#[test]
fn vss_two_input_gao_matches_the_golden_summary() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/golden/vss-two-input-gao.summary.json"
    );
    assert_golden(path, &summary_of("vss-two-input-gao"));
}

#[test]
fn abs_dry_smc_matches_the_golden_summary() {
    assert_golden(common::GOLDEN_ABS, &summary_of("abs-dry-smc"));
}

#[test]
fn the_error_controlled_runs_match_their_golden_summaries() {
    // The wasm test runs the same configurations: the two builds take the same steps.
    for (name, path) in [
        ("example2", common::GOLDEN_EXAMPLE2_DP),
        ("abs-dry-smc-sensed", common::GOLDEN_ABS_DP),
    ] {
        let mut run = LabRun::new(&common::lab_preset(
            name,
            &[("integrator.method", serde_json::json!("dormand_prince"))],
        ))
        .unwrap();
        run.run();
        assert_golden(path, &run.summary());
    }
}
