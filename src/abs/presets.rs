//! ABS-lab presets: every built-in surface with every controller from 100 km/h (quarter car
//! and two-axle), the dry-to-ice split road, and the MathWorks example on and off.

use super::config::{
    AbsConfig, AbsControllerConfig, AbsKind, BrakeConfig, DriverConfig, SegmentConfig,
    VehicleConfig,
};
use super::sensors::SensorsConfig;
use super::vehicle::Form;

/// Short preset names of the surfaces, with their built-in names.
pub const SURFACE_NAMES: [(&str, &str); 7] = [
    ("dry", "asphalt_dry"),
    ("wet", "asphalt_wet"),
    ("concrete", "concrete_dry"),
    ("cobble-dry", "cobblestone_dry"),
    ("cobble-wet", "cobblestone_wet"),
    ("snow", "snow"),
    ("ice", "ice"),
];

/// Short preset names of the controllers.
pub const CONTROLLER_NAMES: [(&str, AbsKind); 7] = [
    ("none", AbsKind::None),
    ("bang-bang", AbsKind::BangBang),
    ("rules", AbsKind::RuleBased),
    ("fuzzy", AbsKind::Fuzzy),
    ("smc", AbsKind::SlidingMode),
    ("search", AbsKind::OptimumSearch),
    ("id", AbsKind::SurfaceId),
];

/// A passenger car of 1500 kg from 100 km/h on `surface`, quarter car, tau = 10 ms,
/// T_d = 5 ms, the driver stepping to 150 bar, `kind` on every wheel, realistic sensors.
pub fn base(surface: &str, kind: AbsKind) -> AbsConfig {
    AbsConfig {
        v0_kmh: 100.0,
        dt: 1e-4,
        controller_period: 1e-3,
        t_max: 120.0,
        record_every: 20,
        cut_out_speed: 1.5,
        stop_speed: 0.05,
        vehicle: VehicleConfig {
            form: Form::QuarterCar,
            mass: 1500.0,
            g: 9.81,
            wheel_radius: 0.3,
            wheel_inertia: 1.0,
            cg_height: 0.55,
            wheelbase: 2.6,
            cg_to_front: 1.1,
            drag_area: 0.0,
            air_density: 1.2,
            rolling_resistance: 0.0,
            grade: 0.0,
            relaxation_length: 0.0,
            omega_max: 1000.0,
        },
        road: vec![SegmentConfig {
            from_m: 0.0,
            surface: surface.to_string(),
            table: vec![],
        }],
        brake: BrakeConfig {
            delay: 0.005,
            lag: 0.01,
            p_max: 200.0,
            gain: [20.0, 12.0],
            apply_rate: 200.0,
            release_rate: 400.0,
            rate_limit: None,
        },
        driver: DriverConfig {
            pressure: 150.0,
            ramp_time: 0.0,
        },
        controller: AbsControllerConfig {
            kind,
            hold_speed: sensed_hold_speed(kind),
            ..AbsControllerConfig::default()
        },
        // The controllers see only sensed and estimated signals (docs/abs-sensors.md);
        // `ideal` gives them the true state, for teaching the laws alone.
        sensors: SensorsConfig::realistic(),
        integrator: Default::default(),
        model_error: Default::default(),
    }
}

/// [`base`] with ideal sensing: the law reads the true state (`abs-dry-smc-ideal`, for
/// teaching the laws alone).
pub fn ideal_sensing(surface: &str, kind: AbsKind) -> AbsConfig {
    let mut c = base(surface, kind);
    c.sensors = SensorsConfig::ideal();
    c.controller.hold_speed = 0.0;
    c
}

/// `abs-<surface>-smc-predictor` and `-fuzzy-predictor`: [`base`] at T_d = 50 ms with the law
/// seeing the wheel predicted over the delay, and the low-speed hold below 7 m/s (at 50 ms the
/// law falls behind the wheel at low speed: docs/abs-lab.md).
pub fn predicted(surface: &str, kind: AbsKind) -> AbsConfig {
    let mut c = base(surface, kind);
    c.brake.delay = PREDICTED_DELAY;
    c.controller.predictor = true;
    c.controller.start_mu = predicted_start(kind);
    c.controller.hold_speed = PREDICTED_HOLD_SPEED;
    c
}

/// `abs-dry-<law>-mismatch`: [`base`] with the controller's model of the plant 10 % high on
/// every parameter it uses (wheel radius, wheel inertia, brake gain, brake lag, transport
/// delay and the car's mass; [`crate::abs::model_error`]); docs/abs-sensors.md gives each
/// error's cost alone.
pub fn mismatched(surface: &str, kind: AbsKind) -> AbsConfig {
    let mut c = base(surface, kind);
    let e = &mut c.model_error;
    (e.radius, e.inertia, e.brake_gain, e.lag, e.delay, e.mass) =
        (MISMATCH, MISMATCH, MISMATCH, MISMATCH, MISMATCH, MISMATCH);
    c
}

/// The model error of the mismatch presets, per cent.
pub const MISMATCH: f64 = 10.0;

/// The low-speed hold's speed in the presets with realistic sensors, m/s: below it the tone
/// wheels' edges come more than 13 ms apart (docs/abs-lab.md).
pub const SENSED_HOLD_SPEED: f64 = 3.0;

/// The hold speed with realistic sensors of the fuzzy law and the optimum search, m/s: on
/// edges 8 to 13 ms apart the fuzzy law (which reads the slip's rate) locked its wheel between
/// 3 and 4 m/s on wet asphalt, concrete, dry cobblestone and snow, and the search's dither
/// locked it on dry asphalt.
pub const SENSED_HOLD_SPEED_FUZZY: f64 = 5.0;

/// The hold speed of law `kind` with realistic sensors.
pub fn sensed_hold_speed(kind: AbsKind) -> f64 {
    match kind {
        AbsKind::Fuzzy | AbsKind::OptimumSearch => SENSED_HOLD_SPEED_FUZZY,
        _ => SENSED_HOLD_SPEED,
    }
}

/// The anticipating start's planning friction in the predictor presets
/// ([`crate::abs::anticipating_start`]; docs/abs-lab.md has the scan).
pub const PREDICTED_START_MU: f64 = 1.3;

/// The anticipating start of a predictor preset: on for the laws that command a pressure;
/// off for the fuzzy law, whose valve rates take the planned overshoot back too slowly on
/// snow and ice (its wheel locked there for 16-43 ms with the start).
pub fn predicted_start(kind: AbsKind) -> Option<f64> {
    (kind != AbsKind::Fuzzy).then_some(PREDICTED_START_MU)
}

/// The transport delay of the predictor presets, s.
pub const PREDICTED_DELAY: f64 = 0.05;

/// The low-speed hold's speed in the predictor presets, m/s.
pub const PREDICTED_HOLD_SPEED: f64 = 7.0;

/// `abs-<surface>-<controller>`, and with `-2axle` the two-axle vehicle.
pub fn surface_controller(surface: &str, kind: AbsKind, two_axle: bool) -> AbsConfig {
    let mut c = base(surface, kind);
    if two_axle {
        c.vehicle.form = Form::TwoAxle;
    }
    c
}

/// Dry asphalt for 15 m, then ice; `identify` puts surface identification around the
/// sliding-mode law, otherwise the law keeps its dry-road target.
///
/// The run brakes for 44-50 s, mostly on ice, so it takes `dt = 2e-4` s (five steps a
/// controller sample, a row every 2 ms as elsewhere): every lane's stopping distance is then
/// as close to `dt = 1e-5` as at the lab's usual 1e-4 (within 0.07 % against 0.15 %;
/// tests/abs_presets.rs, docs/speed.md), in half the steps.
pub fn dry_to_ice(identify: bool) -> AbsConfig {
    let kind = if identify {
        AbsKind::SurfaceId
    } else {
        AbsKind::SlidingMode
    };
    let mut c = base("asphalt_dry", kind);
    c.dt = 2e-4;
    c.record_every = 10;
    c.road.push(SegmentConfig {
        from_m: 15.0,
        surface: "ice".into(),
        table: vec![],
    });
    c
}

/// The MathWorks ABS example (sldemo_absbrake) in SI units: one wheel under a quarter of
/// the weight braking the whole 50 slug, its mu-slip table, bang-bang on `0.2 - slip` into
/// `100/(T_B s + 1)` and an integrator clamped to `[0, PBmax]` (`abs = true`), or the
/// pressure ramping to its maximum (`abs = false`).
pub fn mathworks(abs: bool) -> AbsConfig {
    const FT: f64 = 0.3048;
    const SLUG: f64 = 14.593_903;
    const LBFT: f64 = 1.355_818;
    let mu = [
        0.0, 0.4, 0.8, 0.97, 1.0, 0.98, 0.96, 0.94, 0.92, 0.9, 0.88, 0.855, 0.83, 0.81, 0.79, 0.77,
        0.75, 0.73, 0.72, 0.71, 0.7,
    ];
    let table = mu
        .iter()
        .enumerate()
        .map(|(i, &m)| [i as f64 * 0.05, m])
        .collect();
    let p_max = 1500.0 * LBFT; // brake torque, N m (K_f = 1)
    let rate = 100.0 * LBFT; // the hydraulics' 100 per second, N m/s
    let kind = if abs {
        AbsKind::BangBang
    } else {
        AbsKind::None
    };
    let mut c = base("table", kind);
    c.v0_kmh = 88.0 * FT * 3.6;
    c.controller_period = c.dt;
    c.cut_out_speed = 0.0;
    c.t_max = 60.0;
    c.vehicle.form = Form::Mathworks;
    c.vehicle.mass = 50.0 * SLUG;
    c.vehicle.g = 32.18 * FT;
    c.vehicle.wheel_radius = 15.0 / 12.0 * FT;
    c.vehicle.wheel_inertia = 5.0 * SLUG * FT * FT;
    c.road[0].table = table;
    c.brake = BrakeConfig {
        delay: 0.0,
        lag: 0.01,
        p_max,
        gain: [1.0, 1.0],
        apply_rate: rate,
        release_rate: rate,
        rate_limit: None,
    };
    // The pedal ramps as the example's integrator does with a constant +1.
    c.driver = DriverConfig {
        pressure: p_max,
        ramp_time: p_max / rate,
    };
    c.controller.target_slip = 0.2;
    // The example's controller reads the true slip, so this reference keeps ideal sensing.
    c.sensors = SensorsConfig::ideal();
    c.controller.hold_speed = 0.0;
    c
}
