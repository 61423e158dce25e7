//! Bang-bang slip control: apply below the target slip, release above it.

use super::{AbsLaw, Measurement};
use crate::abs::brake::Command;

/// `P' = +apply` when `lambda < lambda*`, `-release` otherwise (the MathWorks example's
/// `sign(lambda* - lambda)` into its hydraulics). With `driver_first`, the driver's pressure
/// goes straight through until the first release (Figure 4's region A), as in production ABS,
/// and the valves modulate from then on.
#[derive(Clone, Debug, PartialEq)]
pub struct BangBang {
    /// Target slip `lambda*`.
    pub target: f64,
    /// Valve apply rate, bar/s.
    pub apply: f64,
    /// Valve release rate, bar/s.
    pub release: f64,
    /// Pass the driver's pressure until the first release.
    pub driver_first: bool,
    /// Whether the valves have released yet.
    pub released: bool,
}

impl AbsLaw for BangBang {
    fn command(&mut self, m: &Measurement) -> Command {
        if m.slip >= self.target {
            self.released = true;
            Command::Rate(-self.release)
        } else if self.driver_first && !self.released {
            Command::Pressure(m.driver)
        } else {
            Command::Rate(self.apply)
        }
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
    fn switches_at_the_target() {
        let mut c = BangBang {
            target: 0.2,
            apply: 100.0,
            release: 80.0,
            driver_first: false,
            released: false,
        };
        assert_eq!(c.command(&wheel(20.0, 0.1)), Command::Rate(100.0));
        assert_eq!(c.command(&wheel(20.0, 0.25)), Command::Rate(-80.0));
        c.driver_first = true;
        c.released = false;
        assert_eq!(c.command(&wheel(20.0, 0.1)), Command::Pressure(150.0));
        assert_eq!(c.command(&wheel(20.0, 0.25)), Command::Rate(-80.0));
        assert_eq!(c.command(&wheel(20.0, 0.1)), Command::Rate(100.0));
    }
}
