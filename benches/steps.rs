//! Closed-loop RK4 steps per second, native: Example 2 (controller II with the random
//! disturbance) on the fuzzy system, and the same run on a 12-unit RBF network and on the
//! self-organising network. Prints the median of several full runs, the fuzzy figure's ratio
//! to its target and each network's ratio to the fuzzy figure. `cargo bench` runs it; the
//! wasm figures come from `npm run bench`. The presets run in turn within each round, so each
//! network's ratio is also taken round by round (the median of those ratios), which a drift of
//! the machine's speed does not move. `SMCLAB_BENCH_ONLY=<preset>` runs that one alone
//! (for an instruction count with `SMCLAB_BENCH_RUNS=1`), `SMCLAB_BENCH_ONLY=c-loop` the
//! comparison with the C loop alone.
//!
//! Example 2 is also run beside a hand-written C loop of the same closed loop
//! (`benches/c_loop/example2.c`, issue 27's item 7: at least 0.95 of its speed), round by
//! round, after checking that both give the same summary.

use std::time::Instant;

#[path = "c_loop/mod.rs"]
mod c_loop;

use smclab::shell::config::LabConfig;
use smclab::tracking::{TrackingConfig, TrackingSim};

/// Runs per measurement; `SMCLAB_BENCH_RUNS` overrides it (1 for an instruction count).
const RUNS: usize = 9;
const TARGET: f64 = 4.0e6;
/// The networks' target: at least half the fuzzy speed.
const NETWORK_TARGET: f64 = 0.5;

/// Steps per second of one full run of `config`.
fn rate(config: &TrackingConfig) -> f64 {
    let mut sim = TrackingSim::new(config).unwrap();
    let start = Instant::now();
    sim.run();
    let secs = start.elapsed().as_secs_f64();
    std::hint::black_box(sim.summary().max_abs_e);
    sim.summary().steps as f64 / secs
}

/// The preset under fixed-step RK4 (the lab's default is the error-controlled ROS34PW2,
/// whose steps are not these).
fn config(preset: &str) -> TrackingConfig {
    let LabConfig::Tracking(mut config) = smclab::shell::presets::find(preset).unwrap().config
    else {
        unreachable!("{preset} is a tracking preset")
    };
    config.integrator.method = smclab::integrator::Method::Rk4;
    config
}

fn median(v: &[f64]) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// `runs` rounds in which each preset runs once, in turn: the rates of each, round by round.
fn measure(presets: &[&str], runs: usize) -> Vec<Vec<f64>> {
    let configs: Vec<TrackingConfig> = presets.iter().map(|p| config(p)).collect();
    let mut rates = vec![Vec::with_capacity(runs); presets.len()];
    for _ in 0..runs {
        for (r, c) in rates.iter_mut().zip(&configs) {
            r.push(rate(c));
        }
    }
    rates
}

fn range(v: &[f64]) -> String {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(0.0, f64::max);
    format!(
        "median {:.3} M steps/s (min {:.3}, max {:.3})",
        median(v) / 1e6,
        lo / 1e6,
        hi / 1e6
    )
}

/// Median steps per second of an ABS preset with ideal sensing and with realistic sensors,
/// run in turn.
fn abs_rates(runs: usize) -> [Vec<f64>; 2] {
    let config = |name: &str| {
        let LabConfig::Abs(c) = smclab::shell::presets::find(name).unwrap().config else {
            unreachable!("{name} is an ABS preset")
        };
        c
    };
    let configs = [config("abs-dry-smc-ideal"), config("abs-dry-smc")];
    let mut rates = [Vec::new(), Vec::new()];
    for _ in 0..runs {
        for (r, c) in rates.iter_mut().zip(&configs) {
            let mut sim = smclab::abs::AbsSim::new(c).unwrap();
            let start = Instant::now();
            sim.run();
            let secs = start.elapsed().as_secs_f64();
            std::hint::black_box(sim.summary().distance_m);
            r.push(sim.summary().steps as f64 / secs);
        }
    }
    rates
}

/// Example 2 under RK4 beside the C loop, `runs` rounds: the lab's and the C loop's
/// milliseconds, round by round.
fn against_c(runs: usize) -> Result<[Vec<f64>; 2], String> {
    let exe = c_loop::build()?;
    let config = config("example2");
    let (mut lab, mut c) = (Vec::new(), Vec::new());
    for _ in 0..runs {
        let mut sim = TrackingSim::new(&config).unwrap();
        let start = Instant::now();
        sim.run();
        lab.push(start.elapsed().as_secs_f64() * 1e3);
        let (ms, summary) = c_loop::run(&exe, config.record_every);
        c_loop::check(&summary, &serde_json::to_value(sim.summary()).unwrap())?;
        c.push(ms);
    }
    let _ = std::fs::remove_file(exe);
    Ok([lab, c])
}

fn print_against_c(runs: usize) {
    match against_c(runs) {
        Ok([lab, c]) => {
            let ratios: Vec<f64> = c.iter().zip(&lab).map(|(c, l)| c / l).collect();
            println!(
                "example2 native against the hand-written C loop: lab {:.1} ms, C {:.1} ms \
                 (medians); the lab at {:.2} x the C loop's speed round by round (range {:.2} \
                 to {:.2}; target at least 0.95)",
                median(&lab),
                median(&c),
                median(&ratios),
                ratios.iter().copied().fold(f64::INFINITY, f64::min),
                ratios.iter().copied().fold(0.0, f64::max),
            );
        }
        Err(why) => println!("example2 against the C loop: not measured ({why})"),
    }
}

fn main() {
    let runs = std::env::var("SMCLAB_BENCH_RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|&n: &usize| n > 0)
        .unwrap_or(RUNS);
    if let Ok(only) = std::env::var("SMCLAB_BENCH_ONLY") {
        if only == "c-loop" {
            print_against_c(runs);
            return;
        }
        let rates = measure(&[&only], runs);
        println!("{only} native: {}", range(&rates[0]));
        return;
    }
    let names = ["example2", "example2-rbf", "example2-self-organising"];
    let rates = measure(&names, runs);
    let fuzzy = median(&rates[0]);
    println!(
        "example2 native: {} over {runs} runs of 500000 steps; {:.2} x the 4 M steps/s target",
        range(&rates[0]),
        fuzzy / TARGET
    );
    for (name, r) in names.iter().zip(&rates).skip(1) {
        let ratios: Vec<f64> = r.iter().zip(&rates[0]).map(|(a, b)| a / b).collect();
        println!(
            "{name} native: {}; {:.2} x the fuzzy figure, {:.2} x round by round (target \
             {NETWORK_TARGET})",
            range(r),
            median(r) / fuzzy,
            median(&ratios)
        );
    }
    print_against_c(runs);
    let [ideal, sensed] = abs_rates(runs);
    println!(
        "abs-dry-smc-ideal native (ideal sensors): {}",
        range(&ideal)
    );
    println!(
        "abs-dry-smc native (realistic sensors): {}; {:.2} x the ideal figure (target: \
         at least 2/3)",
        range(&sensed),
        median(&sensed) / median(&ideal)
    );
}
