//! Closed-loop RK4 steps per second for Example 2 (controller II with the random disturbance),
//! native. Prints the median of several full runs and the ratio to the target.
//! `cargo bench` runs it; the wasm figure comes from `npm run bench`.

use std::time::Instant;

use smclab::shell::config::LabConfig;
use smclab::tracking::TrackingSim;

/// Runs per measurement; `SMCLAB_BENCH_RUNS` overrides it (1 for an instruction count).
const RUNS: usize = 9;
const TARGET: f64 = 4.0e6;

fn main() {
    let LabConfig::Tracking(config) = smclab::shell::presets::find("example2").unwrap().config
    else {
        unreachable!("example2 is a tracking preset")
    };
    let runs = std::env::var("SMCLAB_BENCH_RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|&n: &usize| n > 0)
        .unwrap_or(RUNS);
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
    let median = rates[runs / 2];
    println!(
        "example2 native: median {:.3} M steps/s over {runs} runs of 500000 steps \
         (min {:.3}, max {:.3}); {:.2} x the 4 M steps/s target",
        median / 1e6,
        rates[0] / 1e6,
        rates[runs - 1] / 1e6,
        median / TARGET
    );
}
