//! The ABS-lab simulation: fixed-step RK4 over the vehicle, the wheels, the brake hydraulics
//! and the tire slip, with the controllers sampled at their own period and their commands
//! passed through the transport delay. Deterministic for a given configuration.

use super::anticipating_start::AnticipatingStart;
use super::brake::{Command, DelayLine};
use super::config::{AbsConfig, AbsModel, Driver};
use super::controller::{AbsController, Measurement};
use super::low_speed_hold::LowSpeedHold;
use super::predictor::Predictor;
use super::sensors::Sensors;
use super::summary::WheelMetrics;
use crate::error::ConfigError;
use crate::integrator::Rk4;
use crate::trace::Trace;

/// Speed below which slip (8) divides by this instead, m/s: no division by zero as `v -> 0`.
pub const SLIP_SPEED_FLOOR: f64 = 0.01;

/// Slip (8), `lambda = (v - omega R) / v`, computed safely: the denominator is the larger of
/// `v`, `omega R` and [`SLIP_SPEED_FLOOR`], and the result is clamped to `[0, 1]` (braking).
///
/// ```
/// use smclab::abs::simulation::slip;
/// // 20 m/s over the road, the wheel's rim at 60 rad/s x 0.3 m = 18 m/s: slip 0.1.
/// assert!((slip(20.0, 60.0, 0.3) - 0.1).abs() < 1e-15);
/// assert_eq!(slip(20.0, 0.0, 0.3), 1.0); // locked
/// assert_eq!(slip(0.0, 0.0, 0.3), 0.0); // at rest: no division by zero
/// ```
#[inline]
pub fn slip(v: f64, omega: f64, radius: f64) -> f64 {
    let wr = omega * radius;
    let den = v.max(wr).max(SLIP_SPEED_FLOOR);
    ((v - wr) / den).clamp(0.0, 1.0)
}

mod adaptive;
mod model;
mod reading;
mod trace_rows;
use model::{Eval, Model, GLOBAL, PER_WHEEL};

/// What the run reads besides the model's right-hand side (from [`AbsModel`]).
#[derive(Clone, Debug)]
struct RunSettings {
    dt: f64,
    t_max: f64,
    record_every: u64,
    cut_out_speed: f64,
    stop_speed: f64,
    controller_period: f64,
    driver: Driver,
    delay_steps: usize,
}

/// A braking run in progress.
#[derive(Clone, Debug)]
pub struct AbsSim {
    run: RunSettings,
    model: Model,
    controllers: Vec<AbsController>,
    delay: Vec<DelayLine>,
    /// Per wheel, the prediction over the delay in front of its law, when in use.
    predictors: Vec<Option<Predictor>>,
    /// Per wheel, the low-speed pressure hold, when in use.
    holds: Vec<Option<LowSpeedHold>>,
    /// Each unit's anticipating start, when on.
    starts: Vec<Option<AnticipatingStart>>,
    /// The realistic sensors (None: the laws see the truth).
    sensors: Option<Sensors>,
    /// What the unit believes of the plant (its laws, predictor and filters use it).
    belief: Belief,
    /// Per wheel, the unit's own model of its brake when it has no pressure sensor: the
    /// commands through the believed delay and lag.
    pressure_models: Vec<Option<Predictor>>,
    /// The largest `|v_ref - v|` at a controller sample while ABS was active, m/s.
    max_speed_error: Option<f64>,
    current: Vec<Command>,
    applied: Vec<Command>,
    rk: Rk4,
    y: Vec<f64>,
    /// The state at the start of a step that records a row.
    row_state: Vec<f64>,
    dy: Vec<f64>,
    step: u64,
    max_steps: u64,
    hold_steps: u64,
    v0: f64,
    last: Eval,
    trace: Trace,
    metrics: Vec<WheelMetrics>,
    finished: bool,
    stopped: bool,
    diverged: Option<String>,
    /// The error-controlled integration, when the run uses it (None: fixed-step RK4), and
    /// its time (kept here, so that the time reads right while a step holds the integrator).
    adaptive: Option<Box<adaptive::Adaptive>>,
    clock: Option<f64>,
}

/// The plant as the unit believes it ([`crate::abs::model_error`]).
#[derive(Clone, Debug)]
struct Belief {
    /// The vehicle with the believed wheel radius and mass.
    vehicle: crate::abs::vehicle::Vehicle,
    /// The wheel unit's believed inertia, kg m^2.
    inertia: f64,
    /// The believed brake gains of a unit, N m/bar.
    gain: [f64; 2],
}

impl AbsSim {
    /// Validates `config` and sets up the run at `t = 0`.
    pub fn new(config: &AbsConfig) -> Result<Self, ConfigError> {
        Ok(Self::from_model(config.build()?))
    }

    /// Sets up the run of a validated model at `t = 0`.
    pub fn from_model(m: AbsModel) -> Self {
        let vehicle = m.vehicle;
        let wheels = vehicle.wheels();
        let lag = m.brake.lag;
        let per_unit = vehicle.wheels_per_unit();
        let model = Model {
            gain: [m.brake_gain[0] * per_unit, m.brake_gain[1] * per_unit],
            inertia: vehicle.wheel_inertia * per_unit,
            relaxation: m.relaxation_length,
            omega_max: m.omega_max,
            wheels,
            balance: crate::abs::balance::Balance::new(&vehicle),
            vehicle,
            road: m.road,
            brake: m.brake,
        };
        let e = m.model_error;
        let mut believed = model.vehicle.clone();
        believed.wheel_radius *= e.radius;
        believed.mass *= e.mass;
        let belief = Belief {
            vehicle: believed,
            inertia: model.inertia * e.inertia,
            gain: model.gain.map(|g| g * e.brake_gain),
        };
        let (believed_lag, believed_delay) = (lag * e.lag, m.delay_steps as f64 * m.dt * e.delay);
        let v0 = m.v0;
        let len = GLOBAL + PER_WHEEL * wheels;
        let mut y = vec![0.0; len];
        y[1] = v0;
        for w in 0..wheels {
            y[GLOBAL + PER_WHEEL * w] = (v0 / model.vehicle.wheel_radius).min(model.omega_max);
        }
        let idle = Command::Pressure(0.0);
        let mut sim = Self {
            run: RunSettings {
                dt: m.dt,
                t_max: m.t_max,
                record_every: m.record_every as u64,
                cut_out_speed: m.cut_out_speed,
                stop_speed: m.stop_speed,
                controller_period: m.controller_period,
                driver: m.driver,
                delay_steps: m.delay_steps,
            },
            controllers: m.controllers,
            delay: (0..wheels)
                .map(|_| DelayLine::new(m.delay_steps, idle))
                .collect(),
            // The prediction runs on the believed delay and lag.
            predictors: (0..wheels)
                .map(|_| {
                    m.predictor.then(|| {
                        Predictor::new(
                            believed_delay,
                            m.controller_period,
                            believed_lag,
                            0.0,
                            m.predictor_slope,
                            m.predictor_slope_window,
                        )
                    })
                })
                .collect(),
            pressure_models: (0..wheels)
                .map(|_| {
                    (!e.pressure_sensor).then(|| {
                        Predictor::new(
                            believed_delay,
                            m.controller_period,
                            believed_lag,
                            0.0,
                            0.0,
                            0.0,
                        )
                    })
                })
                .collect(),
            holds: (0..wheels).map(|_| m.hold.map(LowSpeedHold::new)).collect(),
            starts: (0..wheels)
                .map(|_| m.start_mu.map(AnticipatingStart::new))
                .collect(),
            // The sensors' filters run on the believed wheel; without pressure sensors they
            // read the unit's brake model, which has no noise.
            sensors: Sensors::new(
                &{
                    let mut c = m.sensors.clone();
                    if !e.pressure_sensor {
                        c.pressure_noise = 0.0;
                    }
                    c
                },
                wheels,
                (v0 / model.vehicle.wheel_radius).min(model.omega_max),
                v0,
                belief.inertia,
                &belief.gain,
            ),
            belief,
            max_speed_error: None,
            current: vec![idle; wheels],
            applied: vec![idle; wheels],
            rk: Rk4::new(len),
            dy: vec![0.0; len],
            row_state: y.clone(),
            y,
            step: 0,
            max_steps: (m.t_max / m.dt).ceil() as u64,
            hold_steps: m.hold_steps as u64,
            v0,
            last: Eval::default(),
            trace: Trace::new(trace_rows::names(&model.vehicle)),
            metrics: vec![WheelMetrics::default(); wheels],
            finished: false,
            stopped: false,
            diverged: None,
            adaptive: m.tolerances.map(|tol| {
                Box::new(adaptive::Adaptive::new(
                    len,
                    wheels,
                    tol,
                    m.dt,
                    m.controller_period,
                ))
            }),
            clock: m.tolerances.map(|_| 0.0),
            model,
        };
        sim.last = sim.model.eval(&sim.y, &mut sim.dy, &sim.applied, 0.0);
        sim
    }

    /// ABS works above the cut-out speed, as the unit knows the speed: its estimate with
    /// realistic sensors.
    fn abs_active(&self) -> bool {
        self.speed_seen() >= self.run.cut_out_speed
    }

    /// The vehicle speed the controllers see, m/s.
    fn speed_seen(&self) -> f64 {
        match &self.sensors {
            Some(s) => s.speed_estimate(),
            None => self.y[1],
        }
    }

    /// What wheel `w`'s law sees: the true state, or the sensed and estimated signals.
    fn measurement(&self, w: usize, upper: f64) -> Measurement {
        let base = GLOBAL + PER_WHEEL * w;
        let (mut v, mut omega) = (self.y[1].max(0.0), self.y[base]);
        let mut v_dot = -self.last.decel;
        let mut omega_dot = self.last.omega_dot[w];
        let mut pressure = self.y[base + 1];
        if let Some(sensors) = &self.sensors {
            let r = sensors.read(w, self.time());
            (v, v_dot, omega, omega_dot, pressure) =
                (r.v, r.v_dot, r.omega, r.omega_dot, r.pressure);
        }
        if let Some(p) = &self.pressure_models[w] {
            pressure = p.modelled_pressure();
        }
        // The unit's own wheel: its radius, inertia, brake gain and loads as it believes them.
        let b = &self.belief;
        let r = b.vehicle.wheel_radius;
        let s = slip(v, omega, r);
        Measurement {
            t: self.time(),
            v,
            v_dot,
            omega,
            omega_dot,
            slip: s,
            slip_rate: ((1.0 - s) * v_dot - r * omega_dot) / v.max(SLIP_SPEED_FLOOR),
            pressure,
            driver: upper,
            radius: r,
            inertia: b.inertia,
            gain: b.gain[w],
            normal_load: b.vehicle.normal_loads(-v_dot, v)[w],
            period: self.run.controller_period,
        }
    }

    fn target(&self, w: usize) -> f64 {
        self.controllers[w]
            .target_slip()
            .unwrap_or_else(|| self.model.road.segments()[self.last.segment].table.peak().0)
    }

    /// Entry `k` of each wheel unit's state (`0` omega, `1` pressure), zero past the last unit.
    fn wheel_states(&self, k: usize) -> [f64; 2] {
        let mut out = [0.0; 2];
        for (w, o) in out.iter_mut().enumerate().take(self.model.wheels) {
            *o = self.y[GLOBAL + PER_WHEEL * w + k];
        }
        out
    }

    /// Takes one integration step; does nothing once finished.
    pub fn step(&mut self) {
        if self.finished {
            return;
        }
        if self.adaptive.is_some() {
            self.step_adaptive();
            return;
        }
        let dt = self.run.dt;
        let upper = self.run.driver.pressure_at(self.time());
        if self.step % self.hold_steps == 0 {
            self.sample_controllers(self.time());
        }
        for w in 0..self.model.wheels {
            self.applied[w] = self.delay[w].push(self.current[w]);
        }
        let t0 = self.time();
        // The wheel speeds at the step's start, for the tone wheels.
        let omega0 = self.sensors.is_some().then(|| self.wheel_states(0));
        // A row is the state at the step's start with the step's first evaluation, which is
        // that state's (as the error-controlled rows are their instant's).
        let recording = self.step % self.run.record_every == 0;
        if recording {
            self.row_state.copy_from_slice(&self.y);
        }
        let model = &self.model;
        let applied = &self.applied;
        let mut first = Eval::default();
        // The stages: the model's evaluation `eval`, the first stage's kept for the row.
        fn stages<'a>(
            mut eval: impl FnMut(&[f64], &mut [f64]) -> Eval + 'a,
            first: &'a mut Eval,
        ) -> impl FnMut(usize, f64, &[f64], &mut [f64]) + 'a {
            move |stage, _, y, dy| {
                let e = eval(y, dy);
                if stage == 0 {
                    *first = e;
                }
            }
        }
        let t = self.time();
        // One or two wheel units: the state's length known when compiling, the model inlined
        // for that unit count (its loops unrolled).
        let y = self.y.as_mut_slice();
        let first_eval = &mut first;
        if let Ok(y) = <&mut [f64; GLOBAL + PER_WHEEL]>::try_from(&mut *y) {
            let eval =
                |y: &[f64], dy: &mut [f64]| model.eval_units::<1>(y, dy, applied, upper, None);
            self.rk.step_fixed(t, dt, y, stages(eval, first_eval));
        } else if let Ok(y) = <&mut [f64; GLOBAL + 2 * PER_WHEEL]>::try_from(&mut *y) {
            let eval =
                |y: &[f64], dy: &mut [f64]| model.eval_units::<2>(y, dy, applied, upper, None);
            self.rk.step_fixed(t, dt, y, stages(eval, first_eval));
        } else {
            let eval = |y: &[f64], dy: &mut [f64]| model.eval(y, dy, applied, upper);
            self.rk.step(t, dt, y, stages(eval, first_eval));
        }
        self.last = first;
        if recording {
            let row = self.row(t0, &self.row_state);
            self.trace.push_row(row);
        }
        if let (Some(s), Some(omega0)) = (&mut self.sensors, omega0) {
            for (w, &o) in omega0.iter().enumerate().take(self.model.wheels) {
                let o1 = self.y[GLOBAL + PER_WHEEL * w].clamp(0.0, self.model.omega_max);
                s.advance(w, t0, dt, o, o1);
            }
        }
        self.metrics_over(dt);
        self.step += 1;
        self.after_step();
    }

    /// The controllers' sample at `t`: the sensors read, each law (behind its prediction)
    /// issues its command for the next period.
    fn sample_controllers(&mut self, t: f64) {
        let upper = self.run.driver.pressure_at(t);
        let period = self.run.controller_period;
        let mut p = self.wheel_states(1);
        for (p, m) in p.iter_mut().zip(&self.pressure_models) {
            if let Some(m) = m {
                *p = m.modelled_pressure();
            }
        }
        if let Some(s) = &mut self.sensors {
            let p = &p[..self.model.wheels];
            let v_ref = s.sample(t, period, -self.last.decel, p, &self.belief.vehicle);
            if v_ref >= self.run.cut_out_speed {
                let err = (v_ref - self.y[1]).abs();
                self.max_speed_error = Some(self.max_speed_error.map_or(err, |m| m.max(err)));
            }
        }
        let active = self.abs_active();
        let v_seen = self.speed_seen();
        for w in 0..self.model.wheels {
            let measured = self.measurement(w, upper);
            let law = &mut self.controllers[w];
            let m = match &mut self.predictors[w] {
                Some(p) => {
                    let believed = law.believed_curve();
                    let curve = believed.map(|c| move |s: f64| c.mu(s));
                    p.predict_on(&measured, curve.as_ref().map(|f| f as &dyn Fn(f64) -> f64))
                }
                None => measured,
            };
            self.current[w] = match (&mut self.holds[w], active) {
                (_, false) => Command::Pressure(upper),
                (None, true) => law.command_predicted(&measured, &m),
                (Some(h), true) => h.command(&m, v_seen, || law.command_predicted(&measured, &m)),
            };
            if let (Some(s), true) = (&mut self.starts[w], active) {
                self.current[w] = s.command(&m, self.current[w]);
            }
            if let Some(p) = &mut self.predictors[w] {
                p.push(self.current[w]);
            }
            if let Some(p) = &mut self.pressure_models[w] {
                p.push(self.current[w]);
            }
        }
    }

    /// The metrics over `h` seconds from the last evaluation (while ABS is active).
    fn metrics_over(&mut self, h: f64) {
        if !self.abs_active() {
            return;
        }
        let e = &self.last;
        let hysteresis = 0.02 * self.model.brake.p_max;
        let peak = self.model.road.segments()[e.segment].table.peak().1;
        for w in 0..self.model.wheels {
            let target = self.target(w);
            let p = self.y[GLOBAL + PER_WHEEL * w + 1];
            let (slip, mu) = (e.slip[w], e.mu[w]);
            self.metrics[w].on_step(h, slip, mu, peak, target, p, hysteresis);
        }
    }

    /// After a step: the states kept in their physical ranges, a state that is not finite
    /// stops the run, and the stop or `t_max` ends it with a last row.
    fn after_step(&mut self) {
        // Keep the states in their physical ranges (the exact solutions at the bounds).
        let upper = self.run.driver.pressure_at(self.time());
        let mut clamped = false;
        for w in 0..self.model.wheels {
            let base = GLOBAL + PER_WHEEL * w;
            for (i, hi) in [
                (base, self.model.omega_max),
                (base + 1, upper.max(0.0)),
                (base + 3, 1.0),
            ] {
                let c = self.y[i].clamp(0.0, hi);
                clamped |= c != self.y[i];
                self.y[i] = c;
            }
        }
        if clamped {
            if let Some(a) = self.adaptive.as_deref_mut() {
                a.restart();
            }
        }
        if let Some(i) = self.y.iter().position(|v| !v.is_finite()) {
            // Not expected with validated parameters; stop and say so rather than run on NaN.
            self.finished = true;
            self.diverged = Some(self.state_name(i));
            return;
        }
        let out_of_time = match self.clock {
            Some(t) => t >= self.run.t_max * (1.0 - 1e-12),
            None => self.step >= self.max_steps,
        };
        if self.y[1] < self.run.stop_speed {
            self.finished = true;
            self.stopped = true;
        } else if out_of_time {
            self.finished = true;
        }
        if self.finished {
            self.last = self.model.eval(&self.y, &mut self.dy, &self.applied, upper);
            self.record();
        }
    }

    /// Steps until the simulated time has grown by `seconds` (or the run ends).
    pub fn advance(&mut self, seconds: f64) -> u64 {
        if self.adaptive.is_some() {
            let until = self.time() + seconds.max(0.0);
            let start = self.step;
            while self.time() < until * (1.0 - 1e-12) && !self.finished {
                self.step();
            }
            return self.step - start;
        }
        let n = (seconds.max(0.0) / self.run.dt).round() as u64;
        let start = self.step;
        while self.step < start + n && !self.finished {
            self.step();
        }
        self.step - start
    }

    /// Runs to the stop (or `t_max`).
    pub fn run(&mut self) {
        while !self.finished {
            self.step();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slip_is_safe_at_rest_and_clamped() {
        assert_eq!(slip(20.0, 20.0 / 0.3, 0.3), 0.0);
        assert!((slip(20.0, 0.8 * 20.0 / 0.3, 0.3) - 0.2).abs() < 1e-12);
        assert_eq!(slip(20.0, 0.0, 0.3), 1.0);
        assert_eq!(slip(0.0, 0.0, 0.3), 0.0);
        assert_eq!(
            slip(0.0, 1.0, 0.3),
            0.0,
            "a spinning wheel at rest is not braking"
        );
        assert!(slip(1e-9, 0.0, 0.3) < 1e-6);
        assert_eq!(slip(5.0, 100.0, 0.3), 0.0);
    }
}
