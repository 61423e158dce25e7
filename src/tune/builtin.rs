//! The built-in tuning specifications: the test functions and the example's gains.

use super::spec::TuningSpec;

/// The built-in specs' names.
pub const NAMES: [&str; 6] = [
    "tune-sphere-4d",
    "tune-rosenbrock-4d",
    "tune-example1-gains",
    "tune-abs-fuzzy-scaling",
    "tune-vss-gao-reaching",
    "tune-esc",
];

/// The built-in spec called `name`. The specs are JSON text, read by the reader that reads a
/// spec from the page or a file (JSON written as code, `json!`, cost the wasm module about
/// 20 kB of code).
pub fn find(name: &str) -> Option<TuningSpec> {
    let text = match name {
        "tune-sphere-4d" => {
            r#"{
              "genes": [
                {"path": "x0", "min": -5.0, "max": 5.0},
                {"path": "x1", "min": -5.0, "max": 5.0},
                {"path": "x2", "min": -5.0, "max": 5.0},
                {"path": "x3", "min": -5.0, "max": 5.0}
              ],
              "cost": {"kind": "sphere"},
              "population": 40,
              "generations": 100,
              "seed": 1
            }"#
        }
        "tune-rosenbrock-4d" => {
            r#"{
              "genes": [
                {"path": "x0", "min": -2.0, "max": 2.0},
                {"path": "x1", "min": -2.0, "max": 2.0},
                {"path": "x2", "min": -2.0, "max": 2.0},
                {"path": "x3", "min": -2.0, "max": 2.0}
              ],
              "cost": {"kind": "rosenbrock"},
              "population": 100,
              "generations": 400,
              "seed": 1
            }"#
        }
        // Example 1's adaptation gain, mu and surface slope, over 2 s of its reference: the
        // squared error plus a little control energy.
        "tune-example1-gains" => {
            r#"{
              "base": "example1",
              "set": {"t_end": 2.0},
              "genes": [
                {"path": "controller.gamma_f", "min": 100.0, "max": 20000.0, "log": true},
                {"path": "controller.mu", "min": 10.0, "max": 1000.0, "log": true},
                {"path": "controller.s.0", "min": 5.0, "max": 200.0, "log": true}
              ],
              "cost": {"kind": "tracking", "energy_weight": 1e-08},
              "population": 12,
              "generations": 8,
              "seed": 1
            }"#
        }
        // The report's case: the fuzzy ABS law's scaling gains (slip error, slip rate, the
        // largest pressure rate) for the mean ratio to ideal over dry, wet and snow.
        "tune-abs-fuzzy-scaling" => {
            r#"{
              "base": "abs-dry-fuzzy",
              "genes": [
                {"path": "controller.fuzzy_error_scale", "min": 0.02, "max": 1.0, "log": true},
                {"path": "controller.fuzzy_rate_scale", "min": 0.5, "max": 50.0, "log": true},
                {"path": "controller.fuzzy_rate_max", "min": 200.0, "max": 10000.0, "log": true}
              ],
              "cost": {"kind": "abs", "surfaces": ["asphalt_dry", "asphalt_wet", "snow"]},
              "population": 12,
              "generations": 6,
              "seed": 1
            }"#
        }
        // Gao's reaching law on the double integrator: q and eps trade the reaching step
        // against the width of the quasi-sliding band, which the chattering of u measures.
        "tune-vss-gao-reaching" => {
            r#"{
              "base": "vss-double-integrator-gao",
              "genes": [
                {"path": "controller.q", "min": 0.5, "max": 90.0, "log": true},
                {"path": "controller.eps", "min": 0.05, "max": 20.0, "log": true}
              ],
              "cost": {"kind": "vss", "chatter_weight": 1.0},
              "population": 12,
              "generations": 8,
              "seed": 1
            }"#
        }
        // ESC by controller II on FMVSS 126's series: mu and the surface's lambda of (44), the
        // intervention threshold and the moment's limit, for small yaw ratios, no failed run,
        // the displacement S5.3 asks, and little braking.
        "tune-esc" => {
            r#"{
              "base": "vehicle-sine-with-dwell-esc",
              "genes": [
                {"path": "esc.mu", "min": 0.2, "max": 20.0, "log": true},
                {"path": "esc.lambda", "min": 0.1, "max": 20.0, "log": true},
                {"path": "esc.threshold", "min": 0.01, "max": 0.2, "log": true},
                {"path": "esc.m_max", "min": 1000.0, "max": 6000.0}
              ],
              "cost": {"kind": "esc"},
              "population": 8,
              "generations": 4,
              "seed": 1
            }"#
        }
        _ => return None,
    };
    let value = serde_json::from_str(text).expect("the built-in specs are JSON");
    Some(crate::shell::config::deserialize(value).expect("the built-in specs parse"))
}
