//! The braking run's trace: its columns and a row of them.

use super::{AbsSim, GLOBAL, PER_WHEEL};
use crate::abs::sensors::Sensors;
use crate::abs::vehicle::Vehicle;

/// The columns of the whole car, then each wheel unit's.
const CAR: [&str; 6] = ["t", "x", "v", "decel", "segment", "v_est"];
const WHEEL: [&str; 7] = [
    "omega_r",
    "slip",
    "target",
    "pressure",
    "mu",
    "mu_hat",
    "omega_r_sensed",
];

/// The trace's column names for `vehicle`'s wheel units.
pub(super) fn names(vehicle: &Vehicle) -> Vec<String> {
    let mut names: Vec<String> = CAR.iter().map(|s| s.to_string()).collect();
    for n in vehicle.wheel_names() {
        names.extend(WHEEL.iter().map(|c| format!("{n}_{c}")));
    }
    names
}

impl AbsSim {
    pub(super) fn record(&mut self) {
        self.record_at(self.time());
    }

    /// A trace row at time `t` from the current state and last evaluation.
    pub(super) fn record_at(&mut self, t: f64) {
        let row = self.row(t, &self.y);
        self.trace.push_row(row);
    }

    /// The trace row at time `t` of state `y`, with the last evaluation (which must be `y`'s)
    /// and the sensors as they read at `t`.
    pub(super) fn row(&self, t: f64, y: &[f64]) -> Vec<f64> {
        let mut row = Vec::with_capacity(CAR.len() + WHEEL.len() * self.model.wheels);
        row.extend([
            t,
            y[0],
            y[1],
            self.last.decel,
            self.last.segment as f64,
            self.sensors
                .as_ref()
                .map_or(f64::NAN, Sensors::speed_estimate),
        ]);
        for w in 0..self.model.wheels {
            let base = GLOBAL + PER_WHEEL * w;
            row.extend([
                y[base] * self.model.vehicle.wheel_radius,
                self.last.slip[w],
                self.controllers[w].target_slip().unwrap_or(f64::NAN),
                y[base + 1],
                self.last.mu[w],
                self.controllers[w].mu_estimate().unwrap_or(f64::NAN),
                self.sensors.as_ref().map_or(f64::NAN, |s| {
                    s.wheel_speed(w, t) * self.model.vehicle.wheel_radius
                }),
            ]);
        }
        row
    }
}
