//! Discrete VSS controllers: the equivalent control (4), Gao's reaching law, and the
//! continuous-time design sampled (sign and saturation), with Kotta's bounds on u.

use glam::{DMat4, DVec4};

use super::plant::LinearPlant;
use super::switching_surface::SwitchingSurface;

/// The laws, in the report's matrix form: `u` and `sigma` have one component per input.
#[derive(Clone, Debug, PartialEq)]
pub enum VssLaw {
    /// `u_k = u_eq,k = -(S B)^-1 S A x_k` (4): `sigma_{k+1} = 0` in one step when `d_k = 0`,
    /// then perfect sliding under a linear law.
    Equivalent,
    /// Gao, Wang and Homaifa's reaching law, per component,
    /// `sigma_{k+1} = (1 - qT) sigma_k - eps T sgn(sigma_k)`:
    /// `u_k = u_eq,k + (S B)^-1 ((1 - qT) sigma_k - eps T sgn(sigma_k))`.
    Gao {
        /// `q > 0`, with `1 - qT > 0`.
        q: f64,
        /// `eps >= 0`.
        eps: f64,
    },
    /// The continuous design (7) sampled at `T`:
    /// `u_k = u_eq,c(x_k) - (S B_c)^-1 k sgn(sigma_k)` with the continuous equivalent control
    /// `-(S B_c)^-1 S A_c x_k`, so that in continuous time each `sigma_i' = -k sgn(sigma_i)`;
    /// with `boundary` the sign becomes `sat(sigma / boundary)`. (With one input and
    /// `S B_c = 1`, as on every designed surface, this is `u_eq,c - k sgn(sigma)`.)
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

/// What a law computes at step `k` (components beyond `m` are zero).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Step {
    /// `sigma_k`.
    pub sigma: DVec4,
    /// The applied `u_k` (after the limit, component by component).
    pub u: DVec4,
    /// `u_eq,k` (4).
    pub u_eq: DVec4,
    /// Kotta's bounds, per component: with one input, exactly the `u` with
    /// `|sigma_{k+1}| < |sigma_k|` when `d_k = 0`; with more, the box around that set.
    pub kotta: [DVec4; 2],
}

/// A law on a plant and a surface, with an optional amplitude limit.
#[derive(Clone, Debug, PartialEq)]
pub struct VssController {
    /// The law.
    pub law: VssLaw,
    /// The surface.
    pub surface: SwitchingSurface,
    /// `|u_i| <= u_max`.
    pub u_max: Option<f64>,
    /// `T`, s.
    pub period: f64,
    sb: DMat4,
    sb_inv: DMat4,
    sa: DMat4,
    /// `((S B_c)^-1, S A_c)` of the continuous plant, when `S B_c` is invertible.
    continuous: Option<(DMat4, DMat4)>,
}

/// `v` with `f` applied to its first `m` components, zeros beyond.
fn map(v: DVec4, m: usize, f: impl Fn(f64) -> f64) -> DVec4 {
    DVec4::from_array(std::array::from_fn(|i| if i < m { f(v[i]) } else { 0.0 }))
}

impl VssController {
    /// The law for `plant` on `surface`, with `(S B)^-1` (checked by the configuration).
    pub fn new(
        law: VssLaw,
        surface: SwitchingSurface,
        plant: &LinearPlant,
        period: f64,
        u_max: Option<f64>,
        sb_inv: DMat4,
    ) -> Self {
        let sb = surface.s * plant.b;
        let sa = surface.times(&plant.a);
        let continuous = plant.continuous.and_then(|(ac, bc)| {
            super::matrix::inverse(&(surface.s * bc), surface.m)
                .map(|inv| (inv, surface.times(&ac)))
        });
        Self {
            law,
            surface,
            u_max,
            period,
            sb,
            sb_inv,
            sa,
            continuous,
        }
    }

    /// Inputs `m`.
    pub fn inputs(&self) -> usize {
        self.surface.m
    }

    /// `S B` of the discrete plant (`m x m`, padded with zeros).
    pub fn sb(&self) -> DMat4 {
        self.sb
    }

    /// `u_eq,k = -(S B)^-1 S A x` (4) at `x`: the input that puts `x_{k+1}` on the surface.
    ///
    /// ```
    /// use glam::DVec4;
    /// use smclab::vss::presets::preset;
    /// use smclab::vss::config::VssKind;
    /// let model = preset("double-integrator", VssKind::Equivalent).build().unwrap();
    /// let (p, c) = (&model.plant, &model.controller);
    /// let x = DVec4::new(1.0, -0.5, 0.0, 0.0);
    /// let u = c.equivalent(x);
    /// // sigma_{k+1} = S (A x + B u_eq) = 0, to rounding.
    /// let sigma_next = c.surface.sigma(p.a * x + p.b * u);
    /// assert!(sigma_next.length() < 1e-12, "{sigma_next}");
    /// ```
    pub fn equivalent(&self, x: DVec4) -> DVec4 {
        -(self.sb_inv * (self.sa * x))
    }

    /// Kotta's bounds at `x`: `sigma_{k+1} = S B (u - u_eq)` when `d_k = 0`, so
    /// `|sigma_{k+1}| < |sigma_k|` (Euclidean) for `u` inside the ellipsoid
    /// `|S B (u - u_eq)| < |sigma|`; its extent along input `i` is
    /// `u_eq,i -+ |sigma| |row_i((S B)^-1)|`. With one input that is the interval
    /// `u_eq -+ |sigma| / |S B|` exactly; it shrinks to `u_eq` on the surface.
    pub fn kotta(&self, x: DVec4) -> [DVec4; 2] {
        let m = self.inputs();
        let (ueq, r) = (self.equivalent(x), self.surface.sigma(x).length());
        let half = DVec4::from_array(std::array::from_fn(|i| {
            if i < m {
                r * self.sb_inv.row(i).length()
            } else {
                0.0
            }
        }));
        [ueq - half, ueq + half]
    }

    /// The law at `x`.
    pub fn step(&self, x: DVec4) -> Step {
        let m = self.inputs();
        let sigma = self.surface.sigma(x);
        let u_eq = self.equivalent(x);
        let t = self.period;
        let u = match self.law {
            VssLaw::Equivalent => u_eq,
            VssLaw::Gao { q, eps } => {
                u_eq + self.sb_inv * map(sigma, m, |s| (1.0 - q * t) * s - eps * t * sgn(s))
            }
            VssLaw::Sampled { k, boundary } => {
                let (sbc_inv, sac) = self
                    .continuous
                    .expect("a sampled law has a continuous plant with S B_c invertible");
                let switch = match boundary {
                    Some(phi) => map(sigma, m, |s| (s / phi).clamp(-1.0, 1.0)),
                    None => map(sigma, m, sgn),
                };
                -(sbc_inv * (sac * x)) - sbc_inv * (switch * k)
            }
        };
        let u = match self.u_max {
            Some(l) => map(u, m, |v| v.clamp(-l, l)),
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

    /// Gao's predicted band `eps T / (1 - qT)`, for that law (per component).
    pub fn predicted_band(&self) -> Option<f64> {
        match self.law {
            VssLaw::Gao { q, eps } => Some(eps * self.period / (1.0 - q * self.period)),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::matrix::{column, inverse, mat, vec, zoh};
    use super::*;

    fn double_integrator(t: f64) -> LinearPlant {
        let (ac, bc) = (mat(&[vec![0.0, 1.0], vec![0.0, 0.0]]), vec(&[0.0, 1.0]));
        let (a, b) = zoh(ac, bc, t, 2);
        LinearPlant {
            n: 2,
            m: 1,
            a,
            b: column(b),
            continuous: Some((ac, column(bc))),
        }
    }

    fn law(law: VssLaw, s: &[f64], p: &LinearPlant, t: f64, u_max: Option<f64>) -> VssController {
        let surface = SwitchingSurface::row(vec(s));
        let sb_inv = inverse(&(surface.s * p.b), surface.m).unwrap();
        VssController::new(law, surface, p, t, u_max, sb_inv)
    }

    #[test]
    fn equivalent_control_puts_the_next_state_on_the_surface() {
        let p = double_integrator(0.1);
        let c = law(VssLaw::Equivalent, &[2.0, 1.0], &p, 0.1, None);
        let x = vec(&[1.0, -0.5]);
        let s = c.step(x);
        let next = p.step(x, s.u);
        assert!(c.surface.sigma(next)[0].abs() < 1e-15);
        // Kotta's interval: its ends give |sigma_{k+1}| = |sigma_k|, u_eq gives 0.
        for end in s.kotta {
            let at_end = c.surface.sigma(p.step(x, end))[0].abs();
            assert!((at_end - s.sigma[0].abs()).abs() < 1e-12);
        }
        assert!(s.kotta[0][0] < s.u_eq[0] && s.u_eq[0] < s.kotta[1][0]);
    }

    #[test]
    fn gao_law_gives_its_recursion_and_the_sampled_law_its_continuous_copy() {
        let p = double_integrator(0.01);
        let gao = law(
            VssLaw::Gao { q: 5.0, eps: 2.0 },
            &[2.0, 1.0],
            &p,
            0.01,
            None,
        );
        let x = vec(&[1.0, 0.0]);
        let s = gao.step(x);
        let next = gao.surface.sigma(p.step(x, s.u))[0];
        assert!((next - ((1.0 - 0.05) * 2.0 - 0.02)).abs() < 1e-12);
        assert!((gao.predicted_band().unwrap() - 0.02 / 0.95).abs() < 1e-15);
        let sign = VssLaw::Sampled {
            k: 3.0,
            boundary: None,
        };
        let sampled = law(sign.clone(), &[2.0, 1.0], &p, 0.01, Some(2.5));
        // u_eq,c = -(S B_c)^-1 S A_c x = -(2 x2) = 0 at x2 = 0; minus k sgn(sigma) = -3, limited.
        assert_eq!(sampled.step(x).u[0], -2.5);
        let sat = VssLaw::Sampled {
            k: 3.0,
            boundary: Some(4.0),
        };
        assert!((law(sat, &[2.0, 1.0], &p, 0.01, None).step(x).u[0] + 1.5).abs() < 1e-15);
        // With S B_c = 2 the switching term is divided by it: sigma' = -k sgn(sigma) still.
        let doubled = law(sign, &[4.0, 2.0], &p, 0.01, None);
        assert!((doubled.step(x).u[0] + 1.5).abs() < 1e-15);
    }

    #[test]
    fn with_two_inputs_u_eq_zeroes_both_sigmas_and_kotta_boxes_the_ellipsoid() {
        // x1' = x2 + u1, x2' = x1 + u2 (discrete here: A, B as given).
        let a = mat(&[vec![1.0, 0.1], vec![0.1, 1.0]]);
        let b = mat(&[vec![1.0, 0.5], vec![0.0, 1.0]]);
        let p = LinearPlant {
            n: 2,
            m: 2,
            a,
            b,
            continuous: None,
        };
        let s = mat(&[vec![1.0, 0.0], vec![1.0, 2.0]]);
        let surface = SwitchingSurface { s, m: 2 };
        let sb_inv = inverse(&(s * b), 2).unwrap();
        let c = VssController::new(VssLaw::Equivalent, surface, &p, 0.1, None, sb_inv);
        let x = vec(&[0.3, -0.7]);
        let st = c.step(x);
        let next = surface.sigma(p.step(x, st.u));
        assert!(next.length() < 1e-14, "{next}");
        // Each end of the box along u_i, the other input at u_eq, lies on the ellipsoid or
        // outside it: |sigma_{k+1}| >= |sigma_k| there, equal only when row i of (S B)^-1 is
        // along a principal axis.
        for i in 0..2 {
            for end in st.kotta {
                let mut u = st.u_eq;
                u[i] = end[i];
                let r = surface.sigma(p.step(x, u)).length();
                assert!(r >= st.sigma.length() * (1.0 - 1e-12), "input {i}: {r}");
            }
        }
        // Gao per component: each sigma_i follows its own recursion.
        let gao = VssController::new(
            VssLaw::Gao { q: 2.0, eps: 1.0 },
            surface,
            &p,
            0.1,
            None,
            sb_inv,
        );
        let st = gao.step(x);
        let next = surface.sigma(p.step(x, st.u));
        for i in 0..2 {
            let s0 = st.sigma[i];
            let want = 0.8 * s0 - 0.1 * s0.signum();
            assert!((next[i] - want).abs() < 1e-12, "{i}: {} vs {want}", next[i]);
        }
    }
}
