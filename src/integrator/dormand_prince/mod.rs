//! Dormand-Prince 5(4): an explicit Runge-Kutta pair with error control, for runs whose
//! accuracy, not their step, is set (issue 14). J. R. Dormand and P. J. Prince, "A family of
//! embedded Runge-Kutta formulae", J. Comp. Appl. Math. 6 (1980); the step-size controller,
//! the error norm and the dense output follow E. Hairer, S. P. Norsett and G. Wanner,
//! *Solving Ordinary Differential Equations I*, 2nd ed., Springer 1993, sections II.4-II.6
//! (their code DOPRI5): the fifth-order solution is kept (local extrapolation), the
//! difference to the embedded fourth-order one estimates the error, a PI controller
//! (Gustafsson 1991, beta = 0.04) picks the next step, and a continuous extension of order 4
//! gives the solution anywhere inside a step, so a trace can be recorded at fixed times.
//!
//! Discontinuities of the right-hand side (a reference level, a held disturbance, a sampled
//! control) are the caller's breakpoints: [`DormandPrince::step`] never steps past `t_stop`,
//! and [`DormandPrince::restart`] drops the first-same-as-last stage after one.

use super::error_norm::{ErrorNorm, Rms};

/// The nodes `c_i` of the tableau.
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];

/// The coefficients `a_ij` (row i, the stages before it).
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];

/// The fifth-order weights `b_i`: the last row of `A`, so the seventh stage's state is the
/// solution (the pair is first same as last). A caller integrates a quantity read at the
/// stages with them (`h sum_i b_i q_i`, the quadrature of the same order).
pub const B: [f64; 7] = [A[6][0], A[6][1], A[6][2], A[6][3], A[6][4], A[6][5], 0.0];

/// `b_i - b*_i`, with `b*` the embedded fourth-order weights
/// `[5179/57600, 0, 7571/16695, 393/640, -92097/339200, 187/2100, 1/40]`.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Hairer's coefficients of the dense output's fifth term (DOPRI5's `d_i`).
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// The error a step may make: component i within `atol + rtol |y_i|` (under [`Rms`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
}

/// What the integration did so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps (tried and redone smaller).
    pub rejected: u64,
    /// Evaluations of the right-hand side.
    pub evaluations: u64,
    /// The smallest accepted step, s (infinite before the first); a step cut short by a
    /// breakpoint is not counted.
    pub smallest: f64,
}

/// The integration could not go on.
#[derive(Clone, Debug, PartialEq)]
pub enum Failure<E> {
    /// The right-hand side refused a state.
    Rhs(E),
    /// The step fell below `min_step` (a singularity, or a tolerance the arithmetic cannot
    /// meet), at time `t`.
    StepTooSmall {
        /// Where it happened, s.
        t: f64,
    },
}

/// Dormand-Prince 5(4) for `y' = f(t, y)` on a state of fixed length; the buffers are
/// allocated once.
#[derive(Clone, Debug)]
pub struct DormandPrince {
    tol: Tolerances,
    /// Largest and smallest step allowed, s.
    h_max: f64,
    min_step: f64,
    /// The next step to try.
    h: f64,
    k: [Vec<f64>; 7],
    y_stage: Vec<f64>,
    y_new: Vec<f64>,
    /// The error estimate of the step just tried.
    err: Vec<f64>,
    /// The last accepted step, for the dense output: its start, its length and its start
    /// state.
    last: Option<(f64, f64)>,
    y_old: Vec<f64>,
    /// True when `k[0]` holds `f(t, y)` for the state the next step starts from.
    fsal: bool,
    /// The PI controller's memory: the last accepted error, and whether the last try was
    /// rejected.
    err_old: f64,
    rejected_last: bool,
    stats: Stats,
}

impl DormandPrince {
    /// Buffers for `len` components, tolerances `tol`, a first step `h0` and the largest step
    /// `h_max` (s).
    pub fn new(len: usize, tol: Tolerances, h0: f64, h_max: f64) -> Self {
        Self {
            tol,
            h_max,
            min_step: 1e-14 * h_max.max(1.0),
            h: h0.min(h_max),
            k: std::array::from_fn(|_| vec![0.0; len]),
            y_stage: vec![0.0; len],
            y_new: vec![0.0; len],
            err: vec![0.0; len],
            last: None,
            y_old: vec![0.0; len],
            fsal: false,
            err_old: 1e-4,
            rejected_last: false,
            stats: Stats {
                steps: 0,
                rejected: 0,
                evaluations: 0,
                smallest: f64::INFINITY,
            },
        }
    }

    /// What it did so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// The step it will try next, s.
    pub fn next_step(&self) -> f64 {
        self.h
    }

    /// Caps the next step at `h` (the caller saw a try fail where a smaller one may not).
    pub fn limit_next_step(&mut self, h: f64) {
        self.h = self.h.min(h);
    }

    /// After a breakpoint (the right-hand side jumps): the next step evaluates its first stage
    /// afresh instead of reusing the last step's last one.
    pub fn restart(&mut self) {
        self.fsal = false;
    }

    /// One accepted step from `*t` towards `t_stop` (never past it): `y` and `*t` advance and
    /// the step's length is returned. Rejected tries are redone smaller inside. `f(t, y, dy)`
    /// writes the derivative, or refuses the state. The error is measured by [`Rms`].
    pub fn step<F, Er>(
        &mut self,
        t: &mut f64,
        y: &mut [f64],
        t_stop: f64,
        f: F,
    ) -> Result<f64, Failure<Er>>
    where
        F: FnMut(f64, &[f64], &mut [f64]) -> Result<(), Er>,
    {
        self.step_measured(t, y, t_stop, f, &mut Rms)
    }

    /// [`Self::step`] with the step's error measured by `norm`.
    // The loops run over the stages' parallel vectors by index, as the formulas do.
    #[allow(clippy::needless_range_loop)]
    pub fn step_measured<F, Er, N: ErrorNorm + ?Sized>(
        &mut self,
        t: &mut f64,
        y: &mut [f64],
        t_stop: f64,
        mut f: F,
        norm: &mut N,
    ) -> Result<f64, Failure<Er>>
    where
        F: FnMut(f64, &[f64], &mut [f64]) -> Result<(), Er>,
    {
        if !self.fsal {
            f(*t, y, &mut self.k[0]).map_err(Failure::Rhs)?;
            self.stats.evaluations += 1;
            self.fsal = true;
        }
        loop {
            let room = t_stop - *t;
            // Within 1 % of the breakpoint, the step stretches to it rather than leave a
            // sliver after it (Hairer et al.'s DOPRI5 does the same).
            let cut = 1.01 * self.h >= room;
            let h = if cut { room } else { self.h };
            if h < self.min_step && !cut {
                return Err(Failure::StepTooSmall { t: *t });
            }
            // The stages 2..7; the seventh is at t + h on the fifth-order solution (FSAL).
            for s in 1..7 {
                // y_s = y + h sum_{j < s} a_sj k_j, one axpy a term.
                self.y_stage.copy_from_slice(y);
                for (j, &a) in A[s][..s].iter().enumerate() {
                    if a != 0.0 {
                        let ha = h * a;
                        for (o, &k) in self.y_stage.iter_mut().zip(&self.k[j]) {
                            *o += ha * k;
                        }
                    }
                }
                // Stages 6 and 7 sit at the step's end; a step cut at a breakpoint evaluates
                // them just before it, on the side of the jump the step lies on.
                let ts = if C[s] == 1.0 {
                    if cut {
                        before(t_stop)
                    } else {
                        *t + h
                    }
                } else {
                    *t + C[s] * h
                };
                if s == 6 {
                    self.y_new.copy_from_slice(&self.y_stage);
                }
                f(ts, &self.y_stage, &mut self.k[s]).map_err(Failure::Rhs)?;
                self.stats.evaluations += 1;
            }
            let err = self.error_norm(y, h, norm);
            if err <= 1.0 || h <= self.min_step {
                self.accept(t, y, h, err, cut);
                if cut {
                    // Exactly on the breakpoint, not an ulp short of it.
                    *t = t_stop;
                }
                return Ok(h);
            }
            // Rejected: smaller, by the error's fifth root alone (no PI memory), at most 10x.
            self.stats.rejected += 1;
            self.rejected_last = true;
            let fac = (libm::pow(err, 0.2 - 0.04 * 0.75) / 0.9).min(10.0);
            self.h = h / fac;
        }
    }

    /// The scaled error of the step just tried: the estimate `h sum_j e_j k_j,i` measured
    /// by `norm` (with [`Rms`], Hairer et al. (4.11)).
    fn error_norm<N: ErrorNorm + ?Sized>(&mut self, y: &[f64], h: f64, norm: &mut N) -> f64 {
        let [k1, _, k3, k4, k5, k6, k7] = &self.k;
        // e_i = sum_j (b_j - b*_j) k_j,i (E[1] = 0).
        for (i, e) in self.err.iter_mut().enumerate() {
            *e = h
                * (E[0] * k1[i]
                    + E[2] * k3[i]
                    + E[3] * k4[i]
                    + E[4] * k5[i]
                    + E[5] * k6[i]
                    + E[6] * k7[i]);
        }
        norm.norm(&self.tol, y, &self.y_new, &self.err)
    }

    fn accept(&mut self, t: &mut f64, y: &mut [f64], h: f64, err: f64, cut: bool) {
        self.y_old.copy_from_slice(y);
        self.last = Some((*t, h));
        y.copy_from_slice(&self.y_new);
        *t += h;
        // First same as last: the seventh stage is f at the new state.
        self.k.swap(0, 6);
        self.stats.steps += 1;
        if !cut {
            self.stats.smallest = self.stats.smallest.min(h);
        }
        // The PI controller (Hairer et al. (4.13) with beta = 0.04 and safety 0.9): the
        // step grows at most 5x and shrinks at most 10x; not at all right after a rejection.
        let err = err.max(1e-10);
        // libm's pow, the same natively and in wasm, so that both take the same steps.
        let fac = (libm::pow(err, 0.2 - 0.04 * 0.75) / libm::pow(self.err_old, 0.04) / 0.9)
            .clamp(0.2, 10.0);
        let mut next = h / fac;
        if self.rejected_last {
            next = next.min(h);
        }
        if cut {
            // A step shortened by a breakpoint says little about the next one.
            next = next.max(self.h);
        }
        self.h = next.min(self.h_max);
        self.err_old = err.max(1e-4);
        self.rejected_last = false;
    }

    /// The solution at `t` inside the last accepted step, by the continuous extension of
    /// order 4, into `out` (the state's first `out.len()` components); false when `t` is
    /// outside it (or no step was taken).
    pub fn dense(&self, t: f64, out: &mut [f64]) -> bool {
        let Some((th, h)) = self.dense_at(t) else {
            return false;
        };
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.extension(i, th, h);
        }
        true
    }

    /// [`Self::dense`] of the components `indices` alone (the others of `out` are left as they
    /// are): the same value of each, for a reader that needs a few of a long state.
    pub fn dense_of(&self, t: f64, indices: impl Iterator<Item = usize>, out: &mut [f64]) -> bool {
        let Some((th, h)) = self.dense_at(t) else {
            return false;
        };
        for i in indices {
            out[i] = self.extension(i, th, h);
        }
        true
    }

    /// `(theta, h)` of `t` inside the last accepted step, or None outside it.
    fn dense_at(&self, t: f64) -> Option<(f64, f64)> {
        let (t0, h) = self.last?;
        (t >= t0 && t <= t0 + h).then(|| ((t - t0) / h, h))
    }

    /// Component `i` of the continuous extension at `theta` in a step of `h`.
    #[inline(always)]
    fn extension(&self, i: usize, th: f64, h: f64) -> f64 {
        let th1 = 1.0 - th;
        // After the swap in `accept`, k[0] is the last stage (f at the new state) and k[6]
        // the first stage of the step.
        let [k7, _, k3, k4, k5, k6, k1] = &self.k;
        let y0 = self.y_old[i];
        let dy = self.y_new[i] - y0;
        let r3 = h * k1[i] - dy;
        let r4 = dy - h * k7[i] - r3;
        // D[1] = 0.
        let r5 = h
            * (D[0] * k1[i]
                + D[2] * k3[i]
                + D[3] * k4[i]
                + D[4] * k5[i]
                + D[5] * k6[i]
                + D[6] * k7[i]);
        y0 + th * (dy + th1 * (r3 + th * (r4 + th1 * r5)))
    }
}

/// The largest number below `t` (the left limit at a breakpoint).
fn before(t: f64) -> f64 {
    if t > 0.0 {
        f64::from_bits(t.to_bits() - 1)
    } else if t == 0.0 {
        -f64::from_bits(1)
    } else {
        f64::from_bits(t.to_bits() + 1)
    }
}

#[cfg(test)]
mod textbook;

#[cfg(test)]
mod tests;
