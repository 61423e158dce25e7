//! SMC Lab: fuzzy-neural sliding mode control of uncertain systems, after the report
//! "Fuzzy-Neural Sliding Mode Control of Uncertain Systems: A Lyapunov Theory Approach".
//!
//! The models, controllers and simulations are plain Rust with no WebAssembly dependency;
//! [`wasm`] (compiled for `wasm32` only) is a thin binding over them. Every lab goes through
//! one path: configuration (serde, validated) -> simulation (fixed step, seeded,
//! deterministic) -> [`trace::Trace`] (columnar, decimated) -> summary metrics.
#![warn(missing_docs)]

pub mod abs;
pub mod error;
pub mod fuzzy;
pub mod integrator;
pub mod lab;
pub mod presets;
pub mod projection;
pub mod rng;
pub mod run;
pub mod signals;
pub mod sliding_surface;
pub mod trace;
pub mod tracking;
pub mod vss;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::ConfigError;
pub use lab::LabConfig;
