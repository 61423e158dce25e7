//! The anticipating start (issue 24, item 1): the first commands of a stop, issued while the
//! wheel cannot answer yet, planned on a friction guess instead of left to a law that sees
//! nothing.
//!
//! Until the first command reaches the brake, `T_d` after the onset, no reading says
//! anything about the road, and a slip law behind the predictor only sees its own
//! extrapolation of a wheel that has not moved. So the unit plans the build-up itself: the
//! driver's pressure, the brake's fastest rise, until the pressure predicted for when the
//! command lands reaches the pressure that balances the tire force at the guessed friction,
//! `P_g = mu_g N R / K_b` (the wheel balance `J omega' = F R - K_b P` with `omega' = 0` and
//! `F = mu_g N`); from then on the slip law has every command. The guess is conservative for
//! the dry roads (below their peaks of 1.09-1.17) and too high for snow and ice, where the
//! slip law, seeing the wheel slip `T_d` later, takes the pressure back. With no prediction
//! the pressure the law sees is the one at the brake now.

use super::brake::Command;
use super::controller::Measurement;

/// One wheel unit's start: on until the planned pressure is reached, then off for the rest
/// of the stop.
#[derive(Clone, Debug, PartialEq)]
pub struct AnticipatingStart {
    /// The friction guess `mu_g`.
    pub mu_guess: f64,
    done: bool,
}

impl AnticipatingStart {
    /// A start planned on the friction guess `mu_guess`.
    pub fn new(mu_guess: f64) -> Self {
        Self {
            mu_guess,
            done: false,
        }
    }

    /// The pressure that balances the tire force at the guessed friction, `P_g`, bar.
    pub fn planned_pressure(&self, m: &Measurement) -> f64 {
        self.mu_guess * m.normal_load * m.radius / m.gain
    }

    /// The command at the sample `m` (the measurement as the law sees it, predicted over the
    /// delay when there is a prediction): the driver's pressure while the pressure `m` gives
    /// is below `P_g` at the start of the stop, `law` once it has reached it.
    pub fn command(&mut self, m: &Measurement, law: Command) -> Command {
        if !self.done && m.pressure < self.planned_pressure(m) && m.driver > 0.0 {
            return Command::Pressure(m.driver);
        }
        self.done = true;
        law
    }

    /// True once the slip law has taken over.
    pub fn is_done(&self) -> bool {
        self.done
    }
}

#[cfg(test)]
mod tests {
    use super::super::controller::test_support::wheel;
    use super::*;

    #[test]
    fn the_planned_pressure_balances_the_guessed_friction() {
        // N = 3678.75 N, R = 0.3 m, K_b = 20 N m/bar: mu_g = 1 needs 55.18 bar.
        let s = AnticipatingStart::new(1.0);
        let m = wheel(20.0, 0.0);
        let p = s.planned_pressure(&m);
        assert!((p - 3678.75 * 0.3 / 20.0).abs() < 1e-9, "{p}");
        // At that pressure the wheel balance gives F = mu_g N with omega' = 0.
        let f = m.gain * p / m.radius;
        assert!((f / m.normal_load - 1.0).abs() < 1e-12);
    }

    #[test]
    fn full_pressure_until_the_plan_is_reached_then_the_law_for_good() {
        let mut s = AnticipatingStart::new(1.0);
        let mut m = wheel(20.0, 0.0);
        let law = Command::Pressure(12.0);
        m.pressure = 10.0;
        assert_eq!(s.command(&m, law), Command::Pressure(m.driver));
        assert!(!s.is_done());
        m.pressure = 56.0;
        assert_eq!(s.command(&m, law), law);
        // Once handed over, a pressure below the plan no longer starts it again.
        m.pressure = 0.0;
        assert_eq!(s.command(&m, law), law);
        assert!(s.is_done());
    }
}
