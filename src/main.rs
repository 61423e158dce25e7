//! `smclab`: run SMC Lab presets and configurations from the command line.
//!
//! ```text
//! smclab presets
//! smclab run <preset | file.json> [--set PATH=VALUE]... [--csv FILE] [--every N] [--config]
//! smclab abs-table
//! ```

use std::process::ExitCode;

use serde_json::Value;
use smclab::lab::{parse_set_value, set_path, LabConfig};
use smclab::run::LabRun;
use smclab::{presets, ConfigError};

const USAGE: &str = "usage:
  smclab presets
  smclab run <preset | file.json> [--set PATH=VALUE]... [--csv FILE] [--every N] [--config]
  smclab abs-table

  --set PATH=VALUE  change one field: a dotted path and a JSON value
                    (--set controller.gamma_f=2000 --set reference.levels=[1,-1,0.5])
  --csv FILE        write the trace as CSV
  --every N         record one trace row every N steps (record_every)
  --config          print the final configuration instead of running it

  abs-table         stopping distance and ratio to ideal of every ABS controller on every
                    built-in surface from 100 km/h (quarter car, tau 10 ms, T_d 5 ms), JSON";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            eprintln!("smclab: {msg}");
            ExitCode::from(2)
        }
    }
}

fn run(args: &[String]) -> Result<(), String> {
    match args.first().map(String::as_str) {
        Some("presets") => {
            for p in presets::all() {
                println!("{:<26} {}", p.name, p.description);
            }
            Ok(())
        }
        Some("run") => run_config(&args[1..]),
        Some("abs-table") => {
            let rows = smclab::abs::table::abs_table();
            println!(
                "{}",
                serde_json::to_string_pretty(&rows).map_err(|e| e.to_string())?
            );
            Ok(())
        }
        Some("help") | Some("--help") | Some("-h") => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(USAGE.to_string()),
    }
}

fn load(source: &str) -> Result<Value, String> {
    if let Some(p) = presets::find(source) {
        return Ok(p.config.to_value());
    }
    if source.ends_with(".json") || std::path::Path::new(source).exists() {
        let text = std::fs::read_to_string(source).map_err(|e| format!("{source}: {e}"))?;
        return serde_json::from_str(&text).map_err(|e| format!("{source}: not valid JSON: {e}"));
    }
    Err(format!(
        "`{source}` is neither a preset (see `smclab presets`) nor a JSON file"
    ))
}

fn run_config(args: &[String]) -> Result<(), String> {
    let source = args.first().ok_or(USAGE)?;
    let mut value = load(source)?;
    let mut csv = None;
    let mut print_config = false;
    let mut i = 1;
    while i < args.len() {
        let flag = args[i].as_str();
        let mut operand = || {
            i += 1;
            args.get(i)
                .cloned()
                .ok_or_else(|| format!("{flag} needs a value"))
        };
        match flag {
            "--set" => {
                let kv = operand()?;
                let (path, text) = kv
                    .split_once('=')
                    .ok_or_else(|| format!("--set takes PATH=VALUE, got `{kv}`"))?;
                set_path(&mut value, path, parse_set_value(text)).map_err(err)?;
            }
            "--csv" => csv = Some(operand()?),
            "--every" => {
                let n = operand()?;
                let n: usize = n
                    .parse()
                    .map_err(|_| format!("--every must be a whole number >= 1, got `{n}`"))?;
                set_path(&mut value, "record_every", n.into()).map_err(err)?;
            }
            "--config" => print_config = true,
            other => return Err(format!("unknown option `{other}`\n{USAGE}")),
        }
        i += 1;
    }
    let config = LabConfig::from_value(value).map_err(err)?;
    if print_config {
        println!(
            "{}",
            serde_json::to_string_pretty(&config).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    let mut sim = LabRun::new(&config).map_err(err)?;
    sim.run();
    if let Some(path) = csv {
        let file = std::fs::File::create(&path).map_err(|e| format!("{path}: {e}"))?;
        sim.trace()
            .write_csv(std::io::BufWriter::new(file))
            .map_err(|e| format!("{path}: {e}"))?;
    }
    println!("{}", sim.summary());
    Ok(())
}

fn err(e: ConfigError) -> String {
    e.to_string()
}
