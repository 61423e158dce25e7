//! Delay compensation (issue 11, part 3, first step): the sliding-mode law fed the wheel
//! predicted over the transport delay. At T_d = 50 ms it recovers most of what the delay costs
//! on wet asphalt and snow, and some of it on dry asphalt; at 5 ms it changes little.

mod common;

use common::{abs_preset, run_abs};
use serde_json::json;
use smclab::shell::config::{set_path, LabConfig};

fn ratio(surface: &str, delay: f64, predictor: bool) -> f64 {
    let config = abs_preset(
        "abs-dry-smc",
        &[
            ("road.0.surface", json!(surface)),
            ("brake.delay", json!(delay)),
            ("controller.predictor", json!(predictor)),
        ],
    );
    run_abs(&config).1.ratio_to_ideal.unwrap()
}

#[test]
fn the_prediction_recovers_most_of_a_50_ms_delay_on_wet_asphalt_and_snow() {
    for (surface, with_at_most) in [("asphalt_dry", 1.11), ("asphalt_wet", 1.08), ("snow", 1.05)] {
        let (without, with) = (ratio(surface, 0.05, false), ratio(surface, 0.05, true));
        assert!(without > 1.1, "{surface}: {without} without");
        assert!(with < with_at_most, "{surface}: {with} with the predictor");
        // At 5 ms there is little to compensate: within half a per cent either way.
        let (a, b) = (ratio(surface, 0.005, false), ratio(surface, 0.005, true));
        assert!((a - b).abs() < 0.005, "{surface}: {a} against {b}");
    }
}

#[test]
fn the_prediction_is_refused_for_the_valve_laws() {
    let mut v = smclab::shell::presets::find("abs-dry-smc")
        .unwrap()
        .config
        .to_value();
    set_path(&mut v, "controller.kind", json!("fuzzy")).unwrap();
    set_path(&mut v, "controller.predictor", json!(true)).unwrap();
    let e = LabConfig::from_value(v)
        .and_then(|c| c.validate())
        .expect_err("refused");
    assert_eq!(e.field, "controller.predictor");
    assert!(e.to_string().contains("sliding_mode"), "{e}");
}
