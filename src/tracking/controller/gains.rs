//! The robust gain `k_s` of `u_s = -k_s sigma` (32), from (33) and (50).
//!
//! Both are evaluated at every instant with the current `||xi||` and `u_a`: the smallest gain
//! the report's inequalities allow, with `h = ||xi|| ||theta_bar - theta_under||`.

/// `k_s` of controller I (33): `d_f^2/(4 eps1) + h^2/(4 eps2) + d^2/(4 eps3)`.
///
/// `disturbance` is `Some((d, eps3))` when a disturbance is modelled, `None` for `eta = 0`
/// (the report's Example 1, where eps3 is not needed).
///
/// ```
/// use smclab::tracking::controller::gains::k_s_known_g;
/// // d_f = 2, eps1 = 1, h = 4, eps2 = 2: 4/4 + 16/8 = 3; a disturbance d = 3, eps3 = 1.5
/// // adds 9/6 = 1.5.
/// assert_eq!(k_s_known_g(2.0, 1.0, 4.0, 2.0, None), 3.0);
/// assert_eq!(k_s_known_g(2.0, 1.0, 4.0, 2.0, Some((3.0, 1.5))), 4.5);
/// ```
#[inline]
pub fn k_s_known_g(d_f: f64, eps1: f64, h: f64, eps2: f64, disturbance: Option<(f64, f64)>) -> f64 {
    let mut k = d_f * d_f / (4.0 * eps1) + h * h / (4.0 * eps2);
    if let Some((d, eps3)) = disturbance {
        k += d * d / (4.0 * eps3);
    }
    k
}

/// Terms of `k_s` for controller II (50).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnknownGTerms {
    /// `d_f` of (21).
    pub d_f: f64,
    /// `d_g` of (40).
    pub d_g: f64,
    /// `h_f >= ||xi_f|| ||theta_f_bar - theta_f_under||`.
    pub h_f: f64,
    /// `h_g >= ||xi_g|| ||theta_g_bar - theta_g_under|| |u_a|`.
    pub h_g: f64,
    /// `u_a` of (42).
    pub u_a: f64,
    /// Lower bound of `g`, used for the `1/g` of (50) (the tightest value valid for every
    /// `g >= g_lower`).
    pub g_lower: f64,
}

/// `k_s` of controller II (50):
/// `(1/g) ((d_f^2 + u_a^2 d_g^2)/(2 eps1) + h_f^2/(4 eps2) + h_g^2/(4 eps3) + d^2/(4 eps4))`.
///
/// ```
/// use smclab::tracking::controller::gains::{k_s_unknown_g, UnknownGTerms};
/// let t = UnknownGTerms { d_f: 1.0, d_g: 0.5, h_f: 2.0, h_g: 1.0, u_a: 2.0, g_lower: 2.0 };
/// // ((1 + 4 * 0.25)/2 + 4/4 + 1/4 + 16/16) / 2 = (1 + 1 + 0.25 + 1) / 2 = 1.625
/// assert_eq!(k_s_unknown_g(&t, [1.0, 1.0, 1.0], Some((4.0, 4.0))), 1.625);
/// ```
#[inline]
pub fn k_s_unknown_g(t: &UnknownGTerms, eps: [f64; 3], disturbance: Option<(f64, f64)>) -> f64 {
    let [eps1, eps2, eps3] = eps;
    let mut k = (t.d_f * t.d_f + t.u_a * t.u_a * t.d_g * t.d_g) / (2.0 * eps1)
        + t.h_f * t.h_f / (4.0 * eps2)
        + t.h_g * t.h_g / (4.0 * eps3);
    if let Some((d, eps4)) = disturbance {
        k += d * d / (4.0 * eps4);
    }
    k / t.g_lower
}

/// (33) with its constants folded: `k_s = a + c ||xi||^2`, evaluated in the inner loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KnownGGain {
    a: f64,
    c: f64,
}

impl KnownGGain {
    /// Folds (33) for `h = ||xi|| width`, `width = ||theta_bar - theta_under||`.
    pub fn new(d_f: f64, eps: [f64; 2], width: f64, disturbance: Option<(f64, f64)>) -> Self {
        Self {
            a: k_s_known_g(d_f, eps[0], 0.0, eps[1], disturbance),
            c: width * width / (4.0 * eps[1]),
        }
    }

    /// `k_s` at `||xi||^2 = norm_sq`.
    #[inline]
    pub fn at(&self, norm_sq: f64) -> f64 {
        self.a + self.c * norm_sq
    }

    /// The gain with `width^2` multiplied by `ratio` (more units under the same bounds).
    pub fn with_width_scaled(self, ratio: f64) -> Self {
        Self {
            c: self.c * ratio,
            ..self
        }
    }
}

/// (50) with its constants folded:
/// `k_s = a + b u_a^2 + c ||xi||^2 + e ||xi||^2 u_a^2`, evaluated in the inner loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnknownGGain {
    a: f64,
    b: f64,
    c: f64,
    e: f64,
}

impl UnknownGGain {
    /// Folds (50) for `h_f = ||xi|| widths[0]` and `h_g = ||xi|| widths[1] |u_a|`.
    pub fn new(
        d_fg: [f64; 2],
        eps: [f64; 3],
        widths: [f64; 2],
        g_lower: f64,
        disturbance: Option<(f64, f64)>,
    ) -> Self {
        let [eps1, eps2, eps3] = eps;
        let dist = disturbance.map_or(0.0, |(d, eps4)| d * d / (4.0 * eps4));
        Self {
            a: (d_fg[0] * d_fg[0] / (2.0 * eps1) + dist) / g_lower,
            b: d_fg[1] * d_fg[1] / (2.0 * eps1) / g_lower,
            c: widths[0] * widths[0] / (4.0 * eps2) / g_lower,
            e: widths[1] * widths[1] / (4.0 * eps3) / g_lower,
        }
    }

    /// `k_s` at `||xi||^2 = norm_sq` and `u_a`.
    #[inline]
    pub fn at(&self, norm_sq: f64, u_a: f64) -> f64 {
        let [p, q] = self.in_u_a(norm_sq);
        p + q * (u_a * u_a)
    }

    /// The gain with both `widths^2` multiplied by `ratio` (more units under the same bounds).
    pub fn with_width_scaled(self, ratio: f64) -> Self {
        Self {
            c: self.c * ratio,
            e: self.e * ratio,
            ..self
        }
    }

    /// `[p, q]` with `k_s = p + q u_a^2` at `||xi||^2 = norm_sq`: known before `u_a` is, which
    /// takes the gain off the longest chain of the control law.
    #[inline]
    pub fn in_u_a(&self, norm_sq: f64) -> [f64; 2] {
        [self.a + self.c * norm_sq, self.b + self.e * norm_sq]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folded_gains_equal_the_formulas() {
        let (width_f, width_g) = (1385.64, 346.41);
        for (norm, u_a) in [(0.5, 2.0), (1.0, -7.5), (0.75, 0.0), (0.62, 11.0)] {
            let k33 = k_s_known_g(50.0, 50.0, norm * width_f, 50.0, Some((100.0, 50.0)));
            let folded = KnownGGain::new(50.0, [50.0, 50.0], width_f, Some((100.0, 50.0)));
            assert!((folded.at(norm * norm) - k33).abs() < 1e-9 * k33);
            let t = UnknownGTerms {
                d_f: 50.0,
                d_g: 10.0,
                h_f: norm * width_f,
                h_g: norm * width_g * f64::abs(u_a),
                u_a,
                g_lower: 50.0,
            };
            let k50 = k_s_unknown_g(&t, [50.0, 100.0, 50.0], Some((100.0, 50.0)));
            let folded = UnknownGGain::new(
                [50.0, 10.0],
                [50.0, 100.0, 50.0],
                [width_f, width_g],
                50.0,
                Some((100.0, 50.0)),
            );
            assert!((folded.at(norm * norm, u_a) - k50).abs() < 1e-9 * k50);
        }
    }

    #[test]
    fn formula_33_by_hand() {
        // d_f = 50, eps1 = 50: 12.5; h = 0.5 * 1385.64, eps2 = 50: 2400; d = 100, eps3 = 50: 50.
        let h = 0.5 * (12.0f64).sqrt() * 400.0;
        assert!((k_s_known_g(50.0, 50.0, h, 50.0, None) - 2412.5).abs() < 1e-9);
        assert!((k_s_known_g(50.0, 50.0, h, 50.0, Some((100.0, 50.0))) - 2462.5).abs() < 1e-9);
    }

    #[test]
    fn formula_50_by_hand() {
        let t = UnknownGTerms {
            d_f: 50.0,
            d_g: 10.0,
            h_f: 100.0,
            h_g: 40.0,
            u_a: 2.0,
            g_lower: 50.0,
        };
        // (2500 + 400)/100 = 29; 10000/400 = 25; 1600/200 = 8; 10000/200 = 50 -> 112 / 50.
        let k = k_s_unknown_g(&t, [50.0, 100.0, 50.0], Some((100.0, 50.0)));
        assert!((k - 112.0 / 50.0).abs() < 1e-12);
        let k0 = k_s_unknown_g(&t, [50.0, 100.0, 50.0], None);
        assert!((k0 - 62.0 / 50.0).abs() < 1e-12);
    }
}
