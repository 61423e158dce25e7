//! Fuzzy logic systems: membership functions, partitions, the rule grid and its regressor.

pub mod config;
pub mod firing;
pub mod membership;
pub mod partition;
pub mod regressor;
pub mod system;

pub use config::{FuzzyConfig, InputConfig};
pub use firing::{Block2, Firing};
pub use membership::Membership;
pub use partition::Partition;
pub use regressor::Regressor;
pub use system::{FuzzySystem, NoRuleFires};
