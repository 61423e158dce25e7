//! The rules that fire at one point, in the form a control law reads them.

use super::regressor::Regressor;

/// The firing rules of a two-input system on two shoulder-triangle partitions: the 2 x 2 block
/// of rules around the point, with `xi` (12) of each, small enough to stay in registers.
///
/// Each partition's grades sum to one, so the denominator of (12) is one and `xi` is the
/// product of the grades. At a centre, or beyond the outer centres, some of the four products
/// are zero: those rules do not fire, and their `xi` of zero adds nothing to `theta^T xi` (13).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Block2 {
    /// The four rules.
    pub rule: [usize; 4],
    /// Their `xi`, zero for a rule that does not fire.
    pub xi: [f64; 4],
}

impl Block2 {
    /// The block of sets `i0`, `i0 + 1` of input 1 with grades `a` and `j0`, `j0 + 1` of input
    /// 2 with grades `b`, on a rule grid whose first input has `stride` rules per set.
    #[inline(always)]
    pub fn new((i0, a): (usize, [f64; 2]), (j0, b): (usize, [f64; 2]), stride: usize) -> Self {
        let (r0, r1) = (i0 * stride + j0, (i0 + 1) * stride + j0);
        Self {
            rule: [r0, r0 + 1, r1, r1 + 1],
            xi: [a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1]],
        }
    }

    /// The (rule, xi) pairs, the non-firing ones with `xi = 0` included.
    #[inline(always)]
    pub fn pairs(&self) -> [(usize, f64); 4] {
        std::array::from_fn(|k| (self.rule[k], self.xi[k]))
    }
}

/// What [`super::FuzzySystem::fire`] found.
#[derive(Clone, Copy, Debug)]
pub enum Firing<'a> {
    /// The 2 x 2 block of two shoulder-triangle inputs.
    Block(Block2),
    /// Any other system: the firing rules written into the regressor.
    Sparse(&'a Regressor),
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fuzzy::{FuzzySystem, Partition};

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
