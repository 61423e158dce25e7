//! Tracking lab (report section 4): fuzzy adaptive robust tracking controllers on the
//! electric drive of section 4.4 and an inverted pendulum.

pub mod config;
pub mod controller;
mod dynamics;
pub mod plant;
pub mod presets;
pub mod reference;
pub mod simulation;
pub mod summary;

pub use config::TrackingConfig;
pub use simulation::{LearnedCurve, TrackingSim};
pub use summary::TrackingSummary;
