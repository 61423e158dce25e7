//! Adaptation under a limited actuator (report section 6: the existing stable adaptive fuzzy
//! controllers "were developed for systems with unlimited actuators' authority"). With
//! `|u| <= u_max` the adaptation laws (25), (48) keep integrating `sigma` while the actuator
//! cannot act on it, and the parameters wind up. Two protections:
//!
//! - **freeze**: the adaptation stops while the command is beyond the limit (`theta' = 0`), the
//!   simplest conditional integration;
//! - **modified**: the adaptation uses the modified sliding variable `sigma - chi`, where
//!   `chi' = -(mu + k_s) chi + g_hat (u_applied - u_commanded)` is the part of `sigma` that the
//!   saturation caused (it decays as the closed loop makes `sigma` decay, so `sigma - chi`
//!   follows the loop without the limit), and the parameters do not learn the limit's effect. This is the
//!   augmented-error idea of Karason and Annaswamy, "Adaptive control in the presence of input
//!   constraints", IEEE Trans. Automatic Control 39(11), 1994, in the form of the "modified
//!   tracking error" of Farrell and Polycarpou, *Adaptive Approximation Based Control*, Wiley,
//!   2006, for magnitude limits.

use serde::{Deserialize, Serialize};

/// Which protection.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AntiWindup {
    /// None: the laws as the report writes them.
    #[default]
    Off,
    /// Adaptation frozen while the command is beyond the limit.
    Freeze,
    /// Adaptation on the modified sliding variable `sigma - chi`.
    Modified,
}

/// The actuator limit as the adaptation sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    /// `u_max`.
    pub u_max: f64,
    /// The protection (never `Off`: no limit is kept then).
    pub mode: AntiWindup,
}

impl Limit {
    /// The limit a law needs to know: None without an actuator limit or without protection.
    pub fn new(u_max: Option<f64>, mode: AntiWindup) -> Option<Self> {
        match (u_max, mode) {
            (Some(u_max), AntiWindup::Freeze | AntiWindup::Modified) => Some(Self { u_max, mode }),
            _ => None,
        }
    }

    /// The `sigma` the adaptation laws use at command `u`, with the saturation's part `chi`.
    #[inline(always)]
    pub fn adaptation_sigma(&self, sigma: f64, u: f64, chi: f64) -> f64 {
        match self.mode {
            AntiWindup::Freeze if u.abs() > self.u_max => 0.0,
            AntiWindup::Modified => sigma - chi,
            _ => sigma,
        }
    }
}

/// How the adaptation laws read `sigma`: as the report writes it, or protected under a limit.
/// A law is compiled once for each, so the unlimited laws carry no test of the limit.
pub trait AdaptationSigma: Copy {
    /// The `sigma` of the adaptation laws at command `u`, with the saturation's part `chi`.
    fn of(&self, sigma: f64, u: f64, chi: f64) -> f64;
}

/// No actuator limit (or no protection): `sigma` itself.
#[derive(Clone, Copy, Debug)]
pub struct Unlimited;

impl AdaptationSigma for Unlimited {
    #[inline(always)]
    fn of(&self, sigma: f64, _u: f64, _chi: f64) -> f64 {
        sigma
    }
}

impl AdaptationSigma for Limit {
    #[inline(always)]
    fn of(&self, sigma: f64, u: f64, chi: f64) -> f64 {
        self.adaptation_sigma(sigma, u, chi)
    }
}

/// A limit or none, tested where it is read: for the evaluations made once a row or a sample
/// (`Controller::with_law_once`), which need not be compiled once for each.
impl AdaptationSigma for Option<Limit> {
    #[inline(always)]
    fn of(&self, sigma: f64, u: f64, chi: f64) -> f64 {
        match self {
            Some(l) => l.adaptation_sigma(sigma, u, chi),
            None => sigma,
        }
    }
}

/// `chi` one step `dt` on, with `chi' = -rate chi + g_hat du`, `rate = mu + k_s` and `du =
/// u_applied - u_commanded` held over the step (its exact solution then).
pub fn chi_step(chi: f64, rate: f64, dt: f64, g_hat: f64, du: f64) -> f64 {
    let decay = libm::exp(-rate * dt);
    decay * chi + (1.0 - decay) / rate * g_hat * du
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_mode_gives_its_sigma() {
        assert_eq!(Limit::new(None, AntiWindup::Freeze), None);
        assert_eq!(Limit::new(Some(5.0), AntiWindup::Off), None);
        let freeze = Limit::new(Some(5.0), AntiWindup::Freeze).unwrap();
        assert_eq!(freeze.adaptation_sigma(0.3, 4.0, 9.0), 0.3);
        assert_eq!(freeze.adaptation_sigma(0.3, -6.0, 9.0), 0.0);
        let modified = Limit::new(Some(5.0), AntiWindup::Modified).unwrap();
        assert_eq!(modified.adaptation_sigma(0.3, 6.0, 0.1), 0.3 - 0.1);
    }

    #[test]
    fn chi_is_the_exact_filter_of_a_held_deficit() {
        // From 0 with a constant deficit chi tends to g du / mu; one step matches the formula.
        let mut chi = 0.0;
        for _ in 0..100_000 {
            chi = chi_step(chi, 250.0, 2e-5, 100.0, -3.0);
        }
        assert!((chi - 100.0 * -3.0 / 250.0).abs() < 1e-9);
        let one = chi_step(0.2, 250.0, 2e-5, 100.0, -3.0);
        let exact =
            0.2 * (-250.0f64 * 2e-5).exp() + (1.0 - (-250.0f64 * 2e-5).exp()) / 250.0 * -300.0;
        assert!((one - exact).abs() < 1e-15);
    }
}
