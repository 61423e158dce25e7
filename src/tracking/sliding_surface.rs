//! The sliding surface `sigma(e) = s e` of section 4.2.3, with `s = [s_1 ... s_{n-1} 1]`.

/// The row vector `s = [s_1, ..., s_{n-1}, 1]`, stored as its free coefficients.
#[derive(Clone, Debug, PartialEq)]
pub struct SlidingSurface {
    s: Vec<f64>,
}

impl SlidingSurface {
    /// The surface with free coefficients `s_1, ..., s_{n-1}` (the last coefficient is 1).
    pub fn new(s: Vec<f64>) -> Self {
        Self { s }
    }

    /// The plant order `n` this surface is for.
    pub fn order(&self) -> usize {
        self.s.len() + 1
    }

    /// The free coefficients `s_1, ..., s_{n-1}`.
    pub fn coefficients(&self) -> &[f64] {
        &self.s
    }

    /// `sigma = s e = s_1 e + s_2 e' + ... + e^(n-1)`; `e` has `n` components.
    #[inline]
    pub fn sigma(&self, e: &[f64]) -> f64 {
        let n = self.s.len();
        let mut v = e[n];
        for (s, e) in self.s.iter().zip(e) {
            v += s * e;
        }
        v
    }

    /// `k^T e` with `k = [0, s_1, ..., s_{n-1}]^T` (17): `s_1 e' + ... + s_{n-1} e^(n-1)`.
    #[inline]
    pub fn k_dot_e(&self, e: &[f64]) -> f64 {
        let mut v = 0.0;
        for i in 0..self.s.len() {
            v += self.s[i] * e[i + 1];
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn second_order_values() {
        let s = SlidingSurface::new(vec![40.0]);
        assert_eq!(s.order(), 2);
        assert_eq!(s.sigma(&[0.01, -0.2]), 40.0 * 0.01 - 0.2);
        assert_eq!(s.k_dot_e(&[0.01, -0.2]), -8.0);
    }

    #[test]
    fn sigma_dot_identity() {
        // d sigma/dt = e^(n) + k^T e (18) for n = 3, on a polynomial error.
        let s = SlidingSurface::new(vec![6.0, 5.0]);
        let e = |t: f64| [t * t * t, 3.0 * t * t, 6.0 * t];
        let (t, h) = (0.7, 1e-6);
        let num = (s.sigma(&e(t + h)) - s.sigma(&e(t - h))) / (2.0 * h);
        let exact = 6.0 + s.k_dot_e(&e(t));
        assert!((num - exact).abs() < 1e-6);
    }
}
