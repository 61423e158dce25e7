//! `smclab batch`: JSON Lines of configurations in, summaries out in the same order; the unit
//! of work of a sweep split over processes or machines (docs/scaling.md).

use std::io::Write;
use std::process::{Command, Stdio};

/// The batch's stdout for `input`, with `--keep-going` (some inputs hold bad lines on purpose).
fn batch(input: &str, threads: &str) -> String {
    let mut child = Command::new(env!("CARGO_BIN_EXE_smclab"))
        .args(["batch", "--keep-going", "--threads", threads])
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

/// `smclab batch ARGS` started with every pipe, and a thread writing `input` to its stdin
/// (so that a large input cannot block against a full stdout).
fn spawn_batch(
    input: Vec<u8>,
    args: &[&str],
) -> (std::process::Child, std::thread::JoinHandle<()>) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_smclab"))
        .arg("batch")
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(&input);
    });
    (child, writer)
}

/// The batch's output, stderr and exit code for the raw bytes `input`.
fn batch_raw(input: &[u8], args: &[&str]) -> (String, String, Option<i32>) {
    let (child, writer) = spawn_batch(input.to_vec(), args);
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    (
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
        out.status.code(),
    )
}

/// Issue 25, item 2: a line that is not UTF-8 is that line's error, and a line past the limit
/// is refused while it is read; the other lines run.
#[test]
fn an_unreadable_line_is_its_own_error_and_the_others_run() {
    let mut input = b"{\"preset\":\"vss-dc-motor-gao\"}\n\xe9\n".to_vec();
    // A line of 17 MiB, past the 16 MiB limit.
    input.extend(std::iter::repeat_n(b' ', 17 << 20));
    input.extend(b"\n{\"preset\":\"vss-dc-motor-gao\"}\n");
    let (out, err, code) = batch_raw(&input, &[]);
    let lines: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 4, "{err}");
    assert_eq!(lines[0]["outcome"]["status"], "completed");
    assert_eq!(
        lines[1]["error"],
        "line 2: not UTF-8 text (byte 0xe9 at byte 0)"
    );
    assert!(
        lines[2]["error"]
            .as_str()
            .unwrap()
            .starts_with("line 3: longer than the limit of 16 MiB"),
        "{}",
        lines[2]
    );
    assert_eq!(lines[3], lines[0]);
    assert_eq!(code, Some(2));
    assert!(err.contains("4 lines: 2 completed, 2 failed"), "{err}");
}

/// Issue 25, item 3: the exit code says how the lines ended, with a count on stderr.
#[test]
fn the_exit_code_counts_failed_and_diverged_lines() {
    let ok = r#"{"preset": "example1", "set": {"t_end": 0.1}}"#;
    let diverges = r#"{"preset": "example1", "set": {"dt": 0.001, "integrator.method": "rk4"}}"#;
    let limit = r#"{"preset": "abs-dry-smc", "set": {"driver.pressure": 0, "t_max": 1}}"#;
    let run = |lines: &[&str], args: &[&str]| batch_raw((lines.join("\n") + "\n").as_bytes(), args);
    assert_eq!(run(&[ok, ok], &[]).2, Some(0));
    let (_, err, code) = run(&[ok, limit], &[]);
    assert_eq!(code, Some(4), "{err}");
    let (_, err, code) = run(&[ok, diverges, limit], &[]);
    assert_eq!(code, Some(3));
    assert!(
        err.contains("3 lines: 1 completed, 1 diverged, 1 stopped at a limit"),
        "{err}"
    );
    let (_, err, code) = run(&["nonsense", diverges], &[]);
    assert_eq!(code, Some(2));
    assert!(err.contains("1 failed, 1 diverged"), "{err}");
    assert_eq!(run(&["nonsense", diverges], &["--keep-going"]).2, Some(0));
    // Every line failing is no success either.
    assert_eq!(run(&["x", "y"], &[]).2, Some(2));
}

/// 400 short runs, as the issue's (example1 for 1 s, seeds 1-400).
fn four_hundred() -> Vec<u8> {
    (1..=400)
        .map(|i| {
            // The fixed step, so that a run takes long enough for the signal to cut some.
            format!(
                "{{\"preset\":\"example1\",\"set\":{{\"t_end\":1,\"seed\":{i},\"integrator.method\":\"rk4\"}}}}\n"
            )
        })
        .collect::<String>()
        .into_bytes()
}

/// Starts a batch of `input` on two threads, waits until `lines` results are out, sends
/// `signal` and returns what was written, the stderr and the exit status.
#[cfg(unix)]
fn killed_after(
    input: Vec<u8>,
    lines: usize,
    signal: &str,
) -> (String, String, std::process::ExitStatus) {
    use std::io::Read;
    let (mut child, writer) = spawn_batch(input, &["--threads", "2"]);
    let mut stdout = child.stdout.take().unwrap();
    let mut out = Vec::new();
    let mut buf = [0u8; 4096];
    while out.iter().filter(|&&b| b == b'\n').count() < lines {
        let n = stdout.read(&mut buf).unwrap();
        assert!(n > 0, "the batch ended before {lines} lines");
        out.extend_from_slice(&buf[..n]);
    }
    let status = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    stdout.read_to_end(&mut out).unwrap();
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    writer.join().unwrap();
    (String::from_utf8(out).unwrap(), err, status)
}

/// Issue 25, item 1: a batch killed midway leaves the completed prefix on stdout, each line
/// whole; after SIGTERM the runs in flight are written as cut, in their places, and the batch
/// exits 143.
#[cfg(unix)]
#[test]
fn a_killed_batch_keeps_what_it_finished() {
    let input = four_hundred();
    let (full, _, code) = batch_raw(&input, &["--threads", "2"]);
    assert_eq!(code, Some(0));
    let full: Vec<&str> = full.lines().collect();
    assert_eq!(full.len(), 400);
    // SIGKILL: nothing can run after it; what was flushed is a prefix of the whole run.
    let (out, _, status) = killed_after(input.clone(), 20, "-KILL");
    assert!(!status.success());
    assert!(out.ends_with('\n'), "a line cut short");
    let got: Vec<&str> = out.lines().collect();
    assert!(got.len() >= 20 && got.len() < 400, "{}", got.len());
    assert_eq!(got, full[..got.len()]);
    // SIGTERM: the completed prefix, then the cut lines, nothing after them.
    let (out, err, status) = killed_after(input, 20, "-TERM");
    assert_eq!(status.code(), Some(143), "{err}");
    let got: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let done = got.iter().take_while(|v| v.get("cut").is_none()).count();
    assert!(done >= 20, "{done}");
    for (g, f) in got.iter().zip(&full).take(done) {
        assert_eq!(*g, serde_json::from_str::<serde_json::Value>(f).unwrap());
    }
    assert!(got.len() > done, "the runs in flight are named as cut");
    for v in &got[done..] {
        assert_eq!(v["cut"], "SIGTERM", "{v}");
        assert!(v["error"]
            .as_str()
            .unwrap()
            .starts_with("cut: the batch was stopped by SIGTERM"));
    }
    assert!(err.contains("stopped by SIGTERM"), "{err}");
    assert!(err.contains(&format!("{done} completed")), "{err}");
}
