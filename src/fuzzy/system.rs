//! Fuzzy logic system with product inference and the center-average defuzzifier, (11)-(13).

use super::partition::{fire_shoulder_triangle, Partition};
use crate::basis::Regressor;
use crate::basis::{Block2, Firing, NoRuleFires};

/// Most inputs a fuzzy system may have (the rule grid grows as the product of set counts).
pub const MAX_INPUTS: usize = 4;

/// A fuzzy logic system on the full rule grid of its input partitions.
///
/// Rule `l` combines one set of each input; the first input varies slowest, so with inputs
/// `x` (N, P) and `x'` (LN .. LP) rule 1 is (N, LN) and rule 12 is (P, LP), as in the report's
/// Example 1. The output is `u = theta^T xi` (13), with
/// `xi_l = prod_j mu_{F_j^l}(v_j) / sum_l prod_j mu_{F_j^l}(v_j)` (12).
#[derive(Clone, Debug)]
pub struct FuzzySystem {
    partitions: Vec<Partition>,
    strides: Vec<usize>,
    rules: usize,
    // Scratch: firing sets per input, `fired[j][..counts[j]]`.
    fired: Vec<Vec<(usize, f64)>>,
    counts: Vec<usize>,
    /// The centres of both inputs when there are two, both shoulder-triangle partitions.
    shoulder2: Option<[Vec<f64>; 2]>,
}

impl FuzzySystem {
    /// The system on the given partitions (at most [`MAX_INPUTS`]; validated by the caller).
    pub fn new(partitions: Vec<Partition>) -> Self {
        assert!(!partitions.is_empty() && partitions.len() <= MAX_INPUTS);
        let mut strides = vec![1; partitions.len()];
        for j in (0..partitions.len() - 1).rev() {
            strides[j] = strides[j + 1] * partitions[j + 1].sets.len();
        }
        let rules = partitions.iter().map(|p| p.sets.len()).product();
        let fired = partitions
            .iter()
            .map(|p| vec![(0, 0.0); p.sets.len()])
            .collect();
        let counts = vec![0; partitions.len()];
        let shoulder2 = match partitions.as_slice() {
            [a, b] => a
                .centres
                .clone()
                .zip(b.centres.clone())
                .map(|(a, b)| [a, b]),
            _ => None,
        };
        Self {
            partitions,
            strides,
            rules,
            fired,
            counts,
            shoulder2,
        }
    }

    /// Number of rules `m`.
    pub fn rules(&self) -> usize {
        self.rules
    }

    /// Number of inputs `q`.
    pub fn inputs(&self) -> usize {
        self.partitions.len()
    }

    /// The input partitions.
    pub fn partitions(&self) -> &[Partition] {
        &self.partitions
    }

    /// A regressor buffer sized for this system.
    pub fn regressor(&self) -> Regressor {
        Regressor::new(self.rules)
    }

    /// The label of rule `l` (0-based), such as `N & LN`.
    pub fn rule_label(&self, l: usize) -> String {
        let mut parts = Vec::with_capacity(self.partitions.len());
        for (j, p) in self.partitions.iter().enumerate() {
            let set = (l / self.strides[j]) % p.sets.len();
            parts.push(
                p.labels
                    .get(set)
                    .cloned()
                    .unwrap_or_else(|| set.to_string()),
            );
        }
        parts.join(" & ")
    }

    /// Computes the regressor `xi(v)` (12) into `reg`, touching only the rules that fire.
    pub fn evaluate(&mut self, v: &[f64], reg: &mut Regressor) -> Result<(), NoRuleFires> {
        if let Firing::Block(b) = self.fire(v, reg)? {
            reg.set_block(&b);
        }
        Ok(())
    }

    /// The rules that fire at `v` with their `xi` (12): the 2 x 2 [`Block2`] for two
    /// shoulder-triangle inputs (`reg` is left alone), else written into `reg`.
    #[inline(always)]
    pub fn fire<'r>(
        &mut self,
        v: &[f64],
        reg: &'r mut Regressor,
    ) -> Result<Firing<'r>, NoRuleFires> {
        if let Some([c0, c1]) = &self.shoulder2 {
            // Two shoulder-triangle inputs: at most two sets of each fire, held in registers.
            let a = fire_shoulder_triangle(c0, v[0]);
            let b = fire_shoulder_triangle(c1, v[1]);
            let (Some(a), Some(b)) = (a, b) else {
                let input = usize::from(a.is_some());
                return Err(NoRuleFires {
                    input,
                    value: v[input],
                });
            };
            return Ok(Firing::Block(Block2::new(a, b, self.strides[0])));
        }
        self.evaluate_grid(v, reg)?;
        Ok(Firing::Sparse(reg))
    }

    /// [`Self::evaluate`] for any partitions: the firing sets of each input, then the product
    /// over the grid of those sets.
    #[inline(never)]
    #[allow(clippy::needless_range_loop)] // inputs, partitions and digits share the index j
    fn evaluate_grid(&mut self, v: &[f64], reg: &mut Regressor) -> Result<(), NoRuleFires> {
        let q = self.partitions.len();
        for j in 0..q {
            let n = self.partitions[j].fire(v[j], &mut self.fired[j]);
            if n == 0 {
                return Err(NoRuleFires {
                    input: j,
                    value: v[j],
                });
            }
            self.counts[j] = n;
        }
        if q == 2 {
            // The common two-input case without the odometer.
            let stride = self.strides[0];
            reg.set_product(
                &self.fired[0][..self.counts[0]],
                &self.fired[1][..self.counts[1]],
                stride,
            );
            return Ok(());
        }
        reg.clear();
        let mut digit = [0usize; MAX_INPUTS];
        let mut total = 0.0;
        loop {
            let mut strength = 1.0;
            let mut rule = 0;
            for j in 0..q {
                let (set, g) = self.fired[j][digit[j]];
                strength *= g;
                rule += set * self.strides[j];
            }
            reg.push(rule, strength);
            total += strength;
            // Odometer over the firing sets, last input fastest.
            let mut j = q;
            loop {
                if j == 0 {
                    reg.normalise(total);
                    return Ok(());
                }
                j -= 1;
                digit[j] += 1;
                if digit[j] < self.counts[j] {
                    break;
                }
                digit[j] = 0;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fuzzy::membership::Membership;

    fn example_system() -> FuzzySystem {
        let mut p = crate::fuzzy::example_partitions();
        p[0].labels = vec!["N".into(), "P".into()];
        p[1].labels = ["LN", "MN", "SN", "SP", "MP", "LP"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        FuzzySystem::new(p)
    }

    #[test]
    fn twelve_rules_in_report_order() {
        let fs = example_system();
        assert_eq!(fs.rules(), 12);
        assert_eq!(fs.rule_label(0), "N & LN");
        assert_eq!(fs.rule_label(11), "P & LP");
        assert_eq!(fs.rule_label(6), "P & LN");
    }

    /// The regressor as a dense vector over every rule.
    fn dense(reg: &Regressor) -> Vec<f64> {
        let mut out = vec![0.0; reg.rules()];
        for (i, w) in reg.firing() {
            out[i] = w;
        }
        out
    }

    #[test]
    fn xi_sums_to_one_on_the_domain() {
        let mut fs = example_system();
        let mut reg = fs.regressor();
        for i in 0..=40 {
            for k in 0..=60 {
                let v = [-2.0 + 0.1 * i as f64, -30.0 + k as f64];
                fs.evaluate(&v, &mut reg).unwrap();
                let s: f64 = reg.firing().map(|(_, w)| w).sum();
                assert!((s - 1.0).abs() < 1e-12);
                assert!(reg.firing_count() <= 4);
                let norm = reg.norm_sq().sqrt();
                assert!((0.5 - 1e-12..=1.0 + 1e-12).contains(&norm));
            }
        }
    }

    #[test]
    fn known_regressor_value() {
        // x = 0: N = P = 0.5; x' = 2.75: SP = MP = 0.5. Four rules at 0.25 each.
        let mut fs = example_system();
        let mut reg = fs.regressor();
        fs.evaluate(&[0.0, 2.75], &mut reg).unwrap();
        let dense = dense(&reg);
        let mut expect = vec![0.0; 12];
        for l in [3, 4, 9, 10] {
            expect[l] = 0.25;
        }
        assert_eq!(dense, expect);
        let theta: Vec<f64> = (0..12).map(|i| i as f64).collect();
        assert!((reg.dot(&theta) - (3.0 + 4.0 + 9.0 + 10.0) / 4.0).abs() < 1e-12);
        assert!((reg.norm_sq() - 0.25).abs() < 1e-12);
    }

    #[test]
    fn matches_dense_formula_with_gaussians() {
        // Direct evaluation of (12) over all rules, against the sparse path.
        let a = Partition {
            name: "a".into(),
            labels: vec![],
            sets: vec![
                Membership::Gaussian([-1.0, 0.7]),
                Membership::Gaussian([0.0, 0.5]),
                Membership::Gaussian([1.0, 0.9]),
            ],
            domain: [-2.0, 2.0],
            centres: None,
        };
        let b = Partition {
            name: "b".into(),
            labels: vec![],
            sets: vec![
                Membership::Trapezoid([-3.0, -1.0, 0.0, 1.0]),
                Membership::RightShoulder([-0.5, 2.0]),
            ],
            domain: [-2.0, 2.0],
            centres: None,
        };
        let mut fs = FuzzySystem::new(vec![a.clone(), b.clone()]);
        let mut reg = fs.regressor();
        let v = [0.3, 0.2];
        fs.evaluate(&v, &mut reg).unwrap();
        let dense = dense(&reg);
        let mut raw = Vec::new();
        for sa in &a.sets {
            for sb in &b.sets {
                raw.push(sa.grade(v[0]) * sb.grade(v[1]));
            }
        }
        let total: f64 = raw.iter().sum();
        for (l, r) in raw.iter().enumerate() {
            assert!((dense[l] - r / total).abs() < 1e-14);
        }
    }

    #[test]
    fn no_rule_is_an_error_not_a_nan() {
        let p = Partition {
            name: "x".into(),
            labels: vec![],
            sets: vec![Membership::Triangle([-1.0, 0.0, 1.0])],
            domain: [-0.5, 0.5],
            centres: None,
        };
        let mut fs = FuzzySystem::new(vec![p]);
        let mut reg = fs.regressor();
        assert_eq!(
            fs.evaluate(&[3.0], &mut reg),
            Err(NoRuleFires {
                input: 0,
                value: 3.0
            })
        );
    }

    /// The Example sets, as shoulder-triangle partitions or as explicit sets.
    fn partitions(shoulder: bool) -> Vec<Partition> {
        let mut p = crate::fuzzy::example_partitions();
        if !shoulder {
            for input in &mut p {
                input.centres = None;
            }
        }
        p
    }

    #[test]
    fn the_block_is_the_normalised_product_rule() {
        let mut fast = FuzzySystem::new(partitions(true));
        let mut generic = FuzzySystem::new(partitions(false));
        let (mut a, mut b) = (fast.regressor(), generic.regressor());
        for i in 0..=80 {
            for k in 0..=240 {
                let v = [-2.0 + 0.05 * i as f64, -30.0 + 0.25 * k as f64];
                let Firing::Block(block) = fast.fire(&v, &mut a).unwrap() else {
                    panic!("two shoulder-triangle inputs fire as a block");
                };
                let Firing::Sparse(xi) = generic.fire(&v, &mut b).unwrap() else {
                    panic!("explicit sets fire through the regressor");
                };
                // The block's positive entries are the generic rules, to a rounding.
                let firing: Vec<_> = block.pairs().into_iter().filter(|p| p.1 > 0.0).collect();
                assert_eq!(firing.len(), xi.firing_count(), "at {v:?}");
                for ((r, w), (rg, wg)) in firing.iter().zip(xi.firing()) {
                    assert_eq!(*r, rg, "at {v:?}");
                    assert!((w - wg).abs() < 4.0 * f64::EPSILON, "at {v:?}: {w} {wg}");
                }
                let sum: f64 = block.xi.iter().sum();
                assert!((sum - 1.0).abs() < 4.0 * f64::EPSILON);
            }
        }
    }
}
