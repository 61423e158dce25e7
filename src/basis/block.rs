//! The 2 x 2 block of firing rules of two shoulder-triangle inputs.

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
