//! The continuous-time counterpart (6)-(7) beside the discrete run: RK4 under `u_eq(t)` alone
//! and under `u_eq(t) - (S B_c)^-1 k sgn(sigma)`, over each sampling period.

use glam::{DMat4, DVec4};

use super::{largest, VssSim};
use crate::integrator::Rk4;
use crate::outcome::Outcome;
use crate::trace::Trace;

/// The two continuous runs.
#[derive(Clone, Debug)]
pub(super) struct Continuous {
    pub(super) a: DMat4,
    pub(super) b: DMat4,
    pub(super) rk: Rk4,
    pub(super) eq: Vec<f64>,
    pub(super) sw: Vec<f64>,
    pub(super) k: f64,
    pub(super) h: f64,
    pub(super) substeps: usize,
    pub(super) t: f64,
    pub(super) trace: Trace,
}

/// `(S B_c)^-1` and `S A_c`: the gains of `u_eq` (7), formed once rather than in every stage;
/// None when `S B_c` is singular.
pub(super) fn surface_gains(a: &DMat4, b: &DMat4, s: &DMat4, m: usize) -> Option<(DMat4, DMat4)> {
    crate::vss::matrix::inverse(&(*s * *b), m).map(|inv| (inv, *s * *a))
}

/// The right-hand side of (6) under `u_eq(t) = -(S B)^-1 S A x` (7), with
/// `- (S B)^-1 k sgn(sigma)` when `k > 0`; `(sb_inv, sa)` from [`surface_gains`].
#[allow(clippy::too_many_arguments)]
fn continuous_rhs(
    a: &DMat4,
    b: &DMat4,
    s: &DMat4,
    (sb_inv, sa): (DMat4, DMat4),
    m: usize,
    k: f64,
    x: &[f64],
    dx: &mut [f64],
) {
    let xv = crate::vss::matrix::vec(x);
    let mut u = -(sb_inv * (sa * xv));
    if k > 0.0 {
        let sigma = *s * xv;
        let sgn = DVec4::from_array(std::array::from_fn(|i| {
            if i < m && sigma[i] != 0.0 {
                sigma[i].signum()
            } else {
                0.0
            }
        }));
        u -= sb_inv * (sgn * k);
    }
    let d = *a * xv + *b * u;
    for (i, v) in dx.iter_mut().enumerate() {
        *v = d[i];
    }
}

impl Continuous {
    pub(super) fn record(&mut self, s: &DMat4, m: usize) {
        let sig = |x: &[f64]| *s * crate::vss::matrix::vec(x);
        let (sig_eq, sig_sw) = (sig(&self.eq), sig(&self.sw));
        let row = std::iter::once(self.t)
            .chain(self.eq.iter().copied())
            .chain(sig_eq.to_array().into_iter().take(m))
            .chain(self.sw.iter().copied())
            .chain(sig_sw.to_array().into_iter().take(m));
        self.trace.push_row(row);
    }
}

impl VssSim {
    /// The continuous runs over one sampling period; a failure ends them, never the discrete
    /// laws.
    pub(super) fn continuous_period(&mut self, bad: impl Fn(&[f64]) -> Option<usize>) {
        let m = self.m;
        let companion_on = matches!(self.summary.continuous_outcome, Some(Outcome::Running));
        let (Some(c), true) = (self.continuous.as_mut(), companion_on) else {
            return;
        };
        let s = self.controller.surface.s;
        let s0 = self.sigma0;
        let size0 = largest(s0, m);
        let Some(gains) = surface_gains(&c.a, &c.b, &s, m) else {
            return;
        };
        let mut failure = None;
        for _ in 0..c.substeps {
            let (a, b, k) = (c.a, c.b, c.k);
            c.rk.step(c.t, c.h, &mut c.eq, |_, _, x, dx| {
                continuous_rhs(&a, &b, &s, gains, m, 0.0, x, dx)
            });
            c.rk.step(c.t, c.h, &mut c.sw, |_, _, x, dx| {
                continuous_rhs(&a, &b, &s, gains, m, k, x, dx)
            });
            c.t += c.h;
            failure = bad(&c.eq)
                .map(|i| format!("continuous u_eq run x{}", i + 1))
                .or_else(|| bad(&c.sw).map(|i| format!("continuous switching run x{}", i + 1)));
            if failure.is_some() {
                c.record(&s, m);
                break;
            }
            let sig_eq = s * crate::vss::matrix::vec(&c.eq);
            let sig_sw = s * crate::vss::matrix::vec(&c.sw);
            let drift = &mut self.summary.sigma_drift;
            *drift = Some(drift.unwrap_or(0.0).max(largest(sig_eq - s0, m)));
            // RK4 on the relay sigma_i' = -k sgn(sigma_i) settles within a few k h of zero
            // without crossing it: that is zero to the integrator's resolution.
            let resolution = (2.0 * c.k * c.h).max(1e-9 * size0);
            for i in 0..m {
                self.reached_continuous[i] |=
                    sig_sw[i] * s0[i] <= 0.0 || sig_sw[i].abs() <= resolution;
            }
            if self.summary.reaching_time_s.is_none()
                && self.reached_continuous[..m].iter().all(|r| *r)
            {
                self.summary.reaching_time_s = Some(c.t);
            }
            c.record(&s, m);
        }
        if let Some(variable) = failure {
            self.summary.continuous_outcome = Some(Outcome::Diverged {
                at_s: c.t,
                variable,
            });
        }
    }
}
