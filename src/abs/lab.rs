//! The ABS lab (report section 3) as a lab: its name, its schema, its presets and how it
//! starts from its built model, and its simulation behind [`Lab`]. It takes no live change: a
//! stop is short and every setting shapes the wheel's state.

use std::any::Any;

use serde_json::Value;

use super::config::{AbsConfig, AbsModel};
use super::AbsSim;
use crate::error::ConfigError;
use crate::form::LabSchema;
use crate::lab::{Lab, LabDef, Preset};
use crate::outcome::Outcome;
use crate::trace::Trace;

/// The ABS lab.
#[derive(Clone, Copy, Debug)]
pub struct AbsLab;

impl LabDef for AbsLab {
    const NAME: &'static str = "abs";
    const TITLE: &'static str = "ABS lab";
    const LIVE: &'static [&'static str] = &[];
    type Config = AbsConfig;
    type Model = AbsModel;
    type Sim = AbsSim;
    fn schema() -> LabSchema {
        super::schema::schema()
    }
    fn presets() -> Vec<Preset<AbsConfig>> {
        super::catalogue::all()
    }
    fn build(config: &AbsConfig) -> Result<AbsModel, ConfigError> {
        config.build()
    }
    fn start(model: AbsModel) -> AbsSim {
        AbsSim::from_model(model)
    }
}

impl Lab for AbsSim {
    fn name(&self) -> &'static str {
        AbsLab::NAME
    }
    fn step(&mut self) {
        AbsSim::step(self)
    }
    fn finished(&self) -> bool {
        AbsSim::finished(self)
    }
    fn time(&self) -> f64 {
        AbsSim::time(self)
    }
    fn t_end(&self) -> f64 {
        self.t_max()
    }
    fn step_seconds(&self) -> f64 {
        self.dt()
    }
    fn advance(&mut self, seconds: f64) -> u64 {
        AbsSim::advance(self, seconds)
    }
    fn traces(&self) -> Vec<&Trace> {
        vec![self.trace()]
    }
    fn outcome(&self) -> Outcome {
        AbsSim::outcome(self)
    }
    fn summary(&self) -> Value {
        serde_json::to_value(AbsSim::summary(self)).unwrap_or(Value::Null)
    }
    fn snapshot(&mut self) -> Value {
        let (x, v) = self.position_speed();
        // Per wheel, the fitted friction curve on the built-in slip grid, for the page to draw
        // over the true one (null for a law that does not fit).
        let fitted: Vec<Value> = self
            .fitted_curves()
            .into_iter()
            .map(|f| match f {
                Some(f) => {
                    let slip = super::friction::builtin_grid();
                    let mu: Vec<f64> = slip
                        .iter()
                        .map(|&s| super::friction::burckhardt(f.coefficients, s))
                        .collect();
                    serde_json::json!({
                        "slip": slip,
                        "mu": mu,
                        "coefficients": f.coefficients,
                        "optimum_slip": f.optimum_slip,
                    })
                }
                None => Value::Null,
            })
            .collect();
        serde_json::json!({ "x": x, "v": v, "fitted": fitted })
    }
    fn info(&self) -> Value {
        serde_json::json!({
            "segments": self.road().views(),
            "ideal_distance_m": self.ideal_distance(),
            "dead_time_bound_m": self.dead_time_bound(),
        })
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}
