//! Differential evolution and CMA-ES as tuning methods (issue 24, item 9), on the built-in
//! test functions at their budgets (4,040 evaluations of the 4-d sphere, 40,100 of the 4-d
//! Rosenbrock function), median and range over seeds 1 to 5, against scipy's
//! `differential_evolution` at the same budgets (medians 1.7e-19 and 0).

use smclab::tune::{builtin, Method, Tuning};

/// The best costs of `method` on `name` over seeds 1 to 5, sorted.
fn best_costs(name: &str, method: Method) -> Vec<f64> {
    let mut costs: Vec<f64> = (1..=5)
        .map(|seed| {
            let mut spec = builtin::find(name).unwrap();
            spec.method = method;
            spec.seed = seed;
            let tuning = Tuning::new(spec).unwrap();
            let r = tuning.run(|pop| pop.iter().map(|x| tuning.cost(x)).collect(), |_| {});
            let budget = r.history.last().unwrap().evaluations;
            let spec = builtin::find(name).unwrap();
            assert!(budget <= spec.population * (spec.generations + 1));
            r.best_cost
        })
        .collect();
    costs.sort_by(f64::total_cmp);
    costs
}

#[test]
fn cma_es_is_within_10_times_of_scipys_differential_evolution_on_both_test_functions() {
    // Measured: sphere median 1.0e-24 (4.7e-25 to 3.6e-24); Rosenbrock 0 on every seed.
    let sphere = best_costs("tune-sphere-4d", Method::CmaEs);
    assert!(sphere[2] <= 1.7e-18, "{sphere:?}");
    let rosenbrock = best_costs("tune-rosenbrock-4d", Method::CmaEs);
    assert_eq!(rosenbrock[2], 0.0, "{rosenbrock:?}");
}

#[test]
fn differential_evolution_closes_in_on_both_minima() {
    // Measured: sphere median 2.5e-15 (2.3e-16 to 4.3e-14), Rosenbrock 7.2e-29 (4.1e-30 to
    // 4.5e-28): without scipy's final local polish it stops short of scipy on the sphere.
    let sphere = best_costs("tune-sphere-4d", Method::DifferentialEvolution);
    assert!(sphere[2] < 1e-13 && sphere[4] < 1e-12, "{sphere:?}");
    let rosenbrock = best_costs("tune-rosenbrock-4d", Method::DifferentialEvolution);
    assert!(
        rosenbrock[2] < 1e-26 && rosenbrock[4] < 1e-24,
        "{rosenbrock:?}"
    );
}

#[test]
fn both_beat_random_search_at_equal_evaluations_and_refuse_a_population_below_4() {
    for name in ["tune-sphere-4d", "tune-rosenbrock-4d"] {
        let random = best_costs(name, Method::Random);
        for method in [Method::DifferentialEvolution, Method::CmaEs] {
            assert!(best_costs(name, method)[4] < random[0], "{name} {method:?}");
        }
    }
    let mut spec = builtin::find("tune-sphere-4d").unwrap();
    spec.method = Method::CmaEs;
    spec.population = 3;
    let e = Tuning::new(spec).unwrap_err().to_string();
    assert!(
        e.starts_with("population must be at least 4 for cma_es"),
        "{e}"
    );
    let spec: smclab::tune::TuningSpec = serde_json::from_value(serde_json::json!({
        "genes": [{"path": "x0", "min": -1.0, "max": 1.0}],
        "cost": {"kind": "sphere"}, "method": "differential_evolution",
        "population": 8, "generations": 3
    }))
    .unwrap();
    assert_eq!(spec.method, Method::DifferentialEvolution);
}

/// Issue 24, item 9: the genetic algorithm with extended line recombination and self-adaptive
/// mutation meets the issue's targets at the same budgets: the 4-d sphere at or below 1e-8 and
/// Rosenbrock at or below 1e-3 (median of seeds 1 to 5). Measured: sphere 1.4e-15 (3.4e-17 to
/// 1.9e-14), Rosenbrock 2.0e-10 (8.4e-12 to 4.9e-7); with SBX and polynomial mutation before,
/// 2.3e-5 and 4.0e-2.
#[test]
fn the_genetic_algorithm_meets_the_issues_targets_on_both_test_functions() {
    let sphere = best_costs("tune-sphere-4d", Method::Ga);
    assert!(sphere[2] <= 1e-8, "{sphere:?}");
    let rosenbrock = best_costs("tune-rosenbrock-4d", Method::Ga);
    assert!(rosenbrock[2] <= 1e-3, "{rosenbrock:?}");
    assert!(
        sphere[4] <= 1e-8 && rosenbrock[4] <= 1e-3,
        "every seed: {sphere:?} {rosenbrock:?}"
    );
    let random = best_costs("tune-rosenbrock-4d", Method::Random);
    assert!(
        rosenbrock[4] < random[0],
        "{rosenbrock:?} against {random:?}"
    );
}

/// On `tune-example1-gains` (108 evaluations of 2 s of Example 1) the genetic algorithm beats
/// random search at equal evaluations on the median of seeds 1 to 5 (measured: 1.177e-8, from
/// 1.038e-8 to 1.265e-8, against random's 1.361e-8, from 1.295e-8 to 1.687e-8).
#[test]
fn the_genetic_algorithm_beats_random_search_on_the_examples_gains() {
    let ga = best_costs("tune-example1-gains", Method::Ga);
    let random = best_costs("tune-example1-gains", Method::Random);
    assert!(ga[2] < random[2], "GA {ga:?} against random {random:?}");
}
