//! Which integrator a run uses: fixed-step RK4 at the run's `dt`, Dormand-Prince 5(4) with
//! error control (issue 14), or the linearly implicit ROS34PW2 (issue 27), the tracking lab's
//! default. Seeing the step size matter is itself a lesson,
//! so the fixed step stays an option (and the ABS lab's default).

use serde::{Deserialize, Serialize};

use super::dormand_prince::Tolerances;
use crate::error::{check, ConfigError};
use crate::form::{field, is, number, Field, FieldKind};

/// The integration method.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Classical RK4 with the fixed step `dt`.
    #[default]
    Rk4,
    /// Dormand-Prince 5(4), its step chosen by the tolerances; `dt` is then only the first
    /// step tried and the trace's time base (`record_every` steps of `dt` a row).
    DormandPrince,
    /// ROS34PW2, linearly implicit and error-controlled: the tracking lab's stiff sigma mode
    /// taken implicitly (issue 27); the same tolerances.
    Rosenbrock,
}

/// The integrator and its tolerances (read by the error-controlled method only).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegratorConfig {
    /// `rk4`, `dormand_prince` or `rosenbrock`.
    #[serde(default)]
    pub method: Method,
    /// Relative tolerance of a step.
    #[serde(default = "default_rtol")]
    pub rtol: f64,
    /// Absolute tolerance of a step.
    #[serde(default = "default_atol")]
    pub atol: f64,
}

/// The default relative tolerance: every preset's headline metrics within 1 % of a fixed
/// step of `dt / 10` (tests/integrator.rs).
pub const DEFAULT_RTOL: f64 = 1e-8;
/// The default absolute tolerance.
pub const DEFAULT_ATOL: f64 = 1e-10;

/// The tracking lab's relative tolerance, measured on `e` and `u` against their peaks (and
/// `e'` where `u` does not follow `sigma`)
/// (issue 27, item 2): every tracking preset's `e(t)` and `u(t)` within 1e-3 of their peak
/// of RK4 at `dt / 10` under ROS34PW2 (tests/plotted_accuracy.rs); the worst without an
/// actuator limit is `convergence-rich`'s `e`, 4.8e-4. Under a limit the error control runs at
/// [`LIMITED_RTOL_DIVISOR`] times less.
pub const TRACKING_RTOL: f64 = 1e-4;
/// Under an actuator limit (`controller.u_max`) the tracking lab's error control runs at
/// `rtol / 5`: where the limit lets go of `u` inside a step the law has a kink that the error
/// estimate does not see. At 1e-4 itself `example1-limited-freeze`'s `u` is 1.9e-3 of its peak
/// off, at 2e-5 1.2e-4 (the pendulum's anti-windup run at 0.09 s, 2.0e-3 at 3e-5 and 2.1e-4
/// at 2e-5).
pub const LIMITED_RTOL_DIVISOR: f64 = 5.0;
/// The tracking lab's absolute tolerance (where a peak is still zero).
pub const TRACKING_ATOL: f64 = 1e-9;

fn default_rtol() -> f64 {
    DEFAULT_RTOL
}

fn default_atol() -> f64 {
    DEFAULT_ATOL
}

impl Default for IntegratorConfig {
    fn default() -> Self {
        Self {
            method: Method::Rk4,
            rtol: DEFAULT_RTOL,
            atol: DEFAULT_ATOL,
        }
    }
}

impl IntegratorConfig {
    /// The tracking lab's default (issue 27, item 5): ROS34PW2 at [`TRACKING_RTOL`] and
    /// [`TRACKING_ATOL`], measured on what is plotted (item 2).
    pub fn tracking() -> Self {
        Self {
            method: Method::Rosenbrock,
            rtol: TRACKING_RTOL,
            atol: TRACKING_ATOL,
        }
    }

    /// Checks the tolerances (under either method, so a setting kept for later is valid);
    /// `Some` tolerances for the error-controlled method, None for the fixed step.
    pub fn build(&self) -> Result<Option<Tolerances>, ConfigError> {
        check::within("integrator.rtol", self.rtol, 1e-12, 1e-2)?;
        check::within("integrator.atol", self.atol, 1e-14, 1.0)?;
        Ok((self.method != Method::Rk4).then_some(Tolerances {
            rtol: self.rtol,
            atol: self.atol,
        }))
    }

    /// [`Self::build`] for the tracking lab: under an actuator limit (`limited`) the relative
    /// tolerance is divided by [`LIMITED_RTOL_DIVISOR`].
    pub fn build_tracking(&self, limited: bool) -> Result<Option<Tolerances>, ConfigError> {
        Ok(self.build()?.map(|t| Tolerances {
            rtol: if limited {
                t.rtol / LIMITED_RTOL_DIVISOR
            } else {
                t.rtol
            },
            ..t
        }))
    }
}

/// The integrator's form fields, in `group` (the tolerances shown for the error-controlled
/// methods only); `implicit` offers the Rosenbrock-W method (the tracking lab's).
pub fn schema_fields(group: &'static str, implicit: bool) -> Vec<Field> {
    let adaptive = || vec![is("integrator.method", &["dormand_prince", "rosenbrock"])];
    let mut options = vec![
        ("rk4", "RK4, fixed step dt"),
        ("dormand_prince", "Dormand-Prince 5(4), error-controlled"),
    ];
    if implicit {
        options.push((
            "rosenbrock",
            "Rosenbrock-W ROS34PW2, linearly implicit, error-controlled",
        ));
    }
    vec![
        field("integrator.method", "integrator", FieldKind::Select)
            .options(&options)
            .group(group)
            .help(if implicit {
                "ROS34PW2 to a tolerance on e and u (the default), fixed-step RK4 at dt (the report's figures), or Dormand-Prince"
            } else {
                "fixed-step RK4 (the report's figures) or an adaptive step to a tolerance"
            }),
        number("integrator.rtol", "rtol")
            .within(1e-12, 1e-2)
            .when(adaptive())
            .group(group)
            .help(if implicit {
                "relative tolerance of a step, on e, e' and u against their peaks (a fifth of it under an actuator limit)"
            } else {
                "relative tolerance of a step"
            }),
        number("integrator.atol", "atol")
            .within(1e-14, 1.0)
            .when(adaptive())
            .help("absolute tolerance of a step"),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn under_an_actuator_limit_the_tracking_tolerance_is_a_fifth() {
        let c = IntegratorConfig::tracking();
        let free = c.build_tracking(false).unwrap().unwrap();
        let limited = c.build_tracking(true).unwrap().unwrap();
        assert_eq!(free.rtol, TRACKING_RTOL);
        assert_eq!(limited.rtol, TRACKING_RTOL / 5.0);
        assert_eq!(limited.atol, free.atol);
        let rk4 = IntegratorConfig {
            method: Method::Rk4,
            ..c
        };
        assert!(rk4.build_tracking(true).unwrap().is_none());
    }
}
