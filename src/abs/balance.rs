//! The longitudinal balance of [`Vehicle::forces`] with what does not change over a run
//! (the grade's cosine and sine, the static loads, the drag and rolling coefficients) worked
//! out once: the right-hand side evaluates it four times a step. The products are formed in
//! the same order as `Vehicle::forces` forms them, so the two agree to the bit (a randomized
//! test holds them to it); `Vehicle::forces` stays the equation as Figure 3 writes it.

use super::vehicle::{Forces, Form, Vehicle};

/// [`Vehicle::forces`] with the run's constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Balance {
    form: Form,
    /// The mass the tire forces decelerate, kg.
    translational_mass: f64,
    /// Its share of the whole mass.
    share: f64,
    /// `0.5 rho C_d A`, kg/m.
    drag: f64,
    /// `c_rr m g cos(theta)`, N.
    rolling: f64,
    /// `m g sin(theta)`, N.
    pull: f64,
    /// The normal loads with no ground force, N.
    loads: [f64; 2],
    /// `h / L` and `L`, m, for the load transfer.
    transfer: f64,
    cg_height: f64,
    wheelbase: f64,
}

impl Balance {
    /// The constants of `vehicle`'s balance.
    pub fn new(vehicle: &Vehicle) -> Self {
        let (cos, sin) = vehicle.cos_sin_grade();
        let m = vehicle.mass;
        Self {
            form: vehicle.form,
            translational_mass: vehicle.translational_mass(),
            share: vehicle.translational_mass() / m,
            drag: 0.5 * vehicle.air_density * vehicle.drag_area,
            rolling: vehicle.rolling_resistance * m * vehicle.g * cos,
            pull: m * vehicle.g * sin,
            loads: vehicle.normal_loads_under(0.0),
            transfer: vehicle.cg_height / vehicle.wheelbase,
            cg_height: vehicle.cg_height,
            wheelbase: vehicle.wheelbase,
        }
    }

    /// [`Vehicle::forces`]: the deceleration, loads and tire forces for friction
    /// coefficients `mu` of the wheel units at speed `v`.
    #[inline]
    pub fn forces(&self, mu: [f64; 2], v: f64) -> Forces {
        let external = self.share * (self.drag * v * v + self.rolling + self.pull);
        let (tire, normal) = match self.form {
            Form::QuarterCar | Form::Mathworks => (mu[0] * self.loads[0], self.loads),
            Form::TwoAxle => {
                let [a_f, a_r] = self.loads;
                let k = self.transfer;
                let ground =
                    (mu[0] * a_f + mu[1] * a_r + self.rolling) / (1.0 - k * (mu[0] - mu[1]));
                let moved = ground * self.cg_height / self.wheelbase;
                let normal = [a_f + moved, a_r - moved].map(|n| n.max(0.0));
                (mu[0] * normal[0] + mu[1] * normal[1], normal)
            }
        };
        Forces {
            decel: (tire + external) / self.translational_mass,
            normal,
            tire: [mu[0] * normal[0], mu[1] * normal[1]],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn vehicle() -> impl Strategy<Value = Vehicle> {
        let form = prop_oneof![
            Just(Form::QuarterCar),
            Just(Form::TwoAxle),
            Just(Form::Mathworks)
        ];
        (
            form,
            (200.0f64..5000.0, 1.0f64..30.0, 0.1f64..0.6, 0.3f64..1.2),
            (0.5f64..4.0, 0.0f64..1.0, 0.0f64..2.0, 0.0f64..0.05),
            prop_oneof![Just(0.0), -0.3f64..0.3],
        )
            .prop_map(|(form, (mass, g, r, h), (l, a, cda, crr), grade)| Vehicle {
                form,
                mass,
                g,
                wheel_radius: r,
                wheel_inertia: 1.0,
                cg_height: h,
                wheelbase: l,
                cg_to_front: a * l,
                drag_area: cda,
                air_density: 1.2,
                rolling_resistance: crr,
                grade,
            })
    }

    proptest! {
        #[test]
        fn the_balance_is_the_vehicles_forces_to_the_bit(
            v in vehicle(),
            mu in (0.0f64..2.0, 0.0f64..2.0),
            speed in 0.0f64..80.0,
        ) {
            let mu = [mu.0, mu.1];
            prop_assert_eq!(Balance::new(&v).forces(mu, speed), v.forces(mu, speed));
        }
    }
}
