//! The ABS controller's configuration: which law, every law's parameters (a switch of `kind`
//! loses no setting), and how they are validated into an [`AbsController`].

use serde::{Deserialize, Serialize};

use super::BrakeConfig;
use crate::abs::controller::{
    AbsController, BangBang, FuzzyAbs, InnerLaw, OptimumSearch, Phase, RuleBased, SlidingModeAbs,
    SurfaceId, DEFAULT_TABLE,
};
use crate::abs::low_speed_hold::HoldSettings;
use crate::error::{check, ConfigError};

/// Which ABS law.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AbsKind {
    /// No ABS.
    None,
    /// Bang-bang slip control.
    BangBang,
    /// Threshold rules, Figure 4.
    RuleBased,
    /// Fuzzy logic.
    Fuzzy,
    /// Sliding-mode slip control.
    SlidingMode,
    /// Sliding-mode optimum search.
    OptimumSearch,
    /// Surface identification around the fuzzy or sliding-mode law.
    SurfaceId,
}

impl AbsKind {
    /// The slip laws, which command a pressure from the slip and take the prediction over the
    /// delay (the valve laws' rate commands are not predicted yet).
    pub fn is_slip_law(self) -> bool {
        matches!(
            self,
            AbsKind::SlidingMode | AbsKind::OptimumSearch | AbsKind::Fuzzy | AbsKind::SurfaceId
        )
    }
}

/// The inner law of surface identification.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InnerKind {
    /// The fuzzy law.
    Fuzzy,
    /// The sliding-mode law.
    SlidingMode,
}

/// How surface identification names the road.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IdMethod {
    /// The best match among the seven built-in surfaces.
    Catalogue,
    /// An online fit of the Burckhardt curve (any road), with a dither of the target slip,
    /// steering while it fits the samples clearly better than every built-in surface, the
    /// best built-in surface steering otherwise (the default).
    Fit,
    /// The online fit alone, steering from its first 20 samples whatever its misfit.
    FitOnly,
}

/// Controller parameters; the fields of the other kinds are kept, so a switch of `kind`
/// loses no setting.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AbsControllerConfig {
    /// The law.
    pub kind: AbsKind,
    /// Target slip `lambda*` (bang-bang, fuzzy, sliding mode; the start of the others).
    pub target_slip: f64,
    /// Rule-based: wheel deceleration `-omega' R` that turns apply to hold, m/s^2.
    pub decel_threshold: f64,
    /// Rule-based: wheel re-acceleration that ends a release, m/s^2.
    pub accel_threshold: f64,
    /// Rule-based: slip that turns hold to release.
    pub slip_threshold: f64,
    /// Fuzzy: slip error of the outer sets.
    pub fuzzy_error_scale: f64,
    /// Fuzzy: slip rate of the outer sets, 1/s.
    pub fuzzy_rate_scale: f64,
    /// Fuzzy: pressure rate of a table entry of 1, bar/s.
    pub fuzzy_rate_max: f64,
    /// Fuzzy: rule table, rows slip error NB..PB, columns slip rate NB..PB, entries in
    /// [-1, 1] (+ apply, - release).
    pub fuzzy_table: [[f64; 5]; 5],
    /// Sliding mode: switching gain `k`, 1/s.
    pub smc_gain: f64,
    /// Sliding mode: boundary-layer half width `phi`.
    pub smc_boundary: f64,
    /// Optimum search: ramp `rho` of the friction reference, 1/s.
    pub search_ramp: f64,
    /// Optimum search: spacing `alpha` of the switching lines.
    pub search_alpha: f64,
    /// Optimum search: speed `K` of the target slip, 1/s.
    pub search_slip_rate: f64,
    /// Optimum search: range of the target slip.
    pub search_range: [f64; 2],
    /// Surface identification: the inner law.
    pub id_inner: InnerKind,
    /// Surface identification by the catalogue: forgetting time of the misfit sums, s.
    pub id_forgetting: f64,
    /// Surface identification: least slip of a sample used.
    pub id_min_slip: f64,
    /// Surface identification: the catalogue match or the curve fit.
    #[serde(default = "default_id_method")]
    pub id_method: IdMethod,
    /// Surface identification by fit: amplitude of the target slip's dither.
    #[serde(default = "default_id_dither")]
    pub id_dither: f64,
    /// Surface identification by fit: frequency of the dither, Hz.
    #[serde(default = "default_id_dither_hz")]
    pub id_dither_hz: f64,
    /// Surface identification by fit: forgetting time of the curve's estimators, s (longer
    /// than the catalogue's, since a fit of three coefficients needs more samples than a
    /// choice among seven curves; a road change is followed more slowly).
    #[serde(default = "default_id_fit_forgetting")]
    pub id_fit_forgetting: f64,
    /// Delay compensation: the law sees the wheel predicted over the transport delay
    /// ([`crate::abs::predictor`]).
    #[serde(default)]
    pub predictor: bool,
    /// The predictor's slope dF/dlambda before its samples estimate one, per newton of normal
    /// load (a stiffness below the built-in curves' initial slopes of 18 to 31).
    #[serde(default = "default_predictor_slope")]
    pub predictor_slope: f64,
    /// The predictor's slope from a regression of the tire force on the slip over this window,
    /// s, rather than from successive samples (0). None: 0 with ideal sensors, 0.03 s with
    /// realistic ones, whose successive differences are mostly noise.
    #[serde(default)]
    pub predictor_slope_window: Option<f64>,
    /// The anticipating start ([`crate::abs::anticipating_start`]): the first commands of a
    /// stop build the pressure at the driver's rate up to the pressure this friction needs,
    /// before the slip law takes over (None: the law from the first sample).
    #[serde(default)]
    pub start_mu: Option<f64>,
    /// The low-speed pressure hold ([`crate::abs::low_speed_hold`]): below this speed, m/s,
    /// the law hands over to a held pressure (0: off).
    #[serde(default)]
    pub hold_speed: f64,
    /// The held share of the average pressure above the hold speed.
    #[serde(default = "default_hold_fraction")]
    pub hold_fraction: f64,
    /// A slip reading above this releases the hold to half its pressure.
    #[serde(default = "default_hold_release_slip")]
    pub hold_release_slip: f64,
}

fn default_hold_fraction() -> f64 {
    0.95
}

fn default_hold_release_slip() -> f64 {
    0.3
}

fn default_id_method() -> IdMethod {
    IdMethod::Fit
}

fn default_id_dither() -> f64 {
    0.02
}

fn default_id_fit_forgetting() -> f64 {
    1.0
}

fn default_id_dither_hz() -> f64 {
    4.0
}

fn default_predictor_slope() -> f64 {
    10.0
}

impl Default for AbsControllerConfig {
    fn default() -> Self {
        Self {
            kind: AbsKind::SlidingMode,
            target_slip: 0.15,
            decel_threshold: 40.0,
            accel_threshold: 10.0,
            slip_threshold: 0.2,
            fuzzy_error_scale: 0.2,
            fuzzy_rate_scale: 5.0,
            fuzzy_rate_max: 2000.0,
            fuzzy_table: DEFAULT_TABLE,
            smc_gain: 12.0,
            smc_boundary: 0.2,
            search_ramp: 1.0,
            search_alpha: 0.1,
            search_slip_rate: 1.0,
            search_range: [0.03, 0.6],
            id_inner: InnerKind::SlidingMode,
            id_forgetting: 0.2,
            id_min_slip: 0.02,
            id_method: default_id_method(),
            id_dither: default_id_dither(),
            id_dither_hz: default_id_dither_hz(),
            id_fit_forgetting: default_id_fit_forgetting(),
            predictor: false,
            predictor_slope: default_predictor_slope(),
            predictor_slope_window: None,
            start_mu: None,
            hold_speed: 0.0,
            hold_fraction: default_hold_fraction(),
            hold_release_slip: default_hold_release_slip(),
        }
    }
}

impl AbsControllerConfig {
    /// The predictor's prior slope per newton, checked in either setting.
    pub(super) fn predictor_slope(&self) -> Result<f64, ConfigError> {
        check::within(
            "controller.predictor_slope",
            self.predictor_slope,
            0.0,
            200.0,
        )
    }

    /// The low-speed hold's settings, checked in either setting; None when it is off or there
    /// is no ABS (kind `none`).
    pub(super) fn hold(&self) -> Result<Option<HoldSettings>, ConfigError> {
        let c = self;
        let speed = check::within("controller.hold_speed", c.hold_speed, 0.0, 30.0)?;
        let settings = HoldSettings {
            speed,
            fraction: check::within("controller.hold_fraction", c.hold_fraction, 0.1, 1.0)?,
            release_slip: check::within(
                "controller.hold_release_slip",
                c.hold_release_slip,
                0.01,
                1.0,
            )?,
        };
        // Without ABS there is no law to hand over from: the driver's pressure goes through.
        Ok((speed > 0.0 && c.kind != AbsKind::None).then_some(settings))
    }

    /// The anticipating start's friction guess, for the slip laws (None for the others); with a
    /// transport delay it needs the predictor (it plans on the pressure predicted for when a command lands).
    pub(super) fn start_mu(&self, delay: f64) -> Result<Option<f64>, ConfigError> {
        let c = self;
        let Some(mu) = c.start_mu else {
            return Ok(None);
        };
        let mu = check::within("controller.start_mu", mu, 0.01, 2.0)?;
        // Only a slip law has a start to plan (as the hold, it is off for the others: the
        // page's lanes switch `kind` and keep the rest).
        if !c.kind.is_slip_law() {
            return Ok(None);
        }
        if delay > 0.0 && !c.predictor {
            return Err(ConfigError::new(
                "controller.start_mu",
                format!(
                    "needs controller.predictor with a transport delay (brake.delay = {delay} s): \
                     the start plans on the pressure predicted for when its command lands"
                ),
            ));
        }
        Ok(Some(mu))
    }

    /// The predictor setting, for the slip laws (the valve laws' rate
    /// commands are not predicted yet).
    pub(super) fn predictor(&self) -> Result<bool, ConfigError> {
        let c = self;
        if c.predictor && !c.kind.is_slip_law() {
            return Err(ConfigError::new(
                "controller.predictor",
                "is for the slip laws: sliding_mode, fuzzy, optimum_search and surface_id"
                    .to_string(),
            ));
        }
        Ok(c.predictor)
    }

    /// The controller of one wheel unit; `brake` gives the valve laws their rates.
    pub(crate) fn build(&self, brake: &BrakeConfig) -> Result<AbsController, ConfigError> {
        let c = self;
        let f = |name: &str| format!("controller.{name}");
        let target = check::within(&f("target_slip"), c.target_slip, 0.0, 1.0)?;
        let b = brake;
        let sliding = |target: f64| -> Result<SlidingModeAbs, ConfigError> {
            Ok(SlidingModeAbs {
                target,
                target_rate: 0.0,
                gain: check::positive(&f("smc_gain"), c.smc_gain)?,
                boundary: check::positive(&f("smc_boundary"), c.smc_boundary)?,
            })
        };
        let fuzzy = || -> Result<FuzzyAbs, ConfigError> {
            for (i, row) in c.fuzzy_table.iter().enumerate() {
                for (j, &v) in row.iter().enumerate() {
                    check::within(&f(&format!("fuzzy_table.{i}.{j}")), v, -1.0, 1.0)?;
                }
            }
            Ok(FuzzyAbs::new(
                target,
                check::positive(&f("fuzzy_error_scale"), c.fuzzy_error_scale)?,
                check::positive(&f("fuzzy_rate_scale"), c.fuzzy_rate_scale)?,
                check::positive(&f("fuzzy_rate_max"), c.fuzzy_rate_max)?,
                &c.fuzzy_table,
            ))
        };
        Ok(match c.kind {
            AbsKind::None => AbsController::None,
            AbsKind::BangBang => AbsController::BangBang(BangBang {
                target,
                apply: b.apply_rate,
                release: b.release_rate,
                driver_first: true,
                released: false,
            }),
            AbsKind::RuleBased => AbsController::RuleBased(RuleBased {
                decel_threshold: check::positive(&f("decel_threshold"), c.decel_threshold)?,
                accel_threshold: check::positive(&f("accel_threshold"), c.accel_threshold)?,
                slip_threshold: check::within(&f("slip_threshold"), c.slip_threshold, 0.0, 1.0)?,
                apply: b.apply_rate,
                release: b.release_rate,
                phase: Phase::Apply,
                released: false,
            }),
            AbsKind::Fuzzy => AbsController::Fuzzy(fuzzy()?),
            AbsKind::SlidingMode => AbsController::SlidingMode(sliding(target)?),
            AbsKind::OptimumSearch => {
                let [lo, hi] = check::interval(&f("search_range"), c.search_range)?;
                check::within(&f("search_range.0"), lo, 0.0, 1.0)?;
                check::within(&f("search_range.1"), hi, 0.0, 1.0)?;
                AbsController::OptimumSearch(OptimumSearch::new(
                    sliding(target.clamp(lo, hi))?,
                    check::positive(&f("search_ramp"), c.search_ramp)?,
                    check::positive(&f("search_alpha"), c.search_alpha)?,
                    check::positive(&f("search_slip_rate"), c.search_slip_rate)?,
                    [lo, hi],
                    0.01,
                ))
            }
            AbsKind::SurfaceId => {
                let inner = match c.id_inner {
                    InnerKind::Fuzzy => InnerLaw::Fuzzy(Box::new(fuzzy()?)),
                    InnerKind::SlidingMode => InnerLaw::SlidingMode(sliding(target)?),
                };
                let mut id = SurfaceId::new(
                    inner,
                    check::positive(&f("id_forgetting"), c.id_forgetting)?,
                    check::within(&f("id_min_slip"), c.id_min_slip, 0.0, 0.5)?,
                );
                if c.id_method != IdMethod::Catalogue {
                    id = id.with_fit(
                        check::within(&f("id_dither"), c.id_dither, 0.0, 0.2)?,
                        check::within(&f("id_dither_hz"), c.id_dither_hz, 0.01, 100.0)?,
                        check::within(&f("id_fit_forgetting"), c.id_fit_forgetting, 1e-3, 100.0)?,
                        c.id_method == IdMethod::Fit,
                    );
                }
                AbsController::SurfaceId(Box::new(id))
            }
        })
    }
}
