//! The discrete VSS lab (report section 2) as a lab: its name, its live fields, its schema,
//! its presets and how it starts from its built model, and its simulation behind [`Lab`].

use std::any::Any;

use serde_json::Value;

use super::config::{VssConfig, VssModel};
use super::VssSim;
use crate::error::ConfigError;
use crate::form::LabSchema;
use crate::lab::{Lab, LabDef, Preset};
use crate::outcome::Outcome;
use crate::trace::Trace;

/// The fields a running VSS simulation takes without a restart (a path holds the paths
/// inside it); the plant, the surface, the law, the period and x_0 need a restart.
pub const LIVE: [&str; 7] = [
    "controller.q",
    "controller.eps",
    "controller.k",
    "controller.boundary",
    "controller.u_max",
    "disturbance",
    "steps",
];

/// The discrete VSS lab.
#[derive(Clone, Copy, Debug)]
pub struct VssLab;

impl LabDef for VssLab {
    const NAME: &'static str = "vss";
    const TITLE: &'static str = "Discrete VSS lab";
    const LIVE: &'static [&'static str] = &LIVE;
    type Config = VssConfig;
    type Model = VssModel;
    type Sim = VssSim;
    fn schema() -> LabSchema {
        super::schema::schema()
    }
    fn presets() -> Vec<Preset<VssConfig>> {
        super::catalogue::all()
    }
    fn build(config: &VssConfig) -> Result<VssModel, ConfigError> {
        config.build()
    }
    fn start(model: VssModel) -> VssSim {
        VssSim::from_model(model)
    }
    fn retune(sim: &mut VssSim, model: VssModel, _changed: &[String]) {
        sim.retune(model)
    }
}

impl Lab for VssSim {
    fn name(&self) -> &'static str {
        VssLab::NAME
    }
    fn step(&mut self) {
        VssSim::step(self)
    }
    fn finished(&self) -> bool {
        VssSim::finished(self)
    }
    fn time(&self) -> f64 {
        VssSim::time(self)
    }
    fn t_end(&self) -> f64 {
        self.period() * self.steps() as f64
    }
    fn step_seconds(&self) -> f64 {
        self.period()
    }
    fn advance(&mut self, seconds: f64) -> u64 {
        VssSim::advance(self, seconds)
    }
    fn traces(&self) -> Vec<&Trace> {
        let mut out = vec![self.trace()];
        out.extend(self.continuous_trace());
        out
    }
    fn outcome(&self) -> Outcome {
        VssSim::outcome(self)
    }
    fn summary(&self) -> Value {
        serde_json::to_value(VssSim::summary(self)).unwrap_or(Value::Null)
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}
