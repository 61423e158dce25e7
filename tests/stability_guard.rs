//! The stability guard of the fixed-step RK4 (issue 27, item 4): the tracking loop's one stiff
//! mode is real, `-lambda` with `lambda = mu + k_s` (controller I) or `g (mu / g_lower + k_s)`
//! (controller II); a step with `lambda dt` past RK4's real-axis limit 2.785 stops the run
//! with `step_past_stability_limit`, and the CLI exits 3. Before the guard, Example 2 with its
//! epsilons at a quarter reported "completed" with a spurious Theorem 2 violation and 45 times
//! the control energy.

mod common;

use std::process::Command;

use serde_json::{json, Value};
use smclab::outcome::Outcome;
use smclab::tracking::simulation::RK4_REAL_LIMIT;
use smclab::tracking::TrackingSim;

const QUARTER: [(&str, f64); 4] = [
    ("controller.eps1", 12.5),
    ("controller.eps2", 25.0),
    ("controller.eps3", 12.5),
    ("controller.eps4", 12.5),
];

fn quarter(dt: f64, t_end: f64) -> Vec<(&'static str, Value)> {
    let mut edits: Vec<(&str, Value)> = QUARTER.iter().map(|(p, v)| (*p, json!(v))).collect();
    edits.push(("dt", json!(dt)));
    edits.push(("t_end", json!(t_end)));
    edits.push(("integrator.method", json!("rk4")));
    edits
}

/// RK4's amplification on `y' = lambda y`: `R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24`.
fn rk4_amplification(z: f64) -> f64 {
    1.0 + z + z * z / 2.0 + z.powi(3) / 6.0 + z.powi(4) / 24.0
}

#[test]
fn the_limit_is_where_rk4_stops_damping_a_real_mode() {
    assert!((rk4_amplification(-RK4_REAL_LIMIT).abs() - 1.0).abs() < 1e-12);
    assert!(rk4_amplification(-RK4_REAL_LIMIT + 0.01).abs() < 1.0);
    assert!(rk4_amplification(-RK4_REAL_LIMIT - 0.01).abs() > 1.0);
}

#[test]
fn the_ideal_law_stops_just_past_mu_dt_at_the_limit_and_runs_just_inside() {
    // sigma' = -mu sigma exactly (19): the mode is mu and nothing else.
    let dt = 2e-5;
    for (factor, stops) in [(0.99, false), (1.01, true)] {
        let mu = factor * RK4_REAL_LIMIT / dt;
        let config = common::preset(
            "example1",
            &[
                ("integrator.method", json!("rk4")),
                ("controller.kind", json!("ideal")),
                ("controller.mu", json!(mu)),
                ("t_end", json!(0.05)),
                ("plant.x0", json!([0.2, 0.0])),
            ],
        );
        let mut sim = TrackingSim::new(&config).unwrap();
        sim.run();
        let s = sim.summary();
        match sim.outcome() {
            Outcome::StepPastStabilityLimit {
                at_s,
                lambda_dt,
                limit,
                dt_max,
                ..
            } => {
                assert!(stops, "mu dt = {factor} x the limit stopped");
                assert_eq!(at_s, 0.0);
                assert!((lambda_dt - factor * RK4_REAL_LIMIT).abs() < 1e-9);
                assert_eq!(limit, RK4_REAL_LIMIT);
                assert!((dt_max - dt / factor).abs() < 1e-15);
                assert_eq!(
                    s.diverged_at_s, None,
                    "a step past the limit is not a divergence"
                );
            }
            Outcome::Completed => {
                assert!(!stops, "mu dt = {factor} x the limit did not stop");
                let m = s.max_lambda_dt.unwrap();
                assert!((m - factor * RK4_REAL_LIMIT).abs() < 1e-9, "{m}");
            }
            other => panic!("{other:?}"),
        }
    }
}

#[test]
fn example2_with_the_epsilons_at_a_quarter_stops_by_name_and_a_quarter_of_the_step_completes() {
    let mut sim = TrackingSim::new(&common::preset("example2", &quarter(2e-5, 10.0))).unwrap();
    sim.run();
    let Outcome::StepPastStabilityLimit {
        at_s,
        lambda_dt,
        method,
        ..
    } = sim.outcome()
    else {
        panic!("{:?}", sim.outcome());
    };
    assert_eq!(method, "rk4");
    assert!(lambda_dt > RK4_REAL_LIMIT);
    assert!(at_s > 0.0 && at_s < 10.0, "{at_s}");
    // With dt = 5e-6 the same design runs to its end inside the limit, keeping (49).
    let mut sim = TrackingSim::new(&common::preset("example2", &quarter(5e-6, 4.0))).unwrap();
    sim.run();
    let s = sim.summary();
    assert_eq!(sim.outcome(), Outcome::Completed);
    assert!(s.max_lambda_dt.unwrap() < RK4_REAL_LIMIT);
    assert_eq!(s.envelope_violations, Some(0));
    // The linearly implicit method takes the stiff mode in its stride: at the lab's
    // tolerances the same answer (energy 4.37999 against 4.38000) in a fortieth of the steps
    // of RK4 at 5e-6 (18,039 against 800,000).
    let mut edits = quarter(2e-5, 4.0);
    edits.push(("integrator.method", json!("rosenbrock")));
    let mut ros = TrackingSim::new(&common::preset("example2", &edits)).unwrap();
    ros.run();
    let r = ros.summary();
    assert_eq!(ros.outcome(), Outcome::Completed);
    assert_eq!(r.envelope_violations, Some(0));
    assert!(
        r.steps * 40 < s.steps,
        "{} steps against {}",
        r.steps,
        s.steps
    );
    assert!((r.control_energy - s.control_energy).abs() < 1e-3 * s.control_energy);
    let (re, se) = (
        r.max_abs_e_after_0_5s.unwrap(),
        s.max_abs_e_after_0_5s.unwrap(),
    );
    assert!((re - se).abs() < 1e-3 * se, "{re} against {se}");
}

#[test]
fn every_tracking_preset_stays_inside_the_limit() {
    for p in smclab::shell::presets::all() {
        let smclab::LabConfig::Tracking(mut c) = p.config else {
            continue;
        };
        c.t_end = c.t_end.min(2.0);
        // Each preset's fixed step, as the report runs it (the default is ROS34PW2).
        c.integrator.method = smclab::integrator::Method::Rk4;
        let mut sim = TrackingSim::new(&c).unwrap();
        sim.run();
        assert!(
            !matches!(sim.outcome(), Outcome::StepPastStabilityLimit { .. }),
            "{}: {:?}",
            p.name,
            sim.outcome()
        );
        if let Some(m) = sim.summary().max_lambda_dt {
            assert!(m < 0.5 * RK4_REAL_LIMIT, "{}: |lambda| dt = {m}", p.name);
        }
    }
}

#[test]
fn the_cli_exits_3_and_the_sweep_names_the_factor() {
    let bin = env!("CARGO_BIN_EXE_smclab");
    let mut run = Command::new(bin);
    run.args([
        "run",
        "example2",
        "--set",
        "t_end=4",
        "--set",
        "integrator.method=rk4",
    ]);
    for (p, v) in QUARTER {
        run.args(["--set", &format!("{p}={v}")]);
    }
    let out = run.output().unwrap();
    assert_eq!(out.status.code(), Some(3));
    let summary: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(summary["outcome"]["status"], "step_past_stability_limit");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("past rk4's stability limit on the sigma mode"),
        "{err}"
    );
    let out = Command::new(bin)
        .args([
            "sweep",
            "example2",
            "--scale",
            "controller.eps1,controller.eps2,controller.eps3,controller.eps4",
            "--factors",
            "0.25,1",
            "--set",
            "t_end=4",
            "--set",
            "integrator.method=rk4",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(3));
    let rows: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        rows[0]["summary"]["outcome"]["status"],
        "step_past_stability_limit"
    );
    assert_eq!(rows[1]["summary"]["outcome"]["status"], "completed");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("factor 0.25"), "{err}");
    assert!(!err.contains("factor 1:"), "{err}");
}
