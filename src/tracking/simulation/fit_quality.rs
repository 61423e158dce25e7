//! How well the approximator can and does represent the plant: the best fit's worst-case
//! error over the operating region against `d_f` and `d_g` (assumption (21), with (40)), and
//! the learned `f` against the true one over the states the run visited.

use super::TrackingSim;
use crate::tracking::summary::TrackingSummary;
use crate::tracking::worst_case_fit::{both, worst_case_fit, WorstCase};

/// The learned `f` over the visited states: the RMS of `theta_f^T xi - f` and of `f`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Learned {
    pub error_rms: f64,
    pub f_rms: f64,
}

/// The worst-case fits of the last configurations, by what they depend on (the plant, the
/// sets, the approximator, the law and the parameters' bounds): a tuning or a sweep that
/// changes only gains builds the same fit hundreds of times, and a slider on the page
/// rebuilds the run at every step of a drag.
type Fit = Option<(WorstCase, Option<WorstCase>)>;
static FITS: std::sync::Mutex<Vec<(String, Fit)>> = std::sync::Mutex::new(Vec::new());

/// Configurations whose fit [`FITS`] keeps.
const KEPT_FITS: usize = 16;

impl TrackingSim {
    /// [`Self::compute_worst_case`] for a run whose fit depends on `key`, from [`FITS`] when it
    /// has it.
    pub(super) fn compute_worst_case_for(&mut self, key: &str) {
        let cached = FITS
            .lock()
            .ok()
            .and_then(|f| f.iter().find(|(k, _)| *k == key).map(|(_, v)| *v));
        if let Some(fit) = cached {
            self.worst_case = fit;
            return;
        }
        self.compute_worst_case();
        if let Ok(mut fits) = FITS.lock() {
            if fits.len() >= KEPT_FITS {
                fits.remove(0);
            }
            fits.push((key.to_string(), self.worst_case));
        }
    }

    /// The bounds on the best fit's worst-case errors of `f` and `g` by the units in use.
    pub(super) fn compute_worst_case(&mut self) {
        let (domains, bounds) = (self.run.domains, self.bounds);
        let with_g = self.dyn_.groups == 2;
        self.worst_case = match self.controller.approximator_mut() {
            Some(a) => worst_case_fit(a, &self.dyn_.plant, domains, bounds, with_g),
            None => None,
        };
    }

    /// The final `theta_f^T xi` against `f` at every recorded state.
    pub(super) fn compute_learned(&mut self) {
        if self.m[0] == 0 {
            return;
        }
        let (Some(xs), Some(vs)) = (
            self.trace.column_by_name("x").map(<[f64]>::to_vec),
            self.trace.column_by_name("x_dot").map(<[f64]>::to_vec),
        ) else {
            return;
        };
        let (mut err2, mut f2, mut n) = (0.0, 0.0, 0usize);
        for (x, v) in xs.into_iter().zip(vs) {
            let s = [x, v];
            let f = self.dyn_.plant.f(&s);
            let [f_hat, _] = self.estimates(&s);
            if f_hat.is_finite() {
                err2 += (f_hat - f) * (f_hat - f);
                f2 += f * f;
                n += 1;
            }
        }
        self.learned = (n > 0).then(|| Learned {
            error_rms: (err2 / n as f64).sqrt(),
            f_rms: (f2 / n as f64).sqrt(),
        });
    }

    /// Writes the fit's keys into the summary `s`.
    pub(super) fn fill_fit_quality(&self, s: &mut TrackingSummary) {
        let Some((f, g)) = self.worst_case else {
            return;
        };
        s.best_fit_max_error = Some(f.upper);
        s.best_fit_max_error_lower = Some(f.lower);
        let [d_f, d_g] = self.d_fg;
        s.assumption_21 = Some(match g {
            Some(g) => {
                s.best_fit_max_error_g = Some(g.upper);
                both(f.against(d_f), g.against(d_g))
            }
            None => f.against(d_f),
        });
        if let Some(l) = self.learned {
            s.learned_f_rms_error = Some(l.error_rms);
            s.f_rms_visited = Some(l.f_rms);
        }
    }

    /// The bounds on the best fit's worst-case error of `f`, and of `g` under controller II
    /// (None for the ideal law, a network over 64 units, or a growing network before its end).
    pub fn worst_case(&self) -> Option<(WorstCase, Option<WorstCase>)> {
        self.worst_case
    }
}
