//! Sliding-mode state estimation in the loop (issue 10, part 2): the controllers see only a
//! noisy, quantised position and get x' from Levant's differentiator or the sliding-mode
//! observer. The estimators' own properties are unit tests of src/tracking/estimation.rs.

mod common;

use common::{preset, run};
use serde_json::json;

#[test]
fn tracking_with_estimation_stays_within_twice_tracking_with_the_state() {
    for name in ["example1-estimated", "example2-estimated"] {
        let (sim, est) = run(&preset(name, &[]));
        let (_, truth) = run(&preset(name, &[("measurement.kind", json!("state"))]));
        let (a, b) = (
            est.max_abs_e_after_0_5s.unwrap(),
            truth.max_abs_e_after_0_5s.unwrap(),
        );
        assert!(
            a < 2.0 * b,
            "{name}: {a} with estimation against {b} with the state"
        );
        assert_eq!(truth.max_abs_estimation_error, None, "nothing estimated");
        let err = est.max_abs_estimation_error.unwrap();
        assert!(err < 1.5, "{name}: x' estimated within {err} rad/s");
        // The trace has the reading and the estimates; the reading is on the encoder's grid.
        let y = sim.trace().column_by_name("y").unwrap();
        assert!(y
            .iter()
            .all(|v| ((v / 1e-4).round() * 1e-4 - v).abs() < 1e-12));
        assert!(sim.trace().column_by_name("x_dot_hat").is_some());
    }
}

#[test]
fn without_noise_the_estimate_is_far_closer() {
    let (_, noisy) = run(&preset("example1-estimated", &[]));
    let (_, clean) = run(&preset(
        "example1-estimated",
        &[
            ("measurement.noise", json!(0.0)),
            ("measurement.resolution", json!(0.0)),
        ],
    ));
    let (n, c) = (
        noisy.max_abs_estimation_error.unwrap(),
        clean.max_abs_estimation_error.unwrap(),
    );
    assert!(c < n, "{c} clean against {n} noisy");
}

#[test]
fn the_observer_runs_in_the_loop_and_the_ideal_law_keeps_the_truth() {
    let (_, obs) = run(&preset(
        "example1-estimated",
        &[
            ("measurement.estimator", json!("observer")),
            ("measurement.gain", json!(200.0)),
        ],
    ));
    assert_eq!(obs.outcome, smclab::outcome::Outcome::Completed);
    assert!(obs.max_abs_estimation_error.is_some());
    let (_, ideal) = run(&preset(
        "example1-estimated",
        &[("controller.kind", json!("ideal"))],
    ));
    assert_eq!(
        ideal.max_abs_estimation_error, None,
        "the baseline sees the state"
    );
}

#[test]
fn measurement_fields_give_named_errors() {
    let bad: &[(&str, serde_json::Value, &str)] = &[
        (
            "measurement.period",
            json!(3e-5),
            "measurement.period must be a whole multiple of dt (0.00002), got 0.00003",
        ),
        (
            "measurement.noise",
            json!(-1.0),
            "measurement.noise must be >= 0, got -1",
        ),
        (
            "measurement.gain",
            json!(0.0),
            "measurement.gain must be > 0, got 0",
        ),
        (
            "measurement.estimator",
            json!("kalman"),
            "measurement.estimator is invalid: unknown variant",
        ),
    ];
    for (path, value, want) in bad {
        let mut v = smclab::shell::presets::find("example1-estimated")
            .unwrap()
            .config
            .to_value();
        smclab::shell::config::set_path(&mut v, path, value.clone()).unwrap();
        let e = smclab::LabConfig::from_value(v)
            .and_then(|c| c.validate())
            .unwrap_err();
        assert!(e.to_string().starts_with(want), "{path}: {e}");
    }
}

/// Issue 24, item 8: `max_abs_estimation_error` is the estimator's error at the sensor's
/// samples, the last one included, not the hold between them; rows recorded at every sample
/// show it exactly.
#[test]
fn the_estimation_error_is_measured_at_the_samples_the_last_one_included() {
    for estimator in ["differentiator", "observer"] {
        let mut c = preset(
            "example1-estimated",
            &[
                ("t_end", json!(1.0)),
                ("measurement.estimator", json!(estimator)),
                ("measurement.gain", json!(2000.0)),
            ],
        );
        let every = (c.measurement.period / c.dt).round() as usize;
        c.record_every = every;
        let (sim, s) = run(&c);
        let tr = sim.trace();
        let col = |n: &str| tr.column_by_name(n).unwrap();
        let (t, x_dot, x_dot_hat) = (col("t"), col("x_dot"), col("x_dot_hat"));
        let settle = c.measurement.settle_time;
        let at_samples = t
            .iter()
            .zip(x_dot.iter().zip(x_dot_hat))
            .filter(|(t, _)| **t >= settle - 1e-12)
            .map(|(_, (x, xh))| (xh - x).abs())
            .fold(0.0, f64::max);
        let last = (x_dot_hat.last().unwrap() - x_dot.last().unwrap()).abs();
        let reported = s.max_abs_estimation_error.unwrap();
        assert!(
            (reported - at_samples).abs() <= 1e-12 * at_samples,
            "{estimator}: reported {reported}, at the samples {at_samples}"
        );
        assert!(last <= reported, "{estimator}: the last row counts");
    }
}

/// Issue 24, item 8: under position measurement the trace's `sigma` is the law's `sigma_hat`
/// (of the estimate) and `sigma_true` is of the state, which the theorems bound:
/// `sigma_hat - sigma = (x_hat' - x') + s_1 (x_hat - x)` in every row.
#[test]
fn the_trace_has_the_true_sigma_beside_the_estimated_one() {
    let c = preset("example1-estimated", &[("t_end", json!(1.0))]);
    let s1 = c.controller.s[0];
    let (sim, _) = run(&c);
    let tr = sim.trace();
    let col = |n: &str| tr.column_by_name(n).unwrap();
    let (sigma, truth) = (col("sigma"), col("sigma_true"));
    let (x, x_hat, x_dot, x_dot_hat) = (col("x"), col("x_hat"), col("x_dot"), col("x_dot_hat"));
    let mut apart: f64 = 0.0;
    for i in 0..sigma.len() {
        let want = (x_dot_hat[i] - x_dot[i]) + s1 * (x_hat[i] - x[i]);
        let got = sigma[i] - truth[i];
        assert!(
            (got - want).abs() <= 1e-9 * (1.0 + sigma[i].abs()),
            "row {i}: sigma_hat - sigma {got}, from the estimates {want}"
        );
        apart = apart.max(got.abs());
    }
    assert!(apart > 0.0, "the estimate is not the state");
    let (truth_run, _) = run(&preset("example1", &[("t_end", json!(1.0))]));
    assert!(
        truth_run.trace().column_by_name("sigma_true").is_none(),
        "with the state measured sigma is the true sigma"
    );
}
