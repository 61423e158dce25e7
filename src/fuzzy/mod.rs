//! Fuzzy logic systems: membership functions, partitions and the rule grid, firing into the
//! shared regressor of [`crate::basis`].

pub mod config;
pub mod membership;
pub mod partition;
pub mod system;

pub use config::{FuzzyConfig, InputConfig};
pub use membership::Membership;
pub use partition::Partition;
pub use system::FuzzySystem;

/// The sets of the report's Examples 1 and 2: `x` with N, P (shoulder triangles at -1.5,
/// 1.5) and `x'` with LN .. LP (centres -20, -5, -0.5, 0.5, 5, 20), for the tests.
#[cfg(test)]
pub(crate) fn example_partitions() -> Vec<Partition> {
    let x = Partition::shoulder_triangle("x", &[-1.5, 1.5], [-2.0, 2.0], "x").unwrap();
    let xd = Partition::shoulder_triangle(
        "x'",
        &[-20.0, -5.0, -0.5, 0.5, 5.0, 20.0],
        [-30.0, 30.0],
        "xd",
    )
    .unwrap();
    vec![x, xd]
}
