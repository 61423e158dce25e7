//! Plants of the form `x^(n) = f(x) + g(x) u + eta` (9), here of order `n = 2`.

mod arctangent;
mod electric_drive;
mod fuzzy_basis;
mod inverted_pendulum;

pub use electric_drive::ElectricDrive;
pub use fuzzy_basis::FuzzyBasis;
pub use inverted_pendulum::InvertedPendulum;

/// A second-order plant (9): `x'' = f(x, x') + g(x, x') u + eta`.
#[derive(Clone, Debug, PartialEq)]
pub enum Plant {
    /// The electric drive (51).
    ElectricDrive(ElectricDrive),
    /// The inverted pendulum, with a state-dependent `g`.
    InvertedPendulum(InvertedPendulum),
    /// A drift that is exactly a fuzzy system (Theorems 1(ii), 2(ii)).
    FuzzyBasis(FuzzyBasis),
}

impl Plant {
    /// The drift term `f(x)` of (9). Inlined into the RK4 stage: the electric drive's `f` is
    /// on the stage's critical path.
    #[inline(always)]
    pub fn f(&self, x: &[f64; 2]) -> f64 {
        match self {
            Plant::ElectricDrive(p) => p.f(x),
            Plant::InvertedPendulum(p) => p.f(x),
            Plant::FuzzyBasis(p) => p.f(x),
        }
    }

    /// The input gain `g(x)` of (9).
    #[inline]
    pub fn g(&self, x: &[f64; 2]) -> f64 {
        match self {
            Plant::ElectricDrive(p) => p.g(x),
            Plant::InvertedPendulum(p) => p.g(x),
            Plant::FuzzyBasis(p) => p.g(),
        }
    }
}
