//! Membership functions of fuzzy sets, `mu_F(v)` in `[0, 1]`.

use serde::{Deserialize, Serialize};

use crate::error::ConfigError;

/// The shape of one fuzzy set. In JSON: `{"triangle": [a, b, c]}`, `{"trapezoid": [a, b, c, d]}`,
/// `{"left_shoulder": [a, b]}`, `{"right_shoulder": [a, b]}`, `{"gaussian": [centre, width]}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Membership {
    /// Zero outside `(a, c)`, one at `b`, linear between: `a <= b <= c`, `a < c`.
    Triangle([f64; 3]),
    /// Zero outside `(a, d)`, one on `[b, c]`, linear between: `a <= b <= c <= d`, `a < d`.
    Trapezoid([f64; 4]),
    /// One for `v <= a`, zero for `v >= b`, linear between: `a <= b`.
    LeftShoulder([f64; 2]),
    /// Zero for `v <= a`, one for `v >= b`, linear between: `a <= b`.
    RightShoulder([f64; 2]),
    /// `exp(-(v - c)^2 / (2 w^2))`, `w > 0`; never zero.
    Gaussian([f64; 2]),
}

/// Rising edge: 0 up to `a`, 1 from `b`, linear between (a step at `a` when `a == b`).
fn rising(v: f64, a: f64, b: f64) -> f64 {
    if v >= b {
        1.0
    } else if v <= a {
        0.0
    } else {
        (v - a) / (b - a)
    }
}

/// Falling edge: 1 up to `b`, 0 from `c`, linear between.
fn falling(v: f64, b: f64, c: f64) -> f64 {
    if v <= b {
        1.0
    } else if v >= c {
        0.0
    } else {
        (c - v) / (c - b)
    }
}

impl Membership {
    /// The grade `mu(v)`.
    #[inline]
    pub fn grade(&self, v: f64) -> f64 {
        match *self {
            Membership::Triangle([a, b, c]) => rising(v, a, b).min(falling(v, b, c)),
            Membership::Trapezoid([a, b, c, d]) => rising(v, a, b).min(falling(v, c, d)),
            Membership::LeftShoulder([a, b]) => falling(v, a, b),
            Membership::RightShoulder([a, b]) => rising(v, a, b),
            Membership::Gaussian([c, w]) => {
                let z = (v - c) / w;
                libm::exp(-0.5 * z * z)
            }
        }
    }

    /// The points where the shape changes slope; between two of them a piecewise-linear set is
    /// linear (empty for the Gaussian, which is positive everywhere).
    pub fn breakpoints(&self) -> Vec<f64> {
        match *self {
            Membership::Triangle(p) => p.to_vec(),
            Membership::Trapezoid(p) => p.to_vec(),
            Membership::LeftShoulder(p) | Membership::RightShoulder(p) => p.to_vec(),
            Membership::Gaussian(_) => Vec::new(),
        }
    }

    /// Checks the parameters: finite, ordered, non-degenerate.
    pub fn validate(&self, field: &str) -> Result<(), ConfigError> {
        let (params, ok, rule): (&[f64], bool, &str) = match self {
            Membership::Triangle(p) => (
                p,
                p[0] <= p[1] && p[1] <= p[2] && p[0] < p[2],
                "triangle [a, b, c] needs a <= b <= c and a < c",
            ),
            Membership::Trapezoid(p) => (
                p,
                p[0] <= p[1] && p[1] <= p[2] && p[2] <= p[3] && p[0] < p[3],
                "trapezoid [a, b, c, d] needs a <= b <= c <= d and a < d",
            ),
            Membership::LeftShoulder(p) | Membership::RightShoulder(p) => {
                (p, p[0] <= p[1], "shoulder [a, b] needs a <= b")
            }
            Membership::Gaussian(p) => (p, p[1] > 0.0, "gaussian [centre, width] needs width > 0"),
        };
        if params.iter().any(|v| !v.is_finite()) {
            return Err(ConfigError::new(
                field,
                format!("must have finite parameters, got {params:?}"),
            ));
        }
        if !ok {
            return Err(ConfigError::new(field, format!("{rule}, got {params:?}")));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_known_values() {
        let m = Membership::Triangle([-5.0, -0.5, 0.5]);
        assert_eq!(m.grade(-5.0), 0.0);
        assert_eq!(m.grade(-0.5), 1.0);
        assert_eq!(m.grade(0.0), 0.5);
        assert!((m.grade(-2.75) - 0.5).abs() < 1e-15);
        assert_eq!(m.grade(0.6), 0.0);
    }

    #[test]
    fn trapezoid_and_shoulders() {
        let t = Membership::Trapezoid([0.0, 1.0, 2.0, 4.0]);
        assert_eq!(t.grade(0.5), 0.5);
        assert_eq!(t.grade(1.5), 1.0);
        assert_eq!(t.grade(3.0), 0.5);
        let l = Membership::LeftShoulder([-1.5, 1.5]);
        let r = Membership::RightShoulder([-1.5, 1.5]);
        for v in [-3.0, -1.5, -0.2, 0.0, 0.7, 1.5, 9.0] {
            assert!((l.grade(v) + r.grade(v) - 1.0).abs() < 1e-15);
        }
        assert_eq!(l.grade(0.0), 0.5);
        assert_eq!(r.grade(-10.0), 0.0);
    }

    #[test]
    fn gaussian_known_values() {
        let g = Membership::Gaussian([1.0, 2.0]);
        assert_eq!(g.grade(1.0), 1.0);
        assert!((g.grade(3.0) - (-0.5f64).exp()).abs() < 1e-15);
        assert!(g.breakpoints().is_empty());
    }

    #[test]
    fn degenerate_edges_do_not_divide_by_zero() {
        let m = Membership::Triangle([0.0, 0.0, 1.0]);
        assert_eq!(m.grade(0.0), 1.0);
        assert_eq!(m.grade(-1e-300), 0.0);
        assert_eq!(Membership::LeftShoulder([1.0, 1.0]).grade(1.0), 1.0);
    }

    #[test]
    fn validation_names_the_rule() {
        let e = Membership::Triangle([1.0, 0.0, 2.0])
            .validate("fuzzy.inputs.0.sets.1")
            .unwrap_err();
        assert!(e.to_string().contains("a <= b <= c"), "{e}");
        assert!(Membership::Gaussian([0.0, 0.0]).validate("g").is_err());
        assert!(Membership::Trapezoid([0.0, f64::NAN, 1.0, 2.0])
            .validate("t")
            .is_err());
    }
}
