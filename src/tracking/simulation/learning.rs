//! The approximator in a run: a self-organising network's growth, and what the page draws
//! of it (the estimates, the units in use, the learned functions along `x'`).

use super::TrackingSim;
use crate::tracking::dynamics::THETA;

impl TrackingSim {
    /// Structure learning: a self-organising network may add a unit at the current state,
    /// its parameters starting at the current estimates there (within their bounds).
    pub(super) fn grow(&mut self) {
        let x = [self.y[0], self.y[1]];
        let e = self.last.e;
        let Some(approx) = self.controller.approximator_mut() else {
            return;
        };
        if !approx.wants_unit(&x, e) {
            return;
        }
        let from = approx.units();
        let start = self.estimates(&x);
        let Some(approx) = self.controller.approximator_mut() else {
            return;
        };
        let Some(i) = approx.add_unit(&x) else {
            return;
        };
        for (g, value) in start.into_iter().enumerate().take(self.dyn_.groups) {
            let [lo, hi] = self.bounds[g];
            // An estimate that does not exist (no unit reached x) starts the unit mid-bounds.
            let v = if value.is_finite() {
                value
            } else {
                0.5 * (lo + hi)
            };
            self.y[THETA + g * self.m[0] + i] = v.clamp(lo, hi);
        }
        self.controller.units_changed(from, from + 1);
        self.added.push(self.time());
        // theta* over the new set of units.
        if self.theta_star.is_some() {
            let domains = self.run.domains;
            if let Some(a) = self.controller.approximator_mut() {
                self.theta_star =
                    crate::tracking::best_fit::best_fit(a, &self.dyn_.plant, domains, self.bounds);
            }
        }
    }

    /// `[theta_f^T xi(x), theta_g^T xi(x)]` with the current parameters (NaN where there is
    /// no estimate).
    pub fn estimates(&mut self, x: &[f64; 2]) -> [f64; 2] {
        let (m_f, m_g) = (self.m[0], self.m[1]);
        let (Some(approx), Some(reg)) = (self.controller.approximator_mut(), self.xi.as_mut())
        else {
            return [f64::NAN; 2];
        };
        if approx.evaluate(x, reg).is_err() {
            return [f64::NAN; 2];
        }
        let theta = &self.y[THETA..];
        let f = if m_f > 0 {
            reg.dot(&theta[..m_f])
        } else {
            f64::NAN
        };
        let g = if m_g > 0 {
            reg.dot(&theta[m_f..])
        } else {
            f64::NAN
        };
        [f, g]
    }

    /// Units (or rules) of the approximator in use; 0 for the ideal law.
    pub fn units(&self) -> usize {
        self.controller.approximator().map_or(0, |a| a.units())
    }

    /// The centres of a network's units (empty for the fuzzy system).
    pub fn centres(&self) -> Vec<Vec<f64>> {
        self.controller
            .approximator()
            .map_or_else(Vec::new, |a| a.centres())
    }

    /// A network's Gaussian widths (none for the fuzzy system and the ideal law).
    pub fn widths(&self) -> Option<Vec<f64>> {
        self.controller.approximator().and_then(|a| a.widths())
    }

    /// Times at which a self-organising network added a unit, s.
    pub fn units_added_at(&self) -> &[f64] {
        &self.added
    }

    #[cold]
    #[inline(never)]
    /// The true `f` and `g` against the estimates `theta_f^T xi` and `theta_g^T xi` along `x'`
    /// (over the domain of the input `x'`) at the current `x`, on `points` points.
    pub fn learned_curve(&mut self, points: usize) -> LearnedCurve {
        let points = points.clamp(2, 2000);
        let x = self.y[0];
        let [lo, hi] = self.run.x_dot_domain;
        let mut c = LearnedCurve::default();
        for i in 0..points {
            let v = lo + (hi - lo) * i as f64 / (points - 1) as f64;
            let s = [x, v];
            c.x_dot.push(v);
            c.f_true.push(self.dyn_.plant.f(&s));
            c.g_true.push(self.dyn_.plant.g(&s));
            let [f_hat, g_hat] = self.estimates(&s);
            c.f_hat.push(f_hat);
            c.g_hat.push(g_hat);
        }
        c.x = x;
        c
    }
}

/// The learned functions along `x'` at a fixed `x`; NaN where there is no estimate.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LearnedCurve {
    /// The `x` the curve is drawn at.
    pub x: f64,
    /// Grid of `x'`.
    pub x_dot: Vec<f64>,
    /// True `f(x, x')`.
    pub f_true: Vec<f64>,
    /// `theta_f^T xi(x, x')`.
    pub f_hat: Vec<f64>,
    /// True `g(x, x')`.
    pub g_true: Vec<f64>,
    /// `theta_g^T xi(x, x')`.
    pub g_hat: Vec<f64>,
}
