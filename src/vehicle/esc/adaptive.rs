//! Controller II (44)/(50) of the tracking lab on the yaw: the yaw rate's tracking error in the
//! report's form, `x = [psi, r]`, `psi'' = r' = f(x) + g M_z`, with `f` (the tyres' yaw moment
//! over `I_z`: cornering stiffnesses and friction unknown) and `g` (`1/I_z` times how much of
//! the asked moment the braked tyres make) both unknown. The law is the tracking lab's own
//! [`FuzzyUnknownG`], with any of its approximators (the fuzzy system, an RBF network, the
//! self-organising network) over the inputs `(beta, r)`; the ESC unit samples it and takes the
//! adaptation law (48) by an Euler step per sample, kept in the bounds of the projection (14).
//!
//! ```text
//! e = [int (r - r_ref), r - r_ref],  sigma = lambda e_0 + e_1,  x_d'' = r_ref'
//! ```

use crate::basis::NoRuleFires;
use crate::tracking::controller::{AdaptationRates, ControlInput, ControlOutput, FuzzyUnknownG};

/// The adaptive yaw law in a run.
#[derive(Clone, Debug)]
pub struct AdaptiveYaw {
    /// The law.
    pub law: FuzzyUnknownG,
    theta_f: Vec<f64>,
    theta_g: Vec<f64>,
    rate_f: Vec<f64>,
    rate_g: Vec<f64>,
    bounds: [[f64; 2]; 2],
    /// The approximator's input domain `[beta, r]`: the inputs are held inside it.
    domain: [[f64; 2]; 2],
    integral: f64,
}

impl AdaptiveYaw {
    /// The law with its parameters at `theta0 = [theta_f0, theta_g0]` within `bounds`; `domain`
    /// is the approximator's input box.
    pub fn new(
        law: FuzzyUnknownG,
        theta0: [f64; 2],
        bounds: [[f64; 2]; 2],
        domain: [[f64; 2]; 2],
    ) -> Self {
        let n = law.approx.capacity();
        Self {
            law,
            theta_f: vec![theta0[0]; n],
            theta_g: vec![theta0[1]; n],
            rate_f: vec![0.0; n],
            rate_g: vec![0.0; n],
            bounds,
            domain,
            integral: 0.0,
        }
    }

    /// The moment after a sample of `dt` at sideslip `beta`, yaw rate `r`, yaw-rate error `e`
    /// and the reference's rate `r_ref'`, with the saturation's part `chi` of `sigma`; the
    /// parameters then step by their rates.
    pub fn moment(
        &mut self,
        beta: f64,
        r: f64,
        e: f64,
        r_ref_dot: f64,
        dt: f64,
    ) -> Result<ControlOutput, NoRuleFires> {
        self.integral += e * dt;
        let x = [
            beta.clamp(self.domain[0][0], self.domain[0][1]),
            r.clamp(self.domain[1][0], self.domain[1][1]),
        ];
        // A self-organising network may add a unit at the current inputs.
        if self.law.approx.wants_unit(&x, e) {
            let from = self.law.approx.units();
            if self.law.approx.add_unit(&x).is_some() {
                self.law.units_changed(from, from + 1);
            }
        }
        self.rate_f.iter_mut().for_each(|v| *v = 0.0);
        self.rate_g.iter_mut().for_each(|v| *v = 0.0);
        let input = ControlInput {
            x,
            e: [self.integral, e],
            xd_n: r_ref_dot,
            theta_f: &self.theta_f[..],
            theta_g: &self.theta_g[..],
            chi: 0.0,
        };
        let mut rates = AdaptationRates {
            theta_f: &mut self.rate_f,
            theta_g: &mut self.rate_g,
            touched: &mut (),
        };
        let out = self.law.evaluate_learnt(&input, &mut rates)?;
        // (48) by an Euler step, within the projection's bounds.
        for (t, r) in self.theta_f.iter_mut().zip(&self.rate_f) {
            *t = (*t + dt * r).clamp(self.bounds[0][0], self.bounds[0][1]);
        }
        for (t, r) in self.theta_g.iter_mut().zip(&self.rate_g) {
            *t = (*t + dt * r).clamp(self.bounds[1][0], self.bounds[1][1]);
        }
        Ok(out)
    }

    /// The units in use.
    pub fn units(&self) -> usize {
        self.law.approx.units()
    }
}
