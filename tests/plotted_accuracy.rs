//! Issue 27, item 2: the error-controlled methods integrate the tracking loop in
//! tracking-error coordinates and measure a step's error on `e` and `u` against their
//! peaks, so that a tolerance means that accuracy on what is plotted. At the tracking lab's
//! tolerances every preset's `e(t)` and `u(t)` lie within 1e-3 of their peak of RK4 at
//! `dt / 10`, at the trace's rows.

mod common;

use common::{preset, run};
use rayon::prelude::*;
use serde_json::{json, Value};
use smclab::integrator::choice::{TRACKING_ATOL, TRACKING_RTOL};
use smclab::tracking::TrackingSim;

/// The largest distance between two runs' columns `name`, over the rows, as a fraction of the
/// second's largest magnitude.
fn off(got: &TrackingSim, want: &TrackingSim, name: &str) -> f64 {
    let a = got.trace().column_by_name(name).unwrap();
    let b = want.trace().column_by_name(name).unwrap();
    assert_eq!(a.len(), b.len(), "{name}: rows");
    let peak = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / peak
}

/// RK4 at `dt / k`, its rows at the preset's times.
fn rk4(name: &str, k: f64, more: &[(&str, Value)]) -> TrackingSim {
    let c = preset(name, &[("integrator.method", json!("rk4"))]);
    let mut edits = vec![
        ("integrator.method", json!("rk4")),
        ("dt", json!(c.dt / k)),
        ("record_every", json!(c.record_every * k as usize)),
    ];
    if c.controller.mode == smclab::tracking::config::ControlMode::Sampled {
        edits.push(("controller.ts", json!(c.controller.ts)));
    }
    edits.extend(more.iter().cloned());
    run(&preset(name, &edits)).0
}

fn rosenbrock(name: &str, rtol: f64, atol: f64) -> TrackingSim {
    let c = preset(
        name,
        &[
            ("integrator.method", json!("rosenbrock")),
            ("integrator.rtol", json!(rtol)),
            ("integrator.atol", json!(atol)),
        ],
    );
    run(&c).0
}

/// Whether the preset's own fixed step, at its `dt`, is more than ten times the criterion
/// (1e-2 of the peak of `e`) from itself at `dt / 10`: a loop that no method follows point
/// by point.
fn sensitive(name: &str, fine: &TrackingSim) -> bool {
    off(&rk4(name, 1.0, &[]), fine, "e") > 1e-2
}

#[test]
fn at_the_tracking_tolerances_every_presets_e_and_u_are_within_1e_3_of_a_tenth_of_the_step() {
    let names = common::preset_names("tracking");
    assert!(names.len() >= 18, "{names:?}");
    let results: Vec<(String, bool, f64, f64)> = names
        .par_iter()
        .map(|name| {
            let fine = rk4(name, 10.0, &[]);
            // The preset as the lab runs it: ROS34PW2 at its tolerances (the lab's, but for
            // theorem-ii's tighter one, and a fifth of them under an actuator limit).
            let got = run(&preset(name, &[])).0;
            (
                name.clone(),
                sensitive(name, &fine),
                off(&got, &fine, "e"),
                off(&got, &fine, "u"),
            )
        })
        .collect();
    // Example 2 seen through a quantised encoder, under its random disturbance: its fixed
    // step at dt and at dt/10 differ by 15 % of the peak of e (a reading one level apart
    // sends the runs apart).
    // Its headline metrics are held to 1 % instead (tests/integrator.rs).
    let skipped: Vec<&str> = results
        .iter()
        .filter(|r| r.1)
        .map(|r| r.0.as_str())
        .collect();
    assert_eq!(skipped, ["example2-estimated"]);
    let failures: Vec<String> = results
        .iter()
        .filter(|r| !r.1 && (r.2 > 1e-3 || r.3 > 1e-3))
        .map(|r| format!("{}: e {:.2e}, u {:.2e}", r.0, r.2, r.3))
        .collect();
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn the_tolerance_is_the_accuracy_of_e_a_decade_a_decade() {
    // On a step reference (Example 1) and on a sum of sines followed through a large x
    // (Theorem 1(ii)): e within a few rtol of its peak, falling about tenfold per decade.
    for name in ["example1", "theorem-ii"] {
        let fine = rk4(name, 10.0, &[]);
        let offs: Vec<f64> = [1e-3, 1e-4, 1e-5]
            .iter()
            .map(|&rtol| off(&rosenbrock(name, rtol, 1e-9), &fine, "e"))
            .collect();
        for (rtol, o) in [1e-3, 1e-4, 1e-5].iter().zip(&offs) {
            assert!(*o < 6.0 * rtol && *o > 0.1 * rtol, "{name}: {offs:?}");
        }
        assert!(
            offs[1] < offs[0] / 5.0 && offs[2] < offs[1] / 5.0,
            "{name}: {offs:?}"
        );
    }
}

#[test]
fn a_growing_network_grows_where_its_rule_first_holds_inside_a_long_step() {
    // Example 2's self-organising network: the same units as the fine fixed step, in a
    // tenth of the fixed step's steps at dt, and closer to the fine one than the fixed
    // step at dt is (7.4e-4 of the peak of e).
    let name = "example2-self-organising";
    let fine = rk4(name, 10.0, &[]);
    let coarse = rk4(name, 1.0, &[]);
    let got = rosenbrock(name, TRACKING_RTOL, TRACKING_ATOL);
    assert_eq!(got.summary().units_final, fine.summary().units_final);
    assert!(got.summary().steps * 10 < coarse.summary().steps);
    assert!(off(&got, &fine, "e") < off(&coarse, &fine, "e") / 2.0);
}

#[test]
fn the_modified_sliding_variable_is_a_state_of_the_method() {
    // chi' = -(mu + k_s) chi + g_hat (u - u_cmd) integrated with the loop, not held over a
    // step: the pendulum's anti-windup run in a tenth of the fixed step's steps, its control
    // within 1e-3 of the fine one (held over steps of 10 dt it was 9e-3 off).
    let name = "pendulum-limited-modified";
    let fine = rk4(name, 10.0, &[]);
    let got = rosenbrock(name, TRACKING_RTOL, TRACKING_ATOL);
    assert!(got.summary().steps * 10 < rk4(name, 1.0, &[]).summary().steps);
    assert!(off(&got, &fine, "u") < 1e-3, "{}", off(&got, &fine, "u"));
}
