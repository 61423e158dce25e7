//! The neural approximators in controllers I and II (issue 10, part 1): the RBF presets track
//! inside the Theorem envelope like their fuzzy counterparts, the self-organising network grows
//! within its cap, and every new field is validated with a named error.

mod common;

use common::{preset, run};
use serde_json::json;
use smclab::shell::config::LabConfig;

/// Every theta column of a run's trace stays within `bounds`.
fn within_bounds(sim: &smclab::tracking::TrackingSim, prefix: &str, bounds: [f64; 2]) {
    let tr = sim.trace();
    for (i, name) in tr.names().iter().enumerate() {
        if name.starts_with(prefix) {
            let col = tr.column(i).unwrap();
            assert!(
                col.iter().all(|v| *v >= bounds[0] && *v <= bounds[1]),
                "{name}"
            );
        }
    }
}

#[test]
fn example1_rbf_tracks_inside_the_envelope() {
    let (sim, s) = run(&preset("example1-rbf", &[]));
    assert_eq!(s.sim_time_s, 10.0, "it runs to its end");
    assert_eq!(s.envelope_violations, Some(0));
    // Sized for (21) (widths 2 rad, 2 rad/s), twelve Gaussians track as well as the fuzzy
    // sets: 0.48 mrad against example1's 0.58 (with widths of one spacing, 1.6 mrad).
    let e = s.max_abs_e_after_0_5s.unwrap();
    assert!(e < 5.8e-4, "{e}");
    within_bounds(&sim, "theta_f", [-200.0, 200.0]);
    let theta = s.theta_f_final.unwrap();
    assert_eq!(theta.len(), 12);
    assert!(theta.iter().any(|t| t.abs() > 1.0), "the network adapted");
}

#[test]
fn example2_rbf_tracks_inside_the_envelope_with_positive_g_hat() {
    let (sim, s) = run(&preset("example2-rbf", &[]));
    assert_eq!(s.envelope_violations, Some(0));
    let e = s.max_abs_e_after_0_5s.unwrap();
    assert!(e < 5e-3, "{e}");
    within_bounds(&sim, "theta_f", [-200.0, 200.0]);
    // theta_g within [50, 150] and xi normalised: theta_g^T xi >= 50 > 0 everywhere.
    within_bounds(&sim, "theta_g", [50.0, 150.0]);
}

#[test]
fn the_self_organising_network_grows_within_its_cap() {
    let (sim, s) = run(&preset("example2-self-organising", &[]));
    assert_eq!(s.envelope_violations, Some(0));
    let units = s.units_final.unwrap();
    assert!(units > 2 && units <= 24, "{units} units");
    let col = sim.trace().column_by_name("units").unwrap();
    assert_eq!(
        col[0], 2.0,
        "it starts with its two units either side of x' = 0"
    );
    assert!(col.windows(2).all(|w| w[1] >= w[0]), "units are only added");
    assert_eq!(*col.last().unwrap(), units as f64);
    assert_eq!(sim.units_added_at().len(), units - 2);
    assert_eq!(sim.centres().len(), units);
    within_bounds(&sim, "theta_g", [50.0, 150.0]);
    // A cap of 3 holds.
    let (_, capped) = run(&preset(
        "example2-self-organising",
        &[("approximator.max_units", json!(3))],
    ));
    assert_eq!(capped.units_final, Some(3));
    // No growth when the error criterion is never met.
    let (_, never) = run(&preset(
        "example2-self-organising",
        &[
            ("approximator.grow_error", json!(10.0)),
            ("t_end", json!(1.0)),
        ],
    ));
    assert_eq!(never.units_final, Some(2));
}

#[test]
fn a_new_unit_starts_at_the_current_estimate() {
    // With normalised units, a unit added at x with theta_new = theta^T xi(x) leaves the
    // estimate at x unchanged, so it equals theta_new there (unless a bound clipped it).
    let config = preset("example2-self-organising", &[]);
    let mut sim = smclab::tracking::TrackingSim::new(&config).unwrap();
    let mut checked = 0;
    while !sim.finished() {
        let before = sim.units();
        sim.step();
        if sim.units() > before {
            let i = sim.units() - 1;
            let x = sim.state();
            assert_eq!(sim.centres()[i], x.to_vec(), "the unit sits at the state");
            let [f, g] = sim.estimates(&x);
            let (tf, tg) = (sim.theta_f()[i], sim.theta_g()[i]);
            assert!((f - tf).abs() <= 1e-9 * tf.abs().max(1.0), "f: {f} vs {tf}");
            if tg > 50.0 && tg < 150.0 {
                assert!((g - tg).abs() <= 1e-9 * tg, "g: {g} vs {tg}");
            }
            checked += 1;
        }
    }
    assert!(checked > 0);
}

#[test]
fn new_fields_give_named_errors() {
    type Case<'a> = (&'a str, &'a [(&'a str, serde_json::Value)], &'a str);
    let cases: &[Case] = &[
        (
            "example1-rbf",
            &[("approximator.grid", json!([3]))],
            "approximator.grid must give units per input (2 numbers), got 1",
        ),
        (
            "example1-rbf",
            &[("approximator.grid", json!([0, 4]))],
            "approximator.grid must give 1 to 1024 units in all",
        ),
        (
            "example1-rbf",
            &[("approximator.grid", json!([100, 100]))],
            "approximator.grid must give 1 to 1024 units in all",
        ),
        (
            "example1-rbf",
            &[("approximator.widths", json!([1.0]))],
            "approximator.widths must have one width per input (2)",
        ),
        (
            "example1-rbf",
            &[("approximator.widths", json!([1.0, -2.0]))],
            "approximator.widths.1 must be > 0, got -2",
        ),
        (
            "example1-rbf",
            &[
                ("approximator.grid", json!([])),
                ("approximator.centres", json!([])),
            ],
            "approximator.centres must list the units' centres",
        ),
        (
            "example1-rbf",
            &[
                ("approximator.grid", json!([])),
                ("approximator.centres", json!([[0.0]])),
            ],
            "approximator.centres.0 must have one entry per input (2), got 1",
        ),
        (
            "example2-rbf",
            &[("approximator.normalised", json!(false))],
            "approximator.normalised must be true for controller II",
        ),
        (
            "example2-self-organising",
            &[("approximator.max_units", json!(0))],
            "approximator.max_units must be in [2, 1024] (at least the initial units), got 0",
        ),
        (
            "example2-self-organising",
            &[("approximator.grow_distance", json!(0.0))],
            "approximator.grow_distance must be > 0, got 0",
        ),
        (
            "example2-self-organising",
            &[("approximator.grow_error", json!(-1.0))],
            "approximator.grow_error must be >= 0, got -1",
        ),
        (
            "example2-self-organising",
            &[("approximator.kind", json!("perceptron"))],
            "approximator.kind is invalid: unknown variant",
        ),
    ];
    for (name, edits, want) in cases {
        let e = LabConfig::from_value(common::lab_preset(name, &[]).to_value())
            .and_then(|_| {
                let mut v = smclab::shell::presets::find(name)
                    .unwrap()
                    .config
                    .to_value();
                for (p, x) in edits.iter() {
                    smclab::shell::config::set_path(&mut v, p, x.clone()).unwrap();
                }
                LabConfig::from_value(v)?.validate()
            })
            .expect_err(want);
        assert!(
            e.to_string().starts_with(want),
            "{name}: got `{e}`, want `{want}`"
        );
    }
}

#[test]
fn a_configuration_without_an_approximator_is_the_fuzzy_system() {
    let mut v = smclab::shell::presets::find("example1")
        .unwrap()
        .config
        .to_value();
    v.as_object_mut().unwrap().remove("approximator");
    let (_, s) = run(&match LabConfig::from_value(v).unwrap() {
        LabConfig::Tracking(c) => c,
        _ => unreachable!(),
    });
    let (_, fuzzy) = run(&preset("example1", &[]));
    assert_eq!(
        s.max_abs_e, fuzzy.max_abs_e,
        "older files keep their meaning"
    );
}

/// Issue 24, item 7: every approximator preset reports its best fit's worst-case error over
/// the operating region beside d_f, and (21) holds on each; the learned f approximates the
/// true one (RMS error at most half of f's RMS over the visited states).
#[test]
fn every_approximator_preset_meets_assumption_21_and_learns_f() {
    use smclab::tracking::worst_case_fit::Assumption;
    for name in ["example1-rbf", "example2-rbf", "example2-self-organising"] {
        let c = preset(name, &[]);
        let (_, s) = run(&c);
        let (worst, lower) = (
            s.best_fit_max_error.unwrap(),
            s.best_fit_max_error_lower.unwrap(),
        );
        assert!(lower <= worst, "{name}: {lower} .. {worst}");
        assert!(
            worst <= c.controller.d_f / 2.0,
            "{name}: {worst} against d_f {}",
            c.controller.d_f
        );
        assert_eq!(s.assumption_21, Some(Assumption::Holds), "{name}");
        let (err, f) = (s.learned_f_rms_error.unwrap(), s.f_rms_visited.unwrap());
        assert!(
            err <= 0.5 * f,
            "{name}: learned f off by {err} RMS, f's RMS {f}"
        );
        assert_eq!(s.envelope_violations, Some(0), "{name}");
    }
    // The fuzzy presets too: the sets of Figure 5 fit f within 11.6, well inside d_f = 50.
    let (_, s) = run(&preset("example1", &[("t_end", json!(0.01))]));
    assert_eq!(s.assumption_21, Some(Assumption::Holds));
    assert!(s.best_fit_max_error.unwrap() < 12.0);
}

/// The presets' sizing before issue 24 (widths of one grid spacing, 2 rad and 20 rad/s) broke
/// (21): no 12-unit fit within the bounds comes closer than 62 to f (an independent fit found
/// 56 without the bounds, 62 with them), above d_f = 50; the summary says so by name.
#[test]
fn widths_of_one_spacing_break_assumption_21_and_the_summary_says_so() {
    use smclab::tracking::worst_case_fit::Assumption;
    let short = [
        ("t_end", json!(0.01)),
        ("approximator.widths", json!([2.0, 20.0])),
    ];
    let (_, s) = run(&preset("example1-rbf", &short));
    let lower = s.best_fit_max_error_lower.unwrap();
    assert!(
        lower > 61.5 && s.best_fit_max_error.unwrap() < 62.5,
        "{lower}"
    );
    assert_eq!(s.assumption_21, Some(Assumption::Fails));
    let mut wide = short.to_vec();
    wide.push(("controller.theta_f_bounds", json!([-1e4, 1e4])));
    let (_, s) = run(&preset("example1-rbf", &wide));
    let (lower, upper) = (
        s.best_fit_max_error_lower.unwrap(),
        s.best_fit_max_error.unwrap(),
    );
    assert!(lower > 54.0 && upper < 56.5, "{lower} .. {upper}");
    // The ideal law has no approximator: nothing to report.
    let (_, s) = run(&preset(
        "example1",
        &[("t_end", json!(0.01)), ("controller.kind", json!("ideal"))],
    ));
    assert_eq!(s.best_fit_max_error, None);
    assert_eq!(s.assumption_21, None);
}

#[test]
fn a_kept_theta_star_gives_the_run_of_a_fresh_one_to_the_bit() {
    // theta* is kept by what it depends on (tracking/best_fit.rs): the first run of a plant no
    // other test uses fits it afresh, the second takes the kept one. Same trace, same summary.
    for name in ["example1", "example2-rbf", "pendulum"] {
        let c = preset(name, &[]);
        let j = 1.0 + 1e-9 * std::f64::consts::PI; // a plant of this test's own
                                                   // (Every plant has j; the fit key holds it whether the plant reads it or not.)
        let edited = preset(name, &[("plant.j", json!(c.plant.j * j))]);
        let (a, sa) = run(&edited);
        let (b, sb) = run(&edited);
        assert!(sa.param_error_final.is_some(), "{name}: a theta*");
        assert_eq!(
            serde_json::to_string(&sa).unwrap(),
            serde_json::to_string(&sb).unwrap(),
            "{name}"
        );
        let (ta, tb) = (a.trace(), b.trace());
        assert_eq!(ta.names(), tb.names());
        for i in 0..ta.names().len() {
            let bits = |c: &[f64]| c.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                bits(ta.column(i).unwrap()),
                bits(tb.column(i).unwrap()),
                "{name}"
            );
        }
    }
}
