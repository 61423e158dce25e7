//! Tuning by a genetic algorithm (issue 12): the optimiser on the test functions, its
//! baseline, determinism whatever the threads, a tuned example, and the spec's named errors.

use serde_json::{json, Value};
use smclab::tune::{builtin, Tuning, TuningSpec};

/// The spec `name` with `edits` applied to its JSON.
fn spec(name: &str, edits: &[(&str, Value)]) -> TuningSpec {
    let mut v = serde_json::to_value(builtin::find(name).unwrap()).unwrap();
    for (path, value) in edits {
        smclab::shell::config::set_path(&mut v, path, value.clone()).unwrap();
    }
    serde_json::from_value(v).unwrap()
}

fn genes(n: usize, lo: f64, hi: f64) -> Value {
    json!((0..n)
        .map(|i| json!({"path": format!("x{i}"), "min": lo, "max": hi}))
        .collect::<Vec<_>>())
}

/// Runs a tuning on one thread.
fn tune(s: TuningSpec) -> smclab::tune::TuneResult {
    let t = Tuning::new(s).unwrap();
    t.run(|pop| pop.iter().map(|x| t.cost(x)).collect(), |_| {})
}

fn distance_to_ones(r: &smclab::tune::TuneResult) -> f64 {
    r.best_genes
        .values()
        .map(|v| (v.as_f64().unwrap() - 1.0).abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_ga_finds_the_sphere_minimum_in_2_to_4_dimensions() {
    // Tolerance: cost below 1e-4 and every gene within 0.01 of the minimum at all ones.
    for n in 2..=4 {
        let r = tune(spec("tune-sphere-4d", &[("genes", genes(n, -5.0, 5.0))]));
        assert!(r.best_cost < 1e-4, "{n}-d: cost {}", r.best_cost);
        assert!(distance_to_ones(&r) < 0.01, "{n}-d: {:?}", r.best_genes);
    }
}

#[test]
fn the_ga_finds_the_rosenbrock_minimum_in_2_to_4_dimensions() {
    // Tolerance: cost below 1e-2 and every gene within 0.1 of the minimum at all ones (the
    // curved valley is the GA's hard case).
    for n in 2..=4 {
        let r = tune(spec(
            "tune-rosenbrock-4d",
            &[("genes", genes(n, -2.0, 2.0))],
        ));
        assert!(r.best_cost < 1e-2, "{n}-d: cost {}", r.best_cost);
        assert!(distance_to_ones(&r) < 0.1, "{n}-d: {:?}", r.best_genes);
    }
}

#[test]
fn random_search_with_as_many_evaluations_does_worse() {
    for name in ["tune-sphere-4d", "tune-rosenbrock-4d"] {
        let ga = tune(spec(name, &[]));
        let random = tune(spec(name, &[("method", json!("random"))]));
        assert_eq!(
            ga.history.last().unwrap().evaluations,
            random.history.last().unwrap().evaluations
        );
        assert!(
            ga.best_cost < 0.01 * random.best_cost,
            "{name}: GA {} against random {}",
            ga.best_cost,
            random.best_cost
        );
    }
}

#[test]
fn the_history_is_monotone_and_counts_the_evaluations() {
    let r = tune(spec("tune-sphere-4d", &[("generations", json!(20))]));
    assert_eq!(r.history.len(), 21);
    for (g, w) in r.history.iter().enumerate() {
        assert_eq!(w.generation, g);
        assert_eq!(w.evaluations, 40 * (g + 1));
    }
    for w in r.history.windows(2) {
        assert!(w[1].best <= w[0].best);
    }
    assert_eq!(r.history.last().unwrap().best, r.best_cost);
}

#[test]
fn tuning_example1_lowers_its_cost_below_the_presets() {
    let r = tune(spec(
        "tune-example1-gains",
        &[("population", json!(8)), ("generations", json!(3))],
    ));
    let base = r.base_cost.unwrap();
    assert!(
        r.best_cost < base,
        "tuned {} against the preset's {base}",
        r.best_cost
    );
    // The best configuration carries the best genes and runs to the same cost.
    let config = r.best_config.clone().unwrap();
    for (path, v) in &r.best_genes {
        let mut at = &config;
        for part in path.split('.') {
            at = match part.parse::<usize>() {
                Ok(i) => &at[i],
                Err(_) => &at[part],
            };
        }
        assert_eq!(at, v, "{path}");
    }
}

#[test]
fn bad_specs_are_refused_by_name() {
    let refuse = |edits: &[(&str, Value)]| {
        let s = spec("tune-example1-gains", edits);
        Tuning::new(s).expect_err("refused").to_string()
    };
    assert_eq!(
        refuse(&[("genes", json!([]))]),
        "genes must list 1 to 64 genes, got 0"
    );
    assert!(refuse(&[("genes.0.max", json!(50))]).starts_with("genes.0.max must be > genes.0.min"));
    assert!(
        refuse(&[("genes.0.min", json!(-1))]).starts_with("genes.0.min must be > 0 on a log scale")
    );
    assert!(refuse(&[("population", json!(1))]).starts_with("population must be in [2, 10000]"));
    assert!(refuse(&[("elites", json!(12))]).starts_with("elites must be below the population"));
    assert!(refuse(&[("generations", json!(1_000_000))]).starts_with("generations must"));
    assert_eq!(
        refuse(&[("base", json!("example9"))]),
        "base must be a preset name or a configuration; no preset is called \"example9\""
    );
    // A gene whose range the configuration refuses is named with the value.
    let e = refuse(&[(
        "genes.1",
        json!({"path": "dt", "min": 1e-9, "max": 1e-5, "log": true}),
    )]);
    assert!(
        e.starts_with("genes.1 dt = 0.000000001 gives: dt must give at most"),
        "{e}"
    );
    let e = refuse(&[(
        "genes.1",
        json!({"path": "controller.theta_f0", "min": -500.0, "max": 0.0}),
    )]);
    assert!(
        e.starts_with("genes at the middle of their ranges give: controller.theta_f0"),
        "{e}"
    );
    let e = refuse(&[("genes.0.path", json!("controller.no_such_field"))]);
    assert!(
        e.starts_with("genes ") && e.contains("controller.no_such_field"),
        "{e}"
    );
}

#[test]
fn tuning_the_fuzzy_abs_scaling_lowers_the_mean_stopping_distance() {
    let r = tune(spec("tune-abs-fuzzy-scaling", &[]));
    let base = r.base_cost.unwrap();
    assert!(
        r.best_cost < base,
        "tuned {} against the preset's {base}",
        r.best_cost
    );
    // The mean stopping distance over dry, wet and snow falls with it.
    let mean_distance = |config: &Value| {
        ["asphalt_dry", "asphalt_wet", "snow"]
            .iter()
            .map(|s| {
                let mut c = config.clone();
                smclab::shell::config::set_path(&mut c, "road.0.surface", json!(s)).unwrap();
                let smclab::shell::config::LabConfig::Abs(c) =
                    smclab::shell::config::LabConfig::from_value(c).unwrap()
                else {
                    unreachable!()
                };
                let mut sim = smclab::abs::AbsSim::new(&c).unwrap();
                sim.run();
                sim.summary().stopping_distance_m.unwrap()
            })
            .sum::<f64>()
            / 3.0
    };
    let preset = smclab::shell::presets::find("abs-dry-fuzzy")
        .unwrap()
        .config
        .to_value();
    let (before, after) = (
        mean_distance(&preset),
        mean_distance(r.best_config.as_ref().unwrap()),
    );
    assert!(after < before, "{after} m against {before} m");
}

#[test]
fn a_cost_over_several_seeds_is_their_mean() {
    let with = |seeds: Value| {
        let s = spec(
            "tune-example1-gains",
            &[
                ("base", json!("example2")),
                ("set", json!({"t_end": 0.2})),
                ("cost.seeds", seeds),
                (
                    "genes",
                    json!([{"path": "controller.gamma_f", "min": 1000.0, "max": 9000.0}]),
                ),
            ],
        );
        Tuning::new(s).unwrap().cost(&[0.5])
    };
    let (a, b, both) = (with(json!([1])), with(json!([2])), with(json!([1, 2])));
    assert_ne!(a, b);
    assert!((both - 0.5 * (a + b)).abs() <= 1e-15 * both.abs());
}

#[test]
fn the_abs_cost_names_a_bad_surface() {
    let s = spec(
        "tune-abs-fuzzy-scaling",
        &[("cost.surfaces", json!(["asphalt_dry", "gravel"]))],
    );
    assert_eq!(
        Tuning::new(s).expect_err("refused").to_string(),
        "cost.surfaces.1 must be a built-in surface, got \"gravel\""
    );
    let s = spec("tune-abs-fuzzy-scaling", &[("cost.surfaces", json!([]))]);
    assert!(Tuning::new(s)
        .expect_err("refused")
        .to_string()
        .starts_with("cost.surfaces must list 1 to 7 surfaces"));
}

#[test]
fn tuning_gaos_reaching_law_trades_reaching_steps_for_chattering() {
    let s: TuningSpec = serde_json::from_value(json!({
        "base": "vss-dc-motor-gao",
        "genes": [
            {"path": "controller.q", "min": 0.5, "max": 50.0, "log": true},
            {"path": "controller.eps", "min": 0.05, "max": 20.0, "log": true}
        ],
        "cost": {"kind": "vss", "chatter_weight": 10.0},
        "population": 12, "generations": 6
    }))
    .unwrap();
    let r = tune(s);
    let base = r.base_cost.unwrap();
    assert!(
        r.best_cost < 0.5 * base,
        "tuned {} against the preset's {base}",
        r.best_cost
    );
    // The cost is the reaching step plus 10 x the chattering amplitude of the best run.
    let config = smclab::shell::config::LabConfig::from_value(r.best_config.unwrap()).unwrap();
    let mut run = smclab::shell::LabRun::new(&config).unwrap();
    run.run();
    let s = run.summary();
    let cost =
        s["reaching_step"].as_f64().unwrap() + 10.0 * s["u_chatter_amplitude"].as_f64().unwrap();
    assert!(
        (cost - r.best_cost).abs() < 1e-9 * cost,
        "{cost} against {}",
        r.best_cost
    );
}

#[test]
fn every_built_in_spec_is_listed_and_valid() {
    // The page's Tune panel offers what `NAMES` lists: one spec for each lab at least.
    for name in builtin::NAMES {
        let s = builtin::find(name).unwrap_or_else(|| panic!("{name} is listed but not built"));
        Tuning::new(s).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    for lab in ["example1", "abs-dry-fuzzy", "vss-double-integrator-gao"] {
        assert!(
            builtin::NAMES
                .iter()
                .any(|n| builtin::find(n).unwrap().base == Some(json!(lab))),
            "no built-in spec tunes {lab}"
        );
    }
}

#[test]
fn the_built_in_vss_tuning_lowers_its_cost_tenfold() {
    let r = tune(spec("tune-vss-gao-reaching", &[]));
    let base = r.base_cost.unwrap();
    assert!(
        r.best_cost < 0.1 * base,
        "tuned {} against the preset's {base}",
        r.best_cost
    );
}

#[test]
fn the_start_individual_is_the_base_itself_so_the_best_is_never_worse() {
    // A log gene's round trip exp(ln(v)) moved the fuzzy law's 0.2 by an ulp, and the ABS stop
    // then differed (1.04154 against the base's 1.04114 on the page): the start's genes now
    // give the base's own values exactly.
    for name in [
        "tune-abs-fuzzy-scaling",
        "tune-example1-gains",
        "tune-vss-gao-reaching",
    ] {
        let tuning = smclab::tune::Tuning::new(smclab::tune::builtin::find(name).unwrap()).unwrap();
        let start = tuning.start().expect("a base");
        assert_eq!(tuning.cost(&start), tuning.base_cost().unwrap(), "{name}");
        let config = tuning.config_of(&start).unwrap();
        let spec = smclab::tune::builtin::find(name).unwrap();
        let base = smclab::shell::presets::find(spec.base.unwrap().as_str().unwrap())
            .unwrap()
            .config
            .to_value();
        for g in &tuning.spec().genes {
            assert_eq!(
                smclab::form::value_at(&config, &g.path),
                smclab::form::value_at(&base, &g.path),
                "{name} {}",
                g.path
            );
        }
    }
}

#[test]
fn the_built_in_esc_tuning_keeps_the_series_passing_with_less_braking() {
    // tune-esc (issue 30, item 5): controller II's mu, lambda, the threshold and M_max on the
    // whole FMVSS 126 series. The base passes every run, so its cost is the yaw ratios plus
    // 1e-4 per bar s of ESC braking; the tuning must keep every run passing and lower it.
    let r = tune(spec("tune-esc", &[]));
    let base = r.base_cost.unwrap();
    assert!(
        r.best_cost < 0.7 * base,
        "tuned {} against the preset's {base}",
        r.best_cost
    );
    let config =
        smclab::shell::registry::LabConfig::from_value(r.best_config.clone().unwrap()).unwrap();
    let mut run = smclab::shell::LabRun::new(&config).unwrap();
    run.run();
    let s = run.summary();
    assert_eq!(s["fmvss"]["pass"], true, "{}", s["fmvss"]);
    assert_eq!(s["fmvss"]["failed_runs"], 0);
    // The cost is the summary's own: the ratios' mean plus the braking.
    let runs = s["fmvss"]["runs"].as_array().unwrap();
    let ratios: f64 = runs
        .iter()
        .map(|x| {
            x["yaw_ratio_1_0s"].as_f64().unwrap().abs()
                + x["yaw_ratio_1_75s"].as_f64().unwrap().abs()
        })
        .sum::<f64>()
        / runs.len() as f64;
    let cost = ratios + 1e-4 * s["esc"]["brake_bar_s"].as_f64().unwrap();
    assert!(
        (cost - r.best_cost).abs() < 1e-9 * cost,
        "{cost} against {}",
        r.best_cost
    );
}
