//! The report's controllers on the vehicle (issue 30): each claim the lab makes of them, run
//! through the registry's data path as the CLI and the page run it.

use smclab::abs::config::AbsKind;
use smclab::vehicle::split_mu::SplitMuRow;
use smclab::vehicle::summary::VehicleSummary;
use smclab::vehicle::{VehicleConfig, VehicleSim};

mod common;

fn config(name: &str) -> VehicleConfig {
    common::vehicle_preset(name)
}

fn run(c: &VehicleConfig) -> VehicleSummary {
    let mut sim = VehicleSim::from_model(c.build().unwrap());
    while !sim.finished() {
        sim.step();
    }
    sim.summary()
}

fn row<'a>(rows: &'a [SplitMuRow], name: &str) -> &'a SplitMuRow {
    rows.iter()
        .find(|r| r.variant == name)
        .unwrap_or_else(|| panic!("no row {name}"))
}

#[test]
fn four_wheel_abs_stops_shorter_than_locked_wheels_with_every_law_of_the_abs_lab() {
    // Full braking from 100 km/h on dry asphalt, realistic sensors: the locked car slides
    // 46.7 m; every law keeps the wheels turning and stops shorter, straight.
    let mut c = config("vehicle-split-mu-abs");
    c.road.kind = smclab::vehicle::road::RoadKind::Uniform;
    c.split_mu_table = false;
    c.abs.controller.kind = AbsKind::None;
    let locked = run(&c).stopping_distance_m.unwrap();
    assert!((locked - 46.7).abs() < 0.5, "{locked}");
    for kind in [
        AbsKind::BangBang,
        AbsKind::RuleBased,
        AbsKind::Fuzzy,
        AbsKind::SlidingMode,
    ] {
        c.abs.controller.kind = kind;
        let s = run(&c);
        let d = s.stopping_distance_m.unwrap();
        assert!(
            d < 0.95 * locked,
            "{kind:?}: {d} m against {locked} m locked"
        );
        assert!(
            s.heading_change_deg.unwrap().abs() < 1.0,
            "{kind:?}: {:?}",
            s.heading_change_deg
        );
    }
    // The sliding-mode law within 10 % of the friction limit v^2 / (2 mu g) plus the pedal's
    // delay and ramp (0.11 s at 27.8 m/s).
    c.abs.controller.kind = AbsKind::SlidingMode;
    let smc = run(&c).stopping_distance_m.unwrap();
    let limit = 27.78_f64.powi(2) / (2.0 * 1.1739 * 9.81) + 0.11 * 27.78;
    assert!(smc < 1.1 * limit, "{smc} against {limit}");
}

#[test]
fn the_split_friction_table_shows_what_select_low_and_the_build_up_buy_and_cost() {
    let s = run(&config("vehicle-split-mu-abs"));
    let rows = s.split_mu_table.as_ref().expect("the table");
    assert_eq!(rows.len(), 5);
    for r in rows {
        assert_eq!(r.status, "completed", "{r:?}");
    }
    let none = row(rows, "no ABS");
    let abs = row(rows, "ABS");
    let low = row(rows, "ABS + select-low");
    let both = row(rows, "ABS + select-low + build-up");
    let buildup = row(rows, "ABS + build-up");
    // Locked wheels: the longest stop and the fastest yaw (the car spins on the ice).
    for r in rows.iter().filter(|r| r.variant != "no ABS") {
        assert!(
            none.stopping_distance_m.unwrap() > 3.0 * r.stopping_distance_m.unwrap(),
            "{r:?}"
        );
        assert!(none.peak_yaw_rate > r.peak_yaw_rate, "{r:?}");
    }
    // ABS on each wheel brakes the dry-side rear wheel at its peak, whose side force goes:
    // the car spins even with the driver counter-steering. Select-low keeps it straight.
    assert!(abs.max_heading_change_deg > 90.0, "{abs:?}");
    for r in [low, both] {
        assert!(r.peak_yaw_rate < 0.25 * abs.peak_yaw_rate, "{r:?}");
        assert!(r.max_heading_change_deg < 30.0, "{r:?}");
    }
    // The build-up alone slows the yaw a little but does not save the car; with select-low it
    // gives the least yaw and the least correction in the first 2 s, for a longer stop.
    assert!(buildup.peak_yaw_rate < abs.peak_yaw_rate, "{buildup:?}");
    assert!(both.peak_yaw_rate < low.peak_yaw_rate, "{both:?}");
    assert!(
        both.steering_correction_2s_deg < low.steering_correction_2s_deg,
        "{both:?}"
    );
    assert!(both.steering_correction_2s_deg <= 120.0, "{both:?}");
    assert!(
        both.stopping_distance_m.unwrap() > low.stopping_distance_m.unwrap(),
        "{both:?}"
    );
    // The shown run is the preset's own setting, the last row.
    assert!((s.stopping_distance_m.unwrap() - both.stopping_distance_m.unwrap()).abs() < 1e-9);
}

#[test]
fn the_table_is_only_for_split_friction_and_bad_abs_fields_are_named() {
    let mut c = config("vehicle-step-steer");
    c.split_mu_table = true;
    assert_eq!(c.build().unwrap_err().field, "split_mu_table");
    let mut c = config("vehicle-split-mu-abs");
    c.abs.buildup_s = -1.0;
    assert_eq!(c.build().unwrap_err().field, "abs.buildup_s");
    let mut c = config("vehicle-split-mu-abs");
    c.abs.controller.target_slip = 2.0;
    assert_eq!(c.build().unwrap_err().field, "abs.controller.target_slip");
    let mut c = config("vehicle-split-mu-abs");
    c.sensors.teeth = 1;
    assert_eq!(c.build().unwrap_err().field, "sensors.teeth");
}

#[test]
fn the_sine_with_dwell_fails_without_esc_and_passes_every_amplitude_with_each_law() {
    // The default car oversteers at the limit: without ESC (ABS on the wheels or not) the
    // series fails S5.2 from its middle amplitudes.
    let mut without = config("vehicle-sine-with-dwell-esc");
    without.esc.kind = smclab::vehicle::esc::EscKind::Off;
    let f = run(&without).fmvss.unwrap();
    assert_eq!(f.pass, Some(false));
    assert!(
        f.failed_runs > f.runs.len() / 2,
        "{} of {}",
        f.failed_runs,
        f.runs.len()
    );
    use smclab::vehicle::esc::EscKind;
    for kind in [
        EscKind::Pid,
        EscKind::Fuzzy,
        EscKind::Rbf,
        EscKind::SelfOrganising,
    ] {
        let mut c = config("vehicle-sine-with-dwell-esc");
        c.esc.kind = kind;
        let s = run(&c);
        let f = s.fmvss.as_ref().unwrap();
        assert_eq!(
            f.pass,
            Some(true),
            "{kind:?}: {} of {} fail",
            f.failed_runs,
            f.runs.len()
        );
        // Every run of the series, both directions, up to the last above 270 deg.
        assert!(f.runs.len() >= 60, "{kind:?}: {}", f.runs.len());
        assert!(f.runs.last().unwrap().amplitude_deg > 270.0);
        let esc = s.esc.as_ref().unwrap();
        assert_eq!(esc.law, kind);
        assert!(esc.brake_bar_s > 0.0, "{kind:?}: the ESC braked");
        if kind == EscKind::SelfOrganising {
            assert!(esc.units_final.unwrap() > 1, "{esc:?}: the network grew");
        }
    }
}

#[test]
fn theorem_2s_bound_holds_while_its_assumptions_do_and_tightens_with_epsilon() {
    let c = config("vehicle-sine-with-dwell-esc");
    let s = run(&c);
    let esc = s.esc.as_ref().unwrap();
    // sqrt(sum eps / mu) once the start's term has decayed: sqrt(12 / 2).
    assert!(
        (esc.bound_final.unwrap() - 6.0_f64.sqrt()).abs() < 1e-9,
        "{esc:?}"
    );
    assert_eq!(esc.bound_violations, Some(0), "{esc:?}");
    // A tighter bound asks for more moment: the law saturates longer, and while it is
    // saturated the bound's assumption fails and it is not checked.
    let mut tight = c.clone();
    tight.esc.eps = [0.05, 0.3, 0.05];
    let t = run(&tight);
    let te = t.esc.as_ref().unwrap();
    assert!(te.bound_final.unwrap() < 0.5, "{te:?}");
    assert!(te.saturated_s > esc.saturated_s, "{te:?} against {esc:?}");
    assert!(
        te.max_abs_sigma > te.bound_final.unwrap(),
        "{te:?}: past the bound, saturated"
    );
    assert_eq!(te.bound_violations, Some(0), "{te:?}");
    // The trace carries the bound and the reference for the page.
    let model = c.build().unwrap();
    let mut sim = VehicleSim::from_model(model);
    while !sim.run().finished() {
        sim.step();
    }
    // sqrt(e^(-2 mu t) sigma_0^2 + 6): sigma_0 is the first sample's (the gyro's bias and noise,
    // a few mrad/s), its term gone within a second.
    let bound = sim.trace().column_by_name("esc_bound").unwrap();
    let floor = 6.0_f64.sqrt();
    assert!(bound
        .iter()
        .all(|b| *b >= floor - 1e-12 && *b <= (6.0_f64 + 1e-4).sqrt()));
    assert!((bound.last().unwrap() - floor).abs() < 1e-12);
    let r_ref = sim.trace().column_by_name("r_ref").unwrap();
    assert!(r_ref.iter().any(|r| r.abs() > 0.3));
    // The PID has no bound: null, never 0.
    let mut pid = c.clone();
    pid.esc.kind = smclab::vehicle::esc::EscKind::Pid;
    let p = run(&pid);
    assert_eq!(p.esc.as_ref().unwrap().bound_final, None);
    assert_eq!(p.esc.as_ref().unwrap().bound_violations, None);
}

#[test]
fn esc_needs_abs_on_the_wheels_and_its_bad_fields_are_named() {
    let mut c = config("vehicle-sine-with-dwell-esc");
    c.abs.controller.kind = AbsKind::None;
    let e = c.build().unwrap_err();
    assert_eq!(e.field, "esc.kind");
    assert!(e.message.contains("abs.controller.kind"), "{}", e.message);
    let mut c = config("vehicle-sine-with-dwell-esc");
    c.esc.theta_g_bounds = [0.0, 1e-3];
    assert_eq!(c.build().unwrap_err().field, "esc.theta_g_bounds");
    let mut c = config("vehicle-sine-with-dwell-esc");
    c.esc.eps[1] = 0.0;
    assert_eq!(c.build().unwrap_err().field, "esc.eps.1");
    let mut c = config("vehicle-sine-with-dwell-esc");
    c.esc.kind = smclab::vehicle::esc::EscKind::Rbf;
    c.esc.network.grid = vec![5];
    assert!(c.build().unwrap_err().field.starts_with("esc.network"));
}

#[test]
fn the_esc_runs_on_the_observers_sideslip_within_its_error_bound() {
    use smclab::vehicle::esc::sideslip::SideslipSource;
    // Realistic sensors (0.05 m/s^2 accelerometer bias, 0.002 rad/s gyro bias): over the
    // series' largest steer the sliding-mode observer stays within 0.08 rad of the true
    // sideslip (measured 0.059), the kinematic relation alone within 0.1 (0.068).
    let c = config("vehicle-sine-with-dwell-esc");
    let s = run(&c);
    assert_eq!(
        s.esc.as_ref().unwrap().sideslip_source,
        SideslipSource::SlidingMode
    );
    let err = s.max_abs_sideslip_estimation_error.unwrap();
    assert!(err < 0.08 && err > 0.0, "{err}");
    // On dry asphalt its model is never lost: the correction is held at its bound for at most
    // 0.62 s at a time over the series, below the 1 s that declares it lost.
    assert_eq!(s.esc.as_ref().unwrap().sideslip_model_lost_s, Some(0.0));
    // With a 0.5 m/s^2 bias the kinematic estimate drifts past 0.3 rad; the observer's
    // correction halves that.
    let mut biased = c.clone();
    biased.sensors.accel_bias = 0.5;
    biased.esc.sideslip.source = SideslipSource::Kinematic;
    let kinematic = run(&biased).max_abs_sideslip_estimation_error.unwrap();
    biased.esc.sideslip.source = SideslipSource::SlidingMode;
    let observed = run(&biased).max_abs_sideslip_estimation_error.unwrap();
    assert!(kinematic > 0.3, "{kinematic}");
    assert!(observed < 0.6 * kinematic, "{observed} against {kinematic}");
    // The true state's source reads the truth; without ESC the key is null, never 0.
    biased.esc.sideslip.source = SideslipSource::TrueState;
    assert_eq!(run(&biased).max_abs_sideslip_estimation_error, Some(0.0));
    let mut off = c.clone();
    off.esc.kind = smclab::vehicle::esc::EscKind::Off;
    assert_eq!(run(&off).max_abs_sideslip_estimation_error, None);
}

#[test]
fn what_controller_ii_learns_of_the_moment_and_how_the_freeze_keeps_it() {
    use smclab::tracking::controller::anti_windup::AntiWindup;
    // With the adaptation frozen while the law asks past M_max (the default), g_hat stays
    // within 1 % of 1/I_z: on the series' largest steer the law is saturated whenever its
    // error is large. With the adaptation always on, g_hat learns that the braked tyres make
    // far less moment than asked and falls to its lower bound; the series still passes.
    let c = config("vehicle-sine-with-dwell-esc");
    let frozen = run(&c);
    let e = frozen.esc.as_ref().unwrap();
    assert!(
        (e.g_hat_final.unwrap() / e.g_nominal - 1.0).abs() < 0.01,
        "{e:?}"
    );
    let mut open = c.clone();
    open.esc.anti_windup = AntiWindup::Off;
    let s = run(&open);
    let e = s.esc.as_ref().unwrap();
    assert!(
        (e.g_hat_final.unwrap() - c.esc.theta_g_bounds[0]).abs() < 1e-12,
        "{e:?}"
    );
    assert!(
        e.g_hat_range.unwrap()[1] <= e.g_nominal * (1.0 + 1e-9),
        "{e:?}"
    );
    assert_eq!(s.fmvss.as_ref().unwrap().pass, Some(true));
    // The modified sigma is the tracking lab's: refused by name here.
    let mut modified = c.clone();
    modified.esc.anti_windup = AntiWindup::Modified;
    let err = modified.build().unwrap_err();
    assert_eq!(err.field, "esc.anti_windup");
    assert!(err.message.contains("got modified"), "{}", err.message);
    // The PID learns nothing: null, never 0.
    let mut pid = c.clone();
    pid.esc.kind = smclab::vehicle::esc::EscKind::Pid;
    assert_eq!(run(&pid).esc.unwrap().g_hat_final, None);
}

#[test]
fn on_snow_a_yaw_rate_esc_for_a_dry_road_spins_the_car_and_the_sideslip_shows_it_first() {
    use smclab::vehicle::esc::sideslip::SideslipSource;
    use smclab::vehicle::esc::EscKind;
    let c = config("vehicle-step-steer-snow-esc");
    let heading = |c: &VehicleConfig| {
        let s = run(c);
        (s.heading_change_deg.unwrap(), s)
    };
    // Without ESC the car on snow understeers: 30 deg of heading in 6 s, r below 0.13 rad/s.
    let mut off = c.clone();
    off.esc.kind = EscKind::Off;
    let (h_off, s_off) = heading(&off);
    assert!(
        h_off < 35.0 && s_off.max_abs_yaw_rate.unwrap() < 0.13,
        "{h_off} {s_off:?}"
    );
    // The preset: the ESC asks the yaw rate of a dry road, brakes the inner rear and spins
    // the car; the default sideslip bound (0.19 rad, dry) wakes too late to matter.
    let (h_esc, s_esc) = heading(&c);
    assert!(
        h_esc > 100.0 && s_esc.max_abs_yaw_rate.unwrap() > 0.4,
        "{h_esc}"
    );
    let mut yaw_only = c.clone();
    yaw_only.esc.beta_gain = 0.0;
    assert!(heading(&yaw_only).0 > 100.0);
    // A bound for snow led by the sideslip's rate: the reference gives way while the sideslip
    // is still small. On the kinematic sideslip the spin is cut to under 60 deg; on the
    // sliding-mode observer, whose model is of a dry road, far less (its estimate is off by
    // more than 0.3 rad, the summary says).
    let mut led = c.clone();
    led.esc.beta_max = Some(0.03);
    led.esc.beta_rate_s = 1.0;
    led.esc.beta_gain = 20.0;
    led.esc.sideslip.source = SideslipSource::Kinematic;
    let (h_kin, s_kin) = heading(&led);
    assert!(h_kin < 60.0, "{h_kin}");
    assert!(s_kin.max_abs_sideslip_estimation_error.unwrap() < 0.1);
    led.esc.sideslip.source = SideslipSource::SlidingMode;
    let (h_sm, s_sm) = heading(&led);
    assert!(h_sm > h_kin + 20.0, "{h_sm} {h_kin}");
    assert!(s_sm.max_abs_sideslip_estimation_error.unwrap() > 0.2);
    // The observer says its model is lost: on the preset for over 3 s of the 6, after which it
    // runs on the kinematic relation (0.62 rad off at most, 0.72 with the model kept).
    let lost = s_esc.esc.as_ref().unwrap().sideslip_model_lost_s.unwrap();
    assert!(lost > 3.0, "{lost}");
    let mut kept = c.clone();
    kept.esc.sideslip.lost_after_s = 100.0;
    let s_kept = run(&kept);
    assert_eq!(
        s_kept.esc.as_ref().unwrap().sideslip_model_lost_s,
        Some(0.0)
    );
    assert!(
        s_esc.max_abs_sideslip_estimation_error.unwrap()
            < s_kept.max_abs_sideslip_estimation_error.unwrap() - 0.05
    );
    assert_eq!(s_kin.esc.as_ref().unwrap().sideslip_model_lost_s, None);
    // With the friction known, the ESC stays out: the understeering car's heading, never
    // saturated.
    let mut known = c.clone();
    known.esc.mu_ref = 0.2;
    let (h_known, s_known) = heading(&known);
    assert!((h_known - h_off).abs() < 2.0, "{h_known} {h_off}");
    assert_eq!(s_known.esc.unwrap().saturated_s, 0.0);
}

#[test]
fn a_on_snow_cannot_be_measured_and_says_so_by_name() {
    // S7.6's A is the angle of 0.3 g; on snow the car peaks near 0.17 g. The regression is not
    // extrapolated along the saturated car's plateau (it gave a negative A before).
    let mut c = config("vehicle-sine-with-dwell-esc");
    c.road = smclab::vehicle::road::RoadConfig::uniform("snow");
    let err = c.build().unwrap_err();
    assert_eq!(err.field, "manoeuvre.a_deg");
    assert!(
        err.message.contains("did not reach 0.3 g"),
        "{}",
        err.message
    );
}
