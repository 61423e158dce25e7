//! The hand-written C loop of Example 2 under RK4 (`example2.c`), the yardstick of the tracking
//! lab's fixed step (issue 27, item 7): compiled here with the system's C compiler at `-O2`,
//! run as its own process, and checked to give the lab's summary before its time is compared.

use std::path::PathBuf;
use std::process::Command;

/// The compiled C loop, or why there is none (no C compiler: the comparison is skipped).
pub fn build() -> Result<PathBuf, String> {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("benches/c_loop/example2.c");
    let out = std::env::temp_dir().join(format!("smclab-c-loop-{}", std::process::id()));
    let status = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-O2", "-o"])
        .arg(&out)
        .arg(&src)
        .arg("-lm")
        .status()
        .map_err(|e| format!("no C compiler ({e})"))?;
    if !status.success() {
        return Err(format!("cc failed on {}", src.display()));
    }
    Ok(out)
}

/// One C run's milliseconds (the second of two in one process, so that the first touches the
/// memory) and its summary as JSON.
pub fn run(exe: &PathBuf, record_every: usize) -> (f64, serde_json::Value) {
    let out = Command::new(exe)
        .args(["2", &record_every.to_string()])
        .output()
        .expect("the C loop runs");
    let v: serde_json::Value =
        serde_json::from_slice(&out.stdout).expect("the C loop prints one JSON object");
    let ms = v["ms"][1].as_f64().expect("two runs");
    (ms, v)
}

/// The keys the C loop and the lab must agree on, to a relative 1e-9 (round-off: the C
/// library's arctangent against the lab's; in practice they agree to the last digit or two).
pub fn check(c: &serde_json::Value, lab: &serde_json::Value) -> Result<(), String> {
    for key in [
        "max_abs_e",
        "max_abs_e_after_0_5s",
        "max_abs_u",
        "max_abs_sigma",
        "max_k_s",
        "control_energy",
        "rms_e",
        "steps",
    ] {
        let (a, b) = (c[key].as_f64(), lab[key].as_f64());
        match (a, b) {
            (Some(a), Some(b)) if (a - b).abs() <= 1e-9 * a.abs().max(b.abs()) => {}
            _ => return Err(format!("{key}: C {:?}, lab {:?}", c[key], lab[key])),
        }
    }
    Ok(())
}
