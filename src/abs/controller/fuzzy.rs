//! Fuzzy logic ABS (report [25]): inputs the slip error and the slip rate, output the brake
//! pressure rate. The rule table is data.

use super::{AbsLaw, Measurement};
use crate::abs::brake::Command;
use crate::basis::Regressor;
use crate::fuzzy::{FuzzySystem, Partition};

/// Labels of the five sets of each input and of the table's rows and columns.
pub const LABELS: [&str; 5] = ["NB", "NS", "ZE", "PS", "PB"];

/// The default rule table: row = slip error `e = lambda - lambda*` (NB .. PB), column = slip
/// rate (NB .. PB), entry = pressure rate as a fraction of the largest (+ apply, - release).
/// Slip far below the target and falling applies hard; above it and rising releases hard.
pub const DEFAULT_TABLE: [[f64; 5]; 5] = [
    [1.0, 1.0, 1.0, 0.5, 0.0],
    [1.0, 0.5, 0.5, 0.0, -0.5],
    [1.0, 0.5, 0.0, -0.5, -1.0],
    [0.5, 0.0, -0.5, -1.0, -1.0],
    [0.0, -0.5, -1.0, -1.0, -1.0],
];

/// The fuzzy system (11)-(13) with fixed consequents: five shoulder-triangle sets on each
/// normalised input (centres -1, -0.5, 0, 0.5, 1), product inference, centre average; the 25
/// rule outputs are the table's entries, so `P' = rate_max theta^T xi(e / e_scale, lambda' /
/// rate_scale)`.
#[derive(Clone, Debug)]
pub struct FuzzyAbs {
    /// Target slip `lambda*`.
    pub target: f64,
    /// Slip error that counts as "big", the input scale of `e`.
    pub error_scale: f64,
    /// Slip rate that counts as "big", 1/s.
    pub rate_scale: f64,
    /// Pressure rate of a table entry of 1, bar/s.
    pub rate_max: f64,
    theta: Vec<f64>,
    system: FuzzySystem,
    xi: Regressor,
}

impl FuzzyAbs {
    /// The law with rule `table` (rows: error, columns: rate).
    pub fn new(
        target: f64,
        error_scale: f64,
        rate_scale: f64,
        rate_max: f64,
        table: &[[f64; 5]; 5],
    ) -> Self {
        let centres = [-1.0, -0.5, 0.0, 0.5, 1.0];
        let input = |name: &str| {
            let mut p = Partition::shoulder_triangle(name, &centres, [-1.0, 1.0], name)
                .expect("fixed centres are valid");
            p.labels = LABELS.iter().map(|s| s.to_string()).collect();
            p
        };
        let system = FuzzySystem::new(vec![input("e"), input("e_rate")]);
        let xi = system.regressor();
        Self {
            target,
            error_scale,
            rate_scale,
            rate_max,
            theta: table.iter().flatten().copied().collect(),
            system,
            xi,
        }
    }

    /// The normalised pressure rate in `[-1, 1]` for error `e` and slip rate `rate`.
    pub fn output(&mut self, e: f64, rate: f64) -> f64 {
        let v = [
            (e / self.error_scale).clamp(-1.0, 1.0),
            (rate / self.rate_scale).clamp(-1.0, 1.0),
        ];
        match self.system.evaluate(&v, &mut self.xi) {
            Ok(()) => self.xi.dot(&self.theta),
            // Only a NaN input fires no rule: hold the pressure.
            Err(_) => 0.0,
        }
    }

    /// The rule table as rows.
    pub fn table(&self) -> Vec<Vec<f64>> {
        self.theta.chunks(5).map(<[f64]>::to_vec).collect()
    }
}

impl AbsLaw for FuzzyAbs {
    fn command(&mut self, m: &Measurement) -> Command {
        let out = self.output(m.slip - self.target, m.slip_rate);
        Command::Rate(self.rate_max * out)
    }

    fn target_slip(&self) -> Option<f64> {
        Some(self.target)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_entries_at_the_set_centres_and_between() {
        let mut c = FuzzyAbs::new(0.15, 0.1, 5.0, 3000.0, &DEFAULT_TABLE);
        // At the centres one rule fires fully.
        assert_eq!(c.output(-0.1, 0.0), 1.0);
        assert_eq!(c.output(0.0, 0.0), 0.0);
        assert_eq!(c.output(0.05, 2.5), -1.0);
        assert_eq!(c.output(0.0, -2.5), 0.5);
        // Halfway between ZE and PS of the error, at a zero rate: (0 + -0.5) / 2.
        assert!((c.output(0.025, 0.0) + 0.25).abs() < 1e-12);
        // Beyond the scales the inputs saturate.
        assert_eq!(c.output(5.0, 100.0), -1.0);
        assert_eq!(c.output(f64::NAN, 0.0), 0.0);
        assert_eq!(c.table()[4], vec![0.0, -0.5, -1.0, -1.0, -1.0]);
    }

    #[test]
    fn output_is_monotone_in_the_error() {
        let mut c = FuzzyAbs::new(0.15, 0.1, 5.0, 3000.0, &DEFAULT_TABLE);
        let mut last = f64::INFINITY;
        for k in 0..=100 {
            let out = c.output(-0.12 + 0.0024 * k as f64, 0.3);
            assert!(out <= last + 1e-12);
            last = out;
        }
    }
}
