//! Structure learning of a self-organising network: a new Gaussian unit where the state has
//! gone far from every centre while the error is large. The two criteria (distance and
//! error) follow the structure learning of self-constructing fuzzy neural networks (Lin, Lin
//! and Shen, and Wai, among others): a unit is added at the current state when the nearest
//! centre is more than `distance` widths away and `|e|` exceeds `error`, up to a cap. Its
//! parameter starts at the network's current estimate there, so the learned function does not
//! jump.

use super::rbf::RbfNetwork;

/// The growth rule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Growth {
    /// Add a unit when the nearest centre is farther than this, in widths.
    pub distance: f64,
    /// ... and the tracking error `|e|` exceeds this.
    pub error: f64,
}

impl Growth {
    /// True when `net` should get a unit at `x` for error `e`: both criteria hold and it has
    /// room.
    pub fn wants(&self, net: &RbfNetwork, x: &[f64], e: f64) -> bool {
        net.units() < net.capacity() && e.abs() > self.error && net.farther_than(x, self.distance)
    }

    /// The index of a unit added to `net` at `x` for error `e`, or None.
    pub fn consider(&self, net: &mut RbfNetwork, x: &[f64], e: f64) -> Option<usize> {
        if self.wants(net, x, e) {
            net.add(x)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::neural::Layout;

    #[test]
    fn a_unit_needs_both_distance_and_error() {
        let mut net = RbfNetwork::new(
            Layout::Centres {
                centres: vec![vec![0.0, 0.0]],
                capacity: 3,
            },
            &[1.0, 1.0],
            true,
        );
        let rule = Growth {
            distance: 1.5,
            error: 0.01,
        };
        assert_eq!(rule.consider(&mut net, &[1.0, 0.0], 1.0), None, "too close");
        assert_eq!(
            rule.consider(&mut net, &[3.0, 0.0], 0.001),
            None,
            "error too small"
        );
        assert_eq!(rule.consider(&mut net, &[3.0, 0.0], -0.5), Some(1));
        assert_eq!(
            rule.consider(&mut net, &[3.5, 0.0], 0.5),
            None,
            "the new unit covers it"
        );
        assert_eq!(rule.consider(&mut net, &[0.0, 5.0], 0.5), Some(2));
        assert_eq!(rule.consider(&mut net, &[9.0, 9.0], 0.5), None, "the cap");
    }
}
