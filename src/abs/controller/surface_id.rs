//! Road-surface identification (the report's "system enhancement"): estimate `mu(lambda)` on
//! line from what the car measures, identify the surface and move the target slip to its
//! optimum.

use super::fuzzy::FuzzyAbs;
use super::sliding_mode::SlidingModeAbs;
use super::{AbsLaw, LearningLaw, Measurement};
use crate::abs::brake::Command;
use crate::abs::curve_fit::{CurveFit, FittedCurve};
use crate::abs::friction::{FrictionTable, SURFACES};

/// Samples taken before the first choice of a surface: 20 ms at 1 kHz, long enough that the
/// friction estimate of a sensed wheel has followed the onset of braking (with 10, a lagging
/// estimate at the onset looked like a low-friction road on dry cobblestone).
const MIN_SAMPLES: usize = 20;

/// The fit method: the Burckhardt curve fitted online, the target slip at its optimum with a
/// dither, so that the samples straddle the peak.
#[derive(Clone, Debug)]
struct FitMethod {
    curve: CurveFit,
    /// Amplitude of the dither, in slip.
    dither: f64,
    /// Its frequency, Hz.
    hz: f64,
    /// Forgetting time of the curve's estimators, s.
    forgetting: f64,
    /// The target before the first fit.
    start: f64,
    /// The fitted curve's forgetting sum of squared a-priori errors, on the catalogue's
    /// forgetting time (so that it compares with the candidates' misfits).
    misfit: f64,
    /// The fitted curve is preferred to the catalogue's best candidate (selection mode).
    chosen: bool,
    /// Select between the fit and the catalogue by their misfits (false: always the fit).
    select: bool,
}

/// The fitted curve takes over from the catalogue's best candidate once its misfit is below
/// this share of the candidate's, and hands back once it is no better than the candidate.
const FIT_MARGIN: f64 = 0.5;

/// A friction curve a law believes, `mu(lambda)` ([`SurfaceId::believed_curve`]).
#[derive(Clone, Copy, Debug)]
pub enum BelievedCurve<'a> {
    /// A fitted Burckhardt curve `[c1, c2, c3]`.
    Burckhardt([f64; 3]),
    /// A built-in surface's table.
    Table(&'a FrictionTable),
}

impl BelievedCurve<'_> {
    /// The friction at `slip`.
    pub fn mu(&self, slip: f64) -> f64 {
        match self {
            BelievedCurve::Burckhardt(c) => crate::abs::friction::burckhardt(*c, slip),
            BelievedCurve::Table(t) => t.mu(slip),
        }
    }
}

/// The slip law whose target the identification sets.
#[derive(Clone, Debug)]
pub enum InnerLaw {
    /// The fuzzy law.
    Fuzzy(Box<FuzzyAbs>),
    /// The sliding-mode law.
    SlidingMode(SlidingModeAbs),
}

/// From each sample the wheel balance gives the friction in use,
/// `mu = (J omega' + K_b P) / (R N)`, at the measured slip. Each candidate surface `k` keeps
/// a forgetting sum of squared misfits `r_k = beta r_k + (mu - mu_k(lambda))^2`; the best
/// fit (with a margin before switching) sets the target slip to its `lambda*`. The candidates
/// are the seven built-in surfaces; the true road table is never read.
#[derive(Clone, Debug)]
pub struct SurfaceId {
    /// The slip law.
    pub inner: InnerLaw,
    /// Forgetting time of the misfit sums, s.
    pub forgetting: f64,
    /// Least slip at which a sample is used (below it every curve is near zero).
    pub min_slip: f64,
    candidates: Vec<FrictionTable>,
    misfit: Vec<f64>,
    samples: usize,
    best: Option<usize>,
    mu: Option<f64>,
    fit: Option<FitMethod>,
}

impl SurfaceId {
    /// Identification around `inner`, whose own target holds until a surface is identified.
    pub fn new(inner: InnerLaw, forgetting: f64, min_slip: f64) -> Self {
        let candidates: Vec<FrictionTable> =
            (0..SURFACES.len()).map(FrictionTable::builtin).collect();
        let misfit = vec![0.0; candidates.len()];
        Self {
            inner,
            forgetting,
            min_slip,
            candidates,
            misfit,
            samples: 0,
            best: None,
            mu: None,
            fit: None,
        }
    }

    /// The fit method instead of the catalogue: the target slip follows the optimum of the
    /// Burckhardt curve fitted so far (within `[0.03, 0.6]`), plus `dither sin(2 pi hz t)`.
    /// With `select`, the fitted curve steers only while its a-priori misfit is below half the
    /// best candidate surface's (`FIT_MARGIN`, on the catalogue's forgetting time), and the
    /// candidate's peak steers otherwise: on a catalogue road the fit must beat the table that
    /// is the road, off the catalogue it does so at once.
    pub fn with_fit(mut self, dither: f64, hz: f64, forgetting: f64, select: bool) -> Self {
        self.fit = Some(FitMethod {
            curve: CurveFit::new([0.03, 0.6]),
            dither,
            hz,
            forgetting,
            start: self.target(),
            misfit: 0.0,
            chosen: false,
            select,
        });
        self
    }

    /// The curve fitted so far (fit method only).
    pub fn fitted(&self) -> Option<FittedCurve> {
        self.fit.as_ref().and_then(|f| f.curve.best())
    }

    fn target(&self) -> f64 {
        match &self.inner {
            InnerLaw::Fuzzy(f) => f.target,
            InnerLaw::SlidingMode(s) => s.target,
        }
    }

    fn set_target(&mut self, target: f64) {
        match &mut self.inner {
            InnerLaw::Fuzzy(f) => f.target = target,
            InnerLaw::SlidingMode(s) => s.target = target,
        }
    }

    /// The fit method's sample: the curve updated (its a-priori misfit first, with the
    /// catalogue's factor `beta_catalogue`), the choice between the fit and the catalogue
    /// made, the target moved.
    fn observe_fit(&mut self, m: &Measurement, usable: bool, beta_catalogue: f64) {
        let best_candidate = self.best_fitting();
        let Some(fit) = self.fit.as_mut() else {
            return;
        };
        let beta = libm::exp(-m.period / fit.forgetting);
        if usable {
            let mu = m.mu_estimate();
            self.mu = Some(mu);
            if let Some(c) = fit.curve.best() {
                let e = mu - crate::abs::friction::burckhardt(c.coefficients, m.slip);
                fit.misfit = beta_catalogue * fit.misfit + e * e;
            }
            fit.curve.update(m.slip, mu, beta);
        }
        let fitted = fit.curve.best().filter(|_| fit.curve.samples() >= 20);
        fit.chosen = match (fit.select, fitted, best_candidate) {
            (false, Some(_), _) => true,
            (true, Some(_), Some((_, r))) if self.samples >= MIN_SAMPLES => {
                if fit.chosen {
                    fit.misfit < r
                } else {
                    fit.misfit < FIT_MARGIN * r
                }
            }
            _ => false,
        };
        let target = match (fit.chosen, fitted) {
            (true, Some(c)) => {
                let wave = libm::sin(2.0 * std::f64::consts::PI * fit.hz * m.t);
                (c.optimum_slip + fit.dither * wave).clamp(0.02, 0.95)
            }
            // The catalogue's best candidate, once there is a choice to make.
            (false, Some(_)) if fit.select && self.samples >= MIN_SAMPLES => match best_candidate {
                Some((k, _)) => self.candidates[k].peak().0,
                None => fit.start,
            },
            // The first 20 samples only explore around the starting target.
            _ => {
                let wave = libm::sin(2.0 * std::f64::consts::PI * fit.hz * m.t);
                (fit.start + fit.dither * wave).clamp(0.02, 0.95)
            }
        };
        self.set_target(target);
    }

    /// True while the fit method steers by its fitted curve (rather than by the catalogue's
    /// best candidate, in selection).
    fn fit_chosen(&self) -> bool {
        self.fit_steers() == Some(true)
    }

    /// The friction curve the law believes: the fitted Burckhardt curve while the fit steers,
    /// or the identified surface's table; before either, the candidate surface that fits the
    /// samples best so far (None before any sample). Resolved once, evaluated at many slips.
    pub fn believed_curve(&self) -> Option<BelievedCurve<'_>> {
        if self.fit_chosen() {
            if let Some(c) = self.fit.as_ref().and_then(|f| f.curve.best()) {
                return Some(BelievedCurve::Burckhardt(c.coefficients));
            }
        }
        let k = match (self.fit.is_none(), self.best) {
            (true, Some(b)) => b,
            _ => self.best_fitting()?.0,
        };
        Some(BelievedCurve::Table(&self.candidates[k]))
    }

    /// The surface identified so far: the catalogue's choice, or with the (selecting) fit
    /// method the nearest built-in surface, whether or not it steers (None for the fit alone).
    pub fn identified(&self) -> Option<&'static str> {
        match &self.fit {
            None => self.best.map(|k| SURFACES[k].name),
            Some(f) if f.select && self.samples >= MIN_SAMPLES => {
                self.best_fitting().map(|(k, _)| SURFACES[k].name)
            }
            Some(_) => None,
        }
    }

    /// With the fit method, whether the fitted curve steers the target now (false: the
    /// nearest built-in surface does); None for the catalogue method.
    pub fn fit_steers(&self) -> Option<bool> {
        self.fit.as_ref().map(|f| f.chosen)
    }

    /// The last friction estimate used.
    pub fn mu_filtered(&self) -> Option<f64> {
        self.mu
    }

    /// Takes in one sample; returns the identified surface's index (catalogue method). Either
    /// method keeps the candidates' misfits: the surface that fits best so far is the
    /// prediction's curve until the method has chosen ([`Self::believed_curve`]).
    pub fn observe(&mut self, m: &Measurement) -> Option<usize> {
        let usable = m.slip >= self.min_slip && m.slip <= 0.95 && m.v >= 1.0;
        if usable {
            let mu = m.mu_estimate();
            let beta = libm::exp(-m.period / self.forgetting);
            for (r, table) in self.misfit.iter_mut().zip(&self.candidates) {
                let d = mu - table.mu(m.slip);
                *r = beta * *r + d * d;
            }
            self.samples += 1;
        }
        if self.fit.is_some() {
            self.observe_fit(m, usable, libm::exp(-m.period / self.forgetting));
            return None;
        }
        if !usable {
            return self.best;
        }
        self.mu = Some(m.mu_estimate());
        if self.samples < MIN_SAMPLES {
            return self.best;
        }
        let (k, r) = self.best_fitting().expect("candidates");
        let switch = match self.best {
            None => true,
            Some(b) => b != k && r < 0.7 * self.misfit[b],
        };
        if switch {
            self.best = Some(k);
            self.set_target(self.candidates[k].peak().0);
        }
        self.best
    }

    /// The candidate of least misfit so far and its misfit (None before any usable sample).
    fn best_fitting(&self) -> Option<(usize, f64)> {
        if self.samples == 0 {
            return None;
        }
        self.misfit
            .iter()
            .copied()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }
}

impl AbsLaw for SurfaceId {
    fn command(&mut self, m: &Measurement) -> Command {
        self.learn(m);
        self.act(m)
    }

    fn target_slip(&self) -> Option<f64> {
        match &self.inner {
            InnerLaw::Fuzzy(f) => f.target_slip(),
            InnerLaw::SlidingMode(s) => s.target_slip(),
        }
    }
}

impl LearningLaw for SurfaceId {
    fn learn(&mut self, m: &Measurement) {
        self.observe(m);
    }

    fn act(&mut self, m: &Measurement) -> Command {
        match &mut self.inner {
            InnerLaw::Fuzzy(f) => f.command(m),
            InnerLaw::SlidingMode(s) => s.command(m),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::wheel;
    use super::*;
    use crate::abs::friction::burckhardt;

    #[test]
    fn the_fit_method_steers_to_an_off_catalogue_optimum() {
        // The road outside the catalogue: optimum slip 0.275.
        let c = [0.9, 12.0, 0.4];
        let inner = inner_law();
        let mut id =
            SurfaceId::new(InnerLaw::SlidingMode(inner), 0.2, 0.02).with_fit(0.05, 4.0, 0.2, true);
        let mut m = wheel(20.0, 0.15);
        m.omega_dot = 0.0;
        // The wheel follows the target exactly: the slip is where the law last aimed.
        for k in 0..3000 {
            m.t = k as f64 * 1e-3;
            m.slip = id.target_slip().unwrap();
            m.pressure = burckhardt(c, m.slip) * m.normal_load * m.radius / m.gain;
            assert_eq!(id.observe(&m), None);
        }
        let fitted = id.fitted().unwrap();
        assert!((fitted.optimum_slip - 0.275).abs() < 0.03, "{fitted:?}");
        // The fit beats every built-in surface here: it steers, and the nearest surface is
        // only named.
        assert_eq!(id.fit_steers(), Some(true));
        assert!(id.identified().is_some());
    }

    #[test]
    fn on_a_catalogue_road_the_fit_leaves_the_steering_to_the_table() {
        // Samples from the snow table itself: no Burckhardt curve fits them better than the
        // table, so the table's peak steers, without a dither.
        let snow = FrictionTable::builtin(5);
        let fed = |select: bool| {
            let mut id = SurfaceId::new(InnerLaw::SlidingMode(inner_law()), 0.2, 0.02)
                .with_fit(0.05, 4.0, 1.0, select);
            let mut m = wheel(20.0, 0.05);
            m.omega_dot = 0.0;
            for k in 0..400 {
                m.t = k as f64 * 1e-3;
                m.slip = 0.03 + 0.0015 * (k % 100) as f64;
                m.pressure = snow.mu(m.slip) * m.normal_load * m.radius / m.gain;
                id.observe(&m);
            }
            id
        };
        let id = fed(true);
        assert_eq!(id.fit_steers(), Some(false));
        assert_eq!(id.identified(), Some("snow"));
        assert_eq!(id.target_slip(), Some(snow.peak().0));
        // The fit alone steers whatever its misfit.
        let alone = fed(false);
        assert_eq!(alone.fit_steers(), Some(true));
        assert_eq!(alone.identified(), None);
    }

    fn inner_law() -> SlidingModeAbs {
        SlidingModeAbs {
            target: 0.15,
            target_rate: 0.0,
            gain: 40.0,
            boundary: 0.05,
        }
    }

    #[test]
    fn identifies_each_surface_from_a_slip_sweep() {
        for (i, s) in SURFACES.iter().enumerate() {
            let inner = SlidingModeAbs {
                target: 0.15,
                target_rate: 0.0,
                gain: 40.0,
                boundary: 0.05,
            };
            let mut id = SurfaceId::new(InnerLaw::SlidingMode(inner), 0.2, 0.02);
            let mut m = wheel(20.0, 0.05);
            m.omega_dot = 0.0;
            for k in 0..200 {
                m.slip = 0.03 + 0.0015 * (k % 100) as f64;
                m.pressure = burckhardt(s.coefficients, m.slip) * m.normal_load * m.radius / m.gain;
                id.observe(&m);
            }
            assert_eq!(id.identified(), Some(s.name));
            let peak = FrictionTable::builtin(i).peak().0;
            assert_eq!(id.target_slip(), Some(peak));
        }
    }
}
