//! The single-track (bicycle) model's closed forms (Rajamani, Vehicle Dynamics and Control,
//! 2nd ed., 2012): the understeer gradient, the steady yaw rate and sideslip of a constant
//! steer, and the characteristic or critical speed. The lab's reference for the twin-track body
//! with linear tyres and no load transfer, and, in the next issue, the ESC's yaw-rate target.

/// A single-track car: mass, yaw inertia, axle distances and the axles' cornering stiffnesses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SingleTrack {
    /// Mass `m`, kg.
    pub mass: f64,
    /// Centre of gravity to the front axle `a`, m.
    pub a: f64,
    /// Centre of gravity to the rear axle `b`, m.
    pub b: f64,
    /// Front axle's cornering stiffness `C_f`, N/rad.
    pub c_f: f64,
    /// Rear axle's cornering stiffness `C_r`, N/rad.
    pub c_r: f64,
}

/// A steady turn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadyTurn {
    /// Yaw rate `r`, rad/s.
    pub yaw_rate: f64,
    /// Sideslip `beta`, rad.
    pub sideslip: f64,
    /// Lateral acceleration `v r`, m/s^2.
    pub lateral_accel: f64,
}

impl SingleTrack {
    /// Wheelbase `L`, m.
    pub fn wheelbase(&self) -> f64 {
        self.a + self.b
    }

    /// Understeer gradient `K_us = (m / L) (b / C_f - a / C_r)`, rad per m/s^2 (positive
    /// understeers).
    pub fn understeer_gradient(&self) -> f64 {
        self.mass / self.wheelbase() * (self.b / self.c_f - self.a / self.c_r)
    }

    /// The steady turn at speed `v` and road-wheel angle `delta`:
    /// `r = v delta / (L + K_us v^2)`, `beta = (r / v) (b - m a v^2 / (C_r L))`.
    pub fn steady(&self, v: f64, delta: f64) -> SteadyTurn {
        let l = self.wheelbase();
        let r = v * delta / (l + self.understeer_gradient() * v * v);
        let beta = r / v * (self.b - self.mass * self.a * v * v / (self.c_r * l));
        SteadyTurn {
            yaw_rate: r,
            sideslip: beta,
            lateral_accel: v * r,
        }
    }

    /// Characteristic speed `sqrt(L / K_us)` of an understeering car (the speed of the largest
    /// yaw gain), or the critical speed `sqrt(-L / K_us)` of an oversteering one (where it
    /// turns unstable); None for a neutral car.
    pub fn characteristic_speed(&self) -> Option<f64> {
        let k = self.understeer_gradient();
        (k != 0.0).then(|| (self.wheelbase() / k.abs()).sqrt())
    }
}

/// Share of the friction limit `mu g / v` an ESC's yaw-rate target may use (REFERENCES §6,
/// Rajamani's number, unverified: about 0.85).
pub const YAW_LIMIT_SHARE: f64 = 0.85;

impl SingleTrack {
    /// The yaw-rate target an ESC tracks (the next stage's reference): the steady yaw rate of
    /// this single-track car at speed `v` and road-wheel angle `delta`, bounded by
    /// `0.85 mu g / v`, the yaw rate at which the tyres' friction `mu` is used up
    /// (`|a_y| = |v r| <= mu g`).
    pub fn yaw_rate_target(&self, v: f64, delta: f64, mu: f64) -> f64 {
        let r = self.steady(v, delta).yaw_rate;
        let bound = YAW_LIMIT_SHARE * mu * super::car::G / v.abs().max(0.1);
        r.clamp(-bound, bound)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_yaw_rate_target_is_the_steady_turn_within_the_friction_limit() {
        let car = SingleTrack {
            mass: 1093.3,
            a: 1.156,
            b: 1.423,
            c_f: 1.2e5,
            c_r: 1.3e5,
        };
        let v = 22.0;
        // A small steer: the steady turn itself.
        let small = car.yaw_rate_target(v, 0.005, 1.0);
        assert_eq!(small, car.steady(v, 0.005).yaw_rate);
        // A large one: 0.85 mu g / v, whichever way, and lower on a slippery road.
        let big = car.yaw_rate_target(v, 0.2, 1.0);
        assert!((big - 0.85 * 9.81 / v).abs() < 1e-12);
        assert!((car.yaw_rate_target(v, -0.2, 1.0) + big).abs() < 1e-12);
        assert!(car.yaw_rate_target(v, 0.2, 0.3) < big);
        assert!((v * car.yaw_rate_target(v, 0.2, 0.5)).abs() <= 0.5 * 9.81);
    }

    #[test]
    fn neutral_car_turns_as_the_kinematic_one_and_the_gradient_has_its_sign() {
        let neutral = SingleTrack {
            mass: 1000.0,
            a: 1.2,
            b: 1.3,
            c_f: 1.3e5,
            c_r: 1.2e5,
        };
        assert!(neutral.understeer_gradient().abs() < 1e-15);
        let t = neutral.steady(20.0, 0.02);
        assert!((t.yaw_rate - 20.0 * 0.02 / 2.5).abs() < 1e-12);
        assert!(neutral.characteristic_speed().is_none_or(|v| v > 1e6));
        let under = SingleTrack {
            c_r: 2.0e5,
            ..neutral
        };
        assert!(under.understeer_gradient() > 0.0);
        let vch = under.characteristic_speed().unwrap();
        // At the characteristic speed the yaw gain is half the kinematic one's.
        let g = under.steady(vch, 0.01).yaw_rate / (vch * 0.01 / 2.5);
        assert!((g - 0.5).abs() < 1e-12);
        // Sideslip changes sign at v = sqrt(b C_r L / (m a)).
        let v0 = (under.b * under.c_r * 2.5 / (under.mass * under.a)).sqrt();
        assert!(under.steady(v0, 0.01).sideslip.abs() < 1e-15);
    }
}
