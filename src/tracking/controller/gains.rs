//! The robust gain `k_s` of `u_s = -k_s sigma` (32), from (33) and (50).
//!
//! Both are evaluated at every instant with the current `||xi||` and `u_a`: the smallest gain
//! the report's inequalities allow, with `h = ||xi|| ||theta_bar - theta_under||`.

/// `k_s` of controller I (33): `d_f^2/(4 eps1) + h^2/(4 eps2) + d^2/(4 eps3)`.
///
/// `disturbance` is `Some((d, eps3))` when a disturbance is modelled, `None` for `eta = 0`
/// (the report's Example 1, where eps3 is not needed).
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

#[cfg(test)]
mod tests {
    use super::*;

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
