//! The discrete VSS simulation: the discrete law on (1) step by step, and alongside it the
//! continuous-time counterpart (6)-(7) integrated with RK4 under `u_eq(t)` alone and under
//! `u_eq(t) - k sgn(sigma)`.

use glam::{DMat4, DVec4};
use serde::Serialize;

use super::config::{VssConfig, VssDisturbanceKind, VssModel, DIVERGENCE_LIMIT};
use super::controller::VssController;
use super::plant::LinearPlant;
use crate::error::ConfigError;
use crate::integrator::Rk4;
use crate::outcome::Outcome;
use crate::rng::uniform_pm1;
use crate::trace::Trace;

/// A number, a vector or a matrix by rows: what is a number with one input is a vector (or a
/// matrix) with more.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Numbers {
    /// One number.
    Scalar(f64),
    /// A vector.
    Vector(Vec<f64>),
    /// A matrix, by rows.
    Rows(Vec<Vec<f64>>),
}

impl Numbers {
    /// The number, when it is one.
    pub fn scalar(&self) -> Option<f64> {
        match self {
            Numbers::Scalar(v) => Some(*v),
            _ => None,
        }
    }

    /// The vector, when it is one.
    pub fn vector(&self) -> Option<&[f64]> {
        match self {
            Numbers::Vector(v) => Some(v),
            _ => None,
        }
    }

    /// The rows, when it is a matrix.
    pub fn rows(&self) -> Option<&[Vec<f64>]> {
        match self {
            Numbers::Rows(r) => Some(r),
            _ => None,
        }
    }

    /// `sigma`: a number with one input, a vector of `m` with more.
    fn of(v: DVec4, m: usize) -> Self {
        if m == 1 {
            Numbers::Scalar(v[0])
        } else {
            Numbers::Vector(v.to_array()[..m].to_vec())
        }
    }
}

/// Summary metrics of a run. With `m > 1` inputs each criterion on `sigma` holds for every
/// component: a step counts once the last component has met it, and a size is the largest
/// component's (`|sigma|` is then `max_i |sigma_i|`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct VssSummary {
    /// How the run ended (or `running`).
    pub outcome: Outcome,
    /// Inputs `m` (the columns of `B`, the rows of `S`).
    pub inputs: usize,
    /// `sigma_0`: a number with one input, `m` numbers with more.
    pub sigma0: Numbers,
    /// First `k` by which every component of `sigma` has been inside the band (Gao's, or the
    /// boundary layer of the saturation law), zero to round-off (1e-12 `|sigma_0|`), or of the
    /// other sign than at `k = 0`; null if never.
    pub reaching_step: Option<usize>,
    /// First `k >= 1` by which every component has had `sigma_k,i sigma_0,i <= 0`; null if
    /// never.
    pub first_crossing_step: Option<usize>,
    /// Largest `|sigma_k|` over `k > k_r`, the steps after the reaching step `k_r` (the final
    /// state's `sigma_N` included); null before reaching.
    pub band_halfwidth_measured: Option<f64>,
    /// Gao's `eps T / (1 - qT)`, for that law.
    pub band_halfwidth_predicted: Option<f64>,
    /// Half the zig-zag of `u` after reaching: the largest `|u_k - 2 u_{k-1} + u_{k-2}| / 4`
    /// over `k > k_r + 2` (so that `u_{k-2}` is past the reaching step too; a period-2
    /// oscillation of amplitude `a` gives `a`, a smooth `u` gives `O(T^2)`); null before.
    pub u_chatter_amplitude: Option<f64>,
    /// Largest `|u_k|` (of any input) over every step `k = 0 .. N - 1`.
    pub max_abs_u: f64,
    /// `sigma` at the last step.
    pub sigma_final: Numbers,
    /// How the continuous companion (6)-(7) ran: `completed`, `diverged` (the discrete laws
    /// go on), `running`; null when it is not run (off, or left out: see
    /// `continuous_left_out`).
    pub continuous_outcome: Option<Outcome>,
    /// Why the continuous companion was left out although asked for (a singular `S B_c`);
    /// null otherwise.
    pub continuous_left_out: Option<String>,
    /// Continuous `u_eq(t)` alone: the largest `|sigma(t) - sigma(0)|` over its whole run (up
    /// to its divergence, if it diverged); null when not run.
    pub sigma_drift: Option<f64>,
    /// Continuous `u_eq(t) - (S B_c)^-1 k sgn(sigma)`: the first time by which every
    /// component of `sigma` has reached zero (crossed it, or come within `2 k h` of it, the
    /// resolution of RK4 on a relay with step `h`); null when not run or never.
    pub reaching_time_s: Option<f64>,
    /// The surface `S` in use: `n` numbers with one input, `m` rows of `n` with more.
    pub surface: Numbers,
    /// `S B` of the discrete plant: a number, or the `m x m` matrix.
    pub sb: Numbers,
    /// The discrete `A` and `B` in use.
    pub a_discrete: Vec<Vec<f64>>,
    /// The discrete `B`: `n` numbers, or `n` rows of `m`.
    pub b_discrete: Numbers,
    /// Steps taken.
    pub steps: usize,
}

/// A run in progress.
#[derive(Clone, Debug)]
pub struct VssSim {
    period: f64,
    steps: usize,
    seed: u64,
    disturbance_kind: VssDisturbanceKind,
    diverged: Option<Outcome>,
    plant: LinearPlant,
    controller: VssController,
    disturbance: DVec4,
    n: usize,
    m: usize,
    k: usize,
    x: DVec4,
    prev_u: [Option<DVec4>; 2],
    trace: Trace,
    continuous: Option<Continuous>,
    summary: VssSummary,
    /// `sigma_0`, and per component whether it has crossed zero and reached the band.
    sigma0: DVec4,
    crossed: [bool; 4],
    reached: [bool; 4],
    /// The continuous switching run's components that have reached zero.
    reached_continuous: [bool; 4],
    band: Option<f64>,
    /// The configuration it runs, when started from one (a live change compares with it).
    config: Option<Box<VssConfig>>,
}

/// The two continuous runs.
#[derive(Clone, Debug)]
struct Continuous {
    a: DMat4,
    b: DMat4,
    rk: Rk4,
    eq: Vec<f64>,
    sw: Vec<f64>,
    k: f64,
    h: f64,
    substeps: usize,
    t: f64,
    trace: Trace,
}

/// `(S B_c)^-1` and `S A_c`: the gains of `u_eq` (7), formed once rather than in every stage;
/// None when `S B_c` is singular.
fn surface_gains(a: &DMat4, b: &DMat4, s: &DMat4, m: usize) -> Option<(DMat4, DMat4)> {
    super::matrix::inverse(&(*s * *b), m).map(|inv| (inv, *s * *a))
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
    let xv = super::matrix::vec(x);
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

/// The column names of `sigma`, `u`, ... for `m` inputs: `name` with one, `name1 ..` with more.
fn per_input(name: &str, m: usize) -> Vec<String> {
    if m == 1 {
        vec![name.to_string()]
    } else {
        (1..=m).map(|i| format!("{name}{i}")).collect()
    }
}

/// The largest magnitude of the first `m` components.
fn largest(v: DVec4, m: usize) -> f64 {
    (0..m).map(|i| v[i].abs()).fold(0.0, f64::max)
}

impl Continuous {
    fn record(&mut self, s: &DMat4, m: usize) {
        let sig = |x: &[f64]| *s * super::matrix::vec(x);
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
    /// Validates `config` and sets up the run at `k = 0`.
    pub fn new(config: &VssConfig) -> Result<Self, ConfigError> {
        let mut sim = Self::from_model(config.build()?);
        sim.config = Some(Box::new(config.clone()));
        Ok(sim)
    }

    /// The configuration it runs, when started from one.
    pub(super) fn config(&self) -> Option<&VssConfig> {
        self.config.as_deref()
    }

    pub(super) fn set_config(&mut self, config: VssConfig) {
        self.config = Some(Box::new(config));
    }

    /// The live parts of `m` (the law, the disturbance, the steps, the continuous runs' gain)
    /// from step k on; the state, the trace and the summary so far carry on.
    pub(super) fn take_live(&mut self, m: VssModel) {
        self.band = m.controller.reaching_band();
        self.summary.band_halfwidth_predicted = m.controller.predicted_band();
        self.controller = m.controller;
        self.disturbance_kind = m.disturbance_kind;
        self.disturbance = m.disturbance;
        self.steps = m.steps;
        if let (Some(c), Some((_, k))) = (self.continuous.as_mut(), m.continuous) {
            c.k = k;
        }
    }

    /// Sets up the run of a validated model at `k = 0`.
    pub fn from_model(model: VssModel) -> Self {
        let VssModel {
            period,
            steps,
            seed,
            plant,
            controller,
            x0,
            disturbance_kind,
            disturbance,
            continuous,
            continuous_left_out,
        } = model;
        let (n, m) = (plant.n, plant.m);
        let xs: Vec<String> = (1..=n).map(|i| format!("x{i}")).collect();
        let mut names: Vec<String> = vec!["k".into(), "t".into()];
        names.extend(xs.iter().cloned());
        for name in ["sigma", "u", "u_eq", "kotta_lo", "kotta_hi"] {
            names.extend(per_input(name, m));
        }
        names.push("band".into());
        let s = controller.surface.s;
        let continuous = continuous.and_then(|(substeps, k)| {
            let (a, b) = plant.continuous?;
            let mut cn: Vec<String> = vec!["t".into()];
            for run in ["eq", "sw"] {
                cn.extend(xs.iter().map(|x| format!("{run}_{x}")));
                cn.extend(per_input(&format!("{run}_sigma"), m));
            }
            let x: Vec<f64> = x0.to_array()[..n].to_vec();
            let mut c = Continuous {
                a,
                b,
                rk: Rk4::new(n),
                eq: x.clone(),
                sw: x,
                k,
                h: period / substeps as f64,
                substeps,
                t: 0.0,
                trace: Trace::new(cn),
            };
            c.record(&s, m);
            Some(c)
        });
        let band = controller.reaching_band();
        let sigma0 = controller.surface.sigma(x0);
        let matrix = |a: &DMat4, r: usize, c: usize| {
            Numbers::Rows(
                (0..r)
                    .map(|i| (0..c).map(|j| a.col(j)[i]).collect())
                    .collect(),
            )
        };
        let summary = VssSummary {
            outcome: Outcome::Running,
            inputs: m,
            sigma0: Numbers::of(sigma0, m),
            reaching_step: None,
            first_crossing_step: None,
            band_halfwidth_measured: None,
            band_halfwidth_predicted: controller.predicted_band(),
            u_chatter_amplitude: None,
            max_abs_u: 0.0,
            sigma_final: Numbers::of(sigma0, m),
            continuous_outcome: continuous.as_ref().map(|_| Outcome::Running),
            continuous_left_out,
            sigma_drift: continuous.as_ref().map(|_| 0.0),
            reaching_time_s: None,
            surface: if m == 1 {
                Numbers::Vector(s.row(0).to_array()[..n].to_vec())
            } else {
                matrix(&s, m, n)
            },
            sb: if m == 1 {
                Numbers::Scalar(controller.sb().col(0)[0])
            } else {
                matrix(&controller.sb(), m, m)
            },
            a_discrete: super::matrix::rows(&plant.a, n),
            b_discrete: if m == 1 {
                Numbers::Vector(plant.b.col(0).to_array()[..n].to_vec())
            } else {
                matrix(&plant.b, n, m)
            },
            steps: 0,
        };
        Self {
            period,
            steps,
            seed,
            disturbance_kind,
            diverged: None,
            plant,
            controller,
            disturbance,
            n,
            m,
            k: 0,
            x: x0,
            prev_u: [None, None],
            trace: Trace::new(names),
            continuous,
            summary,
            sigma0,
            crossed: [false; 4],
            reached: [false; 4],
            reached_continuous: [false; 4],
            band,
            config: None,
        }
    }

    /// Sampling period `T`, s.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// Number of discrete steps of the run.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Inputs `m`.
    pub fn inputs(&self) -> usize {
        self.m
    }

    /// How the run ended, or `Running`.
    pub fn outcome(&self) -> Outcome {
        match &self.diverged {
            Some(o) => o.clone(),
            None if self.k >= self.steps => Outcome::Completed,
            None => Outcome::Running,
        }
    }

    /// Time `k T`, s.
    pub fn time(&self) -> f64 {
        self.k as f64 * self.period
    }

    /// True after the last step.
    pub fn finished(&self) -> bool {
        self.k >= self.steps || self.diverged.is_some()
    }

    /// The discrete trace (one row per step `k`, the last row the final state).
    pub fn trace(&self) -> &Trace {
        &self.trace
    }

    /// The continuous trace, when the continuous runs are on.
    pub fn continuous_trace(&self) -> Option<&Trace> {
        self.continuous.as_ref().map(|c| &c.trace)
    }

    /// The controller.
    pub fn controller(&self) -> &VssController {
        &self.controller
    }

    fn disturbance(&self, k: usize) -> DVec4 {
        match self.disturbance_kind {
            VssDisturbanceKind::None => DVec4::ZERO,
            VssDisturbanceKind::Constant => self.disturbance,
            VssDisturbanceKind::Random => self.disturbance * uniform_pm1(self.seed, 7, k as u64),
        }
    }

    fn account(&mut self, k: usize, sigma: DVec4, u: Option<DVec4>) {
        let m = self.m;
        let s0 = self.sigma0;
        let size0 = largest(s0, m);
        let s = &mut self.summary;
        if k >= 1 && s.first_crossing_step.is_none() {
            for i in 0..m {
                self.crossed[i] |= sigma[i] * s0[i] <= 0.0;
            }
            if self.crossed[..m].iter().all(|c| *c) {
                s.first_crossing_step = Some(k);
            }
        }
        if s.reaching_step.is_none() {
            for i in 0..m {
                let inside = self.band.is_some_and(|b| sigma[i].abs() <= b);
                self.reached[i] |=
                    inside || sigma[i].abs() <= 1e-12 * size0 || sigma[i] * s0[i] < 0.0;
            }
            if self.reached[..m].iter().all(|r| *r) {
                s.reaching_step = Some(k);
            }
        } else {
            s.band_halfwidth_measured = Some(
                s.band_halfwidth_measured
                    .unwrap_or(0.0)
                    .max(largest(sigma, m)),
            );
        }
        if let Some(u) = u {
            s.max_abs_u = s.max_abs_u.max(largest(u, m));
            if let ([Some(p1), Some(p2)], Some(r)) = (self.prev_u, s.reaching_step) {
                if k > r + 2 {
                    let c = largest(u - p1 * 2.0 + p2, m) / 4.0;
                    s.u_chatter_amplitude = Some(s.u_chatter_amplitude.unwrap_or(0.0).max(c));
                }
            }
            self.prev_u = [Some(u), self.prev_u[0]];
        }
        s.sigma_final = Numbers::of(sigma, m);
    }

    fn record(&mut self, sigma: DVec4, u: DVec4, u_eq: DVec4, kotta: [DVec4; 2]) {
        let m = self.m;
        let mut row = vec![self.k as f64, self.time()];
        row.extend(&self.x.to_array()[..self.n]);
        for v in [sigma, u, u_eq, kotta[0], kotta[1]] {
            row.extend(&v.to_array()[..m]);
        }
        row.push(self.band.unwrap_or(f64::NAN));
        self.trace.push_row(row);
    }

    /// One discrete step (and the continuous runs over the same period).
    pub fn step(&mut self) {
        if self.finished() {
            return;
        }
        let k = self.k;
        let st = self.controller.step(self.x);
        self.account(k, st.sigma, Some(st.u));
        self.record(st.sigma, st.u, st.u_eq, st.kotta);
        self.x = self.plant.step(self.x, st.u) + self.disturbance(k);
        self.k += 1;
        let bad = |x: &[f64]| {
            x.iter()
                .position(|v| !(v.is_finite() && v.abs() <= DIVERGENCE_LIMIT))
        };
        if let Some(i) = bad(&self.x.to_array()[..self.n]) {
            self.diverge(format!("x{}", i + 1));
            return;
        }
        self.continuous_period(bad);
        if self.finished() {
            let sigma = self.controller.surface.sigma(self.x);
            self.account(self.k, sigma, None);
            let ueq = self.controller.equivalent(self.x);
            let kotta = self.controller.kotta(self.x);
            self.record(sigma, DVec4::splat(f64::NAN), ueq, kotta);
        }
    }

    /// The continuous runs over one sampling period; a failure ends them, never the discrete
    /// laws.
    fn continuous_period(&mut self, bad: impl Fn(&[f64]) -> Option<usize>) {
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
            let sig_eq = s * super::matrix::vec(&c.eq);
            let sig_sw = s * super::matrix::vec(&c.sw);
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

    /// Stops the run as diverged at `variable`, recording the state that left its range.
    fn diverge(&mut self, variable: String) {
        self.diverged = Some(Outcome::Diverged {
            at_s: self.time(),
            variable,
        });
        let sigma = self.controller.surface.sigma(self.x);
        let nan = DVec4::splat(f64::NAN);
        self.record(sigma, nan, nan, [nan; 2]);
    }

    /// Steps until time has grown by `seconds` (whole periods) or the run ends.
    pub fn advance(&mut self, seconds: f64) -> u64 {
        let n = (seconds.max(0.0) / self.period).round() as usize;
        let start = self.k;
        while self.k < start + n.max(1) && !self.finished() {
            self.step();
        }
        (self.k - start) as u64
    }

    /// Runs every step.
    pub fn run(&mut self) {
        while !self.finished() {
            self.step();
        }
    }

    /// The summary so far.
    pub fn summary(&self) -> VssSummary {
        let continuous_outcome = match &self.summary.continuous_outcome {
            Some(Outcome::Running) if self.k >= self.steps => Some(Outcome::Completed),
            Some(Outcome::Running) if self.finished() => Some(Outcome::StoppedAtLimit {
                at_s: self.time(),
                limit: "the discrete run's divergence".into(),
            }),
            other => other.clone(),
        };
        VssSummary {
            outcome: self.outcome(),
            steps: self.k,
            continuous_outcome,
            ..self.summary.clone()
        }
    }
}
