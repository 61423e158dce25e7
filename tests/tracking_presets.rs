//! The report's claims for each tracking preset (section 4.4), checked on full runs.

mod common;

use common::{preset, run};
use serde_json::json;
use smclab::fuzzy::FuzzyConfig;

#[test]
fn example1_tracks_within_a_milliradian_inside_the_envelope() {
    let (_, s) = run(&preset("example1", &[]));
    assert_eq!(s.diverged_at_s, None);
    assert_eq!(s.sim_time_s, 10.0, "it runs to its end");
    assert!(
        s.max_abs_e_after_0_5s.unwrap() < 1e-3,
        "{:?}",
        s.max_abs_e_after_0_5s
    );
    assert_eq!(s.envelope_violations, Some(0));
    assert!(s.envelope_min_margin.unwrap() > 0.0);
    // Adaptation did something, and within its bounds.
    let theta = s.theta_f_final.unwrap();
    assert!(theta.iter().any(|t| t.abs() > 1.0));
    assert!(theta.iter().all(|t| t.abs() <= 200.0));
}

/// Checks every recorded sample of a controller II run: bounds, and theta_g^T xi > 0.
fn check_controller_two_samples(
    sim: &smclab::tracking::TrackingSim,
    fuzzy: &FuzzyConfig,
    bf: [f64; 2],
    bg: [f64; 2],
) {
    let tr = sim.trace();
    let mut fs = fuzzy.build("fuzzy", 2).unwrap();
    let mut xi = fs.regressor();
    let m = fs.rules();
    let cols: Vec<&[f64]> = (1..=m)
        .map(|i| tr.column_by_name(&format!("theta_g{i}")).unwrap())
        .collect();
    let fcols: Vec<&[f64]> = (1..=m)
        .map(|i| tr.column_by_name(&format!("theta_f{i}")).unwrap())
        .collect();
    let (x, xd) = (
        tr.column_by_name("x").unwrap(),
        tr.column_by_name("x_dot").unwrap(),
    );
    assert!(tr.len() > 1000);
    for k in 0..tr.len() {
        let theta_g: Vec<f64> = cols.iter().map(|c| c[k]).collect();
        assert!(
            theta_g.iter().all(|t| *t >= bg[0] && *t <= bg[1]),
            "row {k}"
        );
        assert!(
            fcols.iter().all(|c| c[k] >= bf[0] && c[k] <= bf[1]),
            "row {k}"
        );
        fs.evaluate(&[x[k], xd[k]], &mut xi).unwrap();
        assert!(xi.dot(&theta_g) > 0.0, "theta_g^T xi <= 0 at row {k}");
    }
}

#[test]
fn example2_tracks_under_disturbance_with_bounded_parameters() {
    let cfg = preset("example2", &[]);
    let (sim, s) = run(&cfg);
    assert_eq!(s.diverged_at_s, None);
    assert!(
        s.max_abs_e_after_0_5s.unwrap() < 5e-3,
        "{:?}",
        s.max_abs_e_after_0_5s
    );
    assert_eq!(s.envelope_violations, Some(0));
    // The disturbance really is on and reaches its bound's order.
    let eta = sim.trace().column_by_name("eta").unwrap();
    assert!(eta.iter().any(|v| v.abs() > 50.0));
    assert!(eta.iter().all(|v| v.abs() <= 100.0));
    check_controller_two_samples(&sim, &cfg.fuzzy, [-200.0, 200.0], [50.0, 150.0]);
}

#[test]
fn pendulum_tracks_the_sine_with_unknown_state_dependent_g() {
    let cfg = preset("pendulum", &[]);
    let (sim, s) = run(&cfg);
    assert_eq!(s.diverged_at_s, None);
    // Starts 3 degrees off; within 2 mrad of (pi/30) sin t after half a second.
    assert!(s.max_abs_e > 0.05);
    assert!(
        s.max_abs_e_after_0_5s.unwrap() < 2e-3,
        "{:?}",
        s.max_abs_e_after_0_5s
    );
    assert_eq!(s.envelope_violations, Some(0));
    check_controller_two_samples(&sim, &cfg.fuzzy, [-20.0, 20.0], [1.0, 2.0]);
}

#[test]
fn halving_dt_changes_max_error_by_under_five_percent() {
    for name in ["example1", "example2"] {
        let (_, a) = run(&preset(name, &[]));
        let (_, b) = run(&preset(
            name,
            &[("dt", json!(1e-5)), ("record_every", json!(100))],
        ));
        let rel = (a.max_abs_e - b.max_abs_e).abs() / b.max_abs_e;
        assert!(
            rel < 0.05,
            "{name}: {} vs {} ({rel})",
            a.max_abs_e,
            b.max_abs_e
        );
    }
}

#[test]
fn ideal_law_with_true_f_and_g_tracks_to_a_tenth_of_a_milliradian() {
    let (_, s) = run(&preset("example1", &[("controller.kind", json!("ideal"))]));
    assert_eq!(s.diverged_at_s, None);
    assert!(s.max_abs_e < 1e-4, "{}", s.max_abs_e);
    assert_eq!(s.theta_f_final, None);
}

#[test]
fn sampling_the_continuous_design_at_2ms_breaks_it() {
    let (_, cont) = run(&preset("example1", &[]));
    let (_, samp) = run(&preset(
        "example1",
        &[
            ("controller.mode", json!("sampled")),
            ("controller.ts", json!(2e-3)),
        ],
    ));
    let broken = samp.diverged_at_s.is_some() || samp.max_abs_e > 20.0 * cont.max_abs_e;
    assert!(broken, "sampled: {samp:?}");
}

#[test]
fn sampling_fast_enough_keeps_tracking() {
    // Ts = 2e-5 s (every step) is the continuous design up to the hold within a step.
    let (_, s) = run(&preset(
        "example1",
        &[
            ("controller.mode", json!("sampled")),
            ("controller.ts", json!(2e-5)),
        ],
    ));
    assert_eq!(s.diverged_at_s, None);
    assert!(
        s.max_abs_e_after_0_5s.unwrap() < 2e-3,
        "{:?}",
        s.max_abs_e_after_0_5s
    );
}

#[test]
fn actuator_limit_below_the_model_inverse_peak_degrades_tracking() {
    // docs/references.md: the model-inverse control peaks near |u| = 12.4 on a jump of 3.
    let (_, free) = run(&preset(
        "example1",
        &[("reference.levels", json!([1.5, -1.5]))],
    ));
    let (_, limited) = run(&preset(
        "example1",
        &[
            ("reference.levels", json!([1.5, -1.5])),
            ("controller.u_max", json!(6.0)),
        ],
    ));
    assert!(limited.max_abs_u <= 6.0 + 1e-12);
    assert!(limited.max_abs_e > 10.0 * free.max_abs_e);
}

#[test]
fn given_levels_drive_the_reference() {
    let (sim, _) = run(&preset(
        "example1",
        &[
            ("reference.levels", json!([1.0, -1.0, 0.5])),
            ("t_end", json!(1.5)),
        ],
    ));
    let tr = sim.trace();
    let (t, xd) = (
        tr.column_by_name("t").unwrap(),
        tr.column_by_name("x_d").unwrap(),
    );
    let at = |time: f64| xd[t.iter().position(|v| *v >= time).unwrap()];
    // 400/(s^2+40s+400) settles to within 0.1 % of the level in 0.45 s.
    assert!((at(0.45) - 1.0).abs() < 2e-3);
    assert!((at(0.95) + 1.0).abs() < 5e-3);
    assert!((at(1.45) - 0.5).abs() < 5e-3);
}

#[test]
fn runs_are_deterministic() {
    let cfg = preset("example2", &[("t_end", json!(1.0))]);
    let (a, sa) = run(&cfg);
    let (b, sb) = run(&cfg);
    assert_eq!(sa, sb);
    assert_eq!(a.trace(), b.trace());
    let (_, other) = run(&preset(
        "example2",
        &[("t_end", json!(1.0)), ("seed", json!(2))],
    ));
    assert_ne!(sa.max_abs_e, other.max_abs_e);
}

#[test]
fn divergence_stops_cleanly_and_reports_the_variable() {
    let (_, s) = run(&preset(
        "example1",
        &[
            ("controller.mode", json!("sampled")),
            ("controller.ts", json!(4e-3)),
            ("divergence_limit", json!(50.0)),
        ],
    ));
    let at = s.diverged_at_s.expect("diverges");
    assert!(at < 10.0 && s.steps < 500_000);
    assert!(matches!(
        s.diverged_variable.as_deref(),
        Some("x") | Some("x'")
    ));
    assert!(s.max_abs_e.is_finite());
}

#[test]
fn the_ideal_law_has_no_envelope_statistics() {
    // Issue 24, item 8: with no epsilon its bound is its own exact solution, and round-off
    // alone crossed it in 876 of example1's rows; the Theorems bound controllers I and II.
    for name in ["example1", "example2"] {
        let (_, s) = run(&preset(
            name,
            &[("controller.kind", serde_json::json!("ideal"))],
        ));
        assert_eq!(s.outcome, smclab::outcome::Outcome::Completed);
        assert_eq!(s.envelope_violations, None, "{name}");
        assert_eq!(s.envelope_min_margin, None);
        assert_eq!(s.envelope_peak_ratio, None);
        assert!(s.rms_e.is_some());
    }
}
