//! The electric drive of Example 1 and 2 (51), after Fischle and Schroeder.

/// `x'' = -(5/J) atan(5 x') + (c_T/J) u` (51): `f = -(5/J) atan(5 x')`, `g = c_T / J`.
///
/// With `J = 0.1 kg m^2` and `c_T = 10 Nm/A`, `g = 100` and `|f| < 5/J pi/2 = 78.54`.
#[derive(Clone, Debug, PartialEq)]
pub struct ElectricDrive {
    /// Inertia `J`, kg m^2.
    pub j: f64,
    /// Torque constant `c_T`, Nm/A.
    pub c_t: f64,
    five_over_j: f64,
    g: f64,
}

impl ElectricDrive {
    /// The drive with inertia `j` (kg m^2) and torque constant `c_t` (Nm/A).
    pub fn new(j: f64, c_t: f64) -> Self {
        Self {
            j,
            c_t,
            five_over_j: 5.0 / j,
            g: c_t / j,
        }
    }

    /// `f(x) = -(5/J) atan(5 x')`: speed-dependent friction.
    #[inline]
    pub fn f(&self, x: &[f64; 2]) -> f64 {
        -self.five_over_j * super::arctangent::atan(5.0 * x[1])
    }

    /// `g = c_T / J`, constant.
    #[inline]
    pub fn g(&self, _x: &[f64; 2]) -> f64 {
        self.g
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn report_values() {
        let p = ElectricDrive::new(0.1, 10.0);
        assert!((p.g(&[0.0, 0.0]) - 100.0).abs() < 1e-12);
        assert_eq!(p.f(&[0.3, 0.0]), 0.0);
        assert!((p.f(&[0.0, 0.2]) + 50.0 * 1.0f64.atan()).abs() < 1e-12);
        assert!(p.f(&[0.0, -1e9]) < 78.54 && p.f(&[0.0, -1e9]) > 78.5);
    }
}
