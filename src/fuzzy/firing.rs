//! The rules that fire at one point, in the form a control law reads them.

use super::block::Block2;
use super::regressor::Regressor;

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
