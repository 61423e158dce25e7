//! Limited actuator authority (issue 10, part 3; report section 6): with |u| <= u_max the
//! adaptation laws wind the parameters up unless protected.

mod common;

use common::{preset, run};

/// Recorded rows in which some theta_f component is within 1 % of its bound of 200.
fn rows_near_the_bound(sim: &smclab::tracking::TrackingSim) -> usize {
    let tr = sim.trace();
    let cols: Vec<&[f64]> = tr
        .names()
        .iter()
        .enumerate()
        .filter(|(_, n)| n.starts_with("theta_f"))
        .map(|(i, _)| tr.column(i).unwrap())
        .collect();
    (0..tr.len())
        .filter(|&k| cols.iter().any(|c| c[k].abs() >= 198.0))
        .count()
}

#[test]
fn the_protections_stop_the_parameters_winding_up() {
    let (_, free) = run(&preset("example1", &[]));
    let unlimited = free.theta_f_final.unwrap();
    let (off_sim, off) = run(&preset("example1-limited-off", &[]));
    assert!(
        rows_near_the_bound(&off_sim) > 1000,
        "the laws as written wind up to the bound"
    );
    for name in ["example1-limited-freeze", "example1-limited-modified"] {
        let (sim, s) = run(&preset(name, &[]));
        assert_eq!(rows_near_the_bound(&sim), 0, "{name} stays off the bounds");
        // The parameters end where the unlimited run's do, not where the wound-up ones do.
        let theta = s.theta_f_final.unwrap();
        let gap = theta
            .iter()
            .zip(&unlimited)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            gap < 5.0,
            "{name}: {gap} from the unlimited run's parameters"
        );
        assert!(
            s.param_error_final.unwrap() < off.param_error_final.unwrap(),
            "{name}"
        );
        // The peak error is the actuator's own: the protection does not raise it.
        assert!(s.max_abs_e_after_0_5s.unwrap() < 1.01 * off.max_abs_e_after_0_5s.unwrap());
    }
}

#[test]
fn the_limit_is_respected_and_a_protection_without_a_limit_changes_nothing() {
    let (sim, _) = run(&preset("example1-limited-modified", &[]));
    let u = sim.trace().column_by_name("u").unwrap();
    assert!(u.iter().all(|u| u.abs() <= 6.0));
    let (_, plain) = run(&preset("example1", &[("t_end", serde_json::json!(1.0))]));
    let (_, unused) = run(&preset(
        "example1",
        &[
            ("t_end", serde_json::json!(1.0)),
            ("controller.anti_windup", serde_json::json!("freeze")),
        ],
    ));
    assert_eq!(plain.max_abs_e, unused.max_abs_e);
}

#[test]
fn on_the_pendulum_the_protections_lower_the_error_after_the_start() {
    // The pendulum's start asks for |u| up to 84; limited to 4, the laws as written wind up
    // during the first transient and track worse afterwards.
    let at = |mode: &str| {
        let (_, s) = run(&preset(
            "pendulum",
            &[
                ("controller.u_max", serde_json::json!(4.0)),
                ("controller.anti_windup", serde_json::json!(mode)),
            ],
        ));
        s.max_abs_e_after_0_5s.unwrap()
    };
    let (off, freeze, modified) = (at("off"), at("freeze"), at("modified"));
    assert!(
        freeze < 0.5 * off && modified < 0.5 * off,
        "off {off}, freeze {freeze}, modified {modified}"
    );
}
