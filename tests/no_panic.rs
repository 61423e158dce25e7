//! No input makes the simulator panic (a panic in wasm kills the page): every numeric field of
//! one preset per lab set to extreme values is either rejected with a named error or runs.

mod common;

use smclab::shell::config::LabConfig;
use smclab::shell::run::LabRun;

const VALUES: [f64; 7] = [0.0, -1.0, 0.5, 1e-9, 1e9, -1e9, 3.0];

#[test]
fn a_trace_too_large_for_a_tab_is_refused() {
    let cases = [
        (
            "example1",
            "dt",
            2e-7,
            "record_every must keep the trace within 256 MiB",
        ),
        (
            "abs-dry-smc",
            "dt",
            1e-5,
            "record_every must keep the trace within 256 MiB",
        ),
        (
            "vss-dc-motor-gao",
            "continuous.substeps",
            10000.0,
            "continuous.substeps must keep the trace within 256 MiB",
        ),
    ];
    for (name, path, value, want) in cases {
        let mut v = smclab::shell::presets::find(name)
            .unwrap()
            .config
            .to_value();
        smclab::shell::config::set_path(&mut v, path, serde_json::json!(value)).unwrap();
        if path == "dt" {
            smclab::shell::config::set_path(&mut v, "record_every", serde_json::json!(1)).unwrap();
        }
        if path == "continuous.substeps" {
            smclab::shell::config::set_path(&mut v, path, serde_json::json!(value as u64)).unwrap();
        }
        let got = LabConfig::from_value(v)
            .unwrap()
            .validate()
            .unwrap_err()
            .to_string();
        assert!(got.starts_with(want), "{name}: {got}");
    }
}

#[test]
fn extreme_values_are_rejected_or_run_without_panicking() {
    for name in [
        "example2",
        "abs-dry-fuzzy-2axle",
        "dry-to-ice",
        "vss-unstable3-sat",
        "mathworks-absbrake",
    ] {
        let (base, paths) = common::preset_numbers(name);
        assert!(paths.len() > 10, "{name}");
        let (mut rejected, mut ran) = (0, 0);
        for path in &paths {
            for &x in &VALUES {
                let mut v = base.clone();
                smclab::shell::config::set_path(&mut v, path, serde_json::json!(x)).unwrap();
                let outcome = std::panic::catch_unwind(|| match LabConfig::from_value(v) {
                    Err(e) => {
                        assert!(!e.to_string().is_empty());
                        false
                    }
                    Ok(c) => match LabRun::new(&c) {
                        Err(e) => {
                            assert!(!e.field.is_empty() || !e.message.is_empty());
                            false
                        }
                        Ok(mut run) => {
                            run.steps(300);
                            let _ = run.summary();
                            true
                        }
                    },
                });
                match outcome {
                    Ok(true) => ran += 1,
                    Ok(false) => rejected += 1,
                    Err(_) => panic!("{name}: {path} = {x} panicked"),
                }
            }
        }
        assert!(
            ran > 0 && rejected > 0,
            "{name}: ran {ran}, rejected {rejected}"
        );
    }
}
