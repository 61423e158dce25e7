//! One run of the car: the driver's commands held over a step, the brakes' transport delay,
//! one classical RK4 step of the body, then the wheel and pressure limits, the stability guard
//! on the wheels' spin mode, divergence and the end (time, or the car stopped).

use super::body::{ix, Body, Inputs, Outputs, State};
use super::config::VehicleModel;
use super::driver::{Driver, DriverOut};
use super::esc::{EscOutput, EscUnit};
use super::four_wheel_abs::{FourWheelAbs, WheelUnits};
use super::sensing::{Sensed, Sensing};
use crate::abs::brake::{Command, DelayLine};
use crate::outcome::Outcome;

/// RK4's stability limit on the negative real axis.
pub const RK4_LIMIT: f64 = 2.785;

/// The sub-steps keep `|lambda| h` of the wheels' spin mode at most this: half the limit, where
/// RK4 is still accurate on the mode, not only stable.
pub const SUBSTEP_LAMBDA_H: f64 = 0.5 * RK4_LIMIT;

/// One run in progress.
#[derive(Clone, Debug)]
pub struct Run {
    /// The state.
    pub s: State,
    /// Time, s.
    pub t: f64,
    /// Steps taken.
    pub k: u64,
    /// The last step's start: the driver's commands and the first stage's outputs.
    pub command: DriverOut,
    /// See `command`.
    pub out: Outputs,
    /// The last step's inputs to the body (the delayed brake commands among them).
    pub inputs: Inputs,
    /// How the run ended, or `Running`.
    pub outcome: Outcome,
    /// The most sub-steps a step took (1: none).
    pub substeps_used: u32,
    /// Set once the car has stopped under braking.
    pub stopped: bool,
    /// What the units measured at the last step's start (the truth without ABS).
    pub sensed: Sensed,
    /// What the ESC computed at the last step's start (zero without ESC).
    pub esc_out: EscOutput,
    /// The ESC's measures so far.
    pub esc_stats: EscStats,
    driver: Driver,
    abs: Option<FourWheelAbs>,
    esc: Option<EscUnit>,
    /// What the ABS laws know of the wheels (the loads set at each sample).
    units: WheelUnits,
    sensing: Option<Sensing>,
    /// The last step's first-stage derivative (what ideal sensors read as accelerations).
    last_d: State,
    delays: [DelayLine; 4],
    dt: f64,
    substeps_max: u32,
    steps: u64,
    v_stop: f64,
    brake_start: Option<f64>,
}

/// What a run measures of its ESC.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EscStats {
    /// Largest `|r - r_ref|` while the unit works, rad/s.
    pub max_abs_yaw_error: f64,
    /// Largest `|sigma|` while the unit works, rad/s.
    pub max_abs_sigma: f64,
    /// `sigma` at the first sample, rad/s (the bound's `sigma_0`).
    pub sigma0: Option<f64>,
    /// Samples past Theorem 2's bound while its assumptions held (the moment within its
    /// limit, the unit working).
    pub bound_violations: usize,
    /// Samples checked against the bound.
    pub bound_checked: usize,
    /// Time the law asked more than the actuator's limit, s (Theorem 2 assumes the moment it
    /// asks is made).
    pub saturated_s: f64,
    /// The ESC's brake pressures integrated, bar s (all wheels).
    pub brake_bar_s: f64,
    /// Largest `|beta_hat - beta|` while the unit works, rad.
    pub max_abs_sideslip_error: f64,
    /// Time the unit worked without making its moment (the yaw error within its threshold), s.
    pub idle_s: f64,
    /// The least and largest `g_hat` while the unit worked (controller II), 1/(kg m^2).
    pub g_hat_range: Option<[f64; 2]>,
}

impl EscStats {
    /// Takes in the sample `o` of `esc` at `t` (period `dt`), and notes Theorem 2's bound
    /// in it.
    fn note(&mut self, esc: &EscUnit, o: &mut EscOutput, t: f64, dt: f64, true_beta: f64) {
        let sigma0 = *self.sigma0.get_or_insert(o.sigma);
        o.bound = esc.bound(t, sigma0);
        if !o.active {
            return;
        }
        self.max_abs_sideslip_error = self.max_abs_sideslip_error.max((o.beta - true_beta).abs());
        if esc.kind().approximator().is_some() {
            let [lo, hi] = self.g_hat_range.get_or_insert([o.g_hat, o.g_hat]);
            *lo = lo.min(o.g_hat);
            *hi = hi.max(o.g_hat);
        }
        self.max_abs_yaw_error = self.max_abs_yaw_error.max(o.yaw_error.abs());
        self.max_abs_sigma = self.max_abs_sigma.max(o.sigma.abs());
        self.brake_bar_s += o.pressures.iter().sum::<f64>() * dt;
        // Theorem 2 assumes the moment the law asks is made: not below the threshold, nor
        // past the limit.
        if !o.acting {
            self.idle_s += dt;
            return;
        }
        let saturated = o.m_asked.abs() > esc.m_max();
        if saturated {
            self.saturated_s += dt;
        } else if let Some(b) = o.bound {
            self.bound_checked += 1;
            if o.sigma.abs() > b {
                self.bound_violations += 1;
            }
        }
    }
}

/// Classical RK4 from `s` over `dt`, its first stage `k1` given.
fn rk4(body: &Body, s: &State, k1: &State, inputs: &Inputs, dt: f64) -> State {
    let add = |a: &State, k: &State, h: f64| {
        let mut o = *a;
        for i in 0..ix::N {
            o[i] += h * k[i];
        }
        o
    };
    let k1 = *k1;
    let (k2, _) = body.derivative(&add(s, &k1, dt / 2.0), inputs);
    let (k3, _) = body.derivative(&add(s, &k2, dt / 2.0), inputs);
    let (k4, _) = body.derivative(&add(s, &k3, dt), inputs);
    let mut n = *s;
    for i in 0..ix::N {
        n[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    n
}

/// The wheel and pressure limits after a step: a wheel does not spin backward under its
/// brake, a pressure stays in `[0, P_max]`.
fn limit(s: &mut State, p_max: f64) {
    for i in 0..4 {
        s[ix::OMEGA + i] = s[ix::OMEGA + i].max(0.0);
        s[ix::P + i] = s[ix::P + i].clamp(0.0, p_max);
    }
}

impl Run {
    /// A run of `model` whose sine with dwell steers `amplitude_deg` (`left_first` overrides
    /// the manoeuvre's direction).
    pub fn new(model: &VehicleModel, amplitude_deg: f64, left_first: Option<bool>) -> Self {
        let mut manoeuvre = model.manoeuvre.clone();
        if let Some(l) = left_first {
            manoeuvre.left_first = l;
        }
        let car = &model.body.car;
        let driver = Driver::new(
            manoeuvre,
            amplitude_deg,
            model.driver,
            model.path.clone(),
            car.steering_ratio,
            car.wheelbase(),
        );
        let delay = || DelayLine::new(model.delay_steps, Command::Pressure(0.0));
        let s = model.body.rolling_at(model.manoeuvre.speed());
        let sensing = model.abs.as_ref().map(|_| {
            let b = &model.body;
            let y = b.wheels.map(|w| w[1]);
            Sensing::new(
                &model.sensors,
                s[ix::VX],
                s[ix::OMEGA],
                y,
                b.car.wheel_radius,
            )
        });
        Self {
            s,
            t: 0.0,
            k: 0,
            command: DriverOut::default(),
            out: Outputs::default(),
            inputs: Inputs::default(),
            outcome: Outcome::Running,
            substeps_used: 1,
            stopped: false,
            sensed: Sensed::default(),
            esc_out: EscOutput::default(),
            esc_stats: EscStats::default(),
            esc: model.esc.clone(),
            units: WheelUnits {
                radius: model.body.car.wheel_radius,
                inertia: model.body.car.wheel_inertia,
                gain: model.body.brake_gain,
                y: model.body.wheels.map(|w| w[1]),
                loads: [0.0; 4],
                period: model.dt,
            },
            brake_start: model.manoeuvre.brake_start(),
            driver,
            abs: model.abs.clone(),
            sensing,
            last_d: [0.0; ix::N],
            delays: [delay(), delay(), delay(), delay()],
            dt: model.dt,
            substeps_max: model.substeps_max,
            steps: model.steps,
            v_stop: model.v_stop,
        }
    }

    /// The ESC's approximator units now (controller II).
    pub fn esc_units(&self) -> Option<usize> {
        self.esc.as_ref().and_then(EscUnit::units)
    }

    /// The time the sideslip observer's model has been lost so far, s (the sliding-mode
    /// observer only).
    pub fn esc_sideslip_lost_s(&self) -> Option<f64> {
        self.esc.as_ref().and_then(EscUnit::sideslip_lost_s)
    }

    /// True once the run has ended.
    pub fn finished(&self) -> bool {
        self.outcome.is_final()
    }

    /// One step; nothing once finished.
    pub fn step(&mut self, body: &Body) {
        if self.finished() {
            return;
        }
        let dt = self.dt;
        self.command = self.driver.command(self.t, &self.s, dt);
        let pedal = self.command.pedal;
        let (wanted, brake_upper) = match (&mut self.abs, &mut self.sensing) {
            (Some(abs), Some(sensing)) => {
                let sensed = sensing.sample(self.t, dt, &self.s, &self.last_d, &self.out);
                self.sensed = sensed;
                let mut demand = [pedal; 4];
                if let Some(esc) = &mut self.esc {
                    let beta = super::trace::sideslip(&self.s);
                    let delta = self.command.steering_wheel / body.car.steering_ratio;
                    match esc.sample(dt, sensed.v_ref, sensed.r, sensed.ay, delta, beta) {
                        Ok(mut o) => {
                            for (d, p) in demand.iter_mut().zip(o.pressures) {
                                *d = d.max(p);
                            }
                            self.esc_stats.note(esc, &mut o, self.t, dt, beta);
                            self.esc_out = o;
                        }
                        Err(e) => {
                            self.outcome = Outcome::Diverged {
                                at_s: self.t,
                                variable: format!(
                                    "ESC regressor (no rule fires at input {} = {})",
                                    e.input, e.value
                                ),
                            };
                            return;
                        }
                    }
                }
                self.units.loads = body.loads.loads(sensed.ax, sensed.ay);
                abs.commands(self.t, &sensed, &self.units, demand)
            }
            _ => ([Command::Pressure(pedal); 4], [f64::INFINITY; 4]),
        };
        let mut brake_cmd = wanted;
        for (c, d) in brake_cmd.iter_mut().zip(self.delays.iter_mut()) {
            *c = d.push(*c);
        }
        let inputs = Inputs {
            delta_cmd: self.command.steering_wheel / body.car.steering_ratio,
            brake_cmd,
            brake_upper,
            hold_speed: self.command.hold_speed,
        };
        let (k1, out) = body.derivative(&self.s, &inputs);
        self.out = out;
        self.inputs = inputs;
        self.last_d = k1;
        // The wheels' spin mode at this step's start: a step it would take past RK4's limit is
        // cut into sub-steps (up to `substeps_max`); past that, the guard stops the run by name.
        let lambda = body.wheel_mode_rate(&self.s, &out);
        let lambda_dt = lambda * dt;
        let n = if lambda_dt <= SUBSTEP_LAMBDA_H {
            1
        } else {
            (lambda_dt / SUBSTEP_LAMBDA_H).ceil() as u32
        };
        let needed = if self.substeps_max == 1 {
            lambda_dt > RK4_LIMIT
        } else {
            n > self.substeps_max
        };
        if needed {
            let h = dt / self.substeps_max as f64;
            self.outcome = Outcome::StepPastStabilityLimit {
                at_s: self.t,
                method: "rk4".into(),
                mode: "wheel spin".into(),
                lambda_dt: lambda * h,
                limit: RK4_LIMIT,
                dt_max: RK4_LIMIT / lambda * self.substeps_max as f64,
            };
            return;
        }
        let mut next = if n <= 1 {
            rk4(body, &self.s, &k1, &inputs, dt)
        } else {
            self.substeps_used = self.substeps_used.max(n);
            let h = dt / n as f64;
            let mut x = rk4(body, &self.s, &k1, &inputs, h);
            for _ in 1..n {
                limit(&mut x, body.brake.p_max);
                let (k, _) = body.derivative(&x, &inputs);
                x = rk4(body, &x, &k, &inputs, h);
            }
            x
        };
        limit(&mut next, body.brake.p_max);
        if let Some(bad) = diverged(&next) {
            self.outcome = Outcome::Diverged {
                at_s: self.t + dt,
                variable: bad.into(),
            };
            return;
        }
        if let Some(sensing) = &mut self.sensing {
            sensing.advance(self.t, dt, &self.s, &next);
        }
        self.s = next;
        self.k += 1;
        self.t = self.k as f64 * dt;
        // The car has come to rest (braked, or spun out and slid to a stop): the run ends, as
        // a rolling wheel's spin mode would stiffen past any fixed step toward v = 0.
        let speed = self.s[ix::VX].hypot(self.s[ix::VY]);
        let braking = self.brake_start.is_some_and(|b| self.t > b);
        if speed < self.v_stop && (braking || self.t > 0.0) {
            self.stopped = true;
            self.outcome = Outcome::Completed;
            return;
        }
        if self.k >= self.steps {
            self.outcome = if self.brake_start.is_some() {
                Outcome::StoppedAtLimit {
                    at_s: self.t,
                    limit: "t_max".into(),
                }
            } else {
                Outcome::Completed
            };
        }
    }
}

/// The name of the first state out of its range, if any.
fn diverged(s: &State) -> Option<&'static str> {
    if s.iter().any(|v| !v.is_finite()) {
        return Some("state");
    }
    if s[ix::VX].abs() > 150.0 || s[ix::VY].abs() > 150.0 {
        return Some("speed");
    }
    if s[ix::R].abs() > 20.0 {
        return Some("r");
    }
    (0..4).any(|i| s[ix::OMEGA + i] > 1000.0).then_some("omega")
}
