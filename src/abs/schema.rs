//! The ABS lab's form: every configuration field with its label, unit, bounds and the laws
//! that use it (`smclab schema abs`, wasm `schema()`).

use super::friction::SURFACES;
use crate::form::{
    field, is, is_true, json, number, Condition, Field, FieldKind, FirstStep, LabSchema, Slider,
};

const STOP: &str = "Stop";
const BRAKE: &str = "Brake hydraulics";
const LAW: &str = "Controller (charted lane)";
const RUN: &str = "Run";
const VEHICLE: &str = "Vehicle";
const SENSORS: &str = "Sensors";
const MODEL: &str = "The controller's model";
/// The ABS laws with their labels, in the order the page lists its lanes.
pub const CONTROLLERS: &[(&str, &str)] = &[
    ("none", "no ABS"),
    ("bang_bang", "bang-bang"),
    ("rule_based", "rule-based (Fig. 4)"),
    ("fuzzy", "fuzzy [25]"),
    ("sliding_mode", "sliding mode [24]"),
    ("optimum_search", "optimum search [3]"),
    ("surface_id", "surface identification"),
];

/// In use by a law of `kinds`, or by surface identification around one of them.
fn used_by(f: Field, kinds: &[&str]) -> Field {
    let mut f = f.when(vec![is("controller.kind", kinds)]);
    let inner: Vec<&str> = kinds
        .iter()
        .copied()
        .filter(|k| matches!(*k, "fuzzy" | "sliding_mode"))
        .collect();
    if !inner.is_empty() {
        f = f.when(vec![
            is("controller.kind", &["surface_id"]),
            is("controller.id_inner", &inner),
        ]);
    }
    f
}

/// Every ABS law but `none` (the low-speed hold's fields).
fn every_law() -> Vec<Condition> {
    let laws: Vec<&str> = CONTROLLERS
        .iter()
        .map(|(kind, _)| *kind)
        .filter(|kind| *kind != "none")
        .collect();
    vec![is("controller.kind", &laws)]
}

fn identification() -> Vec<Condition> {
    vec![is("controller.kind", &["surface_id"])]
}

fn fitting() -> Vec<Condition> {
    vec![
        is("controller.kind", &["surface_id"]),
        is("controller.id_method", &["fit", "fit_only"]),
    ]
}

/// The surface options: the built-in tables and a table of one's own.
fn surfaces() -> Vec<(&'static str, &'static str)> {
    let mut out: Vec<_> = SURFACES.iter().map(|s| (s.name, s.label)).collect();
    out.push(("table", "own table (JSON)"));
    out
}

/// The ABS lab's schema.
pub fn schema() -> LabSchema {
    let (s, b, l, r, v) = (STOP, BRAKE, LAW, RUN, VEHICLE);
    let form = |name: &str| vec![is("vehicle.form", &[name])];
    let two_axle = || form("two_axle");
    let fields = vec![
        number("v0_kmh", "v_0")
            .unit("km/h")
            .within(0.1, 400.0)
            .group(s)
            .help("initial speed"),
        field("road.0.surface", "surface", FieldKind::Select)
            .options(&surfaces())
            .group(s)
            .help("the mu-slip table of the first road segment (Figure 2)"),
        json("road", "road").help("road segments [{from_m, surface, table?}] by start position"),
        json("road.0.table", "own table")
            .help("[slip, mu] points of the first segment when its surface is \"table\""),
        field("vehicle.form", "vehicle", FieldKind::Select)
            .options(&[
                ("quarter_car", "quarter car"),
                ("two_axle", "two-axle"),
                ("mathworks", "MathWorks wheel"),
            ])
            .group(s),
        number("driver.pressure", "pedal")
            .unit("bar")
            .non_negative()
            .group(s)
            .help("the driver's pressure demand"),
        number("driver.ramp_time", "ramp")
            .unit("s")
            .non_negative()
            .group(s)
            .help("time to reach the demand; 0 for a step"),
        number("brake.delay", "T_d")
            .unit("s")
            .within(0.0, 1.0)
            .group(b)
            .help("transport delay of the hydraulics and pad travel, a whole number of dt"),
        number("brake.lag", "τ")
            .unit("s")
            .positive()
            .group(b)
            .help("first-order lag"),
        number("brake.p_max", "P_max")
            .unit("bar")
            .positive()
            .group(b),
        used_by(
            number("brake.apply_rate", "apply").unit("bar/s").positive(),
            &["bang_bang", "rule_based"],
        )
        .group(b),
        used_by(
            number("brake.release_rate", "release")
                .unit("bar/s")
                .positive(),
            &["bang_bang", "rule_based"],
        )
        .group(b),
        json("brake.gain", "K_b").help("brake torque per bar of one wheel, [front, rear], N m/bar"),
        json("brake.rate_limit", "rate limits")
            .help("[rise, fall] of the pressure, bar/s, or null"),
        field("controller.kind", "law", FieldKind::Select)
            .options(CONTROLLERS)
            .group(l),
        field("controller.id_inner", "inner", FieldKind::Select)
            .options(&[("sliding_mode", "sliding mode"), ("fuzzy", "fuzzy")])
            .when(identification())
            .group(l),
        used_by(
            number("controller.target_slip", "λ*").within(0.0, 1.0),
            &[
                "bang_bang",
                "fuzzy",
                "sliding_mode",
                "surface_id",
                "optimum_search",
            ],
        )
        .group(l)
        .help("target slip (the start for search and identification)"),
        used_by(
            number("controller.smc_gain", "k").unit("1/s").positive(),
            &["sliding_mode", "optimum_search"],
        )
        .group(l),
        used_by(
            number("controller.smc_boundary", "φ").positive(),
            &["sliding_mode", "optimum_search"],
        )
        .group(l)
        .help("boundary layer"),
        used_by(
            number("controller.fuzzy_error_scale", "e scale").positive(),
            &["fuzzy"],
        )
        .group(l),
        used_by(
            number("controller.fuzzy_rate_scale", "ė scale")
                .unit("1/s")
                .positive(),
            &["fuzzy"],
        )
        .group(l),
        used_by(
            number("controller.fuzzy_rate_max", "Ṗ max")
                .unit("bar/s")
                .positive(),
            &["fuzzy"],
        )
        .group(l),
        used_by(json("controller.fuzzy_table", "rule table"), &["fuzzy"])
            .help("5 x 5 entries in [-1, 1]: rows slip error NB..PB, columns slip rate NB..PB"),
        used_by(
            number("controller.decel_threshold", "−ω̇R >")
                .unit("m/s²")
                .positive(),
            &["rule_based"],
        )
        .group(l),
        used_by(
            number("controller.accel_threshold", "ω̇R >")
                .unit("m/s²")
                .positive(),
            &["rule_based"],
        )
        .group(l),
        used_by(
            number("controller.slip_threshold", "λ >").within(0.0, 1.0),
            &["rule_based"],
        )
        .group(l),
        used_by(
            number("controller.search_ramp", "ρ").unit("1/s").positive(),
            &["optimum_search"],
        )
        .group(l),
        used_by(
            number("controller.search_alpha", "α").positive(),
            &["optimum_search"],
        )
        .group(l),
        used_by(
            number("controller.search_slip_rate", "K")
                .unit("1/s")
                .positive(),
            &["optimum_search"],
        )
        .group(l),
        used_by(
            json("controller.search_range", "search range"),
            &["optimum_search"],
        ),
        number("controller.id_forgetting", "forget")
            .unit("s")
            .positive()
            .when(vec![
                is("controller.kind", &["surface_id"]),
                is("controller.id_method", &["catalogue", "fit"]),
            ])
            .group(l)
            .help("forgetting time of the catalogue's misfit sums (the fit compares its own with them on the same time)"),
        number("controller.id_min_slip", "least slip")
            .within(0.0, 0.5)
            .when(identification()),
        field("controller.predictor", "predict T_d", FieldKind::Bool)
            .bool_labels("on", "off")
            .help("the law sees the wheel predicted over the transport delay")
            .when(vec![is(
                "controller.kind",
                &["sliding_mode", "fuzzy", "optimum_search", "surface_id"],
            )])
            .group(l),
        number("controller.predictor_slope", "prior dF/dλ")
            .within(0.0, 200.0)
            .help("the predictor's tire-force slope per newton of load before it has samples")
            .when(vec![is_true("controller.predictor")])
            .group(l),
        field("controller.predictor_slope_window", "slope window", FieldKind::Optional)
            .unit("s")
            .within(0.0, 10.0)
            .help("the slope from a regression over this window (0: successive samples; none: 0 with ideal sensors, 0.03 s with realistic ones)")
            .when(vec![is_true("controller.predictor")])
            .group(l),
        field("controller.start_mu", "start plans μ", FieldKind::Optional)
            .within(0.01, 2.0)
            .help("the anticipating start: the first commands build the pressure at the driver's rate up to μ N R / K_b, then the slip law takes over (none: the law from the first sample; with a delay it needs the prediction)")
            .when(vec![is(
                "controller.kind",
                &["sliding_mode", "fuzzy", "optimum_search", "surface_id"],
            )])
            .group(l),
        number("controller.hold_speed", "hold below")
            .unit("m/s")
            .within(0.0, 30.0)
            .help("the low-speed hold: below this speed the law hands over to a held share of the pressure it averaged above it (0: off)")
            .when(every_law())
            .group(l),
        number("controller.hold_fraction", "hold share")
            .within(0.1, 1.0)
            .help("the held share of the average pressure")
            .when(every_law())
            .group(l),
        number("controller.hold_release_slip", "hold release λ")
            .within(0.01, 1.0)
            .help("a slip reading above this releases the hold to half its pressure")
            .when(every_law())
            .group(l),
        field("controller.id_method", "identify by", FieldKind::Select)
            .options(&[
                ("catalogue", "the 7 built-in surfaces"),
                ("fit", "Burckhardt fit against the 7 (any road)"),
                ("fit_only", "Burckhardt fit alone"),
            ])
            .when(identification())
            .group(l),
        number("controller.id_dither", "dither")
            .within(0.0, 0.2)
            .help("amplitude of the target slip's dither while fitting")
            .when(fitting())
            .group(l),
        number("controller.id_dither_hz", "dither f")
            .unit("Hz")
            .within(0.01, 100.0)
            .when(fitting())
            .group(l),
        number("controller.id_fit_forgetting", "fit forget")
            .unit("s")
            .within(1e-3, 100.0)
            .when(fitting())
            .group(l)
            .help("forgetting time of the fitted curve's estimators"),
        number("cut_out_speed", "cut-out")
            .unit("m/s")
            .non_negative()
            .group(r),
        number("vehicle.relaxation_length", "relax. len.")
            .unit("m")
            .non_negative()
            .group(r)
            .help("tire relaxation length: first-order slip dynamics; 0 for none"),
        number("controller_period", "T_s")
            .unit("s")
            .positive()
            .group(r)
            .help("controller sample period, a whole multiple of dt"),
        number("dt", "dt").unit("s").within(1e-6, 1e-3).group(r),
        number("t_max", "t_max")
            .unit("s")
            .positive()
            .help("the run gives up (as stopped at a limit) after this time"),
        field("record_every", "record every", FieldKind::Integer).within(1.0, 1e9),
        number("stop_speed", "stop speed").unit("m/s").positive(),
        number("vehicle.mass", "m").unit("kg").positive().group(v),
        number("vehicle.g", "g").unit("m/s²").positive(),
        number("vehicle.wheel_radius", "R")
            .unit("m")
            .positive()
            .group(v),
        number("vehicle.wheel_inertia", "J_w")
            .unit("kg m²")
            .positive()
            .group(v),
        number("vehicle.cg_height", "h")
            .unit("m")
            .non_negative()
            .when(two_axle())
            .group(v)
            .help("centre-of-gravity height, below a quarter of the wheelbase"),
        number("vehicle.wheelbase", "L")
            .unit("m")
            .positive()
            .when(two_axle())
            .group(v),
        number("vehicle.cg_to_front", "a")
            .unit("m")
            .positive()
            .when(two_axle())
            .group(v)
            .help("front axle to the centre of gravity, below the wheelbase"),
        number("vehicle.drag_area", "C_d A")
            .unit("m²")
            .non_negative()
            .group(v),
        number("vehicle.air_density", "ρ_air")
            .unit("kg/m³")
            .non_negative(),
        number("vehicle.rolling_resistance", "f_r")
            .within(0.0, 0.5)
            .group(v),
        number("vehicle.grade", "grade")
            .within(-1.0, 1.0)
            .group(v)
            .help("rise over run, positive uphill"),
        number("vehicle.omega_max", "ω_max")
            .unit("rad/s")
            .positive(),
    ];
    let mut fields = fields;
    fields.extend(sensors());
    fields.extend(model_error());
    fields.extend(crate::integrator::choice::schema_fields(RUN, false));
    LabSchema {
        lab: <super::AbsLab as crate::lab::LabDef>::NAME,
        title: <super::AbsLab as crate::lab::LabDef>::TITLE,
        fields,
        first_step: FirstStep {
            intro: "A car brakes hard on a chosen road: without ABS its wheels lock and it slides; the fuzzy and sliding-mode laws hold each wheel near the peak of the road's friction curve and stop it shorter, despite the brake's lag and delay.",
            lesson: "abs-why-abs",
            action: "Start: why an anti-lock brake?",
        },
    }
    .with_controls(SLIDERS, KEY_FIELDS)
}

/// The range controls (issue 28). The lab takes no change while it runs, so a drag re-runs
/// the stop from the start; these are the knobs a stop is most often varied by.
const SLIDERS: &[(&str, Slider)] = &[
    ("v0_kmh", Slider::linear(10.0, 250.0)),
    ("driver.pressure", Slider::linear(0.0, 300.0)),
    ("brake.delay", Slider::linear(0.0, 0.1)),
    ("brake.lag", Slider::log(1e-3, 0.2)),
    ("controller.target_slip", Slider::linear(0.02, 0.5)),
    ("controller.smc_gain", Slider::log(0.5, 200.0)),
    ("controller.smc_boundary", Slider::log(0.01, 1.0)),
    ("vehicle.mass", Slider::log(100.0, 5e4)),
];

/// The lab's key knobs, shown first: the road, the law, the speed, the pedal, the delay and
/// the target slip.
const KEY_FIELDS: &[&str] = &[
    "road.0.surface",
    "controller.kind",
    "v0_kmh",
    "driver.pressure",
    "brake.delay",
    "controller.target_slip",
];

/// The sensors' fields: the mode, and the realistic sensors' settings.
fn sensors() -> Vec<Field> {
    let real = || vec![is("sensors.mode", &["realistic"])];
    let g = SENSORS;
    vec![
        field("sensors.mode", "sensors", FieldKind::Select)
            .options(&[
                ("realistic", "tone wheels, accelerometer, estimated speed"),
                ("ideal", "ideal: the true state"),
            ])
            .group(g)
            .help("what the controllers see"),
        field("sensors.teeth", "teeth", FieldKind::Integer)
            .within(4.0, 1000.0)
            .when(real())
            .group(g)
            .help("teeth of each tone wheel: the speed is read between tooth edges"),
        number("sensors.edge_jitter", "edge jitter")
            .unit("s")
            .within(0.0, 1e-3)
            .when(real())
            .group(g)
            .help("standard deviation of a tooth edge's time"),
        number("sensors.wheel_accel_filter", "ω' filter")
            .unit("s")
            .within(1e-4, 1.0)
            .when(real())
            .group(g)
            .help("time constant of the wheel-acceleration filter"),
        number("sensors.accel_noise", "accel. noise")
            .unit("m/s²")
            .within(0.0, 10.0)
            .when(real())
            .group(g),
        number("sensors.accel_bias", "accel. bias")
            .unit("m/s²")
            .within(-5.0, 5.0)
            .when(real())
            .group(g)
            .help("the accelerometer's uncalibrated offset: the speed estimate drifts by it"),
        number("sensors.pressure_noise", "P noise")
            .unit("bar")
            .within(0.0, 50.0)
            .when(real())
            .group(g),
        field("sensors.wheel_observer", "wheel filter", FieldKind::Bool)
            .bool_labels("Kalman filter of ω and tyre torque", "off: the tone wheel's last interval")
            .when(real())
            .group(g)
            .help("the laws read each wheel through a filter of its speed and tyre torque"),
        number("sensors.observer_torque_noise", "torque noise")
            .unit("N m/√s")
            .within(1.0, 1e8)
            .when(real())
            .group(g)
            .help("the filter's random walk of the tyre torque: larger follows faster"),
        number("sensors.bias_filter", "bias τ")
            .unit("s")
            .within(0.0, 100.0)
            .when(real())
            .group(g)
            .help("time constant of learning the accelerometer's bias from the observed tyre forces (0: off)"),
        number("sensors.estimator_gain", "v_ref gain")
            .unit("1/s")
            .within(0.0, 1e5)
            .when(real())
            .help("rate at which a faster (or freely rolling) wheel pulls the reference speed"),
        number("sensors.free_rolling_pressure", "free below")
            .unit("bar")
            .within(0.0, 1000.0)
            .when(real())
            .help("below this pressure on every wheel the wheels count as rolling freely"),
        number("sensors.tooth_spacing_error", "tooth spacing")
            .within(0.0, 0.4)
            .when(real())
            .group(g)
            .help("each tooth off its nominal angle by a fixed pattern of at most this share of the pitch"),
        field("sensors.accel_sees_grade", "accelerometer", FieldKind::Bool)
            .bool_labels("fixed to the body: reads the grade and the pitch", "reads the deceleration alone")
            .when(real())
            .group(g),
        number("sensors.pitch_per_decel", "pitch")
            .unit("rad/(m/s²)")
            .within(0.0, 0.01)
            .when(vec![is("sensors.mode", &["realistic"]), crate::form::is_true("sensors.accel_sees_grade")])
            .group(g)
            .help("the body's nose-down pitch per m/s² of deceleration (about 0.001)"),
        field("sensors.seed", "sensor seed", FieldKind::Integer)
            .within(0.0, 9.007e15)
            .when(real()),
    ]
}

/// The controller's model of the plant: the per-cent errors of what it believes, and its
/// pressure sensors ([`crate::abs::model_error`]).
fn model_error() -> Vec<Field> {
    let g = MODEL;
    let pc = |path: &'static str, label: &'static str, help: &'static str| {
        number(path, label)
            .unit("%")
            .within(-50.0, 100.0)
            .group(g)
            .help(help)
    };
    vec![
        pc(
            "model_error.radius",
            "R error",
            "the wheel radius the controller believes, off by this much",
        ),
        pc(
            "model_error.inertia",
            "J error",
            "the wheel inertia it believes",
        ),
        pc(
            "model_error.brake_gain",
            "K_b error",
            "the brake's torque per bar it believes",
        ),
        pc(
            "model_error.lag",
            "τ error",
            "the brake lag its predictor and brake model use",
        ),
        pc(
            "model_error.delay",
            "T_d error",
            "the transport delay its predictor and brake model use",
        ),
        pc(
            "model_error.mass",
            "mass error",
            "the car's mass, for the normal loads it computes",
        ),
        field("model_error.pressure_sensor", "pressure", FieldKind::Bool)
            .bool_labels("a sensor on each wheel", "none: its own model of the brake")
            .group(g),
    ]
}
