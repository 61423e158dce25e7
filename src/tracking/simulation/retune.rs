//! Live changes of a running tracking simulation: a gain, the disturbance, the reference or
//! the end time take effect from the current state (the plant's, the parameters' and the
//! estimator's), so a student sees the loop answer the change.

use super::TrackingSim;
use crate::error::ConfigError;
use crate::shell::live::live_changes;
use crate::tracking::config::TrackingConfig;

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

impl TrackingSim {
    /// Takes `config`'s settings from the current state on. Refused, with the simulation as
    /// it was, when `config` is invalid or changes a field outside [`LIVE`].
    ///
    /// The law, the disturbance and the reference are rebuilt from `config`; the state `y`
    /// (plant, reference model, theta), the estimator, a network's units, the trace and the
    /// metrics carry on. The envelope of Theorem 1/2 restarts at this instant from the
    /// current sigma, since (31)/(49) hold from the time mu and eps were last set.
    pub fn retune(&mut self, config: &TrackingConfig) -> Result<(), ConfigError> {
        let changed = live_changes(self.config.as_deref(), config, &LIVE)?;
        if changed.is_empty() {
            return Ok(());
        }
        let model = config.build()?;
        let units = self.controller.approximator().map(|a| a.units());
        let mut law = model.controller;
        // The units the new law's gains were folded with (a network's first ones).
        let built = law.approximator().map(|a| a.units());
        // The running approximator (a network keeps the units it grew) into the new law,
        // whose gains are then refolded for the units in use.
        if let (Some(running), Some(fresh)) =
            (self.controller.approximator_mut(), law.approximator_mut())
        {
            std::mem::swap(running, fresh);
        }
        if let (Some(built), Some(now)) = (built, units) {
            if built != now {
                law.units_changed(built, now);
            }
        }
        self.controller = law;
        self.dyn_.reference = model.reference;
        self.dyn_.disturbance = model.disturbance;
        self.dyn_.surface = model.surface;
        self.dyn_.u_max = model.u_max;
        self.run.modified_sigma = model.modified_sigma;
        if !self.run.modified_sigma {
            self.dyn_.chi = 0.0;
        }
        self.mu = model.mu;
        self.eps_total = model.eps_total;
        self.d_fg = model.d_fg;
        self.run.t_end = model.t_end;
        self.total_steps = super::steps_for(model.t_end, self.run.dt);
        self.dyn_.held_w = Default::default();
        self.dyn_.held_eta = Default::default();
        if let Some(a) = self.adaptive.as_deref_mut() {
            // A new segment from here: the levels of the new signals, a fresh first stage.
            a.seg_end = a.t;
        }
        // The envelope from now, from the current sigma on the new surface.
        self.sigma0 = self.observe().map_or(self.last.sigma, |s| s.sigma);
        self.bound_from = self.time();
        self.config = Some(Box::new(config.clone()));
        Ok(())
    }
}
