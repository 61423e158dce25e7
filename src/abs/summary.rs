//! Summary metrics of a braking run, per run and per wheel unit.

use serde::Serialize;

use crate::outcome::Outcome;

/// Slip at and above which a wheel counts as locked.
pub const LOCK_SLIP: f64 = 0.99;

/// Metrics of one wheel unit.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct WheelSummary {
    /// `wheel`, `front` or `rear`.
    pub name: String,
    /// Time average of `mu_used / mu_peak` while ABS is active (above the cut-out speed);
    /// null before the first active step.
    pub mean_mu_utilisation: Option<f64>,
    /// Time the wheel spent locked (slip >= [`LOCK_SLIP`]) above the cut-out speed, s; null if never.
    pub lock_time_s: Option<f64>,
    /// Pressure release cycles (falls of more than 2 % of `p_max` after a rise).
    pub abs_cycles: u32,
    /// Cycles per second of ABS-active braking; null before the first active step.
    pub abs_frequency_hz: Option<f64>,
    /// Largest `lambda - lambda*` above the cut-out speed (the controller's target, or the
    /// surface's optimum for a law without one).
    pub max_slip_overshoot: f64,
    /// The surface identification's final answer, when the law identifies.
    pub identified_surface: Option<String>,
    /// The final target slip, when the law has one.
    pub final_target_slip: Option<f64>,
    /// The Burckhardt coefficients `[c1, c2, c3]` the identification fitted, when it fits.
    pub fitted_curve: Option<[f64; 3]>,
    /// The optimum slip of the fitted curve, when it fits.
    pub fitted_optimum_slip: Option<f64>,
    /// Identification by fit: true when the fitted curve steered the target at the end, false
    /// when the nearest built-in surface did (`identified_surface`); null for the catalogue
    /// method and the other laws.
    pub fit_steers: Option<bool>,
    /// When the low-speed hold took over this wheel, s; null when it did not (or is off).
    pub hold_since_s: Option<f64>,
}

/// Metrics of a whole run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AbsSummary {
    /// How the run ended: `completed` when the car stopped, `stopped_at_limit` at `t_max`.
    pub outcome: Outcome,
    /// True when the car stopped before `t_max`.
    pub stopped: bool,
    /// Distance travelled so far, m.
    pub distance_m: f64,
    /// Distance to the stop, m; null when the car has not stopped.
    pub stopping_distance_m: Option<f64>,
    /// Time to the stop, s; null when the car has not stopped.
    pub stopping_time_s: Option<f64>,
    /// Physical-limit distance with every wheel at the peak of the surface under it, m.
    pub ideal_distance_m: f64,
    /// `stopping_distance_m / ideal_distance_m`; null when the car has not stopped.
    pub ratio_to_ideal: Option<f64>,
    /// The least distance any law can stop in with the run's transport delay `T_d`: for `T_d`
    /// the car slows by its resistances alone (no command acts before), then at best as in
    /// `ideal_distance_m`. A bound of the plant, not of the law.
    pub dead_time_bound_m: f64,
    /// `dead_time_bound_m / ideal_distance_m`: the ratio no law can beat at this `T_d`.
    pub dead_time_bound_ratio: f64,
    /// The transport delay in integration steps (`brake.delay / dt`, a whole number).
    pub delay_steps: usize,
    /// The largest error of the estimated vehicle speed at a controller sample while ABS was
    /// active, m/s (null with ideal sensors: nothing is estimated).
    pub estimated_speed_max_error: Option<f64>,
    /// Slip at and above which a wheel counts as locked (for `lock_time_s`).
    pub lock_slip: f64,
    /// Mean over the wheel units; null before the first active step.
    pub mean_mu_utilisation: Option<f64>,
    /// Longest lock of any wheel unit, s; null when none locks.
    pub lock_time_s: Option<f64>,
    /// Most release cycles of any wheel unit.
    pub abs_cycles: u32,
    /// Their frequency, Hz; null before the first active step.
    pub abs_frequency_hz: Option<f64>,
    /// Largest slip overshoot of any wheel unit.
    pub max_slip_overshoot: f64,
    /// Integration steps taken.
    pub steps: u64,
    /// Steps the error control rejected and redid shorter (0 under fixed-step RK4).
    pub rejected_steps: u64,
    /// The smallest step taken, s (`dt` under RK4; a step cut short by a breakpoint is not
    /// counted; null before the first).
    pub smallest_step_s: Option<f64>,
    /// Per wheel unit.
    pub wheels: Vec<WheelSummary>,
}

/// Running metrics of one wheel unit.
#[derive(Clone, Debug, Default)]
pub struct WheelMetrics {
    util_integral: f64,
    active_time: f64,
    lock_time: f64,
    cycles: u32,
    falling: bool,
    extreme: f64,
    max_overshoot: f64,
}

impl WheelMetrics {
    /// Accounts for a step of `dt` while ABS is active, at slip `slip` with friction `mu` on a
    /// surface peaking at `mu_peak`, target `target` and pressure `p` (hysteresis `h` bar).
    #[allow(clippy::too_many_arguments)]
    pub fn on_step(
        &mut self,
        dt: f64,
        slip: f64,
        mu: f64,
        mu_peak: f64,
        target: f64,
        p: f64,
        h: f64,
    ) {
        self.active_time += dt;
        if mu_peak > 0.0 {
            self.util_integral += dt * mu / mu_peak;
        }
        if slip >= LOCK_SLIP {
            self.lock_time += dt;
        }
        self.max_overshoot = self.max_overshoot.max(slip - target);
        if self.falling {
            if p < self.extreme {
                self.extreme = p;
            } else if p > self.extreme + h {
                self.falling = false;
                self.extreme = p;
            }
        } else if p > self.extreme {
            self.extreme = p;
        } else if p < self.extreme - h {
            self.cycles += 1;
            self.falling = true;
            self.extreme = p;
        }
    }

    /// The wheel's summary.
    pub fn summary(&self, name: &str) -> WheelSummary {
        let active = self.active_time;
        WheelSummary {
            name: name.to_string(),
            mean_mu_utilisation: (active > 0.0).then(|| self.util_integral / active),
            lock_time_s: (self.lock_time > 0.0).then_some(self.lock_time),
            abs_cycles: self.cycles,
            abs_frequency_hz: (active > 0.0).then(|| self.cycles as f64 / active),
            max_slip_overshoot: self.max_overshoot,
            identified_surface: None,
            final_target_slip: None,
            fitted_curve: None,
            fitted_optimum_slip: None,
            fit_steers: None,
            hold_since_s: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_release_cycles_with_hysteresis() {
        let mut w = WheelMetrics::default();
        // Three rises and falls of 20 bar, with 1-bar ripple that must not count.
        for k in 0..3000 {
            let phase = (k % 1000) as f64 / 1000.0;
            let tri = if phase < 0.5 { phase } else { 1.0 - phase };
            let ripple = if k % 2 == 0 { 0.5 } else { -0.5 };
            w.on_step(1e-3, 0.1, 0.9, 1.0, 0.15, 60.0 + 40.0 * tri + ripple, 4.0);
        }
        let s = w.summary("wheel");
        assert_eq!(s.abs_cycles, 3);
        assert!((s.abs_frequency_hz.unwrap() - 1.0).abs() < 1e-9);
        assert!((s.mean_mu_utilisation.unwrap() - 0.9).abs() < 1e-12);
        assert_eq!(s.lock_time_s, None);
        assert_eq!(
            s.max_slip_overshoot, 0.0,
            "the slip never passed its target"
        );
    }
}
