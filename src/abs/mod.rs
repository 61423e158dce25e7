//! The ABS lab (report section 3): a braking vehicle on a road of mu-slip tables, brake
//! hydraulics with transport delay, and ABS controllers from plain rules to sliding mode with
//! surface identification.

pub mod anticipating_start;
pub mod balance;
pub mod brake;
pub mod catalogue;
pub mod config;
pub mod controller;
pub mod curve_fit;
pub mod exponential;
pub mod friction;
pub mod lab;
pub mod low_speed_hold;
pub mod model_error;
pub mod predictor;
pub mod presets;
pub mod road;
pub mod schema;
pub mod sensors;
pub mod simulation;
pub mod summary;
pub mod sweep;
pub mod table;
pub mod vehicle;

pub use config::AbsConfig;
pub use lab::AbsLab;
pub use simulation::AbsSim;
pub use summary::AbsSummary;
