//! Closed-loop RK4 steps per second, native: Example 2 (controller II with the random
//! disturbance) on the fuzzy system, and the same run on a 12-unit RBF network and on the
//! self-organising network. Prints the median of several full runs, the fuzzy figure's ratio
//! to its target and each network's ratio to the fuzzy figure. `cargo bench` runs it; the
//! wasm figures come from `npm run bench`. The presets run in turn within each round, so each
//! network's ratio is also taken round by round (the median of those ratios), which a drift of
//! the machine's speed does not move. `SMCLAB_BENCH_ONLY=<preset>` runs that one alone
//! (for an instruction count with `SMCLAB_BENCH_RUNS=1`).

use std::time::Instant;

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

fn config(preset: &str) -> TrackingConfig {
    let LabConfig::Tracking(config) = smclab::shell::presets::find(preset).unwrap().config else {
        unreachable!("{preset} is a tracking preset")
    };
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

fn main() {
    let runs = std::env::var("SMCLAB_BENCH_RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|&n: &usize| n > 0)
        .unwrap_or(RUNS);
    if let Ok(only) = std::env::var("SMCLAB_BENCH_ONLY") {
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
