//! Property-based tests (proptest) of the configuration parser and the run path: whatever a
//! configuration holds, the result is a named error or a run within the work cap, never a
//! panic. CI tries a fixed number of cases with a fixed seed ([`CASES`] per property); the
//! wasm API gets the same treatment in tests/wasm_api.rs.

mod common;

use common::paths;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use serde_json::{json, Value};
use smclab::shell::config::{set_path, LabConfig};
use smclab::shell::{json_in, presets, LabRun};

/// Cases per property in CI.
const CASES: u32 = 400;

/// Steps a run that validated takes in a case (the runs of the presets are far longer; a few
/// thousand steps reach every code path of a step).
const STEPS: u64 = 3000;

fn config() -> Config {
    Config {
        cases: CASES,
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(20261214),
        ..Config::default()
    }
}

const PRESETS: [&str; 15] = [
    "example1",
    "example2",
    "example1-rbf",
    "example2-self-organising",
    "example1-estimated",
    "example1-limited-modified",
    "pendulum-limited-freeze",
    "theorem-ii",
    "pendulum",
    "abs-dry-fuzzy-2axle",
    "abs-snow-id",
    "abs-dry-smc-sensed",
    "dry-to-ice",
    "vss-unstable3-sat",
    "vss-dc-motor-gao",
];

/// Numbers a person or a crafted link might type.
fn number() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(json!(0)),
        Just(json!(-1)),
        Just(json!(1e-300)),
        Just(json!(1e300)),
        Just(json!(-1e300)),
        Just(json!(f64::MAX)),
        Just(json!(4294967296u64)),
        Just(json!(u64::MAX)),
        Just(json!(i64::MIN)),
        (-1e6f64..1e6).prop_map(|x| json!(x)),
        (-10f64..10.0).prop_map(|x| json!(x)),
        (0u64..100_000).prop_map(|x| json!(x)),
    ]
}

/// Any JSON value, with deep and long ones among them.
fn value() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        number(),
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        proptest::collection::vec(any::<char>(), 0..40)
            .prop_map(|c| Value::String(c.into_iter().collect())),
        Just(json!("table")),
        Just(json!("ice")),
        Just(json!("sampled")),
        (1usize..2000).prop_map(|d| serde_json::from_str(&format!(
            "{}0{}",
            "[".repeat(d.min(100)),
            "]".repeat(d.min(100))
        ))
        .unwrap()),
        (0usize..5000).prop_map(|n| json!(vec![1.0; n])),
    ];
    leaf.prop_recursive(3, 24, 6, |inner| {
        prop_oneof![
            proptest::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            proptest::collection::vec(("[a-z_]{1,8}", inner), 0..4)
                .prop_map(|kv| Value::Object(kv.into_iter().collect())),
        ]
    })
}

/// One change of a field: its number scaled (what a slider does), or any value at all.
#[derive(Clone, Debug)]
enum Edit {
    Scale(f64),
    Replace(Value),
}

/// A preset with up to three fields changed (under the error-controlled integrator with
/// `adaptive`, for the labs that have one).
fn edited(adaptive: bool) -> impl Strategy<Value = Value> {
    let edit = prop_oneof![
        3 => (0.25f64..4.0).prop_map(Edit::Scale),
        1 => value().prop_map(Edit::Replace),
    ];
    (
        0..PRESETS.len(),
        proptest::collection::vec((any::<prop::sample::Index>(), edit), 1..4),
    )
        .prop_map(move |(p, edits)| {
            let mut v = presets::find(PRESETS[p]).unwrap().config.to_value();
            if adaptive && v["lab"] != "vss" {
                set_path(&mut v, "integrator.method", json!("dormand_prince")).unwrap();
            }
            for (i, e) in edits {
                let mut all = Vec::new();
                paths(&v, "", &mut all);
                let numbers: Vec<&String> = all
                    .iter()
                    .filter(|p| smclab::form::value_at(&v, p).is_some_and(Value::is_number))
                    .collect();
                let (path, x) = match e {
                    Edit::Scale(f) => {
                        let path = numbers[i.index(numbers.len())].clone();
                        let old = smclab::form::value_at(&v, &path).unwrap();
                        let x = match old.as_u64() {
                            Some(n) => json!((n as f64 * f).round() as u64),
                            None => json!(old.as_f64().unwrap() * f),
                        };
                        (path, x)
                    }
                    Edit::Replace(x) => (all[i.index(all.len())].clone(), x),
                };
                let _ = set_path(&mut v, &path, x);
            }
            v
        })
}

/// The property: a named error, or a run that steps and summarises. `Ok(true)` when it ran.
fn check(v: Value) -> Result<bool, TestCaseError> {
    match LabConfig::from_value(v).and_then(|c| LabRun::new(&c)) {
        Err(e) => {
            prop_assert!(!e.to_string().is_empty());
            prop_assert!(
                e.to_string().len() < 1000,
                "long message: {} bytes",
                e.to_string().len()
            );
            Ok(false)
        }
        Ok(mut run) => {
            run.steps(STEPS);
            let s = run.summary();
            prop_assert!(s.get("outcome").is_some());
            // Numeric arrays never hold null.
            for (k, x) in s.as_object().unwrap() {
                if let Some(a) = x.as_array() {
                    prop_assert!(a.iter().all(|y| !y.is_null()), "{k} holds null");
                }
            }
            Ok(true)
        }
    }
}

#[test]
fn any_edit_of_a_preset_is_refused_by_name_or_runs() {
    edits_are_refused_by_name_or_run(false);
}

#[test]
fn any_edit_of_a_preset_under_the_error_controlled_integrator_is_refused_by_name_or_runs() {
    edits_are_refused_by_name_or_run(true);
}

fn edits_are_refused_by_name_or_run(adaptive: bool) {
    let mut runner = proptest::test_runner::TestRunner::new(config());
    let (ran, refused) = (std::cell::Cell::new(0), std::cell::Cell::new(0));
    runner
        .run(&edited(adaptive), |v| {
            let c = if check(v)? { &ran } else { &refused };
            c.set(c.get() + 1);
            Ok(())
        })
        .unwrap();
    eprintln!(
        "{CASES} cases: {} ran, {} refused by name",
        ran.get(),
        refused.get()
    );
    // Both sides of the property are exercised.
    let (ran, refused) = (ran.get(), refused.get());
    assert!(
        ran >= CASES / 10 && refused >= CASES / 10,
        "ran {ran}, refused {refused}"
    );
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn any_text_is_read_or_refused_by_name(text in proptest::collection::vec(any::<char>(), 0..200).prop_map(|c| c.into_iter().collect::<String>())) {
        if let Err(e) = LabConfig::from_json(&text) {
            prop_assert!(!e.to_string().is_empty());
        }
        if let Err(e) = json_in::from_text(&text) {
            prop_assert!(e.message.starts_with("is not valid JSON") || e.message.contains("nested"));
        }
    }

    #[test]
    fn any_json_is_a_configuration_or_a_named_error(v in value()) {
        let with_lab = |lab: &str| {
            let mut o = serde_json::Map::new();
            o.insert("lab".into(), json!(lab));
            if let Value::Object(m) = &v {
                o.extend(m.clone());
            }
            Value::Object(o)
        };
        for lab in ["tracking", "abs", "vss"] {
            check(with_lab(lab))?;
        }
        check(v.clone())?;
    }
}
