//! Sensed and estimated signals in the ABS lab (issue 11, part 1): the laws see tone-wheel
//! speeds, a biased accelerometer, a noisy pressure sensor and an estimated vehicle speed.

mod common;

use common::{abs_preset, run_abs};
use serde_json::{json, Value};
use smclab::shell::config::{set_path, LabConfig};

fn sensed(edits: &[(&str, Value)]) -> smclab::abs::AbsSummary {
    run_abs(&abs_preset("abs-dry-smc-sensed", edits)).1
}

#[test]
fn the_sensed_preset_stops_within_3_percent_and_reports_its_speed_error() {
    let (sim, s) = run_abs(&abs_preset("abs-dry-smc-sensed", &[]));
    let ratio = s.ratio_to_ideal.unwrap();
    assert!(ratio < 1.03, "{ratio} x ideal");
    // The estimate drifts by the 0.05 m/s^2 bias over the 2.5 s stop, and a little more from
    // the tone wheel's lag while slip builds.
    let err = s.estimated_speed_max_error.unwrap();
    assert!(err > 0.0 && err < 0.2, "max |v_ref - v| = {err}");
    // The sensed wheel speed follows the true one within the quantisation of an interval.
    let tr = sim.trace();
    let col = |n: &str| tr.column_by_name(n).unwrap();
    let (v, wr, ws) = (col("v"), col("wheel_omega_r"), col("wheel_omega_r_sensed"));
    let mut errors: Vec<f64> = (0..v.len())
        .filter(|&i| v[i] > 5.0)
        .map(|i| (ws[i] - wr[i]).abs() / wr[i].max(1.0))
        .collect();
    errors.sort_by(f64::total_cmp);
    let median = errors[errors.len() / 2];
    assert!(median < 0.01, "median relative error {median}");
    let v_est = col("v_est");
    assert!(v_est.iter().all(|x| x.is_finite()));
}

#[test]
fn ideal_sensing_estimates_nothing() {
    let s = run_abs(&abs_preset("abs-dry-smc-ideal", &[])).1;
    assert_eq!(s.estimated_speed_max_error, None);
    // The presets sense by default; switched to ideal (and the hold off) they are the
    // ideal preset.
    let s2 = run_abs(&abs_preset(
        "abs-dry-smc",
        &[
            ("sensors", json!("ideal")),
            ("controller.hold_speed", json!(0)),
        ],
    ))
    .1;
    assert_eq!(s2, s);
    let sensed = run_abs(&abs_preset("abs-dry-smc", &[])).1;
    assert!(sensed.estimated_speed_max_error.unwrap() > 0.0);
    assert_eq!(sensed, run_abs(&abs_preset("abs-dry-smc-sensed", &[])).1);
}

#[test]
fn without_the_wheel_filter_the_speed_error_follows_the_accelerometer_bias() {
    // Exact sensors but for the bias, read without the wheel filter (so the bias is not
    // learnt): the error grows with it, about bias x stop time.
    let exact = json!({"accel_bias": 0.0, "accel_noise": 0.0, "edge_jitter": 0.0,
        "pressure_noise": 0.0, "wheel_observer": false});
    let base = sensed(&[("sensors", exact.clone())]);
    let mut biased = exact.clone();
    biased["accel_bias"] = json!(0.2);
    let b = sensed(&[("sensors", biased)]);
    let (e0, e1) = (
        base.estimated_speed_max_error.unwrap(),
        b.estimated_speed_max_error.unwrap(),
    );
    let t = b.stopping_time_s.unwrap();
    assert!(e0 < 0.1, "without bias {e0}");
    assert!(
        e1 > 0.5 * 0.2 * t && e1 < 0.2 * t + e0,
        "with 0.2 m/s^2 over {t} s: {e1}"
    );
    // The law steers by the estimate, so a larger bias costs distance.
    let mut big = exact;
    big["accel_bias"] = json!(1.0);
    let r_big = sensed(&[("sensors", big)]).ratio_to_ideal.unwrap();
    assert!(r_big > base.ratio_to_ideal.unwrap() + 0.05, "{r_big}");
}

#[test]
fn the_wheel_filter_lets_the_estimator_learn_the_bias() {
    // The same 1 m/s^2 bias with the wheel filter (the default): the car's deceleration from
    // the filtered tyre forces tells the bias, so the estimate stays within 0.4 m/s and the
    // stop within 1.5 % of the unbiased one; with the learning off it costs 26 %.
    let exact = json!({"accel_bias": 0.0, "accel_noise": 0.0, "edge_jitter": 0.0,
        "pressure_noise": 0.0});
    let r0 = sensed(&[("sensors", exact.clone())])
        .ratio_to_ideal
        .unwrap();
    let mut big = exact;
    big["accel_bias"] = json!(1.0);
    let learnt = sensed(&[("sensors", big.clone())]);
    let err = learnt.estimated_speed_max_error.unwrap();
    assert!(err < 0.4, "max |v_ref - v| = {err}");
    let r1 = learnt.ratio_to_ideal.unwrap();
    assert!(r1 < r0 + 0.015, "{r1} against {r0}");
    big["bias_filter"] = json!(0.0);
    let r_off = sensed(&[("sensors", big)]).ratio_to_ideal.unwrap();
    assert!(r_off > r0 + 0.2, "{r_off} against {r0}");
}

#[test]
fn a_seed_fixes_the_noise() {
    let a = sensed(&[]);
    let b = sensed(&[]);
    assert_eq!(a.stopping_distance_m, b.stopping_distance_m);
    let c = sensed(&[("sensors.seed", json!(7))]);
    assert_ne!(a.stopping_distance_m, c.stopping_distance_m);
}

#[test]
fn the_sensor_settings_have_named_errors() {
    let refuse = |path: &str, value: Value| {
        let mut v = smclab::shell::presets::find("abs-dry-smc-sensed")
            .unwrap()
            .config
            .to_value();
        set_path(&mut v, path, value).unwrap();
        let e = match LabConfig::from_value(v) {
            Err(e) => e.to_string(),
            Ok(LabConfig::Abs(c)) => smclab::abs::AbsSim::new(&c).err().unwrap().to_string(),
            Ok(_) => unreachable!(),
        };
        assert!(e.contains(path), "{path}: {e}");
        e
    };
    assert_eq!(
        refuse("sensors.teeth", json!(2)),
        "sensors.teeth must be in [4, 1000], got 2"
    );
    refuse("sensors.edge_jitter", json!(-1e-6));
    refuse("sensors.wheel_accel_filter", json!(0));
    refuse("sensors.accel_noise", json!(20));
    refuse("sensors.accel_bias", json!(9));
    refuse("sensors.pressure_noise", json!(-1));
    refuse("sensors.estimator_gain", json!(-1));
    refuse("sensors.free_rolling_pressure", json!(-1));
    refuse("sensors.observer_torque_noise", json!(0));
    refuse("sensors.bias_filter", json!(-1));
    let e = refuse("sensors.wheel_observer", json!(3));
    assert!(e.contains("sensors.wheel_observer"), "{e}");
    let e = refuse("sensors.mode", json!("perfect"));
    assert!(e.contains("perfect"), "{e}");
    let e = refuse("sensors", json!("perfect"));
    assert!(e.contains("\"ideal\", \"realistic\""), "{e}");
}

#[test]
fn with_realistic_sensors_the_identifying_law_stops_within_3_percent_on_every_surface() {
    // The target on the built-in surfaces: from 100 km/h, quarter car, tau = 10 ms,
    // T_d = 5 ms, the law not told the surface, the sensors realistic (five noise seeds).
    for (short, _) in smclab::abs::presets::SURFACE_NAMES {
        for seed in 1..=5 {
            let s = run_abs(&abs_preset(
                &format!("abs-{short}-id"),
                &[("sensors", json!({"mode": "realistic", "seed": seed}))],
            ))
            .1;
            let ratio = s.ratio_to_ideal.unwrap();
            assert!(ratio < 1.03, "{short}, seed {seed}: {ratio} x ideal");
        }
    }
}
