//! The vehicle test bed as a lab: its name, its schema, its presets and how it starts from its
//! built model, and its simulation behind [`Lab`]. It takes no live change: a manoeuvre is
//! short and every setting shapes the car's state, so an edit re-runs it from the start.

use std::any::Any;

use serde_json::{json, Value};

use super::body::ix;
use super::config::{VehicleConfig, VehicleModel};
use super::VehicleSim;
use crate::error::ConfigError;
use crate::form::LabSchema;
use crate::lab::{Lab, LabDef, Preset};
use crate::outcome::Outcome;
use crate::trace::Trace;

/// The vehicle lab.
#[derive(Clone, Copy, Debug)]
pub struct VehicleLab;

impl LabDef for VehicleLab {
    const NAME: &'static str = "vehicle";
    const TITLE: &'static str = "Vehicle test bed";
    const LIVE: &'static [&'static str] = &[];
    type Config = VehicleConfig;
    type Model = VehicleModel;
    type Sim = VehicleSim;
    fn schema() -> LabSchema {
        super::schema::schema()
    }
    fn presets() -> Vec<Preset<VehicleConfig>> {
        super::catalogue::all()
    }
    fn build(config: &VehicleConfig) -> Result<VehicleModel, ConfigError> {
        config.build()
    }
    fn start(model: VehicleModel) -> VehicleSim {
        VehicleSim::from_model(model)
    }
}

impl Lab for VehicleSim {
    fn name(&self) -> &'static str {
        VehicleLab::NAME
    }
    fn step(&mut self) {
        VehicleSim::step(self)
    }
    fn finished(&self) -> bool {
        VehicleSim::finished(self)
    }
    fn time(&self) -> f64 {
        VehicleSim::time(self)
    }
    fn t_end(&self) -> f64 {
        VehicleSim::t_end(self)
    }
    fn step_seconds(&self) -> f64 {
        self.dt()
    }
    fn advance(&mut self, seconds: f64) -> u64 {
        VehicleSim::advance(self, seconds)
    }
    fn traces(&self) -> Vec<&Trace> {
        vec![self.trace()]
    }
    fn outcome(&self) -> Outcome {
        VehicleSim::outcome(self)
    }
    fn summary(&self) -> Value {
        serde_json::to_value(VehicleSim::summary(self)).unwrap_or(Value::Null)
    }
    fn snapshot(&mut self) -> Value {
        let s = &VehicleSim::run(self).s;
        json!({
            "x": s[ix::X], "y": s[ix::Y], "psi": s[ix::PSI], "delta": s[ix::DELTA],
        })
    }
    fn info(&self) -> Value {
        let m = self.model();
        let c = &m.body.car;
        json!({
            "regions": m.body.road.regions(),
            "cones": m.lanes().map(|l| l.cones()),
            "lane_path": m.lanes().map(|l| {
                (0..=80).map(|i| {
                    let x = l.start - 10.0 + i as f64 * (l.end() - l.start + 20.0) / 80.0;
                    [x, l.centre_y(x)]
                }).collect::<Vec<_>>()
            }),
            "car": {
                "length": c.length, "width": c.width, "a": c.a, "b": c.b,
                "track_front": c.track_front, "track_rear": c.track_rear,
                "wheel_radius": c.wheel_radius,
            },
            "manoeuvre": m.manoeuvre.kind(),
        })
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}
