//! The tracking lab (report section 4) as a lab: its name, its live fields, its schema, its
//! presets and how it starts from its built model, and its simulation behind [`Lab`].

use std::any::Any;

use serde_json::Value;

use super::config::{TrackingConfig, TrackingModel};
use super::TrackingSim;
use crate::error::ConfigError;
use crate::form::LabSchema;
use crate::lab::{Lab, LabDef, Preset};
use crate::outcome::Outcome;
use crate::trace::Trace;

/// The fields a running tracking simulation takes without a restart (a path holds the paths
/// inside it). The rest (the law, the plant, the approximator, the sensor, the step, the
/// parameters' start and bounds) shape the state itself and need a restart.
pub const LIVE: [&str; 17] = [
    "controller.mu",
    "controller.s",
    "controller.gamma_f",
    "controller.gamma_g",
    "controller.d_f",
    "controller.d_g",
    "controller.g_lower",
    "controller.eps1",
    "controller.eps2",
    "controller.eps3",
    "controller.eps4",
    "controller.d",
    "controller.u_max",
    "controller.anti_windup",
    "disturbance",
    "reference",
    "t_end",
];

/// The tracking lab.
#[derive(Clone, Copy, Debug)]
pub struct TrackingLab;

impl LabDef for TrackingLab {
    const NAME: &'static str = "tracking";
    const TITLE: &'static str = "Tracking lab";
    const LIVE: &'static [&'static str] = &LIVE;
    type Config = TrackingConfig;
    type Model = TrackingModel;
    type Sim = TrackingSim;
    fn schema() -> LabSchema {
        super::schema::schema()
    }
    fn presets() -> Vec<Preset<TrackingConfig>> {
        super::catalogue::all()
    }
    fn build(config: &TrackingConfig) -> Result<TrackingModel, ConfigError> {
        config.build()
    }
    fn start(model: TrackingModel) -> TrackingSim {
        TrackingSim::from_model(model)
    }
    fn retune(sim: &mut TrackingSim, model: TrackingModel, _changed: &[String]) {
        sim.retune(model)
    }
}

/// NaN (no estimate) as JSON null inside a curve, which the charts draw as a gap.
fn finite(v: Vec<f64>) -> Vec<Option<f64>> {
    v.into_iter().map(|x| x.is_finite().then_some(x)).collect()
}

impl Lab for TrackingSim {
    fn name(&self) -> &'static str {
        TrackingLab::NAME
    }
    fn step(&mut self) {
        TrackingSim::step(self)
    }
    fn finished(&self) -> bool {
        TrackingSim::finished(self)
    }
    fn time(&self) -> f64 {
        TrackingSim::time(self)
    }
    fn t_end(&self) -> f64 {
        TrackingSim::t_end(self)
    }
    fn step_seconds(&self) -> f64 {
        self.dt()
    }
    fn advance(&mut self, seconds: f64) -> u64 {
        TrackingSim::advance(self, seconds)
    }
    fn traces(&self) -> Vec<&Trace> {
        vec![self.trace()]
    }
    fn outcome(&self) -> Outcome {
        TrackingSim::outcome(self)
    }
    fn summary(&self) -> Value {
        serde_json::to_value(TrackingSim::summary(self)).unwrap_or(Value::Null)
    }
    fn snapshot(&mut self) -> Value {
        if self.theta_f().is_empty() {
            return Value::Null;
        }
        let c = self.learned_curve(121);
        let [x, x_dot] = self.state();
        serde_json::json!({
            "state": [x, x_dot],
            "learned": {
                "x": c.x, "x_dot": c.x_dot, "f_true": c.f_true, "f_hat": finite(c.f_hat),
                "g_true": c.g_true, "g_hat": finite(c.g_hat),
            },
            // A network's units (none for the fuzzy system) and when a growing one added them.
            "centres": self.centres(),
            "widths": self.widths(),
            "added_at": self.units_added_at(),
        })
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
    fn complete(&mut self) -> bool {
        self.complete_fit()
    }
    fn pending(&self) -> bool {
        self.fit_pending()
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}
