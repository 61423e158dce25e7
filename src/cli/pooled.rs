//! The subcommands that run many configurations on a thread pool: `smclab tune` and
//! `smclab batch`.

use std::io::Write;

use serde_json::Value;
use smclab::error::cut;
use smclab::shell::config::{set_path, LabConfig};
use smclab::shell::{json_in, presets, LabRun};

use super::{apply_sets, json_text, load_json, out, Closed, Failure};

/// `smclab tune`: the spec, a pool of `threads`, a line of progress a generation on stderr.
pub(super) fn tune(source: &str, set: &[String], threads: Option<usize>) -> Result<u8, Failure> {
    use rayon::prelude::*;
    let mut value = match smclab::tune::builtin::find(source) {
        Some(spec) => serde_json::to_value(spec).map_err(|e| Failure(e.to_string(), 2))?,
        None => load_json(
            source,
            "a built-in spec (tune-sphere-4d, tune-rosenbrock-4d, tune-example1-gains)",
        )?,
    };
    apply_sets(&mut value, set)?;
    let spec: smclab::tune::TuningSpec = smclab::shell::config::deserialize(value)?;
    let tuning = smclab::tune::Tuning::new(spec)?;
    let pool = pool(threads)?;
    let generations = tuning.spec().generations;
    let start = std::time::Instant::now();
    // A bar on a terminal; plain lines (one a generation) when stderr is a file or pipe.
    let bar = std::io::IsTerminal::is_terminal(&std::io::stderr()).then(|| {
        let b = indicatif::ProgressBar::new(generations as u64 + 1);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:30} generation {pos}/{len}  {msg}  {eta} left",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    });
    let result = pool.install(|| {
        tuning.run(
            |pop| pop.par_iter().map(|x| tuning.cost(x)).collect(),
            |r| {
                let secs = start.elapsed().as_secs_f64();
                let rate = r.evaluations as f64 / secs.max(1e-9);
                let left = secs / (r.generation + 1) as f64 * (generations - r.generation) as f64;
                let mean = r.mean.map_or("-".to_string(), |m| format!("{m:.6e}"));
                let stats = format!("best {:.6e}  mean {mean}  {rate:.1} evaluations/s", r.best);
                match &bar {
                    Some(b) => {
                        b.set_position(r.generation as u64 + 1);
                        b.set_message(stats);
                    }
                    None => {
                        let _ = writeln!(
                            std::io::stderr(),
                            "generation {}/{generations}  {stats}  {left:.1} s left",
                            r.generation
                        );
                    }
                }
            },
        )
    });
    if let Some(b) = bar {
        b.finish();
    }
    let (Ok(()) | Err(Closed)) = out(&json_text(&result));
    Ok(0)
}

/// Lines read and run at a time: memory stays bounded however long the input.
const BATCH_CHUNK: usize = 4096;

/// `smclab batch`: chunks of input lines run on a pool, printed in order.
pub(super) fn batch(threads: Option<usize>) -> Result<u8, Failure> {
    use rayon::prelude::*;
    use std::io::BufRead;
    let pool = pool(threads)?;
    let stdin = std::io::stdin();
    let mut lines = stdin.lock().lines();
    loop {
        let mut chunk = Vec::with_capacity(BATCH_CHUNK);
        for line in lines.by_ref().take(BATCH_CHUNK) {
            chunk.push(line.map_err(|e| Failure(format!("stdin: {e}"), 2))?);
        }
        if chunk.is_empty() {
            return Ok(0);
        }
        let out_lines: Vec<String> =
            pool.install(|| chunk.par_iter().map(|l| batch_line(l)).collect());
        let mut stdout = std::io::stdout().lock();
        for l in out_lines {
            if writeln!(stdout, "{l}").is_err() {
                return Ok(0);
            }
        }
        let _ = stdout.flush();
    }
}

/// One batch line's output: the summary, or `{"error": message}`.
fn batch_line(line: &str) -> String {
    let summary = (|| -> Result<Value, String> {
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
        let mut run = LabRun::new(&config).map_err(|e| e.to_string())?;
        run.run();
        Ok(run.summary())
    })();
    match summary {
        Ok(s) => s.to_string(),
        Err(e) => serde_json::json!({ "error": cut(e, 2000) }).to_string(),
    }
}

/// A rayon pool of `threads` (all cores when None).
fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool, Failure> {
    if threads == Some(0) {
        return Err(Failure("--threads must be at least 1, got 0".into(), 2));
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| Failure(format!("--threads: {e}"), 2))
}
