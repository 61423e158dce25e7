//! Each vehicle preset against the claim its description makes (issue 29), run through the
//! registry's data path as the CLI and the page run it.

use smclab::shell::presets;
use smclab::vehicle::summary::VehicleSummary;
use smclab::vehicle::{VehicleConfig, VehicleSim};

mod common;

fn config(name: &str) -> VehicleConfig {
    common::vehicle_preset(name)
}

fn run(c: &VehicleConfig) -> (VehicleSim, VehicleSummary) {
    let mut sim = VehicleSim::from_model(c.build().unwrap());
    while !sim.finished() {
        sim.step();
    }
    let s = sim.summary();
    (sim, s)
}

fn completed(s: &VehicleSummary) -> bool {
    matches!(s.outcome, smclab::outcome::Outcome::Completed)
}

#[test]
fn every_vehicle_preset_is_listed_and_runs_to_an_end_it_names() {
    let names: Vec<String> = presets::all()
        .into_iter()
        .filter(|p| p.config.lab() == "vehicle")
        .map(|p| p.name)
        .collect();
    assert_eq!(names.len(), 11, "{names:?}");
    for n in names {
        let (_, s) = run(&config(&n));
        assert!(completed(&s), "{n}: {:?}", s.outcome);
    }
}

#[test]
fn the_step_steer_settles_at_commonroads_yaw_rate() {
    let (_, s) = run(&config("vehicle-step-steer"));
    let r = s.steady_yaw_rate.unwrap();
    assert!((r - 0.324).abs() / 0.324 < 0.02, "{r}");
    assert!(s.stopping_distance_m.is_none() && s.lateral_deviation_m.is_none());
    let (_, lin) = run(&config("vehicle-step-steer-linear"));
    let kinematic = 60.0 / 3.6 * 0.05 / 2.5789128;
    assert!((lin.steady_yaw_rate.unwrap() / kinematic - 1.0).abs() < 2e-3);
}

#[test]
fn the_slowly_increasing_steer_saturates_and_gives_a() {
    let (sim, _) = run(&config("vehicle-slowly-increasing-steer"));
    let ay = sim.trace().column_by_name("a_y").unwrap();
    let peak = ay.iter().fold(0.0_f64, |m, v| m.max(v.abs())) / 9.81;
    // The tyres' limit: about p_dy1 = 1.05 g less the load transfer's loss.
    assert!((0.8..1.1).contains(&peak), "{peak}");
    let a = smclab::vehicle::series::measure_a(&config("vehicle-sine-with-dwell"), 80.0).unwrap();
    // 0.3 g at 80 km/h on a near-neutral car: delta_sw ~ ratio L a_y / v^2 (16.3 deg) and a
    // little more for the tyres' curvature.
    assert!((15.0..19.0).contains(&a), "{a}");
}

#[test]
fn the_sine_with_dwell_series_passes_its_small_amplitudes_and_fails_its_large() {
    let (_, s) = run(&config("vehicle-sine-with-dwell"));
    let f = s.fmvss.unwrap();
    let amps = smclab::vehicle::fmvss::amplitudes(f.a_deg);
    assert_eq!(f.runs.len(), 2 * amps.len());
    assert!(f.a_measured);
    assert!(*amps.last().unwrap() > 270.0);
    for r in &f.runs {
        assert!(r.pass.is_some(), "{r:?}");
        if r.amplitude_deg <= 3.0 * f.a_deg + 1e-9 {
            assert_eq!(r.pass, Some(true), "{r:?}");
            assert!(r.yaw_ratio_1_0s.unwrap() < 0.35);
        }
    }
    // The car without ESC spins at the largest amplitude: S5.2 fails, the next stage's ESC is
    // for it.
    let last = f.runs.last().unwrap();
    assert_eq!(last.pass, Some(false));
    assert!(last.yaw_ratio_1_0s.unwrap() > 0.35);
    assert_eq!(f.pass, Some(false));
    assert!(f.failed_runs > 0 && f.failed_runs < f.runs.len());
    // Both directions alike: the car is symmetric.
    for pair in f.runs.chunks(2) {
        let (a, b) = (&pair[0], &pair[1]);
        assert_eq!(a.amplitude_deg, b.amplitude_deg);
        assert_eq!(a.pass, b.pass);
    }
}

#[test]
fn split_friction_braking_turns_the_car_toward_the_dry_side() {
    for name in ["vehicle-split-mu-brake", "vehicle-split-mu-brake-counter"] {
        let (sim, s) = run(&config(name));
        let r = sim.trace().column_by_name("r").unwrap();
        let t = sim.trace().column_by_name("t").unwrap();
        // The first clear yaw is to the left (positive r), toward the dry left side.
        let first = t
            .iter()
            .zip(r)
            .find(|(_, r)| r.abs() > 0.05)
            .map(|(_, r)| *r)
            .unwrap();
        assert!(first > 0.0, "{name}: {first}");
        // With every wheel locked the tyres lose their side force: the car spins.
        assert!(s.heading_change_deg.unwrap() > 90.0, "{name}");
        assert!(s.stopping_distance_m.is_some());
    }
    // A pedal that locks only the icy side keeps it straight, at the cost of distance.
    let mut light = config("vehicle-split-mu-brake");
    light.manoeuvre.pedal_bar = 10.0;
    let (_, s) = run(&light);
    assert!(s.max_abs_yaw_rate.unwrap() < 0.1);
    let mut dry = config("vehicle-split-mu-brake");
    dry.road = smclab::vehicle::road::RoadConfig::uniform("asphalt_dry");
    let (_, d) = run(&dry);
    assert!(d.heading_change_deg.unwrap().abs() < 1e-6);
    assert!(s.stopping_distance_m.unwrap() > 3.0 * d.stopping_distance_m.unwrap());
}

#[test]
fn the_lane_change_driver_follows_iso_3888_2s_lanes() {
    let (_, s) = run(&config("vehicle-lane-change"));
    assert!(s.lateral_deviation_m.unwrap() < 2.0);
    assert!(s.heading_change_deg.unwrap().abs() < 5.0);
    // At 80 km/h this driver clips a cone (a body corner leaves a lane); at 60 km/h less so.
    let e80 = s.lane_excursion_m.unwrap();
    let mut slow = config("vehicle-lane-change");
    slow.manoeuvre.speed_kmh = 60.0;
    let (_, s60) = run(&slow);
    assert!(s60.lane_excursion_m.unwrap() < e80);
}

#[test]
fn braking_in_a_turn_tightens_the_line_and_stops() {
    let c = config("vehicle-brake-in-turn");
    let (sim, s) = run(&c);
    assert!(s.stopping_distance_m.unwrap() > 10.0);
    let t = sim.trace().column_by_name("t").unwrap();
    let r = sim.trace().column_by_name("r").unwrap();
    let v = sim.trace().column_by_name("v_x").unwrap();
    let at = |time: f64| t.iter().position(|&x| x >= time).unwrap();
    // Curvature r / v grows once the brakes act (the load on the front axle).
    let (before, after) = (at(2.9), at(4.5));
    assert!(
        r[after] / v[after] > r[before] / v[before],
        "{} {}",
        r[after] / v[after],
        r[before] / v[before]
    );
}

#[test]
fn a_step_past_the_wheels_stability_limit_is_named() {
    let mut c = config("vehicle-brake-in-turn");
    c.dt = 5e-3;
    c.substeps_max = 1;
    let (_, s) = run(&c);
    match s.outcome {
        smclab::outcome::Outcome::StepPastStabilityLimit {
            ref mode,
            lambda_dt,
            limit,
            ..
        } => {
            assert_eq!(mode, "wheel spin");
            assert!(lambda_dt > limit);
        }
        ref o => panic!("{o:?}"),
    }
    assert!(
        s.stopping_distance_m.is_none(),
        "a stop not reached is null"
    );
    // With sub-steps the same step reaches the stop: the step is cut where the mode needs it.
    c.substeps_max = 64;
    let (_, s) = run(&c);
    assert!(
        matches!(s.outcome, smclab::outcome::Outcome::Completed),
        "{:?}",
        s.outcome
    );
    assert!(s.substeps_max_used > 1);
    let (_, fine) = run(&config("vehicle-brake-in-turn"));
    let (a, b) = (
        s.stopping_distance_m.unwrap(),
        fine.stopping_distance_m.unwrap(),
    );
    assert!((a / b - 1.0).abs() < 0.02, "{a} {b}");
}
