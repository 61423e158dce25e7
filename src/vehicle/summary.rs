//! The vehicle run's summary: each key null when not reached (docs/summary.md).

use serde::Serialize;

use super::fmvss::SwdRun;
use crate::outcome::Outcome;
use crate::trace::Trace;

/// The FMVSS 126 table of a sine with dwell.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FmvssTable {
    /// `A`, deg.
    pub a_deg: f64,
    /// True when `A` was measured on this car by a slowly increasing steer.
    pub a_measured: bool,
    /// The amplitude of the run the trace shows, deg.
    pub shown_amplitude_deg: f64,
    /// One row per run (amplitude and direction), in the order of the amplitudes.
    pub runs: Vec<SwdRun>,
    /// True when every run of the series passes; null until the series has run (or with it
    /// off).
    pub pass: Option<bool>,
    /// How many runs fail so far.
    pub failed_runs: usize,
    /// The largest yaw-rate ratio 1.0 s after the completion of steer so far (null before one
    /// is measured).
    pub worst_yaw_ratio_1_0s: Option<f64>,
}

/// Summary metrics of a vehicle run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct VehicleSummary {
    /// How the run ended.
    pub outcome: Outcome,
    /// The manoeuvre's kind.
    pub manoeuvre: &'static str,
    /// Steps of the shown run.
    pub steps: u64,
    /// The step, s.
    pub dt: f64,
    /// The method (`rk4`).
    pub integrator: &'static str,
    /// The most RK4 sub-steps a step took for the wheels' spin mode (1: none).
    pub substeps_max_used: u32,
    /// Yaw rate of a run that ends steady (its last 0.5 s within 0.5 %), rad/s.
    pub steady_yaw_rate: Option<f64>,
    /// Sideslip then, rad.
    pub steady_sideslip: Option<f64>,
    /// Lateral acceleration then, m/s^2.
    pub steady_lateral_accel: Option<f64>,
    /// Largest |r|, rad/s.
    pub max_abs_yaw_rate: Option<f64>,
    /// Distance travelled from the pedal's start to the stop (speed under `v_stop`), m.
    pub stopping_distance_m: Option<f64>,
    /// Heading at the end less heading at the start, deg.
    pub heading_change_deg: Option<f64>,
    /// Largest distance of the centre of gravity from the intended path, m (a manoeuvre with
    /// one).
    pub lateral_deviation_m: Option<f64>,
    /// Largest distance of a body corner outside ISO 3888-2's lanes, m (0: no cone hit).
    pub lane_excursion_m: Option<f64>,
    /// When the car came to rest (its speed under `v_stop`), s; null when it did not.
    pub stopped_at_s: Option<f64>,
    /// Speed at the end, km/h.
    pub final_speed_kmh: f64,
    /// The sine with dwell's FMVSS 126 table.
    pub fmvss: Option<FmvssTable>,
    /// The split-friction table's rows so far (null when it is off).
    pub split_mu_table: Option<Vec<super::split_mu::SplitMuRow>>,
    /// True when the four-wheel ABS ran.
    pub abs: bool,
    /// The ESC's measures of the shown run (null without ESC).
    pub esc: Option<EscSummary>,
    /// Largest `|beta_hat - beta|` of the ESC's sideslip while it worked, rad (null without
    /// ESC).
    pub max_abs_sideslip_estimation_error: Option<f64>,
}

/// What the shown run measured of its ESC.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EscSummary {
    /// The law (`pid`, `fuzzy`, `rbf`, `self_organising`: controller II with that
    /// approximator).
    pub law: super::esc::EscKind,
    /// The approximator's units at the end (controller II).
    pub units_final: Option<usize>,
    /// Where the sideslip the reference and the law read came from.
    pub sideslip_source: super::esc::sideslip::SideslipSource,
    /// Time the sliding-mode observer's model was lost (its correction held at its bound past
    /// `esc.sideslip.lost_after_s`) and the sideslip came from the kinematic relation, s; null
    /// for the other sources.
    pub sideslip_model_lost_s: Option<f64>,
    /// Largest `|r - r_ref|` while the unit worked, rad/s.
    pub max_abs_yaw_error: f64,
    /// Largest `|sigma|` while the unit worked, rad/s.
    pub max_abs_sigma: f64,
    /// Theorem 2's bound on `|sigma|` at the end, rad/s (controller II; null for the PID).
    pub bound_final: Option<f64>,
    /// Samples past the bound while its assumptions held (controller II; null for the PID).
    pub bound_violations: Option<usize>,
    /// Time the law asked more than the actuator's limit, s: Theorem 2 assumes the moment it
    /// asks is made, so the bound is not checked then.
    pub saturated_s: f64,
    /// The ESC's brake pressures integrated, bar s.
    pub brake_bar_s: f64,
    /// Time the unit worked with the yaw error within its threshold (no moment made, the
    /// bound not checked), s.
    pub idle_s: f64,
    /// Samples checked against the bound (controller II; null for the PID).
    pub bound_checked: Option<usize>,
    /// What controller II learnt of the moment's effect: `g_hat = theta_g^T xi` at the end,
    /// 1/(kg m^2) (null for the PID).
    pub g_hat_final: Option<f64>,
    /// Its least and largest values while the unit worked.
    pub g_hat_range: Option<[f64; 2]>,
    /// `1/I_z`, the `g` of a moment made in full, 1/(kg m^2).
    pub g_nominal: f64,
}

/// The steady values `(r, beta, a_y)` of a trace whose last 0.5 s hold r, beta and a_y within
/// 0.5 % of their means (plus 1e-4 absolute); None otherwise.
pub fn steady(trace: &Trace) -> Option<(f64, f64, f64)> {
    let t = trace.column_by_name("t")?;
    let end = *t.last()?;
    let from = t.iter().position(|&x| x >= end - 0.5)?;
    if end - t[from] < 0.25 || t[0] > end - 0.5 {
        return None;
    }
    let mut out = [0.0; 3];
    for (k, name) in ["r", "beta", "a_y"].iter().enumerate() {
        let c = &trace.column_by_name(name)?[from..];
        let mean = c.iter().sum::<f64>() / c.len() as f64;
        let spread = c.iter().fold(0.0_f64, |m, v| m.max((v - mean).abs()));
        if spread > 0.005 * mean.abs() + 1e-4 {
            return None;
        }
        out[k] = mean;
    }
    Some((out[0], out[1], out[2]))
}
