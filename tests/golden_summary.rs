//! The native example1 and abs-dry-smc summaries against the committed golden files, which
//! the wasm test (tests/wasm_api.rs) checks too: together they show that wasm and native agree.
//!
//! After an intended change of the model, regenerate it with
//! `SMCLAB_BLESS=1 cargo test --release --test golden_summary`.

mod common;

use common::{max_rel_diff, preset, run, GOLDEN_EXAMPLE1};

#[test]
fn example1_matches_the_golden_summary() {
    let (_, s) = run(&preset("example1", &[]));
    let got = serde_json::to_value(&s).unwrap();
    if std::env::var_os("SMCLAB_BLESS").is_some() {
        std::fs::write(
            GOLDEN_EXAMPLE1,
            serde_json::to_string_pretty(&got).unwrap() + "\n",
        )
        .unwrap();
    }
    let want: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(GOLDEN_EXAMPLE1).unwrap()).unwrap();
    let d = max_rel_diff(&got, &want);
    assert!(d < 1e-9, "relative difference {d}");
}

#[test]
fn vss_dc_motor_gao_matches_the_golden_summary() {
    let smclab::lab::LabConfig::Vss(c) = smclab::presets::find("vss-dc-motor-gao").unwrap().config
    else {
        unreachable!()
    };
    let mut sim = smclab::vss::VssSim::new(&c).unwrap();
    sim.run();
    let got = serde_json::to_value(sim.summary()).unwrap();
    if std::env::var_os("SMCLAB_BLESS").is_some() {
        std::fs::write(
            common::GOLDEN_VSS,
            serde_json::to_string_pretty(&got).unwrap() + "\n",
        )
        .unwrap();
    }
    let want: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(common::GOLDEN_VSS).unwrap()).unwrap();
    let d = max_rel_diff(&got, &want);
    assert!(d < 1e-9, "relative difference {d}");
}

#[test]
fn abs_dry_smc_matches_the_golden_summary() {
    let (_, s) = common::run_abs(&common::abs_preset("abs-dry-smc", &[]));
    let got = serde_json::to_value(&s).unwrap();
    if std::env::var_os("SMCLAB_BLESS").is_some() {
        std::fs::write(
            common::GOLDEN_ABS,
            serde_json::to_string_pretty(&got).unwrap() + "\n",
        )
        .unwrap();
    }
    let want: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(common::GOLDEN_ABS).unwrap()).unwrap();
    let d = max_rel_diff(&got, &want);
    assert!(d < 1e-9, "relative difference {d}");
}
