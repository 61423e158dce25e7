//! Discrete VSS presets `vss-<plant>-<controller>`: a double integrator, a DC motor position
//! loop and an open-loop unstable third-order plant, each with every law; and two carts on a
//! spring, a fourth-order plant with two inputs, with the equivalent control and Gao's law.

use super::config::{
    ContinuousConfig, SurfaceConfig, VectorOrRows, VssConfig, VssControllerConfig,
    VssDisturbanceConfig, VssDisturbanceKind, VssKind, VssPlantConfig,
};

/// Preset names of the plants.
pub const PLANTS: [&str; 3] = ["double-integrator", "dc-motor", "unstable3"];

/// Preset names of the laws.
pub const LAWS: [(&str, VssKind); 4] = [
    ("eq", VssKind::Equivalent),
    ("gao", VssKind::Gao),
    ("sign", VssKind::SampledSign),
    ("sat", VssKind::SampledSat),
];

/// The plant called `name`, continuous, with its initial state and sliding poles.
pub fn plant(name: &str) -> (VssPlantConfig, Vec<f64>, Vec<f64>) {
    match name {
        // x'' = u.
        "double-integrator" => (
            VssPlantConfig {
                name: "double integrator x'' = u".into(),
                a: vec![vec![0.0, 1.0], vec![0.0, 0.0]],
                b: vec![0.0, 1.0].into(),
                discrete: false,
            },
            vec![1.0, 0.0],
            vec![-2.0],
        ),
        // Angle, speed and armature current of a small DC motor (J = 0.01 kg m^2,
        // b = 0.1 N m s, K = 0.01 N m/A, R = 1 ohm, L = 0.5 H), voltage input.
        "dc-motor" => (
            VssPlantConfig {
                name: "DC motor position loop (angle, speed, current)".into(),
                a: vec![
                    vec![0.0, 1.0, 0.0],
                    vec![0.0, -10.0, 1.0],
                    vec![0.0, -0.02, -2.0],
                ],
                b: vec![0.0, 0.0, 2.0].into(),
                discrete: false,
            },
            vec![1.0, 0.0, 0.0],
            vec![-4.0, -6.0],
        ),
        // x''' = x - x' + 0.5 x'' + u: a real pole at +1 (and a pair at -0.25 +- 0.97i).
        _ => (
            VssPlantConfig {
                name: "open-loop unstable third order".into(),
                a: vec![
                    vec![0.0, 1.0, 0.0],
                    vec![0.0, 0.0, 1.0],
                    vec![1.0, -1.0, 0.5],
                ],
                b: vec![0.0, 0.0, 1.0].into(),
                discrete: false,
            },
            vec![1.0, 0.0, 0.0],
            vec![-1.0, -2.0],
        ),
    }
}

/// `vss-<plant>-<law>`: T = 10 ms, 400 steps, the sliding poles of the plant, q = 5, eps = 1,
/// k = 1 (10 for the DC motor, whose sigma_0 is 12), phi = 0.05 k, no disturbance, the
/// continuous runs on with 20 RK4 steps per period and the same k.
pub fn preset(plant_name: &str, kind: VssKind) -> VssConfig {
    let (plant, x0, poles) = plant(plant_name);
    let k = if plant_name == "dc-motor" { 10.0 } else { 1.0 };
    let n = x0.len();
    VssConfig {
        period: 0.01,
        steps: 400,
        seed: 1,
        plant,
        x0,
        surface: SurfaceConfig {
            s: None,
            sliding_poles: poles,
        },
        controller: VssControllerConfig {
            kind,
            q: 5.0,
            eps: 1.0,
            k,
            boundary: 0.05 * k,
            u_max: None,
        },
        disturbance: VssDisturbanceConfig {
            kind: VssDisturbanceKind::None,
            amplitude: 0.01,
            matched: true,
            direction: vec![0.0; n],
        },
        continuous: ContinuousConfig {
            enabled: true,
            substeps: 20,
            k,
        },
    }
}

/// Preset names of the plants with more than one input, and their laws.
pub const MULTI_INPUT: [(&str, &[(&str, VssKind)]); 1] = [(
    "two-input",
    &[("eq", VssKind::Equivalent), ("gao", VssKind::Gao)],
)];

/// Two carts on a spring, each pushed by its own force (the report's (1)-(5) in matrix form,
/// `m = 2`): positions and speeds `[p1, v1, p2, v2]`, masses 1 and 0.5 kg, spring 4 N/m,
/// dampers 0.2 N s/m; `B = [[0, 0], [1, 0], [0, 0], [0, 2]]`. The surface is placed by the
/// regular form with sliding poles -2 and -3 1/s, from `x_0 = [1, 0, -0.5, 0]`; T = 10 ms,
/// 400 steps, q = 5, eps = 1, k = 1, phi = 0.05, the continuous runs on.
pub fn two_input(kind: VssKind) -> VssConfig {
    VssConfig {
        period: 0.01,
        steps: 400,
        seed: 1,
        plant: VssPlantConfig {
            name: "two carts on a spring, two inputs".into(),
            a: vec![
                vec![0.0, 1.0, 0.0, 0.0],
                vec![-4.0, -0.2, 4.0, 0.0],
                vec![0.0, 0.0, 0.0, 1.0],
                vec![8.0, 0.0, -8.0, -0.4],
            ],
            b: VectorOrRows::Rows(vec![
                vec![0.0, 0.0],
                vec![1.0, 0.0],
                vec![0.0, 0.0],
                vec![0.0, 2.0],
            ]),
            discrete: false,
        },
        x0: vec![1.0, 0.0, -0.5, 0.0],
        surface: SurfaceConfig {
            s: None,
            sliding_poles: vec![-2.0, -3.0],
        },
        controller: VssControllerConfig {
            kind,
            q: 5.0,
            eps: 1.0,
            k: 1.0,
            boundary: 0.05,
            u_max: None,
        },
        disturbance: VssDisturbanceConfig {
            kind: VssDisturbanceKind::None,
            amplitude: 0.01,
            matched: true,
            direction: vec![0.0; 4],
        },
        continuous: ContinuousConfig {
            enabled: true,
            substeps: 20,
            k: 1.0,
        },
    }
}
