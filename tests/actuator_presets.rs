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
        rows_near_the_bound(&off_sim) * 10 > off_sim.trace().len(),
        "the laws as written wind up to the bound (over a tenth of the run)"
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

/// Recorded rows in which some theta component is within 1 % of its bounds' range of one, and
/// the number of times a component arrives at a bound (a row near it after one that was not):
/// chattering on a bound shows as many arrivals.
fn bound_contacts(sim: &smclab::tracking::TrackingSim, f: [f64; 2], g: [f64; 2]) -> [usize; 2] {
    let tr = sim.trace();
    let mut any_near = vec![false; tr.len()];
    let mut arrivals = 0;
    for (i, name) in tr.names().iter().enumerate() {
        let [lo, hi] = match name {
            n if n.starts_with("theta_f") => f,
            n if n.starts_with("theta_g") => g,
            _ => continue,
        };
        let tol = 0.01 * (hi - lo);
        let near: Vec<bool> = tr
            .column(i)
            .unwrap()
            .iter()
            .map(|v| *v <= lo + tol || *v >= hi - tol)
            .collect();
        for (a, n) in any_near.iter_mut().zip(&near) {
            *a |= n;
        }
        arrivals += near.windows(2).filter(|w| w[1] && !w[0]).count();
    }
    [any_near.iter().filter(|n| **n).count(), arrivals]
}

#[test]
fn on_the_limited_pendulum_the_protections_lower_the_error_and_stay_off_the_bounds() {
    // The premise: unlimited, the pendulum's start asks for far more than the limit of 4.
    let (_, free) = run(&preset("pendulum", &[]));
    assert!(
        free.max_abs_u > 20.0,
        "the unlimited start asks for {}",
        free.max_abs_u
    );
    let bounds = ([-20.0, 20.0], [1.0, 2.0]);
    let (off_sim, off) = run(&preset("pendulum-limited-off", &[]));
    let [off_rows, _] = bound_contacts(&off_sim, bounds.0, bounds.1);
    // As written, some component is within 1 % of a bound in most recorded rows (1,116 of
    // 2,001 rows; on a bound in 224: the docs' figures).
    let rows = off_sim.trace().len();
    assert!(
        off_rows > rows / 2,
        "as written the parameters wind up: {off_rows} of {rows}"
    );
    for name in ["pendulum-limited-freeze", "pendulum-limited-modified"] {
        let (sim, s) = run(&preset(name, &[]));
        assert!(sim
            .trace()
            .column_by_name("u")
            .unwrap()
            .iter()
            .all(|u| u.abs() <= 4.0));
        // The first half second is the initial error and the saturated transient, the same
        // in every lane; after it the protected parameters track better.
        let (e, e_off) = (
            s.max_abs_e_after_0_5s.unwrap(),
            off.max_abs_e_after_0_5s.unwrap(),
        );
        assert!(
            e < 0.5 * e_off,
            "{name}: max |e| after 0.5 s {e} against {e_off}"
        );
        assert!(s.rms_e.unwrap() < 1.05 * off.rms_e.unwrap(), "{name}");
        assert_eq!(
            bound_contacts(&sim, bounds.0, bounds.1),
            [0, 0],
            "{name}: every theta stays off its bounds, so none chatters at them"
        );
        assert_eq!(s.outcome, smclab::outcome::Outcome::Completed);
    }
}
