//! `smclab batch`: JSON Lines in, one summary line out for each, in input order, the runs on
//! a thread pool (issue 25, items 1-3).
//!
//! Nothing finished is lost:
//! - each result is written and flushed as soon as it and every line before it are done, so a
//!   batch killed at any moment (SIGKILL included) leaves the completed prefix on stdout, each
//!   line whole;
//! - on SIGTERM or SIGINT no further line is read; the runs in flight stop at their next slice
//!   of steps and are written as cut (`{"error": "cut ...", "cut": "SIGTERM", "at_s": t}`),
//!   in their places, and the batch exits 128 + the signal's number;
//! - a line that cannot be read (not UTF-8, or longer than [`LINE_LIMIT`], refused while it is
//!   read) becomes that line's `{"error": ...}` and the others run.
//!
//! The exit code says how the lines ended: 0 when every line completed, 2 when a line failed
//! (its `{"error"}`), else 3 when a run diverged, else 4 when a run stopped at a limit; with
//! `--keep-going`, 0 whenever every line was answered. A count goes to stderr.

use std::collections::BTreeMap;
use std::io::{BufRead, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{mpsc, Arc, Condvar, Mutex};
use std::time::Duration;

use smclab::error::cut;
use smclab::outcome::Outcome;
use smclab::shell::config::{set_path, LabConfig};
use smclab::shell::{json_in, presets, LabRun};

use super::Failure;

/// The longest line read, bytes: a longer one is refused while it is read (its bytes are
/// skipped to the next newline, never held).
pub const LINE_LIMIT: usize = 16 << 20;

/// Lines read ahead of the last one written: memory stays bounded however long the input and
/// however slow one run is.
const WINDOW: usize = 1024;

/// Input bytes held by lines read but not yet written, at most (beyond one line).
const BYTE_BUDGET: usize = 64 << 20;

/// Steps a run takes between two looks at the stop flag.
const SLICE_STEPS: u64 = 2000;

/// How a line ended, for the count and the exit code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Ending {
    Completed,
    Failed,
    Diverged,
    StoppedAtLimit,
    Cut,
}

/// One input line as read: its text, or why it could not be read.
enum Input {
    Text(String),
    Refused(String),
}

/// The signals that stop a batch: which one came first (0: none).
#[derive(Clone, Default)]
struct Stop {
    term: Arc<AtomicBool>,
    int: Arc<AtomicBool>,
}

impl Stop {
    fn install() -> Result<Self, Failure> {
        let s = Self::default();
        for (sig, flag) in [
            (signal_hook::consts::SIGTERM, &s.term),
            (signal_hook::consts::SIGINT, &s.int),
        ] {
            signal_hook::flag::register(sig, Arc::clone(flag))
                .map_err(|e| Failure(format!("batch: cannot handle signals: {e}"), 2))?;
        }
        Ok(s)
    }

    /// The signal's name and number, once one has come.
    fn signal(&self) -> Option<(&'static str, u8)> {
        if self.term.load(Ordering::Relaxed) {
            Some(("SIGTERM", 15))
        } else if self.int.load(Ordering::Relaxed) {
            Some(("SIGINT", 2))
        } else {
            None
        }
    }
}

/// What the reader and the writer share.
struct Flow {
    state: Mutex<FlowState>,
    room: Condvar,
}

#[derive(Default)]
struct FlowState {
    /// Lines written.
    written: usize,
    /// Lines handed to the pool.
    spawned: usize,
    /// Input bytes of the lines handed over and not yet written.
    bytes: usize,
    /// False once the writer has stopped after a signal: no line is handed over any more.
    closed: bool,
}

/// `smclab batch`.
pub(super) fn batch(threads: Option<usize>, keep_going: bool) -> Result<u8, Failure> {
    let pool = Arc::new(super::pooled::pool(threads)?);
    let stop = Stop::install()?;
    let flow = Arc::new(Flow {
        state: Mutex::new(FlowState::default()),
        room: Condvar::new(),
    });
    let (results, received) = mpsc::channel::<(usize, String, Ending, usize)>();
    // The reader: one line at a time, each sent to the pool once there is room; it tells the
    // writer how many lines there were when the input ends (or a read fails).
    let (ended, input_end) = mpsc::channel::<Result<usize, (usize, String)>>();
    {
        let (pool, stop, flow) = (Arc::clone(&pool), stop.clone(), Arc::clone(&flow));
        std::thread::spawn(move || {
            let stdin = std::io::stdin();
            let mut input = stdin.lock();
            let mut n = 0usize;
            let end = loop {
                if stop.signal().is_some() {
                    break Ok(n);
                }
                let line = match read_line(&mut input, LINE_LIMIT) {
                    Ok(Some(line)) => line,
                    Ok(None) => break Ok(n),
                    Err(e) => break Err((n, format!("stdin: {e}"))),
                };
                let size = match &line {
                    Input::Text(t) => t.len(),
                    Input::Refused(_) => 0,
                };
                {
                    let mut s = flow.state.lock().expect("flow");
                    while !s.closed
                        && (n - s.written >= WINDOW
                            || (n > s.written && s.bytes + size > BYTE_BUDGET))
                    {
                        s = flow.room.wait(s).expect("flow");
                    }
                    if s.closed || stop.signal().is_some() {
                        break Ok(n);
                    }
                    s.bytes += size;
                    s.spawned += 1;
                }
                let (tx, stop) = (results.clone(), stop.clone());
                let index = n;
                pool.spawn(move || {
                    let (text, ending) = match line {
                        Input::Text(t) => batch_line(&t, &stop),
                        Input::Refused(why) => (
                            error_line(&format!("line {}: {why}", index + 1)),
                            Ending::Failed,
                        ),
                    };
                    let _ = tx.send((index, text, ending, size));
                });
                n += 1;
            };
            let _ = ended.send(end);
        });
    }
    // The writer: results in input order, each flushed at once.
    let mut pending: BTreeMap<usize, (String, Ending, usize)> = BTreeMap::new();
    let (mut next, mut total, mut read_error) = (0usize, None::<usize>, None::<String>);
    let mut counts = [0usize; 5];
    let stdout = std::io::stdout();
    let mut closed = false;
    loop {
        if total.is_none() {
            match input_end.try_recv() {
                Ok(Ok(n)) => total = Some(n),
                Ok(Err((n, e))) => {
                    read_error = Some(e);
                    total = Some(n);
                }
                Err(_) => {}
            }
        }
        if total.is_some_and(|n| next >= n) {
            break;
        }
        // After a signal the reader may sit in a blocked read: the lines it has handed over
        // are the ones to wait for, and then none is handed over any more.
        if stop.signal().is_some() {
            let mut s = flow.state.lock().expect("flow");
            if s.spawned == next {
                s.closed = true;
                flow.room.notify_all();
                break;
            }
        }
        match received.recv_timeout(Duration::from_millis(50)) {
            Ok((i, text, ending, size)) => {
                pending.insert(i, (text, ending, size));
            }
            Err(mpsc::RecvTimeoutError::Timeout) => continue,
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
        }
        while let Some((text, ending, size)) = pending.remove(&next) {
            counts[ending as usize] += 1;
            if !closed {
                let mut out = stdout.lock();
                closed = writeln!(out, "{text}").and_then(|()| out.flush()).is_err();
            }
            next += 1;
            let mut s = flow.state.lock().expect("flow");
            s.written = next;
            s.bytes -= size;
            flow.room.notify_all();
        }
    }
    let signal = stop.signal();
    report(&counts, next, signal, read_error.as_deref());
    if closed {
        // A closed pipe (`| head -1`) ends the batch quietly, as every listing.
        return Ok(0);
    }
    if let Some((_, number)) = signal {
        return Ok(128 + number);
    }
    if let Some(e) = read_error {
        return Err(Failure(e, 2));
    }
    Ok(exit_code(&counts, keep_going))
}

/// The exit code from the lines' endings (see the module's docs).
fn exit_code(counts: &[usize; 5], keep_going: bool) -> u8 {
    let n = |e: Ending| counts[e as usize];
    if keep_going {
        0
    } else if n(Ending::Failed) > 0 {
        2
    } else if n(Ending::Diverged) > 0 {
        3
    } else if n(Ending::StoppedAtLimit) > 0 {
        4
    } else {
        0
    }
}

/// The count on stderr.
fn report(counts: &[usize; 5], lines: usize, signal: Option<(&str, u8)>, error: Option<&str>) {
    let names = [
        "completed",
        "failed",
        "diverged",
        "stopped at a limit",
        "cut",
    ];
    let parts: Vec<String> = names
        .iter()
        .zip(counts)
        .filter(|(_, &c)| c > 0)
        .map(|(name, c)| format!("{c} {name}"))
        .collect();
    let how = match (signal, error) {
        (Some((name, _)), _) => format!(", stopped by {name}"),
        (None, Some(e)) => format!(", stopped: {e}"),
        (None, None) => String::new(),
    };
    let s = if lines == 1 { "" } else { "s" };
    let _ = writeln!(
        std::io::stderr(),
        "smclab batch: {lines} line{s}{how}: {}",
        if parts.is_empty() {
            "none run".to_string()
        } else {
            parts.join(", ")
        }
    );
}

/// Reads one line (without its `\n` or `\r\n`), holding at most `limit` bytes of it: a longer
/// line is skipped to its newline and refused, a line that is not UTF-8 refused. None at the
/// end of the input.
fn read_line(input: &mut impl BufRead, limit: usize) -> std::io::Result<Option<Input>> {
    let (mut buf, mut len, mut any, mut over) = (Vec::new(), 0usize, false, false);
    loop {
        let chunk = match input.fill_buf() {
            Ok(c) => c,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if chunk.is_empty() {
            break;
        }
        any = true;
        let (part, used, done) = match chunk.iter().position(|&b| b == b'\n') {
            Some(i) => (&chunk[..i], i + 1, true),
            None => (chunk, chunk.len(), false),
        };
        len += part.len();
        if len > limit {
            over = true;
            buf = Vec::new();
        } else {
            buf.extend_from_slice(part);
        }
        input.consume(used);
        if done {
            break;
        }
    }
    if !any {
        return Ok(None);
    }
    if over {
        return Ok(Some(Input::Refused(format!(
            "longer than the limit of {} MiB ({len} bytes or more), refused",
            limit >> 20
        ))));
    }
    if buf.last() == Some(&b'\r') {
        buf.pop();
    }
    Ok(Some(match String::from_utf8(buf) {
        Ok(t) => Input::Text(t),
        Err(e) => {
            let at = e.utf8_error().valid_up_to();
            let byte = e.as_bytes()[at];
            Input::Refused(format!("not UTF-8 text (byte 0x{byte:02x} at byte {at})"))
        }
    }))
}

/// `{"error": message}`.
fn error_line(message: &str) -> String {
    serde_json::json!({ "error": cut(message.to_string(), 2000) }).to_string()
}

/// One batch line's output and how it ended: the summary, or `{"error": message}`, or the
/// cut run's line when a signal stopped it.
fn batch_line(line: &str, stop: &Stop) -> (String, Ending) {
    let run = (|| -> Result<LabRun, String> {
        let v = json_in::from_text(line).map_err(|e| format!("the line {e}"))?;
        let config = match v.get("preset") {
            Some(name) => {
                let name = name.as_str().ok_or("preset must be a name")?;
                let mut c = presets::find(name)
                    .ok_or_else(|| {
                        format!("preset: no preset called \"{}\"", cut(name.to_string(), 60))
                    })?
                    .config
                    .to_value();
                if let Some(set) = v.get("set") {
                    let set = set
                        .as_object()
                        .ok_or("set must be an object of path: value")?;
                    for (path, value) in set {
                        set_path(&mut c, path, value.clone()).map_err(|e| e.to_string())?;
                    }
                }
                c
            }
            None => v,
        };
        let config = LabConfig::from_value(config).map_err(|e| e.to_string())?;
        LabRun::new(&config).map_err(|e| e.to_string())
    })();
    let mut run = match run {
        Ok(r) => r,
        Err(e) => return (error_line(&e), Ending::Failed),
    };
    let mut started = false;
    while !run.finished() {
        if let Some((name, _)) = stop.signal() {
            let at = run.time();
            let when = if started {
                format!("at t = {at} s of {} s", run.t_end())
            } else {
                "before this run started".to_string()
            };
            let text = serde_json::json!({
                "error": format!("cut: the batch was stopped by {name} {when}"),
                "cut": name,
                "at_s": at,
            });
            return (text.to_string(), Ending::Cut);
        }
        run.steps(SLICE_STEPS);
        started = true;
    }
    let ending = match run.outcome() {
        Outcome::Completed => Ending::Completed,
        Outcome::Diverged { .. } | Outcome::StepPastStabilityLimit { .. } => Ending::Diverged,
        Outcome::StoppedAtLimit { .. } | Outcome::Running => Ending::StoppedAtLimit,
    };
    (run.summary().to_string(), ending)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_all(bytes: &[u8], limit: usize) -> Vec<Result<String, String>> {
        let mut r = std::io::BufReader::with_capacity(7, bytes);
        let mut out = Vec::new();
        while let Some(line) = read_line(&mut r, limit).unwrap() {
            out.push(match line {
                Input::Text(t) => Ok(t),
                Input::Refused(why) => Err(why),
            });
        }
        out
    }

    #[test]
    fn lines_are_split_and_the_bad_ones_refused_alone() {
        let got = read_all(b"{\"a\":1}\r\n\xe9\n\nabcdefghijklmnop\nlast", 10);
        assert_eq!(got[0], Ok("{\"a\":1}".to_string()));
        assert_eq!(
            got[1],
            Err("not UTF-8 text (byte 0xe9 at byte 0)".to_string())
        );
        assert_eq!(got[2], Ok(String::new()));
        assert!(got[3]
            .as_ref()
            .unwrap_err()
            .starts_with("longer than the limit"));
        assert_eq!(got[4], Ok("last".to_string()));
        assert_eq!(got.len(), 5);
    }

    #[test]
    fn the_exit_code_follows_the_worst_ending() {
        let mut c = [3, 0, 0, 0, 0];
        assert_eq!(exit_code(&c, false), 0);
        c[Ending::StoppedAtLimit as usize] = 1;
        assert_eq!(exit_code(&c, false), 4);
        c[Ending::Diverged as usize] = 1;
        assert_eq!(exit_code(&c, false), 3);
        c[Ending::Failed as usize] = 1;
        assert_eq!(exit_code(&c, false), 2);
        assert_eq!(exit_code(&c, true), 0);
    }
}
