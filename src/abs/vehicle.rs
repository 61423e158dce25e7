//! Longitudinal vehicle dynamics of the braking car (report section 3, Figure 3): a quarter
//! car, a two-axle vehicle with load transfer, and the single-wheel MathWorks example.

/// Which vehicle model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Form {
    /// One wheel carrying a quarter of the mass and a quarter of the weight.
    QuarterCar,
    /// Front and rear axle (each lumping its two wheels), static loads from the centre of
    /// gravity and load transfer `m a h / L` with the deceleration.
    TwoAxle,
    /// The MathWorks example: one wheel under a quarter of the weight braking the whole mass
    /// (so the peak deceleration is `mu g / 4`), kept to match it.
    Mathworks,
}

/// Vehicle parameters (SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct Vehicle {
    /// The model.
    pub form: Form,
    /// Total mass, kg.
    pub mass: f64,
    /// Gravity, m/s^2.
    pub g: f64,
    /// Rolling radius, m.
    pub wheel_radius: f64,
    /// Inertia of one wheel, kg m^2.
    pub wheel_inertia: f64,
    /// Centre-of-gravity height, m.
    pub cg_height: f64,
    /// Wheelbase `L`, m.
    pub wheelbase: f64,
    /// Distance from the front axle to the centre of gravity, m.
    pub cg_to_front: f64,
    /// Drag area `C_d A`, m^2 (0: no drag).
    pub drag_area: f64,
    /// Air density, kg/m^3.
    pub air_density: f64,
    /// Rolling-resistance coefficient.
    pub rolling_resistance: f64,
    /// Road grade, rise over run (positive uphill, which helps braking).
    pub grade: f64,
}

/// What the vehicle model gives for the current wheel friction coefficients.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Forces {
    /// Deceleration `-v'`, m/s^2 (positive while braking).
    pub decel: f64,
    /// Normal load on each wheel unit, N.
    pub normal: [f64; 2],
    /// Tire force of each wheel unit, N.
    pub tire: [f64; 2],
}

impl Vehicle {
    /// Number of wheel units: 1 (quarter car, MathWorks) or 2 (front and rear axle).
    pub fn wheels(&self) -> usize {
        match self.form {
            Form::TwoAxle => 2,
            _ => 1,
        }
    }

    /// Wheels lumped in each unit (2 per axle), which multiplies inertia and brake torque.
    pub fn wheels_per_unit(&self) -> f64 {
        match self.form {
            Form::TwoAxle => 2.0,
            _ => 1.0,
        }
    }

    /// Names of the wheel units.
    pub fn wheel_names(&self) -> &'static [&'static str] {
        match self.form {
            Form::TwoAxle => &["front", "rear"],
            _ => &["wheel"],
        }
    }

    /// The most normal load one wheel unit can carry, N: its share of the weight for one
    /// wheel, the whole weight for an axle (every newton transferred to it).
    pub fn unit_load_limit(&self) -> f64 {
        match self.form {
            Form::TwoAxle => self.mass * self.g,
            _ => self.mass * self.g / 4.0,
        }
    }

    /// The mass the tire forces decelerate, kg.
    pub fn translational_mass(&self) -> f64 {
        match self.form {
            Form::QuarterCar => self.mass / 4.0,
            _ => self.mass,
        }
    }

    pub(super) fn cos_sin_grade(&self) -> (f64, f64) {
        if self.grade == 0.0 {
            return (1.0, 0.0);
        }
        let theta = libm::atan(self.grade);
        (libm::cos(theta), libm::sin(theta))
    }

    /// Normal loads at deceleration `decel` and speed `v` (Figure 3): the static shares from
    /// the centre of gravity plus the pitch transfer of the ground forces that this
    /// deceleration implies (see [`Self::normal_loads_under`]).
    pub fn normal_loads(&self, decel: f64, v: f64) -> [f64; 2] {
        let (_, sin) = self.cos_sin_grade();
        let drag = 0.5 * self.air_density * self.drag_area * v * v;
        let ground = self.mass * decel - drag - self.mass * self.g * sin;
        self.normal_loads_under(ground)
    }

    /// Normal loads under a sum `ground` of longitudinal ground forces (the tyres' braking
    /// forces and the rolling resistance), N. The pitch balance about the centre of gravity
    /// holds only the forces at the ground: `N_f a - N_r b = ground h`, with `N_f + N_r =
    /// m g cos(theta)`, so the transfer to the front is `ground h / L`. Gravity's pull along a
    /// grade and the drag (taken at the centre of gravity) act through the centre of gravity
    /// and move no load.
    pub fn normal_loads_under(&self, ground: f64) -> [f64; 2] {
        let (cos, _) = self.cos_sin_grade();
        let w = self.mass * self.g * cos;
        match self.form {
            Form::QuarterCar | Form::Mathworks => [w / 4.0, 0.0],
            Form::TwoAxle => {
                let l = self.wheelbase;
                let transfer = ground * self.cg_height / l;
                [
                    w * (l - self.cg_to_front) / l + transfer,
                    w * self.cg_to_front / l - transfer,
                ]
            }
        }
    }

    /// The deceleration under a sum `tire` of the wheel units' tyre forces, N, at speed `v`:
    /// `(tire + drag + rolling + grade) / m`, the balance of [`Self::forces`] read the other
    /// way (for the ABS unit's model of its car).
    pub fn decel_under(&self, tire: f64, v: f64) -> f64 {
        (tire + self.external(v)) / self.translational_mass()
    }

    /// The resistances and the grade's pull on the translational mass, N.
    fn external(&self, v: f64) -> f64 {
        let (cos, sin) = self.cos_sin_grade();
        let share = self.translational_mass() / self.mass;
        share
            * (0.5 * self.air_density * self.drag_area * v * v
                + self.rolling_resistance * self.mass * self.g * cos
                + self.mass * self.g * sin)
    }

    /// Solves the longitudinal balance for friction coefficients `mu` of the wheel units at
    /// speed `v`: `m decel = sum mu_i N_i + drag + rolling + grade`. With load transfer the
    /// loads depend on the ground force `G = sum mu_i N_i + rolling`, and `N_i` is linear in
    /// `G` ([`Self::normal_loads_under`]), so `G = (mu_f A_f + mu_r A_r + rolling) / (1 - (h /
    /// L)(mu_f - mu_r))` with `A` the static loads.
    #[inline]
    pub fn forces(&self, mu: [f64; 2], v: f64) -> Forces {
        let m = self.translational_mass();
        let external = self.external(v);
        let (tire, normal) = match self.form {
            Form::QuarterCar | Form::Mathworks => {
                let normal = self.normal_loads_under(0.0);
                (mu[0] * normal[0], normal)
            }
            Form::TwoAxle => {
                let [a_f, a_r] = self.normal_loads_under(0.0);
                let (cos, _) = self.cos_sin_grade();
                let rolling = self.rolling_resistance * self.mass * self.g * cos;
                let k = self.cg_height / self.wheelbase;
                let ground = (mu[0] * a_f + mu[1] * a_r + rolling) / (1.0 - k * (mu[0] - mu[1]));
                let normal = self.normal_loads_under(ground).map(|n| n.max(0.0));
                (mu[0] * normal[0] + mu[1] * normal[1], normal)
            }
        };
        Forces {
            decel: (tire + external) / m,
            normal,
            tire: [mu[0] * normal[0], mu[1] * normal[1]],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn car(form: Form) -> Vehicle {
        Vehicle {
            form,
            mass: 1500.0,
            g: 9.81,
            wheel_radius: 0.3,
            wheel_inertia: 1.0,
            cg_height: 0.55,
            wheelbase: 2.6,
            cg_to_front: 1.1,
            drag_area: 0.0,
            air_density: 1.2,
            rolling_resistance: 0.0,
            grade: 0.0,
        }
    }

    #[test]
    fn equal_friction_decelerates_at_mu_g_in_every_form() {
        for form in [Form::QuarterCar, Form::TwoAxle] {
            let f = car(form).forces([0.8, 0.8], 20.0);
            assert!((f.decel - 0.8 * 9.81).abs() < 1e-9, "{form:?}");
        }
        let f = car(Form::Mathworks).forces([0.8, 0.0], 20.0);
        assert!((f.decel - 0.8 * 9.81 / 4.0).abs() < 1e-9);
    }

    #[test]
    fn load_moves_to_the_front_while_braking() {
        let v = car(Form::TwoAxle);
        let [f0, r0] = v.normal_loads_under(0.0);
        assert!((f0 + r0 - 1500.0 * 9.81).abs() < 1e-6);
        assert!((f0 / (f0 + r0) - 1.5 / 2.6).abs() < 1e-12);
        let f = v.forces([1.0, 1.0], 10.0);
        let [fl, rl] = f.normal;
        assert!((fl - f0 - 1500.0 * f.decel * 0.55 / 2.6).abs() < 1e-6);
        assert!((fl + rl - 1500.0 * 9.81).abs() < 1e-6);
        // Balance: the tire forces give the deceleration.
        assert!((f.tire[0] + f.tire[1] - 1500.0 * f.decel).abs() < 1e-6);
        // Only the front braking: less than mu g, with the load transfer helping it.
        let front = v.forces([1.0, 0.0], 10.0);
        assert!(front.decel < 9.81 && front.decel > 9.81 * 1.5 / 2.6);
        assert!((front.tire[0] - 1500.0 * front.decel).abs() < 1e-6);
    }

    #[test]
    fn drag_rolling_and_grade_add_deceleration() {
        let mut v = car(Form::QuarterCar);
        v.drag_area = 0.7;
        v.rolling_resistance = 0.01;
        let f = v.forces([0.0, 0.0], 30.0);
        let expect = (0.5 * 1.2 * 0.7 * 900.0 + 0.01 * 1500.0 * 9.81) / 1500.0;
        assert!((f.decel - expect).abs() < 1e-9);
        v.drag_area = 0.0;
        v.rolling_resistance = 0.0;
        v.grade = -0.1;
        assert!(
            v.forces([0.0, 0.0], 1.0).decel < 0.0,
            "downhill pulls the car on"
        );
    }

    /// Issue 24 item 4: on a grade the pitch balance about the centre of gravity holds only
    /// the ground forces (gravity's pull along the slope and the drag act through it).
    #[test]
    fn load_transfer_on_a_grade_balances_the_ground_forces_only() {
        for grade in [0.1, -0.1, 0.25] {
            let mut v = car(Form::TwoAxle);
            v.grade = grade;
            v.drag_area = 0.7;
            v.rolling_resistance = 0.012;
            let f = v.forces([0.9, 0.6], 25.0);
            let [nf, nr] = f.normal;
            let theta = f64::atan(grade);
            let (a, b, h) = (1.1, 2.6 - 1.1, 0.55);
            let rolling = 0.012 * 1500.0 * 9.81 * theta.cos();
            let ground = f.tire[0] + f.tire[1] + rolling;
            // Vertical balance, and moments about the centre of gravity (nose-up positive).
            assert!((nf + nr - 1500.0 * 9.81 * theta.cos()).abs() < 1e-6);
            assert!((nf * a - nr * b - ground * h).abs() < 1e-6, "grade {grade}");
            // The longitudinal balance along the slope.
            let drag = 0.5 * 1.2 * 0.7 * 25.0 * 25.0;
            let pull = 1500.0 * 9.81 * theta.sin();
            assert!((1500.0 * f.decel - ground - drag - pull).abs() < 1e-6);
            // The unit's view from the deceleration gives the same loads.
            let seen = v.normal_loads(f.decel, 25.0);
            assert!((seen[0] - nf).abs() < 1e-6 && (seen[1] - nr).abs() < 1e-6);
        }
        // The old transfer m decel h / L overstated the front load by m g sin(theta) h / L
        // (about 310 N at 10 %).
        let mut v = car(Form::TwoAxle);
        v.grade = 0.1;
        let f = v.forces([0.8, 0.8], 20.0);
        let old_front = v.normal_loads_under(0.0)[0] + 1500.0 * f.decel * 0.55 / 2.6;
        let over = old_front - f.normal[0];
        let expect = 1500.0 * 9.81 * f64::atan(0.1).sin() * 0.55 / 2.6;
        assert!(
            (over - expect).abs() < 1e-6 && (over - 310.0).abs() < 2.0,
            "{over}"
        );
    }
}
