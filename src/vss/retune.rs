//! Live changes of a running discrete VSS simulation: the law's gains, the bound on |u|, the
//! disturbance and the number of steps take effect from the current state x_k.

use super::config::VssConfig;
use super::simulation::VssSim;
use crate::error::ConfigError;
use crate::shell::live::live_changes;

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

impl VssSim {
    /// Takes `config`'s settings from step k on; refused, with the run as it was, when
    /// `config` is invalid or changes a field outside [`LIVE`].
    pub fn retune(&mut self, config: &VssConfig) -> Result<(), ConfigError> {
        if live_changes(self.config(), config, &LIVE)?.is_empty() {
            return Ok(());
        }
        let model = config.build()?;
        self.take_live(model);
        self.set_config(config.clone());
        Ok(())
    }
}
