//! The error-controlled method of a tracking run (issue 27): Dormand-Prince 5(4), or ROS34PW2
//! with the sigma mode's block in its matrix, behind one interface, in the tracking-error
//! coordinates of `adaptive.rs` and with the step's measure of `error_coordinates.rs`.

use super::error_coordinates::StepMeasure;
use crate::basis::NoRuleFires;
use crate::integrator::dormand_prince::Failure;
use crate::integrator::rosenbrock::Ros34pw2;
use crate::integrator::DormandPrince;

/// The right-hand side as the step sees it.
pub(super) type Rhs<'a> = dyn FnMut(f64, &[f64], &mut [f64]) -> Result<(), NoRuleFires> + 'a;

/// The extra components after the run's state: `chi`, then the energy.
pub(super) const EXTRA: usize = 2;

/// The implicit method's matrix `W`: the row of `e''` over `(e, e')` from the sigma mode
/// (`-lambda s_1, -lambda`), and `chi`'s decay rate on the diagonal (`chi' = -chi_rate chi +
/// ...`); zero elsewhere.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Matrix {
    pub(super) row: [f64; 2],
    pub(super) chi_rate: f64,
}

/// The error-controlled method: Dormand-Prince 5(4), or ROS34PW2 with the sigma mode's row
/// of the Jacobian in its matrix.
#[derive(Clone, Debug)]
pub(super) enum Stepper {
    Explicit(Box<DormandPrince>),
    Implicit(Box<Ros34pw2>),
}

impl Stepper {
    pub(super) fn restart(&mut self) {
        match self {
            Stepper::Explicit(m) => m.restart(),
            Stepper::Implicit(m) => m.restart(),
        }
    }
    pub(super) fn next_step(&self) -> f64 {
        match self {
            Stepper::Explicit(m) => m.next_step(),
            Stepper::Implicit(m) => m.next_step(),
        }
    }
    pub(super) fn limit_next_step(&mut self, h: f64) {
        match self {
            Stepper::Explicit(m) => m.limit_next_step(h),
            Stepper::Implicit(m) => m.limit_next_step(h),
        }
    }
    pub(super) fn dense(&self, t: f64, out: &mut [f64]) -> bool {
        match self {
            Stepper::Explicit(m) => m.dense(t, out),
            Stepper::Implicit(m) => m.dense(t, out),
        }
    }
    /// The method, by its configuration name.
    pub(super) fn method(&self) -> crate::integrator::Method {
        match self {
            Stepper::Explicit(_) => crate::integrator::Method::DormandPrince,
            Stepper::Implicit(_) => crate::integrator::Method::Rosenbrock,
        }
    }

    pub(super) fn stats(&self) -> crate::integrator::dormand_prince::Stats {
        match self {
            Stepper::Explicit(m) => m.stats(),
            Stepper::Implicit(m) => m.stats(),
        }
    }

    /// One accepted step in the tracking-error coordinates `[e, e', r_1, r_2, ..]`; for the
    /// implicit method the solve with the matrix `w` is `x_i = b_i h gamma` on every row but
    /// two: `(b_1 + row_0 x_0) / (1 / (h gamma) - row_1)` on `e'` and
    /// `b_chi / (1 / (h gamma) + chi_rate)` on `chi`.
    pub(super) fn step(
        &mut self,
        t: &mut f64,
        y: &mut [f64],
        t_stop: f64,
        f: &mut Rhs,
        w: Matrix,
        norm: &mut StepMeasure,
    ) -> Result<f64, Failure<NoRuleFires>> {
        let chi = y.len() - EXTRA;
        match self {
            Stepper::Explicit(m) => m.step_measured(t, y, t_stop, f, norm),
            Stepper::Implicit(m) => m.step_measured(
                t,
                y,
                t_stop,
                f,
                |_, _, inv, x: &mut [f64]| {
                    for (i, v) in x.iter_mut().enumerate() {
                        if i != 1 {
                            *v /= inv;
                        }
                    }
                    x[chi] *= inv / (inv + w.chi_rate);
                    x[1] = (x[1] + w.row[0] * x[0]) / (inv - w.row[1]);
                },
                norm,
            ),
        }
    }
}
