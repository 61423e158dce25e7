//! Evaluations per second of a tuning's costs on 1, 2 and all threads (a rayon pool over a
//! generation, as `smclab tune` runs them), and the scaling against linear. The costs are
//! short Example 1 runs (0.5 s of simulated time); medians of 5 generations of 16.
//!
//! Then cost against evaluations for each method (issue 24): the best cost after 10, 25, 50
//! and 100 % of the budget of `tune-sphere-4d` (4,040 evaluations) and `tune-rosenbrock-4d`
//! (40,100), median and range over seeds 1 to 5, against scipy's differential evolution at
//! the same budgets (its medians: 1.7e-19 and 0).

use std::time::Instant;

use rayon::prelude::*;
use smclab::tune::{builtin, Method, Tuning};

const ROUNDS: usize = 5;
const INDIVIDUALS: usize = 16;

/// The best cost after each share of the budget, median (min - max) over seeds 1 to 5.
fn cost_against_evaluations() {
    let methods = [
        ("ga", Method::Ga),
        ("random", Method::Random),
        ("differential_evolution", Method::DifferentialEvolution),
        ("cma_es", Method::CmaEs),
    ];
    for name in ["tune-sphere-4d", "tune-rosenbrock-4d"] {
        for (label, method) in methods {
            let runs: Vec<(Vec<(usize, f64)>, f64)> = (1..=5)
                .map(|seed| {
                    let mut spec = builtin::find(name).unwrap();
                    spec.method = method;
                    spec.seed = seed;
                    let tuning = Tuning::new(spec).unwrap();
                    let start = Instant::now();
                    let r = tuning.run(|pop| pop.iter().map(|x| tuning.cost(x)).collect(), |_| {});
                    let secs = start.elapsed().as_secs_f64();
                    (
                        r.history.iter().map(|g| (g.evaluations, g.best)).collect(),
                        secs,
                    )
                })
                .collect();
            let budget = runs[0].0.last().map_or(0, |g| g.0);
            let at = |share: f64| -> String {
                let mut best: Vec<f64> = runs
                    .iter()
                    .map(|(h, _)| {
                        let limit = (share * budget as f64).round() as usize;
                        h.iter()
                            .filter(|g| g.0 <= limit)
                            .map(|g| g.1)
                            .fold(f64::INFINITY, f64::min)
                    })
                    .collect();
                best.sort_by(f64::total_cmp);
                format!("{:.2e} ({:.1e}-{:.1e})", best[2], best[0], best[4])
            };
            let mut secs: Vec<f64> = runs.iter().map(|r| r.1).collect();
            secs.sort_by(f64::total_cmp);
            println!(
                "{name} {label:<22} best at 10 % {} | 25 % {} | 50 % {} | 100 % of {budget} evaluations {} | median {:.1} ms",
                at(0.1),
                at(0.25),
                at(0.5),
                at(1.0),
                secs[2] * 1e3
            );
        }
    }
}

fn main() {
    cost_against_evaluations();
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
