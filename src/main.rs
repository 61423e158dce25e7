//! `smclab`: run SMC Lab presets and configurations from the command line.
//!
//! Exit codes: 0 a run completed (or a listing was printed); 2 bad input (a usage error, an
//! invalid configuration, a file that cannot be read or written), before any run; 3 the run
//! diverged; 4 the run stopped at a limit (the ABS lab's `t_max` before the car stopped).
//! Output into a closed pipe (`smclab presets | head -1`) ends quietly with 0.

// The CLI is native only; the wasm build of the crate's tests compiles this to nothing.
#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use std::io::Write;
    use std::process::ExitCode;

    use clap::{Parser, Subcommand};
    use serde_json::Value;
    use smclab::error::cut;
    use smclab::shell::config::{parse_set_value, set_path, LabConfig};
    use smclab::shell::{json_in, presets, schema, LabRun};

    /// Fuzzy-neural sliding mode control of uncertain systems: run the labs' presets and
    /// configurations, print summaries, traces and form schemas.
    #[derive(Parser)]
    #[command(name = "smclab", version, about, long_about = None)]
    #[command(
        after_help = "Exit codes: 0 completed, 2 bad input, 3 diverged, 4 stopped at a limit, 5 a lesson's goal not met."
    )]
    struct Cli {
        #[command(subcommand)]
        command: Command,
    }

    #[derive(Subcommand)]
    enum Command {
        /// List the presets: name and one-line description (JSON with --json).
        Presets {
            /// Only the presets of this lab (tracking, abs, vss).
            #[arg(long)]
            lab: Option<String>,
            /// Print `[{name, lab, description}]` as JSON.
            #[arg(long)]
            json: bool,
        },
        /// Run a preset or a JSON configuration and print its summary as one JSON object.
        Run {
            /// A preset name (see `smclab presets`) or a JSON file.
            source: String,
            /// Change one field: a dotted path and a JSON value (a value that is not JSON is a
            /// string): --set controller.gamma_f=2000 --set reference.levels=[1,-1,0.5].
            #[arg(long = "set", value_name = "PATH=VALUE")]
            set: Vec<String>,
            /// Write the trace as CSV to FILE (opened before the run starts).
            #[arg(long, value_name = "FILE")]
            csv: Option<String>,
            /// Record one trace row every N steps (the field record_every).
            #[arg(long, value_name = "N")]
            every: Option<u64>,
            /// Print the final, validated configuration instead of running it.
            #[arg(long)]
            config: bool,
            /// A live change during the run, as the page's live knobs make it: at T seconds
            /// the field takes its new value from the current state (--live 2:controller.gamma_f=100;
            /// only the schema's live fields).
            #[arg(long = "live", value_name = "T:PATH=VALUE")]
            live: Vec<String>,
        },
        /// Run a preset or a JSON configuration once per factor, with the fields of --scale
        /// multiplied by it, and print `[{factor, summary}]` as JSON (the epsilons' trade-off:
        /// --scale controller.eps1,controller.eps2 --factors 0.25,0.5,1,2,4).
        Sweep {
            /// A preset name or a JSON file.
            source: String,
            /// Fields to scale together, comma separated.
            #[arg(long, value_delimiter = ',', required = true)]
            scale: Vec<String>,
            /// The factors, comma separated.
            #[arg(long, value_delimiter = ',', required = true)]
            factors: Vec<f64>,
            /// Change one field first, as for `run`.
            #[arg(long = "set", value_name = "PATH=VALUE")]
            set: Vec<String>,
        },
        /// Print the form schema of one lab or of all: every field's path, label, unit, bounds,
        /// options and the settings that use it, as JSON.
        Schema {
            /// tracking, abs or vss; all labs when absent.
            lab: Option<String>,
        },
        /// Tune a configuration by a genetic algorithm (or random search): the best genes, the
        /// best configuration and the cost history as JSON on stdout, progress on stderr.
        Tune {
            /// A tuning spec file (JSON) or a built-in spec: tune-sphere-4d,
            /// tune-rosenbrock-4d, tune-example1-gains, tune-abs-fuzzy-scaling,
            /// tune-vss-gao-reaching.
            spec: String,
            /// Change one field of the spec: --set generations=5.
            #[arg(long = "set", value_name = "PATH=VALUE")]
            set: Vec<String>,
            /// Threads evaluating the costs (all cores when absent); the result is the same.
            #[arg(long)]
            threads: Option<usize>,
        },
        /// Run many configurations: JSON Lines on stdin, each a configuration or `{"preset":
        /// name, "set": {path: value}}`; one line on stdout each, the summary or `{"error":
        /// message}`, in input order, the runs in parallel.
        Batch {
            /// Threads running the configurations (all cores when absent).
            #[arg(long)]
            threads: Option<usize>,
        },
        /// List the lessons: id, lab and title (JSON with --json, the whole lessons).
        Lessons {
            /// Only the lessons of this lab (tracking, abs, vss).
            #[arg(long)]
            lab: Option<String>,
            /// Print the lessons as JSON.
            #[arg(long)]
            json: bool,
        },
        /// Check a lesson's goals: run each step that has one (or step N) with the step's
        /// settings and the changes of --set (or its own solution with --solution), and print
        /// `[{step, title, goal, met, conditions, outside}]` as JSON; exit 5 when a goal is not
        /// met. A lesson file is validated first (docs/lessons.md).
        Lesson {
            /// A built-in lesson's id (see `smclab lessons`) or a lesson file (JSON).
            source: String,
            /// Only this step (counted from 1, as the page shows them).
            #[arg(long)]
            step: Option<usize>,
            /// Apply the step's solution.
            #[arg(long)]
            solution: bool,
            /// Change one field on top of the step's settings: --set controller.eps1=10.
            #[arg(long = "set", value_name = "PATH=VALUE")]
            set: Vec<String>,
        },
        /// Stopping distance and ratio to ideal of every ABS controller on every built-in surface
        /// from 100 km/h (quarter car, tau 10 ms, T_d 5 ms), as JSON.
        AbsTable {
            /// What the controllers sense: `realistic` (tone wheels, accelerometer, pressure
            /// sensor, estimated speed) or `ideal` (the true state).
            #[arg(long, default_value = "realistic", value_parser = ["realistic", "ideal"])]
            sensors: String,
        },
    }

    /// A failure: its message and exit code.
    struct Failure(String, u8);

    impl From<smclab::ConfigError> for Failure {
        fn from(e: smclab::ConfigError) -> Self {
            Failure(e.to_string(), 2)
        }
    }

    /// Writing to stdout failed; a closed pipe is not an error of ours.
    struct Closed;

    pub fn main() -> ExitCode {
        let cli = Cli::parse();
        match run(cli.command) {
            Ok(code) => ExitCode::from(code),
            Err(Failure(msg, code)) => {
                let _ = writeln!(std::io::stderr(), "smclab: {}", cut(msg, 2000));
                ExitCode::from(code)
            }
        }
    }

    /// Prints `text` and a newline; `Err(Closed)` when stdout is a closed pipe.
    fn out(text: &str) -> Result<(), Closed> {
        let mut stdout = std::io::stdout().lock();
        writeln!(stdout, "{text}")
            .and_then(|_| stdout.flush())
            .map_err(|_| Closed)
    }

    fn json_text<T: serde::Serialize>(value: &T) -> String {
        serde_json::to_string_pretty(value).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }

    fn run(command: Command) -> Result<u8, Failure> {
        let printed = match command {
            Command::Presets { lab, json } => {
                let list: Vec<_> = presets::all()
                    .into_iter()
                    .filter(|p| lab.as_deref().is_none_or(|l| p.config.lab() == l))
                    .collect();
                if let Some(l) = &lab {
                    if schema::lab(l).is_none() {
                        return Err(Failure(
                            format!(
                                "--lab must be one of tracking, abs, vss, got `{}`",
                                cut(l.clone(), 40)
                            ),
                            2,
                        ));
                    }
                }
                if json {
                    let rows: Vec<Value> = list
                        .iter()
                        .map(|p| serde_json::json!({"name": p.name, "lab": p.config.lab(), "description": p.description, "group": p.group}))
                        .collect();
                    out(&json_text(&rows))
                } else {
                    list.iter()
                        .try_for_each(|p| out(&format!("{:<26} {}", p.name, p.description)))
                }
            }
            Command::Schema { lab } => match lab {
                None => out(&json_text(&schema::all())),
                Some(name) => match schema::lab(&name) {
                    Some(s) => out(&json_text(&s)),
                    None => {
                        return Err(Failure(
                            format!(
                                "the lab must be one of tracking, abs, vss, got `{}`",
                                cut(name, 40)
                            ),
                            2,
                        ))
                    }
                },
            },
            Command::Tune { spec, set, threads } => return tune(&spec, &set, threads),
            Command::Lessons { lab, json } => {
                let list: Vec<_> = smclab::lesson::builtin::all()
                    .into_iter()
                    .filter(|l| lab.as_deref().is_none_or(|x| l.lab == x))
                    .collect();
                if json {
                    out(&json_text(&list))
                } else {
                    list.iter()
                        .try_for_each(|l| out(&format!("{:<24} {:<9} {}", l.id, l.lab, l.title)))
                }
            }
            Command::Lesson {
                source,
                step,
                solution,
                set,
            } => return lesson(&source, step, solution, &set),
            Command::Batch { threads } => return batch(threads),
            Command::AbsTable { sensors } => {
                let mode = if sensors == "ideal" {
                    smclab::abs::sensors::SensorMode::Ideal
                } else {
                    smclab::abs::sensors::SensorMode::Realistic
                };
                out(&json_text(&smclab::abs::table::abs_table(mode)))
            }
            Command::Sweep {
                source,
                scale,
                factors,
                set,
            } => {
                let mut value = load(&source)?;
                apply_sets(&mut value, &set)?;
                let rows: Vec<Value> = smclab::shell::sweep::scale_sweep(&value, &scale, &factors)?
                .into_iter()
                .map(|(factor, summary)| serde_json::json!({"factor": factor, "summary": summary}))
                .collect();
                out(&json_text(&rows))
            }
            Command::Run {
                source,
                set,
                csv,
                every,
                config,
                live,
            } => return run_config(&source, &set, csv.as_deref(), every, config, &live),
        };
        // A closed pipe (`| head -1`) ends the listing quietly, with 0.
        let (Ok(()) | Err(Closed)) = printed;
        Ok(0)
    }

    /// `smclab lesson`: each step with a goal (or `step`), run and checked.
    fn lesson(
        source: &str,
        step: Option<usize>,
        solution: bool,
        set: &[String],
    ) -> Result<u8, Failure> {
        use smclab::lesson::{builtin, Lesson};
        let lesson = match builtin::find(source) {
            Some(l) => {
                l.validate()?;
                l
            }
            None => Lesson::from_value(load_json(source, "a lesson (see `smclab lessons`)")?)?,
        };
        let steps: Vec<usize> = match step {
            Some(0) => return Err(Failure("--step counts from 1, got 0".into(), 2)),
            Some(n) if n > lesson.steps.len() => {
                return Err(Failure(
                    format!("--step must be at most {}, got {n}", lesson.steps.len()),
                    2,
                ))
            }
            Some(n) => vec![n - 1],
            None => (0..lesson.steps.len())
                .filter(|&i| lesson.steps[i].goal.is_some())
                .collect(),
        };
        let mut reports = Vec::new();
        let mut all_met = true;
        for i in steps {
            let s = &lesson.steps[i];
            let Some(goal) = &s.goal else {
                reports.push(serde_json::json!({"step": i + 1, "title": s.title, "goal": null}));
                continue;
            };
            let mut value = lesson.step_config(i, solution)?.to_value();
            apply_sets(&mut value, set)?;
            let config = LabConfig::from_value(value)?;
            config.validate()?;
            let mut run = LabRun::new(&config)?;
            run.run();
            let mut changed: Vec<String> = if solution {
                s.solution.keys().cloned().collect()
            } else {
                Vec::new()
            };
            changed.extend(
                set.iter()
                    .filter_map(|kv| kv.split_once('=').map(|(p, _)| p.to_string())),
            );
            let report = goal.check(&run.summary(), &changed);
            all_met &= report.met;
            reports.push(serde_json::json!({
                "step": i + 1, "title": s.title, "goal": goal.text, "met": report.met,
                "conditions": report.conditions, "outside": report.outside,
            }));
        }
        let _ = out(&json_text(&reports));
        Ok(if all_met { 0 } else { 5 })
    }

    /// `smclab tune`: the spec, a pool of `threads`, a line of progress a generation on stderr.
    fn tune(source: &str, set: &[String], threads: Option<usize>) -> Result<u8, Failure> {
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
                    let left =
                        secs / (r.generation + 1) as f64 * (generations - r.generation) as f64;
                    let mean = r.mean.map_or("-".to_string(), |m| format!("{m:.6e}"));
                    let stats =
                        format!("best {:.6e}  mean {mean}  {rate:.1} evaluations/s", r.best);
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
    fn batch(threads: Option<usize>) -> Result<u8, Failure> {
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

    /// A JSON file's value; `what` names what else the source could have been.
    fn load_json(source: &str, what: &str) -> Result<Value, Failure> {
        let shown = cut(source.to_string(), 80);
        if source.ends_with(".json") || std::path::Path::new(source).exists() {
            let bytes = std::fs::read(source).map_err(|e| Failure(format!("{shown}: {e}"), 2))?;
            let text = String::from_utf8(bytes)
                .map_err(|e| Failure(format!("{shown}: not UTF-8 text: {e}"), 2))?;
            return json_in::from_text(&text).map_err(|e| Failure(format!("{shown}: {e}"), 2));
        }
        Err(Failure(
            format!("`{shown}` is neither {what} nor a JSON file"),
            2,
        ))
    }

    fn load(source: &str) -> Result<Value, Failure> {
        if let Some(p) = presets::find(source) {
            return Ok(p.config.to_value());
        }
        load_json(source, "a preset (see `smclab presets`)")
    }

    /// Applies each `PATH=VALUE` of `--set`.
    fn apply_sets(value: &mut Value, set: &[String]) -> Result<(), Failure> {
        for kv in set {
            let (path, text) = kv.split_once('=').ok_or_else(|| {
                Failure(
                    format!("--set takes PATH=VALUE, got `{}`", cut(kv.clone(), 80)),
                    2,
                )
            })?;
            set_path(value, path, parse_set_value(text))?;
        }
        Ok(())
    }

    /// `--live T:PATH=VALUE` entries in time order: `(T, PATH=VALUE)`.
    fn live_changes(live: &[String]) -> Result<Vec<(f64, String)>, Failure> {
        let mut out = Vec::new();
        for entry in live {
            let bad = || {
                Failure(
                    format!(
                        "--live takes T:PATH=VALUE with T >= 0 in seconds, got `{}`",
                        cut(entry.clone(), 80)
                    ),
                    2,
                )
            };
            let (t, change) = entry.split_once(':').ok_or_else(bad)?;
            let t: f64 = t.trim().parse().map_err(|_| bad())?;
            if !t.is_finite() || t < 0.0 || !change.contains('=') {
                return Err(bad());
            }
            out.push((t, change.to_string()));
        }
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        Ok(out)
    }

    fn run_config(
        source: &str,
        set: &[String],
        csv: Option<&str>,
        every: Option<u64>,
        print_config: bool,
        live: &[String],
    ) -> Result<u8, Failure> {
        let live = live_changes(live)?;
        let mut value = load(source)?;
        apply_sets(&mut value, set)?;
        if let Some(n) = every {
            set_path(&mut value, "record_every", n.into())?;
        }
        let config = LabConfig::from_value(value)?;
        // Validated before anything is printed or opened: an invalid configuration exits 2.
        config.validate()?;
        if print_config {
            let _ = out(&json_text(&config));
            return Ok(0);
        }
        // The CSV file is opened before the run, so a bad path fails at once.
        let file = match csv {
            Some(path) => Some(
                std::fs::File::create(path)
                    .map_err(|e| Failure(format!("--csv {}: {e}", cut(path.to_string(), 80)), 2))?,
            ),
            None => None,
        };
        let mut sim = LabRun::new(&config)?;
        // The live changes: each at its time, on the settings so far, from the current state.
        let mut now = config.to_value();
        for (t, change) in &live {
            sim.advance((t - sim.time()).max(0.0));
            apply_sets(&mut now, std::slice::from_ref(change))?;
            let next = LabConfig::from_value(now.clone())?;
            sim.retune(&next)
                .map_err(|e| Failure(format!("--live {t}:{change}: {e}"), 2))?;
        }
        sim.run();
        if let (Some(file), Some(path)) = (file, csv) {
            sim.trace()
                .write_csv(std::io::BufWriter::new(file))
                .map_err(|e| Failure(format!("--csv {path}: {e}"), 2))?;
        }
        let _ = out(&sim.summary().to_string());
        let outcome = sim.outcome();
        if let smclab::outcome::Outcome::Diverged { at_s, variable } = &outcome {
            let _ = writeln!(
                std::io::stderr(),
                "smclab: the run diverged at t = {at_s} s ({variable})"
            );
        }
        Ok(outcome.exit_code())
    }

    #[cfg(test)]
    mod tests {
        use super::*;
        use clap::CommandFactory;

        #[test]
        fn the_command_line_is_well_formed() {
            Cli::command().debug_assert();
        }
    }
}
