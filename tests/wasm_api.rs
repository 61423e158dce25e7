//! wasm-bindgen-test in node: the wasm API gives the native numbers and throws named errors.
//! Run with `cargo test --release --target wasm32-unknown-unknown --test wasm_api`.
#![cfg(target_arch = "wasm32")]

mod common;

use common::max_rel_diff;
use serde::Serialize;
use smclab::wasm::{
    check_goal, defer_fits, lessons, presets, read_lesson, schema, tuning_specs, validate,
    Simulation, Tuner,
};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

fn config_js(name: &str, edits: &[(&str, serde_json::Value)]) -> JsValue {
    let mut v = smclab::shell::presets::find(name)
        .unwrap()
        .config
        .to_value();
    for (path, value) in edits {
        smclab::shell::config::set_path(&mut v, path, value.clone()).unwrap();
    }
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap()
}

/// A JS array of `v`'s values (numbers or strings), as the page passes them.
fn js_array<T: Serialize>(v: &[T]) -> JsValue {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap()
}

fn message(e: JsValue) -> String {
    js_sys::Error::from(e).message().into()
}

/// The `field` property of a thrown error.
fn field(e: &JsValue) -> String {
    js_sys::Reflect::get(e, &"field".into())
        .ok()
        .and_then(|v| v.as_string())
        .unwrap_or_default()
}

#[wasm_bindgen_test]
fn example1_through_wasm_matches_the_native_golden_summary() {
    let mut sim = Simulation::new(config_js("example1", &[])).unwrap();
    sim.run();
    assert!(sim.finished());
    let got: serde_json::Value = serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
    let want: serde_json::Value =
        serde_json::from_str(include_str!("golden/example1.summary.json")).unwrap();
    let d = max_rel_diff(&got, &want);
    assert!(d < 1e-9, "relative difference {d}: {got}");
}

#[wasm_bindgen_test]
fn the_vehicle_test_bed_through_wasm_matches_the_native_golden_summaries() {
    for (name, golden) in [
        (
            "vehicle-step-steer",
            include_str!("golden/vehicle-step-steer.summary.json"),
        ),
        (
            "vehicle-split-mu-brake",
            include_str!("golden/vehicle-split-mu-brake.summary.json"),
        ),
    ] {
        let mut sim = Simulation::new(config_js(name, &[])).unwrap();
        assert_eq!(sim.lab(), "vehicle");
        sim.run();
        assert!(sim.finished());
        let got: serde_json::Value =
            serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
        let want: serde_json::Value = serde_json::from_str(golden).unwrap();
        let d = max_rel_diff(&got, &want);
        assert!(d < 1e-9, "{name}: relative difference {d}: {got}");
    }
    let e = Simulation::new(config_js(
        "vehicle-split-mu-brake",
        &[("road.other", "lava".into())],
    ))
    .err()
    .map(message)
    .unwrap();
    assert!(e.starts_with("road.other must be one of"), "{e}");
}

#[wasm_bindgen_test]
fn the_error_controlled_runs_through_wasm_match_the_native_golden_summaries() {
    let adaptive = [("integrator.method", serde_json::json!("dormand_prince"))];
    for (name, golden) in [
        (
            "example2",
            include_str!("golden/example2-dormand-prince.summary.json"),
        ),
        (
            "abs-dry-smc-sensed",
            include_str!("golden/abs-dry-smc-sensed-dormand-prince.summary.json"),
        ),
    ] {
        let mut sim = Simulation::new(config_js(name, &adaptive)).unwrap();
        sim.run();
        let got: serde_json::Value =
            serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
        let want: serde_json::Value = serde_json::from_str(golden).unwrap();
        let d = max_rel_diff(&got, &want);
        assert!(d < 1e-9, "{name}: relative difference {d}: {got}");
        assert!(got["rejected_steps"].as_u64().unwrap() > 0, "{name}");
    }
}

/// The page's worker draws a run before a best fit it has not cached (`deferFits`), then
/// `complete()` fills the summary's fit keys in: the summary is then the eager run's.
#[wasm_bindgen_test]
fn a_deferred_best_fit_is_pending_until_complete() {
    let get = |sim: &Simulation| -> serde_json::Value {
        serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap()
    };
    // A plant no other test builds, so that its fit is not cached.
    let config = || config_js("example1", &[("plant.j", serde_json::json!(0.0987654))]);
    defer_fits(true);
    let mut sim = Simulation::new(config()).unwrap();
    defer_fits(false);
    sim.run();
    let pending = get(&sim);
    assert_eq!(pending["best_fit_pending"], true);
    assert!(pending["best_fit_max_error"].is_null() && pending["assumption_21"].is_null());
    assert!(sim.complete());
    assert!(!sim.complete());
    let done = get(&sim);
    assert_eq!(done["best_fit_pending"], false);
    assert_eq!(done["assumption_21"], "holds");
    // An eager run of the same plant (its fit from the cache) has the same summary.
    let mut eager = Simulation::new(config()).unwrap();
    eager.run();
    assert!(!eager.complete());
    assert_eq!(get(&eager), done);
}

#[wasm_bindgen_test]
fn abs_preset_through_wasm_matches_the_native_golden_summary() {
    let mut sim = Simulation::new(config_js("abs-dry-smc", &[])).unwrap();
    assert_eq!(sim.lab(), "abs");
    sim.run();
    assert!(sim.finished());
    let got: serde_json::Value = serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
    let want: serde_json::Value =
        serde_json::from_str(include_str!("golden/abs-dry-smc.summary.json")).unwrap();
    let d = max_rel_diff(&got, &want);
    assert!(d < 1e-9, "relative difference {d}: {got}");
    // The generic snapshot carries the car's position: at the stop, the stopping distance.
    let snap: serde_json::Value = serde_wasm_bindgen::from_value(sim.snapshot().unwrap()).unwrap();
    let x = snap["x"].as_f64().unwrap_or_else(|| panic!("{snap}"));
    assert!((x - got["stopping_distance_m"].as_f64().unwrap()).abs() < 1e-12);
    let e = Simulation::new(config_js(
        "abs-dry-smc",
        &[("road.0.surface", "gravel".into())],
    ))
    .err()
    .map(message)
    .unwrap();
    assert!(e.starts_with("road.0.surface must be one of"), "{e}");
}

#[wasm_bindgen_test]
fn vss_preset_through_wasm_matches_the_native_run() {
    let cfg = || config_js("vss-dc-motor-gao", &[]);
    let mut sim = Simulation::new(cfg()).unwrap();
    assert_eq!(sim.lab(), "vss");
    sim.run();
    let got: serde_json::Value = serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
    // The native run's summary, committed by tests/golden_summary.rs.
    let want: serde_json::Value =
        serde_json::from_str(include_str!("golden/vss-dc-motor-gao.summary.json")).unwrap();
    let d = max_rel_diff(&got, &want);
    assert!(d < 1e-9, "relative difference {d}: {got}");
    assert_eq!(got["first_crossing_step"], 81);
    assert_eq!(sim.trace_count(), 2);
    assert_eq!(sim.trace_columns(1)[0], "t");
    assert_eq!(sim.trace_rows(0), 401);
    assert_eq!(
        sim.trace_column(1, 0, 0).length() as usize,
        sim.trace_rows(1)
    );
    let e = Simulation::new(config_js(
        "vss-dc-motor-gao",
        &[("controller.q", 200.0.into())],
    ))
    .err()
    .map(message)
    .unwrap();
    assert!(
        e.starts_with("controller.q must satisfy 1 - q T > 0"),
        "{e}"
    );
}

#[wasm_bindgen_test]
fn a_two_input_vss_preset_through_wasm_matches_the_native_run() {
    let mut sim = Simulation::new(config_js("vss-two-input-gao", &[])).unwrap();
    sim.run();
    let got: serde_json::Value = serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
    let want: serde_json::Value =
        serde_json::from_str(include_str!("golden/vss-two-input-gao.summary.json")).unwrap();
    let d = max_rel_diff(&got, &want);
    assert!(d < 1e-9, "relative difference {d}: {got}");
    assert_eq!(got["inputs"], 2);
    assert_eq!(got["sigma0"].as_array().unwrap().len(), 2);
    let names = sim.trace_columns(0);
    for c in ["sigma1", "sigma2", "u1", "u2", "kotta_lo2"] {
        assert!(names.iter().any(|n| n == c), "{c} in {names:?}");
    }
    let e = Simulation::new(config_js(
        "vss-two-input-eq",
        &[("surface.s", serde_json::json!([1.0, 0.0, 0.0, 0.0]))],
    ))
    .err()
    .map(message)
    .unwrap();
    assert!(e.starts_with("surface.s must have m = 2 rows"), "{e}");
}

#[wasm_bindgen_test]
fn advance_steps_in_real_time_slices_and_columns_copy_out() {
    // The fixed step, whose steps in a slice are known (the lab's default is ROS34PW2).
    let mut sim = Simulation::new(config_js(
        "example2",
        &[("t_end", 0.2.into()), ("integrator.method", "rk4".into())],
    ))
    .unwrap();
    let steps = sim.advance(0.05);
    assert_eq!(steps, 2500.0);
    assert!((sim.time() - 0.05).abs() < 1e-12);
    let cols = sim.columns();
    assert_eq!(cols[0], "t");
    // 2,500 steps of 2e-5 s, a row every 250: rows 0 to 9.
    let rows = sim.rows();
    assert_eq!(rows, 10);
    let t = sim.column(0, 4);
    assert_eq!(t.length() as usize, rows - 4);
    assert!((t.get_index(0) - 4.0 * 250.0 * 2e-5).abs() < 1e-12);
    sim.run();
    assert!(sim.finished());
    // θ_g is in the trace, one column a rule (12 for example2).
    let theta_g = sim
        .columns()
        .iter()
        .filter(|c| c.starts_with("theta_g"))
        .count();
    assert_eq!(theta_g, 12);
}

#[wasm_bindgen_test]
fn bad_config_throws_the_validation_message() {
    let cfg = config_js("example1", &[("controller.gamma_f", (-3).into())]);
    let e = Simulation::new(cfg.clone()).err().expect("rejected");
    assert_eq!(message(e), "controller.gamma_f must be > 0, got -3");
    let e = validate(cfg).expect_err("rejected");
    assert_eq!(message(e), "controller.gamma_f must be > 0, got -3");
    let e = Simulation::new(JsValue::from_str("not a config"))
        .err()
        .expect("rejected");
    assert!(message(e).contains("JSON object"));
    let e = Simulation::new(config_js("example1", &[("dt", "x".into())]))
        .err()
        .expect("rejected");
    assert!(message(e).starts_with("dt is invalid"));
}

#[wasm_bindgen_test]
fn presets_are_listed_with_their_configs() {
    let list: serde_json::Value = serde_wasm_bindgen::from_value(presets().unwrap()).unwrap();
    let names: Vec<&str> = list
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names[..3], ["example1", "example2", "pendulum"]);
    // Every preset of the crate, in its order (the CLI's test counts them by kind).
    let native: Vec<String> = smclab::shell::presets::all()
        .into_iter()
        .map(|p| p.name.to_string())
        .collect();
    assert_eq!(names, native);
    assert!(names.len() >= 147);
    assert_eq!(list[0]["config"]["lab"], "tracking");
    let abs = names.iter().position(|n| *n == "abs-dry-smc").unwrap();
    assert_eq!(list[abs]["config"]["lab"], "abs");
    assert_eq!(list[0]["config"]["controller"]["gamma_f"], 5000.0);
}

/// Issue 9, item 2: a configuration nested 6,000 arrays deep (in an unknown field) gives a
/// named error, and the module stays usable.
#[wasm_bindgen_test]
fn deep_nesting_is_a_named_error_and_the_module_survives() {
    for depth in [5_000, 6_000, 50_000] {
        let text = format!(
            "{{\"lab\": \"vss\", \"extra\": {}1{}}}",
            "[".repeat(depth),
            "]".repeat(depth)
        );
        let deep = js_sys::JSON::parse(&text).unwrap();
        let e = Simulation::new(deep).err().expect("refused");
        assert!(field(&e).starts_with("extra.0.0"), "{}", field(&e));
        assert!(message(e).contains("nested deeper than 64 levels"));
    }
    let mut sim = Simulation::new(config_js("vss-dc-motor-gao", &[])).unwrap();
    sim.run();
    assert!(sim.finished());
}

/// Issue 9, items 3 and 4: the size caps are computed in f64 and are the same in wasm as
/// natively (the same messages as tests/audit.rs).
#[wasm_bindgen_test]
fn size_caps_are_identical_in_wasm() {
    let e = validate(config_js(
        "vss-dc-motor-gao",
        &[
            ("steps", 429_497.into()),
            ("continuous.substeps", 10_000.into()),
        ],
    ))
    .expect_err("refused");
    assert_eq!(field(&e), "continuous.substeps");
    assert_eq!(
        message(e),
        "continuous.substeps must keep the trace within 256 MiB, got 4.295e9 rows of 9 columns (2.949e5 MiB)"
    );
    let e = validate(config_js(
        "example1",
        &[("dt", 2e-7.into()), ("record_every", 1.into())],
    ))
    .expect_err("refused");
    assert_eq!(field(&e), "record_every");
    assert!(message(e).contains("5.000e7 rows of 22 columns"));
}

/// Issue 9, item 10: JS NaN is refused by name; it never means "no limit".
#[wasm_bindgen_test]
fn nan_is_refused_by_name() {
    let cfg = config_js("example1", &[]);
    let controller = js_sys::Reflect::get(&cfg, &"controller".into()).unwrap();
    js_sys::Reflect::set(&controller, &"u_max".into(), &JsValue::from_f64(f64::NAN)).unwrap();
    let e = validate(cfg).expect_err("refused");
    assert_eq!(field(&e), "controller.u_max");
    assert_eq!(
        message(e),
        "controller.u_max must be a finite number, got NaN"
    );
    let cfg = config_js("abs-dry-smc", &[]);
    let brake = js_sys::Reflect::get(&cfg, &"brake".into()).unwrap();
    let limits = js_sys::Array::of2(&JsValue::from_f64(f64::NAN), &JsValue::from_f64(100.0));
    js_sys::Reflect::set(&brake, &"rate_limit".into(), &limits).unwrap();
    let e = validate(cfg).expect_err("refused");
    assert_eq!(field(&e), "brake.rate_limit.0");
}

/// Issue 9, item 8: a run of a car that never stops is refused by the work cap (the delay
/// sweep is a sweep of such runs, each refused the same way; issue 26 dropped the module's own
/// `absDelaySweep`).
#[wasm_bindgen_test]
fn a_run_past_the_work_cap_is_refused() {
    let cfg = config_js(
        "abs-dry-smc",
        &[("driver.pressure", 0.0.into()), ("t_max", 6000.0.into())],
    );
    let e = Simulation::new(cfg).err().expect("refused");
    assert_eq!(field(&e), "t_max");
}

/// The form schema comes from Rust, with the lock threshold in the ABS summary.
#[wasm_bindgen_test]
fn schema_and_summary_facts_come_from_rust() {
    let all: serde_json::Value =
        serde_wasm_bindgen::from_value(schema(JsValue::UNDEFINED).unwrap()).unwrap();
    let labs: Vec<&str> = all
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["lab"].as_str().unwrap())
        .collect();
    assert_eq!(labs, ["tracking", "abs", "vss", "vehicle"]);
    let abs: serde_json::Value =
        serde_wasm_bindgen::from_value(schema("abs".into()).unwrap()).unwrap();
    let field = |path: &str| {
        abs["fields"]
            .as_array()
            .unwrap()
            .iter()
            .find(|f| f["path"] == path)
            .unwrap()
            .clone()
    };
    let kind = field("controller.kind");
    assert_eq!(kind["options"].as_array().unwrap().len(), 7);
    // Issue 28: the key knobs, the sliders and the first step come from Rust too.
    assert_eq!(kind["key"], true);
    assert_eq!(field("v0_kmh")["slider"]["max"], 250.0);
    assert_eq!(abs["first_step"]["lesson"], "abs-why-abs");
    assert!(schema("nope".into()).is_err());
    // Issue 25, item 6: an argument of the wrong type is a named error, never a trap.
    let e = schema(js_sys::Object::new().into()).expect_err("refused");
    assert!(message(e).starts_with("lab must be one of tracking, abs, vss"));
    assert!(schema(JsValue::NULL).is_ok());
    let mut sim = Simulation::new(config_js("abs-dry-smc", &[])).unwrap();
    sim.run();
    let s: serde_json::Value = serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
    assert_eq!(s["lock_slip"], 0.99);
    assert_eq!(s["outcome"]["status"], "completed");
}

/// The property of tests/properties.rs through the wasm API, on a fixed seed: random edits
/// of presets (numbers scaled, NaN, infinities, deep lists, long strings, wrong types) give a
/// named error or a run that steps, summarises and copies its trace out. A trap would end
/// the test with a RuntimeError.
#[wasm_bindgen_test]
fn random_edits_never_trap_the_module() {
    use smclab::rng::uniform_pm1;
    const CASES: u64 = 300;
    let names = [
        "example2",
        "example2-self-organising",
        "example2-estimated",
        "example1-limited-modified",
        "pendulum",
        "abs-dry-fuzzy-2axle",
        "dry-to-ice",
        "vss-unstable3-sat",
    ];
    let (mut ran, mut refused) = (0, 0);
    for k in 0..CASES {
        let r = |s: u64| 0.5 * (uniform_pm1(99, s, k) + 1.0);
        let name = names[(r(1) * names.len() as f64) as usize % names.len()];
        let (base, paths) = common::preset_numbers(name);
        let path = &paths[(r(2) * paths.len() as f64) as usize % paths.len()];
        let cfg = config_js(name, &[]);
        let wild: JsValue = match (r(3) * 8.0) as u32 {
            0 => JsValue::from_f64(f64::NAN),
            1 => JsValue::from_f64(f64::INFINITY),
            2 => JsValue::from_str(&"z".repeat(100_000)),
            3 => {
                js_sys::JSON::parse(&format!("{}1{}", "[".repeat(3000), "]".repeat(3000))).unwrap()
            }
            4 => JsValue::UNDEFINED,
            _ => {
                let old = smclab::form::value_at(&base, path)
                    .unwrap()
                    .as_f64()
                    .unwrap();
                JsValue::from_f64(old * (0.25 + 3.75 * r(4)))
            }
        };
        set_js(&cfg, path, wild);
        match Simulation::new(cfg) {
            Err(e) => {
                assert!(!message(e).is_empty());
                refused += 1;
            }
            Ok(mut sim) => {
                sim.steps(2000.0);
                assert!(sim.summary().is_ok());
                assert!(sim.snapshot().is_ok());
                let _ = sim.trace_column(0, 0, 0);
                ran += 1;
            }
        }
    }
    assert!(ran > 20 && refused > 20, "ran {ran}, refused {refused}");
}

/// Sets dotted `path` of the JS object `root` to `value`.
fn set_js(root: &JsValue, path: &str, value: JsValue) {
    let keys: Vec<&str> = path.split('.').collect();
    let mut node = root.clone();
    for k in &keys[..keys.len() - 1] {
        node = js_sys::Reflect::get(&node, &JsValue::from_str(k)).unwrap();
    }
    js_sys::Reflect::set(&node, &JsValue::from_str(keys[keys.len() - 1]), &value).unwrap();
}

#[wasm_bindgen_test]
fn a_tuning_driven_by_ask_and_tell_gives_the_natives_result() {
    let specs: serde_json::Value = serde_wasm_bindgen::from_value(tuning_specs().unwrap()).unwrap();
    let mut spec = specs["tune-sphere-4d"].clone();
    spec["generations"] = serde_json::json!(15);
    let js = spec
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap();
    let mut tuner = Tuner::new(js).unwrap();
    let worker = Tuner::new(
        spec.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
            .unwrap(),
    )
    .unwrap();
    let genes = tuner.genes();
    let mut generations = 0;
    while !tuner.done() {
        let flat = tuner.ask().to_vec();
        let costs: Vec<f64> = flat
            .chunks(genes)
            .map(|x| worker.cost(js_array(x)).unwrap())
            .collect();
        tuner.tell(js_array(&costs)).unwrap();
        generations += 1;
    }
    assert_eq!(generations, 16);
    assert!(
        tuner.tell(js_array::<f64>(&[])).is_err(),
        "telling a finished tuning throws"
    );
    let result: serde_json::Value =
        serde_wasm_bindgen::from_value(tuner.result().unwrap()).unwrap();
    // The same as the native run of the same spec.
    let native_spec: smclab::tune::TuningSpec = serde_json::from_value(spec).unwrap();
    let t = smclab::tune::Tuning::new(native_spec).unwrap();
    let native = t.run(|pop| pop.iter().map(|x| t.cost(x)).collect(), |_| {});
    assert_eq!(result["best_cost"].as_f64().unwrap(), native.best_cost);
    assert_eq!(result["history"].as_array().unwrap().len(), 16);
    // A bad spec throws its named error.
    let mut bad = specs["tune-sphere-4d"].clone();
    bad["population"] = serde_json::json!(1);
    let e = Tuner::new(
        bad.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
            .unwrap(),
    )
    .err()
    .unwrap();
    assert_eq!(field(&e), "population");
}

#[wasm_bindgen_test]
fn lessons_reach_js_and_a_goal_is_checked_on_a_wasm_summary() {
    let all: Vec<serde_json::Value> = serde_wasm_bindgen::from_value(lessons().unwrap()).unwrap();
    assert_eq!(all.len(), smclab::lesson::builtin::FILES.len());
    let lesson = all.iter().find(|l| l["id"] == "vss-gao-band").unwrap();
    let step = &lesson["steps"][0];
    let goal = step["goal"]
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap();
    let run = |edits: &[(&str, serde_json::Value)]| {
        let mut sim = Simulation::new(config_js("vss-double-integrator-gao", edits)).unwrap();
        sim.run();
        sim.summary().unwrap()
    };
    let report = |summary, changed: Vec<String>| -> serde_json::Value {
        serde_wasm_bindgen::from_value(
            check_goal(goal.clone(), summary, js_array(&changed)).unwrap(),
        )
        .unwrap()
    };
    assert_eq!(report(run(&[]), vec![])["met"], false);
    let solved = report(
        run(&[("controller.eps", 0.02.into())]),
        vec!["controller.eps".into()],
    );
    assert_eq!(solved["met"], true, "{solved}");
    let outside = report(
        run(&[("controller.eps", 0.02.into())]),
        vec!["period".into()],
    );
    assert_eq!(outside["outside"], serde_json::json!(["period"]));
    // A course author's file: read and validated, with a named error when it is wrong.
    let mut bad = lesson.clone();
    bad["steps"][0]["preset"] = "example1".into();
    let js = bad
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap();
    let e = read_lesson(js).unwrap_err();
    assert!(message(e).starts_with("steps.0.preset must name a preset of the vss lab"));
    let js = lesson
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap();
    assert!(read_lesson(js).is_ok());
}

#[wasm_bindgen_test]
fn a_running_simulation_takes_a_live_change_and_refuses_a_restart_field() {
    let mut sim = Simulation::new(config_js("example1", &[])).unwrap();
    sim.advance(1.0);
    let t = sim.time();
    sim.retune(config_js(
        "example1",
        &[("controller.gamma_f", 100.0.into())],
    ))
    .unwrap();
    assert_eq!(sim.time(), t);
    let e = sim
        .retune(config_js("example1", &[("plant.j", 0.5.into())]))
        .unwrap_err();
    assert_eq!(field(&e), "plant.j");
    assert!(message(e).contains("changes only with a restart"));
    sim.run();
    assert!(sim.finished());
}

#[wasm_bindgen_test]
fn a_step_past_rk4s_stability_limit_is_named_in_the_outcome_and_rosenbrock_runs_it() {
    // Issue 27: Example 2 with its epsilons at a quarter, through the binding as the page
    // runs it: the fixed step stops by name; the linearly implicit method runs to the end.
    let quarter = [
        ("t_end", serde_json::json!(4.0)),
        ("controller.eps1", serde_json::json!(12.5)),
        ("controller.eps2", serde_json::json!(25.0)),
        ("controller.eps3", serde_json::json!(12.5)),
        ("controller.eps4", serde_json::json!(12.5)),
    ];
    let mut fixed = quarter.to_vec();
    fixed.push(("integrator.method", serde_json::json!("rk4")));
    let mut sim = Simulation::new(config_js("example2", &fixed)).unwrap();
    sim.run();
    let s: serde_json::Value = serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
    assert_eq!(s["outcome"]["status"], "step_past_stability_limit");
    assert!(s["outcome"]["lambda_dt"].as_f64().unwrap() > 2.785);
    let mut edits = quarter.to_vec();
    edits.push(("integrator.method", serde_json::json!("rosenbrock")));
    let mut sim = Simulation::new(config_js("example2", &edits)).unwrap();
    sim.run();
    let s: serde_json::Value = serde_wasm_bindgen::from_value(sim.summary().unwrap()).unwrap();
    assert_eq!(s["outcome"]["status"], "completed");
    assert_eq!(s["envelope_violations"], 0);
}
