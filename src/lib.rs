//! SMC Lab: fuzzy-neural sliding mode control of uncertain systems, after the report
//! "Fuzzy-Neural Sliding Mode Control of Uncertain Systems: A Lyapunov Theory Approach".
//!
//! The crate has three layers, and the modules below are listed in that order.
//!
//! 1. **The shared core**, which no lab owns: fuzzy logic systems (11)-(13) ([`fuzzy`]), the
//!    fixed-step integrators ([`integrator`]), the columnar trace ([`trace`]), configuration
//!    errors and their checks ([`error`]), the seeded random numbers ([`rng`]), the run
//!    outcome every lab reports ([`outcome`]) and the description of configuration fields
//!    that forms are built from ([`form`]).
//! 2. **The labs**, one folder each, with everything that belongs to one lab inside it:
//!    [`tracking`] (report section 4), [`abs`] (section 3) and [`vss`] (section 2). Each has
//!    its configuration (serde, validated by `build()` into a complete model), its simulation
//!    (fixed step, seeded, deterministic), its summary and its form schema.
//! 3. **The shell** ([`shell`]): the one configuration type that dispatches to a lab, the
//!    [`shell::Lab`] trait that every simulation implements, the preset registry, the form
//!    schema of every lab and the bounded JSON reader. The CLI (`src/main.rs`, `src/cli/`) and the wasm
//!    binding ([`wasm`], compiled for `wasm32` only) sit on top of the shell and nothing else.
//!
//! Every lab goes through one path: configuration -> simulation -> [`trace::Trace`] (columnar,
//! decimated) -> summary metrics and an [`outcome::Outcome`].
#![warn(missing_docs)]

pub mod basis;
pub mod error;
pub mod form;
pub mod fuzzy;
pub mod integrator;
pub mod lab;
pub mod lesson;
pub mod neural;
pub mod outcome;
pub mod rng;
pub mod trace;
pub mod tune;

pub mod abs;
pub mod tracking;
pub mod vss;

pub mod shell;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::ConfigError;
pub use shell::config::LabConfig;
