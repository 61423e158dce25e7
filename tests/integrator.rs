//! The error-controlled integrator in the tracking lab (issue 14, part 1): at the default
//! tolerance every tracking preset's headline metrics stay within 1 % of a fixed-step run at
//! `dt / 10`, in a small fraction of its steps; the steps, rejections and smallest step are
//! reported; the run is the same however it is advanced; its tolerances are validated.

mod common;

use common::{preset, run};
use rayon::prelude::*;
use serde_json::json;
use smclab::shell::config::LabConfig;
use smclab::tracking::{TrackingSim, TrackingSummary};

/// Dormand-Prince at its classic tolerances, 1e-8 and 1e-10 (the lab's 2e-5 on `e` and `u`
/// holds the plotted rows to 1e-3: tests/plotted_accuracy.rs; the noisy estimated Example 2
/// then moves by 2.4 % in max |e|, a reading one quantum either side of an encoder edge).
fn adaptive(name: &str) -> TrackingSummary {
    run(&preset(
        name,
        &[
            ("integrator.method", json!("dormand_prince")),
            ("integrator.rtol", json!(1e-8)),
            ("integrator.atol", json!(1e-10)),
        ],
    ))
    .1
}

/// The fixed step at a tenth of the preset's `dt`, rows at the same times.
fn fine(name: &str) -> TrackingSummary {
    let c = preset(name, &[]);
    let (dt, every) = (c.dt / 10.0, c.record_every * 10);
    let mut edits = vec![
        ("integrator.method", json!("rk4")),
        ("dt", json!(dt)),
        ("record_every", json!(every)),
    ];
    if c.controller.mode == smclab::tracking::config::ControlMode::Sampled {
        edits.push(("controller.ts", json!(c.controller.ts)));
    }
    run(&preset(name, &edits)).1
}

/// The headline metrics: the errors, the control energy, the parameters' distance to theta*
/// and the estimator's error. (The peak of `|u|`, reached in the first microseconds of some
/// presets, is sampled by where the steps fall, and is not among them; nor is the estimator's
/// peak error under sensor noise, a maximum over noise spikes that moves by 40 % between
/// fixed steps: see the last test.)
fn headline(s: &TrackingSummary, noisy: bool) -> Vec<(&'static str, Option<f64>)> {
    let estimation = if noisy {
        None
    } else {
        s.max_abs_estimation_error
    };
    vec![
        ("max_abs_e", Some(s.max_abs_e)),
        ("max_abs_e_after_0_5s", s.max_abs_e_after_0_5s),
        ("rms_e", s.rms_e),
        ("control_energy", Some(s.control_energy)),
        ("param_error_final", s.param_error_final),
        ("max_abs_estimation_error", estimation),
        ("units_final", s.units_final.map(|u| u as f64)),
    ]
}

/// What keeps the run `got` of preset `name` from standing for `fine` (RK4 at dt/10): another
/// outcome, more than `1 / ratio` of fine's steps, or a headline metric more than 1 % off.
fn against_fine(
    name: &str,
    got: &TrackingSummary,
    fine: &TrackingSummary,
    noisy: bool,
    ratio: u64,
) -> Vec<String> {
    let mut out = Vec::new();
    if got.outcome != fine.outcome {
        out.push(format!(
            "{name}: {:?} against {:?}",
            got.outcome, fine.outcome
        ));
    }
    if got.steps * ratio > fine.steps {
        out.push(format!(
            "{name}: {} steps against {} at dt/10",
            got.steps, fine.steps
        ));
    }
    for ((key, x), (_, y)) in headline(got, noisy).into_iter().zip(headline(fine, noisy)) {
        match (x, y) {
            (Some(x), Some(y)) if (x - y).abs() <= 0.01 * y.abs() => {}
            (None, None) => {}
            _ => out.push(format!("{name}: {key} {x:?} against {y:?}")),
        }
    }
    out
}

#[test]
fn every_tracking_preset_is_within_1_percent_of_a_tenth_of_the_fixed_step() {
    let names = common::preset_names("tracking");
    assert!(names.len() >= 18, "{names:?}");
    let failures: Vec<String> = names
        .par_iter()
        .flat_map(|name| {
            let noisy = preset(name, &[]).measurement.noise > 0.0;
            // At least four times fewer steps than the fixed step at dt (a tenth of fine's).
            against_fine(name, &adaptive(name), &fine(name), noisy, 40)
        })
        .collect();
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn the_summary_reports_steps_rejections_and_the_smallest_step() {
    let a = adaptive("example2");
    assert!(a.steps > 1_000 && a.steps < 100_000, "{}", a.steps);
    assert!(
        a.rejected_steps > 0 && a.rejected_steps < a.steps,
        "{}",
        a.rejected_steps
    );
    let smallest = a.smallest_step_s.unwrap();
    assert!(smallest > 1e-7 && smallest < 5e-4, "{smallest}");
    let f = run(&preset("example2", &[("integrator.method", json!("rk4"))])).1;
    assert_eq!((f.steps, f.rejected_steps), (500_000, 0));
    assert_eq!(f.smallest_step_s, Some(2e-5));
}

#[test]
fn a_run_is_the_same_however_it_is_advanced() {
    for name in ["example2", "example1-estimated", "example2-self-organising"] {
        let c = preset(name, &[("integrator.method", json!("dormand_prince"))]);
        let (whole, s) = run(&c);
        let mut sim = TrackingSim::new(&c).unwrap();
        // Chunks of a frame at x1, with odd lengths.
        let mut k = 0;
        while !sim.finished() {
            sim.advance(0.0167 + 0.001 * (k % 3) as f64);
            k += 1;
        }
        assert_eq!(sim.summary(), s, "{name}");
        let names = whole.trace().names().len();
        for i in 0..names {
            assert_eq!(
                sim.trace().column(i),
                whole.trace().column(i),
                "{name} column {i}"
            );
        }
    }
}

#[test]
fn the_rows_sit_at_the_fixed_steps_times() {
    let c = preset(
        "example2",
        &[("integrator.method", json!("dormand_prince"))],
    );
    let row = c.dt * c.record_every as f64;
    let (sim, _) = run(&c);
    let t = sim.trace().column_by_name("t").unwrap();
    // 2,000 rows and the initial one: the charts' resolution over the 10 s.
    assert_eq!(t.len(), 2_001);
    for (k, &tk) in t.iter().enumerate() {
        assert!((tk - k as f64 * row).abs() < 1e-12, "row {k} at {tk}");
    }
}

#[test]
fn the_last_row_reads_the_levels_at_t_end_as_the_fixed_step_does() {
    // t_end = 10 s is the start of a reference level (and of a held disturbance level): the
    // last row reads the new ones, as the fixed step's last row and every row on a level's
    // start do. It once read the last segment's (u = -0.0085 for example1, against -2.80).
    for name in ["example1", "example2"] {
        let (fixed, _) = run(&preset(name, &[("integrator.method", json!("rk4"))]));
        let (dp, _) = run(&preset(
            name,
            &[("integrator.method", json!("dormand_prince"))],
        ));
        for col in ["t", "x_d", "u", "eta"] {
            let (a, b) = (
                *fixed.trace().column_by_name(col).unwrap().last().unwrap(),
                *dp.trace().column_by_name(col).unwrap().last().unwrap(),
            );
            assert!(
                (a - b).abs() <= 1e-3 * a.abs().max(1e-3),
                "{name}: last {col} {a} (RK4) against {b}"
            );
        }
    }
}

#[test]
fn a_row_holds_its_own_instants_parameters() {
    // Under either integrator a row's theta columns and parameter error are those of its
    // time. They once came from the step's end (fixed step) or from the state the step
    // started at (rows inside an error-controlled step): theta_f3 then differed between the
    // two by 3e-3 over example1's first 0.3 s, and the first row was not theta_0.
    let rows = |method: &str| {
        let (sim, _) = run(&preset(
            "example1",
            &[
                ("integrator.method", json!(method)),
                // The tolerance at which the 3e-3 was seen (the lab's is looser since).
                ("integrator.rtol", json!(2e-5)),
            ],
        ));
        let names: Vec<String> = sim.trace().names().to_vec();
        let cols: Vec<Vec<f64>> = names
            .iter()
            .filter(|n| n.starts_with("theta_") || *n == "param_error")
            .map(|n| sim.trace().column_by_name(n).unwrap().to_vec())
            .collect();
        cols
    };
    let (fixed, adaptive) = (rows("rk4"), rows("dormand_prince"));
    assert!(fixed.len() > 10, "{} columns", fixed.len());
    let c = preset("example1", &[]);
    let theta0 = c.controller.theta_f0;
    // The rows of the first 0.3 s.
    let first = (0.3 / (c.dt * c.record_every as f64)).round() as usize;
    for (a, b) in fixed.iter().zip(&adaptive) {
        for k in 0..=first {
            assert!(
                (a[k] - b[k]).abs() < 1e-6,
                "row {k}: {} against {}",
                a[k],
                b[k]
            );
        }
    }
    // At t = 0 every theta_f is theta_f0 (the param_error column comes first).
    for col in &fixed[1..] {
        assert_eq!(col[0], theta0);
    }
}

#[test]
fn a_tighter_tolerance_comes_closer_to_the_fine_fixed_step() {
    // The rms error, over the rows' instants (the same for both), not the peak, which each
    // method samples where its own steps fall.
    let f = fine("example1").rms_e.unwrap();
    let err = |rtol: f64| {
        let c = preset(
            "example1",
            &[
                ("integrator.method", json!("dormand_prince")),
                ("integrator.rtol", json!(rtol)),
                ("integrator.atol", json!(rtol * 1e-2)),
            ],
        );
        let s = run(&c).1;
        ((s.rms_e.unwrap() - f) / f).abs()
    };
    let (loose, tight) = (err(1e-3), err(1e-8));
    assert!(tight < loose / 10.0 && tight < 1e-5, "{loose} -> {tight}");
}

#[test]
fn the_tolerances_are_validated_by_name() {
    for (path, value, message) in [
        (
            "integrator.rtol",
            json!(0),
            "integrator.rtol must be in [1e-12, 0.01], got 0",
        ),
        (
            "integrator.atol",
            json!(2),
            "integrator.atol must be in [1e-14, 1], got 2",
        ),
    ] {
        let mut v = smclab::shell::presets::find("example2")
            .unwrap()
            .config
            .to_value();
        smclab::shell::config::set_path(&mut v, path, value).unwrap();
        let e = LabConfig::from_value(v)
            .and_then(|c| c.validate())
            .expect_err("refused");
        assert_eq!(e.field, path);
        assert_eq!(e.to_string(), message);
    }
    let mut v = smclab::shell::presets::find("example2")
        .unwrap()
        .config
        .to_value();
    smclab::shell::config::set_path(&mut v, "integrator.method", json!("euler")).unwrap();
    let e = LabConfig::from_value(v).expect_err("refused");
    assert_eq!(e.field, "integrator.method");
}

#[test]
fn under_sensor_noise_the_estimators_peak_error_is_within_the_fixed_steps_own_spread() {
    let peak = |edits: &[(&str, serde_json::Value)]| {
        run(&preset("example2-estimated", edits))
            .1
            .max_abs_estimation_error
            .unwrap()
    };
    let rk4 = ("integrator.method", json!("rk4"));
    let fixed = [
        peak(std::slice::from_ref(&rk4)),
        peak(&[
            rk4.clone(),
            ("dt", json!(1e-5)),
            ("record_every", json!(100)),
        ]),
        peak(&[rk4, ("dt", json!(2e-6)), ("record_every", json!(500))]),
    ];
    let (lo, hi) = (
        fixed.iter().copied().fold(f64::INFINITY, f64::min),
        fixed.iter().copied().fold(0.0, f64::max),
    );
    // Measured: 0.631, 0.881 and 0.725 at dt, dt/2 and dt/10.
    assert!(hi > 1.2 * lo, "{fixed:?}");
    let a = peak(&[("integrator.method", json!("dormand_prince"))]);
    assert!(a >= lo && a <= hi, "{a} outside {fixed:?}");
}

#[test]
fn the_control_energy_is_each_methods_own_quadrature_within_1e_3_and_never_negative() {
    // Dormand-Prince carries the energy as one more state under its error control: at the
    // default tolerance within 1e-3 of RK4 at dt/10 on every preset whose run does not hinge
    // on a noisy, quantised reading (there a reading one quantum either side of an encoder
    // edge sends the run another way; the 1 % test above covers them). It was the pair's
    // fifth-order sum with its negative weight b_5 (example2 at rtol 1e-3: -13.09, later
    // -0.64); at rtol 1e-3 it is now never negative. RK4's energy is its own stage
    // quadrature (weights 1/6, 1/3, 1/3, 1/6); see the pendulum test below.
    let names = common::preset_names("tracking");
    let failures: Vec<String> = names
        .par_iter()
        .flat_map(|name| {
            let noisy = preset(name, &[]).measurement.noise > 0.0;
            let dp = adaptive(name).control_energy;
            let loose = run(&preset(
                name,
                &[
                    ("integrator.method", json!("dormand_prince")),
                    ("integrator.rtol", json!(1e-3)),
                ],
            ))
            .1
            .control_energy;
            let mut out = Vec::new();
            if !noisy {
                let want = fine(name).control_energy;
                if (dp - want).abs() > 1e-3 * want {
                    out.push(format!(
                        "{name}: Dormand-Prince {dp} against {want} at dt/10"
                    ));
                }
            }
            if loose.is_nan() || loose < 0.0 {
                out.push(format!("{name}: {loose} at rtol 1e-3"));
            }
            out
        })
        .collect();
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn rk4s_energy_by_its_stage_weights_matches_a_tenth_of_the_step_on_the_pendulums_fast_start() {
    // The left rectangle sum it replaced was 3.3e-3 off here (20.171 against 20.105): u falls
    // from about 84 in the first milliseconds.
    let at_dt = run(&preset("pendulum", &[("integrator.method", json!("rk4"))]))
        .1
        .control_energy;
    let want = fine("pendulum").control_energy;
    assert!((at_dt - want).abs() < 1e-6 * want, "{at_dt} against {want}");
}

#[test]
fn under_the_labs_default_every_tracking_preset_is_within_1_percent_in_a_tenth_of_the_steps() {
    // ROS34PW2 at the lab's tolerances (issue 27, item 5; the presets that ask for more say
    // why): the headline metrics within 1 % of RK4 at dt/10 in at most a quarter of RK4's
    // steps at dt (a fortieth of the fine run's).
    let names = common::preset_names("tracking");
    let failures: Vec<String> = names
        .par_iter()
        .flat_map(|name| {
            let noisy = preset(name, &[]).measurement.noise > 0.0;
            let got = run(&preset(name, &[])).1;
            assert_ne!(got.integrator, smclab::integrator::Method::Rk4, "{name}");
            against_fine(name, &got, &fine(name), noisy, 40)
        })
        .collect();
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn the_abs_lab_refuses_the_rosenbrock_method_by_name() {
    let c = common::abs_preset("abs-dry-smc", &[]);
    let mut v = serde_json::to_value(&c).unwrap();
    v["integrator"] = json!({"method": "rosenbrock"});
    let c: smclab::abs::AbsConfig = serde_json::from_value(v).unwrap();
    let e = c.build().unwrap_err();
    assert_eq!(e.field, "integrator.method");
    assert!(e.to_string().contains("tracking lab's"), "{e}");
}
