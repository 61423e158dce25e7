//! Neural approximators of the form `theta^T xi(x)`: the Gaussian radial basis function
//! network, on a grid or at given centres, and its self-organising form that adds units as the
//! state explores. The tracking laws use them in place of the fuzzy system (11)-(13) with the
//! same projection and adaptation laws.

pub mod growth;
pub mod rbf;

pub use growth::Growth;
pub use rbf::{Layout, RbfNetwork};
