//! How well the approximator can and does represent the plant: the best fit's worst-case
//! error over the operating region against `d_f` and `d_g` (assumption (21), with (40)), and
//! the learned `f` against the true one over the states the run visited.

use super::TrackingSim;
use crate::tracking::kept::Kept;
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
static FITS: Kept<Fit> = Kept::new(16);

thread_local! {
    /// Whether a run puts off a best fit it does not find in [`FITS`] (see [`defer_fits`]).
    static DEFER: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// From now on, on this thread, a run whose best fit is not cached starts without it: its
/// summary says `best_fit_pending` until [`crate::lab::Lab::complete`] computes it. The page's
/// worker does so, to draw a run before the fit (which can take longer than the run: about
/// 35 ms against 18 ms for Example 1 in the module), and fills the fit's keys in after it.
pub fn defer_fits(on: bool) {
    DEFER.with(|d| d.set(on));
}

impl TrackingSim {
    /// [`Self::compute_worst_case`] for a run whose fit depends on `key`, from [`FITS`] when it
    /// has it; put off (`fit_due`) when [`defer_fits`] asked for that.
    pub(super) fn compute_worst_case_for(&mut self, key: &str) {
        if let Some(fit) = FITS.get(key) {
            self.worst_case = fit;
            return;
        }
        if DEFER.with(|d| d.get()) {
            self.fit_due = Some(key.to_string());
            return;
        }
        self.compute_worst_case_and_keep(key);
    }

    /// Computes the best fit for `key` and keeps it in [`FITS`].
    fn compute_worst_case_and_keep(&mut self, key: &str) {
        self.compute_worst_case();
        FITS.keep(key, self.worst_case);
    }

    /// True while a best fit put off by [`defer_fits`] waits for [`Self::complete_fit`].
    pub(crate) fn fit_pending(&self) -> bool {
        self.fit_due.is_some()
    }

    /// The best fit put off by [`defer_fits`], computed now; true when there was one.
    pub(crate) fn complete_fit(&mut self) -> bool {
        let Some(key) = self.fit_due.take() else {
            return false;
        };
        self.compute_worst_case_and_keep(&key);
        true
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
        s.best_fit_pending = self.fit_due.is_some();
        if let Some(l) = self.learned {
            s.learned_f_rms_error = Some(l.error_rms);
            s.f_rms_visited = Some(l.f_rms);
        }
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
    }

    /// The bounds on the best fit's worst-case error of `f`, and of `g` under controller II
    /// (None for the ideal law, a network over 64 units, or a growing network before its end).
    pub fn worst_case(&self) -> Option<(WorstCase, Option<WorstCase>)> {
        self.worst_case
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::worst_case_fit::{fit_keeping, EVAL_ENTRIES};

    #[test]
    fn a_deferred_fit_is_pending_until_completed_and_then_the_same() {
        use crate::lab::Lab;
        // Plants no other test builds, so that their fits are not cached.
        let mut c = crate::tracking::presets::example2();
        c.plant.j = 0.123_456_7;
        let mut eager = TrackingSim::new(&c).expect("builds");
        eager.run();
        let want = eager.summary();
        assert!(!want.best_fit_pending && want.best_fit_max_error.is_some());
        defer_fits(true);
        // A fit the cache has is not put off ...
        let mut cached = TrackingSim::new(&c).expect("builds");
        // ... and one it has not is.
        c.plant.j = 0.123_457_0;
        let mut deferred = TrackingSim::new(&c).expect("builds");
        defer_fits(false);
        cached.run();
        assert!(!cached.complete());
        assert_eq!(cached.summary(), want);
        deferred.run();
        let pending = deferred.summary();
        assert!(pending.best_fit_pending);
        assert_eq!(
            (pending.best_fit_max_error, pending.assumption_21),
            (None, None)
        );
        assert!(deferred.complete());
        assert!(!deferred.complete(), "once");
        let done = deferred.summary();
        assert!(!done.best_fit_pending);
        // Its fit is the one computed afresh, and an eager run of that plant (from the cache
        // now) has the same summary.
        let (domains, bounds) = (deferred.run.domains, deferred.bounds);
        let plant = deferred.dyn_.plant.clone();
        let a = deferred.controller.approximator_mut().expect("fuzzy");
        let (f, g) = fit_keeping(a, &plant, domains, bounds, true, EVAL_ENTRIES).expect("a fit");
        assert_eq!(done.best_fit_max_error, Some(f.upper));
        assert_eq!(done.best_fit_max_error_g, g.map(|g| g.upper));
        let mut again = TrackingSim::new(&c).expect("builds");
        again.run();
        assert_eq!(again.summary(), done);
        // The rest of the summary is the pending one's.
        let mut rest = done.clone();
        rest.best_fit_max_error = None;
        rest.best_fit_max_error_lower = None;
        rest.best_fit_max_error_g = None;
        rest.assumption_21 = None;
        rest.best_fit_pending = true;
        assert_eq!(rest, pending);
    }

    #[test]
    fn the_kept_evaluation_grid_gives_the_fit_of_a_fresh_one() {
        for c in [
            crate::tracking::presets::example2(),
            crate::tracking::presets::pendulum(),
            crate::tracking::presets::example1_rbf(),
        ] {
            let mut sim = TrackingSim::new(&c).expect("a preset builds");
            let (domains, bounds) = (sim.run.domains, sim.bounds);
            let plant = sim.dyn_.plant.clone();
            let a = sim.controller.approximator_mut().expect("an approximator");
            let kept = fit_keeping(a, &plant, domains, bounds, true, EVAL_ENTRIES);
            let fresh = fit_keeping(a, &plant, domains, bounds, true, 0);
            assert!(kept.is_some());
            assert_eq!(kept, fresh);
        }
    }
}
