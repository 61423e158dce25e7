//! How an error-controlled step measures its error estimate (issue 27, item 2).
//!
//! A method estimates the local error vector `err` of a step from `y` to `y_new`; a norm turns
//! it into one number, and the step is kept when that number is at most 1. The textbook norm
//! is [`Rms`], Hairer et al.'s (4.11) on the state itself. A caller whose plotted quantities
//! are linear maps of the state (the tracking error `e = x - x_d`, the control's part that
//! follows `sigma`) gives its own norm, so that a tolerance means that accuracy on what is
//! plotted.

use super::dormand_prince::Tolerances;

/// A step's error measure: at most 1 keeps the step.
pub trait ErrorNorm {
    /// The scaled size of the error `err` of a step from `y` to `y_new` under `tol`.
    fn norm(&mut self, tol: &Tolerances, y: &[f64], y_new: &[f64], err: &[f64]) -> f64;
}

/// The root mean square of `err_i / sc_i` with `sc_i = atol + rtol max(|y_i|, |y_new_i|)`
/// (Hairer, Norsett and Wanner, *Solving Ordinary Differential Equations I*, (4.11)).
#[derive(Clone, Copy, Debug, Default)]
pub struct Rms;

impl ErrorNorm for Rms {
    fn norm(&mut self, tol: &Tolerances, y: &[f64], y_new: &[f64], err: &[f64]) -> f64 {
        (sum_of_squares(tol, y, y_new, err) / y.len().max(1) as f64).sqrt()
    }
}

/// `sum_i (err_i / sc_i)^2` over the components given, with [`Rms`]'s scale.
pub fn sum_of_squares(tol: &Tolerances, y: &[f64], y_new: &[f64], err: &[f64]) -> f64 {
    y.iter()
        .zip(y_new)
        .zip(err)
        .map(|((&a, &b), &e)| {
            let r = e / (tol.atol + tol.rtol * a.abs().max(b.abs()));
            r * r
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rms_norm_is_hairers() {
        let tol = Tolerances {
            rtol: 1e-3,
            atol: 1e-6,
        };
        // sc = 1e-6 + 1e-3 * 2 = 2.001e-3 and 1e-6 + 1e-3 * 0 = 1e-6.
        let n = Rms.norm(&tol, &[1.0, 0.0], &[2.0, 0.0], &[2.001e-3, 1e-6]);
        assert!((n - 1.0).abs() < 1e-12, "{n}");
        assert_eq!(Rms.norm(&tol, &[], &[], &[]), 0.0);
    }
}
