//! The switching surface `sigma = S x` (2) of the discrete VSS lab, a row vector `S`.

use glam::DVec4;

/// `sigma(x) = S x = 0` (2), single input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwitchingSurface {
    /// The row `S`, padded with zeros beyond `n`.
    pub s: DVec4,
}

impl SwitchingSurface {
    /// `sigma = S x` (2).
    #[inline]
    pub fn sigma(&self, x: DVec4) -> f64 {
        self.s.dot(x)
    }

    /// `S M` for a matrix `M` given by its columns' dot products: `(S A)_j = S . A_col_j`.
    #[inline]
    pub fn times(&self, m: &glam::DMat4) -> DVec4 {
        DVec4::new(
            self.s.dot(m.x_axis),
            self.s.dot(m.y_axis),
            self.s.dot(m.z_axis),
            self.s.dot(m.w_axis),
        )
    }
}
