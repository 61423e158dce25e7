//! The tracking lab's form: every configuration field with its label, unit, bounds and the
//! laws that use it (`smclab schema tracking`, wasm `schema()`).

use crate::form::{field, is, json, number, Field, FieldKind, FirstStep, LabSchema, Slider};

const CONTROLLER: &str = "Controller";
const DISTURBANCE: &str = "Disturbance η";
const RUN: &str = "Reference and run";
const PLANT: &str = "Plant";
const APPROX: &str = "Approximator θᵀξ";
const SENSE: &str = "Measurement";

const FUZZY: &[&str] = &["fuzzy_known_g", "fuzzy_unknown_g"];
const UNKNOWN_G: &[&str] = &["fuzzy_unknown_g"];
const DISTURBED: &[&str] = &["random", "sine"];

fn law(kinds: &[&str]) -> Vec<crate::form::Condition> {
    vec![is("controller.kind", kinds)]
}

/// The controller's fields.
fn controller() -> Vec<Field> {
    let g = CONTROLLER;
    vec![
        field("controller.kind", "law", FieldKind::Select)
            .options(&[
                ("ideal", "Ideal law (17): true f, g"),
                ("fuzzy_known_g", "Controller I (27): f unknown"),
                ("fuzzy_unknown_g", "Controller II (44): f, g unknown"),
            ])
            .group(g),
        number("controller.mu", "μ")
            .unit("1/s")
            .positive()
            .group(g)
            .help("mu > 0 of (17), (27), (44)"),
        number("controller.s.0", "s_1")
            .unit("1/s")
            .positive()
            .group(g)
            .help("the sliding surface s = [s_1 1] of section 4.2.3"),
        json("controller.s", "s").help("[s_1, ..., s_(n-1)] of the surface s = [s_1 ... 1]"),
        number("controller.gamma_f", "γ_f")
            .positive()
            .when(law(FUZZY))
            .group(g)
            .help("adaptation gain of (25)"),
        number("controller.gamma_g", "γ_g")
            .positive()
            .when(law(UNKNOWN_G))
            .group(g)
            .help("adaptation gain of theta_g, (48)"),
        number("controller.theta_f_bounds.0", "θ_f lower")
            .when(law(FUZZY))
            .group(g)
            .help("lower bound of every component of theta_f (22)"),
        number("controller.theta_f_bounds.1", "θ_f upper")
            .when(law(FUZZY))
            .group(g)
            .help("upper bound of every component of theta_f (22)"),
        json("controller.theta_f_bounds", "θ_f bounds"),
        number("controller.theta_f0", "θ_f(0)")
            .when(law(FUZZY))
            .group(g)
            .help("initial value of every component of theta_f"),
        number("controller.theta_g_bounds.0", "θ_g lower")
            .positive()
            .when(law(UNKNOWN_G))
            .group(g)
            .help("lower bound of theta_g (41), > 0 so that theta_g^T xi > 0"),
        number("controller.theta_g_bounds.1", "θ_g upper")
            .when(law(UNKNOWN_G))
            .group(g),
        json("controller.theta_g_bounds", "θ_g bounds"),
        number("controller.theta_g0", "θ_g(0)")
            .when(law(UNKNOWN_G))
            .group(g),
        number("controller.d_f", "d_f")
            .non_negative()
            .when(law(FUZZY))
            .group(g)
            .help("approximation error bound (21)"),
        number("controller.d_g", "d_g")
            .non_negative()
            .when(law(UNKNOWN_G))
            .group(g)
            .help("approximation error bound (40)"),
        number("controller.g_lower", "g lower")
            .positive()
            .when(law(UNKNOWN_G))
            .group(g)
            .help("lower bound of g in (44) and (50)"),
        number("controller.eps1", "ε_1")
            .positive()
            .when(law(FUZZY))
            .group(g)
            .help("share of eps in k_s (33)/(50)"),
        number("controller.eps2", "ε_2")
            .positive()
            .when(law(FUZZY))
            .group(g),
        number("controller.eps3", "ε_3")
            .positive()
            .when(law(UNKNOWN_G))
            .when(vec![
                is("controller.kind", FUZZY),
                is("disturbance.kind", DISTURBED),
            ])
            .group(g)
            .help(
                "controller I: the disturbance term of (33); controller II: the h_g term of (50)",
            ),
        number("controller.eps4", "ε_4")
            .positive()
            .when(vec![
                is("controller.kind", UNKNOWN_G),
                is("disturbance.kind", DISTURBED),
            ])
            .group(g)
            .help("the disturbance term of (50)"),
        number("controller.d", "d")
            .non_negative()
            .when(vec![
                is("controller.kind", FUZZY),
                is("disturbance.kind", DISTURBED),
            ])
            .group(g)
            .help("disturbance bound (10) used in k_s"),
        field("controller.u_max", "u_max", FieldKind::Optional)
            .positive()
            .group(g)
            .help("actuator limit |u| <= u_max; empty for none"),
        field("controller.anti_windup", "under u_max", FieldKind::Select)
            .options(&[
                ("off", "adapt as written"),
                ("freeze", "freeze adaptation"),
                ("modified", "modified σ − χ"),
            ])
            .when(law(FUZZY))
            .group(g)
            .help("what the adaptation does while the actuator limit is active (report section 6)"),
        field("controller.mode", "mode", FieldKind::Select)
            .options(&[("continuous", "continuous"), ("sampled", "sampled (ZOH)")])
            .group(g),
        number("controller.ts", "T_s")
            .unit("s")
            .positive()
            .when(vec![is("controller.mode", &["sampled"])])
            .group(g)
            .help("sampling period, a whole multiple of dt"),
    ]
}

/// The approximator's fields.
fn approximator() -> Vec<Field> {
    let a = APPROX;
    let net = || vec![is("approximator.kind", &["rbf", "self_organising"])];
    let grows = || vec![is("approximator.kind", &["self_organising"])];
    vec![
        field("approximator.kind", "θᵀξ", FieldKind::Select)
            .options(&[
                ("fuzzy", "fuzzy system (11)-(13)"),
                ("rbf", "Gaussian RBF network"),
                ("self_organising", "self-organising RBF"),
            ])
            .when(law(FUZZY))
            .group(a)
            .help("the approximator of f (and g) in controllers I and II"),
        field("approximator.grid.0", "units x", FieldKind::Integer)
            .within(1.0, 1024.0)
            .when(vec![is("approximator.kind", &["rbf"])])
            .group(a)
            .help("RBF units along x on a grid over the fuzzy domain; an empty grid uses the centres"),
        field("approximator.grid.1", "units x′", FieldKind::Integer)
            .within(1.0, 1024.0)
            .when(vec![is("approximator.kind", &["rbf"])])
            .group(a),
        json("approximator.grid", "grid").help("RBF units per input on a grid over the fuzzy domains; [] for the centres"),
        json("approximator.centres", "centres").help("RBF centres [x, x'] when the grid is empty; a self-organising network's first units ([] for one at x(0))"),
        json("approximator.widths", "widths").help("Gaussian widths, one per input; [] for the grid spacing"),
        field("approximator.normalised", "ξ", FieldKind::Bool)
            .bool_labels("normalised (sums to 1)", "raw Gaussians")
            .when(net())
            .group(a)
            .help("controller II needs it normalised, so that theta_g^T xi > 0"),
        field("approximator.max_units", "max units", FieldKind::Integer)
            .within(1.0, 1024.0)
            .when(grows())
            .group(a),
        number("approximator.grow_distance", "distance")
            .unit("widths")
            .positive()
            .when(grows())
            .group(a)
            .help("a unit is added where the nearest centre is farther than this ..."),
        number("approximator.grow_error", "|e| >")
            .unit("rad")
            .non_negative()
            .when(grows())
            .group(a)
            .help("... and the tracking error exceeds this"),
    ]
}

/// The measurement's fields.
fn measurement() -> Vec<Field> {
    let m = SENSE;
    let sensed = || vec![is("measurement.kind", &["position"])];
    vec![
        field("measurement.kind", "sees", FieldKind::Select)
            .options(&[
                ("state", "the state x, x′"),
                ("position", "position only (sensor)"),
            ])
            .when(law(FUZZY))
            .group(m)
            .help("what the controllers see; the ideal law always sees the state"),
        field("measurement.estimator", "x′ from", FieldKind::Select)
            .options(&[
                ("differentiator", "Levant's differentiator"),
                ("observer", "sliding-mode observer"),
            ])
            .when(sensed())
            .group(m),
        number("measurement.period", "period")
            .unit("s")
            .positive()
            .when(sensed())
            .group(m)
            .help("sensor period, a whole multiple of dt"),
        number("measurement.resolution", "resolution")
            .unit("rad")
            .non_negative()
            .when(sensed())
            .group(m)
            .help("encoder resolution; 0 for none"),
        number("measurement.noise", "noise σ")
            .unit("rad")
            .non_negative()
            .when(sensed())
            .group(m)
            .help("standard deviation of the white noise"),
        number("measurement.gain", "L")
            .positive()
            .when(sensed())
            .group(m)
            .help("bound on |x''| (differentiator) or on the unknown |f + eta| (observer)"),
        number("measurement.settle_time", "settle")
            .unit("s")
            .non_negative()
            .when(sensed())
            .help("max_abs_estimation_error counts from here"),
    ]
}

/// The tracking lab's schema.
pub fn schema() -> LabSchema {
    let mut fields = controller();
    let (d, r, p) = (DISTURBANCE, RUN, PLANT);
    fields.extend([
        field("disturbance.kind", "η", FieldKind::Select)
            .options(&[
                ("none", "off"),
                ("random", "random, held"),
                ("sine", "sine"),
            ])
            .group(d)
            .help("the disturbance eta of (9), |eta| <= d (10)"),
        number("disturbance.amplitude", "amplitude")
            .unit("rad/s²")
            .when(vec![is("disturbance.kind", DISTURBED)])
            .group(d),
        number("disturbance.period", "hold")
            .unit("s")
            .positive()
            .when(vec![is("disturbance.kind", &["random"])])
            .group(d),
        number("disturbance.omega", "ω")
            .unit("rad/s")
            .when(vec![is("disturbance.kind", &["sine"])])
            .group(d),
        field("reference.kind", "x_d", FieldKind::Select)
            .options(&[
                ("levels", "levels → 400/(s²+40s+400)"),
                ("step", "step → model"),
                ("sine", "sine"),
                ("sines", "sum of sines (exciting)"),
            ])
            .group(r),
        number("reference.amplitude", "amplitude")
            .unit("rad")
            .group(r),
        number("reference.period", "period")
            .unit("s")
            .positive()
            .when(vec![is("reference.kind", &["levels"])])
            .group(r),
        json("reference.levels", "levels")
            .help("given levels of w(t), repeated; empty for random levels from the seed"),
        number("reference.step_time", "step at")
            .unit("s")
            .non_negative()
            .when(vec![is("reference.kind", &["step"])]),
        number("reference.omega", "ω")
            .unit("rad/s")
            .when(vec![is("reference.kind", &["sine"])])
            .group(r),
        number("reference.model_wn", "ω_n")
            .unit("rad/s")
            .positive()
            .when(vec![is("reference.kind", &["levels", "step"])])
            .help("natural frequency of the reference model"),
        number("reference.model_zeta", "ζ")
            .positive()
            .when(vec![is("reference.kind", &["levels", "step"])])
            .help("damping ratio of the reference model"),
        field("seed", "seed", FieldKind::Integer)
            .non_negative()
            .group(r)
            .help("seed of the random levels and the random disturbance"),
        number("t_end", "T").unit("s").positive().group(r),
        number("dt", "dt")
            .unit("s")
            .positive()
            .group(r)
            .help("RK4 step (the error-controlled method's first step and row time base)"),
        field("record_every", "record every", FieldKind::Integer)
            .within(1.0, 1e9)
            .help("steps per trace row"),
        number("divergence_limit", "divergence limit")
            .positive()
            .help("|x| or |x'| above this stops the run as diverged"),
        field("plant.kind", "plant", FieldKind::Select)
            .options(&[
                ("electric_drive", "electric drive (51)"),
                ("inverted_pendulum", "inverted pendulum"),
                ("fuzzy_basis", "f = θ_trueᵀξ (Theorem (ii))"),
            ])
            .group(p),
        number("plant.j", "J")
            .unit("kg m²")
            .positive()
            .when(vec![is("plant.kind", &["electric_drive"])])
            .group(p),
        number("plant.c_t", "c_T")
            .unit("N m/A")
            .positive()
            .when(vec![is("plant.kind", &["electric_drive"])])
            .group(p),
        number("plant.cart_mass", "cart mass")
            .unit("kg")
            .positive()
            .when(vec![is("plant.kind", &["inverted_pendulum"])])
            .group(p),
        number("plant.pole_mass", "pole mass")
            .unit("kg")
            .positive()
            .when(vec![is("plant.kind", &["inverted_pendulum"])])
            .group(p),
        number("plant.half_length", "half length")
            .unit("m")
            .positive()
            .when(vec![is("plant.kind", &["inverted_pendulum"])])
            .group(p),
        number("plant.gravity", "g")
            .unit("m/s²")
            .non_negative()
            .when(vec![is("plant.kind", &["inverted_pendulum"])])
            .group(p),
        number("plant.x0.0", "x(0)").unit("rad").group(p),
        number("plant.x0.1", "x′(0)").unit("rad/s").group(p),
        json("plant.x0", "x(0)"),
        json("plant.basis_theta", "θ_true")
            .help("fuzzy_basis plant: f = theta_true^T xi on the fuzzy sets, one value per rule"),
        number("plant.basis_g", "g")
            .positive()
            .when(vec![is("plant.kind", &["fuzzy_basis"])])
            .group(p)
            .help("fuzzy_basis plant: the constant g"),
        json("reference.sines", "sines").help("[amplitude, omega] pairs of the sum of sines"),
        json("fuzzy", "fuzzy sets").help(
            "the inputs' fuzzy sets (Figure 5): centres of shoulder triangles or explicit sets",
        ),
    ]);
    fields.extend(approximator());
    fields.extend(measurement());
    fields.extend(crate::integrator::choice::schema_fields(RUN, true));
    LabSchema {
        lab: <super::TrackingLab as crate::lab::LabDef>::NAME,
        title: <super::TrackingLab as crate::lab::LabDef>::TITLE,
        fields,
        first_step: FirstStep {
            intro: "A motor's shaft follows a reference while a fuzzy system learns the part of its dynamics the controller does not know, and a sliding surface with a robust term keeps the error inside the bound of Theorem 1.",
            lesson: "tracking-adaptation",
            action: "Start: what the fuzzy system learns",
        },
    }
    .with_controls(SLIDERS, KEY_FIELDS)
}

/// The range controls (issue 28): every live field of the panel, on the scale its effect
/// reads best (a gain by its order of magnitude), spanning the presets' values.
const SLIDERS: &[(&str, Slider)] = &[
    ("controller.mu", Slider::log(1.0, 1e3)),
    ("controller.s.0", Slider::log(1.0, 200.0)),
    ("controller.gamma_f", Slider::log(10.0, 1e6)),
    ("controller.gamma_g", Slider::log(1.0, 1e5)),
    ("controller.d_f", Slider::log(0.1, 500.0)),
    ("controller.d_g", Slider::log(0.01, 100.0)),
    ("controller.g_lower", Slider::log(0.1, 500.0)),
    ("controller.eps1", Slider::log(0.1, 1e4)),
    ("controller.eps2", Slider::log(0.1, 1e4)),
    ("controller.eps3", Slider::log(0.1, 1e4)),
    ("controller.eps4", Slider::log(0.1, 1e4)),
    ("controller.d", Slider::log(0.01, 1e3)),
    ("controller.u_max", Slider::log(0.5, 100.0)),
    ("disturbance.amplitude", Slider::linear(0.0, 200.0)),
    ("disturbance.period", Slider::log(1e-3, 1.0)),
    ("disturbance.omega", Slider::log(0.1, 100.0)),
    ("reference.amplitude", Slider::linear(0.0, 2.0)),
    ("reference.period", Slider::log(0.05, 10.0)),
    ("reference.omega", Slider::log(0.05, 50.0)),
    ("t_end", Slider::linear(0.5, 30.0)),
];

/// The lab's key knobs, shown first: the convergence rate, the adaptation gain, the
/// robust term's attenuation, the disturbance, the reference and the actuator's limit.
const KEY_FIELDS: &[&str] = &[
    "controller.mu",
    "controller.gamma_f",
    "controller.eps1",
    "disturbance.amplitude",
    "reference.amplitude",
    "controller.u_max",
];
