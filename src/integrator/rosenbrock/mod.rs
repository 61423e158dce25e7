//! ROS34PW2, a linearly implicit, error-controlled Rosenbrock-W method (issue 27, item 1):
//! four stages, order 3 with an embedded order-2 solution, L-stable, and a W-method, so it
//! keeps its order with any matrix in place of the Jacobian. J. Rang and L. Angermann, "New
//! Rosenbrock W-methods of order 3 for partial differential algebraic equations of index 1",
//! *BIT Numerical Mathematics* 45 (2005) 761-787, the method ROS34PW2 of their Table 4.
//!
//! In the standard form (E. Hairer and G. Wanner, *Solving Ordinary Differential Equations
//! II*, 2nd ed., Springer 1996, section IV.7, (7.4)) a step from `(t, y)` of length `h` is
//!
//! ```text
//! (I - h gamma W) k_i = h f(t + alpha_i h, y + sum_{j<i} alpha_ij k_j) + h W sum_{j<i} gamma_ij k_j
//! y_new = y + sum_i b_i k_i,  error = sum_i (b_i - b^_i) k_i
//! ```
//!
//! with `W` any matrix (the Jacobian, a part of it, or a lagged one); `textbook.rs` writes
//! exactly that. This file runs the same method in the transformed variables `u = Gamma k`
//! of Hairer and Wanner (7.8), which need no product with `W`: only the solve of
//! `(I / (h gamma) - W) u_i = r_i`, which the caller provides (for the tracking loop, whose one
//! stiff mode is known in closed form, a 2 x 2 block). A randomized test holds the two forms
//! to each other.

#[cfg(test)]
mod textbook;

use super::dormand_prince::{Failure, Stats, Tolerances};
use super::error_norm::{ErrorNorm, Rms};

/// `gamma`, the diagonal of the stage matrix.
#[allow(clippy::excessive_precision)] // the digits as published
pub const GAMMA: f64 = 4.358_665_215_084_590e-1;

/// `alpha_ij` (strictly lower triangular), Rang and Angermann's Table 4.
#[allow(clippy::excessive_precision)] // the digits as published
pub const ALPHA: [[f64; 4]; 4] = [
    [0.0; 4],
    [8.717_330_430_169_180e-1, 0.0, 0.0, 0.0],
    [
        8.445_706_001_536_942e-1,
        -1.129_906_423_648_418_5e-1,
        0.0,
        0.0,
    ],
    [0.0, 0.0, 1.0, 0.0],
];

/// `gamma_ij` below the diagonal (the diagonal is [`GAMMA`]).
#[allow(clippy::excessive_precision)] // the digits as published
pub const GAMMA_IJ: [[f64; 4]; 4] = [
    [0.0; 4],
    [-8.717_330_430_169_180e-1, 0.0, 0.0, 0.0],
    [
        -9.033_805_701_304_408e-1,
        5.418_067_238_809_533e-2,
        0.0,
        0.0,
    ],
    [
        2.421_238_070_609_535e-1,
        -1.223_250_583_904_514_7,
        5.452_602_553_351_021e-1,
        0.0,
    ],
];

/// The weights `b_i` of the order-3 solution (the last row of `alpha + gamma`: stiffly
/// accurate).
#[allow(clippy::excessive_precision)] // the digits as published
pub const B: [f64; 4] = [
    2.421_238_070_609_535e-1,
    -1.223_250_583_904_514_7,
    1.545_260_255_335_102,
    4.358_665_215_084_590e-1,
];

/// The weights `b^_i` of the embedded order-2 solution.
#[allow(clippy::excessive_precision)] // the digits as published
pub const B_HAT: [f64; 4] = [
    3.781_090_314_581_937e-1,
    -9.604_229_221_242_318e-2,
    5.0e-1,
    2.179_332_607_542_295e-1,
];

/// `alpha_i = sum_j alpha_ij`: where stage `i` evaluates `f`, as a fraction of the step.
pub fn stage_times() -> [f64; 4] {
    std::array::from_fn(|i| ALPHA[i].iter().sum())
}

/// The transformed coefficients of Hairer and Wanner (7.8)-(7.9): with `Gamma` the full stage
/// matrix, `a = alpha Gamma^-1`, `c = diag(1/gamma) - Gamma^-1`, `m = b Gamma^-1` and
/// `m^ = b^ Gamma^-1`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Transformed {
    a: [[f64; 4]; 4],
    c: [[f64; 4]; 4],
    m: [f64; 4],
    /// `m - m^`: the weights of the error estimate.
    m_err: [f64; 4],
}

impl Transformed {
    // The matrix formulas by index, as written.
    #[allow(clippy::needless_range_loop)]
    fn new() -> Self {
        // Gamma is lower triangular: its inverse by forward substitution, column by column.
        let g = |i: usize, j: usize| if i == j { GAMMA } else { GAMMA_IJ[i][j] };
        let mut inv = [[0.0; 4]; 4];
        for col in 0..4 {
            for i in 0..4 {
                let e = if i == col { 1.0 } else { 0.0 };
                let s: f64 = (0..i).map(|j| g(i, j) * inv[j][col]).sum();
                inv[i][col] = (e - s) / g(i, i);
            }
        }
        let times = |row: &[f64; 4]| -> [f64; 4] {
            std::array::from_fn(|col| (0..4).map(|j| row[j] * inv[j][col]).sum())
        };
        let mut a = [[0.0; 4]; 4];
        let mut c = [[0.0; 4]; 4];
        for i in 0..4 {
            a[i] = times(&ALPHA[i]);
            for j in 0..i {
                c[i][j] = -inv[i][j];
            }
        }
        let (m, m_hat) = (times(&B), times(&B_HAT));
        Self {
            a,
            c,
            m,
            m_err: std::array::from_fn(|s| m[s] - m_hat[s]),
        }
    }
}

/// ROS34PW2 for `y' = f(t, y)` on a state of fixed length; the buffers are allocated once.
#[derive(Clone, Debug)]
pub struct Ros34pw2 {
    tol: Tolerances,
    h_max: f64,
    min_step: f64,
    /// The next step to try.
    h: f64,
    co: Transformed,
    alpha: [f64; 4],
    /// The stages `u_i`; `f0` is `f(t, y)` at the step's start, `f1` at its end (the next
    /// step's first stage unless a breakpoint came between).
    u: [Vec<f64>; 4],
    f0: Vec<f64>,
    f1: Vec<f64>,
    y_stage: Vec<f64>,
    y_new: Vec<f64>,
    y_old: Vec<f64>,
    /// The error estimate of the step just tried.
    err: Vec<f64>,
    /// True when `f0` holds `f(t, y)` for the state the next step starts from.
    fresh: bool,
    /// The last accepted step's start and length, for the dense output.
    last: Option<(f64, f64)>,
    /// The step the error control proposed after the first step past the last restart: a
    /// restart tries at most this, since a jump of the right-hand side like the last one
    /// takes about the same first step (infinite before the first restart).
    h_restart: f64,
    /// True from a restart to the first whole step after it.
    after_restart: bool,
    stats: Stats,
}

impl Ros34pw2 {
    /// Buffers for `len` components, tolerances `tol`, a first step `h0` and the largest step
    /// `h_max` (s).
    pub fn new(len: usize, tol: Tolerances, h0: f64, h_max: f64) -> Self {
        Self {
            tol,
            h_max,
            min_step: 1e-14 * h_max.max(1.0),
            h: h0.min(h_max),
            co: Transformed::new(),
            alpha: stage_times(),
            u: std::array::from_fn(|_| vec![0.0; len]),
            f0: vec![0.0; len],
            f1: vec![0.0; len],
            y_stage: vec![0.0; len],
            y_new: vec![0.0; len],
            y_old: vec![0.0; len],
            err: vec![0.0; len],
            fresh: false,
            last: None,
            h_restart: f64::INFINITY,
            after_restart: false,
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

    /// After a breakpoint (the right-hand side jumps): the next step evaluates its first
    /// stage afresh, and tries at most the step the error control proposed after the last
    /// restart's first step. (Trying the step of the smooth stretch before the jump was
    /// rejected about three times at every disturbance jump of `example2`.) A restart where
    /// nothing jumps finds a small error, and the next restart may try up to five times as
    /// much again.
    pub fn restart(&mut self) {
        self.fresh = false;
        self.after_restart = true;
        self.h = self.h.min(self.h_restart);
    }

    /// One accepted step from `*t` towards `t_stop` (never past it): `y` and `*t` advance and
    /// the step's length is returned; rejected tries are redone smaller inside. `f(t, y, dy)`
    /// writes the derivative or refuses the state; `solve(t, y, inv_h_gamma, x)` overwrites
    /// `x` with the solution of `(inv_h_gamma I - W) x' = x` for the step's matrix `W` at
    /// `(t, y)`, the step's start. The error is measured by [`Rms`].
    pub fn step<F, S, Er>(
        &mut self,
        t: &mut f64,
        y: &mut [f64],
        t_stop: f64,
        f: F,
        solve: S,
    ) -> Result<f64, Failure<Er>>
    where
        F: FnMut(f64, &[f64], &mut [f64]) -> Result<(), Er>,
        S: FnMut(f64, &[f64], f64, &mut [f64]),
    {
        self.step_measured(t, y, t_stop, f, solve, &mut Rms)
    }

    /// [`Self::step`] with the step's error measured by `norm`.
    #[allow(clippy::needless_range_loop)]
    pub fn step_measured<F, S, Er, N: ErrorNorm + ?Sized>(
        &mut self,
        t: &mut f64,
        y: &mut [f64],
        t_stop: f64,
        mut f: F,
        mut solve: S,
        norm: &mut N,
    ) -> Result<f64, Failure<Er>>
    where
        F: FnMut(f64, &[f64], &mut [f64]) -> Result<(), Er>,
        S: FnMut(f64, &[f64], f64, &mut [f64]),
    {
        if !self.fresh {
            f(*t, y, &mut self.f0).map_err(Failure::Rhs)?;
            self.stats.evaluations += 1;
            self.fresh = true;
        }
        loop {
            let room = t_stop - *t;
            let cut = 1.01 * self.h >= room;
            let h = if cut { room } else { self.h };
            if h < self.min_step && !cut {
                return Err(Failure::StepTooSmall { t: *t });
            }
            let inv_hg = 1.0 / (h * GAMMA);
            for s in 0..4 {
                // r_s = f(t + alpha_s h, y + sum_j a_sj u_j) + sum_j (c_sj / h) u_j.
                let (done, rest) = self.u.split_at_mut(s);
                let us = &mut rest[0];
                if s == 0 {
                    us.copy_from_slice(&self.f0);
                } else {
                    stage_sum(&mut self.y_stage, y, done, &self.co.a[s]);
                    let ts = if self.alpha[s] == 1.0 && cut {
                        before(t_stop)
                    } else {
                        *t + self.alpha[s] * h
                    };
                    f(ts, &self.y_stage, us).map_err(Failure::Rhs)?;
                    self.stats.evaluations += 1;
                    let mut c = [0.0; 4];
                    for (cj, &co) in c.iter_mut().zip(&self.co.c[s]) {
                        *cj = co / h;
                    }
                    stage_add(us, done, &c);
                }
                solve(*t, y, inv_hg, us);
            }
            // y_new = y + sum m_i u_i; the error sum (m_i - m^_i) u_i; each a sum over the
            // stages in their order, one pass over the components.
            let (m, d) = (self.co.m, self.co.m_err);
            let [u0, u1, u2, u3] = &self.u;
            let stages = u0.iter().zip(u1).zip(u2).zip(u3);
            for (((yn, e), &y), (((&v0, &v1), &v2), &v3)) in self
                .y_new
                .iter_mut()
                .zip(self.err.iter_mut())
                .zip(y.iter())
                .zip(stages)
            {
                *yn = y + m[0] * v0 + m[1] * v1 + m[2] * v2 + m[3] * v3;
                *e = 0.0 + d[0] * v0 + d[1] * v1 + d[2] * v2 + d[3] * v3;
            }
            let err = norm.norm(&self.tol, y, &self.y_new, &self.err);
            if err <= 1.0 || h <= self.min_step {
                // f at the new state (just before a breakpoint when the step stops at one):
                // the dense output's end slope, and the next step's first stage.
                let t_new = if cut { t_stop } else { *t + h };
                let t_eval = if cut { before(t_stop) } else { t_new };
                f(t_eval, &self.y_new, &mut self.f1).map_err(Failure::Rhs)?;
                self.stats.evaluations += 1;
                self.y_old.copy_from_slice(y);
                self.last = Some((*t, h));
                y.copy_from_slice(&self.y_new);
                *t = t_new;
                std::mem::swap(&mut self.f0, &mut self.f1);
                // f0 is now f at the new state; f1 the old start's, for the dense output.
                self.fresh = !cut;
                self.stats.steps += 1;
                if !cut {
                    self.stats.smallest = self.stats.smallest.min(h);
                }
                let fac = growth_divisor(err);
                let next = (h / fac).min(self.h_max);
                self.h = if cut { next.max(self.h) } else { next };
                if self.after_restart && !cut {
                    self.h_restart = next;
                    self.after_restart = false;
                }
                return Ok(h);
            }
            self.stats.rejected += 1;
            let fac = (libm::pow(err, 1.0 / 3.0) / 0.9).min(5.0);
            self.h = h / fac;
        }
    }

    /// The solution at `t` inside the last accepted step, by the cubic Hermite interpolant on
    /// its ends' states and slopes (order 3, as the method), into `out` (the state's first
    /// `out.len()` components: a shorter `out` interpolates only those); false when `t` is
    /// outside it.
    pub fn dense(&self, t: f64, out: &mut [f64]) -> bool {
        let Some((t0, h)) = self.last else {
            return false;
        };
        if !(t >= t0 && t <= t0 + h) {
            return false;
        }
        let s = (t - t0) / h;
        let (h00, h10) = (
            (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s),
            s * (1.0 - s) * (1.0 - s),
        );
        let (h01, h11) = (s * s * (3.0 - 2.0 * s), s * s * (s - 1.0));
        // After the swap f1 holds the start's slope and f0 the end's.
        for (i, o) in out.iter_mut().enumerate() {
            *o = h00 * self.y_old[i]
                + h10 * h * self.f1[i]
                + h01 * self.y_new[i]
                + h11 * h * self.f0[i];
        }
        true
    }
}

/// The accepted step's `h` is divided by `(err^(1/3) / 0.9)` kept in `[0.2, 5]` (growth at
/// most five times, never a cut). Where the error is so small that the factor is below 0.2
/// anyway (`err < 0.005832`) the power is not taken: a root costs about a twentieth of a
/// step in the wasm module. [`SURELY_AT_MOST_GROWTH`] leaves room for rounding, so the result
/// is the clamped power's to the bit.
#[inline(always)]
fn growth_divisor(err: f64) -> f64 {
    if err <= SURELY_AT_MOST_GROWTH {
        return 0.2;
    }
    (libm::pow(err.max(1e-10), 1.0 / 3.0) / 0.9).clamp(0.2, 5.0)
}

/// An error below which `err^(1/3) / 0.9 < 0.2` with room to spare (`0.18^3 = 0.005832`).
const SURELY_AT_MOST_GROWTH: f64 = 0.0058;

/// `out = y + sum_j a_j u_j` over the stages `u` done so far, each component in one pass with
/// its terms in the order of `j`, a zero `a_j` skipped (the loops of the textbook's sum, by
/// stage, fused).
#[inline(always)]
fn stage_sum(out: &mut [f64], y: &[f64], u: &[Vec<f64>], a: &[f64; 4]) {
    let nz = |j: usize| a[j] != 0.0;
    match u {
        [u0] if nz(0) => {
            for ((o, &y), &v0) in out.iter_mut().zip(y).zip(u0) {
                *o = y + a[0] * v0;
            }
        }
        [u0, u1] if nz(0) && nz(1) => {
            for (((o, &y), &v0), &v1) in out.iter_mut().zip(y).zip(u0).zip(u1) {
                *o = y + a[0] * v0 + a[1] * v1;
            }
        }
        [u0, u1, u2] if nz(0) && nz(1) && nz(2) => {
            for ((((o, &y), &v0), &v1), &v2) in out.iter_mut().zip(y).zip(u0).zip(u1).zip(u2) {
                *o = y + a[0] * v0 + a[1] * v1 + a[2] * v2;
            }
        }
        _ => {
            out.copy_from_slice(y);
            for (uj, &aj) in u.iter().zip(a) {
                if aj != 0.0 {
                    for (o, &v) in out.iter_mut().zip(uj) {
                        *o += aj * v;
                    }
                }
            }
        }
    }
}

/// `out += sum_j c_j u_j` over the stages `u` done so far, each component in one pass with
/// its terms in the order of `j` (the loops of the textbook's sum, by stage, fused).
#[inline(always)]
fn stage_add(out: &mut [f64], u: &[Vec<f64>], c: &[f64; 4]) {
    match u {
        [u0] => {
            for (o, &v0) in out.iter_mut().zip(u0) {
                *o += c[0] * v0;
            }
        }
        [u0, u1] => {
            for ((o, &v0), &v1) in out.iter_mut().zip(u0).zip(u1) {
                *o = *o + c[0] * v0 + c[1] * v1;
            }
        }
        [u0, u1, u2] => {
            for (((o, &v0), &v1), &v2) in out.iter_mut().zip(u0).zip(u1).zip(u2) {
                *o = *o + c[0] * v0 + c[1] * v1 + c[2] * v2;
            }
        }
        _ => {
            for (uj, &cj) in u.iter().zip(c) {
                for (o, &v) in out.iter_mut().zip(uj) {
                    *o += cj * v;
                }
            }
        }
    }
}

/// The largest time below `t`: a stage at a breakpoint is evaluated on the side the step
/// lies on.
fn before(t: f64) -> f64 {
    if t > 0.0 {
        f64::from_bits(t.to_bits() - 1)
    } else {
        t - f64::MIN_POSITIVE
    }
}

#[cfg(test)]
mod tests;
