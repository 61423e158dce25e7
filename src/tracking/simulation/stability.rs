//! The stability guard of the fixed step (issue 27): the tracking loop's one stiff mode is
//! real, `sigma` pulled back at the rate [`crate::tracking::controller::Controller::sigma_gain`],
//! and RK4 damps it only while `lambda dt` stays within [`RK4_REAL_LIMIT`]. Past it the run
//! stops, the step named in its outcome.

use super::{Divergence, TrackingSim};
use crate::tracking::summary::Sample;

/// A fixed step past RK4's stability limit on the loop's stiff sigma mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepPastLimit {
    /// `|lambda| dt` reached.
    pub lambda_dt: f64,
    /// The largest step inside the limit then, s.
    pub dt_max: f64,
}

/// RK4's stability limit on the negative real axis: `|1 + z + z^2/2 + z^3/6 + z^4/24| <= 1`
/// for real `z = lambda dt` in `[-2.7853, 0]`.
pub const RK4_REAL_LIMIT: f64 = 2.785_293_563_405_282;

impl TrackingSim {
    /// The stability guard of the fixed step in continuous mode: `|lambda| dt` of the sigma
    /// mode at this step's first stage ([`Controller::sigma_gain`]) against
    /// [`RK4_REAL_LIMIT`]. Past it the run stops with the step named, at `t0`, before the
    /// step's results are kept; the largest `|lambda| dt` is kept for the summary.
    pub(super) fn past_stability_limit(&mut self, s: &Sample, t0: f64) -> bool {
        let g = self.dyn_.plant.g(&[s.x, s.x_dot]);
        let gain = self.controller.sigma_gain(s.k_s, g, s.u != s.u_cmd);
        let lambda_dt = gain * self.run.dt;
        self.max_lambda_dt = self.max_lambda_dt.max(lambda_dt);
        if lambda_dt <= RK4_REAL_LIMIT {
            return false;
        }
        self.diverged = Some(Divergence {
            at_s: t0,
            variable: "step (past RK4's stability limit on the sigma mode)".to_string(),
            step: Some(StepPastLimit {
                lambda_dt,
                dt_max: RK4_REAL_LIMIT / gain,
            }),
        });
        true
    }
}
