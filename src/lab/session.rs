//! A run of one lab with the configuration it was started from: the simulation keeps no
//! configuration, the session holds it and diffs a live change against it.

use std::any::Any;

use super::live::live_changes;
use super::{Lab, LabDef};
use crate::error::ConfigError;

/// A running lab behind one object-safe interface, whichever lab it is.
pub trait Running {
    /// The simulation.
    fn sim(&self) -> &dyn Lab;
    /// The simulation, mutable.
    fn sim_mut(&mut self) -> &mut dyn Lab;
    /// The configuration it runs (the lab's own type).
    fn config(&self) -> &dyn Any;
    /// Takes `config` (the lab's own configuration type) from the current state on and
    /// returns the paths that changed; refused with a named error, the run as it was, when
    /// `config` is another lab's, invalid, or changes a field that needs a restart.
    fn retune(&mut self, config: &dyn Any) -> Result<Vec<String>, ConfigError>;
}

/// A lab's simulation with the configuration it runs.
pub struct Session<L: LabDef> {
    config: L::Config,
    sim: L::Sim,
}

impl<L: LabDef> Session<L> {
    /// Validates `config` into its model and starts the run at `t = 0`.
    pub fn new(config: &L::Config) -> Result<Self, ConfigError> {
        let model = L::build(config)?;
        Ok(Self {
            config: config.clone(),
            sim: L::start(model),
        })
    }

    /// The simulation.
    pub fn simulation(&self) -> &L::Sim {
        &self.sim
    }

    /// Takes `config` from the current state on (see [`Running::retune`]).
    pub fn retune_to(&mut self, config: &L::Config) -> Result<Vec<String>, ConfigError> {
        let model = L::build(config)?;
        let changed = live_changes(&self.config, config, L::LIVE)?;
        if !changed.is_empty() {
            L::retune(&mut self.sim, model, &changed);
            self.config = config.clone();
        }
        Ok(changed)
    }
}

impl<L: LabDef> Running for Session<L> {
    fn sim(&self) -> &dyn Lab {
        &self.sim
    }
    fn sim_mut(&mut self) -> &mut dyn Lab {
        &mut self.sim
    }
    fn config(&self) -> &dyn Any {
        &self.config
    }
    fn retune(&mut self, config: &dyn Any) -> Result<Vec<String>, ConfigError> {
        match config.downcast_ref::<L::Config>() {
            Some(c) => self.retune_to(c),
            None => Err(ConfigError::new(
                "lab",
                format!("must stay {} while running", L::NAME),
            )),
        }
    }
}
