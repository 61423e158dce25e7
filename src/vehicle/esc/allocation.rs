//! Yaw-moment allocation: the corrective moment `M_z` an ESC law asks for, made by braking one
//! or two wheels of one side (x forward, y left: braking a left wheel turns the car left).
//!
//! - `M_z` against the yaw rate (the car turns too much: oversteer) brakes the outer front
//!   wheel; `M_z` with it (too little: understeer) brakes the inner rear one, as production
//!   units do (GM's VSES, Mitsubishi's ASC). Driving straight, the front wheel of the side.
//! - A wheel's brake force `F = M_z / (t/2)` takes the pressure `P = F R / K_b`; past `P_max`
//!   the other wheel of that side takes the rest, so two wheels make at most
//!   `(K_b,f + K_b,r) P_max / R` times the half track (the side's largest moment, before the
//!   tyres' friction, which the wheels' ABS keeps).

/// What the allocation knows of the car.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// Half tracks front and rear, m.
    pub half_track: [f64; 2],
    /// Brake torque per bar front and rear, N m/bar.
    pub gain: [f64; 2],
    /// Wheel radius, m.
    pub radius: f64,
    /// Largest pressure, bar.
    pub p_max: f64,
    /// Below this moment, N m, no wheel is braked.
    pub deadband: f64,
}

/// Wheel indices FL, FR, RL, RR.
const FL: usize = 0;

impl Allocation {
    /// Each wheel's pressure, bar, for the moment `m_z` at yaw rate `r`.
    pub fn pressures(&self, m_z: f64, r: f64) -> [f64; 4] {
        let mut p = [0.0; 4];
        if m_z.abs() <= self.deadband {
            return p;
        }
        // A positive moment brakes the left side (index 0 or 2), a negative one the right.
        let side = usize::from(m_z < 0.0);
        let oversteer = m_z * r < 0.0 || r == 0.0;
        let (first, second) = if oversteer { (0, 1) } else { (1, 0) };
        let mut rest = m_z.abs();
        for axle in [first, second] {
            // The moment per bar of this wheel: K_b / R times the half track.
            let per_bar = self.gain[axle] / self.radius * self.half_track[axle];
            if per_bar <= 0.0 {
                continue;
            }
            let want = rest / per_bar;
            let take = want.min(self.p_max);
            p[FL + 2 * axle + side] = take;
            rest -= take * per_bar;
            if rest <= 1e-9 {
                break;
            }
        }
        p
    }

    /// The largest moment one side can make, N m.
    pub fn m_max(&self) -> f64 {
        (0..2)
            .map(|a| self.gain[a] / self.radius * self.half_track[a] * self.p_max)
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn allocation() -> Allocation {
        Allocation {
            half_track: [0.7, 0.68],
            gain: [14.5, 7.5],
            radius: 0.344,
            p_max: 150.0,
            deadband: 50.0,
        }
    }

    #[test]
    fn oversteer_brakes_the_outer_front_and_understeer_the_inner_rear() {
        let a = allocation();
        // Turning left (r > 0) too fast: a negative moment, the right (outer) front wheel.
        let p = a.pressures(-1000.0, 0.5);
        assert!(
            p[1] > 0.0 && p[0] == 0.0 && p[2] == 0.0 && p[3] == 0.0,
            "{p:?}"
        );
        let made = p[1] * 14.5 / 0.344 * 0.7;
        assert!((made - 1000.0).abs() < 1e-9, "{made}");
        // Turning left too little: a positive moment, the left (inner) rear wheel.
        let p = a.pressures(500.0, 0.5);
        assert!(
            p[2] > 0.0 && p[0] == 0.0 && p[1] == 0.0 && p[3] == 0.0,
            "{p:?}"
        );
        // Within the deadband, nothing.
        assert_eq!(a.pressures(40.0, 0.5), [0.0; 4]);
    }

    #[test]
    fn past_one_wheels_limit_the_other_wheel_of_the_side_takes_the_rest() {
        let a = allocation();
        let one = a.gain[0] / a.radius * a.half_track[0] * a.p_max;
        let p = a.pressures(-(one + 500.0), 0.5);
        assert_eq!(p[1], 150.0);
        let rear = p[3] * a.gain[1] / a.radius * a.half_track[1];
        assert!((rear - 500.0).abs() < 1e-9, "{p:?}");
        // Beyond both: both at P_max, the moment cut to the side's largest.
        let p = a.pressures(-2.0 * a.m_max(), 0.5);
        assert_eq!((p[1], p[3]), (150.0, 150.0));
    }
}
