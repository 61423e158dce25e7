//! The shell over the labs: one configuration type that names its lab, the [`Lab`] trait
//! that every simulation implements, the preset registry, the form schema and the bounded
//! JSON reader. The CLI and the wasm binding use this module and nothing below it directly.

pub mod config;
pub mod field_path;
pub mod json_in;
pub mod lab;
pub mod live;
pub mod presets;
pub mod run;
pub mod schema;
pub mod sweep;

pub use config::LabConfig;
pub use lab::Lab;
pub use run::LabRun;
