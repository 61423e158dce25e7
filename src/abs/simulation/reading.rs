//! What a braking run shows: its time, state, trace, outcome, the ideal stop and the summary
//! metrics.

use super::{AbsSim, GLOBAL, PER_WHEEL};
use crate::abs::road::Road;
use crate::abs::summary::{AbsSummary, LOCK_SLIP};
use crate::abs::vehicle::Vehicle;
use crate::outcome::Outcome;
use crate::trace::Trace;

impl AbsSim {
    /// The longest the run can last, s (`t_max`).
    pub fn t_max(&self) -> f64 {
        self.run.t_max
    }

    /// Integration step, s.
    pub fn dt(&self) -> f64 {
        self.run.dt
    }

    /// The transport delay in use, in integration steps.
    pub fn delay_steps(&self) -> usize {
        self.run.delay_steps
    }

    /// How the run ended, or `Running`.
    pub fn outcome(&self) -> Outcome {
        if let Some(v) = &self.diverged {
            Outcome::Diverged {
                at_s: self.time(),
                variable: v.clone(),
            }
        } else if self.stopped {
            Outcome::Completed
        } else if self.finished {
            Outcome::StoppedAtLimit {
                at_s: self.time(),
                limit: "t_max".into(),
            }
        } else {
            Outcome::Running
        }
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.clock.unwrap_or(self.step as f64 * self.run.dt)
    }

    /// Position `x`, m, and speed `v`, m/s.
    pub fn position_speed(&self) -> (f64, f64) {
        (self.y[0], self.y[1])
    }

    /// True once the car stopped or `t_max` passed.
    pub fn finished(&self) -> bool {
        self.finished
    }

    /// The recorded trace.
    pub fn trace(&self) -> &Trace {
        &self.trace
    }

    /// The road.
    pub fn road(&self) -> &Road {
        &self.model.road
    }

    /// The vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        &self.model.vehicle
    }

    /// The name of state entry `i` (`x`, `v`, `front omega`, ...).
    pub(super) fn state_name(&self, i: usize) -> String {
        const WHEEL: [&str; PER_WHEEL] = ["omega", "pressure", "valve rate", "tire slip"];
        match i {
            0 => "x".into(),
            1 => "v".into(),
            _ => {
                let (w, k) = ((i - GLOBAL) / PER_WHEEL, (i - GLOBAL) % PER_WHEEL);
                let names = self.model.vehicle.wheel_names();
                format!("{} {}", names.get(w).copied().unwrap_or("wheel"), WHEEL[k])
            }
        }
    }

    /// The physical-limit distance to `stop_speed`: every wheel at the peak of the surface
    /// under it from the first instant, with the same drag, rolling resistance and grade as the
    /// run. The run's tire forces never exceed the peak friction of their loads, so no run
    /// stops shorter.
    pub fn ideal_distance(&self) -> f64 {
        let v = &self.model.vehicle;
        // The vehicle's deceleration with every wheel at mu is a + b v^2 (drag is quadratic).
        let decel = |mu: f64| {
            let a = v.forces([mu, mu], 0.0).decel;
            [a, (v.forces([mu, mu], 1.0).decel - a).max(0.0)]
        };
        self.model
            .road
            .ideal_distance(self.v0, self.run.stop_speed, decel)
    }

    /// The least distance any law can stop in, given the transport delay: no command acts
    /// before `T_d`, so for `T_d` the car slows by its drag, rolling resistance and grade
    /// alone (integrated exactly in `v^2` over the distance), and from there at best as in
    /// [`Self::ideal_distance`]. It depends on the plant alone, not on the law.
    pub fn dead_time_bound(&self) -> f64 {
        let v = &self.model.vehicle;
        let decel = |mu: f64| {
            let a = v.forces([mu, mu], 0.0).decel;
            [a, (v.forces([mu, mu], 1.0).decel - a).max(0.0)]
        };
        let delay = self.run.delay_steps as f64 * self.run.dt;
        // d(v^2)/dt = -2 v (a + b v^2) with no grip: RK4 in time over T_d, x' = v.
        let [a, b] = decel(0.0);
        let (mut x, mut s) = (0.0, self.v0);
        let n = 1000;
        let h = delay / n as f64;
        let f = |v: f64| -(a + b * v * v);
        for _ in 0..n {
            if s <= 0.0 {
                break;
            }
            let (k1, l1) = (f(s), s);
            let (k2, l2) = (f(s + 0.5 * h * k1), s + 0.5 * h * k1);
            let (k3, l3) = (f(s + 0.5 * h * k2), s + 0.5 * h * k2);
            let (k4, l4) = (f(s + h * k3), s + h * k3);
            s += h * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
            x += h * (l1 + 2.0 * l2 + 2.0 * l3 + l4) / 6.0;
        }
        if s <= self.run.stop_speed {
            return x;
        }
        self.model
            .road
            .ideal_distance_from(x, s, self.run.stop_speed, decel)
    }

    /// The Burckhardt curve each wheel's identification has fitted so far (None for a law
    /// that does not fit).
    pub fn fitted_curves(&self) -> Vec<Option<crate::abs::curve_fit::FittedCurve>> {
        self.controllers.iter().map(|c| c.fitted()).collect()
    }

    /// The summary metrics so far.
    pub fn summary(&self) -> AbsSummary {
        let names = self.model.vehicle.wheel_names();
        let wheels: Vec<_> = self
            .metrics
            .iter()
            .zip(names)
            .zip(&self.controllers)
            .zip(&self.holds)
            .map(|(((m, n), c), h)| {
                let mut s = m.summary(n);
                s.hold_since_s = h.as_ref().and_then(|h| h.since());
                s.identified_surface = c.identified().map(str::to_string);
                s.final_target_slip = c.target_slip();
                let fitted = c.fitted();
                s.fitted_curve = fitted.map(|f| f.coefficients);
                s.fitted_optimum_slip = fitted.map(|f| f.optimum_slip);
                s.fit_steers = c.fit_steers();
                s
            })
            .collect();
        let ideal = self.ideal_distance();
        let bound = self.dead_time_bound();
        let n = wheels.len() as f64;
        let stopped = self.stopped.then_some(self.y[0]);
        AbsSummary {
            outcome: self.outcome(),
            stopped: self.stopped,
            distance_m: self.y[0],
            stopping_distance_m: stopped,
            stopping_time_s: self.stopped.then(|| self.time()),
            ideal_distance_m: ideal,
            ratio_to_ideal: stopped.map(|d| d / ideal),
            dead_time_bound_m: bound,
            dead_time_bound_ratio: bound / ideal,
            delay_steps: self.run.delay_steps,
            estimated_speed_max_error: self.max_speed_error,
            lock_slip: LOCK_SLIP,
            mean_mu_utilisation: wheels
                .iter()
                .map(|w| w.mean_mu_utilisation)
                .sum::<Option<f64>>()
                .map(|s| s / n),
            lock_time_s: wheels.iter().filter_map(|w| w.lock_time_s).reduce(f64::max),
            abs_cycles: wheels.iter().map(|w| w.abs_cycles).max().unwrap_or(0),
            abs_frequency_hz: wheels
                .iter()
                .map(|w| w.abs_frequency_hz)
                .reduce(|a, b| Some(a?.max(b?)))
                .flatten(),
            max_slip_overshoot: wheels
                .iter()
                .map(|w| w.max_slip_overshoot)
                .fold(0.0, f64::max),
            steps: self.step,
            rejected_steps: self.adaptive.as_ref().map_or(0, |a| a.stats().rejected),
            smallest_step_s: match &self.adaptive {
                Some(a) => Some(a.stats().smallest).filter(|h| h.is_finite()),
                None => (self.step > 0).then_some(self.run.dt),
            },
            wheels,
        }
    }
}
