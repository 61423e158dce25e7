//! One run of the car: the driver's commands held over a step, the brakes' transport delay,
//! one classical RK4 step of the body, then the wheel and pressure limits, the stability guard
//! on the wheels' spin mode, divergence and the end (time, or the car stopped).

use super::body::{ix, Body, Inputs, Outputs, State};
use super::config::VehicleModel;
use super::driver::{Driver, DriverOut};
use crate::abs::brake::{Command, DelayLine};
use crate::outcome::Outcome;

/// RK4's stability limit on the negative real axis.
pub const RK4_LIMIT: f64 = 2.785;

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
    /// How the run ended, or `Running`.
    pub outcome: Outcome,
    /// Set once the car has stopped under braking.
    pub stopped: bool,
    driver: Driver,
    delays: [DelayLine; 4],
    dt: f64,
    steps: u64,
    v_stop: f64,
    brake_start: Option<f64>,
}

fn rk4(body: &Body, s: &State, inputs: &Inputs, dt: f64) -> (State, Outputs) {
    let add = |a: &State, k: &State, h: f64| {
        let mut o = *a;
        for i in 0..ix::N {
            o[i] += h * k[i];
        }
        o
    };
    let (k1, out) = body.derivative(s, inputs);
    let (k2, _) = body.derivative(&add(s, &k1, dt / 2.0), inputs);
    let (k3, _) = body.derivative(&add(s, &k2, dt / 2.0), inputs);
    let (k4, _) = body.derivative(&add(s, &k3, dt), inputs);
    let mut n = *s;
    for i in 0..ix::N {
        n[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    (n, out)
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
        Self {
            s: model.body.rolling_at(model.manoeuvre.speed()),
            t: 0.0,
            k: 0,
            command: DriverOut::default(),
            out: Outputs::default(),
            outcome: Outcome::Running,
            stopped: false,
            brake_start: model.manoeuvre.brake_start(),
            driver,
            delays: [delay(), delay(), delay(), delay()],
            dt: model.dt,
            steps: model.steps,
            v_stop: model.v_stop,
        }
    }

    /// True once the run has ended.
    pub fn finished(&self) -> bool {
        self.outcome.is_final()
    }

    /// The driver's path-following state is the driver's own; the lanes and path, for meters.
    pub fn driver(&self) -> &Driver {
        &self.driver
    }

    /// One step; nothing once finished.
    pub fn step(&mut self, body: &Body) {
        if self.finished() {
            return;
        }
        let dt = self.dt;
        self.command = self.driver.command(self.t, &self.s, dt);
        let mut brake_cmd = [0.0; 4];
        for (i, d) in self.delays.iter_mut().enumerate() {
            if let Command::Pressure(p) = d.push(Command::Pressure(self.command.pedal)) {
                brake_cmd[i] = p;
            }
        }
        let inputs = Inputs {
            delta_cmd: self.command.steering_wheel / body.car.steering_ratio,
            brake_cmd,
            hold_speed: self.command.hold_speed,
        };
        let (mut next, out) = rk4(body, &self.s, &inputs, dt);
        self.out = out;
        // The guard: the wheels' spin mode at this step's start against RK4's limit.
        let lambda_dt = body.wheel_mode_rate(&self.s, &out) * dt;
        if lambda_dt > RK4_LIMIT {
            self.outcome = Outcome::StepPastStabilityLimit {
                at_s: self.t,
                method: "rk4".into(),
                mode: "wheel spin".into(),
                lambda_dt,
                limit: RK4_LIMIT,
                dt_max: RK4_LIMIT / (lambda_dt / dt),
            };
            return;
        }
        for i in 0..4 {
            next[ix::OMEGA + i] = next[ix::OMEGA + i].max(0.0);
            next[ix::P + i] = next[ix::P + i].clamp(0.0, body.brake.p_max);
        }
        if let Some(bad) = diverged(&next) {
            self.outcome = Outcome::Diverged {
                at_s: self.t + dt,
                variable: bad.into(),
            };
            return;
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
