//! SMC Lab: fuzzy-neural sliding mode control of uncertain systems, after the report
//! "Fuzzy-Neural Sliding Mode Control of Uncertain Systems: A Lyapunov Theory Approach".
//!
//! The crate is in layers, an import running only downwards (`tests/layers.json` writes them
//! down, `tests/layers.rs` checks them; `docs/architecture.md` draws them):
//!
//! 1. **The core**, which no lab owns: the shared regressor of an approximator
//!    ([`basis`]), fuzzy logic systems (11)-(13) ([`fuzzy`]), RBF networks ([`neural`]), the
//!    integrators ([`integrator`]), the columnar trace ([`trace`]), configuration errors and
//!    their checks ([`error`]), the seeded random numbers ([`rng`]), the run outcome every lab
//!    reports ([`outcome`]), the description of configuration fields that forms are built from
//!    ([`form`]) and what a lab is ([`lab`]: the [`lab::Lab`] and [`lab::LabDef`] traits, the
//!    session that holds a run's configuration, live changes).
//! 2. **The labs**, one folder each, with everything that belongs to one lab inside it:
//!    [`tracking`] (report section 4), [`abs`] (section 3) and [`vss`] (section 2). Each has
//!    its configuration (serde, validated by `build()` into a complete model), its simulation
//!    (seeded, deterministic, made from the model alone), its summary, its form schema, its
//!    presets and its `lab.rs`, where it implements the core's traits.
//! 3. **The shell** ([`shell`]): the registry that lists the labs, one line each, and from it
//!    the one configuration type that names its lab, the presets and schemas of every lab,
//!    the run behind one interface and the bounded JSON reader.
//! 4. **The applications** over any lab: the tuner ([`tune`]) and the lessons ([`lesson`]).
//! 5. **The doors**: the CLI (`src/main.rs`, `src/cli/`) and the wasm binding (`src/wasm.rs`,
//!    compiled for `wasm32` only).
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
pub mod neural;
pub mod order;
pub mod outcome;
pub mod rng;
pub mod trace;

pub mod abs;
pub mod tracking;
pub mod vss;

// The test bed, above the labs: it uses their surfaces and brakes, and will carry their controllers.
pub mod vehicle;

pub mod shell;

pub mod lesson;
pub mod tune;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::ConfigError;
pub use shell::config::LabConfig;
