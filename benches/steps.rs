//! Closed-loop RK4 steps per second, native: Example 2 (controller II with the random
//! disturbance) on the fuzzy system, and the same run on a 12-unit RBF network and on the
//! self-organising network. Prints the median of several full runs, the fuzzy figure's ratio
//! to its target and each network's ratio to the fuzzy figure. `cargo bench` runs it; the
//! wasm figures come from `npm run bench`. `SMCLAB_BENCH_ONLY=<preset>` runs that one alone
//! (for an instruction count with `SMCLAB_BENCH_RUNS=1`).

use std::time::Instant;

use smclab::shell::config::LabConfig;
use smclab::tracking::TrackingSim;

/// Runs per measurement; `SMCLAB_BENCH_RUNS` overrides it (1 for an instruction count).
const RUNS: usize = 9;
const TARGET: f64 = 4.0e6;
/// The networks' target: at least half the fuzzy speed.
const NETWORK_TARGET: f64 = 0.5;

/// Median steps per second of `runs` full runs of `preset`, with the lowest and highest.
fn measure(preset: &str, runs: usize) -> [f64; 3] {
    let LabConfig::Tracking(config) = smclab::shell::presets::find(preset).unwrap().config else {
        unreachable!("{preset} is a tracking preset")
    };
    let mut rates = Vec::with_capacity(runs);
    for _ in 0..runs {
        let mut sim = TrackingSim::new(&config).unwrap();
        let start = Instant::now();
        sim.run();
        let secs = start.elapsed().as_secs_f64();
        let steps = sim.summary().steps as f64;
        std::hint::black_box(sim.summary().max_abs_e);
        rates.push(steps / secs);
    }
    rates.sort_by(f64::total_cmp);
    [rates[runs / 2], rates[0], rates[runs - 1]]
}

fn main() {
    let runs = std::env::var("SMCLAB_BENCH_RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|&n: &usize| n > 0)
        .unwrap_or(RUNS);
    if let Ok(only) = std::env::var("SMCLAB_BENCH_ONLY") {
        let [median, lo, hi] = measure(&only, runs);
        println!(
            "{only} native: median {:.3} M steps/s (min {:.3}, max {:.3})",
            median / 1e6,
            lo / 1e6,
            hi / 1e6
        );
        return;
    }
    let [fuzzy, lo, hi] = measure("example2", runs);
    println!(
        "example2 native: median {:.3} M steps/s over {runs} runs of 500000 steps \
         (min {:.3}, max {:.3}); {:.2} x the 4 M steps/s target",
        fuzzy / 1e6,
        lo / 1e6,
        hi / 1e6,
        fuzzy / TARGET
    );
    for preset in ["example2-rbf", "example2-self-organising"] {
        let [median, lo, hi] = measure(preset, runs);
        println!(
            "{preset} native: median {:.3} M steps/s (min {:.3}, max {:.3}); {:.2} x the fuzzy \
             figure (target {NETWORK_TARGET})",
            median / 1e6,
            lo / 1e6,
            hi / 1e6,
            median / fuzzy
        );
    }
}
