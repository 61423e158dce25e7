//! The vehicle test bed (the report's "simulation model of a ground vehicle"): a planar
//! twin-track car that brakes, steers and skids on a friction map, driven through the
//! manoeuvres of FMVSS 126 and ISO 3888-2, with the ABS lab's surfaces and brake hydraulics.
//! It sits above the labs: the next stage puts their controllers on it.
//!
//! Read [`body`] first (the equations of motion), then [`tyre`], [`load_transfer`] and
//! [`single_track`] (the closed form it is checked against).

pub mod body;
pub mod car;
pub mod catalogue;
pub mod config;
pub mod driver;
pub mod esc;
pub mod fmvss;
pub mod four_wheel_abs;
pub mod iso3888;
pub mod lab;
pub mod load_transfer;
pub mod road;
pub mod run;
pub mod schema;
pub mod sensing;
pub mod series;
pub mod simulation;
pub mod single_track;
pub mod split_mu;
pub mod summary;
pub mod trace;
pub mod tyre;

pub use config::{VehicleConfig, VehicleModel};
pub use lab::VehicleLab;
pub use simulation::VehicleSim;
