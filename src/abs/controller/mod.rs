//! ABS controllers, one per wheel unit, behind one interface: none, bang-bang, rule-based
//! (Figure 4), fuzzy (\[25\]), sliding mode (\[24\], \[13\]), sliding-mode optimum search (\[3\]),
//! and road-surface identification around the fuzzy or sliding-mode law.

mod bang_bang;
mod fuzzy;
mod optimum_search;
mod rule_based;
mod sliding_mode;
mod surface_id;

pub use bang_bang::BangBang;
pub use fuzzy::{FuzzyAbs, DEFAULT_TABLE};
pub use optimum_search::OptimumSearch;
pub use rule_based::{Phase, RuleBased};
pub use sliding_mode::SlidingModeAbs;
pub use surface_id::{BelievedCurve, InnerLaw, SurfaceId};

use super::brake::Command;

/// What one wheel's controller measures at a sample: wheel speed and acceleration, vehicle
/// speed and deceleration, brake pressure; never the road's table.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measurement {
    /// Time, s.
    pub t: f64,
    /// Vehicle speed `v`, m/s (the reference speed an ABS estimates; taken as measured).
    pub v: f64,
    /// Vehicle acceleration `v'`, m/s^2 (negative while braking).
    pub v_dot: f64,
    /// Wheel angular speed `omega`, rad/s.
    pub omega: f64,
    /// Wheel angular acceleration `omega'`, rad/s^2.
    pub omega_dot: f64,
    /// Slip (8), `(v - omega R) / v`, computed safely.
    pub slip: f64,
    /// Slip rate `lambda' = ((1 - lambda) v' - R omega') / v`, 1/s.
    pub slip_rate: f64,
    /// Brake pressure `P`, bar.
    pub pressure: f64,
    /// The driver's demand, bar.
    pub driver: f64,
    /// Wheel radius `R`, m.
    pub radius: f64,
    /// Inertia of the wheel unit, kg m^2.
    pub inertia: f64,
    /// Brake torque per bar of the wheel unit, N m/bar.
    pub gain: f64,
    /// Normal load of the wheel unit from the vehicle's known geometry and the measured
    /// deceleration, N.
    pub normal_load: f64,
    /// Controller sample period, s.
    pub period: f64,
}

impl Measurement {
    /// The tire force from the wheel balance `J omega' = F R - K_b P`: `F = (J omega' + K_b P)/R`.
    pub fn tire_force(&self) -> f64 {
        (self.inertia * self.omega_dot + self.gain * self.pressure) / self.radius
    }

    /// The friction coefficient the wheel is using, `F / N`: what surface identification sees.
    pub fn mu_estimate(&self) -> f64 {
        if self.normal_load > 0.0 {
            self.tire_force() / self.normal_load
        } else {
            0.0
        }
    }
}

/// One interface for every ABS controller.
pub trait AbsLaw {
    /// The command for the next sample period.
    fn command(&mut self, m: &Measurement) -> Command;
    /// The slip it aims at now, when it has one.
    fn target_slip(&self) -> Option<f64> {
        None
    }
}

/// A law that learns the road from each sample (surface identification): with a prediction
/// over the delay it learns from the wheel as measured, never from the predicted one (whose
/// tire force is the prediction's own extrapolation), and acts on the predicted one. (The
/// optimum search is left on the predicted sample: its climb correlates its own target with
/// the friction it sees, and the measured friction answers a target T_d late. Learning from
/// the measured wheel raised its dry-asphalt ratio at 50 ms from 1.080 to 1.211.)
pub trait LearningLaw: AbsLaw {
    /// Takes in the measured sample.
    fn learn(&mut self, m: &Measurement);
    /// The command from the (predicted) sample `m`, the learning already done.
    fn act(&mut self, m: &Measurement) -> Command;
}

/// The controllers, dispatched without a vtable.
#[derive(Clone, Debug)]
pub enum AbsController {
    /// The driver's pressure straight to the brake: the wheels lock.
    None,
    /// Apply below the target slip, release above it.
    BangBang(BangBang),
    /// Wheel-deceleration and slip thresholds switching apply, hold and release.
    RuleBased(RuleBased),
    /// Fuzzy logic on slip error and slip rate, giving a pressure rate.
    Fuzzy(FuzzyAbs),
    /// Sliding mode on `sigma = lambda - lambda*`.
    SlidingMode(SlidingModeAbs),
    /// Sliding-mode search for the friction peak, then sliding-mode slip control.
    OptimumSearch(OptimumSearch),
    /// Surface identification moving the target slip of an inner law.
    SurfaceId(Box<SurfaceId>),
}

impl AbsController {
    /// The command for the next sample period.
    pub fn command(&mut self, m: &Measurement) -> Command {
        match self {
            AbsController::None => Command::Pressure(m.driver),
            AbsController::BangBang(c) => c.command(m),
            AbsController::RuleBased(c) => c.command(m),
            AbsController::Fuzzy(c) => c.command(m),
            AbsController::SlidingMode(c) => c.command(m),
            AbsController::OptimumSearch(c) => c.command(m),
            AbsController::SurfaceId(c) => c.command(m),
        }
    }

    /// The command for the next sample period from the predicted sample `predicted`, surface
    /// identification learning from the `measured` one ([`LearningLaw`]).
    pub fn command_predicted(
        &mut self,
        measured: &Measurement,
        predicted: &Measurement,
    ) -> Command {
        match self {
            AbsController::SurfaceId(c) => {
                c.learn(measured);
                c.act(predicted)
            }
            _ => self.command(predicted),
        }
    }

    /// The slip it aims at now, when it has one.
    pub fn target_slip(&self) -> Option<f64> {
        match self {
            AbsController::None => None,
            AbsController::BangBang(c) => c.target_slip(),
            AbsController::RuleBased(c) => c.target_slip(),
            AbsController::Fuzzy(c) => c.target_slip(),
            AbsController::SlidingMode(c) => c.target_slip(),
            AbsController::OptimumSearch(c) => c.target_slip(),
            AbsController::SurfaceId(c) => c.target_slip(),
        }
    }

    /// The friction the controller has estimated, when it estimates one.
    pub fn mu_estimate(&self) -> Option<f64> {
        match self {
            AbsController::OptimumSearch(c) => Some(c.mu_filtered()),
            AbsController::SurfaceId(c) => c.mu_filtered(),
            _ => None,
        }
    }

    /// The curve fitted so far, when the controller fits one.
    pub fn fitted(&self) -> Option<crate::abs::curve_fit::FittedCurve> {
        match self {
            AbsController::SurfaceId(c) => c.fitted(),
            _ => None,
        }
    }

    /// The friction curve the law believes the road has, when it has identified one.
    pub fn believed_curve(&self) -> Option<BelievedCurve<'_>> {
        match self {
            AbsController::SurfaceId(c) => c.believed_curve(),
            _ => None,
        }
    }

    /// Whether the fitted curve steers the target, for identification by fit.
    pub fn fit_steers(&self) -> Option<bool> {
        match self {
            AbsController::SurfaceId(c) => c.fit_steers(),
            _ => None,
        }
    }

    /// The surface identified, when the controller identifies one.
    pub fn identified(&self) -> Option<&'static str> {
        match self {
            AbsController::SurfaceId(c) => c.identified(),
            _ => None,
        }
    }
}

#[cfg(test)]
pub(crate) mod test_support {
    use super::Measurement;

    /// A quarter-car wheel at speed `v` with slip `slip`.
    pub fn wheel(v: f64, slip: f64) -> Measurement {
        Measurement {
            t: 0.1,
            v,
            v_dot: -9.0,
            omega: v * (1.0 - slip) / 0.3,
            omega_dot: -30.0,
            slip,
            slip_rate: 0.0,
            pressure: 50.0,
            driver: 150.0,
            radius: 0.3,
            inertia: 1.0,
            gain: 20.0,
            normal_load: 3678.75,
            period: 1e-3,
        }
    }
}
