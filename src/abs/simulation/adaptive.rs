//! The error-controlled path of a braking run (issue 14): Dormand-Prince 5(4) steps between
//! the model's breakpoints, as in the tracking lab (`docs/integration.md`).
//!
//! The breakpoints: a controller sample (every `controller_period`), a command arriving at
//! the brake `T_d` after its sample (the delay line as a queue of timed commands), a road
//! segment's start under the car and the stop itself, the last two located inside the step
//! that crosses them by bisection on the continuous extension (the step is then cut there). A
//! state clamped back into its physical range after a step (a wheel that locks, a pressure at
//! zero) starts a fresh first stage. The tone wheels, the trace rows and the metrics read the
//! state at the fixed step's instants inside each step, from the continuous extension, so the
//! sensed signals and the summary do not depend on where the steps fell.

use std::collections::VecDeque;

use super::{
    model::{Eval, WheelMode},
    AbsSim, GLOBAL, PER_WHEEL,
};
use crate::abs::brake::Command;
use crate::integrator::dormand_prince::Failure;
use crate::integrator::{DormandPrince, Tolerances};

/// The state of the error-controlled integration.
#[derive(Clone, Debug)]
pub(super) struct Adaptive {
    dp: DormandPrince,
    /// The time, s.
    pub(super) t: f64,
    /// The end of the smooth segment being integrated, s.
    seg_end: f64,
    /// The next controller sample, by number.
    next_sample: u64,
    /// The fixed step's instants inside the steps (tone wheels, rows, metrics), by number,
    /// and each wheel's speed at the last one.
    next_tick: u64,
    omega_tick: Vec<Option<f64>>,
    /// Per wheel, the commands in flight and the time each reaches the brake.
    in_flight: Vec<VecDeque<(f64, Command)>>,
    /// Per wheel unit (at most two, as the model's), its limits over the next step.
    modes: [WheelMode; 2],
    /// Scratch states from the continuous extension.
    y_a: Vec<f64>,
    y_b: Vec<f64>,
    dy: Vec<f64>,
}

/// The largest bisection count for an event inside a step (the step's length over 2^60).
const BISECTIONS: usize = 60;

impl Adaptive {
    /// The integration of a state of `len` components from `t = 0`, first trying a step of
    /// `dt`, never longer than a controller period.
    pub(super) fn new(len: usize, wheels: usize, tol: Tolerances, dt: f64, period: f64) -> Self {
        Self {
            dp: DormandPrince::new(len, tol, dt, period),
            t: 0.0,
            seg_end: 0.0,
            next_sample: 0,
            next_tick: 0,
            omega_tick: vec![None; wheels],
            in_flight: vec![VecDeque::new(); wheels],
            modes: [WheelMode::default(); 2],
            y_a: vec![0.0; len],
            y_b: vec![0.0; len],
            dy: vec![0.0; len],
        }
    }

    /// A fresh first stage for the next step (the state was changed between steps).
    pub(super) fn restart(&mut self) {
        self.dp.restart();
    }

    /// The statistics of the integration so far.
    pub(super) fn stats(&self) -> crate::integrator::dormand_prince::Stats {
        self.dp.stats()
    }
}

impl AbsSim {
    /// At a breakpoint: the controller's sample when one is due (its commands join the queue,
    /// to arrive `T_d` later), the commands that arrive now, and where the segment ends.
    fn begin_segment(&mut self, a: &mut Adaptive) {
        let t = a.t;
        let period = self.run.controller_period;
        // The instants as whole numbers of dt, so that a command's arrival and a later sample
        // due at the same instant are the same number.
        let (dt, hold, delay) = (self.run.dt, self.hold_steps, self.run.delay_steps as u64);
        let at = |steps: u64| steps as f64 * dt;
        let due = at(a.next_sample * hold);
        if t >= due - 1e-9 * period {
            self.sample_controllers(t);
            for (q, &c) in a.in_flight.iter_mut().zip(&self.current) {
                q.push_back((at(a.next_sample * hold + delay), c));
            }
            a.next_sample += 1;
        }
        let mut end = at(a.next_sample * hold).min(self.run.t_max);
        for (q, applied) in a.in_flight.iter_mut().zip(self.applied.iter_mut()) {
            while let Some(&(at, c)) = q.front() {
                if at <= t + 1e-9 * period {
                    *applied = c;
                    q.pop_front();
                } else {
                    end = end.min(at);
                    break;
                }
            }
        }
        a.seg_end = end;
        a.dp.restart();
    }

    /// The right-hand side at `(t, y)` under the commands at the brakes.
    fn eval_at(&self, t: f64, y: &[f64], dy: &mut [f64], modes: &[WheelMode]) -> Eval {
        let upper = self.run.driver.pressure_at(t);
        self.model
            .eval_modes(y, dy, &self.applied, upper, Some(modes))
    }

    /// One accepted error-controlled step (with a new segment first when one is due).
    pub(super) fn step_adaptive(&mut self) {
        let Some(mut a) = self.adaptive.take() else {
            return;
        };
        if a.t >= a.seg_end {
            self.begin_segment(&mut a);
        }
        let t0 = a.t;
        let seg_end = a.seg_end;
        let segment0 = self.model.road.index_at(self.y[0]);
        let result = {
            let (model, applied, driver) = (&self.model, &self.applied, &self.run.driver);
            let modes = &a.modes;
            let mut f = |t: f64, y: &[f64], dy: &mut [f64]| -> Result<(), ()> {
                model.eval_modes(y, dy, applied, driver.pressure_at(t), Some(modes));
                Ok(())
            };
            a.dp.step(&mut a.t, &mut self.y, seg_end, &mut f)
        };
        if let Err(Failure::StepTooSmall { .. } | Failure::Rhs(())) = result {
            self.adaptive = Some(a);
            self.finished = true;
            self.diverged = Some("step (below the smallest the tolerances allow)".into());
            return;
        }
        // A road segment's start, the stop, a rolling wheel reaching zero or a free pressure
        // reaching a limit inside the step: cut the step there.
        let modes = a.modes;
        let crossed = |sim: &Self, t: f64, y: &[f64]| {
            let upper = sim.run.driver.pressure_at(t);
            sim.model.road.index_at(y[0]) != segment0
                || y[1] < sim.run.stop_speed
                || modes[..sim.model.wheels].iter().enumerate().any(|(w, m)| {
                    let base = GLOBAL + PER_WHEEL * w;
                    (!m.locked && y[base] <= 0.0)
                        || (!m.floor && y[base + 1] < 0.0)
                        || (!m.ceiling && y[base + 1] > upper)
                })
        };
        if crossed(self, a.t, &self.y) {
            let (mut lo, mut hi) = (t0, a.t);
            let mut y_hi = std::mem::take(&mut a.y_b);
            y_hi.copy_from_slice(&self.y);
            for _ in 0..BISECTIONS {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                let mut y_mid = std::mem::take(&mut a.y_a);
                a.dp.dense(mid, &mut y_mid);
                if crossed(self, mid, &y_mid) {
                    hi = mid;
                    y_hi.copy_from_slice(&y_mid);
                } else {
                    lo = mid;
                }
                a.y_a = y_mid;
            }
            self.y.copy_from_slice(&y_hi);
            a.y_b = y_hi;
            a.t = hi;
            a.dp.restart();
        }
        // The wheels' modes for the next step: one at zero locks, one turning again rolls; a
        // pressure at a limit stays there until its rate leaves it.
        let upper = self.run.driver.pressure_at(a.t);
        for (w, m) in a.modes.iter_mut().enumerate().take(self.model.wheels) {
            let base = GLOBAL + PER_WHEEL * w;
            let was = *m;
            m.locked = self.y[base] <= 0.0;
            m.floor = self.y[base + 1] <= 0.0;
            m.ceiling = self.y[base + 1] >= upper;
            if *m != was {
                a.dp.restart();
            }
        }
        let t1 = a.t;
        self.clock = Some(t1);
        self.tick_through(&mut a, t1);
        self.step += 1;
        self.adaptive = Some(a);
        self.after_step();
    }

    /// The fixed step's instants `k dt` in `(t0, t1]` (and `0` on the first step), from the
    /// continuous extension: the tone wheels advance from one to the next, and every
    /// `record_every`-th is a trace row and feeds the metrics (over the rows' interval). The
    /// state and the last evaluation are left at `t1`.
    fn tick_through(&mut self, a: &mut Adaptive, t1: f64) {
        let dt = self.run.dt;
        let every = self.run.record_every;
        let mut y1 = std::mem::take(&mut a.y_b);
        y1.copy_from_slice(&self.y);
        let mut y_k = std::mem::take(&mut a.y_a);
        let sensed = self.sensors.is_some();
        loop {
            if !sensed {
                // Without tone wheels only the rows read the instants.
                a.next_tick = a.next_tick.div_ceil(every) * every;
            }
            let tick = a.next_tick as f64 * dt;
            if tick > t1 * (1.0 + 1e-12) {
                break;
            }
            // A row reads the whole state; the tone wheels between rows read the wheel speeds.
            let row = a.next_tick % every == 0;
            let wheels = (0..self.model.wheels).map(|w| GLOBAL + PER_WHEEL * w);
            let inside = if row {
                a.dp.dense(tick, &mut y_k)
            } else {
                a.dp.dense_of(tick, wheels, &mut y_k)
            };
            if !inside {
                y_k.copy_from_slice(&y1);
            }
            for w in 0..self.model.wheels {
                let o = y_k[GLOBAL + PER_WHEEL * w].clamp(0.0, self.model.omega_max);
                if let (Some(s), Some(prev)) = (&mut self.sensors, a.omega_tick[w]) {
                    s.advance(w, tick - dt, dt, prev, o);
                }
                a.omega_tick[w] = Some(o);
            }
            if row {
                self.y.copy_from_slice(&y_k);
                self.last = self.eval_at(tick, &y_k, &mut a.dy, &a.modes);
                self.metrics_over(every as f64 * dt);
                self.record_at(tick);
            }
            a.next_tick += 1;
        }
        self.y.copy_from_slice(&y1);
        self.last = self.eval_at(t1, &y1, &mut a.dy, &a.modes);
        a.y_a = y_k;
        a.y_b = y1;
    }
}
