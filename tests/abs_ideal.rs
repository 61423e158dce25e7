//! The ideal stop (issue 11, part 4): every wheel at the peak friction of the surface under it
//! from the first instant, with the run's own drag, rolling resistance and grade, down to the
//! run's stop speed. No run can stop shorter, whatever its controller, car, road or slope.

mod common;

use common::{abs_preset, run_abs};
use serde_json::json;
use smclab::rng::uniform_pm1;

const SURFACES: [&str; 7] = [
    "asphalt_dry",
    "asphalt_wet",
    "concrete_dry",
    "cobblestone_dry",
    "cobblestone_wet",
    "snow",
    "ice",
];
const CONTROLLERS: [&str; 7] = [
    "none",
    "bang_bang",
    "rule_based",
    "fuzzy",
    "sliding_mode",
    "optimum_search",
    "surface_id",
];
const FORMS: [&str; 3] = ["quarter_car", "two_axle", "mathworks"];

/// A uniform draw in `[lo, hi]`, stream `s`, case `k`.
fn draw(s: u64, k: u64, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * 0.5 * (uniform_pm1(1111, s, k) + 1.0)
}

#[test]
fn no_run_beats_the_ideal_over_random_settings() {
    let (mut stopped, mut closest) = (0, f64::INFINITY);
    for k in 0..42u64 {
        let pick = |s: u64, n: usize| (draw(s, k, 0.0, n as f64 - 1e-9)) as usize;
        let surface = SURFACES[pick(1, 7)];
        let mut edits = vec![
            ("controller.kind", json!(CONTROLLERS[k as usize % 7])),
            ("vehicle.form", json!(FORMS[pick(2, 3)])),
            ("v0_kmh", json!(draw(3, k, 30.0, 110.0))),
            ("vehicle.drag_area", json!(draw(4, k, 0.0, 1.2))),
            ("vehicle.rolling_resistance", json!(draw(5, k, 0.0, 0.02))),
            ("vehicle.grade", json!(draw(6, k, -0.06, 0.1))),
            // A whole number of milliseconds (the delay is a multiple of dt).
            ("brake.delay", json!(draw(7, k, 0.0, 50.0).round() / 1000.0)),
        ];
        // Half the roads change surface part of the way.
        let mut road = vec![json!({"from_m": 0.0, "surface": surface})];
        if k % 2 == 1 {
            road.push(json!({"from_m": draw(8, k, 2.0, 30.0), "surface": SURFACES[pick(9, 7)]}));
        }
        edits.push(("road", json!(road)));
        let config = abs_preset("abs-dry-smc", &edits);
        let (_, s) = run_abs(&config);
        let ideal = s.ideal_distance_m;
        let Some(d) = s.stopping_distance_m else {
            continue;
        };
        stopped += 1;
        let ratio = d / ideal;
        closest = closest.min(ratio);
        assert!(
            ratio >= 1.0,
            "case {k} ({edits:?}): {d} m against the ideal {ideal} m"
        );
    }
    assert!(stopped >= 35, "only {stopped} runs stopped");
    // The best of them comes close: the ideal is a bound that can nearly be met.
    assert!(closest < 1.05, "closest ratio {closest}");
}
