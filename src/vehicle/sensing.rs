//! What the car's ABS and ESC units measure: a tone wheel on each wheel, longitudinal and
//! lateral accelerometers, a yaw-rate gyro, the steering-wheel angle and the four brake
//! pressures, with the ABS lab's noise and bias; and the reference speed estimated from all
//! four wheels and the accelerometer ([`ReferenceSpeed`]), never given. With `"ideal"`
//! sensing the units see the true state (for teaching the laws alone).
//!
//! The unit samples at each step's start. Its accelerometers read the specific force of the
//! stage before (one step, 2 to 4 ms, old: a production unit samples every 5 to 10 ms).

use serde::{Deserialize, Serialize};

use super::body::{ix, Outputs, State};
use crate::abs::sensors::{ReferenceSpeed, SensorMode, ToneWheel};
use crate::error::{check, ConfigError};
use crate::rng::normal;

/// Random streams (the tone wheels take `TONE + 2 w`).
const AX: u64 = 300;
const AY: u64 = 302;
const GYRO: u64 = 304;
const PRESSURE: u64 = 310;
const TONE: u64 = 320;

/// A wheel whose sensed acceleration `R omega'` is within this of the measured `a_x`, m/s^2,
/// rolls with the car (the ABS lab's tolerance).
const FREE_ACCEL_TOLERANCE: f64 = 1.0;

/// The sensors' parameters (used when `mode` is realistic).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensingConfig {
    /// Ideal or realistic.
    pub mode: SensorMode,
    /// Teeth of each tone wheel.
    pub teeth: u32,
    /// Standard deviation of a tooth edge's time, s.
    pub edge_jitter: f64,
    /// Time constant of the wheel-acceleration filter, s.
    pub wheel_accel_filter: f64,
    /// Standard deviation of each accelerometer's noise per sample, m/s^2.
    pub accel_noise: f64,
    /// The accelerometers' uncalibrated bias, m/s^2.
    pub accel_bias: f64,
    /// Standard deviation of the gyro's noise per sample, rad/s.
    pub gyro_noise: f64,
    /// The gyro's bias, rad/s.
    pub gyro_bias: f64,
    /// Standard deviation of the pressure sensors' noise, bar.
    pub pressure_noise: f64,
    /// The rate at which a wheel faster than the reference speed pulls it up, 1/s.
    pub estimator_gain: f64,
    /// Below this pressure reading on every wheel the wheels roll freely, bar.
    pub free_rolling_pressure: f64,
    /// Seed of the noise.
    pub seed: u64,
}

impl Default for SensingConfig {
    /// The ABS lab's realistic sensors (48 teeth, 2 us jitter, a 5 ms filter, 0.05 m/s^2
    /// noise and bias, 0.5 bar), and a gyro of 0.002 rad/s noise and 0.002 rad/s bias (an
    /// automotive MEMS gyro's order: 0.1 deg/s).
    fn default() -> Self {
        Self {
            mode: SensorMode::Realistic,
            teeth: 48,
            edge_jitter: 2e-6,
            wheel_accel_filter: 0.005,
            accel_noise: 0.05,
            accel_bias: 0.05,
            gyro_noise: 0.002,
            gyro_bias: 0.002,
            pressure_noise: 0.5,
            estimator_gain: 200.0,
            free_rolling_pressure: 1.0,
            seed: 1,
        }
    }
}

impl SensingConfig {
    /// Checks every field, naming it (under `prefix`).
    pub fn validate(&self, prefix: &str) -> Result<(), ConfigError> {
        let f = |n: &str| format!("{prefix}.{n}");
        if !(4..=1000).contains(&self.teeth) {
            return Err(ConfigError::new(
                f("teeth"),
                format!("must be in [4, 1000], got {}", self.teeth),
            ));
        }
        check::within(&f("edge_jitter"), self.edge_jitter, 0.0, 1e-3)?;
        check::within(&f("wheel_accel_filter"), self.wheel_accel_filter, 1e-4, 0.5)?;
        check::within(&f("accel_noise"), self.accel_noise, 0.0, 5.0)?;
        check::within(&f("accel_bias"), self.accel_bias, -5.0, 5.0)?;
        check::within(&f("gyro_noise"), self.gyro_noise, 0.0, 1.0)?;
        check::within(&f("gyro_bias"), self.gyro_bias, -1.0, 1.0)?;
        check::within(&f("pressure_noise"), self.pressure_noise, 0.0, 20.0)?;
        check::within(&f("estimator_gain"), self.estimator_gain, 1.0, 1e5)?;
        check::within(
            &f("free_rolling_pressure"),
            self.free_rolling_pressure,
            0.0,
            50.0,
        )?;
        Ok(())
    }
}

/// One sample of what the unit knows.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sensed {
    /// The reference speed: the centre of gravity's forward speed as estimated, m/s.
    pub v_ref: f64,
    /// The accelerometers' specific forces `a_x`, `a_y`, m/s^2.
    pub ax: f64,
    /// See `ax`.
    pub ay: f64,
    /// The gyro's yaw rate, rad/s.
    pub r: f64,
    /// Wheel speeds, rad/s.
    pub omega: [f64; 4],
    /// Wheel accelerations, rad/s^2.
    pub omega_dot: [f64; 4],
    /// Brake pressures, bar.
    pub pressure: [f64; 4],
}

/// The unit's sensors in a run.
#[derive(Clone, Debug)]
pub struct Sensing {
    config: SensingConfig,
    wheels: Vec<ToneWheel>,
    reference: ReferenceSpeed,
    samples: u64,
    /// The wheels' lateral positions, m.
    wheels_y: [f64; 4],
    /// The wheel radius, m.
    radius: f64,
}

impl Sensing {
    /// The sensors of a car rolling at `v0` with its wheels at `omega0`; `wheels_y` are the
    /// wheels' lateral positions and `radius` the wheel radius.
    pub fn new(
        config: &SensingConfig,
        v0: f64,
        omega0: f64,
        wheels_y: [f64; 4],
        radius: f64,
    ) -> Self {
        let c = config;
        let wheels = if c.mode == SensorMode::Realistic {
            (0..4)
                .map(|w| {
                    ToneWheel::new(
                        c.teeth,
                        c.edge_jitter,
                        c.wheel_accel_filter,
                        c.seed,
                        TONE + 2 * w,
                        omega0,
                    )
                })
                .collect()
        } else {
            Vec::new()
        };
        Self {
            config: c.clone(),
            wheels,
            reference: ReferenceSpeed::new(v0, c.estimator_gain, 0.0),
            samples: 0,
            wheels_y,
            radius,
        }
    }

    /// True for ideal sensing.
    pub fn is_ideal(&self) -> bool {
        self.wheels.is_empty()
    }

    /// Advances the tone wheels over a step of `dt` from `t`, the wheels from `before` to
    /// `after`.
    pub fn advance(&mut self, t: f64, dt: f64, before: &State, after: &State) {
        for (w, tone) in self.wheels.iter_mut().enumerate() {
            tone.advance(t, dt, before[ix::OMEGA + w], after[ix::OMEGA + w]);
        }
    }

    /// A sample at `t` (period `dt`) of the state `s`, whose true derivative `d` and stage
    /// outputs `o` are the last step's.
    pub fn sample(&mut self, t: f64, dt: f64, s: &State, d: &State, o: &Outputs) -> Sensed {
        let (wheels_y, radius) = (self.wheels_y, self.radius);
        let mut out = Sensed {
            v_ref: s[ix::VX],
            ax: o.ax,
            ay: o.ay,
            r: s[ix::R],
            ..Sensed::default()
        };
        out.omega.copy_from_slice(&s[ix::OMEGA..ix::OMEGA + 4]);
        out.omega_dot.copy_from_slice(&d[ix::OMEGA..ix::OMEGA + 4]);
        out.pressure.copy_from_slice(&s[ix::P..ix::P + 4]);
        if self.is_ideal() {
            return out;
        }
        let c = &self.config;
        let k = self.samples;
        self.samples += 1;
        out.ax += c.accel_bias + c.accel_noise * normal(c.seed, AX, k);
        out.ay += c.accel_bias + c.accel_noise * normal(c.seed, AY, k);
        out.r += c.gyro_bias + c.gyro_noise * normal(c.seed, GYRO, k);
        for w in 0..4 {
            let noise = c.pressure_noise * normal(c.seed, PRESSURE + 2 * w as u64, k);
            out.pressure[w] = (out.pressure[w] + noise).max(0.0);
            out.omega[w] = self.wheels[w].speed(t);
            out.omega_dot[w] = self.wheels[w].accel(t);
        }
        // Each wheel's reading brought to the centre of gravity by the gyro (a wheel at `y_i`
        // rolls at `v_x - r y_i`); the fastest of the four pulls the estimate up.
        let fastest = (0..4)
            .map(|w| out.omega[w] * radius + out.r * wheels_y[w])
            .fold(0.0, f64::max);
        let free = (0..4).all(|w| {
            out.pressure[w] < c.free_rolling_pressure
                && self.wheels[w].fresh(t)
                && (out.omega_dot[w] * radius - out.ax).abs() < FREE_ACCEL_TOLERANCE
        });
        out.v_ref = self.reference.update(out.ax, fastest, free, dt, None);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rolling(v: f64, radius: f64) -> State {
        let mut s = [0.0; ix::N];
        s[ix::VX] = v;
        for w in 0..4 {
            s[ix::OMEGA + w] = v / radius;
        }
        s
    }

    #[test]
    fn ideal_sensing_reads_the_truth() {
        let s = rolling(20.0, 0.3);
        let mut d = [0.0; ix::N];
        d[ix::OMEGA] = -3.0;
        let o = Outputs {
            ax: -2.0,
            ay: 0.5,
            ..Outputs::default()
        };
        let config = SensingConfig {
            mode: SensorMode::Ideal,
            ..SensingConfig::default()
        };
        let mut u = Sensing::new(&config, 20.0, 20.0 / 0.3, [0.7, -0.7, 0.7, -0.7], 0.3);
        let r = u.sample(0.0, 1e-3, &s, &d, &o);
        assert_eq!(
            (r.v_ref, r.ax, r.ay, r.omega_dot[0]),
            (20.0, -2.0, 0.5, -3.0)
        );
    }

    #[test]
    fn the_reference_speed_follows_free_rolling_wheels_and_holds_under_a_locked_one() {
        // Rolling at 20 m/s, no noise: the estimate stays on the truth.
        let config = SensingConfig {
            accel_noise: 0.0,
            accel_bias: 0.0,
            gyro_noise: 0.0,
            gyro_bias: 0.0,
            pressure_noise: 0.0,
            edge_jitter: 0.0,
            ..SensingConfig::default()
        };
        let radius = 0.3;
        let y = [0.7, -0.7, 0.7, -0.7];
        let mut u = Sensing::new(&config, 20.0, 20.0 / radius, y, radius);
        let dt = 1e-3;
        let mut s = rolling(20.0, radius);
        let d = [0.0; ix::N];
        let mut o = Outputs::default();
        let mut last = Sensed::default();
        for k in 0..200 {
            let t = k as f64 * dt;
            last = u.sample(t, dt, &s, &d, &o);
            u.advance(t, dt, &s, &s);
        }
        assert!((last.v_ref - 20.0).abs() < 0.05, "{}", last.v_ref);
        // Braking at 5 m/s^2 with every wheel locked: the estimate integrates the
        // accelerometer, the wheels read zero.
        o.ax = -5.0;
        let before = s;
        for w in 0..4 {
            s[ix::OMEGA + w] = 0.0;
            s[ix::P + w] = 100.0;
        }
        let t0 = 0.2;
        u.advance(t0, dt, &before, &s);
        for k in 1..=1000 {
            let t = t0 + k as f64 * dt;
            last = u.sample(t, dt, &s, &d, &o);
            u.advance(t, dt, &s, &s);
        }
        assert!((last.v_ref - 15.0).abs() < 0.05, "{}", last.v_ref);
    }
}
