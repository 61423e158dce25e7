//! The inverted pendulum on a cart of the adaptive fuzzy control literature (Wang, 1994).

/// Pole angle dynamics `x'' = f(x) + g(x) u` with force `u` on the cart:
///
/// `f = (g0 sin x - m l x'^2 cos x sin x / (m_c + m)) / (l (4/3 - m cos^2 x / (m_c + m)))`,
/// `g = (cos x / (m_c + m)) / (l (4/3 - m cos^2 x / (m_c + m)))`.
///
/// `g` depends on the state, which is what controller II (44) is for. With `m_c = 1 kg`,
/// `m = 0.1 kg` and `l = 0.5 m`, `g(0) = 1.4634` and `g > 1.24` for `|x| <= pi/6`.
#[derive(Clone, Debug, PartialEq)]
pub struct InvertedPendulum {
    /// Cart mass `m_c`, kg.
    pub cart_mass: f64,
    /// Pole mass `m`, kg.
    pub pole_mass: f64,
    /// Half length of the pole `l`, m.
    pub half_length: f64,
    /// Gravity `g0`, m/s^2.
    pub gravity: f64,
}

impl InvertedPendulum {
    #[inline]
    fn denominator(&self, c: f64) -> f64 {
        let total = self.cart_mass + self.pole_mass;
        self.half_length * (4.0 / 3.0 - self.pole_mass * c * c / total)
    }

    /// `f(x)`: gravity and the centripetal term.
    #[inline]
    pub fn f(&self, x: &[f64; 2]) -> f64 {
        let (s, c) = (libm::sin(x[0]), libm::cos(x[0]));
        let total = self.cart_mass + self.pole_mass;
        let num =
            self.gravity * s - self.pole_mass * self.half_length * x[1] * x[1] * c * s / total;
        num / self.denominator(c)
    }

    /// `g(x)`: the input gain, positive for `|x| < pi/2`.
    #[inline]
    pub fn g(&self, x: &[f64; 2]) -> f64 {
        let c = libm::cos(x[0]);
        (c / (self.cart_mass + self.pole_mass)) / self.denominator(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wang() -> InvertedPendulum {
        InvertedPendulum {
            cart_mass: 1.0,
            pole_mass: 0.1,
            half_length: 0.5,
            gravity: 9.8,
        }
    }

    #[test]
    fn known_values() {
        let p = wang();
        // g(0) = (1/1.1) / (0.5 (4/3 - 0.1/1.1)).
        let g0 = (1.0 / 1.1) / (0.5 * (4.0 / 3.0 - 0.1 / 1.1));
        assert!((p.g(&[0.0, 0.0]) - g0).abs() < 1e-12);
        assert!((g0 - 1.4634).abs() < 1e-4);
        assert_eq!(p.f(&[0.0, 3.0]), 0.0);
        let x = [std::f64::consts::FRAC_PI_6, 0.0];
        assert!(p.g(&x) > 1.24 && p.g(&x) < 1.25);
        assert!(p.f(&x) > 7.7 && p.f(&x) < 7.8);
    }

    #[test]
    fn odd_in_the_angle() {
        let p = wang();
        let (a, b) = ([0.2, 0.7], [-0.2, 0.7]);
        assert!((p.f(&a) + p.f(&b)).abs() < 1e-12);
        assert!((p.g(&a) - p.g(&b)).abs() < 1e-12);
    }
}
