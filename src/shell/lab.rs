//! The one interface every lab's simulation offers, so that the run, the CLI, the wasm
//! binding and the tests drive every lab the same way.

use std::any::Any;

use serde_json::Value;

use crate::abs::AbsSim;
use crate::error::ConfigError;
use crate::outcome::Outcome;
use crate::shell::config::LabConfig;
use crate::trace::Trace;
use crate::tracking::TrackingSim;
use crate::vss::VssSim;

/// A simulation of one lab, stepped by its owner.
pub trait Lab: Any {
    /// The lab's name in configurations (`tracking`, `abs`, `vss`).
    fn name(&self) -> &'static str;
    /// One step (an integration step; a discrete step in the VSS lab); nothing once finished.
    fn step(&mut self);
    /// True once the run has ended, whichever way.
    fn finished(&self) -> bool;
    /// Simulated time, s.
    fn time(&self) -> f64;
    /// The longest the run can last, s.
    fn t_end(&self) -> f64;
    /// The simulated time one [`Lab::step`] covers, s (the integration step; the VSS lab's
    /// sampling period).
    fn step_seconds(&self) -> f64;
    /// Steps until simulated time has grown by `seconds` or the run ends; returns the steps.
    fn advance(&mut self, seconds: f64) -> u64;
    /// Up to `n` steps; returns how many. A default method is compiled for each lab, so the
    /// loop calls the lab's own `step` directly, with one virtual call per batch.
    fn steps(&mut self, n: u64) -> u64 {
        let mut taken = 0;
        while taken < n && !self.finished() {
            self.step();
            taken += 1;
        }
        taken
    }
    /// Runs to the end (one virtual call for the whole run, as [`Lab::steps`]).
    fn run(&mut self) {
        while !self.finished() {
            self.step();
        }
    }
    /// Every trace of the run, the main one first.
    fn traces(&self) -> Vec<&Trace>;
    /// How the run ended, or `Running`.
    fn outcome(&self) -> Outcome;
    /// The summary metrics so far, as a JSON object (with the outcome in it).
    fn summary(&self) -> Value;
    /// What the page draws beside the trace at this instant (the tracking lab's learned
    /// functions, the ABS car's position); null when there is nothing.
    fn snapshot(&mut self) -> Value {
        Value::Null
    }
    /// What does not change during the run (the ABS road); null when there is nothing.
    fn info(&self) -> Value {
        Value::Null
    }
    /// Takes `config`'s settings from the current state on, without a restart (see
    /// [`crate::shell::live`]); refused with a named error, the run as it was, when `config` is
    /// another lab's, invalid, or changes a field that needs a restart.
    fn retune(&mut self, config: &LabConfig) -> Result<(), ConfigError> {
        let _ = config;
        Err(ConfigError::new(
            "",
            format!(
                "the {} lab changes its settings only with a restart",
                self.name()
            ),
        ))
    }
    /// For lab-specific accessors.
    fn as_any(&self) -> &dyn Any;
    /// For lab-specific accessors.
    fn as_any_mut(&mut self) -> &mut dyn Any;
}

fn json<T: serde::Serialize>(value: T) -> Value {
    serde_json::to_value(value).unwrap_or(Value::Null)
}

impl Lab for TrackingSim {
    fn name(&self) -> &'static str {
        "tracking"
    }
    fn retune(&mut self, config: &LabConfig) -> Result<(), ConfigError> {
        match config {
            LabConfig::Tracking(c) => TrackingSim::retune(self, c),
            other => Err(ConfigError::new(
                "lab",
                format!("must stay tracking while running, got {}", other.lab()),
            )),
        }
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
        json(TrackingSim::summary(self))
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
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}

/// NaN (no estimate) as JSON null inside a curve, which the charts draw as a gap.
fn finite(v: Vec<f64>) -> Vec<Option<f64>> {
    v.into_iter().map(|x| x.is_finite().then_some(x)).collect()
}

impl Lab for AbsSim {
    fn name(&self) -> &'static str {
        "abs"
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
        json(AbsSim::summary(self))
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
                    let slip = crate::abs::friction::builtin_grid();
                    let mu: Vec<f64> = slip
                        .iter()
                        .map(|&s| crate::abs::friction::burckhardt(f.coefficients, s))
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

impl Lab for VssSim {
    fn name(&self) -> &'static str {
        "vss"
    }
    fn retune(&mut self, config: &LabConfig) -> Result<(), ConfigError> {
        match config {
            LabConfig::Vss(c) => VssSim::retune(self, c),
            other => Err(ConfigError::new(
                "lab",
                format!("must stay vss while running, got {}", other.lab()),
            )),
        }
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
        json(VssSim::summary(self))
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}
