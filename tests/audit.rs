//! One regression test for each failure an outside audit found (issue 9, part 3), numbered as
//! the issue numbers them. The wasm side of items 2, 3, 8 and 10 is in tests/wasm_api.rs.

mod common;

use std::io::Read;
use std::process::{Command, Stdio};

use serde_json::{json, Value};
use smclab::shell::config::{set_path, LabConfig};
use smclab::shell::LabRun;

fn smclab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_smclab"))
        .args(args)
        .output()
        .expect("runs")
}

/// Preset `name` with `edits`, as JSON.
fn edited(name: &str, edits: &[(&str, Value)]) -> Value {
    let mut v = smclab::shell::presets::find(name)
        .expect("preset")
        .config
        .to_value();
    for (p, x) in edits {
        set_path(&mut v, p, x.clone()).unwrap();
    }
    v
}

/// The validation error of preset `name` with `edits`.
fn refusal(name: &str, edits: &[(&str, Value)]) -> smclab::ConfigError {
    LabConfig::from_value(edited(name, edits))
        .and_then(|c| c.validate())
        .expect_err("must be refused")
}

/// Item 1: Output into a closed pipe ends quietly with 0 (it panicked with 101).
#[test]
fn item_01_a_closed_pipe_exits_quietly() {
    for args in [&["presets"][..], &["abs-table"][..], &["schema"][..]] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_smclab"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Close the read end before the child writes: every write then fails with EPIPE.
        let _closed = child.stdout.take().map(drop);
        let mut err = String::new();
        child
            .stderr
            .take()
            .unwrap()
            .read_to_string(&mut err)
            .unwrap();
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(0), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

/// Item 2: Deep nesting gives a named error (natively; the wasm test checks the module stays
/// usable after it).
#[test]
fn item_02_deep_nesting_is_a_named_error() {
    for depth in [5_000, 6_000, 100_000] {
        let deep = format!(
            "{{\"lab\": \"abs\", \"unknown\": {}1{}}}",
            "[".repeat(depth),
            "]".repeat(depth)
        );
        let e = LabConfig::from_json(&deep).unwrap_err();
        assert!(e.field.starts_with("unknown.0.0"), "{e}");
        assert!(e.message.contains("nested deeper than 64 levels"), "{e}");
    }
}

/// Item 3: The VSS trace size is computed in f64, so 32-bit wasm cannot overflow it.
#[test]
fn item_03_vss_sizes_do_not_overflow() {
    let e = refusal(
        "vss-dc-motor-gao",
        &[
            ("steps", json!(429_497)),
            ("continuous.substeps", json!(10_000)),
        ],
    );
    // The same message as in wasm (tests/wasm_api.rs).
    assert_eq!(
        e.to_string(),
        "continuous.substeps must keep the trace within 256 MiB, got 4.295e9 rows of 9 columns (2.949e5 MiB)"
    );
}

/// Item 4: Trace memory is bounded in bytes over every column: 4,096 rules x 2e6 rows is refused.
#[test]
fn item_04_trace_memory_counts_every_column() {
    let centres: Vec<f64> = (0..64).map(|i| -3.0 + 6.0 * i as f64 / 63.0).collect();
    let edits = [
        ("fuzzy.inputs.0.centres", json!(centres)),
        ("fuzzy.inputs.0.domain", json!([-3.5, 3.5])),
        ("fuzzy.inputs.1.centres", json!(centres)),
        ("fuzzy.inputs.1.domain", json!([-3.5, 3.5])),
        ("record_every", json!(1)),
        ("t_end", json!(40.0)),
    ];
    let mut v = edited("pendulum", &edits);
    for i in 0..2 {
        v["fuzzy"]["inputs"][i]
            .as_object_mut()
            .unwrap()
            .remove("labels");
    }
    let e = LabConfig::from_value(v).unwrap().validate().unwrap_err();
    assert_eq!(e.field, "record_every");
    assert!(e.message.contains("of 8202 columns"), "{e}");
}

/// Item 5: Roads and tables are capped in size; the caps are checked before anything is built.
#[test]
fn item_05_road_segments_and_tables_are_capped() {
    let road: Vec<Value> = (0..1_000_000)
        .map(|i| json!({"from_m": i as f64, "surface": "ice"}))
        .collect();
    let e = refusal("abs-dry-smc", &[("road", json!(road))]);
    assert_eq!(
        e.to_string(),
        "road must list 1 to 1000 segments, got 1000000"
    );
    let table: Vec<[f64; 2]> = (0..20_000).map(|i| [i as f64 / 20_000.0, 0.5]).collect();
    let e = refusal(
        "abs-dry-smc",
        &[
            ("road.0.surface", json!("table")),
            ("road.0.table", json!(table)),
        ],
    );
    assert_eq!(e.field, "road.0.table");
    assert!(
        e.message.starts_with("must have at most 10000 points"),
        "{e}"
    );
}

/// Item 6: A huge sampling period is refused at once (the matrix exponential's scaling loop once
/// ran for minutes on an infinite norm).
#[test]
fn item_06_huge_periods_are_refused_at_once() {
    for period in [1e308, 1e6, f64::MAX] {
        let e = refusal("vss-dc-motor-gao", &[("period", json!(period))]);
        assert_eq!(e.field, "period");
        assert!(e.message.contains("||A||_1 T within 700"), "{e}");
    }
    let (phi, _) =
        smclab::vss::matrix::zoh(glam::DMat4::IDENTITY * 1e300, glam::DVec4::ONE, 1e300, 2);
    assert!(
        phi.x_axis.x.is_nan() || phi.x_axis.x.is_infinite(),
        "bounded squarings end"
    );
}

/// Item 7: Rule counts are checked before any partition is built.
#[test]
fn item_07_counts_are_checked_before_building() {
    let centres: Vec<f64> = (0..100_000).map(|i| i as f64).collect();
    let e = refusal(
        "example1",
        &[
            ("fuzzy.inputs.1.centres", json!(centres)),
            ("fuzzy.inputs.1.domain", json!([-1.0, 100_000.0])),
        ],
    );
    assert_eq!(e.field, "fuzzy.inputs.1.centres");
    assert_eq!(e.message, "must list at most 256 sets, got 100000");
    let mut v = edited("example1", &[]);
    let c64: Vec<f64> = (0..200).map(|i| i as f64).collect();
    v["fuzzy"]["inputs"][0]["centres"] = json!(c64);
    v["fuzzy"]["inputs"][1]["centres"] = json!(c64);
    let e = LabConfig::from_value(v).unwrap().validate().unwrap_err();
    assert!(
        e.message
            .starts_with("must give at most 4096 rules in all, got 40000"),
        "{e}"
    );
}

/// Item 8: A car that never stops: the delay sweep is refused by its work cap before it starts,
/// and a single run stops at `t_max` as "stopped at a limit".
#[test]
fn item_08_the_sweep_has_a_work_cap() {
    let c = common::abs_preset(
        "abs-dry-smc",
        &[("driver.pressure", json!(0.0)), ("t_max", json!(5000.0))],
    );
    let e = smclab::abs::sweep::delay_sweep(&c, &[0.0, 0.01, 0.02]).unwrap_err();
    assert_eq!(e.field, "delays");
    assert!(
        e.message.contains("at most 50000000 integration steps"),
        "{e}"
    );
    let e = refusal("abs-dry-smc", &[("t_max", json!(1e6))]);
    assert_eq!(e.field, "t_max");
    let short = common::abs_preset(
        "abs-dry-smc",
        &[("driver.pressure", json!(0.0)), ("t_max", json!(1.0))],
    );
    let mut run = LabRun::new(&LabConfig::Abs(short)).unwrap();
    run.run();
    assert_eq!(
        serde_json::to_value(run.outcome()).unwrap(),
        json!({"status": "stopped_at_limit", "at_s": 1.0, "limit": "t_max"})
    );
}

/// Item 9: Error messages cut the values they echo.
#[test]
fn item_09_messages_cut_huge_values() {
    let huge = "x".repeat(50_000_000);
    let e = refusal("abs-dry-smc", &[("road.0.surface", json!(huge))]);
    assert!(e.to_string().len() < 1000, "{} bytes", e.to_string().len());
    assert!(e.message.ends_with("more characters)"), "{e}");
    let out = smclab(&["run", &format!("{}.json", "y".repeat(100_000))]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        out.stderr.len() < 1000,
        "{} bytes of stderr",
        out.stderr.len()
    );
}

/// Item 10: The CLI validates before it prints or opens anything; BOM files are read; error paths
/// use the `--set` syntax.
#[test]
fn item_10_cli_input_handling() {
    let out = smclab(&["run", "example1", "--set", "controller.mu=-1", "--config"]);
    assert_eq!(out.status.code(), Some(2), "an invalid --config exits 2");
    assert!(out.stdout.is_empty());
    let out = smclab(&["run", "example1", "--csv", "/nonexistent-dir/trace.csv"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty(), "no run, no summary");
    assert!(String::from_utf8_lossy(&out.stderr).contains("--csv /nonexistent-dir/trace.csv"));
    let dir = std::env::temp_dir().join(format!("smclab-bom-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bom.json");
    let mut text = "\u{feff}".to_string();
    text.push_str(&edited("vss-dc-motor-gao", &[]).to_string());
    std::fs::write(&file, text).unwrap();
    let out = smclab(&["run", file.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let e = refusal("vss-dc-motor-gao", &[("plant.a.1.0", json!("one"))]);
    assert_eq!(e.field, "plant.a.1.0");
    let e = refusal("abs-dry-smc", &[("brake.rate_limit", json!(["fast", 1]))]);
    assert_eq!(e.field, "brake.rate_limit.0");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Item 11: Numeric honesty: a diverged run exits 3 and reports unreached metrics as null; an
/// unfinished stop has no stopping distance; absurd initial values are refused.
#[test]
fn item_11_numeric_honesty() {
    let out = smclab(&[
        "run",
        "example1",
        "--set",
        "dt=0.001",
        "--set",
        "integrator.method=rk4",
    ]);
    assert_eq!(out.status.code(), Some(3));
    let s: Value = serde_json::from_slice(&out.stdout).unwrap();
    // The step is past RK4's stability limit on the sigma mode (issue 27): the guard names
    // it before the state blows up, as the divergence it would become.
    assert_eq!(s["outcome"]["status"], "step_past_stability_limit");
    assert!(s["outcome"]["at_s"].as_f64().unwrap() < 0.5);
    assert_eq!(
        s["max_abs_e_after_0_5s"],
        Value::Null,
        "not reached is null, never 0"
    );
    for key in ["theta_f_final", "theta_g_final"] {
        if let Some(a) = s[key].as_array() {
            assert!(a.iter().all(Value::is_number), "{key}: {a:?}");
        }
    }
    let out = smclab(&[
        "run",
        "abs-dry-smc",
        "--set",
        "driver.pressure=0",
        "--set",
        "t_max=2",
    ]);
    assert_eq!(out.status.code(), Some(4));
    let s: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(s["stopped"], false);
    assert_eq!(s["stopping_distance_m"], Value::Null);
    assert_eq!(s["ratio_to_ideal"], Value::Null);
    assert!(s["distance_m"].as_f64().unwrap() > 50.0);
    let e = refusal("abs-dry-smc", &[("v0_kmh", json!(1e-300))]);
    assert_eq!(e.field, "v0_kmh");
    let e = refusal("example1", &[("plant.x0.0", json!(1.7e308))]);
    assert_eq!(e.field, "plant.x0.0");
    let e = refusal("vss-dc-motor-gao", &[("x0.0", json!(1.7e308))]);
    assert_eq!(e.field, "x0.0");
    let out = smclab(&["run", "example1", "--set", "plant.x0.0=1.8e308"]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "beyond f64 is refused, not infinity"
    );
}
