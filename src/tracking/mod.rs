//! Tracking lab (report section 4): fuzzy adaptive robust tracking controllers on the
//! electric drive of section 4.4 and an inverted pendulum.
//!
//! The pieces of the section that no other lab uses live here too: the projection operator
//! (14)-(16), the sliding surface of section 4.2.3 and the reference and disturbance signals.

pub mod approximator;
pub mod best_fit;
pub mod catalogue;
pub mod config;
pub mod controller;
mod dynamics;
pub mod estimation;
mod kept;
pub mod lab;
pub mod lawson;
pub mod plant;
pub mod presets;
pub mod projection;
pub mod reference;
pub mod schema;
pub mod signals;
pub mod simulation;
pub mod sliding_surface;
pub mod summary;
pub mod worst_case_fit;

pub use config::TrackingConfig;
pub use lab::TrackingLab;
pub use simulation::{defer_fits, LearnedCurve, TrackingSim};
pub use summary::TrackingSummary;
