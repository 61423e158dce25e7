//! One property test per theorem: random designs within the theorems' assumptions, on the
//! report's electric drive (51). For each, the projection (14)-(16) keeps every parameter
//! within its bounds at every recorded row, and sigma stays inside the envelope of Theorem 1
//! (31) (controller I) or Theorem 2 (49) (controller II) from start to end.
//!
//! "Within the assumptions": the fuzzy sets and the plant of Examples 1 and 2, for which the
//! best fit's worst-case error lies within `d_f` (assumption (21), with (40) for controller
//! II: the run's own `assumption_21` must read `holds`, else the case is discarded); `|eta|
//! <= d`; and gains for which the fixed step stays inside RK4's stability region on the sigma
//! mode (the epsilons at 50 or more at `dt = 2e-5`; below that see issue 27's guard).

mod common;

use proptest::prelude::*;
use serde_json::json;
use smclab::outcome::Outcome;
use smclab::tracking::worst_case_fit::Assumption;
use smclab::tracking::TrackingSim;

/// Runs preset `name` with `edits` to its end and checks both claims; `bounds` names the
/// parameter columns (`theta_f` for `theta_f1`, `theta_f2`, ...) and their bounds.
fn check(
    name: &str,
    edits: &[(&str, serde_json::Value)],
    bounds: &[(&str, [f64; 2])],
) -> Result<(), TestCaseError> {
    let config = common::preset(name, edits);
    let mut sim = TrackingSim::new(&config).expect("a valid design");
    sim.run();
    let s = sim.summary();
    prop_assume!(s.assumption_21 == Some(Assumption::Holds));
    prop_assert_eq!(sim.outcome(), Outcome::Completed, "{:?}", edits);
    prop_assert_eq!(
        s.envelope_violations,
        Some(0),
        "{:?}: sigma left (31)/(49)",
        edits
    );
    let trace = sim.trace();
    let mut columns = 0;
    for (i, col) in trace.names().iter().enumerate() {
        let Some(&(_, [lo, hi])) = bounds.iter().find(|(p, _)| {
            col.strip_prefix(p)
                .is_some_and(|n| n.chars().all(|c| c.is_ascii_digit()))
        }) else {
            continue;
        };
        columns += 1;
        let values = trace.column(i).expect("a column");
        for (row, &v) in values.iter().enumerate() {
            prop_assert!(
                (lo..=hi).contains(&v),
                "{edits:?}: {col} = {v} at row {row}, outside [{lo}, {hi}]"
            );
        }
    }
    prop_assert!(columns >= 12, "{columns} parameter columns checked");
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    /// Theorem 1: controller I (27), (25), (33) on the drive with g = 100 known.
    #[test]
    fn theorem_1_controller_i_keeps_theta_in_bounds_and_sigma_in_31(
        gamma_f in 200.0..8000.0f64,
        mu in 20.0..400.0f64,
        eps1 in 50.0..200.0f64,
        eps2 in 50.0..200.0f64,
        s in 10.0..60.0f64,
        x0 in -0.5..0.5f64,
        theta_f0 in -150.0..150.0f64,
    ) {
        let edits = [
            ("t_end", json!(1.0)),
            ("controller.gamma_f", json!(gamma_f)),
            ("controller.mu", json!(mu)),
            ("controller.eps1", json!(eps1)),
            ("controller.eps2", json!(eps2)),
            ("controller.s", json!([s])),
            ("controller.theta_f0", json!(theta_f0)),
            ("plant.x0", json!([x0, 0.0])),
        ];
        check("example1", &edits, &[("theta_f", [-200.0, 200.0])])?;
    }

    /// Theorem 2: controller II (44), (48), (50), f and g unknown, random |eta| <= 100.
    #[test]
    fn theorem_2_controller_ii_keeps_theta_in_bounds_and_sigma_in_49(
        gamma_f in 200.0..8000.0f64,
        gamma_g in 50.0..2000.0f64,
        mu in 20.0..400.0f64,
        eps1 in 50.0..200.0f64,
        eps2 in 100.0..200.0f64,
        eps3 in 50.0..200.0f64,
        eps4 in 50.0..200.0f64,
        x0 in -0.5..0.5f64,
        theta_g0 in 60.0..150.0f64,
        seed in 1u64..1000,
    ) {
        let edits = [
            ("t_end", json!(1.0)),
            ("seed", json!(seed)),
            ("controller.gamma_f", json!(gamma_f)),
            ("controller.gamma_g", json!(gamma_g)),
            ("controller.mu", json!(mu)),
            ("controller.eps1", json!(eps1)),
            ("controller.eps2", json!(eps2)),
            ("controller.eps3", json!(eps3)),
            ("controller.eps4", json!(eps4)),
            ("controller.theta_g0", json!(theta_g0)),
            ("plant.x0", json!([x0, 0.0])),
        ];
        check(
            "example2",
            &edits,
            &[("theta_f", [-200.0, 200.0]), ("theta_g", [50.0, 150.0])],
        )?;
    }
}
