//! The discrete VSS lab (report section 2): discrete-time variable structure sliding mode
//! control, the equivalent control (4) and its limits, against the continuous case (6)-(7).

pub mod catalogue;
pub mod config;
pub mod controller;
pub mod lab;
pub mod matrix;
pub mod plant;
pub mod presets;
pub mod regular_form;
pub mod schema;
pub mod simulation;
pub mod summary;
pub mod switching_surface;

pub use config::VssConfig;
pub use lab::VssLab;
pub use simulation::{VssSim, VssSummary};
