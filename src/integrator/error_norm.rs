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
///
/// A component whose error is exactly zero adds nothing and is passed over without its
/// division: most of an adaptive law's parameters do not move in a step (the rules that do
/// not fire), so most of the tracking lab's errors are zero. With `atol > 0` (the
/// configuration's rule) such a term is an exact zero, and adding it leaves a sum as it is,
/// so this is the sum of every term (`sum_of_squares_textbook`, in the tests,
/// holds it to that), save that a sum of zeros may be +0 where that one is -0.
pub fn sum_of_squares(tol: &Tolerances, y: &[f64], y_new: &[f64], err: &[f64]) -> f64 {
    let mut sum = 0.0;
    for ((&a, &b), &e) in y.iter().zip(y_new).zip(err) {
        if e != 0.0 {
            let r = e / (tol.atol + tol.rtol * a.abs().max(b.abs()));
            sum += r * r;
        }
    }
    sum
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

    /// The sum as (4.11) writes it: every term.
    fn sum_of_squares_textbook(tol: &Tolerances, y: &[f64], y_new: &[f64], err: &[f64]) -> f64 {
        y.iter()
            .zip(y_new)
            .zip(err)
            .map(|((&a, &b), &e)| {
                let r = e / (tol.atol + tol.rtol * a.abs().max(b.abs()));
                r * r
            })
            .sum()
    }

    #[test]
    fn the_sum_that_passes_over_zero_errors_is_the_sum_of_every_term() {
        let r = |k: u64| crate::rng::uniform_pm1(11, k, 0);
        for case in 0..500u64 {
            let n = (case % 40) as usize;
            let tol = Tolerances {
                rtol: 10f64.powf(-2.0 - 6.0 * r(case).abs()),
                // atol > 0, as the configuration requires (at least 1e-14).
                atol: if case % 7 == 0 { 1e-14 } else { 1e-9 },
            };
            let pick = |k: u64| match (case + k) % 23 {
                0 => -0.0,
                1 => f64::INFINITY,
                2 if case % 5 == 0 => f64::NAN,
                _ => r(case * 1000 + k) * 10f64.powi((k % 7) as i32 - 3),
            };
            let y: Vec<f64> = (0..n as u64).map(&pick).collect();
            let y_new: Vec<f64> = (0..n as u64).map(|i| pick(100 + i)).collect();
            // Most errors exactly zero, as most parameters of a step are.
            let err: Vec<f64> = (0..n as u64)
                .map(|i| {
                    if (case + i) % 3 == 0 {
                        pick(200 + i)
                    } else {
                        0.0
                    }
                })
                .collect();
            let fast = sum_of_squares(&tol, &y, &y_new, &err);
            let plain = sum_of_squares_textbook(&tol, &y, &y_new, &err);
            if plain.is_nan() {
                assert!(fast.is_nan(), "case {case}: {fast}");
            } else {
                // Equal, and to the bit unless both are zeros (+0 against -0).
                assert!(fast == plain, "case {case}: {fast} against {plain}");
                assert!(
                    plain == 0.0 || fast.to_bits() == plain.to_bits(),
                    "case {case}"
                );
            }
        }
    }
}
