//! The discrete VSS simulation: the discrete law on (1) step by step, and alongside it the
//! continuous-time counterpart (6)-(7) integrated with RK4 under `u_eq(t)` alone and under
//! `u_eq(t) - k sgn(sigma)`.

use glam::{DMat4, DVec4};

use super::config::{VssConfig, VssDisturbanceKind, VssModel, DIVERGENCE_LIMIT};
use super::controller::VssController;
use super::plant::LinearPlant;
pub use super::summary::{Numbers, VssSummary};
use crate::error::ConfigError;
use crate::integrator::Rk4;
use crate::outcome::Outcome;
use crate::rng::uniform_pm1;
use crate::trace::Trace;

mod continuous;
use continuous::Continuous;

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

impl VssSim {
    /// Validates `config` and sets up the run at `k = 0`: [`Self::from_model`] of its model.
    pub fn new(config: &VssConfig) -> Result<Self, ConfigError> {
        Ok(Self::from_model(config.build()?))
    }

    /// Takes the live parts of `m` (the law, the disturbance, the steps, the continuous runs'
    /// gain), built from a configuration that differs from the running one at
    /// [`super::lab::LIVE`] paths alone, from step k on; the state, the trace and the summary
    /// so far carry on.
    pub fn retune(&mut self, m: VssModel) {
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
