//! The discrete VSS simulation: the discrete law on (1) step by step, and alongside it the
//! continuous-time counterpart (6)-(7) integrated with RK4 under `u_eq(t)` alone and under
//! `u_eq(t) - k sgn(sigma)`.

use glam::DVec4;
use serde::Serialize;

use super::config::{VssConfig, VssDisturbanceKind, VssModel, DIVERGENCE_LIMIT};
use super::controller::VssController;
use super::plant::LinearPlant;
use crate::error::ConfigError;
use crate::integrator::Rk4;
use crate::outcome::Outcome;
use crate::rng::uniform_pm1;
use crate::trace::Trace;

/// Summary metrics of a run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct VssSummary {
    /// How the run ended (or `running`).
    pub outcome: Outcome,
    /// `sigma_0`.
    pub sigma0: f64,
    /// First `k` with `|sigma_k|` inside the band (Gao's, or the boundary layer of the
    /// saturation law), zero to round-off (1e-12 `|sigma_0|`), or of the other sign than
    /// `sigma_0`; null if never.
    pub reaching_step: Option<usize>,
    /// First `k >= 1` with `sigma_k sigma_0 <= 0`; null if never.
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
    /// Largest `|u_k|` over every step `k = 0 .. N - 1`.
    pub max_abs_u: f64,
    /// `sigma` at the last step.
    pub sigma_final: f64,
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
    /// Continuous `u_eq(t) - k sgn(sigma)`: the first time `sigma` reaches zero (crosses it,
    /// or comes within `2 k |S B_c| h` of it, the resolution of RK4 on a relay with step `h`);
    /// null when not run or never.
    pub reaching_time_s: Option<f64>,
    /// The surface `S` in use.
    pub surface: Vec<f64>,
    /// `S B` of the discrete plant.
    pub sb: f64,
    /// The discrete `A` and `B` in use.
    pub a_discrete: Vec<Vec<f64>>,
    /// The discrete `B`.
    pub b_discrete: Vec<f64>,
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
    k: usize,
    x: DVec4,
    prev_u: [Option<f64>; 2],
    trace: Trace,
    continuous: Option<Continuous>,
    summary: VssSummary,
    band: Option<f64>,
    /// The configuration it runs, when started from one (a live change compares with it).
    config: Option<Box<VssConfig>>,
}

/// The two continuous runs.
#[derive(Clone, Debug)]
struct Continuous {
    a: glam::DMat4,
    b: DVec4,
    rk: Rk4,
    eq: Vec<f64>,
    sw: Vec<f64>,
    k: f64,
    h: f64,
    substeps: usize,
    t: f64,
    trace: Trace,
}

/// `S A` (as a row) and `S B` of the continuous plant: the gains of `u_eq` (7), formed once
/// a period rather than in every stage.
fn surface_gains(a: &glam::DMat4, b: DVec4, s: DVec4) -> (DVec4, f64) {
    let sa = DVec4::new(
        s.dot(a.x_axis),
        s.dot(a.y_axis),
        s.dot(a.z_axis),
        s.dot(a.w_axis),
    );
    (sa, s.dot(b))
}

/// The right-hand side of (6) under `u_eq(t) = -(S A x) / (S B)` (7), with `- k sgn(sigma)`
/// when `k > 0`; `(sa, sb)` from [`surface_gains`].
fn continuous_rhs(
    a: &glam::DMat4,
    b: DVec4,
    s: DVec4,
    (sa, sb): (DVec4, f64),
    k: f64,
    x: &[f64],
    dx: &mut [f64],
) {
    let xv = super::matrix::vec(x);
    let sigma = s.dot(xv);
    let mut u = -sa.dot(xv) / sb;
    if k > 0.0 && sigma != 0.0 {
        u -= k * sigma.signum();
    }
    let d = *a * xv + b * u;
    for (i, v) in dx.iter_mut().enumerate() {
        *v = d[i];
    }
}

impl Continuous {
    fn record(&mut self, s: DVec4) {
        let sig = |x: &[f64]| s.dot(super::matrix::vec(x));
        let (sig_eq, sig_sw) = (sig(&self.eq), sig(&self.sw));
        let row = std::iter::once(self.t)
            .chain(self.eq.iter().copied())
            .chain(std::iter::once(sig_eq))
            .chain(self.sw.iter().copied())
            .chain(std::iter::once(sig_sw));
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
    pub fn from_model(m: VssModel) -> Self {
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
        } = m;
        let n = plant.n;
        let xs: Vec<String> = (1..=n).map(|i| format!("x{i}")).collect();
        let mut names: Vec<String> = vec!["k".into(), "t".into()];
        names.extend(xs.iter().cloned());
        names.extend(["sigma", "u", "u_eq", "kotta_lo", "kotta_hi", "band"].map(String::from));
        let continuous = continuous.and_then(|(substeps, k)| {
            let (a, b) = plant.continuous?;
            let mut cn: Vec<String> = vec!["t".into()];
            for run in ["eq", "sw"] {
                cn.extend(xs.iter().map(|x| format!("{run}_{x}")));
                cn.push(format!("{run}_sigma"));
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
            c.record(controller.surface.s);
            Some(c)
        });
        let band = controller.reaching_band();
        let summary = VssSummary {
            outcome: Outcome::Running,
            sigma0: controller.surface.sigma(x0),
            reaching_step: None,
            first_crossing_step: None,
            band_halfwidth_measured: None,
            band_halfwidth_predicted: controller.predicted_band(),
            u_chatter_amplitude: None,
            max_abs_u: 0.0,
            sigma_final: controller.surface.sigma(x0),
            continuous_outcome: continuous.as_ref().map(|_| Outcome::Running),
            continuous_left_out,
            sigma_drift: continuous.as_ref().map(|_| 0.0),
            reaching_time_s: None,
            surface: controller.surface.s.to_array()[..n].to_vec(),
            sb: controller.sb(),
            a_discrete: super::matrix::rows(&plant.a, n),
            b_discrete: plant.b.to_array()[..n].to_vec(),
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
            k: 0,
            x: x0,
            prev_u: [None, None],
            trace: Trace::new(names),
            continuous,
            summary,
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

    fn account(&mut self, k: usize, sigma: f64, u: Option<f64>) {
        let s = &mut self.summary;
        let s0 = s.sigma0;
        if k >= 1 && s.first_crossing_step.is_none() && sigma * s0 <= 0.0 {
            s.first_crossing_step = Some(k);
        }
        let reached = s.reaching_step.is_some();
        if !reached {
            let inside = self.band.is_some_and(|b| sigma.abs() <= b);
            if inside || sigma.abs() <= 1e-12 * s0.abs() || sigma * s0 < 0.0 {
                s.reaching_step = Some(k);
            }
        } else {
            s.band_halfwidth_measured =
                Some(s.band_halfwidth_measured.unwrap_or(0.0).max(sigma.abs()));
        }
        if let Some(u) = u {
            s.max_abs_u = s.max_abs_u.max(u.abs());
            if let ([Some(p1), Some(p2)], Some(r)) = (self.prev_u, s.reaching_step) {
                if k > r + 2 {
                    let c = (u - 2.0 * p1 + p2).abs() / 4.0;
                    s.u_chatter_amplitude = Some(s.u_chatter_amplitude.unwrap_or(0.0).max(c));
                }
            }
            self.prev_u = [Some(u), self.prev_u[0]];
        }
        s.sigma_final = sigma;
    }

    fn record(&mut self, sigma: f64, u: f64, u_eq: f64, kotta: [f64; 2]) {
        let mut row = vec![self.k as f64, self.time()];
        row.extend(&self.x.to_array()[..self.n]);
        row.extend([
            sigma,
            u,
            u_eq,
            kotta[0],
            kotta[1],
            self.band.unwrap_or(f64::NAN),
        ]);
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
        let mut failure = None;
        let companion_on = matches!(self.summary.continuous_outcome, Some(Outcome::Running));
        if let (Some(c), true) = (self.continuous.as_mut(), companion_on) {
            let s = self.controller.surface.s;
            let s0 = self.summary.sigma0;
            let gains = surface_gains(&c.a, c.b, s);
            for _ in 0..c.substeps {
                let (a, b, k) = (c.a, c.b, c.k);
                c.rk.step(c.t, c.h, &mut c.eq, |_, _, x, dx| {
                    continuous_rhs(&a, b, s, gains, 0.0, x, dx)
                });
                c.rk.step(c.t, c.h, &mut c.sw, |_, _, x, dx| {
                    continuous_rhs(&a, b, s, gains, k, x, dx)
                });
                c.t += c.h;
                failure = bad(&c.eq)
                    .map(|i| format!("continuous u_eq run x{}", i + 1))
                    .or_else(|| bad(&c.sw).map(|i| format!("continuous switching run x{}", i + 1)));
                if failure.is_some() {
                    c.record(s);
                    break;
                }
                let sig_eq = s.dot(super::matrix::vec(&c.eq));
                let sig_sw = s.dot(super::matrix::vec(&c.sw));
                let drift = &mut self.summary.sigma_drift;
                *drift = Some(drift.unwrap_or(0.0).max((sig_eq - s0).abs()));
                // RK4 on a relay settles within a few k |S B_c| h of zero without crossing it:
                // that is zero to the integrator's resolution.
                let resolution = 2.0 * c.k * s.dot(c.b).abs() * c.h;
                if self.summary.reaching_time_s.is_none()
                    && (sig_sw * s0 <= 0.0 || sig_sw.abs() <= resolution.max(1e-9 * s0.abs()))
                {
                    self.summary.reaching_time_s = Some(c.t);
                }
                c.record(s);
            }
        }
        // A failure of the companion ends the companion, never the discrete laws.
        if let (Some(variable), Some(c)) = (failure, self.continuous.as_ref()) {
            self.summary.continuous_outcome = Some(Outcome::Diverged {
                at_s: c.t,
                variable,
            });
        }
        if self.finished() {
            let sigma = self.controller.surface.sigma(self.x);
            self.account(self.k, sigma, None);
            let ueq = self.controller.equivalent(self.x);
            let kotta = self.controller.kotta(self.x);
            self.record(sigma, f64::NAN, ueq, kotta);
        }
    }

    /// Stops the run as diverged at `variable`, recording the state that left its range.
    fn diverge(&mut self, variable: String) {
        self.diverged = Some(Outcome::Diverged {
            at_s: self.time(),
            variable,
        });
        let sigma = self.controller.surface.sigma(self.x);
        self.record(sigma, f64::NAN, f64::NAN, [f64::NAN; 2]);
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
