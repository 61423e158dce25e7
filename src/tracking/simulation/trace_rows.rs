//! The tracking run's trace rows: the columns a run has, and the row of a sample with the
//! theorem's bound and the parameters kept for it.

use super::TrackingSim;
use crate::tracking::dynamics::THETA;
use crate::tracking::summary::{theorem_bound, Sample};

/// The trace's columns: the signals, then what the run has (the distance to the best fit,
/// the estimator's, a growing network's unit count), then the parameters.
pub(super) fn trace_columns(
    best_fit: bool,
    estimated: bool,
    grows: bool,
    params: [usize; 2],
) -> Vec<String> {
    let mut names: Vec<String> = [
        "t", "x", "x_dot", "x_d", "e", "sigma", "u", "k_s", "eta", "bound",
    ]
    .map(String::from)
    .to_vec();
    if best_fit {
        names.push("param_error".to_string());
    }
    if estimated {
        names.extend(["sigma_true", "y", "x_hat", "x_dot_hat"].map(String::from));
    }
    if grows {
        names.push("units".to_string());
    }
    names.extend((1..=params[0]).map(|i| format!("theta_f{i}")));
    names.extend((1..=params[1]).map(|i| format!("theta_g{i}")));
    names
}

impl TrackingSim {
    pub(super) fn bound(&self, t: f64) -> f64 {
        theorem_bound(t - self.bound_from, self.mu, self.sigma0, self.eps_total)
    }

    /// Keeps the parameters of state `y` (None: the current state) for the next row.
    pub(super) fn keep_row_theta(&mut self, y: Option<&[f64]>) {
        self.row_theta.clear();
        self.row_theta
            .extend_from_slice(&y.unwrap_or(&self.y)[THETA..]);
    }

    /// The trace row of sample `s`, with the parameters [`Self::keep_row_theta`] kept.
    pub(super) fn record(&mut self, s: &Sample) {
        let bound = self.bound(s.t);
        self.metrics.on_record(s, bound);
        let head = [
            s.t, s.x, s.x_dot, s.x_d, s.e, s.sigma, s.u, s.k_s, s.eta, bound,
        ];
        let units = self.run.grows.then(|| self.units() as f64);
        let param_error = self.param_error_of(&self.row_theta);
        let estimate = self
            .estimation
            .as_ref()
            .map(|(_, est)| [s.sigma_true, self.reading, est.z0, est.z1])
            .into_iter()
            .flatten();
        self.trace.push_row(
            head.into_iter()
                .chain(param_error)
                .chain(estimate)
                .chain(units)
                .chain(self.row_theta.iter().copied()),
        );
    }
}
