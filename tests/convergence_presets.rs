//! Parameter convergence and the report's claims not shown by Examples 1 and 2 (issue 10,
//! part 4): theta* and ||theta - theta*||, persistent excitation, Theorem 1(ii), the
//! envelope's tightness and the epsilons' trade-off.

mod common;

use common::{preset, run};
use serde_json::json;

#[test]
fn an_exciting_reference_brings_theta_to_theta_star_and_a_poor_one_does_not() {
    let (_, rich) = run(&preset("convergence-rich", &[]));
    let (a, b) = (
        rich.param_error_initial.unwrap(),
        rich.param_error_final.unwrap(),
    );
    assert!(b < 0.35 * a, "rich: {a} -> {b}");
    let (_, poor) = run(&preset("convergence-poor", &[]));
    let (c, d) = (
        poor.param_error_initial.unwrap(),
        poor.param_error_final.unwrap(),
    );
    assert!(d > 0.9 * c, "poor: {c} -> {d}");
    // Both track well: a good error says nothing of the parameters (Friedland, quoted in the
    // report's section 6).
    assert!(poor.max_abs_e_after_0_5s.unwrap() < 1e-3);
    assert!(rich.max_abs_e_after_0_5s.unwrap() < 2e-3);
}

#[test]
fn example2s_theta_g_stays_far_from_g_without_excitation() {
    // The observation: example2's theta_g ends in [145.7, 149.9] while g = 100.
    let (sim, s) = run(&preset("example2", &[]));
    let theta_g = s.theta_g_final.unwrap();
    assert!(theta_g.iter().all(|g| *g > 140.0));
    let star = sim.theta_star().unwrap();
    assert!(
        star[1].iter().all(|g| (g - 100.0).abs() < 1e-6),
        "theta_g* = g = 100"
    );
}

#[test]
fn theorem_ii_the_error_goes_to_zero_when_f_is_in_the_basis() {
    let (sim, s) = run(&preset("theorem-ii", &[]));
    assert_eq!(s.envelope_violations, Some(0));
    let t = sim.trace().column_by_name("t").unwrap();
    let e = sim.trace().column_by_name("e").unwrap();
    let max_in = |lo: f64, hi: f64| {
        t.iter()
            .zip(e)
            .filter(|(t, _)| **t >= lo && **t < hi)
            .map(|(_, e)| e.abs())
            .fold(0.0, f64::max)
    };
    let (first, last) = (max_in(0.0, 1.0), max_in(19.0, 20.1));
    assert!(last < 1e-2 * first, "first second {first}, last {last}");
    // theta* is theta_true (the fit recovers a function in the basis) and theta approaches it.
    assert!(s.param_error_final.unwrap() < 0.05 * s.param_error_initial.unwrap());
}

#[test]
fn the_envelope_is_nearly_tight_through_a_transient() {
    let (sim, s) = run(&preset("envelope-tight", &[]));
    assert_eq!(s.envelope_violations, Some(0));
    assert!(
        s.envelope_peak_ratio.unwrap() > 0.95,
        "{:?}",
        s.envelope_peak_ratio
    );
    // Two milliseconds in, sigma^2 is still within a factor 2.5 of the bound.
    let tr = sim.trace();
    let (t, sigma, bound) = (
        tr.column_by_name("t").unwrap(),
        tr.column_by_name("sigma").unwrap(),
        tr.column_by_name("bound").unwrap(),
    );
    let k = t.iter().position(|t| *t >= 2e-3).unwrap();
    assert!(
        sigma[k] * sigma[k] / bound[k] > 0.4,
        "{}",
        sigma[k] * sigma[k] / bound[k]
    );
    // Example 1 itself stays far inside (starting on the reference).
    let (_, ex1) = run(&preset("example1", &[]));
    assert!(ex1.envelope_peak_ratio.unwrap() < 0.01);
}

#[test]
fn smaller_epsilons_give_a_smaller_error_and_a_larger_gain() {
    let at = |factor: f64| {
        let (_, s) = run(&preset(
            "example1",
            &[
                ("controller.eps1", json!(50.0 * factor)),
                ("controller.eps2", json!(50.0 * factor)),
                ("t_end", json!(2.0)),
            ],
        ));
        (s.max_abs_e_after_0_5s.unwrap(), s.max_k_s)
    };
    let (small_e, small_k) = at(0.25);
    let (mid_e, mid_k) = at(1.0);
    let (big_e, big_k) = at(4.0);
    assert!(
        small_e < mid_e && mid_e < big_e,
        "{small_e} {mid_e} {big_e}"
    );
    assert!(
        small_k > mid_k && mid_k > big_k,
        "{small_k} {mid_k} {big_k}"
    );
}

#[test]
fn new_fields_give_named_errors() {
    let cases: &[(&str, &str, serde_json::Value, &str)] = &[
        (
            "convergence-rich",
            "reference.sines",
            json!([]),
            "reference.sines must list 1 to 64 [amplitude, omega] pairs, got 0",
        ),
        (
            "convergence-rich",
            "reference.sines",
            json!([[1.0, 1e9]]),
            "reference.sines.0.1 must be in [-10000, 10000], got 1000000000",
        ),
        (
            "convergence-rich",
            "reference.sines",
            json!([[1.0]]),
            "reference.sines.0 is invalid",
        ),
        (
            "theorem-ii",
            "plant.basis_theta",
            json!([1.0, 2.0]),
            "plant.basis_theta must have one value per fuzzy rule (12), got 2",
        ),
        (
            "theorem-ii",
            "plant.basis_g",
            json!(-1.0),
            "plant.basis_g must be > 0, got -1",
        ),
        (
            "example1-limited-freeze",
            "controller.anti_windup",
            json!("clamp"),
            "controller.anti_windup is invalid: unknown variant",
        ),
    ];
    for (name, path, value, want) in cases {
        let mut v = smclab::shell::presets::find(name)
            .unwrap()
            .config
            .to_value();
        smclab::shell::config::set_path(&mut v, path, value.clone()).unwrap();
        let e = smclab::LabConfig::from_value(v)
            .and_then(|c| c.validate())
            .unwrap_err();
        assert!(e.to_string().starts_with(want), "{path}: got `{e}`");
    }
    // The fuzzy-basis plant needs shoulder-triangle sets.
    let mut v = smclab::shell::presets::find("theorem-ii")
        .unwrap()
        .config
        .to_value();
    v["fuzzy"]["inputs"][0]
        .as_object_mut()
        .unwrap()
        .remove("centres");
    v["fuzzy"]["inputs"][0]["sets"] = json!([{"triangle": [-3.0, 0.0, 3.0]}]);
    v["fuzzy"]["inputs"][0]
        .as_object_mut()
        .unwrap()
        .remove("labels");
    let e = smclab::LabConfig::from_value(v)
        .and_then(|c| c.validate())
        .unwrap_err();
    assert_eq!(e.field, "plant.kind", "{e}");
}
