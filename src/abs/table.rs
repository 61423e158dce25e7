//! The benchmark table of the README: every controller on every built-in surface from
//! 100 km/h, quarter car, tau = 10 ms, T_d = 5 ms, the controllers not told the surface, with
//! realistic sensors or ideal ones; or at T_d = 50 ms with the slip laws predicting the wheel
//! over the delay (the predictor presets' settings).

use serde::Serialize;

use super::presets::{
    base, ideal_sensing, predicted_start, CONTROLLER_NAMES, PREDICTED_DELAY, PREDICTED_HOLD_SPEED,
    SURFACE_NAMES,
};
use super::sensors::SensorMode;
use super::simulation::AbsSim;

/// One cell of the table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TableRow {
    /// Built-in surface name.
    pub surface: String,
    /// Controller short name (`smc`, `fuzzy`, ...).
    pub controller: String,
    /// Distance to the stop, m (null if the car did not stop by `t_max`).
    pub stopping_distance_m: Option<f64>,
    /// Physical-limit distance, m.
    pub ideal_distance_m: f64,
    /// Their ratio (null if the car did not stop).
    pub ratio_to_ideal: Option<f64>,
    /// The transport delay, s.
    pub delay_s: f64,
    /// True when the law saw the wheel predicted over the delay.
    pub predictor: bool,
}

/// Runs the whole table (`smclab abs-table [--sensors ideal] [--predictor]`): with
/// `predictor`, at T_d = 50 ms, the slip laws with the prediction and the predictor presets'
/// low-speed hold, the valve laws and no ABS without them.
pub fn abs_table(sensors: SensorMode, predictor: bool) -> Vec<TableRow> {
    let mut rows = Vec::new();
    for (_, surface) in SURFACE_NAMES {
        for (name, kind) in CONTROLLER_NAMES {
            // The presets' own settings: realistic sensors with the low-speed hold, or the
            // laws alone on the true state.
            let mut config = match sensors {
                SensorMode::Realistic => base(surface, kind),
                SensorMode::Ideal => ideal_sensing(surface, kind),
            };
            if predictor {
                config.brake.delay = PREDICTED_DELAY;
                if kind.is_slip_law() {
                    config.controller.predictor = true;
                    config.controller.start_mu = predicted_start(kind);
                    if sensors == SensorMode::Realistic {
                        config.controller.hold_speed = PREDICTED_HOLD_SPEED;
                    }
                }
            }
            let mut sim = AbsSim::new(&config).expect("presets are valid");
            sim.run();
            let s = sim.summary();
            rows.push(TableRow {
                surface: surface.to_string(),
                controller: name.to_string(),
                stopping_distance_m: s.stopping_distance_m,
                ideal_distance_m: s.ideal_distance_m,
                ratio_to_ideal: s.ratio_to_ideal,
                delay_s: config.brake.delay,
                predictor: config.controller.predictor,
            });
        }
    }
    rows
}
