//! The plant of the discrete VSS lab: `x_{k+1} = A x_k + B u_k + d_k` (1), with its
//! continuous-time pair `x' = A_c x + B_c u` (6) when it came from one.

use glam::{DMat4, DVec4};

/// A linear plant of order `n <= 4` with `m <= n` inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearPlant {
    /// State dimension `n`.
    pub n: usize,
    /// Inputs `m` (the columns of `B`).
    pub m: usize,
    /// Discrete `A` of (1).
    pub a: DMat4,
    /// Discrete `B` of (1): its first `m` columns are the inputs, the rest zero.
    pub b: DMat4,
    /// The continuous pair `(A_c, B_c)` of (6), when the discrete one is its ZOH image.
    pub continuous: Option<(DMat4, DMat4)>,
}

impl LinearPlant {
    /// `A x + B u` (1) without the disturbance (`u`'s components beyond `m` are zero).
    #[inline]
    pub fn step(&self, x: DVec4, u: DVec4) -> DVec4 {
        self.a * x + self.b * u
    }
}
