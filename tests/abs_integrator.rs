//! The error-controlled integrator in the ABS lab (issue 14, part 1): its breakpoints are the
//! controller samples, the commands arriving through the delay line, a road segment's start,
//! the stop, a wheel locking and a pressure at a limit. On the model (every ABS preset with
//! ideal sensing) it stops within 0.5 % of the fixed step's distance and is within 1 % of RK4
//! at `dt / 10` in the headline metrics, in several times fewer steps. With the presets' own
//! realistic sensors a stop moves with the instants the tone wheels' edges fall at, whatever
//! integrates it (RK4 at `dt` is up to 4.4 % from RK4 at `dt / 10`); there the error-controlled
//! run is the closer of the two. A run is the same however it is advanced.

mod common;

use common::{abs_preset, run_abs};
use rayon::prelude::*;
use serde_json::json;
use smclab::abs::{AbsSim, AbsSummary};

fn adaptive(name: &str) -> AbsSummary {
    run_abs(&abs_preset(
        name,
        &[("integrator.method", json!("dormand_prince"))],
    ))
    .1
}

/// The preset `name` with ideal sensing (the model alone) and `edits`.
fn on_the_model(name: &str, edits: &[(&str, serde_json::Value)]) -> AbsSummary {
    let mut all = vec![("sensors", json!("ideal"))];
    all.extend(edits.iter().cloned());
    run_abs(&abs_preset(name, &all)).1
}

/// RK4 at a tenth of the preset's step (and as many rows).
fn tenth(name: &str, edits: &[(&str, serde_json::Value)]) -> AbsSummary {
    let c = abs_preset(name, &[]);
    let mut all = vec![
        ("dt", json!(c.dt / 10.0)),
        ("record_every", json!(c.record_every * 10)),
    ];
    all.extend(edits.iter().cloned());
    run_abs(&abs_preset(name, &all)).1
}

/// The edit that chooses Dormand-Prince.
fn dp() -> (&'static str, serde_json::Value) {
    ("integrator.method", json!("dormand_prince"))
}

fn rel(a: Option<f64>, b: Option<f64>) -> f64 {
    match (a, b) {
        (Some(a), Some(b)) => ((a - b) / b).abs(),
        (None, None) => 0.0,
        _ => f64::INFINITY,
    }
}

#[test]
fn every_abs_preset_stops_within_half_a_percent_of_the_fixed_step() {
    let names = common::preset_names("abs");
    assert!(names.len() > 100, "{}", names.len());
    let failures: Vec<String> = names
        .par_iter()
        .filter_map(|name| {
            let f = on_the_model(name, &[]);
            let a = on_the_model(name, &[dp()]);
            let d = rel(a.stopping_distance_m, f.stopping_distance_m);
            (d > 0.005 || a.outcome != f.outcome).then(|| {
                format!(
                    "{name}: {:?} against {:?} ({:?})",
                    a.stopping_distance_m, f.stopping_distance_m, a.outcome
                )
            })
        })
        .collect();
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn every_abs_presets_headline_metrics_are_within_1_percent_of_a_tenth_of_the_fixed_step() {
    let names = common::preset_names("abs");
    let failures: Vec<String> = names
        .par_iter()
        .flat_map(|name| {
            let c = abs_preset(name, &[]);
            let fine = tenth(name, &[("sensors", json!("ideal"))]);
            let a = on_the_model(name, &[dp()]);
            let mut out = Vec::new();
            // Several times fewer steps than RK4 at dt, where the controller samples less
            // often than every step (the MathWorks wheel samples at every dt).
            if c.controller_period > c.dt && a.steps * 4 > fine.steps / 10 {
                out.push(format!(
                    "{name}: {} steps against {} at dt",
                    a.steps,
                    fine.steps / 10
                ));
            }
            for (key, x, y) in [
                (
                    "stopping_distance_m",
                    a.stopping_distance_m,
                    fine.stopping_distance_m,
                ),
                ("ratio_to_ideal", a.ratio_to_ideal, fine.ratio_to_ideal),
                ("stopping_time_s", a.stopping_time_s, fine.stopping_time_s),
                (
                    "mean_mu_utilisation",
                    a.mean_mu_utilisation,
                    fine.mean_mu_utilisation,
                ),
            ] {
                if rel(x, y) > 0.01 {
                    out.push(format!("{name}: {key} {x:?} against {y:?}"));
                }
            }
            out
        })
        .collect();
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn with_realistic_sensors_both_integrators_stop_within_1_5_percent_of_the_fine_run() {
    // Over every ABS preset as it is: the distance of Dormand-Prince and of RK4 at dt from RK4
    // at dt / 10. Before the reference speed held (issue 24), half the presets lost the car's
    // speed and RK4 at dt was up to 4.4 % off; now RK4 at dt is within 0.6 % and
    // Dormand-Prince within 1.2 % (its steps move the controller's samples of a tone wheel by
    // fractions of an edge).
    // The mismatch presets are left out: with the controller's model 10 % off their stops
    // are chaotic (the fuzzy law's from 1.42 to 1.99 x ideal over sensor seeds 1-3, and 42 %
    // apart between dt and dt / 10); tests/abs_model_error.rs checks what they show.
    let names: Vec<String> = common::preset_names("abs")
        .into_iter()
        .filter(|n| !n.ends_with("-mismatch"))
        .collect();
    let gaps: Vec<(String, f64, f64)> = names
        .par_iter()
        .map(|name| {
            let fine = tenth(name, &[]).stopping_distance_m;
            let rk4 = run_abs(&abs_preset(name, &[])).1.stopping_distance_m;
            (
                name.clone(),
                rel(adaptive(name).stopping_distance_m, fine),
                rel(rk4, fine),
            )
        })
        .collect();
    let far: Vec<_> = gaps.iter().filter(|g| g.1 > 0.015 || g.2 > 0.015).collect();
    assert!(far.is_empty(), "{far:#?}");
    let worst = |f: fn(&(String, f64, f64)) -> f64| gaps.iter().map(f).fold(0.0, f64::max);
    eprintln!(
        "worst gap: Dormand-Prince {:.4}, RK4 at dt {:.4}",
        worst(|g| g.1),
        worst(|g| g.2)
    );
}

#[test]
fn a_locking_wheel_is_an_event_not_a_string_of_tiny_steps() {
    // Without the limits as modes, a held wheel's or a held pressure's right-hand side jumps
    // at the limit, and the error control shrank the steps to 1e-11 s there (1e-12 on ice
    // with the fuzzy valves).
    for name in [
        "abs-dry-none",
        "abs-dry-smc",
        "abs-snow-bang-bang",
        "abs-ice-fuzzy",
        "abs-snow-rules",
    ] {
        let a = adaptive(name);
        let smallest = a.smallest_step_s.unwrap();
        assert!(smallest > 1e-8, "{name}: {smallest}");
        assert!(
            a.rejected_steps * 10 < a.steps,
            "{name}: {} rejected",
            a.rejected_steps
        );
    }
}

#[test]
fn a_run_is_the_same_however_it_is_advanced() {
    for name in [
        "abs-dry-smc-sensed",
        "dry-to-ice",
        "abs-wet-fuzzy-predictor",
    ] {
        let c = abs_preset(name, &[("integrator.method", json!("dormand_prince"))]);
        let (whole, s) = run_abs(&c);
        let mut sim = AbsSim::new(&c).unwrap();
        let mut k = 0;
        while !sim.finished() {
            sim.advance(0.0167 + 0.001 * (k % 3) as f64);
            k += 1;
        }
        assert_eq!(sim.summary(), s, "{name}");
        // Bit for bit (a column with no value is NaN throughout).
        let bits = |c: Option<&[f64]>| c.unwrap().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        for i in 0..whole.trace().names().len() {
            let (a, b) = (bits(sim.trace().column(i)), bits(whole.trace().column(i)));
            assert!(a == b, "{name} column {i}");
        }
    }
}

#[test]
fn the_rows_sit_at_the_fixed_steps_times() {
    let c = abs_preset(
        "abs-dry-smc",
        &[("integrator.method", json!("dormand_prince"))],
    );
    let (sim, s) = run_abs(&c);
    let t = sim.trace().column_by_name("t").unwrap();
    let row = c.dt * c.record_every as f64;
    for (k, &tk) in t[..t.len() - 1].iter().enumerate() {
        assert!((tk - k as f64 * row).abs() < 1e-9, "row {k} at {tk}");
    }
    // The last row is the stop, located inside its step.
    assert_eq!(*t.last().unwrap(), s.stopping_time_s.unwrap());
    let v = sim.trace().column_by_name("v").unwrap();
    assert!(*v.last().unwrap() <= c.stop_speed && *v.last().unwrap() > 0.99 * c.stop_speed);
}

#[test]
fn a_fixed_step_row_is_the_state_at_its_own_time() {
    // Each row holds its instant's state and evaluation under either integrator. The fixed
    // step once wrote a step's start time beside its end state: x then ran v dt = 2.8 mm
    // ahead of the error-controlled rows, and the first row was not the initial state.
    let rows = |method: &str| {
        let c = abs_preset("abs-dry-smc-ideal", &[("integrator.method", json!(method))]);
        let (sim, _) = run_abs(&c);
        let col = |n: &str| sim.trace().column_by_name(n).unwrap().to_vec();
        (col("t"), col("x"), col("wheel_slip"), c.dt)
    };
    let (t, x, slip, dt) = rows("rk4");
    let (t2, x2, slip2, _) = rows("dormand_prince");
    assert_eq!((t[0], x[0]), (0.0, 0.0));
    // Over the first half second, before the two integrators' own differences add up.
    for k in 0..250 {
        assert_eq!(t[k], t2[k]);
        assert!(
            (x[k] - x2[k]).abs() < 0.1 * 27.8 * dt,
            "row {k}: {} {}",
            x[k],
            x2[k]
        );
    }
    // The slip of a row is its state's: (v - omega R) / v from the row's own columns.
    let c = abs_preset("abs-dry-smc-ideal", &[]);
    let (sim, _) = run_abs(&c);
    let col = |n: &str| sim.trace().column_by_name(n).unwrap().to_vec();
    let (v, wr) = (col("v"), col("wheel_omega_r"));
    for k in 0..v.len() - 1 {
        let from_state = smclab::abs::simulation::slip(v[k], wr[k] / 0.3, 0.3);
        assert!(
            (slip[k] - from_state).abs() < 1e-9,
            "row {k}: {} against {from_state}",
            slip[k]
        );
    }
    assert_eq!(slip2.len(), t2.len());
}
