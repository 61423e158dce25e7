//! `smclab batch`: JSON Lines of configurations in, summaries out in the same order; the unit
//! of work of a sweep split over processes or machines (docs/scaling.md).

use std::io::Write;
use std::process::{Command, Stdio};

fn batch(input: &str, threads: &str) -> String {
    let mut child = Command::new(env!("CARGO_BIN_EXE_smclab"))
        .args(["batch", "--threads", threads])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("starts");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    String::from_utf8(out.stdout).unwrap()
}

/// A sweep of short runs over the three labs, with some bad lines.
fn sweep() -> Vec<String> {
    let mut lines = Vec::new();
    for k in 0..12 {
        let gamma = 1000.0 + 500.0 * k as f64;
        lines.push(format!(
            r#"{{"preset": "example1", "set": {{"t_end": 0.2, "controller.gamma_f": {gamma}}}}}"#
        ));
        if k % 4 == 0 {
            lines.push(format!(
                r#"{{"preset": "abs-dry-smc", "set": {{"v0_kmh": {}}}}}"#,
                20 + 5 * k
            ));
            lines.push(r#"{"preset": "vss-dc-motor-gao"}"#.to_string());
            lines.push(r#"{"preset": "example1", "set": {"dt": -1}}"#.to_string());
        }
    }
    lines
}

#[test]
fn each_line_gives_its_summary_or_its_error_in_order() {
    let input = [
        r#"{"preset": "example1", "set": {"t_end": 0.2}}"#,
        "not json",
        r#"{"preset": "example9"}"#,
        "",
        r#"{"preset": "abs-dry-smc", "set": {"dt": -1}}"#,
    ]
    .join("\n");
    let out = batch(&input, "2");
    let lines: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 5);
    assert_eq!(lines[0]["outcome"]["status"], "completed");
    assert!(lines[1]["error"]
        .as_str()
        .unwrap()
        .contains("not valid JSON"));
    assert!(lines[2]["error"].as_str().unwrap().contains("example9"));
    assert!(
        lines[3]["error"].is_string(),
        "a blank line keeps its place"
    );
    assert_eq!(lines[4]["error"], "dt must be in [0.000001, 0.001], got -1");
}

#[test]
fn batch_output_equals_single_runs() {
    let out = batch(r#"{"preset": "example1", "set": {"t_end": 0.2}}"#, "1");
    let single = Command::new(env!("CARGO_BIN_EXE_smclab"))
        .args(["run", "example1", "--set", "t_end=0.2"])
        .output()
        .unwrap();
    let a: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    let b: serde_json::Value = serde_json::from_slice(&single.stdout).unwrap();
    assert_eq!(a, b);
}

#[test]
fn a_sweep_split_over_processes_and_merged_equals_one_process() {
    // The local form of docs/scaling.md: the input cut into chunks, a batch process each (as
    // array tasks would), the outputs concatenated in chunk order.
    let lines = sweep();
    let whole = batch(&(lines.join("\n") + "\n"), "2");
    let mut merged = String::new();
    for chunk in lines.chunks(7) {
        merged += &batch(&(chunk.join("\n") + "\n"), "1");
    }
    assert_eq!(whole.lines().count(), lines.len());
    assert_eq!(merged, whole);
}
