//! A plant whose drift is exactly a fuzzy system: `f(x) = theta_true^T xi(x)` on two
//! shoulder-triangle partitions, with a constant `g`. Theorems 1(ii) and 2(ii) assume `f` (and
//! `g`) of this form and `eta = 0`; with this plant and the same sets in the controller, the
//! tracking error goes to zero.

use crate::fuzzy::partition::fire_shoulder_triangle;
use crate::fuzzy::Partition;

/// `x'' = theta_true^T xi(x) + g u`.
#[derive(Clone, Debug, PartialEq)]
pub struct FuzzyBasis {
    centres: [Vec<f64>; 2],
    theta: Vec<f64>,
    g: f64,
}

impl FuzzyBasis {
    /// The plant on `partitions` (two shoulder-triangle partitions, validated by the caller)
    /// with one `theta` per rule and the constant `g`.
    pub fn new(partitions: &[Partition], theta: Vec<f64>, g: f64) -> Self {
        let c = |j: usize| partitions[j].centres.clone().unwrap_or_default();
        Self {
            centres: [c(0), c(1)],
            theta,
            g,
        }
    }

    /// `f(x) = theta_true^T xi(x)` (12)-(13), on the 2 x 2 block of firing rules. Out of
    /// line, so that the other plants' `f` stays small enough to inline.
    #[inline(never)]
    pub fn f(&self, x: &[f64; 2]) -> f64 {
        let (Some((i, a)), Some((j, b))) = (
            fire_shoulder_triangle(&self.centres[0], x[0]),
            fire_shoulder_triangle(&self.centres[1], x[1]),
        ) else {
            return f64::NAN;
        };
        let stride = self.centres[1].len();
        let at = |r: usize, s: usize| self.theta.get(r * stride + s).copied().unwrap_or(0.0);
        a[0] * (b[0] * at(i, j) + b[1] * at(i, j + 1))
            + a[1] * (b[0] * at(i + 1, j) + b[1] * at(i + 1, j + 1))
    }

    /// The constant `g`.
    pub fn g(&self) -> f64 {
        self.g
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fuzzy::FuzzySystem;

    #[test]
    fn f_is_the_fuzzy_system_with_theta_true() {
        let partitions = crate::fuzzy::example_partitions();
        let theta: Vec<f64> = (0..12).map(|i| (i * i) as f64 - 30.0).collect();
        let plant = FuzzyBasis::new(&partitions, theta.clone(), 80.0);
        let mut fs = FuzzySystem::new(partitions);
        let mut reg = fs.regressor();
        for k in 0..500 {
            let x = [
                -2.5 + 5.0 * (k % 25) as f64 / 24.0,
                -35.0 + 70.0 * (k / 25) as f64 / 19.0,
            ];
            fs.evaluate(&x, &mut reg).unwrap();
            assert!((plant.f(&x) - reg.dot(&theta)).abs() < 1e-12, "at {x:?}");
        }
        assert_eq!(plant.g(), 80.0);
    }
}
