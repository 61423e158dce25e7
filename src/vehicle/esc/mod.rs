//! ESC by the report's tracking controllers (issue 30, item 2): the yaw rate tracks a
//! reference from the single-track model ([`mod@reference`]); a law computes the corrective yaw
//! moment (the PID baseline [`pid`], or controller II (44)/(50) with the tracking lab's
//! approximators, [`adaptive`]); the allocation ([`allocation`]) turns it into one or two
//! wheels' brake pressure, which the wheels' ABS keeps within the tyres' friction. Theorem 2's
//! bound on `sigma` is checked as the tracking lab checks it, while its assumptions hold.

pub mod adaptive;
pub mod allocation;
pub mod pid;
pub mod reference;
pub mod sideslip;

use serde::{Deserialize, Serialize};

use self::adaptive::AdaptiveYaw;
use self::allocation::Allocation;
use self::pid::YawPid;
use self::reference::{sideslip_bound, YawReference};
use self::sideslip::{SideslipConfig, SideslipObserver};
use crate::basis::NoRuleFires;
use crate::error::{check, ConfigError};
use crate::fuzzy::{FuzzyConfig, InputConfig};
use crate::tracking::approximator::{ApproximatorConfig, ApproximatorKind};
use crate::tracking::controller::anti_windup::{AntiWindup, Limit};
use crate::tracking::controller::FuzzyUnknownG;
use crate::tracking::sliding_surface::SlidingSurface;
use crate::tracking::summary::theorem_bound;
use crate::vehicle::car::CarParams;
use crate::vehicle::single_track::SingleTrack;

/// Which yaw law: the PID baseline, or controller II (44)/(50) with one of the tracking lab's
/// approximators.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EscKind {
    /// No ESC.
    #[default]
    Off,
    /// The PID baseline.
    Pid,
    /// Controller II with the fuzzy system on `fuzzy`.
    Fuzzy,
    /// Controller II with a Gaussian RBF network on a grid over the fuzzy inputs' domains.
    Rbf,
    /// Controller II with the self-organising RBF network.
    SelfOrganising,
}

impl EscKind {
    /// The approximator of controller II, None for the others.
    pub fn approximator(self) -> Option<ApproximatorKind> {
        match self {
            EscKind::Off | EscKind::Pid => None,
            EscKind::Fuzzy => Some(ApproximatorKind::Fuzzy),
            EscKind::Rbf => Some(ApproximatorKind::Rbf),
            EscKind::SelfOrganising => Some(ApproximatorKind::SelfOrganising),
        }
    }
}

/// The networks' settings (the tracking lab's, for controller II's inputs `beta`, `r`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EscNetwork {
    /// Units per input of the RBF grid over the fuzzy inputs' domains.
    pub grid: Vec<usize>,
    /// Gaussian widths, one per input; empty for the grid spacing.
    pub widths: Vec<f64>,
    /// Self-organising: most units.
    pub max_units: usize,
    /// Self-organising: add a unit when the nearest centre is farther than this, in widths.
    pub grow_distance: f64,
    /// Self-organising: ... and `|e|` exceeds this, rad/s.
    pub grow_error: f64,
}

impl Default for EscNetwork {
    fn default() -> Self {
        Self {
            grid: vec![5, 5],
            widths: Vec::new(),
            max_units: 25,
            grow_distance: 0.5,
            grow_error: 0.02,
        }
    }
}

/// The ESC's settings; the fields of the other law are kept when `kind` changes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EscConfig {
    /// The law.
    pub kind: EscKind,
    /// The friction the reference assumes (the `mu` of `0.85 mu g / v` and of `beta_max`).
    pub mu_ref: f64,
    /// The sideslip bound, rad; null for `atan(0.02 mu_ref g)`.
    pub beta_max: Option<f64>,
    /// The reference's pull past the sideslip bound, 1/s.
    pub beta_gain: f64,
    /// The sideslip rate's lead, s: the bound is on `beta + beta_rate_s beta'`, with
    /// `beta' = a_y / v - r` from the unit's sensors.
    pub beta_rate_s: f64,
    /// The largest corrective moment, N m (the actuator's limit the laws know).
    pub m_max: f64,
    /// Below this moment no wheel is braked, N m.
    pub deadband: f64,
    /// The moment is made only while `|r - r_ref|` exceeds this, rad/s (production units
    /// intervene past a threshold; the law keeps computing and learning below it).
    pub threshold: f64,
    /// The ESC works above this speed, km/h (UN R140: 20).
    pub min_speed_kmh: f64,
    /// PID: `[k_p, k_i, k_d]`, N m per rad/s, per rad, per rad/s^2.
    pub pid_gains: [f64; 3],
    /// PID: the derivative's filter, s.
    pub pid_tau_d: f64,
    /// Controller II: the sliding surface `sigma = lambda int e + e`, 1/s.
    pub lambda: f64,
    /// Controller II: `mu > 0` of (44), 1/s.
    pub mu: f64,
    /// Controller II: adaptation gains `[gamma_f, gamma_g]`.
    pub gamma: [f64; 2],
    /// Controller II: bounds of `theta_f`, rad/s^2.
    pub theta_f_bounds: [f64; 2],
    /// Controller II: bounds of `theta_g`, 1/(kg m^2) (lower > 0).
    pub theta_g_bounds: [f64; 2],
    /// Controller II: initial `theta_f`.
    pub theta_f0: f64,
    /// Controller II: initial `theta_g` (null: `1/I_z` of the car).
    pub theta_g0: Option<f64>,
    /// Controller II: `d_f` of (21), `d_g` of (40).
    pub d_fg: [f64; 2],
    /// Controller II: `eps1, eps2, eps3` of (50).
    pub eps: [f64; 3],
    /// Controller II: the lower bound of `g` (null: the lower bound of `theta_g`).
    pub g_lower: Option<f64>,
    /// Controller II: the adaptation's protection at the moment's limit.
    pub anti_windup: AntiWindup,
    /// Controller II: the networks' settings.
    pub network: EscNetwork,
    /// Controller II: the fuzzy sets on the inputs `beta` (rad) and `r` (rad/s).
    pub fuzzy: FuzzyConfig,
    /// Where the sideslip the reference and the law read comes from: the observer.
    pub sideslip: SideslipConfig,
}

impl Default for EscConfig {
    fn default() -> Self {
        let input = |name: &str, c: Vec<f64>| InputConfig {
            name: name.into(),
            domain: [c[0], c[c.len() - 1]],
            centres: Some(c),
            sets: None,
            labels: None,
        };
        Self {
            kind: EscKind::Off,
            mu_ref: 1.0,
            beta_max: None,
            beta_gain: 5.0,
            beta_rate_s: 0.0,
            m_max: 5000.0,
            deadband: 50.0,
            threshold: 0.05,
            min_speed_kmh: 20.0,
            pid_gains: [15000.0, 0.0, 0.0],
            pid_tau_d: 0.02,
            lambda: 2.0,
            mu: 2.0,
            gamma: [200.0, 1e-5],
            theta_f_bounds: [-10.0, 10.0],
            theta_g_bounds: [2.5e-4, 1e-3],
            theta_f0: 0.0,
            theta_g0: None,
            d_fg: [1.0, 1e-4],
            eps: [1.0, 10.0, 1.0],
            g_lower: None,
            anti_windup: AntiWindup::Freeze,
            network: EscNetwork::default(),
            fuzzy: FuzzyConfig {
                inputs: vec![
                    input("β", vec![-0.4, -0.1, 0.0, 0.1, 0.4]),
                    input("r", vec![-1.5, -0.5, 0.0, 0.5, 1.5]),
                ],
            },
            sideslip: SideslipConfig::default(),
        }
    }
}

/// The yaw law in a run.
#[derive(Clone, Debug)]
pub enum YawLaw {
    /// The PID baseline.
    Pid(YawPid),
    /// Controller II.
    Adaptive(Box<AdaptiveYaw>),
}

/// What the unit computed at a sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EscOutput {
    /// The reference, rad/s.
    pub r_ref: f64,
    /// The yaw-rate error `r - r_ref` as measured, rad/s.
    pub yaw_error: f64,
    /// The law's sliding variable (the PID's error), rad/s.
    pub sigma: f64,
    /// The moment asked, N m (before the limit).
    pub m_asked: f64,
    /// The moment allocated (within the limit and the deadband), N m.
    pub m_z: f64,
    /// The wheels' ESC pressures, bar.
    pub pressures: [f64; 4],
    /// True while the unit works (above its speed).
    pub active: bool,
    /// True while it makes its moment (working, and the yaw error past its threshold).
    pub acting: bool,
    /// Theorem 2's bound on `|sigma|` at this sample (controller II), rad/s.
    pub bound: Option<f64>,
    /// The sideslip the unit read, rad.
    pub beta: f64,
    /// Controller II's `g_hat = theta_g^T xi` at this sample (0 for the PID), 1/(kg m^2).
    pub g_hat: f64,
}

/// The ESC unit of a run.
#[derive(Clone, Debug)]
pub struct EscUnit {
    reference: YawReference,
    observer: SideslipObserver,
    allocation: Allocation,
    law: YawLaw,
    kind: EscKind,
    m_max: f64,
    threshold: f64,
    min_speed: f64,
    /// The previous reference, for its rate.
    last_ref: Option<f64>,
    ref_dot: f64,
    /// Theorem 2's `mu` and `eps1 + eps2 + eps3` (controller II).
    theorem: Option<(f64, f64)>,
}

impl EscConfig {
    /// The unit, or None with ESC off; the first error names its field under `esc.`.
    pub fn build(&self, car: &CarParams, p_max: f64) -> Result<Option<EscUnit>, ConfigError> {
        if self.kind == EscKind::Off {
            return Ok(None);
        }
        let f = |n: &str| format!("esc.{n}");
        let mu_ref = check::within(&f("mu_ref"), self.mu_ref, 0.05, 2.0)?;
        let beta_max = match self.beta_max {
            Some(b) => check::within(&f("beta_max"), b, 0.005, 1.0)?,
            None => sideslip_bound(mu_ref),
        };
        let m_max = check::within(&f("m_max"), self.m_max, 1.0, 1e5)?;
        let [fz_f, fz_r] = car.static_axle_loads();
        let tyre = &car.tyre;
        let reference = YawReference {
            car: SingleTrack {
                mass: car.mass,
                a: car.a,
                b: car.b,
                c_f: tyre.front_cornering * fz_f,
                c_r: tyre.rear_cornering * fz_r,
            },
            mu: mu_ref,
            beta_max,
            beta_gain: check::within(&f("beta_gain"), self.beta_gain, 0.0, 100.0)?,
            beta_rate_s: check::within(&f("beta_rate_s"), self.beta_rate_s, 0.0, 5.0)?,
        };
        let gains = car.brake_gain();
        let allocation = Allocation {
            half_track: [car.track_front / 2.0, car.track_rear / 2.0],
            gain: [gains[0], gains[2]],
            radius: car.wheel_radius,
            p_max,
            deadband: check::within(&f("deadband"), self.deadband, 0.0, 1e4)?,
        };
        let (law, theorem) = match self.kind {
            EscKind::Off => return Ok(None),
            EscKind::Pid => {
                for (i, g) in self.pid_gains.iter().enumerate() {
                    check::within(&f(&format!("pid_gains.{i}")), *g, 0.0, 1e7)?;
                }
                let tau = check::within(&f("pid_tau_d"), self.pid_tau_d, 1e-4, 1.0)?;
                (YawLaw::Pid(YawPid::new(self.pid_gains, tau, m_max)), None)
            }
            EscKind::Fuzzy | EscKind::Rbf | EscKind::SelfOrganising => {
                let (law, theorem, theta0, bounds, domain) = self.controller_ii(car, m_max)?;
                let adaptive = AdaptiveYaw::new(law, theta0, bounds, domain);
                (YawLaw::Adaptive(Box::new(adaptive)), Some(theorem))
            }
        };
        self.sideslip.validate()?;
        Ok(Some(EscUnit {
            observer: SideslipObserver::new(self.sideslip.clone(), reference.car, mu_ref),
            reference,
            allocation,
            law,
            kind: self.kind,
            m_max,
            threshold: check::within(&f("threshold"), self.threshold, 0.0, 10.0)?,
            min_speed: check::within(&f("min_speed_kmh"), self.min_speed_kmh, 0.0, 300.0)? / 3.6,
            last_ref: None,
            ref_dot: 0.0,
            theorem,
        }))
    }

    /// Controller II on the yaw, its `(mu, eps)`, `theta0`, bounds and input box.
    #[allow(clippy::type_complexity)]
    fn controller_ii(
        &self,
        car: &CarParams,
        m_max: f64,
    ) -> Result<
        (
            FuzzyUnknownG,
            (f64, f64),
            [f64; 2],
            [[f64; 2]; 2],
            [[f64; 2]; 2],
        ),
        ConfigError,
    > {
        let f = |n: &str| format!("esc.{n}");
        let lambda = check::within(&f("lambda"), self.lambda, 0.0, 1e3)?;
        let mu = check::within(&f("mu"), self.mu, 1e-3, 1e3)?;
        let bf = check::interval(&f("theta_f_bounds"), self.theta_f_bounds)?;
        let bg = check::interval(&f("theta_g_bounds"), self.theta_g_bounds)?;
        if bg[0] <= 0.0 {
            return Err(ConfigError::new(
                f("theta_g_bounds"),
                format!(
                    "must have a lower bound > 0 so that theta_g^T xi > 0, got {}",
                    bg[0]
                ),
            ));
        }
        let g0 = self.theta_g0.unwrap_or(1.0 / car.yaw_inertia);
        let theta0 = [
            check::within(&f("theta_f0"), self.theta_f0, bf[0], bf[1])?,
            check::within(&f("theta_g0"), g0, bg[0], bg[1])?,
        ];
        for (i, g) in self.gamma.iter().enumerate() {
            check::positive(&f(&format!("gamma.{i}")), *g)?;
        }
        for (i, d) in self.d_fg.iter().enumerate() {
            check::non_negative(&f(&format!("d_fg.{i}")), *d)?;
        }
        for (i, e) in self.eps.iter().enumerate() {
            check::positive(&f(&format!("eps.{i}")), *e)?;
        }
        let g_lower = check::positive(&f("g_lower"), self.g_lower.unwrap_or(bg[0]))?;
        let system = self
            .fuzzy
            .build("esc.fuzzy", 2)
            .map_err(|e| ConfigError::new(e.field, e.message))?;
        let domain = [self.fuzzy.inputs[0].domain, self.fuzzy.inputs[1].domain];
        let n = &self.network;
        let approximator = ApproximatorConfig {
            kind: self.kind.approximator().unwrap_or_default(),
            grid: n.grid.clone(),
            centres: Vec::new(),
            widths: n.widths.clone(),
            normalised: true,
            max_units: n.max_units,
            grow_distance: n.grow_distance,
            grow_error: n.grow_error,
        };
        let approx = approximator
            .build(&self.fuzzy, system, [0.0, 0.0], true)
            .map_err(|e| {
                let field = e.field.replace("approximator.", "network.");
                ConfigError::new(format!("esc.{field}"), e.message)
            })?;
        let mut law = FuzzyUnknownG::new(
            SlidingSurface::new(vec![lambda]),
            mu,
            self.gamma,
            bf,
            bg,
            self.d_fg,
            self.eps,
            None,
            g_lower,
            approx,
        );
        if self.anti_windup == AntiWindup::Modified {
            return Err(ConfigError::new(
                f("anti_windup"),
                "must be off or freeze, got modified: the modified sigma's chi is a state of the \
                 tracking lab's simulation, not on the ESC yet",
            ));
        }
        law.limit = Limit::new(Some(m_max), self.anti_windup);
        let eps_total: f64 = self.eps.iter().sum();
        Ok((law, (mu, eps_total), theta0, [bf, bg], domain))
    }
}

impl EscUnit {
    /// A sample of period `dt`: speed `v`, yaw rate `r` and lateral acceleration `a_y` as the
    /// unit measures them, the road-wheel angle `delta` from the steering-wheel sensor; the
    /// sideslip from the observer (`true_beta` when its source is the true state).
    pub fn sample(
        &mut self,
        dt: f64,
        v: f64,
        r: f64,
        ay: f64,
        delta: f64,
        true_beta: f64,
    ) -> Result<EscOutput, NoRuleFires> {
        let beta = self.observer.update(dt, v, r, ay, delta, true_beta);
        let beta_dot = if v > 1.0 { ay / v - r } else { 0.0 };
        let r_ref = self.reference.at(v, delta, beta, beta_dot);
        if let Some(last) = self.last_ref {
            let raw = (r_ref - last) / dt;
            // The reference's rate over 20 ms: the steering sensor's steps are not the driver's.
            self.ref_dot += (1.0 - libm::exp(-dt / 0.02)) * (raw - self.ref_dot);
        }
        self.last_ref = Some(r_ref);
        let e = r - r_ref;
        let mut out = EscOutput {
            r_ref,
            beta,
            yaw_error: e,
            sigma: e,
            active: v >= self.min_speed,
            ..EscOutput::default()
        };
        let asked = match &mut self.law {
            YawLaw::Pid(p) => p.moment(e, dt),
            YawLaw::Adaptive(a) => {
                let o = a.moment(beta, r, e, self.ref_dot, dt)?;
                out.sigma = o.sigma;
                out.g_hat = o.g_hat;
                o.u
            }
        };
        out.m_asked = asked;
        out.acting = out.active && e.abs() > self.threshold;
        if out.acting {
            out.m_z = asked.clamp(-self.m_max, self.m_max);
            out.pressures = self.allocation.pressures(out.m_z, r);
        }
        Ok(out)
    }

    /// Theorem 2's bound on `|sigma|` at `t` s after the start from `sigma_0`:
    /// `sqrt(e^(-2 mu t) sigma_0^2 + eps / mu)`; None for the PID baseline.
    pub fn bound(&self, t: f64, sigma0: f64) -> Option<f64> {
        self.theorem
            .map(|(mu, eps)| theorem_bound(t, mu, sigma0, eps).sqrt())
    }

    /// Where the sideslip comes from.
    pub fn sideslip_source(&self) -> sideslip::SideslipSource {
        self.observer.config.source
    }

    /// The time the observer's model has been lost, s; None unless the sideslip comes from the
    /// sliding-mode observer.
    pub fn sideslip_lost_s(&self) -> Option<f64> {
        (self.observer.config.source == sideslip::SideslipSource::SlidingMode)
            .then(|| self.observer.lost_s())
    }

    /// The actuator's limit the law knows, N m.
    pub fn m_max(&self) -> f64 {
        self.m_max
    }

    /// The law's kind.
    pub fn kind(&self) -> EscKind {
        self.kind
    }

    /// The adaptive law's units, when it has one.
    pub fn units(&self) -> Option<usize> {
        match &self.law {
            YawLaw::Pid(_) => None,
            YawLaw::Adaptive(a) => Some(a.units()),
        }
    }
}
