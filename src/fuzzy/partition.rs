//! A partition of one input's operating range into fuzzy sets.

use super::membership::Membership;
use crate::error::ConfigError;

/// The fuzzy sets of one input variable over its operating range `domain`.
#[derive(Clone, Debug, PartialEq)]
pub struct Partition {
    /// Name of the input (`x`, `x'`).
    pub name: String,
    /// Set labels (`N`, `P`), one per set.
    pub labels: Vec<String>,
    /// The sets.
    pub sets: Vec<Membership>,
    /// Operating range `[lower, upper]` on which at least one set must fire.
    pub domain: [f64; 2],
    /// The centres when this is a shoulder-triangle partition (a fast path of [`Self::fire`]).
    pub centres: Option<Vec<f64>>,
}

impl Partition {
    /// The shoulder-triangle partition on sorted `centres`: a left shoulder down from the first
    /// centre, triangles peaking at the inner centres, a right shoulder up to the last. Its
    /// grades sum to one everywhere. Two centres give the pair `N`, `P` of complementary
    /// shoulders.
    pub fn shoulder_triangle(
        name: &str,
        centres: &[f64],
        domain: [f64; 2],
        field: &str,
    ) -> Result<Self, ConfigError> {
        if centres.len() < 2 {
            return Err(ConfigError::new(
                field,
                format!("must list at least 2 centres, got {}", centres.len()),
            ));
        }
        if centres.iter().any(|c| !c.is_finite()) || centres.windows(2).any(|w| w[0] >= w[1]) {
            return Err(ConfigError::new(
                field,
                format!("must be finite and strictly increasing, got {centres:?}"),
            ));
        }
        let n = centres.len();
        let mut sets = Vec::with_capacity(n);
        sets.push(Membership::LeftShoulder([centres[0], centres[1]]));
        for i in 1..n - 1 {
            sets.push(Membership::Triangle([
                centres[i - 1],
                centres[i],
                centres[i + 1],
            ]));
        }
        sets.push(Membership::RightShoulder([centres[n - 2], centres[n - 1]]));
        let labels = (1..=n).map(|i| format!("{name}{i}")).collect();
        Ok(Self {
            name: name.to_string(),
            labels,
            sets,
            domain,
            centres: Some(centres.to_vec()),
        })
    }

    /// Writes `(set index, grade)` for every set with a positive grade at `v` into `out`
    /// and returns how many were written. `out` must hold `self.sets.len()` entries.
    #[inline]
    pub fn fire(&self, v: f64, out: &mut [(usize, f64)]) -> usize {
        if let Some(c) = &self.centres {
            let Some((i, grades)) = fire_shoulder_triangle(c, v) else {
                return 0;
            };
            let mut n = 0;
            for (k, g) in grades.into_iter().enumerate() {
                if g > 0.0 {
                    out[n] = (i + k, g);
                    n += 1;
                }
            }
            return n;
        }
        let mut n = 0;
        for (i, set) in self.sets.iter().enumerate() {
            let g = set.grade(v);
            if g > 0.0 {
                out[n] = (i, g);
                n += 1;
            }
        }
        n
    }

    /// Checks every set, and that some set fires at every point of `domain`.
    ///
    /// Between two consecutive breakpoints every piecewise-linear set is linear, so the sum of
    /// grades can vanish only at a breakpoint or on a whole interval: checking the breakpoints,
    /// the domain ends and the interval midpoints is exhaustive.
    pub fn validate(&self, field: &str) -> Result<(), ConfigError> {
        let [lo, hi] = crate::error::check::interval(&format!("{field}.domain"), self.domain)?;
        if self.sets.is_empty() {
            return Err(ConfigError::new(
                format!("{field}.sets"),
                "must hold at least one fuzzy set, got none",
            ));
        }
        for (i, s) in self.sets.iter().enumerate() {
            s.validate(&format!("{field}.sets.{i}"))?;
        }
        let mut pts: Vec<f64> = self
            .sets
            .iter()
            .flat_map(Membership::breakpoints)
            .filter(|p| *p > lo && *p < hi)
            .collect();
        pts.push(lo);
        pts.push(hi);
        crate::order::ascending(&mut pts);
        pts.dedup();
        let mids: Vec<f64> = pts.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
        for &p in pts.iter().chain(&mids) {
            if self.sets.iter().all(|s| s.grade(p) <= 0.0) {
                return Err(ConfigError::new(
                    format!("{field}.sets"),
                    format!(
                        "must fire at least one rule everywhere on the domain [{lo}, {hi}], \
                         but no set of input {} fires at {p}",
                        self.name
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// The firing sets of a shoulder-triangle partition on sorted `c` at `v`: at most the two
/// sets `i` and `i + 1` around `v` fire, returned as `(i, [grade of i, grade of i + 1])` (one
/// of the grades is zero at a centre and beyond the outer centres); `None` when `v` is NaN.
///
/// Between `c[i]` and `c[i + 1]` the grades are `(c[i + 1] - v) / w` and `(v - c[i]) / w`,
/// `w = c[i + 1] - c[i]`, computed with one reciprocal of `w`, which depends on `i` alone: the
/// grades are then a multiplication, not a division, after `v` is known. They agree with the
/// membership formulas to a rounding.
#[inline(always)]
pub fn fire_shoulder_triangle(c: &[f64], v: f64) -> Option<(usize, [f64; 2])> {
    let last = c.len() - 1;
    if v.is_nan() {
        return None;
    }
    if v <= c[0] {
        return Some((0, [1.0, 0.0]));
    }
    if v >= c[last] {
        return Some((last - 1, [0.0, 1.0]));
    }
    // c[i] <= v < c[i + 1] for some i < last.
    let mut i = 0;
    while v >= c[i + 1] {
        i += 1;
    }
    let inv = 1.0 / (c[i + 1] - c[i]);
    Some((i, [(c[i + 1] - v) * inv, (v - c[i]) * inv]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn xdot() -> Partition {
        Partition::shoulder_triangle(
            "x'",
            &[-20.0, -5.0, -0.5, 0.5, 5.0, 20.0],
            [-30.0, 30.0],
            "f",
        )
        .unwrap()
    }

    #[test]
    fn shoulder_triangle_sums_to_one() {
        let p = xdot();
        let mut out = [(0, 0.0); 6];
        for k in 0..=6000 {
            let v = -30.0 + 0.01 * k as f64;
            let n = p.fire(v, &mut out);
            assert!((1..=2).contains(&n), "{n} sets fire at {v}");
            let s: f64 = out[..n].iter().map(|o| o.1).sum();
            assert!((s - 1.0).abs() < 1e-12, "sum {s} at {v}");
        }
        p.validate("f").unwrap();
    }

    /// The same sets fire, with the grades of the formulas to a rounding of the reciprocal.
    fn assert_same_firing(a: &[(usize, f64)], b: &[(usize, f64)], v: f64) {
        assert_eq!(a.len(), b.len(), "at {v}");
        for (x, y) in a.iter().zip(b) {
            assert_eq!(x.0, y.0, "at {v}");
            assert!(
                (x.1 - y.1).abs() <= 2.0 * f64::EPSILON,
                "at {v}: {x:?} {y:?}"
            );
        }
    }

    #[test]
    fn fast_path_equals_the_generic_formulas() {
        let fast = xdot();
        let generic = Partition {
            centres: None,
            ..fast.clone()
        };
        let (mut a, mut b) = ([(0, 0.0); 6], [(0, 0.0); 6]);
        for k in 0..=120_000 {
            let v = -30.0 + 0.0005 * k as f64;
            let (na, nb) = (fast.fire(v, &mut a), generic.fire(v, &mut b));
            assert_same_firing(&a[..na], &b[..nb], v);
        }
        for v in [
            -20.0,
            -5.0,
            -0.5,
            0.5,
            5.0,
            20.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            let (na, nb) = (fast.fire(v, &mut a), generic.fire(v, &mut b));
            assert_eq!(&a[..na], &b[..nb], "at {v}");
        }
        assert_eq!(fast.fire(f64::NAN, &mut a), 0);
    }

    #[test]
    fn known_firing() {
        let p = xdot();
        let mut out = [(0, 0.0); 6];
        let n = p.fire(2.75, &mut out);
        assert_eq!(&out[..n], &[(3, 0.5), (4, 0.5)]);
        let n = p.fire(-25.0, &mut out);
        assert_eq!(&out[..n], &[(0, 1.0)]);
    }

    #[test]
    fn gap_in_the_domain_is_rejected() {
        let p = Partition {
            name: "x".into(),
            labels: vec!["A".into(), "B".into()],
            sets: vec![
                Membership::Triangle([-2.0, -1.0, 0.0]),
                Membership::Triangle([0.5, 1.0, 2.0]),
            ],
            domain: [-1.5, 1.5],
            centres: None,
        };
        let e = p.validate("fuzzy.inputs.0").unwrap_err();
        assert_eq!(e.field, "fuzzy.inputs.0.sets");
        assert!(e.message.contains("no set of input x fires at 0"), "{e}");
    }

    #[test]
    fn touching_triangles_leave_a_hole_at_the_joint() {
        // Grades vanish exactly at 0, where one triangle ends and the next begins.
        let p = Partition {
            name: "x".into(),
            labels: vec![],
            sets: vec![
                Membership::Triangle([-1.0, -0.5, 0.0]),
                Membership::Triangle([0.0, 0.5, 1.0]),
            ],
            domain: [-0.9, 0.9],
            centres: None,
        };
        assert!(p.validate("in").is_err());
    }

    #[test]
    fn bad_centres() {
        assert!(Partition::shoulder_triangle("x", &[1.0], [-1.0, 1.0], "c").is_err());
        let e = Partition::shoulder_triangle("x", &[1.0, 0.0], [-1.0, 1.0], "c").unwrap_err();
        assert!(e.message.contains("strictly increasing"));
    }
}
