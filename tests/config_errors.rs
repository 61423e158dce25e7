//! Bad configurations give errors that name the field, the value and the rule.

mod common;

use serde_json::json;
use smclab::shell::config::{set_path, LabConfig};
use smclab::tracking::TrackingSim;

fn error_of(edits: &[(&str, serde_json::Value)]) -> String {
    let mut v = smclab::shell::presets::find("example2")
        .unwrap()
        .config
        .to_value();
    for (path, value) in edits {
        set_path(&mut v, path, value.clone()).unwrap();
    }
    match LabConfig::from_value(v) {
        Err(e) => e.to_string(),
        Ok(LabConfig::Tracking(c)) => TrackingSim::new(&c)
            .expect_err("must be rejected")
            .to_string(),
        Ok(other) => panic!("not a tracking config: {other:?}"),
    }
}

#[test]
fn named_errors() {
    let cases: &[(&str, serde_json::Value, &str)] = &[
        (
            "controller.gamma_f",
            json!(-3),
            "controller.gamma_f must be > 0, got -3",
        ),
        (
            "controller.mu",
            json!(0),
            "controller.mu must be > 0, got 0",
        ),
        ("dt", json!(0), "dt must be > 0, got 0"),
        (
            "controller.theta_g_bounds",
            json!([0, 150]),
            "controller.theta_g_bounds must have a lower bound > 0",
        ),
        (
            "controller.theta_g0",
            json!(200),
            "controller.theta_g0 must be in [50, 150], got 200",
        ),
        (
            "controller.theta_f_bounds",
            json!([5, -5]),
            "controller.theta_f_bounds must be [lower, upper] with lower < upper",
        ),
        (
            "controller.s",
            json!([40, 1]),
            "controller.s must list s_1 .. s_(n-1)",
        ),
        (
            "controller.u_max",
            json!(-1),
            "controller.u_max must be > 0, got -1",
        ),
        (
            "disturbance.period",
            json!(0),
            "disturbance.period must be > 0, got 0",
        ),
        ("record_every", json!(0), "record_every must be >= 1, got 0"),
        (
            "fuzzy.inputs.1.centres",
            json!([3, 1]),
            "fuzzy.inputs.1.centres must be finite and strictly increasing",
        ),
        (
            "controller.gamma_f",
            json!("fast"),
            "controller.gamma_f is invalid: invalid type: string \"fast\"",
        ),
        (
            "controller.kind",
            json!("pid"),
            "controller.kind is invalid: unknown variant `pid`",
        ),
        (
            "controller.gama_f",
            json!(1),
            "controller.gama_f is invalid: unknown field `gama_f`",
        ),
    ];
    for (path, value, want) in cases {
        let got = error_of(&[(path, value.clone())]);
        assert!(
            got.starts_with(want),
            "{path} = {value}: got `{got}`, want `{want}`"
        );
    }
}

#[test]
fn sampling_period_must_be_whole_steps() {
    let got = error_of(&[
        ("controller.mode", json!("sampled")),
        ("controller.ts", json!(3.3e-5)),
    ]);
    assert_eq!(
        got,
        "controller.ts must be a whole multiple of dt (0.00002), got 0.000033"
    );
}

#[test]
fn a_gap_in_the_fuzzy_sets_is_rejected() {
    let got = error_of(&[(
        "fuzzy.inputs.1",
        json!({"name": "x'", "domain": [-30, 30], "sets": [
            {"left_shoulder": [-20, -5]}, {"triangle": [-1, 0, 1]}, {"right_shoulder": [5, 20]}
        ]}),
    )]);
    assert!(
        got.starts_with("fuzzy.inputs.1.sets must fire at least one rule everywhere"),
        "{got}"
    );
    assert!(got.contains("no set of input x' fires at"), "{got}");
}

#[test]
fn non_finite_and_non_object_inputs() {
    assert!(LabConfig::from_json("[1, 2]")
        .unwrap_err()
        .to_string()
        .contains("JSON object"));
    assert!(LabConfig::from_json("{")
        .unwrap_err()
        .to_string()
        .contains("not valid JSON"));
    let got = error_of(&[("plant.x0", json!([0.0, null]))]);
    assert!(
        got.starts_with("plant.x0[1] is invalid") || got.starts_with("plant.x0.1 is invalid"),
        "{got}"
    );
}
