//! Discrete VSS presets `vss-<plant>-<controller>`: a double integrator, a DC motor position
//! loop and an open-loop unstable third-order plant, each with every law.

use super::config::{
    ContinuousConfig, SurfaceConfig, VssConfig, VssControllerConfig, VssDisturbanceConfig,
    VssDisturbanceKind, VssKind, VssPlantConfig,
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
                b: vec![0.0, 1.0],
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
                b: vec![0.0, 0.0, 2.0],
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
                b: vec![0.0, 0.0, 1.0],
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
