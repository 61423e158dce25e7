//! Sliding-mode slip control (report [24], [13]): `sigma = lambda - lambda*`, the equivalent
//! control from the wheel model plus a switching term with a boundary layer.

use super::{AbsLaw, Measurement};
use crate::abs::brake::Command;

/// With `lambda = 1 - omega R / v`, the slip obeys
/// `lambda' = ((1 - lambda) v' - R omega') / v` and the wheel `J omega' = F R - T_b`.
/// Asking `sigma' = lambda*' - k sat(sigma / phi)` gives the torque
/// `T_b = F R - (J / R) ((1 - lambda) v' - v lambda*' + k v sat(sigma / phi))`:
/// the equivalent control (`sat = 0`) holds the slip, the switching term steers it, and the
/// boundary layer `phi` trades the chattering of a pure sign for a small steady error.
#[derive(Clone, Debug, PartialEq)]
pub struct SlidingModeAbs {
    /// Target slip `lambda*`.
    pub target: f64,
    /// Rate of the target, 1/s (set by the optimum search).
    pub target_rate: f64,
    /// Switching gain `k`, 1/s.
    pub gain: f64,
    /// Boundary-layer half width `phi` (in slip).
    pub boundary: f64,
}

impl SlidingModeAbs {
    /// The brake torque the law asks for, N m.
    pub fn torque(&self, m: &Measurement) -> f64 {
        let sigma = m.slip - self.target;
        let sat = (sigma / self.boundary).clamp(-1.0, 1.0);
        let omega_dot =
            ((1.0 - m.slip) * m.v_dot - m.v * self.target_rate + self.gain * m.v * sat) / m.radius;
        m.tire_force() * m.radius - m.inertia * omega_dot
    }
}

impl AbsLaw for SlidingModeAbs {
    fn command(&mut self, m: &Measurement) -> Command {
        Command::Pressure((self.torque(m) / m.gain).clamp(0.0, m.driver))
    }

    fn target_slip(&self) -> Option<f64> {
        Some(self.target)
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::wheel;
    use super::*;

    #[test]
    fn equivalent_control_holds_the_slip() {
        let c = SlidingModeAbs {
            target: 0.15,
            target_rate: 0.0,
            gain: 40.0,
            boundary: 0.05,
        };
        let m = wheel(20.0, 0.15);
        // On the surface: omega' = (1 - lambda) v' / R, so lambda' = 0.
        let t = c.torque(&m);
        let omega_dot = (m.tire_force() * m.radius - t) / m.inertia;
        let slip_rate = ((1.0 - m.slip) * m.v_dot - m.radius * omega_dot) / m.v;
        assert!(slip_rate.abs() < 1e-12);
    }

    #[test]
    fn switching_term_steers_toward_the_target() {
        let c = SlidingModeAbs {
            target: 0.15,
            target_rate: 0.0,
            gain: 40.0,
            boundary: 0.05,
        };
        for (slip, sign) in [(0.3, -1.0), (0.02, 1.0)] {
            let m = wheel(20.0, slip);
            let omega_dot = (m.tire_force() * m.radius - c.torque(&m)) / m.inertia;
            let slip_rate = ((1.0 - m.slip) * m.v_dot - m.radius * omega_dot) / m.v;
            // Outside the layer sigma' = -k sign(sigma).
            assert!(
                (slip_rate - sign * 40.0).abs() < 1e-9,
                "{slip}: {slip_rate}"
            );
        }
    }
}
