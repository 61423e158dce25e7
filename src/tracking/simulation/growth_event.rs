//! Where a self-organising network's growth falls inside an error-controlled step (issue 27,
//! item 2). The fixed step checks the growth rule at the end of every step of `dt`; a step of
//! the error-controlled method may be many `dt` long, and a unit added at its end instead of
//! where the rule first held moves the whole run after it (6.5e-3 of the peak of `e` at steps
//! of 10 `dt`). So an accepted step is searched, by its continuous extension, on the instants
//! `k dt` inside it, and the first at which the rule holds is refined on `dt / 10`: the run is
//! then cut back to that instant, and grows there.

use super::adaptive::{to_state, Adaptive};
use super::{TrackingSim, THETA};

/// The refinement of an instant found on the `dt` grid.
const REFINE: u32 = 10;

impl TrackingSim {
    /// The first instant after `t0` and up to the step's end `a.t` at which the growth rule
    /// holds, on `dt` then `dt / 10`; None when it does not hold on that grid.
    pub(super) fn first_growth(&mut self, a: &mut Adaptive, t0: f64) -> Option<f64> {
        let dt = self.run.dt;
        let t1 = a.t;
        let mut k = (t0 / dt * (1.0 + 1e-12)).floor() + 1.0;
        let mut before = t0;
        while k * dt <= t1 * (1.0 + 1e-12) {
            let t = (k * dt).min(t1);
            if self.rule_holds(a, t) {
                // The first tenth of the last interval at which it holds.
                let h = (t - before) / f64::from(REFINE);
                for j in 1..REFINE {
                    let tj = before + f64::from(j) * h;
                    if self.rule_holds(a, tj) {
                        return Some(tj);
                    }
                }
                return Some(t);
            }
            before = t;
            k += 1.0;
        }
        None
    }

    /// Whether the growth rule holds on the continuous extension at `t`. The rule reads the
    /// state's head alone (`e`, `e'` and the reference model's `r_1`, `r_2`, for `x` and
    /// `x'`), so only the head is interpolated: the parameters, most of a grown network's
    /// state, are not.
    fn rule_holds(&mut self, a: &mut Adaptive, t: f64) -> bool {
        let mut z = [0.0; THETA];
        if !a.dp.dense(t, &mut z) {
            return false;
        }
        let e = z[0];
        to_state(&self.dyn_, t, &mut z);
        self.controller
            .approximator_mut()
            .is_some_and(|approx| approx.wants_unit(&[z[0], z[1]], e))
    }
}
