//! The switching surface `sigma = S x` (2) of the discrete VSS lab: `S` has one row per input
//! (`m x n`), so `sigma` has `m` components.

use glam::{DMat4, DVec4};

/// `sigma(x) = S x = 0` (2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwitchingSurface {
    /// `S`: its first `m` rows, padded with zeros (rows beyond `m`, columns beyond `n`).
    pub s: DMat4,
    /// Inputs `m`: the rows of `S` in use.
    pub m: usize,
}

impl SwitchingSurface {
    /// A single-input surface from its row `s`.
    pub fn row(s: DVec4) -> Self {
        Self {
            s: DMat4::from_cols_array_2d(&std::array::from_fn(|j| {
                std::array::from_fn(|i| if i == 0 { s[j] } else { 0.0 })
            })),
            m: 1,
        }
    }

    /// `sigma = S x` (2): `m` components, zeros beyond.
    #[inline]
    pub fn sigma(&self, x: DVec4) -> DVec4 {
        self.s * x
    }

    /// `S M`.
    #[inline]
    pub fn times(&self, m: &DMat4) -> DMat4 {
        self.s * *m
    }

    /// Row `i` of `S`.
    pub fn row_of(&self, i: usize) -> DVec4 {
        self.s.row(i)
    }
}
