//! The vehicle lab's presets: one a manoeuvre, as the issue and the regulations describe them.

use super::car::CarParams;
use super::driver::{ManoeuvreConfig, ManoeuvreKind, SplitSteering};
use super::road::RoadConfig;
use super::tyre::TyreConfig;
use super::VehicleConfig;
use crate::abs::config::AbsKind;
use crate::lab::Preset;

/// The step steer at 60 km/h: a 0.05 rad road-wheel step at the steering-rate limit, speed held.
pub fn step_steer() -> VehicleConfig {
    VehicleConfig::default()
}

/// The step steer on linear tyres without load transfer: the single-track closed form's case.
pub fn step_steer_linear() -> VehicleConfig {
    let mut c = step_steer();
    c.car.tyre = TyreConfig::linear(21.92, 21.92, 22.303);
    c.car.load_transfer = false;
    c
}

/// FMVSS 126 S7.6 at 80 km/h: 13.5 deg/s, speed held.
pub fn slowly_increasing_steer() -> VehicleConfig {
    VehicleConfig {
        manoeuvre: ManoeuvreConfig {
            kind: ManoeuvreKind::SlowlyIncreasingSteer,
            speed_kmh: 80.0,
            rate_deg_s: 13.5,
            at_s: 0.5,
            t_end: 8.0,
            ..ManoeuvreConfig::default()
        },
        ..VehicleConfig::default()
    }
}

/// The car a steering robot drives: the road wheels turn at up to 1.5 rad/s (a robot's 1,200
/// deg/s at the steering wheel over the ratio of 16), not CommonRoad's 0.4 rad/s.
fn robot_steered() -> CarParams {
    CarParams {
        steer_rate_max: 1.5,
        ..CarParams::default()
    }
}

/// FMVSS 126 S7.9 at 80 km/h: the whole series from 1.5 A, both directions; the trace shows
/// its largest amplitude, left first.
pub fn sine_with_dwell() -> VehicleConfig {
    VehicleConfig {
        car: robot_steered(),
        manoeuvre: ManoeuvreConfig {
            kind: ManoeuvreKind::SineWithDwell,
            speed_kmh: 80.0,
            at_s: 0.5,
            series: true,
            ..ManoeuvreConfig::default()
        },
        ..VehicleConfig::default()
    }
}

/// The sine with dwell with production ABS (the ABS lab's sliding-mode law on each wheel) and
/// ESC by controller II (44)/(50) with the fuzzy system: the series passes S5.2 where the car
/// without ESC fails it.
pub fn sine_with_dwell_esc() -> VehicleConfig {
    let mut c = sine_with_dwell();
    c.abs.controller.kind = AbsKind::SlidingMode;
    c.esc.kind = super::esc::EscKind::Fuzzy;
    c
}

/// The step steer on snow with ABS and the yaw-rate PID, whose reference assumes a dry road
/// (`mu_ref = 1`, the sideslip bound `atan(0.02 g)` = 0.19 rad), for 6 s: the ESC reads the
/// car's understeer as a yaw rate to be made, brakes the inner rear wheel and spins the car.
pub fn step_steer_snow_esc() -> VehicleConfig {
    let mut c = step_steer();
    c.road = RoadConfig::uniform("snow");
    c.manoeuvre.t_end = 6.0;
    c.abs.controller.kind = AbsKind::SlidingMode;
    c.esc.kind = super::esc::EscKind::Pid;
    c
}

/// Braking runs take a step of 2 ms (the others 4 ms), so that the brakes' 10 ms transport
/// delay is a whole number of steps; near the stop a rolling wheel's spin mode stiffens as
/// `1/v` and the step is cut into sub-steps for it.
const BRAKING_DT: f64 = 2e-3;

/// Full braking at 100 km/h on dry asphalt left and ice right, no ABS.
pub fn split_mu_brake(steering: SplitSteering) -> VehicleConfig {
    VehicleConfig {
        dt: BRAKING_DT,
        record_every: 2,
        road: RoadConfig::split("asphalt_dry", "ice"),
        manoeuvre: ManoeuvreConfig {
            kind: ManoeuvreKind::SplitMuBrake,
            speed_kmh: 100.0,
            at_s: 0.5,
            // Locked wheels spin the car onto the ice, where it slides for a long time.
            t_end: 60.0,
            pedal_bar: 150.0,
            pedal_ramp_s: 0.2,
            steering,
            ..ManoeuvreConfig::default()
        },
        ..VehicleConfig::default()
    }
}

/// The yaw-rate feedback of the split-friction driver with ABS, s: 6 s steers 34 deg at the
/// steering wheel against 0.1 rad/s of yaw (with the path's pull, a driver who catches the
/// car; at 0 the car with ABS on each wheel spins before the path moves).
pub const SPLIT_DRIVER_YAW_GAIN: f64 = 6.0;

/// The split-friction stop with production ABS (the ABS lab's sliding-mode law on each front
/// wheel, select-low at the rear, a 0.7 s yaw-moment build-up, realistic sensors) and a
/// driver who counter-steers back to the line; after it, the trade-off table.
pub fn split_mu_abs() -> VehicleConfig {
    let mut c = split_mu_brake(SplitSteering::Counter);
    c.abs.controller.kind = AbsKind::SlidingMode;
    c.abs.rear_select_low = true;
    c.abs.buildup_s = super::split_mu::DEFAULT_BUILDUP_S;
    c.driver.yaw_gain_s = SPLIT_DRIVER_YAW_GAIN;
    c.split_mu_table = true;
    c
}

/// ISO 3888-2 at 80 km/h, throttle released.
pub fn lane_change() -> VehicleConfig {
    VehicleConfig {
        car: robot_steered(),
        manoeuvre: ManoeuvreConfig {
            kind: ManoeuvreKind::LaneChange,
            speed_kmh: 80.0,
            at_s: 0.0,
            t_end: 4.5,
            ..ManoeuvreConfig::default()
        },
        ..VehicleConfig::default()
    }
}

/// A turn at 80 km/h (30 deg at the steering wheel, about 0.5 g), then braking at 40 bar.
pub fn brake_in_turn() -> VehicleConfig {
    VehicleConfig {
        dt: BRAKING_DT,
        record_every: 2,
        manoeuvre: ManoeuvreConfig {
            kind: ManoeuvreKind::BrakeInTurn,
            speed_kmh: 80.0,
            at_s: 3.0,
            t_end: 15.0,
            steering_wheel_deg: 30.0,
            pedal_bar: 40.0,
            pedal_ramp_s: 0.2,
            ..ManoeuvreConfig::default()
        },
        ..VehicleConfig::default()
    }
}

/// Every vehicle preset, in the order the page lists them.
pub fn all() -> Vec<Preset<VehicleConfig>> {
    let g = "Vehicle test bed";
    let f = "FMVSS 126";
    let b = "Braking";
    vec![
        Preset::new("vehicle-step-steer", g, "Vehicle: a 0.05 rad road-wheel step at 60 km/h at the steering-rate limit, speed held (CommonRoad's reference: a steady yaw rate of 0.32 rad/s)", step_steer()),
        Preset::new("vehicle-step-steer-linear", g, "Vehicle: the same step on linear tyres without load transfer, the single-track model's closed form r = v delta / (L + K_us v^2)", step_steer_linear()),
        Preset::new("vehicle-lane-change", g, "Vehicle: ISO 3888-2's severe lane change at 80 km/h with a path-following driver, throttle released", lane_change()),
        Preset::new("vehicle-step-steer-snow-esc", g, "Vehicle: the step steer on snow with the yaw-rate PID ESC, its reference for a dry road: it spins (120 deg of heading) a car that without ESC only understeers (30 deg); a sideslip bound for snow with its rate lead and the kinematic sideslip cut it to 42 deg, the friction known to 30", step_steer_snow_esc()),
        Preset::new("vehicle-slowly-increasing-steer", f, "Vehicle: FMVSS 126 S7.6 at 80 km/h, the steering wheel turned at 13.5 deg/s, speed held: A is the angle of 0.3 g", slowly_increasing_steer()),
        Preset::new("vehicle-sine-with-dwell", f, "Vehicle: FMVSS 126 S7.9's sine with dwell at 80 km/h, the whole series from 1.5 A in both directions, judged by S5.2", sine_with_dwell()),
        Preset::new("vehicle-sine-with-dwell-esc", f, "Vehicle: the sine with dwell with ABS and ESC by controller II (44)/(50) with the fuzzy system: every run of the series passes S5.2, Theorem 2's bound checked while its assumptions hold", sine_with_dwell_esc()),
        Preset::new("vehicle-split-mu-brake", b, "Vehicle: full braking at 100 km/h on dry asphalt left and ice right, no ABS, steering held: the car yaws toward the high-friction side", split_mu_brake(SplitSteering::Held)),
        Preset::new("vehicle-split-mu-brake-counter", b, "Vehicle: the split-friction stop with a driver who counter-steers back to the line", split_mu_brake(SplitSteering::Counter)),
        Preset::new("vehicle-split-mu-abs", b, "Vehicle: the split-friction stop with ABS (sliding mode, select-low at the rear, a 0.7 s yaw-moment build-up) and a counter-steering driver, then the trade-off table: no ABS, ABS on each wheel, select-low, build-up, both", split_mu_abs()),
        Preset::new("vehicle-brake-in-turn", b, "Vehicle: a 0.5 g turn at 80 km/h, then braking at 40 bar with the steering held: the car tightens its line", brake_in_turn()),
    ]
}
