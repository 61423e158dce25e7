//! The discrete VSS lab's form: every configuration field with its label, unit, bounds and
//! the laws that use it (`smclab schema vss`, wasm `schema()`).

use crate::form::{
    field, is, is_true, json, min_len, number, Field, FieldKind, FirstStep, LabSchema, Slider,
};

const PLANT: &str = "Plant and surface";
const MATRICES: &str = "Matrices";
const LAW: &str = "Controller (charted)";
const DISTURBANCE: &str = "Disturbance d_k";

/// The discrete laws with their labels, in the order the page overlays them.
pub const LAWS: &[(&str, &str)] = &[
    ("equivalent", "u_eq (4)"),
    ("gao", "Gao reaching law"),
    ("sampled_sign", "sampled u_eq − k sgn σ"),
    ("sampled_sat", "sampled u_eq − k sat(σ/φ)"),
];

fn law(f: Field, kinds: &[&str]) -> Field {
    f.when(vec![is("controller.kind", kinds)])
}

fn disturbed(f: Field) -> Field {
    f.when(vec![is("disturbance.kind", &["constant", "random"])])
}

/// The VSS lab's schema.
pub fn schema() -> LabSchema {
    let (p, m, l, d) = (PLANT, MATRICES, LAW, DISTURBANCE);
    let order = |n| vec![min_len("plant.a", n)];
    let fields = vec![
        number("period", "T")
            .unit("s")
            .positive()
            .group(p)
            .help("sampling period of (1)"),
        field("steps", "steps", FieldKind::Integer)
            .within(1.0, 1e6)
            .group(p),
        // The sliding motion has n - m poles: as many fields as the list holds (the page keeps
        // it n - m long when A or B changes).
        number("surface.sliding_poles.0", "pole 1")
            .unit("1/s")
            .when(vec![min_len("surface.sliding_poles", 1)])
            .group(p)
            .help("a pole of the sliding motion (Ackermann, or the regular form for m > 1 inputs); used when S is empty"),
        number("surface.sliding_poles.1", "pole 2")
            .unit("1/s")
            .when(vec![min_len("surface.sliding_poles", 2)])
            .group(p),
        number("surface.sliding_poles.2", "pole 3")
            .unit("1/s")
            .when(vec![min_len("surface.sliding_poles", 3)])
            .group(p),
        json("surface.sliding_poles", "sliding poles")
            .help("the n - m poles of the sliding motion, 1/s (m inputs)"),
        number("x0.0", "x_1(0)").group(p),
        number("x0.1", "x_2(0)").group(p),
        number("x0.2", "x_3(0)").when(order(3)).group(p),
        number("x0.3", "x_4(0)").when(order(4)).group(p),
        json("x0", "x_0").help("the initial state, n entries"),
        json("plant.a", "A")
            .group(m)
            .help("A as rows, n x n with n from 2 to 4, e.g. [[0,1],[0,0]]"),
        json("plant.b", "B")
            .group(m)
            .help("B: n entries for one input, e.g. [0,1]; or n rows of m for m inputs, e.g. [[0,0],[1,0],[0,0],[0,2]]"),
        json("surface.s", "S")
            .group(m)
            .help("S: n entries for one input, e.g. [2,1]; m rows of n for m inputs; null to place the sliding poles"),
        field("plant.discrete", "A, B are", FieldKind::Bool)
            .bool_labels("discrete (no ZOH)", "continuous (ZOH at T)")
            .group(m),
        field("plant.name", "plant name", FieldKind::Text),
        field("controller.kind", "law", FieldKind::Select)
            .options(LAWS)
            .group(l),
        law(number("controller.q", "q").unit("1/s").positive(), &["gao"])
            .group(l)
            .help("Gao's reaching law, 1 - qT > 0"),
        law(number("controller.eps", "ε").non_negative(), &["gao"]).group(l),
        law(
            number("controller.k", "k").non_negative(),
            &["sampled_sign", "sampled_sat"],
        )
        .group(l),
        law(
            number("controller.boundary", "φ").positive(),
            &["sampled_sat"],
        )
        .group(l)
        .help("boundary layer"),
        field("controller.u_max", "u_max", FieldKind::Optional)
            .positive()
            .group(l)
            .help("amplitude limit; empty for none"),
        number("continuous.k", "k (cont.)")
            .non_negative()
            .when(vec![is_true("continuous.enabled")])
            .group(l)
            .help("switching gain of the continuous run (6)-(7)"),
        field("continuous.enabled", "continuous runs", FieldKind::Bool).bool_labels("on", "off"),
        field("continuous.substeps", "substeps", FieldKind::Integer)
            .within(1.0, 1e4)
            .help("RK4 steps per period of the continuous runs"),
        field("disturbance.kind", "d", FieldKind::Select)
            .options(&[
                ("none", "none"),
                ("constant", "constant"),
                ("random", "random, bounded"),
            ])
            .group(d),
        disturbed(number("disturbance.amplitude", "size").non_negative()).group(d),
        disturbed(
            field("disturbance.matched", "matched", FieldKind::Bool)
                .bool_labels("along B", "along direction"),
        )
        .group(d),
        json("disturbance.direction", "direction")
            .help("the direction of d_k when not matched, n entries"),
        field("seed", "seed", FieldKind::Integer)
            .non_negative()
            .when(vec![is("disturbance.kind", &["random"])])
            .group(d),
    ];
    LabSchema {
        lab: <super::VssLab as crate::lab::LabDef>::NAME,
        title: <super::VssLab as crate::lab::LabDef>::TITLE,
        fields,
        first_step: FirstStep {
            intro: "A sampled plant is driven to its sliding surface one period at a time: the discrete equivalent control reaches it in one step, and the reaching laws show what a sampled sliding mode can and cannot do.",
            lesson: "vss-equivalent-control",
            action: "Start: the equivalent control",
        },
    }
    .with_controls(SLIDERS, KEY_FIELDS)
}

/// The range controls (issue 28): every live field of the panel.
const SLIDERS: &[(&str, Slider)] = &[
    ("steps", Slider::log(10.0, 1e4)),
    ("controller.q", Slider::log(0.1, 100.0)),
    ("controller.eps", Slider::log(0.01, 100.0)),
    ("controller.k", Slider::log(0.1, 100.0)),
    ("controller.boundary", Slider::log(1e-3, 10.0)),
    ("controller.u_max", Slider::log(0.1, 100.0)),
    ("disturbance.amplitude", Slider::linear(0.0, 0.1)),
];

/// The lab's key knobs, shown first: the law and its gains, and the disturbance.
const KEY_FIELDS: &[&str] = &[
    "controller.kind",
    "controller.q",
    "controller.eps",
    "controller.k",
    "controller.boundary",
    "disturbance.amplitude",
];
