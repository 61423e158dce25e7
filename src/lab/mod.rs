//! What a lab is, below every lab: the [`Lab`] interface its simulation offers, the
//! [`LabDef`] that describes the lab (its name, configuration, schema, presets, live fields
//! and how it starts from its built model), the [`Preset`] it lists, and the [`Session`] that
//! runs it and holds its configuration for live changes ([`live`]).
//!
//! A lab implements both traits in its own folder (`src/<lab>/lab.rs`); the shell's registry
//! lists the labs, one line each, and nothing else names them.

pub mod live;
mod session;

use std::any::Any;

use serde::de::DeserializeOwned;
use serde::Serialize;
use serde_json::Value;

use crate::error::ConfigError;
use crate::form::LabSchema;
use crate::outcome::Outcome;
use crate::trace::Trace;

pub use session::{Running, Session};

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
    /// Computes what the summary was left to wait for (the tracking lab's best fit, when
    /// [`crate::tracking::defer_fits`] put it off); true when there was something.
    fn complete(&mut self) -> bool {
        false
    }
    /// True while the summary waits for [`Lab::complete`].
    fn pending(&self) -> bool {
        false
    }
    /// For lab-specific accessors.
    fn as_any(&self) -> &dyn Any;
    /// For lab-specific accessors.
    fn as_any_mut(&mut self) -> &mut dyn Any;
}

/// A lab: everything the shell, the CLI, the wasm binding and the page need to know of it.
/// Every lab starts the same way: [`LabDef::build`] validates the configuration into the
/// complete model, [`LabDef::start`] sets up the run of that model at `t = 0`.
pub trait LabDef: 'static {
    /// Its name in configurations, links and on the CLI (`"lab": "tracking"`).
    const NAME: &'static str;
    /// Its title on the page's tab and in its form (`"Tracking lab"`).
    const TITLE: &'static str;
    /// The fields a running simulation takes from its current state (a path holds the paths
    /// inside it); empty for a lab that restarts on any change.
    const LIVE: &'static [&'static str];
    /// Its configuration (serde; validated by `build`).
    type Config: Clone + std::fmt::Debug + PartialEq + Serialize + DeserializeOwned + 'static;
    /// The validated, complete model a configuration builds.
    type Model;
    /// Its simulation.
    type Sim: Lab;
    /// The form schema, without the live marks ([`LabDef::schema_live`] adds them).
    fn schema() -> LabSchema;
    /// Its presets, in the order the page lists them.
    fn presets() -> Vec<Preset<Self::Config>>;
    /// Validates `config` into the complete model, or the first error, naming its field.
    fn build(config: &Self::Config) -> Result<Self::Model, ConfigError>;
    /// The run of a validated model at `t = 0`.
    fn start(model: Self::Model) -> Self::Sim;
    /// Takes the settings of `model` (built from a configuration that differs from the
    /// running one at [`LabDef::LIVE`] paths alone, listed in `changed`) from the current
    /// state on. A lab without live fields never gets here.
    fn retune(sim: &mut Self::Sim, model: Self::Model, changed: &[String]) {
        let _ = (sim, model, changed);
    }
    /// The schema with each field marked live when the lab takes it while running.
    fn schema_live() -> LabSchema {
        let mut schema = Self::schema();
        schema.lab = Self::NAME;
        for f in &mut schema.fields {
            f.live = live::is_live(Self::LIVE, f.path);
        }
        schema
    }
}

/// A named configuration of a lab.
#[derive(Clone, Debug, Serialize)]
pub struct Preset<C> {
    /// Name used on the CLI and in page URLs.
    pub name: String,
    /// One line: what it shows, with the report's equation numbers.
    pub description: String,
    /// The configuration.
    pub config: C,
    /// The group the page lists it under (the report's examples, a surface, a plant).
    pub group: String,
}

impl<C> Preset<C> {
    /// A preset called `name`, listed under `group`.
    pub fn new(
        name: impl Into<String>,
        group: impl Into<String>,
        description: impl Into<String>,
        config: C,
    ) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            config,
            group: group.into(),
        }
    }

    /// The same preset with its configuration mapped (into the shell's tagged one).
    pub fn map<D>(self, f: impl FnOnce(C) -> D) -> Preset<D> {
        Preset {
            name: self.name,
            description: self.description,
            config: f(self.config),
            group: self.group,
        }
    }
}
