//! The twin-track body: planar motion `(x, y, psi, v_x, v_y, r)` of the centre of gravity in
//! the body frame, four wheel spins, the steering servo, the load-shifting accelerations, the
//! tyres' relaxed slip angles and the four brake pressures; one right-hand side.
//!
//! ```text
//! m (v_x' - r v_y) = sum F_x,i - F_drag - m g sin(theta) cos(psi)
//! m (v_y' + r v_x) = sum F_y,i + m g sin(theta) sin(psi)
//! I_z r'           = sum (x_i F_y,i - y_i F_x,i)
//! I_w omega_i'     = T_drive,i - T_brake,i - f_r F_z,i R - R F_x,wheel,i
//! ```
//! with each wheel's force `(F_x, F_y)` of its tyre turned by its steering angle into the body
//! frame (docs/vehicle-lab.md, "The model").

use super::car::{CarParams, G};
use super::load_transfer::LoadTransfer;
use super::road::FrictionMap;
use super::tyre::forces;
use crate::abs::brake::{derivative as brake_derivative, BrakeParams, Command};

/// Indices into the state.
pub mod ix {
    /// Position x, m (road frame).
    pub const X: usize = 0;
    /// Position y, m (road frame, to the left).
    pub const Y: usize = 1;
    /// Heading psi, rad.
    pub const PSI: usize = 2;
    /// Forward speed v_x, m/s (body frame).
    pub const VX: usize = 3;
    /// Lateral speed v_y, m/s (body frame, to the left).
    pub const VY: usize = 4;
    /// Yaw rate r, rad/s.
    pub const R: usize = 5;
    /// Wheel spins omega FL, FR, RL, RR, rad/s.
    pub const OMEGA: usize = 6;
    /// Road-wheel steering angle delta, rad.
    pub const DELTA: usize = 10;
    /// The lagged accelerations a_x, a_y that shift the load, m/s^2.
    pub const AX_LT: usize = 11;
    /// See [`AX_LT`].
    pub const AY_LT: usize = 12;
    /// Relaxed slip angles FL, FR, RL, RR, rad.
    pub const ALPHA: usize = 13;
    /// Brake pressures FL, FR, RL, RR, bar.
    pub const P: usize = 17;
    /// The speed-hold driver's integral of the speed error, m.
    pub const HOLD: usize = 21;
    /// The valves' lagged pressure rates FL, FR, RL, RR, bar/s (the ABS lab's valve path;
    /// zero under pressure commands).
    pub const Q: usize = 22;
    /// The state's length.
    pub const N: usize = 26;
}

/// The state vector.
pub type State = [f64; ix::N];

/// Below this wheel speed, m/s, the slip's denominator is held (slip at a standstill).
pub const V_FLOOR: f64 = 0.5;

/// Steering servo time constant, s: the road wheel follows its command at up to the rate limit.
pub const STEER_TAU: f64 = 0.01;

/// Below this rate, 1/s, the wheel-spin mode is not measured (a bound says it is below it).
pub const WHEEL_MODE_SKIP: f64 = 500.0;

/// The slip above which the drive's traction control takes torque away (all gone at twice it).
pub const TRACTION_SLIP: f64 = 0.1;

/// What the driver and the controllers set for a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Road-wheel angle command, rad.
    pub delta_cmd: f64,
    /// Each wheel's brake command after the transport delay: a pressure (bar) or, from the
    /// ABS lab's valve laws, a pressure rate (bar/s).
    pub brake_cmd: [Command; 4],
    /// Each wheel's pressure ceiling, bar (the driver's demand, which ABS may only lower, or
    /// the build-up delay's limit), within `P_max`.
    pub brake_upper: [f64; 4],
    /// Held speed, m/s, or None to coast (no drive torque).
    pub hold_speed: Option<f64>,
}

impl Default for Inputs {
    fn default() -> Self {
        Self {
            delta_cmd: 0.0,
            brake_cmd: [Command::Pressure(0.0); 4],
            brake_upper: [f64::INFINITY; 4],
            hold_speed: None,
        }
    }
}

/// Everything a stage computes that the trace and the summary show.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Longitudinal slip per wheel.
    pub kappa: [f64; 4],
    /// Slip angle per wheel (the relaxed one when there is relaxation), rad.
    pub alpha: [f64; 4],
    /// Tyre forces in each wheel's frame, N.
    pub fx: [f64; 4],
    /// See `fx`.
    pub fy: [f64; 4],
    /// Normal loads, N.
    pub fz: [f64; 4],
    /// Friction scale under each wheel.
    pub mu_scale: [f64; 4],
    /// Body-frame accelerations (specific force) a_x, a_y, m/s^2.
    pub ax: f64,
    /// See `ax`.
    pub ay: f64,
}

/// The parts of the model the right-hand side reads.
#[derive(Clone, Debug)]
pub struct Body {
    /// The car.
    pub car: CarParams,
    /// The road.
    pub road: FrictionMap,
    /// The brakes' hydraulics (lag and pressure limit).
    pub brake: BrakeParams,
    /// Brake torque per bar, per wheel.
    pub brake_gain: [f64; 4],
    /// Wheel positions from the centre of gravity.
    pub wheels: [[f64; 2]; 4],
    /// Speed-hold gains: proportional (1/s) and integral (1/s^2).
    pub hold_gains: [f64; 2],
    /// The load transfer's constants.
    pub loads: LoadTransfer,
    /// The road's friction scale when it is the same everywhere (no wheel position needed).
    pub uniform: Option<f64>,
    /// `(sin, cos)` of the road's grade (uphill positive along x).
    pub grade_sc: (f64, f64),
}

/// Each wheel's velocity in its own frame `(v_long, v_lat)`, m/s, and the sine and cosine of
/// its steering angle.
#[inline]
pub fn wheel_velocities(body: &Body, s: &State) -> [[f64; 4]; 4] {
    let (vx, vy, r, delta) = (s[ix::VX], s[ix::VY], s[ix::R], s[ix::DELTA]);
    let (sd, cd) = libm::sincos(delta);
    let mut out = [[0.0; 4]; 4];
    for (i, [xi, yi]) in body.wheels.iter().enumerate() {
        let (u, w) = (vx - r * yi, vy + r * xi);
        out[i] = if i < 2 {
            [u * cd + w * sd, -u * sd + w * cd, sd, cd]
        } else {
            [u, w, 0.0, 1.0]
        };
    }
    out
}

/// The steady slip angle of a wheel moving at `(v_long, v_lat)`: `-atan(v_lat / |v_long|)`.
#[inline]
pub fn slip_angle(v_long: f64, v_lat: f64) -> f64 {
    -libm::atan(v_lat / v_long.abs().max(V_FLOOR))
}

/// Longitudinal slip `(omega R - v_long) / |v_long|`, the denominator held at [`V_FLOOR`].
#[inline]
pub fn longitudinal_slip(omega_r: f64, v_long: f64) -> f64 {
    (omega_r - v_long) / v_long.abs().max(V_FLOOR)
}

impl Body {
    /// The state derivative under `inputs`, and what the stage computed.
    pub fn derivative(&self, s: &State, inputs: &Inputs) -> (State, Outputs) {
        let car = &self.car;
        let mut d = [0.0; ix::N];
        let mut o = Outputs::default();
        let (psi, vx, vy, r) = (s[ix::PSI], s[ix::VX], s[ix::VY], s[ix::R]);
        let (sp, cp) = libm::sincos(psi);
        o.fz = self.loads.loads(s[ix::AX_LT], s[ix::AY_LT]);
        let vel = wheel_velocities(self, s);
        let radius = car.wheel_radius;
        let relax = car.relaxation_length > 0.0;
        // The drive: the speed-hold driver's PI on v_x, split between the axles.
        // Within the drive's torque (no braking by the engine); the integral stops while the
        // torque is at a limit and the error would push it further (anti-windup).
        let mut drive = 0.0;
        if let Some(v_set) = inputs.hold_speed {
            let [kp, ki] = self.hold_gains;
            let want = car.mass * radius * (kp * (v_set - vx) + ki * s[ix::HOLD]);
            drive = want.clamp(0.0, car.drive_torque_max);
            let pushing = (want > car.drive_torque_max && v_set > vx) || (want < 0.0 && v_set < vx);
            d[ix::HOLD] = if pushing { 0.0 } else { v_set - vx };
        }
        let share = [
            car.drive_share_front / 2.0,
            car.drive_share_front / 2.0,
            (1.0 - car.drive_share_front) / 2.0,
            (1.0 - car.drive_share_front) / 2.0,
        ];
        let (mut sum_x, mut sum_y, mut mz) = (0.0, 0.0, 0.0);
        for i in 0..4 {
            let [v_long, v_lat, ss, cs] = vel[i];
            let [xi, yi] = self.wheels[i];
            let scale = match self.uniform {
                Some(k) => k,
                None => self
                    .road
                    .scale_at(s[ix::X] + xi * cp - yi * sp, s[ix::Y] + xi * sp + yi * cp),
            };
            let omega = s[ix::OMEGA + i];
            let kappa = longitudinal_slip(omega * radius, v_long);
            let alpha_ss = slip_angle(v_long, v_lat);
            let alpha = if relax {
                d[ix::ALPHA + i] = v_long.abs().max(V_FLOOR) / car.relaxation_length
                    * (alpha_ss - s[ix::ALPHA + i]);
                s[ix::ALPHA + i]
            } else {
                alpha_ss
            };
            let [fx, fy] = forces(&car.tyre, kappa, alpha, o.fz[i], scale, i < 2);
            // The wheel's spin: drive, brake (a friction that can hold the wheel still), rolling
            // resistance and the tyre's reaction.
            let brake = self.brake_gain[i] * s[ix::P + i].max(0.0);
            let rolling = car.rolling_resistance * o.fz[i] * radius;
            // The drive's traction control: a wheel's share of the torque fades out as its slip
            // grows from 0.1 to 0.2, so that an unloaded wheel cannot spin up without bound.
            let traction = (1.0 - (kappa - TRACTION_SLIP) / TRACTION_SLIP).clamp(0.0, 1.0);
            let free = drive * share[i] * traction - radius * fx;
            // A wheel at rest stays there while the brake and rolling resistance hold it.
            d[ix::OMEGA + i] = if omega > 0.0 || free > brake + rolling {
                (free - brake - rolling) / car.wheel_inertia
            } else {
                0.0
            };
            // The brake's hydraulics under the delayed command.
            let upper = self.brake.p_max.min(inputs.brake_upper[i]);
            let [dp, dq] = brake_derivative(
                &self.brake,
                inputs.brake_cmd[i],
                s[ix::P + i],
                s[ix::Q + i],
                upper,
            );
            d[ix::P + i] = dp;
            d[ix::Q + i] = dq;
            let (bx, by) = (fx * cs - fy * ss, fx * ss + fy * cs);
            sum_x += bx;
            sum_y += by;
            mz += xi * by - yi * bx;
            o.kappa[i] = kappa;
            o.alpha[i] = alpha;
            o.fx[i] = fx;
            o.fy[i] = fy;
            o.mu_scale[i] = scale;
        }
        let drag = 0.5 * car.air_density * car.drag_area * vx * vx.abs();
        let (sg, _) = self.grade_sc;
        let gx = -car.mass * G * sg * cp;
        let gy = car.mass * G * sg * sp;
        o.ax = (sum_x - drag) / car.mass;
        o.ay = sum_y / car.mass;
        d[ix::X] = vx * cp - vy * sp;
        d[ix::Y] = vx * sp + vy * cp;
        d[ix::PSI] = r;
        d[ix::VX] = o.ax + gx / car.mass + r * vy;
        d[ix::VY] = o.ay + gy / car.mass - r * vx;
        d[ix::R] = mz / car.yaw_inertia;
        let cmd = inputs.delta_cmd.clamp(-car.steer_max, car.steer_max);
        d[ix::DELTA] =
            ((cmd - s[ix::DELTA]) / STEER_TAU).clamp(-car.steer_rate_max, car.steer_rate_max);
        d[ix::AX_LT] = (o.ax - s[ix::AX_LT]) / car.load_transfer_lag;
        d[ix::AY_LT] = (o.ay - s[ix::AY_LT]) / car.load_transfer_lag;
        (d, o)
    }

    /// Kinetic energy of the body and the wheels, J.
    pub fn kinetic_energy(&self, s: &State) -> f64 {
        let c = &self.car;
        let spin: f64 = (0..4).map(|i| s[ix::OMEGA + i].powi(2)).sum();
        0.5 * c.mass * (s[ix::VX].powi(2) + s[ix::VY].powi(2))
            + 0.5 * c.yaw_inertia * s[ix::R].powi(2)
            + 0.5 * c.wheel_inertia * spin
    }

    /// The state of the car rolling straight at `v` m/s along x (wheels free-rolling, loads and
    /// pressures at rest).
    pub fn rolling_at(&self, v: f64) -> State {
        let mut s = [0.0; ix::N];
        s[ix::VX] = v;
        for i in 0..4 {
            s[ix::OMEGA + i] = v / self.car.wheel_radius;
        }
        s
    }

    /// The stiffest wheel-spin mode's rate `|d omega'/d omega|`, 1/s, at this state: the tyre's
    /// longitudinal slope at its slip times `R^2 / (I_w |v_long|)` (what limits a fixed step);
    /// 0 when every rolling wheel's bound from the slope at zero slip is below
    /// [`WHEEL_MODE_SKIP`] (far inside RK4's limit at any step the lab allows).
    pub fn wheel_mode_rate(&self, s: &State, o: &Outputs) -> f64 {
        let vel = wheel_velocities(self, s);
        let radius = self.car.wheel_radius;
        let origin = self.car.tyre.longitudinal_origin_slope();
        let mut worst: f64 = 0.0;
        for i in 0..4 {
            // A wheel the brake holds still has no spin mode.
            if s[ix::OMEGA + i] <= 0.0 {
                continue;
            }
            let v = vel[i][0].abs().max(V_FLOOR);
            // The slope at the origin bounds the curve's: where the bound is far inside the
            // limit, the slope itself is not needed.
            let bound = origin * o.fz[i] * radius * radius / (self.car.wheel_inertia * v);
            if bound < worst.max(WHEEL_MODE_SKIP) {
                continue;
            }
            let h = 1e-4;
            let k = o.kappa[i];
            let [f1, _] = forces(
                &self.car.tyre,
                k + h,
                o.alpha[i],
                o.fz[i],
                o.mu_scale[i],
                i < 2,
            );
            let [f0, _] = forces(
                &self.car.tyre,
                k - h,
                o.alpha[i],
                o.fz[i],
                o.mu_scale[i],
                i < 2,
            );
            let slope = ((f1 - f0) / (2.0 * h)).abs();
            worst = worst.max(slope * radius * radius / (self.car.wheel_inertia * v));
        }
        worst
    }
}
