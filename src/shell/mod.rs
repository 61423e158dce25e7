//! The shell over the labs: the registry that lists them ([`registry`]), the one
//! configuration type that names its lab, the preset list, the form schemas, the run behind
//! one interface and the bounded JSON reader. The CLI, the wasm binding, the tuner and the
//! lessons use this module; what a lab is lives below the labs, in [`crate::lab`].

pub mod config;
pub mod field_path;
pub mod json_in;
pub mod presets;
pub mod registry;
pub mod run;
pub mod schema;
pub mod sweep;

pub use crate::lab::Lab;
pub use config::LabConfig;
pub use run::LabRun;
