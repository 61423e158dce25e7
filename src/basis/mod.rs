//! What a linear-in-parameters approximator `theta^T xi` (13) hands a control law, whichever
//! approximator it is (the fuzzy system (11)-(13), a Gaussian RBF network): the regressor `xi`
//! stored sparsely, the 2 x 2 block of the fuzzy fast path, the two as one [`Firing`], and the
//! error raised when nothing fires at a point.

pub mod block;
pub mod firing;
pub mod regressor;

pub use block::Block2;
pub use firing::Firing;
pub use regressor::Regressor;

/// Error raised when no rule (no unit) fires at a point: outside every set's support.
#[derive(Clone, Debug, PartialEq)]
pub struct NoRuleFires {
    /// Index of the input none of whose sets fires.
    pub input: usize,
    /// The value of that input.
    pub value: f64,
}
