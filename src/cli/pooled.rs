//! `smclab tune` on a thread pool, and the pool it shares with `smclab batch` (`batch.rs`).

use std::io::Write;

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

/// A rayon pool of `threads` (all cores when None).
pub(super) fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool, Failure> {
    if threads == Some(0) {
        return Err(Failure("--threads must be at least 1, got 0".into(), 2));
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| Failure(format!("--threads: {e}"), 2))
}
