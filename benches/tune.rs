//! Evaluations per second of a tuning's costs on 1, 2 and all threads (a rayon pool over a
//! generation, as `smclab tune` runs them), and the scaling against linear. The costs are
//! short Example 1 runs (0.5 s of simulated time); medians of 5 generations of 16.

use std::time::Instant;

use rayon::prelude::*;
use smclab::tune::{builtin, Tuning};

const ROUNDS: usize = 5;
const INDIVIDUALS: usize = 16;

fn main() {
    let mut spec = builtin::find("tune-example1-gains").unwrap();
    spec.set.insert("t_end".into(), serde_json::json!(0.5));
    let tuning = Tuning::new(spec).unwrap();
    let pop: Vec<Vec<f64>> = (0..INDIVIDUALS)
        .map(|i| {
            let u = (i as f64 + 0.5) / INDIVIDUALS as f64;
            vec![u, 1.0 - u, 0.5]
        })
        .collect();
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut threads = vec![1, 2, cores];
    threads.dedup();
    threads.retain(|&t| t <= cores.max(2));
    let mut single = 0.0;
    for t in threads {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .unwrap();
        let mut rates: Vec<f64> = (0..ROUNDS)
            .map(|_| {
                let start = Instant::now();
                let costs: Vec<f64> =
                    pool.install(|| pop.par_iter().map(|x| tuning.cost(x)).collect());
                std::hint::black_box(costs);
                INDIVIDUALS as f64 / start.elapsed().as_secs_f64()
            })
            .collect();
        rates.sort_by(f64::total_cmp);
        let median = rates[ROUNDS / 2];
        if t == 1 {
            single = median;
        }
        println!(
            "tune evaluations ({t} thread{}): median {median:.1} /s; {:.2} x linear scaling (target 0.9)",
            if t == 1 { "" } else { "s" },
            median / (single * t as f64)
        );
    }
}
