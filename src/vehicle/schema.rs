//! The vehicle lab's form: every configuration field with its label, unit, bounds and the
//! manoeuvres, roads and tyres that use it (`smclab schema vehicle`, wasm `schema()`).

use crate::abs::friction::SURFACES;
use crate::form::{field, is, json, number, Field, FieldKind, FirstStep, LabSchema, Slider};
use std::sync::OnceLock;

const MAN: &str = "Manoeuvre";
const ROAD: &str = "Road";
const CAR: &str = "Car";
const TYRE: &str = "Tyres";
const ACT: &str = "Steering and brakes";
const DRV: &str = "Driver and integration";
const UNIT: &str = "ABS and sensors";
const ESC: &str = "ESC";

/// The manoeuvres with their labels.
pub const MANOEUVRES: &[(&str, &str)] = &[
    ("step_steer", "step steer"),
    (
        "slowly_increasing_steer",
        "slowly increasing steer (FMVSS 126 S7.6)",
    ),
    ("sine_with_dwell", "sine with dwell (FMVSS 126 S7.9)"),
    ("split_mu_brake", "braking on split friction"),
    ("lane_change", "lane change (ISO 3888-2)"),
    ("brake_in_turn", "braking in a turn"),
];

fn on(f: Field, kinds: &[&str]) -> Field {
    f.when(vec![is("manoeuvre.kind", kinds)])
}

fn surfaces() -> Vec<(&'static str, &'static str)> {
    SURFACES.iter().map(|s| (s.name, s.label)).collect()
}

/// The vehicle lab's schema.
pub fn schema() -> LabSchema {
    let swd = &["sine_with_dwell"];
    let brakes = &["split_mu_brake", "brake_in_turn"];
    let surf = surfaces();
    let mf = |path: &'static str, label: &'static str| {
        number(path, label)
            .when(vec![is("car.tyre.kind", &["magic_formula"])])
            .group(TYRE)
    };
    let linear = |path: &'static str, label: &'static str| {
        number(path, label)
            .unit("1/rad")
            .within(0.5, 200.0)
            .when(vec![is("car.tyre.kind", &["linear"])])
            .group(TYRE)
    };
    let real = |f: Field| f.when(vec![is("sensors.mode", &["realistic"])]).group(UNIT);
    let mut fields = vec![
        field("manoeuvre.kind", "manoeuvre", FieldKind::Select)
            .options(MANOEUVRES)
            .group(MAN),
        number("manoeuvre.speed_kmh", "speed")
            .unit("km/h")
            .within(5.0, 250.0)
            .group(MAN),
        number("manoeuvre.at_s", "starts at")
            .unit("s")
            .within(0.0, 100.0)
            .group(MAN)
            .help("when the steering (braking: the pedal) begins"),
        number("manoeuvre.t_end", "length")
            .unit("s")
            .within(0.1, 600.0)
            .group(MAN)
            .help("the run's length (a stop's longest); the sine with dwell sets its own"),
        on(number("manoeuvre.road_wheel_angle", "road-wheel step δ").unit("rad").within(-1.0, 1.0), &["step_steer"]).group(MAN),
        on(number("manoeuvre.rate_deg_s", "steering rate").unit("deg/s").within(0.1, 1000.0), &["slowly_increasing_steer"]).group(MAN),
        on(field("manoeuvre.amplitude_deg", "shown amplitude", FieldKind::Optional).unit("deg").within(1.0, 720.0), swd)
            .group(MAN)
            .help("the steering-wheel amplitude of the run drawn; empty: the series' largest"),
        on(field("manoeuvre.a_deg", "A", FieldKind::Optional).unit("deg").within(0.5, 300.0), swd)
            .group(MAN)
            .help("the steering-wheel angle of 0.3 g (S7.6); empty: measured on this car"),
        on(field("manoeuvre.series", "series", FieldKind::Bool).bool_labels("the whole S7.9 series", "one run"), swd).group(MAN),
        on(field("manoeuvre.left_first", "first steer", FieldKind::Bool).bool_labels("left", "right"), swd).group(MAN),
        on(number("manoeuvre.frequency_hz", "frequency").unit("Hz").within(0.1, 5.0), swd).group(MAN),
        on(number("manoeuvre.dwell_s", "dwell").unit("s").within(0.0, 5.0), swd).group(MAN),
        on(number("manoeuvre.after_s", "after the steer").unit("s").within(1.75, 60.0), swd).group(MAN),
        on(number("manoeuvre.pedal_bar", "pedal").unit("bar").within(0.0, 400.0), brakes).group(MAN),
        on(number("manoeuvre.pedal_ramp_s", "pedal ramp").unit("s").within(0.0, 10.0), brakes).group(MAN),
        on(field("manoeuvre.steering", "steering", FieldKind::Select).options(&[("held", "held straight"), ("counter", "counter-steering driver")]), &["split_mu_brake"]).group(MAN),
        on(number("manoeuvre.steering_wheel_deg", "steering wheel").unit("deg").within(-720.0, 720.0), &["brake_in_turn"]).group(MAN),
        on(field("manoeuvre.hold_speed", "speed", FieldKind::Bool).bool_labels("held", "coasting"), &["lane_change"]).group(MAN),
        field("road.kind", "road", FieldKind::Select)
            .options(&[("uniform", "uniform"), ("split", "split left/right"), ("jump", "a jump"), ("patches", "patches")])
            .group(ROAD),
        field("road.surface", "surface (left, before)", FieldKind::Select).options(&surf).group(ROAD),
        field("road.other", "other (right, after)", FieldKind::Select)
            .options(&surf)
            .when(vec![is("road.kind", &["split", "jump"])])
            .group(ROAD),
        number("road.split_y", "split at y").unit("m").within(-100.0, 100.0).when(vec![is("road.kind", &["split"])]).group(ROAD),
        number("road.at_x", "jump at x").unit("m").within(-1e5, 1e5).when(vec![is("road.kind", &["jump"])]).group(ROAD),
        json("road.patches", "patches")
            .when(vec![is("road.kind", &["patches"])])
            .group(ROAD)
            .help("[{\"x\": [from, to], \"y\": [from, to], \"surface\": \"ice\"}, ...]"),
        number("grade", "grade").unit("rad").within(-0.5, 0.5).group(ROAD),
        number("car.mass", "m").unit("kg").within(100.0, 50_000.0).group(CAR),
        number("car.yaw_inertia", "I_z").unit("kg m²").within(10.0, 1e6).group(CAR),
        number("car.a", "a (CG to front)").unit("m").within(0.2, 5.0).group(CAR),
        number("car.b", "b (CG to rear)").unit("m").within(0.2, 5.0).group(CAR),
        number("car.cg_height", "h (CG height)").unit("m").within(0.0, 3.0).group(CAR),
        number("car.track_front", "t_f").unit("m").within(0.5, 3.0).group(CAR),
        number("car.track_rear", "t_r").unit("m").within(0.5, 3.0).group(CAR),
        number("car.roll_share_front", "front roll share").within(0.0, 1.0).group(CAR),
        field("car.load_transfer", "load transfer", FieldKind::Bool).bool_labels("on", "off").group(CAR),
        number("car.load_transfer_lag", "load transfer lag").unit("s").within(1e-3, 1.0).when(vec![is("car.load_transfer", &["true"])]).group(CAR),
        number("car.wheel_radius", "R").unit("m").within(0.1, 1.5).group(CAR),
        number("car.wheel_inertia", "I_w").unit("kg m²").within(0.1, 100.0).group(CAR),
        number("car.drag_area", "C_d A").unit("m²").within(0.0, 20.0).group(CAR),
        number("car.air_density", "ρ air").unit("kg/m³").within(0.0, 2.0).group(CAR),
        number("car.rolling_resistance", "f_r").within(0.0, 0.1).group(CAR),
        number("car.length", "length").unit("m").within(1.0, 20.0).group(CAR),
        number("car.width", "width W").unit("m").within(0.5, 3.0).group(CAR),
        number("car.drive_share_front", "front drive share").within(0.0, 1.0).group(CAR),
        number("car.drive_torque_max", "largest drive torque").unit("N m").within(0.0, 1e5).group(CAR),
        field("car.tyre.kind", "tyre", FieldKind::Select)
            .options(&[("magic_formula", "magic formula (MF 5.2)"), ("linear", "linear")])
            .group(TYRE),
        mf("car.tyre.mf.p_dx1", "p_dx1 (peak μ_x)").within(0.1, 3.0),
        mf("car.tyre.mf.p_kx1", "p_kx1 (slip stiffness)").within(1.0, 200.0),
        mf("car.tyre.mf.p_cx1", "p_cx1").within(0.1, 3.0),
        mf("car.tyre.mf.p_ex1", "p_ex1").within(-10.0, 1.0),
        mf("car.tyre.mf.p_dy1", "p_dy1 (peak μ_y)").within(0.1, 3.0),
        mf("car.tyre.mf.p_ky1", "|p_ky1| (cornering stiffness)").unit("1/rad").within(1.0, 200.0),
        mf("car.tyre.mf.p_cy1", "p_cy1").within(0.1, 3.0),
        mf("car.tyre.mf.p_ey1", "p_ey1").within(-10.0, 1.0),
        mf("car.tyre.mf.r_bx1", "r_bx1").within(-100.0, 100.0),
        mf("car.tyre.mf.r_bx2", "r_bx2").within(-100.0, 100.0),
        mf("car.tyre.mf.r_cx1", "r_cx1").within(-100.0, 100.0),
        mf("car.tyre.mf.r_ex1", "r_ex1").within(-100.0, 100.0),
        mf("car.tyre.mf.r_by1", "r_by1").within(-100.0, 100.0),
        mf("car.tyre.mf.r_by2", "r_by2").within(-100.0, 100.0),
        mf("car.tyre.mf.r_cy1", "r_cy1").within(-100.0, 100.0),
        mf("car.tyre.mf.r_ey1", "r_ey1").within(-100.0, 100.0),
        linear("car.tyre.front_cornering", "front c_α / F_z"),
        linear("car.tyre.rear_cornering", "rear c_α / F_z"),
        linear("car.tyre.longitudinal", "c_κ / F_z").unit(""),
        number("car.relaxation_length", "relaxation length σ").unit("m").within(0.0, 3.0).group(TYRE).help("0: the slip angle acts at once"),
        number("car.steering_ratio", "steering ratio").within(1.0, 40.0).group(ACT),
        number("car.steer_max", "largest δ").unit("rad").within(0.01, 1.5).group(ACT),
        number("car.steer_rate_max", "largest δ rate").unit("rad/s").within(0.01, 20.0).group(ACT),
        number("car.brake_torque_100bar", "brake torque at 100 bar").unit("N m").within(0.0, 1e5).group(ACT),
        number("car.brake_share_front", "front brake share").within(0.0, 1.0).group(ACT),
        number("car.brake_delay", "T_d (delay)").unit("s").within(0.0, 0.5).group(ACT),
        number("car.brake_lag", "τ (lag)").unit("s").within(1e-3, 1.0).group(ACT),
        number("car.brake_p_max", "P_max").unit("bar").within(1.0, 400.0).group(ACT),
        number("driver.preview_s", "driver preview").unit("s").within(0.05, 5.0).when(vec![is("manoeuvre.kind", &["lane_change", "split_mu_brake"])]).group(DRV),
        number("driver.lag_s", "driver lag").unit("s").within(0.0, 2.0).when(vec![is("manoeuvre.kind", &["lane_change", "split_mu_brake"])]).group(DRV),
        number("driver.rate_deg_s", "driver's steering rate").unit("deg/s").within(1.0, 5000.0).when(vec![is("manoeuvre.kind", &["lane_change", "split_mu_brake"])]).group(DRV),
        number("driver.yaw_gain_s", "driver's yaw feedback").unit("s").within(0.0, 10.0).when(vec![is("manoeuvre.kind", &["lane_change", "split_mu_brake"])]).group(DRV).help("the driver also steers -k (r - r_path) at the steering wheel; 0: the path alone"),
        field("abs.rear_select_low", "rear axle", FieldKind::Bool).bool_labels("select-low", "each wheel").group(UNIT),
        number("abs.buildup_s", "yaw-moment build-up T_b").unit("s").within(0.0, 5.0).group(UNIT).help("the high-friction front wheel may lead the low one by P_driver (t - t0)/T_b; 0: off"),
        on(field("split_mu_table", "trade-off table", FieldKind::Bool).bool_labels("after the run", "off"), &["split_mu_brake"]).group(UNIT),
        number("abs.apply_rate", "valve apply rate").unit("bar/s").within(1.0, 1e5).when(vec![is("abs.controller.kind", &["bang_bang", "rule_based"])]).group(UNIT),
        number("abs.release_rate", "valve release rate").unit("bar/s").within(1.0, 1e5).when(vec![is("abs.controller.kind", &["bang_bang", "rule_based"])]).group(UNIT),
        field("sensors.mode", "sensors", FieldKind::Select).options(&[("realistic", "realistic: tone wheels, accelerometers, gyro"), ("ideal", "ideal: the true state")]).group(UNIT),
        real(field("sensors.teeth", "tone-wheel teeth", FieldKind::Integer).within(4.0, 1000.0)),
        real(number("sensors.edge_jitter", "edge jitter").unit("s").within(0.0, 1e-3)),
        real(number("sensors.wheel_accel_filter", "wheel acceleration filter").unit("s").within(1e-4, 0.5)),
        real(number("sensors.accel_noise", "accelerometer noise").unit("m/s²").within(0.0, 5.0)),
        real(number("sensors.accel_bias", "accelerometer bias").unit("m/s²").within(-5.0, 5.0)),
        real(number("sensors.gyro_noise", "gyro noise").unit("rad/s").within(0.0, 1.0)),
        real(number("sensors.gyro_bias", "gyro bias").unit("rad/s").within(-1.0, 1.0)),
        real(number("sensors.pressure_noise", "pressure noise").unit("bar").within(0.0, 20.0)),
        real(number("sensors.estimator_gain", "reference speed gain").unit("1/s").within(1.0, 1e5)),
        real(number("sensors.free_rolling_pressure", "free rolling below").unit("bar").within(0.0, 50.0)),
        real(field("sensors.seed", "noise seed", FieldKind::Integer).within(0.0, 1e15)),
        number("dt", "dt").unit("s").within(1e-5, 5e-3).group(DRV).help("classical RK4's step, cut into sub-steps where the wheels' spin mode needs them"),
        field("substeps_max", "sub-steps at most", FieldKind::Integer).within(1.0, 1024.0).group(DRV).help("RK4 sub-steps a step may take where the wheels' spin mode needs them; 1: none, the run stops by name past RK4's limit"),
        field("record_every", "a row every", FieldKind::Integer).within(1.0, 1e6).group(DRV).help("steps"),
        number("v_stop", "stopped below").unit("m/s").within(0.1, 20.0).group(DRV),
    ];
    fields.extend(abs_law_fields());
    fields.extend(esc_fields());
    LabSchema {
        lab: <super::VehicleLab as crate::lab::LabDef>::NAME,
        title: <super::VehicleLab as crate::lab::LabDef>::TITLE,
        fields,
        first_step: FirstStep {
            intro: "A car that brakes, steers and skids on its four tyres, the test bed the report's controllers are for: steer it, brake it on split friction and put it through FMVSS 126's sine with dwell.",
            lesson: "vehicle-understeer",
            action: "Start: understeer and oversteer",
        },
    }
    .with_controls(SLIDERS, KEY_FIELDS)
}

/// The ABS lab's law fields under `abs.controller.`, in use as there; the lab's features the
/// vehicle does not have yet (the prediction, the anticipating start, the low-speed hold) kept
/// out of the panel (the model refuses them by name). Made once: a field's path is static.
fn abs_law_fields() -> Vec<Field> {
    static FIELDS: OnceLock<Vec<Field>> = OnceLock::new();
    let leak = |p: &str| -> &'static str { Box::leak(format!("abs.{p}").into_boxed_str()) };
    FIELDS
        .get_or_init(|| {
            let absent = [
                "controller.predictor",
                "controller.start_mu",
                "controller.hold",
            ];
            crate::abs::schema::schema()
                .fields
                .into_iter()
                .filter(|f| f.path.starts_with("controller."))
                .map(|mut f| {
                    let shown = !absent.iter().any(|a| f.path.starts_with(a));
                    f.path = leak(f.path);
                    for all in &mut f.used_when {
                        all.retain(|c| c.path.starts_with("controller."));
                        for c in all.iter_mut() {
                            c.path = leak(c.path);
                        }
                    }
                    f.group = shown.then_some(UNIT);
                    f.live = false;
                    f.slider = None;
                    f.key = false;
                    f
                })
                .collect()
        })
        .clone()
}

/// The ESC's fields: the reference, the allocation, and each law's own.
fn esc_fields() -> Vec<Field> {
    let on = |f: Field, kinds: &[&str]| f.when(vec![is("esc.kind", kinds)]).group(ESC);
    let any = &["pid", "fuzzy", "rbf", "self_organising"];
    let adaptive = &["fuzzy", "rbf", "self_organising"];
    let nets = &["rbf", "self_organising"];
    let observer = |f: Field| {
        f.when(vec![
            is("esc.kind", any),
            is("esc.sideslip.source", &["sliding_mode"]),
        ])
        .group(ESC)
    };
    vec![
        field("esc.kind", "ESC law", FieldKind::Select)
            .options(&[
                ("off", "off"),
                ("pid", "PID (baseline)"),
                ("fuzzy", "controller II (44), fuzzy system"),
                ("rbf", "controller II (44), RBF network"),
                (
                    "self_organising",
                    "controller II (44), self-organising network",
                ),
            ])
            .group(ESC)
            .help(
                "the corrective yaw moment from the yaw-rate error; needs an ABS law on the wheels",
            ),
        on(number("esc.mu_ref", "reference μ").within(0.05, 2.0), any)
            .help("the friction of the reference's bound 0.85 μ g / v and of β_max"),
        on(
            field("esc.beta_max", "sideslip bound β_max", FieldKind::Optional)
                .unit("rad")
                .within(0.005, 1.0),
            any,
        )
        .help("empty: atan(0.02 μ g)"),
        on(
            number("esc.beta_gain", "pull past β_max")
                .unit("1/s")
                .within(0.0, 100.0),
            any,
        ),
        on(
            number("esc.beta_rate_s", "sideslip-rate lead τ_β")
                .unit("s")
                .within(0.0, 5.0),
            any,
        )
        .help("the bound is on β + τ_β β', β' = a_y/v − r measured: 0 for β alone"),
        on(
            number("esc.m_max", "largest moment M_max")
                .unit("N m")
                .within(1.0, 1e5),
            any,
        ),
        on(
            number("esc.deadband", "deadband")
                .unit("N m")
                .within(0.0, 1e4),
            any,
        ),
        on(
            number("esc.min_speed_kmh", "works above")
                .unit("km/h")
                .within(0.0, 300.0),
            any,
        ),
        on(
            number("esc.threshold", "acts past |r − r_ref|")
                .unit("rad/s")
                .within(0.0, 10.0),
            any,
        )
        .help("below it no moment is made (the law still learns)"),
        on(
            field("esc.sideslip.source", "sideslip from", FieldKind::Select).options(&[
                ("sliding_mode", "the sliding-mode observer"),
                ("kinematic", "the kinematic relation"),
                ("true_state", "the true state"),
            ]),
            any,
        ),
        observer(
            number("esc.sideslip.gain", "observer gain k")
                .unit("m/s²")
                .within(0.0, 100.0),
        ),
        observer(
            number("esc.sideslip.boundary", "observer layer φ")
                .unit("m/s²")
                .within(1e-3, 10.0),
        ),
        observer(number("esc.sideslip.trust", "linear model trusted below").within(0.05, 1.0))
            .help("the share of μ g of |a_y| where the correction is gone"),
        observer(
            number("esc.sideslip.lost_after_s", "model lost after")
                .unit("s")
                .within(0.01, 100.0),
        )
        .help("the correction held at its bound this long: the observer runs on the kinematic relation until the innovation is back inside φ as long"),
        on(json("esc.pid_gains", "k_p, k_i, k_d"), &["pid"])
            .help("[N m per rad/s, per rad, per rad/s²]"),
        on(
            number("esc.pid_tau_d", "derivative filter")
                .unit("s")
                .within(1e-4, 1.0),
            &["pid"],
        ),
        on(
            number("esc.lambda", "surface λ")
                .unit("1/s")
                .within(0.0, 1e3),
            adaptive,
        )
        .help("σ = λ ∫e + e"),
        on(
            number("esc.mu", "μ of (44)").unit("1/s").within(1e-3, 1e3),
            adaptive,
        ),
        on(json("esc.gamma", "γ_f, γ_g"), adaptive),
        on(json("esc.theta_f_bounds", "θ_f bounds"), adaptive).help("[lower, upper], rad/s²"),
        on(json("esc.theta_g_bounds", "θ_g bounds"), adaptive)
            .help("[lower > 0, upper], 1/(kg m²)"),
        on(number("esc.theta_f0", "θ_f(0)"), adaptive),
        on(
            field("esc.theta_g0", "θ_g(0)", FieldKind::Optional),
            adaptive,
        )
        .help("empty: 1/I_z"),
        on(json("esc.d_fg", "d_f, d_g"), adaptive)
            .help("the approximation errors' bounds (21), (40)"),
        on(json("esc.eps", "ε1, ε2, ε3 of (50)"), adaptive)
            .help("Theorem 2's bound is sqrt(Σε/μ) after the start"),
        on(
            field("esc.g_lower", "g lower bound", FieldKind::Optional),
            adaptive,
        )
        .help("empty: θ_g's lower bound"),
        on(
            field("esc.anti_windup", "protection at M_max", FieldKind::Select)
                .options(&[("off", "off"), ("freeze", "freeze adaptation")]),
            adaptive,
        ),
        on(json("esc.network.grid", "RBF grid"), nets),
        on(json("esc.network.widths", "RBF widths"), nets).help("empty: the grid spacing"),
        on(
            field("esc.network.max_units", "most units", FieldKind::Integer).within(1.0, 400.0),
            &["self_organising"],
        ),
        on(
            number("esc.network.grow_distance", "grow beyond").within(0.0, 100.0),
            &["self_organising"],
        )
        .help("widths from the nearest unit"),
        on(
            number("esc.network.grow_error", "grow above |e|")
                .unit("rad/s")
                .within(0.0, 10.0),
            &["self_organising"],
        ),
        on(json("esc.fuzzy", "fuzzy sets on β, r"), adaptive),
    ]
}

/// The range controls. The lab takes no change while it runs, so a drag re-runs it.
const SLIDERS: &[(&str, Slider)] = &[
    ("manoeuvre.speed_kmh", Slider::linear(10.0, 200.0)),
    ("manoeuvre.road_wheel_angle", Slider::linear(-0.2, 0.2)),
    ("manoeuvre.pedal_bar", Slider::linear(0.0, 200.0)),
    ("car.cg_height", Slider::linear(0.2, 1.5)),
    ("car.roll_share_front", Slider::linear(0.0, 1.0)),
    ("car.a", Slider::linear(0.5, 2.5)),
];

/// The lab's key knobs, shown first.
const KEY_FIELDS: &[&str] = &[
    "manoeuvre.kind",
    "manoeuvre.speed_kmh",
    "road.kind",
    "road.surface",
    "road.other",
    "car.tyre.kind",
];
