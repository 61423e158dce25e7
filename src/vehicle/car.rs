//! The car's parameters: a planar twin-track body with four wheels, its brakes and steering.
//! The default is CommonRoad's vehicle 2, a BMW 320i (docs/vehicle-lab.md lists the values
//! and which are the lab's own choices).

use serde::{Deserialize, Serialize};

use super::tyre::TyreConfig;
use crate::error::{check, ConfigError};

/// Gravity, m/s^2 (CommonRoad's value).
pub const G: f64 = 9.81;

/// Every parameter of the car.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CarParams {
    /// Total mass `m`, kg.
    pub mass: f64,
    /// Yaw inertia `I_z`, kg m^2.
    pub yaw_inertia: f64,
    /// Centre of gravity to the front axle `a`, m.
    pub a: f64,
    /// Centre of gravity to the rear axle `b`, m.
    pub b: f64,
    /// Centre-of-gravity height `h`, m.
    pub cg_height: f64,
    /// Front track width `t_f`, m.
    pub track_front: f64,
    /// Rear track width `t_r`, m.
    pub track_rear: f64,
    /// Front share of the roll stiffness (how lateral load transfer splits between axles).
    pub roll_share_front: f64,
    /// Effective wheel radius `R`, m.
    pub wheel_radius: f64,
    /// Spin inertia of one wheel `I_w`, kg m^2.
    pub wheel_inertia: f64,
    /// Body length, m (for the drawing).
    pub length: f64,
    /// Body width `W`, m (for the drawing and ISO 3888-2's lanes).
    pub width: f64,
    /// Drag area `C_d A`, m^2.
    pub drag_area: f64,
    /// Air density, kg/m^3.
    pub air_density: f64,
    /// Rolling-resistance coefficient `f_r` (a torque `f_r F_z R` against each wheel's spin).
    pub rolling_resistance: f64,
    /// True to shift load between axles and sides with the accelerations (quasi-static).
    pub load_transfer: bool,
    /// Time constant of the accelerations that shift the load, s (a stand-in for pitch and
    /// roll; it also breaks the algebraic loop of load and force).
    pub load_transfer_lag: f64,
    /// The tyres.
    pub tyre: TyreConfig,
    /// Lateral relaxation length `sigma`, m (0: the slip angle acts at once).
    pub relaxation_length: f64,
    /// Steering ratio: steering-wheel angle over road-wheel angle.
    pub steering_ratio: f64,
    /// Largest road-wheel angle, rad.
    pub steer_max: f64,
    /// Largest road-wheel steering rate, rad/s.
    pub steer_rate_max: f64,
    /// Front share of the brake torque at equal pressure.
    pub brake_share_front: f64,
    /// Total brake torque of the four wheels at 100 bar, N m.
    pub brake_torque_100bar: f64,
    /// The brakes' hydraulics: transport delay `T_d`, s.
    pub brake_delay: f64,
    /// The brakes' hydraulics: first-order lag `tau`, s.
    pub brake_lag: f64,
    /// Largest brake pressure, bar.
    pub brake_p_max: f64,
    /// Front share of the drive torque (0: rear drive).
    pub drive_share_front: f64,
    /// Largest drive torque at the wheels, N m (all four together).
    pub drive_torque_max: f64,
}

impl Default for CarParams {
    fn default() -> Self {
        Self {
            mass: 1093.2952,
            yaw_inertia: 1791.5995,
            a: 1.1561957,
            b: 1.4227171,
            cg_height: 0.5748690,
            track_front: 1.38684,
            track_rear: 1.36398,
            roll_share_front: 0.52,
            wheel_radius: 0.344,
            wheel_inertia: 1.7,
            length: 4.508,
            width: 1.61,
            drag_area: 0.6,
            air_density: 1.2,
            rolling_resistance: 0.01,
            load_transfer: true,
            load_transfer_lag: 0.05,
            tyre: TyreConfig::default(),
            relaxation_length: 0.0,
            steering_ratio: 16.0,
            steer_max: 1.066,
            steer_rate_max: 0.4,
            brake_share_front: 0.66,
            brake_torque_100bar: 4400.0,
            brake_delay: 0.01,
            brake_lag: 0.02,
            brake_p_max: 150.0,
            drive_share_front: 0.0,
            drive_torque_max: 2500.0,
        }
    }
}

impl CarParams {
    /// Wheelbase `L = a + b`, m.
    pub fn wheelbase(&self) -> f64 {
        self.a + self.b
    }

    /// Static axle loads `[m g b/L, m g a/L]`, N.
    pub fn static_axle_loads(&self) -> [f64; 2] {
        let w = self.mass * G / self.wheelbase();
        [w * self.b, w * self.a]
    }

    /// Each wheel's position from the centre of gravity `(x_i, y_i)`: FL, FR, RL, RR.
    pub fn wheel_positions(&self) -> [[f64; 2]; 4] {
        let (tf, tr) = (self.track_front / 2.0, self.track_rear / 2.0);
        [[self.a, tf], [self.a, -tf], [-self.b, tr], [-self.b, -tr]]
    }

    /// Brake torque per bar of each wheel, N m/bar.
    pub fn brake_gain(&self) -> [f64; 4] {
        let per_bar = self.brake_torque_100bar / 100.0;
        let f = per_bar * self.brake_share_front / 2.0;
        let r = per_bar * (1.0 - self.brake_share_front) / 2.0;
        [f, f, r, r]
    }

    /// Checks every parameter, naming the field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check::within("car.mass", self.mass, 100.0, 50_000.0)?;
        check::within("car.yaw_inertia", self.yaw_inertia, 10.0, 1e6)?;
        check::within("car.a", self.a, 0.2, 5.0)?;
        check::within("car.b", self.b, 0.2, 5.0)?;
        check::within("car.cg_height", self.cg_height, 0.0, 3.0)?;
        check::within("car.track_front", self.track_front, 0.5, 3.0)?;
        check::within("car.track_rear", self.track_rear, 0.5, 3.0)?;
        check::within("car.roll_share_front", self.roll_share_front, 0.0, 1.0)?;
        check::within("car.wheel_radius", self.wheel_radius, 0.1, 1.5)?;
        check::within("car.wheel_inertia", self.wheel_inertia, 0.1, 100.0)?;
        check::within("car.length", self.length, 1.0, 20.0)?;
        check::within("car.width", self.width, 0.5, 3.0)?;
        check::within("car.drag_area", self.drag_area, 0.0, 20.0)?;
        check::within("car.air_density", self.air_density, 0.0, 2.0)?;
        check::within("car.rolling_resistance", self.rolling_resistance, 0.0, 0.1)?;
        check::within("car.load_transfer_lag", self.load_transfer_lag, 1e-3, 1.0)?;
        self.tyre.validate()?;
        check::within("car.relaxation_length", self.relaxation_length, 0.0, 3.0)?;
        check::within("car.steering_ratio", self.steering_ratio, 1.0, 40.0)?;
        check::within("car.steer_max", self.steer_max, 0.01, 1.5)?;
        check::within("car.steer_rate_max", self.steer_rate_max, 0.01, 20.0)?;
        check::within("car.brake_share_front", self.brake_share_front, 0.0, 1.0)?;
        check::within(
            "car.brake_torque_100bar",
            self.brake_torque_100bar,
            0.0,
            1e5,
        )?;
        check::within("car.brake_delay", self.brake_delay, 0.0, 0.5)?;
        check::within("car.brake_lag", self.brake_lag, 1e-3, 1.0)?;
        check::within("car.brake_p_max", self.brake_p_max, 1.0, 400.0)?;
        check::within("car.drive_share_front", self.drive_share_front, 0.0, 1.0)?;
        check::within("car.drive_torque_max", self.drive_torque_max, 0.0, 1e5)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_commonroad_vehicle_2() {
        let c = CarParams::default();
        assert!((c.wheelbase() - 2.5789).abs() < 1e-4);
        let [f, r] = c.static_axle_loads();
        assert!((f + r - c.mass * G).abs() < 1e-9);
        assert!((f / (c.mass * G) - 1.4227171 / 2.5789128).abs() < 1e-9);
        assert!(c.validate().is_ok());
        let g = c.brake_gain();
        assert!((g.iter().sum::<f64>() * 100.0 - 4400.0).abs() < 1e-9);
        assert!((g[0] / g[2] - 0.66 / 0.34).abs() < 1e-12);
    }

    #[test]
    fn a_bad_parameter_is_named() {
        let c = CarParams {
            roll_share_front: 1.5,
            ..CarParams::default()
        };
        let e = c.validate().unwrap_err();
        assert_eq!(e.field, "car.roll_share_front");
        assert!(e.message.contains("1.5"), "{}", e.message);
    }
}
