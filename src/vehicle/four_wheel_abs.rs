//! Four-wheel ABS: each wheel runs one of the ABS lab's laws ([`AbsController`]) on its own
//! sensed signals; the rear axle may run select-low (one law on the wheel that slips more, its
//! command to both), and the high-friction front wheel's pressure may be held back by a
//! yaw-moment build-up delay (docs/vehicle-control.md, "Four-wheel ABS").
//!
//! Build-up delay: once a front wheel's law first lowers its pressure below the driver's, that
//! wheel is the low one, and the other front wheel's pressure may exceed the low wheel's by at
//! most `P_d min(1, (t - t_0) / T_b)` (`P_d` the driver's demand, `t_0` that first lowering,
//! `T_b` the build-up time): the yaw moment of the braking difference grows over `T_b`, slowly
//! enough for a driver to counter-steer.

use serde::{Deserialize, Serialize};

use super::sensing::Sensed;
use crate::abs::brake::Command;
use crate::abs::config::{AbsControllerConfig, AbsKind, BrakeConfig};
use crate::abs::controller::{AbsController, Measurement};
use crate::error::{check, ConfigError};

/// The four-wheel ABS's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AbsUnitConfig {
    /// The law on each wheel and its parameters: the ABS lab's controller (`kind` none: the
    /// driver's pressure straight to the brakes).
    pub controller: AbsControllerConfig,
    /// The rear axle runs select-low: one law on the rear wheel that slips more, its command
    /// to both rear brakes.
    pub rear_select_low: bool,
    /// The yaw-moment build-up time `T_b` on the high-friction front wheel, s (0: off).
    pub buildup_s: f64,
    /// Valve laws' apply rate, bar/s.
    pub apply_rate: f64,
    /// Valve laws' release rate, bar/s.
    pub release_rate: f64,
}

impl Default for AbsUnitConfig {
    fn default() -> Self {
        Self {
            controller: AbsControllerConfig {
                kind: AbsKind::None,
                ..AbsControllerConfig::default()
            },
            rear_select_low: false,
            buildup_s: 0.0,
            // The ABS lab's valve rates.
            apply_rate: 200.0,
            release_rate: 400.0,
        }
    }
}

impl AbsUnitConfig {
    /// The unit, or None when there is no ABS; the first error names its field under `abs.`.
    pub fn build(
        &self,
        lag: f64,
        p_max: f64,
        delay: f64,
    ) -> Result<Option<FourWheelAbs>, ConfigError> {
        let buildup = check::within("abs.buildup_s", self.buildup_s, 0.0, 5.0)?;
        let apply = check::within("abs.apply_rate", self.apply_rate, 1.0, 1e5)?;
        let release = check::within("abs.release_rate", self.release_rate, 1.0, 1e5)?;
        let c = &self.controller;
        let refuse = |field: &str, what: &str| {
            Err(ConfigError::new(
                format!("abs.controller.{field}"),
                format!("{what} is the ABS lab's (quarter and half car); not on the vehicle yet"),
            ))
        };
        if c.predictor {
            return refuse("predictor", "the prediction over the delay");
        }
        if c.start_mu.is_some() {
            return refuse("start_mu", "the anticipating start");
        }
        if c.hold_speed > 0.0 {
            return refuse("hold_speed", "the low-speed hold");
        }
        if c.kind == AbsKind::None {
            return Ok(None);
        }
        let brake = BrakeConfig {
            delay,
            lag,
            p_max,
            gain: [1.0, 1.0],
            apply_rate: apply,
            release_rate: release,
            rate_limit: None,
        };
        let law = c
            .build(&brake)
            .map_err(|e| ConfigError::new(format!("abs.{}", e.field), e.message))?;
        Ok(Some(FourWheelAbs {
            laws: std::array::from_fn(|_| law.clone()),
            select_low: self.rear_select_low,
            buildup: (buildup > 0.0).then_some(buildup),
            low_front: None,
        }))
    }
}

/// The unit in a run.
#[derive(Clone, Debug)]
pub struct FourWheelAbs {
    laws: [AbsController; 4],
    select_low: bool,
    buildup: Option<f64>,
    /// The low-friction front wheel and when its law first lowered the pressure.
    low_front: Option<(usize, f64)>,
}

/// What the unit knows of the car for the laws' measurements.
#[derive(Clone, Copy, Debug)]
pub struct WheelUnits {
    /// Wheel radius, m.
    pub radius: f64,
    /// Wheel spin inertia, kg m^2.
    pub inertia: f64,
    /// Brake torque per bar, N m/bar.
    pub gain: [f64; 4],
    /// Lateral positions of the wheels, m.
    pub y: [f64; 4],
    /// Normal loads from the known geometry at the measured accelerations, N.
    pub loads: [f64; 4],
    /// The sample period, s.
    pub period: f64,
}

/// Slip (8) `(v - omega R) / v` and its rate `((1 - lambda) v' - R omega') / v`, the
/// denominator held at 0.5 m/s.
pub fn slip_and_rate(v: f64, v_dot: f64, omega: f64, omega_dot: f64, radius: f64) -> [f64; 2] {
    let den = v.max(0.5);
    let slip = ((v - omega * radius) / den).clamp(-1.0, 1.0);
    [slip, ((1.0 - slip) * v_dot - radius * omega_dot) / den]
}

impl FourWheelAbs {
    /// Wheel `w`'s measurement at time `t` under the driver's demand `pedal`.
    pub fn measurement(t: f64, w: usize, s: &Sensed, u: &WheelUnits, pedal: f64) -> Measurement {
        // The wheel's own forward speed from the reference speed and the gyro.
        let v = (s.v_ref - s.r * u.y[w]).max(0.0);
        let [slip, slip_rate] = slip_and_rate(v, s.ax, s.omega[w], s.omega_dot[w], u.radius);
        Measurement {
            t,
            v,
            v_dot: s.ax,
            omega: s.omega[w],
            omega_dot: s.omega_dot[w],
            slip,
            slip_rate,
            pressure: s.pressure[w],
            driver: pedal,
            radius: u.radius,
            inertia: u.inertia,
            gain: u.gain[w],
            normal_load: u.loads[w],
            period: u.period,
        }
    }

    /// The four brake commands and their ceilings at `t`: the laws' commands under each
    /// wheel's demand (the driver's pedal, or the ESC's pressure where it is higher),
    /// select-low and the build-up delay applied. A wheel with no demand is not braked.
    pub fn commands(
        &mut self,
        t: f64,
        s: &Sensed,
        u: &WheelUnits,
        demand: [f64; 4],
    ) -> ([Command; 4], [f64; 4]) {
        let m: [Measurement; 4] = std::array::from_fn(|w| Self::measurement(t, w, s, u, demand[w]));
        let mut cmd = demand.map(Command::Pressure);
        let mut upper = demand;
        for w in 0..2 {
            if demand[w] > 0.0 {
                cmd[w] = self.laws[w].command(&m[w]);
            }
        }
        if self.select_low && demand[2] > 0.0 && demand[3] > 0.0 {
            // The rear wheel that slips more (the one on less friction) rules the axle.
            let w = if m[2].slip >= m[3].slip { 2 } else { 3 };
            let c = self.laws[2].command(&m[w]);
            cmd[2] = c;
            cmd[3] = c;
        } else {
            for w in 2..4 {
                if demand[w] > 0.0 {
                    cmd[w] = self.laws[w].command(&m[w]);
                }
            }
        }
        if let Some(tb) = self.buildup {
            if self.low_front.is_none() {
                let lowers = |w: usize| match cmd[w] {
                    Command::Pressure(p) => p < demand[w] - 1.0,
                    Command::Rate(r) => r < 0.0,
                };
                if let Some(w) = (0..2).find(|&w| demand[w] > 0.0 && lowers(w)) {
                    self.low_front = Some((w, t));
                }
            }
            if let Some((low, t0)) = self.low_front {
                let high = 1 - low;
                let limit = s.pressure[low] + demand[high] * ((t - t0) / tb).min(1.0);
                upper[high] = limit.min(demand[high]);
                if s.pressure[high] > limit {
                    cmd[high] = Command::Pressure(limit);
                }
            }
        }
        (cmd, upper)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn units() -> WheelUnits {
        WheelUnits {
            radius: 0.3,
            inertia: 1.5,
            gain: [15.0, 15.0, 7.5, 7.5],
            y: [0.7, -0.7, 0.7, -0.7],
            loads: [3000.0, 3000.0, 2400.0, 2400.0],
            period: 2e-3,
        }
    }

    fn unit(kind: AbsKind, select_low: bool, buildup: f64) -> FourWheelAbs {
        let c = AbsUnitConfig {
            controller: AbsControllerConfig {
                kind,
                ..AbsControllerConfig::default()
            },
            rear_select_low: select_low,
            buildup_s: buildup,
            ..AbsUnitConfig::default()
        };
        c.build(0.02, 150.0, 0.01).unwrap().unwrap()
    }

    /// The car at 20 m/s, the left wheels at `left` slip and the right ones at `right`.
    fn sensed(left: f64, right: f64, pressure: f64) -> Sensed {
        let w = |slip: f64| 20.0 * (1.0 - slip) / 0.3;
        Sensed {
            v_ref: 20.0,
            ax: -6.0,
            omega: [w(left), w(right), w(left), w(right)],
            omega_dot: [-20.0; 4],
            pressure: [pressure; 4],
            ..Sensed::default()
        }
    }

    #[test]
    fn slip_is_the_abs_labs() {
        let [s, r] = slip_and_rate(20.0, -5.0, 0.85 * 20.0 / 0.3, -10.0, 0.3);
        assert!((s - 0.15).abs() < 1e-12);
        assert!((r - (0.85 * -5.0 + 3.0) / 20.0).abs() < 1e-12);
    }

    #[test]
    fn no_abs_builds_none_and_the_abs_lab_only_features_are_refused_by_name() {
        assert!(AbsUnitConfig::default()
            .build(0.02, 150.0, 0.01)
            .unwrap()
            .is_none());
        let mut c = AbsUnitConfig::default();
        c.controller.kind = AbsKind::SlidingMode;
        c.controller.predictor = true;
        assert_eq!(
            c.build(0.02, 150.0, 0.01).unwrap_err().field,
            "abs.controller.predictor"
        );
        c.controller.predictor = false;
        c.controller.smc_gain = -1.0;
        assert_eq!(
            c.build(0.02, 150.0, 0.01).unwrap_err().field,
            "abs.controller.smc_gain"
        );
    }

    #[test]
    fn each_wheel_on_its_own_and_select_low_takes_the_low_wheel() {
        // Left on ice (slip 0.4), right on asphalt (0.05): the sliding-mode law releases the
        // left wheels and keeps the right ones on the driver's pressure.
        let s = sensed(0.4, 0.05, 100.0);
        let mut own = unit(AbsKind::SlidingMode, false, 0.0);
        let (c, _) = own.commands(1.0, &s, &units(), [100.0; 4]);
        let p = |c: Command| match c {
            Command::Pressure(p) => p,
            Command::Rate(_) => f64::NAN,
        };
        assert!(p(c[0]) < 50.0 && p(c[2]) < 50.0, "{c:?}");
        assert!(p(c[1]) > 99.0 && p(c[3]) > 99.0, "{c:?}");
        let mut low = unit(AbsKind::SlidingMode, true, 0.0);
        let (c, _) = low.commands(1.0, &s, &units(), [100.0; 4]);
        assert_eq!(c[2], c[3]);
        assert!(p(c[2]) < 50.0, "{c:?}");
        // Without a pedal the unit passes nothing on.
        let (c, u) = low.commands(1.0, &s, &units(), [0.0; 4]);
        assert_eq!((c[0], u[0]), (Command::Pressure(0.0), 0.0));
    }

    #[test]
    fn the_build_up_delay_ramps_the_high_wheels_ceiling() {
        let mut b = unit(AbsKind::SlidingMode, false, 0.5);
        let mut s = sensed(0.4, 0.05, 100.0);
        s.pressure = [10.0, 100.0, 10.0, 100.0];
        // The left (ice) wheel lowers first at t = 1: the right one may lead it by 100 bar
        // (t - 1) / 0.5.
        let (_, u) = b.commands(1.0, &s, &units(), [100.0; 4]);
        assert!((u[1] - 10.0).abs() < 1e-9, "{u:?}");
        let (c, u) = b.commands(1.25, &s, &units(), [100.0; 4]);
        assert!((u[1] - 60.0).abs() < 1e-9, "{u:?}");
        assert_eq!(c[1], Command::Pressure(60.0));
        let (_, u) = b.commands(2.0, &s, &units(), [100.0; 4]);
        assert!((u[1] - 100.0).abs() < 1e-9, "{u:?}");
        assert_eq!(u[0], 100.0);
    }
}
