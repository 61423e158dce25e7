//! Discrete VSS controllers: the equivalent control (4), Gao's reaching law, and the
//! continuous-time design sampled (sign and saturation), with Kotta's bounds on u.

use glam::{DMat4, DVec4};

use super::plant::LinearPlant;
use super::switching_surface::SwitchingSurface;

/// The laws.
#[derive(Clone, Debug, PartialEq)]
pub enum VssLaw {
    /// `u_k = u_eq,k = -(S B)^-1 S A x_k` (4): `sigma_{k+1} = 0` in one step when `d_k = 0`,
    /// then perfect sliding under a linear law.
    Equivalent,
    /// Gao, Wang and Homaifa's reaching law `sigma_{k+1} = (1 - qT) sigma_k - eps T sgn(sigma_k)`:
    /// `u_k = u_eq,k + (S B)^-1 ((1 - qT) sigma_k - eps T sgn(sigma_k))`.
    Gao {
        /// `q > 0`, with `1 - qT > 0`.
        q: f64,
        /// `eps >= 0`.
        eps: f64,
    },
    /// The continuous design (7) sampled at `T`: `u_k = u_eq,c(x_k) - k sgn(sigma_k)` with the
    /// continuous equivalent control `-(S B_c)^-1 S A_c x_k`; with `boundary` the sign becomes
    /// `sat(sigma / boundary)`.
    Sampled {
        /// Switching gain `k`.
        k: f64,
        /// Boundary-layer half width, or `None` for the pure sign.
        boundary: Option<f64>,
    },
}

/// `sgn` with `sgn(0) = 0`.
fn sgn(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// What a law computes at step `k`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Step {
    /// `sigma_k`.
    pub sigma: f64,
    /// The applied `u_k` (after the limit).
    pub u: f64,
    /// `u_eq,k` (4).
    pub u_eq: f64,
    /// Kotta's interval: the `u` with `|sigma_{k+1}| < |sigma_k|` when `d_k = 0`.
    pub kotta: [f64; 2],
}

/// A law on a plant and a surface, with an optional amplitude limit.
#[derive(Clone, Debug, PartialEq)]
pub struct VssController {
    /// The law.
    pub law: VssLaw,
    /// The surface.
    pub surface: SwitchingSurface,
    /// `|u| <= u_max`.
    pub u_max: Option<f64>,
    /// `T`, s.
    pub period: f64,
    sb: f64,
    sa: DVec4,
    continuous: Option<(f64, DVec4)>,
}

impl VssController {
    /// The law for `plant` on `surface` (with `S B != 0`, checked by the configuration).
    pub fn new(
        law: VssLaw,
        surface: SwitchingSurface,
        plant: &LinearPlant,
        period: f64,
        u_max: Option<f64>,
    ) -> Self {
        let sb = surface.s.dot(plant.b);
        let sa = surface.times(&plant.a);
        let continuous = plant
            .continuous
            .map(|(ac, bc): (DMat4, DVec4)| (surface.s.dot(bc), surface.times(&ac)));
        Self {
            law,
            surface,
            u_max,
            period,
            sb,
            sa,
            continuous,
        }
    }

    /// `S B` of the discrete plant.
    pub fn sb(&self) -> f64 {
        self.sb
    }

    /// `u_eq,k` (4) at `x`.
    pub fn equivalent(&self, x: DVec4) -> f64 {
        -self.sa.dot(x) / self.sb
    }

    /// Kotta's bounds at `x`: `|S A x + S B u| < |sigma|` for `u` strictly inside
    /// `u_eq -+ |sigma| / |S B|`; the interval shrinks to `u_eq` on the surface.
    pub fn kotta(&self, x: DVec4) -> [f64; 2] {
        let (ueq, half) = (
            self.equivalent(x),
            self.surface.sigma(x).abs() / self.sb.abs(),
        );
        [ueq - half, ueq + half]
    }

    /// The law at `x`.
    pub fn step(&self, x: DVec4) -> Step {
        let sigma = self.surface.sigma(x);
        let u_eq = self.equivalent(x);
        let t = self.period;
        let u = match self.law {
            VssLaw::Equivalent => u_eq,
            VssLaw::Gao { q, eps } => {
                u_eq + ((1.0 - q * t) * sigma - eps * t * sgn(sigma)) / self.sb
            }
            VssLaw::Sampled { k, boundary } => {
                let (sbc, sac) = self
                    .continuous
                    .expect("a sampled law has a continuous plant");
                let switch = match boundary {
                    Some(phi) => (sigma / phi).clamp(-1.0, 1.0),
                    None => sgn(sigma),
                };
                -sac.dot(x) / sbc - k * switch
            }
        };
        let u = match self.u_max {
            Some(m) => u.clamp(-m, m),
            None => u,
        };
        Step {
            sigma,
            u,
            u_eq,
            kotta: self.kotta(x),
        }
    }

    /// The band whose entry counts as reaching: Gao's, or the boundary layer of the
    /// saturation law.
    pub fn reaching_band(&self) -> Option<f64> {
        match self.law {
            VssLaw::Sampled { boundary, .. } => boundary,
            _ => self.predicted_band(),
        }
    }

    /// Gao's predicted band `eps T / (1 - qT)`, for that law.
    pub fn predicted_band(&self) -> Option<f64> {
        match self.law {
            VssLaw::Gao { q, eps } => Some(eps * self.period / (1.0 - q * self.period)),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::matrix::{mat, vec, zoh};
    use super::*;

    fn double_integrator(t: f64) -> LinearPlant {
        let (ac, bc) = (mat(&[vec![0.0, 1.0], vec![0.0, 0.0]]), vec(&[0.0, 1.0]));
        let (a, b) = zoh(ac, bc, t, 2);
        LinearPlant {
            n: 2,
            a,
            b,
            continuous: Some((ac, bc)),
        }
    }

    #[test]
    fn equivalent_control_puts_the_next_state_on_the_surface() {
        let p = double_integrator(0.1);
        let c = VssController::new(
            VssLaw::Equivalent,
            SwitchingSurface {
                s: vec(&[2.0, 1.0]),
            },
            &p,
            0.1,
            None,
        );
        let x = vec(&[1.0, -0.5]);
        let s = c.step(x);
        let next = p.step(x, s.u);
        assert!(c.surface.sigma(next).abs() < 1e-15);
        // Kotta's interval: its ends give |sigma_{k+1}| = |sigma_k|, u_eq gives 0.
        for end in s.kotta {
            assert!((c.surface.sigma(p.step(x, end)).abs() - s.sigma.abs()).abs() < 1e-12);
        }
        assert!(s.kotta[0] < s.u_eq && s.u_eq < s.kotta[1]);
    }

    #[test]
    fn gao_law_gives_its_recursion_and_the_sampled_law_its_continuous_copy() {
        let p = double_integrator(0.01);
        let surface = SwitchingSurface {
            s: vec(&[2.0, 1.0]),
        };
        let gao = VssController::new(VssLaw::Gao { q: 5.0, eps: 2.0 }, surface, &p, 0.01, None);
        let x = vec(&[1.0, 0.0]);
        let s = gao.step(x);
        let next = surface.sigma(p.step(x, s.u));
        assert!((next - ((1.0 - 0.05) * 2.0 - 0.02)).abs() < 1e-12);
        assert!((gao.predicted_band().unwrap() - 0.02 / 0.95).abs() < 1e-15);
        let sampled = VssController::new(
            VssLaw::Sampled {
                k: 3.0,
                boundary: None,
            },
            surface,
            &p,
            0.01,
            Some(2.5),
        );
        // u_eq,c = -(S B_c)^-1 S A_c x = -(2 x2) = 0 at x2 = 0; minus k sgn(sigma) = -3, limited.
        assert_eq!(sampled.step(x).u, -2.5);
        let sat = VssController::new(
            VssLaw::Sampled {
                k: 3.0,
                boundary: Some(4.0),
            },
            surface,
            &p,
            0.01,
            None,
        );
        assert!((sat.step(x).u + 1.5).abs() < 1e-15);
    }
}
