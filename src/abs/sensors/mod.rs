//! What the ABS controllers see: with `"ideal"` sensors the true state (for teaching the laws
//! alone); with realistic ones, the wheel speeds from tone wheels, a longitudinal
//! accelerometer with noise and an uncalibrated bias, a noisy pressure sensor, and the vehicle
//! speed estimated from these ([`ReferenceSpeed`]), never given.

pub mod free_rolling;
pub mod reference_speed;
pub mod settings;
pub mod tone_wheel;
pub mod wheel_observer;

pub use free_rolling::FreeRolling;
pub use reference_speed::ReferenceSpeed;
pub use settings::{SensorMode, SensorsConfig};
pub use tone_wheel::ToneWheel;
pub use wheel_observer::WheelObserver;

use crate::abs::vehicle::Vehicle;
use crate::rng::normal;

/// Random streams of the sensors (the tone wheels take `TONE + 2 w`).
const ACCEL: u64 = 100;
const PRESSURE: u64 = 110;
const TONE: u64 = 120;

/// A wheel whose sensed acceleration `R omega'` is within this of the car's measured one,
/// m/s^2, rolls with the car (one spinning up after a release, or still slowing towards a
/// lock, does not). An accelerometer off by more than this is beyond what the estimator
/// corrects: on dry asphalt a 1 m/s^2 bias costs 22 %, and with 2 m/s^2 the estimate runs
/// away and the car does not stop by `t_max` (the run says so).
const FREE_ACCEL_TOLERANCE: f64 = 1.0;

/// The most friction any road gives (the bound of a friction table's `mu`): with the most
/// load a wheel unit can carry, the most tyre torque its filter may believe.
const MU_MAX: f64 = 2.0;

/// The realistic sensors of a run, one tone wheel and pressure sensor per wheel unit.
#[derive(Clone, Debug)]
pub struct Sensors {
    config: SensorsConfig,
    wheels: Vec<ToneWheel>,
    reference: ReferenceSpeed,
    /// Samples taken, for the noise streams.
    samples: u64,
    /// The last accelerometer reading, m/s^2.
    accel: f64,
    /// The last pressure readings, bar.
    pressure: Vec<f64>,
    /// Whether the wheels roll free with the car.
    free_rolling: FreeRolling,
    /// The wheels' speed and torque filters (none: the laws read the tone wheels directly).
    observers: Vec<WheelObserver>,
}

/// One sample of the sensed signals of a wheel unit and the vehicle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reading {
    /// The estimated vehicle speed, m/s.
    pub v: f64,
    /// The measured acceleration, m/s^2.
    pub v_dot: f64,
    /// The wheel speed reading, rad/s.
    pub omega: f64,
    /// The wheel acceleration reading, rad/s^2.
    pub omega_dot: f64,
    /// The pressure reading, bar.
    pub pressure: f64,
}

impl Sensors {
    /// Realistic sensors on `wheels` units turning at `omega0` with the car at `v0`; None for
    /// ideal sensors.
    /// `inertia` and `gains` (N m/bar) describe the wheel units for their observers.
    pub fn new(
        config: &SensorsConfig,
        wheels: usize,
        omega0: f64,
        v0: f64,
        inertia: f64,
        gains: &[f64],
    ) -> Option<Self> {
        if config.mode == SensorMode::Ideal {
            return None;
        }
        let c = config;
        Some(Self {
            config: c.clone(),
            wheels: (0..wheels)
                .map(|w| {
                    ToneWheel::new(
                        c.teeth,
                        c.edge_jitter,
                        c.wheel_accel_filter,
                        c.seed,
                        TONE + 2 * w as u64,
                        omega0,
                    )
                    .with_spacing_error(c.tooth_spacing_error)
                })
                .collect(),
            reference: ReferenceSpeed::new(
                v0,
                c.estimator_gain,
                if c.wheel_observer { c.bias_filter } else { 0.0 },
            ),
            samples: 0,
            free_rolling: FreeRolling::new(wheels),
            accel: 0.0,
            pressure: vec![0.0; wheels],
            observers: if c.wheel_observer {
                gains[..wheels]
                    .iter()
                    .map(|&g| {
                        WheelObserver::new(
                            omega0,
                            inertia,
                            g,
                            c.observer_torque_noise,
                            c.pressure_noise,
                            // A floor, so that exact edges still leave the filter a variance.
                            c.edge_jitter.max(1e-7),
                            c.teeth,
                        )
                    })
                    .collect()
            } else {
                Vec::new()
            },
        })
    }

    /// Advances wheel `w`'s tone wheel over an integration step.
    pub fn advance(&mut self, w: usize, t: f64, dt: f64, omega0: f64, omega1: f64) {
        self.wheels[w].advance(t, dt, omega0, omega1);
    }

    /// Takes a controller sample at `t` of period `dt`: the accelerometer on the true
    /// acceleration `v_dot`, the pressure sensors on the true pressures `p`, and the reference
    /// speed updated from them and the fastest wheel (radius `radius`). Returns the estimated
    /// speed.
    pub fn sample(&mut self, t: f64, dt: f64, v_dot: f64, p: &[f64], vehicle: &Vehicle) -> f64 {
        let radius = vehicle.wheel_radius;
        let k = self.samples;
        self.samples += 1;
        let c = &self.config;
        // A body-fixed accelerometer reads specific force: along the road, `v_dot + g
        // sin(theta)` with theta the axis's tilt uphill, the grade's `atan(grade)` less the
        // body's nose-down pitch under braking (at rest on a hill it reads the hill; braking
        // on the flat it reads more deceleration than there is).
        let tilt = if c.accel_sees_grade {
            let pitch = c.pitch_per_decel * (-v_dot).max(0.0);
            vehicle.g * libm::sin(libm::atan(vehicle.grade) - pitch)
        } else {
            0.0
        };
        self.accel = v_dot + tilt + c.accel_bias + c.accel_noise * normal(c.seed, ACCEL, k);
        for (w, (read, &p)) in self.pressure.iter_mut().zip(p).enumerate() {
            let noise = c.pressure_noise * normal(c.seed, PRESSURE + 2 * w as u64, k);
            // Unclamped: a sensor's noise is as likely below zero as above, and the wheels'
            // filters average it (clamped at zero it read 0.2 bar high near zero pressure,
            // which on ice taught the bias 0.03 m/s^2 wrong). The laws read it clamped.
            *read = p + noise;
        }
        let torque_limit = MU_MAX * vehicle.unit_load_limit() * radius;
        for ((o, w), &p) in self
            .observers
            .iter_mut()
            .zip(&self.wheels)
            .zip(&self.pressure)
        {
            o.predict(dt, p);
            let (edges, speed, mid) = w.interval();
            o.correct(edges, speed, t - mid, p);
            o.cap(w.bound(t), w.since(t), p, !w.fresh(t));
            o.bound_torque(torque_limit);
        }
        let accel = self.accel;
        let rolling_now = self.pressure.iter().zip(&self.wheels).all(|(&p, w)| {
            p < c.free_rolling_pressure
                && w.fresh(t)
                && (w.accel(t) * radius - accel).abs() < FREE_ACCEL_TOLERANCE
        });
        let free =
            self.free_rolling
                .update(rolling_now, dt, self.wheels.iter().map(ToneWheel::edges));
        // Each reading is the mean of its last tooth interval, `t - mid` old: brought forward to
        // now at the car's measured acceleration (while braking), so a stale interval at low
        // speed does not pull the estimate above the car.
        let fastest = self
            .wheels
            .iter()
            .map(|w| {
                let (_, _, mid) = w.interval();
                let stale = (t - mid).max(0.0) * accel.min(0.0);
                (w.speed(t) * radius + stale).max(0.0)
            })
            .fold(0.0, f64::max);
        // With the wheels' filters, the car's deceleration from their tyre forces tells the
        // accelerometer's bias.
        // Only while every wheel turns with its edges on time does the wheel's own equation
        // hold, and with it the filter's tyre torque: a locked or nearly stopped wheel tells
        // the brake's torque, not the tyre's.
        let turning = self.wheels.iter().all(|w| w.fresh(t));
        let model = (turning && !self.observers.is_empty()).then(|| {
            let tire: f64 = self.observers.iter().map(|o| o.torque() / radius).sum();
            -vehicle.decel_under(tire, self.reference.value())
        });
        self.reference.update(self.accel, fastest, free, dt, model)
    }

    /// Wheel `w`'s readings at `t`, after [`Self::sample`].
    pub fn read(&self, w: usize, t: f64) -> Reading {
        if let Some(o) = self.observers.get(w) {
            return Reading {
                v: self.reference.value(),
                v_dot: self.accel,
                omega: o.omega(),
                omega_dot: o.omega_dot(self.pressure[w]),
                pressure: self.pressure[w].max(0.0),
            };
        }
        Reading {
            v: self.reference.value(),
            v_dot: self.accel,
            omega: self.wheels[w].speed(t),
            omega_dot: self.wheels[w].accel(t),
            pressure: self.pressure[w].max(0.0),
        }
    }

    /// The estimated vehicle speed, m/s.
    pub fn speed_estimate(&self) -> f64 {
        self.reference.value()
    }

    /// Wheel `w`'s speed reading at `t`, rad/s.
    pub fn wheel_speed(&self, w: usize, t: f64) -> f64 {
        self.wheels[w].speed(t)
    }
}
