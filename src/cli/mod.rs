//! The command line: the subcommands, their parsing (clap's derive API) and the runs they
//! make; `lesson` and the pooled commands (`tune`, `batch`) have files of their own.

mod batch;
mod lesson;
mod pooled;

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
        /// Write the second trace as CSV to FILE: the VSS lab's continuous companion (6)-(7)
        /// (exit 2 before the run when the configuration has none, or a lab has no second
        /// trace).
        #[arg(long, value_name = "FILE")]
        csv_continuous: Option<String>,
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
    /// List the labs of the registry, in the order of the page's tabs: name, title and
    /// whether this build carries it (JSON `[{lab, title, carried}]` with --json).
    Labs {
        /// Print `[{lab, title, carried}]` as JSON, as the wasm module's `labs()`.
        #[arg(long)]
        json: bool,
    },
    /// Print the form schema of one lab or of all: every field's path, label, unit, bounds,
    /// options and the settings that use it, as JSON.
    Schema {
        /// tracking, abs or vss; all labs when absent.
        lab: Option<String>,
    },
    /// Tune a configuration by a genetic algorithm, differential evolution, CMA-ES or random
    /// search (the spec's `method`): the best genes, the best configuration and the cost
    /// history as JSON on stdout, progress on stderr.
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
    /// message}`, in input order, each written as soon as it and the lines before it are
    /// done, the runs in parallel. Exit 0 when every line completed, 2 when a line failed,
    /// else 3 when a run diverged, else 4 when one stopped at a limit; 128 + the signal's
    /// number after SIGTERM or SIGINT (the runs in flight written as cut). A count on stderr.
    Batch {
        /// Threads running the configurations (all cores when absent).
        #[arg(long)]
        threads: Option<usize>,
        /// Exit 0 whenever every line was answered, failed and diverged lines included (each
        /// line still says how it ended); every line runs either way.
        #[arg(long)]
        keep_going: bool,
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
        /// At T_d = 50 ms, the slip laws seeing the wheel predicted over the delay (the
        /// predictor presets' settings; bang-bang, rules and no ABS without it).
        #[arg(long)]
        predictor: bool,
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
                            "--lab must be one of {}, got `{}`",
                            schema::LABS.join(", "),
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
        Command::Labs { json } => {
            if json {
                out(&json_text(&schema::REGISTERED))
            } else {
                schema::REGISTERED.iter().try_for_each(|l| {
                    let carried = if l.carried {
                        ""
                    } else {
                        "  (not in this build)"
                    };
                    out(&format!("{:<9} {}{carried}", l.lab, l.title))
                })
            }
        }
        Command::Schema { lab } => match lab {
            None => out(&json_text(&schema::all())),
            Some(name) => match schema::lab(&name) {
                Some(s) => out(&json_text(&s)),
                None => {
                    return Err(Failure(
                        format!(
                            "the lab must be one of {}, got `{}`",
                            schema::LABS.join(", "),
                            cut(name, 40)
                        ),
                        2,
                    ))
                }
            },
        },
        Command::Tune { spec, set, threads } => return pooled::tune(&spec, &set, threads),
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
        } => return lesson::lesson(&source, step, solution, &set),
        Command::Batch {
            threads,
            keep_going,
        } => return batch::batch(threads, keep_going),
        Command::AbsTable { sensors, predictor } => {
            let mode = if sensors == "ideal" {
                smclab::abs::sensors::SensorMode::Ideal
            } else {
                smclab::abs::sensors::SensorMode::Realistic
            };
            out(&json_text(&smclab::abs::table::abs_table(mode, predictor)))
        }
        Command::Sweep {
            source,
            scale,
            factors,
            set,
        } => {
            let mut value = load(&source)?;
            apply_sets(&mut value, &set)?;
            let runs = smclab::shell::sweep::scale_sweep(&value, &scale, &factors)?;
            // The sweep's exit code is its worst run's, each run that did not complete named.
            let mut code = 0;
            for (factor, _, outcome) in &runs {
                if *outcome != smclab::outcome::Outcome::Completed {
                    let _ = writeln!(
                        std::io::stderr(),
                        "smclab: factor {factor}: {}",
                        serde_json::to_string(outcome).unwrap_or_default()
                    );
                }
                code = code.max(outcome.exit_code());
            }
            let rows: Vec<Value> = runs
                .into_iter()
                .map(|(factor, summary, _)| serde_json::json!({"factor": factor, "summary": summary}))
                .collect();
            let (Ok(()) | Err(Closed)) = out(&json_text(&rows));
            return Ok(code);
        }
        Command::Run {
            source,
            set,
            csv,
            csv_continuous,
            every,
            config,
            live,
        } => {
            let files = [csv.as_deref(), csv_continuous.as_deref()];
            return run_config(&source, &set, files, every, config, &live);
        }
    };
    // A closed pipe (`| head -1`) ends the listing quietly, with 0.
    let (Ok(()) | Err(Closed)) = printed;
    Ok(0)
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
    [csv, csv_continuous]: [Option<&str>; 2],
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
    // The CSV files are opened before the run, so a bad path fails at once.
    let open = |flag: &str, path: Option<&str>| -> Result<Option<std::fs::File>, Failure> {
        path.map(|p| {
            std::fs::File::create(p)
                .map_err(|e| Failure(format!("{flag} {}: {e}", cut(p.to_string(), 80)), 2))
        })
        .transpose()
    };
    let file = open("--csv", csv)?;
    let mut sim = LabRun::new(&config)?;
    if csv_continuous.is_some() && sim.traces().len() < 2 {
        return Err(Failure(
            "--csv-continuous: this run has no continuous trace (the VSS lab's companion (6)-(7), with continuous.enabled and an invertible S B_c)".into(),
            2,
        ));
    }
    let file_continuous = open("--csv-continuous", csv_continuous)?;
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
    if let (Some(file), Some(path)) = (file_continuous, csv_continuous) {
        sim.traces()[1]
            .write_csv(std::io::BufWriter::new(file))
            .map_err(|e| Failure(format!("--csv-continuous {path}: {e}"), 2))?;
    }
    let _ = out(&sim.summary().to_string());
    let outcome = sim.outcome();
    match &outcome {
        smclab::outcome::Outcome::Diverged { at_s, variable } => {
            let _ = writeln!(
                std::io::stderr(),
                "smclab: the run diverged at t = {at_s} s ({variable})"
            );
        }
        smclab::outcome::Outcome::StepPastStabilityLimit {
            at_s,
            method,
            mode,
            lambda_dt,
            limit,
            dt_max,
        } => {
            let fix = if mode == "sigma" {
                "take a smaller dt or the error-controlled integrator"
            } else {
                "take a smaller dt"
            };
            let _ = writeln!(
                std::io::stderr(),
                "smclab: the run stopped at t = {at_s} s: the step is past {method}'s stability limit on the {mode} mode (|lambda| dt = {lambda_dt:.4} > {limit:.4}, which needs dt <= {dt_max:.3e} s at that instant); {fix}"
            );
        }
        _ => {}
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
