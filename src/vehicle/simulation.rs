//! The vehicle lab's simulation: the shown run, stepped and recorded, its summary measures
//! kept as it goes, then (for the sine with dwell's series) the series' other runs, one per
//! step, into the FMVSS table.

use super::body::ix;
use super::config::VehicleModel;
use super::fmvss::{SwdMeter, SwdRun};
use super::run::Run;
use super::series::{handwheel_deg, meter, run_one, status};
use super::split_mu::{run_row, SplitMuRow};
use super::summary::{steady, VehicleSummary};
use super::trace::{row, COLUMNS};
use crate::outcome::Outcome;
use crate::trace::Trace;

/// A run of the vehicle lab.
#[derive(Clone, Debug)]
pub struct VehicleSim {
    model: VehicleModel,
    run: Run,
    trace: Trace,
    meter: Option<SwdMeter>,
    shown: Option<SwdRun>,
    series: Vec<SwdRun>,
    pending: usize,
    split_rows: Vec<SplitMuRow>,
    max_abs_r: f64,
    max_deviation: f64,
    lane_excursion: f64,
    braking_distance: f64,
    psi0: f64,
}

impl VehicleSim {
    /// The run of a validated model at `t = 0`.
    pub fn from_model(model: VehicleModel) -> Self {
        let (amp, left) = match &model.swd {
            Some(p) => (p.shown_deg, model.manoeuvre.left_first),
            None => (0.0, true),
        };
        let run = Run::new(&model, amp, None);
        let mut trace = Trace::new(COLUMNS.iter().map(|s| s.to_string()).collect());
        trace.reserve((model.steps / model.record_every as u64 + 2) as usize);
        let meter = meter(&model, amp, left);
        Self {
            psi0: run.s[ix::PSI],
            model,
            run,
            trace,
            meter,
            shown: None,
            series: Vec::new(),
            pending: 0,
            split_rows: Vec::new(),
            max_abs_r: 0.0,
            max_deviation: 0.0,
            lane_excursion: 0.0,
            braking_distance: 0.0,
        }
    }

    /// The model the run was built from.
    pub fn model(&self) -> &VehicleModel {
        &self.model
    }

    /// The trace of the shown run.
    pub fn trace(&self) -> &Trace {
        &self.trace
    }

    /// Time of the shown run, s.
    pub fn time(&self) -> f64 {
        self.run.t
    }

    /// The shown run's longest length, s.
    pub fn t_end(&self) -> f64 {
        self.model.steps as f64 * self.model.dt
    }

    /// The step, s.
    pub fn dt(&self) -> f64 {
        self.model.dt
    }

    /// The shown run's state.
    pub fn run(&self) -> &Run {
        &self.run
    }

    /// True once the shown run and every run of the series have ended.
    pub fn finished(&self) -> bool {
        self.run.finished() && self.series_left() == 0
    }

    /// The runs still to make after the shown one: the sine with dwell's series, or the
    /// split-friction table's rows.
    fn series_left(&self) -> usize {
        self.model
            .swd
            .as_ref()
            .map_or(0, |p| p.others.len() - self.pending)
            + (self.model.split_mu.len() - self.split_rows.len())
    }

    /// How the shown run ended, or `Running` (also while the series goes on).
    pub fn outcome(&self) -> Outcome {
        if self.finished() {
            self.run.outcome.clone()
        } else {
            Outcome::Running
        }
    }

    /// One step of the shown run, or one whole run of the series after it.
    pub fn step(&mut self) {
        if !self.run.finished() {
            self.step_shown();
            return;
        }
        if let Some(plan) = &self.model.swd {
            if let Some(&(amp, left)) = plan.others.get(self.pending) {
                if let Some(r) = run_one(&self.model, amp, left) {
                    self.series.push(r);
                }
                self.pending += 1;
            }
        }
        if let Some(v) = self.model.split_mu.get(self.split_rows.len()) {
            self.split_rows.push(run_row(v));
        }
    }

    fn step_shown(&mut self) {
        let (before, t0, k0) = (self.run.s, self.run.t, self.run.k);
        let v0 = before[ix::VX].hypot(before[ix::VY]);
        self.run.step(&self.model.body);
        if self.run.k == k0 {
            // Stopped before the step (diverged, past the stability limit): the last row is
            // the state it stopped at.
            self.trace.push_row(row(
                t0,
                &before,
                &self.run.out,
                self.run.command.steering_wheel,
                self.run.command.pedal,
                &self.run.esc_out,
            ));
            self.finish_shown();
            return;
        }
        if k0 % self.model.record_every as u64 == 0 {
            // The row holds the state at the step's start with that step's commands and forces.
            let c = self.run.command;
            self.trace.push_row(row(
                t0,
                &before,
                &self.run.out,
                c.steering_wheel,
                c.pedal,
                &self.run.esc_out,
            ));
        }
        if self.run.finished() {
            let c = self.run.command;
            let (_, out) = self.model.body.derivative(&self.run.s, &self.run.inputs);
            self.trace.push_row(row(
                self.run.t,
                &self.run.s,
                &out,
                c.steering_wheel,
                c.pedal,
                &self.run.esc_out,
            ));
        }
        let s = self.run.s;
        self.max_abs_r = self.max_abs_r.max(s[ix::R].abs());
        if let Some(y) = self.model.path.y_at(s[ix::X]) {
            self.max_deviation = self.max_deviation.max((s[ix::Y] - y).abs());
        }
        if let Some(l) = self.model.lanes() {
            let c = &self.model.body.car;
            let (sp, cp) = libm::sincos(s[ix::PSI]);
            for (dx, dy) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                let (bx, by) = (dx * c.length / 2.0, dy * c.width / 2.0);
                let (gx, gy) = (s[ix::X] + bx * cp - by * sp, s[ix::Y] + bx * sp + by * cp);
                self.lane_excursion = self.lane_excursion.max(l.outside(gx, gy));
            }
        }
        if let Some(b) = self.model.manoeuvre.brake_start() {
            if self.run.t > b {
                let v1 = s[ix::VX].hypot(s[ix::VY]);
                self.braking_distance += 0.5 * (v0 + v1) * self.model.dt;
            }
        }
        if let Some(m) = &mut self.meter {
            m.feed(
                self.run.t,
                handwheel_deg(&self.model, &self.run),
                s[ix::R],
                s[ix::Y],
            );
        }
        if self.run.finished() {
            self.finish_shown();
        }
    }

    fn finish_shown(&mut self) {
        if let Some(m) = &self.meter {
            self.shown = Some(m.result(status(&self.run.outcome)));
        }
    }

    /// Steps until simulated time has grown by `seconds` or the shown run ends (the series'
    /// runs after it: one each call); returns the steps.
    pub fn advance(&mut self, seconds: f64) -> u64 {
        if self.run.finished() {
            if self.finished() {
                return 0;
            }
            self.step();
            return 1;
        }
        let until = self.run.t + seconds;
        let mut n = 0;
        while !self.run.finished() && self.run.t < until - 1e-12 {
            self.step();
            n += 1;
        }
        n
    }

    /// The summary so far.
    pub fn summary(&self) -> VehicleSummary {
        let stopped = self.run.stopped;
        let outcome = self.outcome();
        let s = &self.run.s;
        let ended_by_time = matches!(self.run.outcome, Outcome::Completed) && !stopped;
        let st = if ended_by_time {
            steady(&self.trace)
        } else {
            None
        };
        let mut runs = self.series.clone();
        if let Some(r) = &self.shown {
            runs.push(r.clone());
        }
        let order = crate::order::ranking_by(runs.len(), &|a, b| {
            let (a, b) = (&runs[a], &runs[b]);
            a.amplitude_deg
                .total_cmp(&b.amplitude_deg)
                .then(b.direction.cmp(a.direction))
        });
        let runs: Vec<_> = order.into_iter().map(|i| runs[i].clone()).collect();
        VehicleSummary {
            outcome,
            manoeuvre: self.model.manoeuvre.kind(),
            steps: self.run.k,
            dt: self.model.dt,
            integrator: "rk4",
            substeps_max_used: self.run.substeps_used,
            steady_yaw_rate: st.map(|x| x.0),
            steady_sideslip: st.map(|x| x.1),
            steady_lateral_accel: st.map(|x| x.2),
            max_abs_yaw_rate: Some(self.max_abs_r),
            stopping_distance_m: (stopped && self.model.manoeuvre.brake_start().is_some())
                .then_some(self.braking_distance),
            heading_change_deg: Some((s[ix::PSI] - self.psi0).to_degrees()),
            lateral_deviation_m: (!matches!(self.model.path, super::driver::Path::None))
                .then_some(self.max_deviation),
            lane_excursion_m: self.model.lanes().map(|_| self.lane_excursion),
            stopped_at_s: stopped.then_some(self.run.t),
            final_speed_kmh: s[ix::VX].hypot(s[ix::VY]) * 3.6,
            fmvss: self.model.swd.as_ref().map(|p| super::summary::FmvssTable {
                a_deg: p.a_deg,
                a_measured: p.a_measured,
                shown_amplitude_deg: p.shown_deg,
                pass: if runs.is_empty() || runs.len() < p.others.len() + 1 {
                    None
                } else {
                    Some(runs.iter().all(|r| r.pass == Some(true)))
                },
                failed_runs: runs.iter().filter(|r| r.pass == Some(false)).count(),
                worst_yaw_ratio_1_0s: runs
                    .iter()
                    .filter_map(|r| r.yaw_ratio_1_0s)
                    .reduce(f64::max),
                runs,
            }),
            split_mu_table: (!self.model.split_mu.is_empty()).then(|| self.split_rows.clone()),
            abs: self.model.abs.is_some(),
            max_abs_sideslip_estimation_error: self
                .model
                .esc
                .as_ref()
                .map(|_| self.run.esc_stats.max_abs_sideslip_error),
            esc: self.model.esc.as_ref().map(|e| {
                let st = &self.run.esc_stats;
                let adaptive = e.kind().approximator().is_some();
                super::summary::EscSummary {
                    law: e.kind(),
                    units_final: self.run.esc_units(),
                    sideslip_source: e.sideslip_source(),
                    sideslip_model_lost_s: self.run.esc_sideslip_lost_s(),
                    max_abs_yaw_error: st.max_abs_yaw_error,
                    max_abs_sigma: st.max_abs_sigma,
                    bound_final: self.run.esc_out.bound,
                    bound_violations: adaptive.then_some(st.bound_violations),
                    saturated_s: st.saturated_s,
                    brake_bar_s: st.brake_bar_s,
                    idle_s: st.idle_s,
                    bound_checked: adaptive.then_some(st.bound_checked),
                    g_hat_final: adaptive.then_some(self.run.esc_out.g_hat),
                    g_hat_range: st.g_hat_range,
                    g_nominal: 1.0 / self.model.body.car.yaw_inertia,
                }
            }),
        }
    }
}
