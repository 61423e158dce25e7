//! Rule-based ABS: wheel-deceleration and slip thresholds switch the valves between apply,
//! hold and release, the A -> B -> C cycle of the report's Figure 4.

use super::{AbsLaw, Measurement};
use crate::abs::brake::Command;

/// The modulator phase.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// A: the driver's pressure builds up (apply valve open).
    Apply,
    /// B: near the friction peak, the wheel decelerating hard: hold the pressure.
    Hold,
    /// C: impending lock-up, slip past its threshold: release.
    Release,
    /// The wheel spins back up: hold until its acceleration fades, then apply again.
    Recover,
}

/// Thresholds on the wheel's circumferential deceleration `-omega' R`, its re-acceleration
/// `omega' R` and the slip, in the manner of production ABS logic.
#[derive(Clone, Debug, PartialEq)]
pub struct RuleBased {
    /// `-omega' R` above which apply turns to hold, m/s^2.
    pub decel_threshold: f64,
    /// `omega' R` above which release turns to the recovery hold, m/s^2.
    pub accel_threshold: f64,
    /// Slip above which hold turns to release.
    pub slip_threshold: f64,
    /// Valve apply rate, bar/s.
    pub apply: f64,
    /// Valve release rate, bar/s.
    pub release: f64,
    /// Current phase.
    pub phase: Phase,
    /// Whether the valves have released yet: until then apply passes the driver's pressure
    /// (region A, the driver braking), after it apply rises at `apply`.
    pub released: bool,
}

impl RuleBased {
    /// The switching rules, from `phase` and the measurement.
    pub fn next_phase(&self, m: &Measurement) -> Phase {
        let wheel_acc = m.omega_dot * m.radius;
        let over_slip = m.slip > self.slip_threshold;
        match self.phase {
            Phase::Apply if over_slip => Phase::Release,
            Phase::Apply if -wheel_acc > self.decel_threshold => Phase::Hold,
            Phase::Hold if over_slip => Phase::Release,
            Phase::Hold if -wheel_acc < 0.5 * self.decel_threshold => Phase::Apply,
            Phase::Release if wheel_acc > self.accel_threshold => Phase::Recover,
            Phase::Release if !over_slip && wheel_acc > 0.0 => Phase::Recover,
            Phase::Recover if over_slip => Phase::Release,
            Phase::Recover if wheel_acc < self.accel_threshold => Phase::Apply,
            p => p,
        }
    }
}

impl AbsLaw for RuleBased {
    fn command(&mut self, m: &Measurement) -> Command {
        self.phase = self.next_phase(m);
        self.released |= self.phase == Phase::Release;
        match self.phase {
            Phase::Apply if !self.released => Command::Pressure(m.driver),
            Phase::Apply => Command::Rate(self.apply),
            Phase::Hold | Phase::Recover => Command::Rate(0.0),
            Phase::Release => Command::Rate(-self.release),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::wheel;
    use super::*;

    #[test]
    fn runs_the_a_b_c_cycle() {
        let mut c = RuleBased {
            decel_threshold: 40.0,
            accel_threshold: 10.0,
            slip_threshold: 0.2,
            apply: 1000.0,
            release: 2000.0,
            phase: Phase::Apply,
            released: false,
        };
        let mut m = wheel(20.0, 0.05);
        m.omega_dot = -50.0; // -omega' R = 15 m/s^2: the driver keeps applying
        assert_eq!(c.command(&m), Command::Pressure(150.0));
        m.omega_dot = -200.0; // 60 m/s^2: the wheel dives, hold (B)
        assert_eq!(c.command(&m), Command::Rate(0.0));
        assert_eq!(c.phase, Phase::Hold);
        m.slip = 0.25; // past the slip threshold: release (C)
        assert_eq!(c.command(&m), Command::Rate(-2000.0));
        m.omega_dot = 50.0; // the wheel spins up at 15 m/s^2: recovery hold
        assert_eq!(c.command(&m), Command::Rate(0.0));
        assert_eq!(c.phase, Phase::Recover);
        m.slip = 0.08;
        m.omega_dot = 10.0; // acceleration fades: apply again (A)
        assert_eq!(c.command(&m), Command::Rate(1000.0));
        assert_eq!(c.phase, Phase::Apply);
    }
}
