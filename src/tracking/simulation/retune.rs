//! Live changes of a running tracking simulation: a gain, the disturbance, the reference or
//! the end time take effect from the current state (the plant's, the parameters' and the
//! estimator's), so a student sees the loop answer the change.

use super::TrackingSim;
use crate::tracking::config::TrackingModel;

impl TrackingSim {
    /// Takes the settings of `model`, built from a configuration that differs from the
    /// running one at [`crate::tracking::lab::LIVE`] paths alone (the lab's session checks that), from the current
    /// state on.
    ///
    /// The law, the disturbance and the reference come from `model`; the state `y`
    /// (plant, reference model, theta), the estimator, a network's units, the trace and the
    /// metrics carry on. The envelope of Theorem 1/2 restarts at this instant from the
    /// current sigma, since (31)/(49) hold from the time mu and eps were last set.
    pub fn retune(&mut self, model: TrackingModel) {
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
    }
}
