//! A run of any lab behind one interface, so the CLI, the wasm binding and the tests drive
//! every lab the same way: configuration -> simulation -> trace -> summary.

use serde_json::Value;

use super::config::LabConfig;
use crate::error::ConfigError;
use crate::lab::{Lab, Running};
use crate::outcome::Outcome;
use crate::trace::Trace;

/// A simulation of one of the labs, with the configuration it runs (held by the lab's
/// session, which diffs a live change against it).
pub struct LabRun {
    session: Box<dyn Running>,
}

impl std::fmt::Debug for LabRun {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LabRun")
            .field("lab", &self.sim().name())
            .field("time", &self.sim().time())
            .finish()
    }
}

impl LabRun {
    /// Validates `config` and sets up the run.
    pub fn new(config: &LabConfig) -> Result<Self, ConfigError> {
        Ok(Self {
            session: config.start()?,
        })
    }

    /// The lab (`tracking`, `abs`, `vss`).
    pub fn lab(&self) -> &'static str {
        self.sim().name()
    }

    /// The simulation, for lab-specific accessors (`downcast_ref::<AbsSim>()`).
    pub fn sim(&self) -> &dyn Lab {
        self.session.sim()
    }

    /// The simulation, mutable.
    pub fn sim_mut(&mut self) -> &mut dyn Lab {
        self.session.sim_mut()
    }

    /// The simulation as `T`, when it is one.
    pub fn downcast_ref<T: 'static>(&self) -> Option<&T> {
        self.sim().as_any().downcast_ref()
    }

    /// The simulation as `T`, mutable, when it is one.
    pub fn downcast_mut<T: 'static>(&mut self) -> Option<&mut T> {
        self.sim_mut().as_any_mut().downcast_mut()
    }

    /// Takes `config`'s settings from the current state on; refused with a named error, the
    /// run as it was, when `config` is another lab's, invalid, or changes a field that needs
    /// a restart (see [`crate::lab::live`]). Returns the paths that changed.
    pub fn retune(&mut self, config: &LabConfig) -> Result<Vec<String>, ConfigError> {
        if config.lab() != self.lab() {
            return Err(ConfigError::new(
                "lab",
                format!(
                    "must stay {} while running, got {}",
                    self.lab(),
                    config.lab()
                ),
            ));
        }
        self.session.retune(config.inner())
    }

    /// Steps until simulated time has grown by `seconds` or the run ends; returns the steps.
    pub fn advance(&mut self, seconds: f64) -> u64 {
        self.sim_mut().advance(seconds)
    }

    /// Takes up to `n` steps; returns how many.
    pub fn steps(&mut self, n: u64) -> u64 {
        self.sim_mut().steps(n)
    }

    /// Runs to the end.
    pub fn run(&mut self) {
        self.sim_mut().run()
    }

    /// True when the run is over.
    pub fn finished(&self) -> bool {
        self.sim().finished()
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.sim().time()
    }

    /// The longest the run can last, s (`t_end`, the ABS lab's `t_max`, `steps T`).
    pub fn t_end(&self) -> f64 {
        self.sim().t_end()
    }

    /// The simulated time one step covers, s.
    pub fn step_seconds(&self) -> f64 {
        self.sim().step_seconds()
    }

    /// The main trace.
    pub fn trace(&self) -> &Trace {
        self.sim().traces()[0]
    }

    /// Every trace of the run: the main one first, then any other (the VSS lab's continuous
    /// runs).
    pub fn traces(&self) -> Vec<&Trace> {
        self.sim().traces()
    }

    /// How the run ended, or `Running`.
    pub fn outcome(&self) -> Outcome {
        self.sim().outcome()
    }

    /// The summary metrics as a JSON object.
    pub fn summary(&self) -> Value {
        self.sim().summary()
    }

    /// The page's view of this instant (see [`Lab::snapshot`]).
    pub fn snapshot(&mut self) -> Value {
        self.sim_mut().snapshot()
    }

    /// Computes what the summary was left to wait for (see [`Lab::complete`]); true when
    /// there was something.
    pub fn complete(&mut self) -> bool {
        self.sim_mut().complete()
    }

    /// True while the summary waits for [`LabRun::complete`].
    pub fn pending(&self) -> bool {
        self.sim().pending()
    }

    /// What does not change during the run (see [`Lab::info`]).
    pub fn info(&self) -> Value {
        self.sim().info()
    }
}
