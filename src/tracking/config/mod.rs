//! Configuration of a tracking-lab run: one JSON document, every field validated.

use serde::{Deserialize, Serialize};

use super::controller::anti_windup::{AntiWindup, Limit};
use super::controller::{Controller, FuzzyKnownG, FuzzyUnknownG, IdealLaw};
use super::plant::Plant;
use super::reference::Reference;
use crate::error::{check, ConfigError};
use crate::fuzzy::FuzzyConfig;
use crate::integrator::{IntegratorConfig, Tolerances};
use crate::tracking::approximator::ApproximatorConfig;
use crate::tracking::estimation::{Estimation, MeasurementConfig};
use crate::tracking::signals::Signal;
use crate::tracking::sliding_surface::SlidingSurface;

mod plant_and_signals;
pub use plant_and_signals::{
    DisturbanceConfig, DisturbanceKind, PlantConfig, PlantKind, ReferenceConfig, ReferenceKind,
};

/// A whole run of the tracking lab.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackingConfig {
    /// Final time `T`, s.
    pub t_end: f64,
    /// Integration step, s (`2e-5` is safe for the report's gains; see docs/references.md).
    pub dt: f64,
    /// Record one trace row every `record_every` steps (the summary's maxima use every step).
    pub record_every: usize,
    /// Seed of the random reference levels and the random disturbance.
    pub seed: u64,
    /// A run stops as diverged when `|x|` or `|x'|` exceeds this.
    pub divergence_limit: f64,
    /// The plant (9).
    pub plant: PlantConfig,
    /// The desired trajectory.
    pub reference: ReferenceConfig,
    /// The disturbance `eta` (10).
    pub disturbance: DisturbanceConfig,
    /// Fuzzy sets of the approximators (shared by `theta_f` and `theta_g`); their domains
    /// are the operating region that an RBF grid spans.
    pub fuzzy: FuzzyConfig,
    /// The approximator `theta^T xi`: the fuzzy system on `fuzzy`, or a network.
    #[serde(default)]
    pub approximator: ApproximatorConfig,
    /// What the controllers see: the state, or the position through a sensor and a
    /// sliding-mode estimator.
    #[serde(default)]
    pub measurement: MeasurementConfig,
    /// The controller.
    pub controller: ControllerConfig,
    /// The integrator: ROS34PW2 to the lab's tolerances (the default), fixed-step RK4 at
    /// `dt`, or Dormand-Prince 5(4) (issue 27).
    #[serde(default = "IntegratorConfig::tracking")]
    pub integrator: IntegratorConfig,
}

/// Which control law.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControllerKind {
    /// The ideal law (17) with the true `f` and `g`.
    Ideal,
    /// Controller I (27): unknown `f`, known `g`.
    FuzzyKnownG,
    /// Controller II (44): unknown `f` and `g`.
    FuzzyUnknownG,
}

/// How the controller meets the plant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControlMode {
    /// Evaluated in every RK4 stage, like the report's Simulink runs.
    Continuous,
    /// Zero-order hold with period `ts`: `u` and the adaptation rates are computed at the
    /// sampling instants from the sampled state and held.
    Sampled,
}

/// The controller's design parameters. Fields a kind does not use are kept but ignored.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerConfig {
    /// Control law.
    pub kind: ControllerKind,
    /// `mu > 0` of (17), (27), (44), 1/s.
    pub mu: f64,
    /// Free coefficients `[s_1, ..., s_{n-1}]` of the surface `s = [s_1 ... 1]`.
    pub s: Vec<f64>,
    /// Adaptation gain `gamma_f > 0`.
    pub gamma_f: f64,
    /// Adaptation gain `gamma_g > 0` (controller II).
    pub gamma_g: f64,
    /// Bounds `[theta_under, theta_bar]` of every component of `theta_f`.
    pub theta_f_bounds: [f64; 2],
    /// Bounds of every component of `theta_g` (controller II); the lower bound must be > 0.
    pub theta_g_bounds: [f64; 2],
    /// Initial value of every component of `theta_f`.
    pub theta_f0: f64,
    /// Initial value of every component of `theta_g`.
    pub theta_g0: f64,
    /// Approximation error bound `d_f` (21).
    pub d_f: f64,
    /// Approximation error bound `d_g` (40).
    pub d_g: f64,
    /// Disturbance bound `d` (10), used when the disturbance is on.
    pub d: f64,
    /// `eps1 > 0`.
    pub eps1: f64,
    /// `eps2 > 0`.
    pub eps2: f64,
    /// `eps3 > 0` (controller I: disturbance term; controller II: `h_g` term).
    pub eps3: f64,
    /// `eps4 > 0` (controller II: disturbance term).
    pub eps4: f64,
    /// Lower bound `g_lower > 0` of `g` (controller II).
    pub g_lower: f64,
    /// Actuator limit: `|u| <= u_max`; `null` for none.
    pub u_max: Option<f64>,
    /// What the adaptation does under the limit: `off`, `freeze` or `modified` (report
    /// section 6).
    #[serde(default)]
    pub anti_windup: AntiWindup,
    /// Continuous or sampled.
    pub mode: ControlMode,
    /// Sampling period (sampled mode), s: a whole number of `dt`.
    pub ts: f64,
}

/// The complete, validated model of a run: everything the simulation reads. Built by
/// [`TrackingConfig::build`]; the simulation never looks at the configuration again.
#[derive(Clone, Debug)]
pub struct TrackingModel {
    /// Final time `T`, s.
    pub t_end: f64,
    /// Integration step, s.
    pub dt: f64,
    /// Steps per recorded trace row.
    pub record_every: usize,
    /// `|x|` or `|x'|` above this stops the run as diverged.
    pub divergence_limit: f64,
    /// Initial plant state `[x(0), x'(0)]`.
    pub x0: [f64; 2],
    /// The plant.
    pub plant: Plant,
    /// The reference.
    pub reference: Reference,
    /// The disturbance signal.
    pub disturbance: Signal,
    /// The controller.
    pub controller: Controller,
    /// The sliding surface `s`.
    pub surface: SlidingSurface,
    /// `mu` of the Theorem bound.
    pub mu: f64,
    /// Actuator limit, if any.
    pub u_max: Option<f64>,
    /// Steps per controller sample (`None` in continuous mode, `ts/dt` when sampled).
    pub hold_steps: Option<usize>,
    /// Number of components of `theta_f` and `theta_g` (0 when unused).
    pub params: [usize; 2],
    /// Initial value of every component of `theta_f` and of `theta_g`.
    pub theta0: [f64; 2],
    /// Bounds of `theta_f` and `theta_g`.
    pub theta_bounds: [[f64; 2]; 2],
    /// `eps` of the Theorem bound (31)/(49): the sum of the `eps_i` in use.
    pub eps_total: f64,
    /// `d_f` of (21) and `d_g` of (40): the approximation errors the gains are sized for
    /// (`d_g` unused by controller I; both unused by the ideal law).
    pub d_fg: [f64; 2],
    /// Names of the fuzzy inputs (`x`, `x'`), for messages.
    pub input_names: Vec<String>,
    /// Domain of the fuzzy input `x'`, where the learned curve is drawn.
    pub x_dot_domain: [f64; 2],
    /// True when the approximator is a self-organising network (its units are traced).
    pub grows: bool,
    /// The operating region: the fuzzy inputs' domains (where `theta*` is fitted).
    pub domains: [[f64; 2]; 2],
    /// True when the adaptation uses the modified sliding variable (its `chi` is integrated).
    pub modified_sigma: bool,
    /// The sensor and estimator when the controllers see only the position (never for the
    /// ideal law, which keeps the truth as the baseline).
    pub estimation: Option<Estimation>,
    /// The error-controlled integrator's tolerances; None for fixed-step RK4.
    pub tolerances: Option<Tolerances>,
    /// True for the linearly implicit method (ROS34PW2) in place of Dormand-Prince.
    pub implicit: bool,
    /// What the best fit's worst case depends on (the plant, the sets, the approximator, the
    /// law and the parameters' bounds), the key under which a run keeps it for the next.
    pub fit_key: String,
}

/// Columns of the tracking trace besides the parameters.
pub const HEAD_COLUMNS: usize = 10;

impl TrackingConfig {
    /// Checks every field and builds the complete model of the run.
    pub fn build(&self) -> Result<TrackingModel, ConfigError> {
        check::positive("t_end", self.t_end)?;
        check::positive("dt", self.dt)?;
        if self.dt > self.t_end {
            return Err(ConfigError::new(
                "dt",
                format!("must be <= t_end ({}), got {}", self.t_end, self.dt),
            ));
        }
        let steps = self.t_end / self.dt;
        let fits = format!(
            "t_end at most {} s fits at dt = {} s",
            crate::error::num(check::fitting_time(self.dt)),
            crate::error::num(self.dt)
        );
        check::step_count("dt", steps, "t_end/dt", &fits)?;
        if self.record_every == 0 {
            return Err(ConfigError::new("record_every", "must be >= 1, got 0"));
        }
        check::positive("divergence_limit", self.divergence_limit)?;
        // Counts before anything is built: the trace's size over every column.
        let c = &self.controller;
        let m = self
            .approximator
            .capacity()
            .unwrap_or_else(|| self.fuzzy.rule_count());
        let params = match c.kind {
            ControllerKind::Ideal => [0, 0],
            ControllerKind::FuzzyKnownG => [m, 0],
            ControllerKind::FuzzyUnknownG => [m, m],
        };
        if m <= crate::fuzzy::config::MAX_RULES.max(crate::tracking::approximator::MAX_UNITS) {
            check::trace_memory(
                "record_every",
                (steps / self.record_every as f64).ceil() + 2.0,
                HEAD_COLUMNS + params[0] + params[1],
            )?;
        }
        let plant = self.plant.build(self.divergence_limit, &self.fuzzy)?;
        let reference = self.reference.build(self.seed)?;
        let disturbance = self.disturbance.build(self.seed)?;
        let disturbance_on = self.disturbance.kind != DisturbanceKind::None;
        let system = self.fuzzy.build("fuzzy", 2)?;
        let fuzzy = self.approximator.build(
            &self.fuzzy,
            system,
            self.plant.x0,
            c.kind == ControllerKind::FuzzyUnknownG,
        )?;
        let input_names = self.fuzzy.inputs.iter().map(|i| i.name.clone()).collect();
        let x_dot_domain = self.fuzzy.inputs[1].domain;
        let surface = c.surface()?;
        check::positive("controller.mu", c.mu)?;
        if let Some(u_max) = c.u_max {
            check::positive("controller.u_max", u_max)?;
        }
        let hold_steps = match c.mode {
            ControlMode::Continuous => None,
            ControlMode::Sampled => {
                check::positive("controller.ts", c.ts)?;
                let n = (c.ts / self.dt).round();
                if n < 1.0 || (n * self.dt - c.ts).abs() > 1e-9 * c.ts {
                    return Err(ConfigError::new(
                        "controller.ts",
                        format!("must be a whole multiple of dt ({}), got {}", self.dt, c.ts),
                    ));
                }
                Some(n as usize)
            }
        };
        let (controller, eps_total) = match c.kind {
            ControllerKind::Ideal => (
                Controller::Ideal(IdealLaw {
                    surface: surface.clone(),
                    mu: c.mu,
                }),
                0.0,
            ),
            ControllerKind::FuzzyKnownG => {
                let bounds = c.theta_bounds("theta_f", c.theta_f_bounds, c.theta_f0)?;
                check::positive("controller.gamma_f", c.gamma_f)?;
                check::non_negative("controller.d_f", c.d_f)?;
                let eps1 = check::positive("controller.eps1", c.eps1)?;
                let eps2 = check::positive("controller.eps2", c.eps2)?;
                let dist = if disturbance_on {
                    check::non_negative("controller.d", c.d)?;
                    Some((c.d, check::positive("controller.eps3", c.eps3)?))
                } else {
                    None
                };
                let eps_total = eps1 + eps2 + dist.map_or(0.0, |d| d.1);
                let law = FuzzyKnownG::new(
                    surface.clone(),
                    c.mu,
                    c.gamma_f,
                    bounds,
                    c.d_f,
                    [eps1, eps2],
                    dist,
                    fuzzy,
                );
                (Controller::FuzzyKnownG(law), eps_total)
            }
            ControllerKind::FuzzyUnknownG => {
                let bf = c.theta_bounds("theta_f", c.theta_f_bounds, c.theta_f0)?;
                let bg = c.theta_bounds("theta_g", c.theta_g_bounds, c.theta_g0)?;
                if bg[0] <= 0.0 {
                    return Err(ConfigError::new(
                        "controller.theta_g_bounds",
                        format!(
                            "must have a lower bound > 0 so that theta_g^T xi > 0, got {}",
                            bg[0]
                        ),
                    ));
                }
                check::positive("controller.gamma_f", c.gamma_f)?;
                check::positive("controller.gamma_g", c.gamma_g)?;
                check::non_negative("controller.d_f", c.d_f)?;
                check::non_negative("controller.d_g", c.d_g)?;
                check::positive("controller.g_lower", c.g_lower)?;
                let eps = [
                    check::positive("controller.eps1", c.eps1)?,
                    check::positive("controller.eps2", c.eps2)?,
                    check::positive("controller.eps3", c.eps3)?,
                ];
                let dist = if disturbance_on {
                    check::non_negative("controller.d", c.d)?;
                    Some((c.d, check::positive("controller.eps4", c.eps4)?))
                } else {
                    None
                };
                let eps_total = eps.iter().sum::<f64>() + dist.map_or(0.0, |d| d.1);
                let law = FuzzyUnknownG::new(
                    surface.clone(),
                    c.mu,
                    [c.gamma_f, c.gamma_g],
                    bf,
                    bg,
                    [c.d_f, c.d_g],
                    eps,
                    dist,
                    c.g_lower,
                    fuzzy,
                );
                (Controller::FuzzyUnknownG(law), eps_total)
            }
        };
        let limit = Limit::new(c.u_max, c.anti_windup);
        let mut controller = controller;
        controller.set_limit(limit);
        let estimation = match c.kind {
            ControllerKind::Ideal => None,
            _ => self.measurement.build(self.dt, self.seed)?,
        };
        // Under an actuator limit the limit's kink inside a step needs a tighter tolerance for
        // the same accuracy on u.
        let tolerances = self.integrator.build_tracking(c.u_max.is_some())?;
        let implicit = self.integrator.method == crate::integrator::Method::Rosenbrock;
        Ok(TrackingModel {
            fit_key: self.fit_key(),
            tolerances,
            implicit,
            estimation,
            modified_sigma: matches!(limit, Some(l) if l.mode == AntiWindup::Modified),
            t_end: self.t_end,
            dt: self.dt,
            record_every: self.record_every,
            divergence_limit: self.divergence_limit,
            x0: self.plant.x0,
            plant,
            reference,
            disturbance,
            controller,
            surface,
            mu: c.mu,
            u_max: c.u_max,
            hold_steps,
            params,
            theta0: [c.theta_f0, c.theta_g0],
            theta_bounds: [c.theta_f_bounds, c.theta_g_bounds],
            eps_total,
            d_fg: [c.d_f, c.d_g],
            input_names,
            x_dot_domain,
            domains: [self.fuzzy.inputs[0].domain, self.fuzzy.inputs[1].domain],
            grows: matches!(
                self.approximator.kind,
                crate::tracking::approximator::ApproximatorKind::SelfOrganising
            ),
        })
    }
}

impl TrackingConfig {
    /// See [`TrackingModel::fit_key`].
    fn fit_key(&self) -> String {
        let c = &self.controller;
        serde_json::to_string(&(
            &self.plant,
            &self.fuzzy,
            &self.approximator,
            c.kind,
            c.theta_f_bounds,
            c.theta_g_bounds,
        ))
        .unwrap_or_default()
    }
}

impl ControllerConfig {
    fn surface(&self) -> Result<SlidingSurface, ConfigError> {
        if self.s.len() != 1 {
            return Err(ConfigError::new(
                "controller.s",
                format!(
                    "must list s_1 .. s_(n-1), 1 value for a second-order plant, got {}",
                    self.s.len()
                ),
            ));
        }
        for (i, v) in self.s.iter().enumerate() {
            // s_i > 0 makes the sliding dynamics of a second-order plant stable.
            check::positive(&format!("controller.s.{i}"), *v)?;
        }
        Ok(SlidingSurface::new(self.s.clone()))
    }

    fn theta_bounds(&self, name: &str, b: [f64; 2], init: f64) -> Result<[f64; 2], ConfigError> {
        let b = check::interval(&format!("controller.{name}_bounds"), b)?;
        check::within(&format!("controller.{name}0"), init, b[0], b[1])?;
        Ok(b)
    }
}
