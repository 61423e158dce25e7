//! Live changes (issue 13, part 3): while a run plays, a gain, the disturbance or the
//! reference takes effect from the current state without a restart; a field that shapes the
//! state is refused by name and the run goes on as it was.

use serde_json::{json, Value};
use smclab::shell::config::{set_path, LabConfig};
use smclab::shell::{presets, LabRun};
use smclab::tracking::TrackingSim;

fn config(name: &str, edits: &[(&str, Value)]) -> LabConfig {
    let mut v = presets::find(name).unwrap().config.to_value();
    for (p, x) in edits {
        set_path(&mut v, p, x.clone()).unwrap();
    }
    LabConfig::from_value(v).unwrap()
}

fn started(name: &str, seconds: f64) -> LabRun {
    let mut run = LabRun::new(&config(name, &[])).unwrap();
    run.advance(seconds);
    run
}

fn column<'a>(run: &'a LabRun, name: &str) -> &'a [f64] {
    run.trace().column_by_name(name).unwrap()
}

const COMPARED: [&str; 5] = ["x", "x_dot", "e", "u", "theta_f1"];

#[test]
fn a_change_and_its_undo_at_the_same_instant_leave_the_run_exactly_as_it_was() {
    let mut untouched = started("example2", 2.0);
    let mut changed = started("example2", 2.0);
    changed
        .retune(&config(
            "example2",
            &[
                ("controller.gamma_f", json!(50.0)),
                ("disturbance.amplitude", json!(10.0)),
            ],
        ))
        .unwrap();
    changed.retune(&config("example2", &[])).unwrap();
    untouched.run();
    changed.run();
    for name in COMPARED {
        assert_eq!(column(&untouched, name), column(&changed, name), "{name}");
    }
}

#[test]
fn a_live_change_takes_effect_from_the_current_state() {
    let mut before = started("example2", 2.0);
    let at = before.time();
    let state = before.downcast_ref::<TrackingSim>().unwrap().state();
    let rows = before.trace().len();
    let mut after = started("example2", 2.0);
    // Adaptation almost off, and no disturbance, from t = 2 s on.
    after
        .retune(&config(
            "example2",
            &[
                ("controller.gamma_f", json!(1.0)),
                ("disturbance.kind", json!("none")),
            ],
        ))
        .unwrap();
    assert_eq!(after.time(), at, "no restart");
    assert_eq!(
        after.downcast_ref::<TrackingSim>().unwrap().state(),
        state,
        "the plant's state carries on"
    );
    before.run();
    after.run();
    // The rows before the change are the same; after it the runs part.
    for name in COMPARED {
        assert_eq!(
            column(&before, name)[..rows],
            column(&after, name)[..rows],
            "{name} before the change"
        );
    }
    let eta = column(&after, "eta");
    assert!(
        eta[rows + 1..].iter().all(|&v| v == 0.0),
        "no disturbance after the change"
    );
    assert!(column(&before, "eta")[rows + 1..].iter().any(|&v| v != 0.0));
    let tf = |r: &LabRun| *column(r, "theta_f1").last().unwrap();
    let moved = |r: &LabRun| (tf(r) - column(r, "theta_f1")[rows]).abs();
    assert!(
        moved(&after) < 0.05 * moved(&before),
        "gamma_f = 1 barely moves theta_f: {} vs {}",
        moved(&after),
        moved(&before)
    );
    // A run from t = 0 with the new settings is another run.
    let mut fresh = LabRun::new(&config(
        "example2",
        &[
            ("controller.gamma_f", json!(1.0)),
            ("disturbance.kind", json!("none")),
        ],
    ))
    .unwrap();
    fresh.run();
    assert_ne!(column(&fresh, "x")[..rows], column(&after, "x")[..rows]);
}

#[test]
fn the_reference_changes_live_and_the_envelope_restarts_from_the_change() {
    let mut run = started("example1", 3.0);
    run.retune(&config(
        "example1",
        &[
            ("reference.kind", json!("sine")),
            ("reference.amplitude", json!(0.5)),
            ("controller.mu", json!(100.0)),
        ],
    ))
    .unwrap();
    run.run();
    let s = run.summary();
    assert_eq!(
        s["envelope_violations"], 0,
        "the bound (31) from the change on holds: {s}"
    );
    // x_d jumps to the sine at t = 3 s, e with it; the loop catches the new reference.
    let (t, e) = (column(&run, "t"), column(&run, "e"));
    let jump = e
        .iter()
        .zip(t)
        .filter(|(_, &t)| t > 3.0 && t < 3.1)
        .map(|(e, _)| e.abs())
        .fold(0.0, f64::max);
    let late = e
        .iter()
        .zip(t)
        .filter(|(_, &t)| t > 9.0)
        .map(|(e, _)| e.abs())
        .fold(0.0, f64::max);
    assert!(jump > 0.1, "the reference jumped: {jump}");
    assert!(late < 2e-3, "tracking the new reference: {late}");
}

#[test]
fn t_end_extends_a_run_and_a_network_keeps_its_units() {
    let mut run = started("example2-self-organising", 4.0);
    let units = run.downcast_ref::<TrackingSim>().unwrap().units();
    assert!(units > 1);
    run.retune(&config(
        "example2-self-organising",
        &[("t_end", json!(12.0)), ("controller.gamma_g", json!(500.0))],
    ))
    .unwrap();
    assert_eq!(
        run.downcast_ref::<TrackingSim>().unwrap().units(),
        units,
        "the grown units stay"
    );
    run.run();
    assert!(
        (run.time() - 12.0).abs() < 1e-9,
        "ends at the new T: {}",
        run.time()
    );
    assert_eq!(run.outcome(), smclab::outcome::Outcome::Completed);
}

#[test]
fn a_field_that_shapes_the_state_is_refused_by_name_and_the_run_goes_on() {
    let mut untouched = started("example1", 1.0);
    let mut refused = started("example1", 1.0);
    for (path, value, field) in [
        ("plant.j", json!(0.5), "plant.j"),
        ("controller.kind", json!("ideal"), "controller.kind"),
        ("dt", json!(1e-5), "dt"),
        ("controller.theta_f0", json!(3.0), "controller.theta_f0"),
    ] {
        let e = refused
            .retune(&config("example1", &[(path, value)]))
            .unwrap_err();
        assert_eq!(e.field, field);
        assert!(e.to_string().contains("changes only with a restart"), "{e}");
    }
    // An invalid value is refused by the usual rule.
    let mut bad = presets::find("example1").unwrap().config.to_value();
    set_path(&mut bad, "controller.mu", json!(-1.0)).unwrap();
    let e = refused
        .retune(&LabConfig::from_value(bad).unwrap())
        .unwrap_err();
    assert_eq!(e.field, "controller.mu");
    let e = refused
        .retune(&config("vss-double-integrator-gao", &[]))
        .unwrap_err();
    assert_eq!(e.field, "lab");
    untouched.run();
    refused.run();
    assert_eq!(column(&untouched, "x"), column(&refused, "x"));
}

#[test]
fn the_schema_marks_the_live_fields() {
    let s = smclab::shell::schema::lab("tracking").unwrap();
    let live = |p: &str| s.field(p).unwrap().live;
    assert!(
        live("controller.gamma_f")
            && live("disturbance.amplitude")
            && live("reference.kind")
            && live("controller.s.0")
    );
    assert!(
        !live("plant.j") && !live("controller.kind") && !live("approximator.kind") && !live("dt")
    );
}

#[test]
fn vss_gains_and_disturbance_change_from_the_current_step() {
    let steps = |run: &mut LabRun, n: u64| run.steps(n);
    let mut untouched = LabRun::new(&config("vss-double-integrator-gao", &[])).unwrap();
    let mut changed = LabRun::new(&config("vss-double-integrator-gao", &[])).unwrap();
    steps(&mut untouched, 150);
    steps(&mut changed, 150);
    changed
        .retune(&config(
            "vss-double-integrator-gao",
            &[("controller.eps", json!(0.02))],
        ))
        .unwrap();
    untouched.run();
    changed.run();
    let sigma = |r: &LabRun| {
        column(r, "sigma")[300..]
            .iter()
            .map(|v| v.abs())
            .fold(0.0, f64::max)
    };
    assert_eq!(
        column(&untouched, "sigma")[..150],
        column(&changed, "sigma")[..150]
    );
    assert!(sigma(&untouched) > 2e-3, "eps = 1: {}", sigma(&untouched));
    assert!(
        sigma(&changed) < 5e-4,
        "eps = 0.02 from step 150: {}",
        sigma(&changed)
    );
    // The plant is not live.
    let mut run = LabRun::new(&config("vss-double-integrator-gao", &[])).unwrap();
    steps(&mut run, 10);
    let e = run
        .retune(&config(
            "vss-double-integrator-gao",
            &[("period", json!(0.02))],
        ))
        .unwrap_err();
    assert_eq!(e.field, "period");
    // ABS runs restart on any change.
    let mut abs = LabRun::new(&config("abs-dry-smc", &[])).unwrap();
    let e = abs
        .retune(&config(
            "abs-dry-smc",
            &[("controller.smc_gain", json!(10.0))],
        ))
        .unwrap_err();
    assert!(e.to_string().contains("only with a restart"), "{e}");
}
