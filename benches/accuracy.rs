//! Wall time to a given accuracy, fixed step against error control (issue 14): Example 2 (and
//! Example 1) run by RK4 at the largest of `dt / 8, dt / 4, ..., dt, 2 dt, ...` and by Dormand-Prince 5(4) at
//! the loosest of `rtol = 1e-4, 1e-5, ...` whose tracking error `e(t)` at the trace rows is
//! within the accuracy of a reference run's (RK4 at `dt / 10`): `max_k |e(t_k) - e_ref(t_k)|`
//! over `max_k |e_ref(t_k)|`. Prints, per accuracy, the
//! setting found, its steps and the median wall time of several runs, and their ratio.
//! `cargo bench --bench accuracy`.

use std::time::Instant;

use serde_json::json;
use smclab::shell::config::{set_path, LabConfig};
use smclab::tracking::{TrackingConfig, TrackingSim, TrackingSummary};

const RUNS: usize = 5;

fn config(preset: &str, edits: &[(&str, serde_json::Value)]) -> TrackingConfig {
    let mut v = smclab::shell::presets::find(preset)
        .unwrap()
        .config
        .to_value();
    for (path, value) in edits {
        set_path(&mut v, path, value.clone()).unwrap();
    }
    let LabConfig::Tracking(c) = LabConfig::from_value(v).unwrap() else {
        unreachable!("{preset} is a tracking preset")
    };
    c
}

/// The run's summary and its `e` column.
fn run(c: &TrackingConfig) -> (TrackingSummary, Vec<f64>) {
    let mut sim = TrackingSim::new(c).unwrap();
    sim.run();
    let e = sim.trace().column_by_name("e").unwrap().to_vec();
    (sim.summary(), e)
}

/// The largest difference of `e` at the rows from the reference's, over its peak.
fn error(run: &(TrackingSummary, Vec<f64>), reference: &[f64]) -> f64 {
    let (s, e) = run;
    if s.outcome != smclab::outcome::Outcome::Completed || e.len() != reference.len() {
        return f64::INFINITY;
    }
    let peak = reference.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let diff = e
        .iter()
        .zip(reference)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    diff / peak
}

/// The median wall time of `config`'s run, s.
fn time(c: &TrackingConfig) -> f64 {
    let mut t: Vec<f64> = (0..RUNS)
        .map(|_| {
            let start = Instant::now();
            std::hint::black_box(run(c).0.max_abs_e);
            start.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn main() {
    for preset in ["example2", "example1"] {
        let base = config(preset, &[]);
        let (dt, every) = (base.dt, base.record_every);
        let (_, reference) = run(&config(
            preset,
            &[
                ("dt", json!(dt / 10.0)),
                ("record_every", json!(every * 10)),
            ],
        ));
        for accuracy in [1e-3, 1e-5, 1e-7] {
            // The fixed step: doubled while the run stays within the accuracy (rows at the
            // same times, so the rms is over the same instants).
            // From dt / 8 up, the largest step that passes.
            let mut fixed = None;
            for k in -3i32..8 {
                let f = 2f64.powi(k);
                let rows = every as f64 / f;
                if rows.fract() != 0.0 || rows < 1.0 {
                    break;
                }
                let c = config(
                    preset,
                    &[
                        ("dt", json!(dt * f)),
                        ("record_every", json!(rows as usize)),
                    ],
                );
                let s = run(&c);
                if error(&s, &reference) > accuracy {
                    if fixed.is_some() {
                        break;
                    }
                    continue;
                }
                fixed = Some((c, s, dt * f));
            }
            let mut adaptive = None;
            for rtol in [1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10] {
                let c = config(
                    preset,
                    &[
                        ("integrator.method", json!("dormand_prince")),
                        ("integrator.rtol", json!(rtol)),
                        ("integrator.atol", json!(rtol * 1e-2)),
                    ],
                );
                let s = run(&c);
                if error(&s, &reference) <= accuracy {
                    adaptive = Some((c, s, rtol));
                    break;
                }
            }
            match (fixed, adaptive) {
                (Some((fc, (fs, _), h)), Some((ac, (as_, _), rtol))) => {
                    let (tf, ta) = (time(&fc), time(&ac));
                    println!(
                        "{preset} to {accuracy:e} of RK4 at dt/10: RK4 dt = {h:e} s, {} steps, \
                         {:.1} ms; Dormand-Prince rtol = {rtol:e}, {} steps ({} rejected), \
                         {:.1} ms; {:.1} x faster (medians of {RUNS})",
                        fs.steps,
                        tf * 1e3,
                        as_.steps,
                        as_.rejected_steps,
                        ta * 1e3,
                        tf / ta
                    );
                }
                (f, a) => println!(
                    "{preset} to {accuracy:e}: no setting found (fixed {}, adaptive {})",
                    f.is_some(),
                    a.is_some()
                ),
            }
        }
    }
}
