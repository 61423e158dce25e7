//! The regressor `xi` of an approximator `theta^T xi` (13) (a fuzzy system, an RBF network),
//! stored sparsely: only the firing rules or units.

use super::block::Block2;

/// The normalised firing strengths `xi_l` of the rules that fire, as (rule index, strength)
/// pairs. The strengths sum to one. `theta^T xi` (13) is [`Regressor::dot`].
#[derive(Clone, Debug)]
pub struct Regressor {
    pairs: Vec<(usize, f64)>,
    len: usize,
    rules: usize,
    /// Room for a dense `xi`, one entry a rule, zeros included.
    dense: Vec<f64>,
}

impl Regressor {
    /// An empty regressor with room for all `rules` rules.
    pub fn new(rules: usize) -> Self {
        Self {
            pairs: vec![(0, 0.0); rules],
            len: 0,
            rules,
            dense: vec![0.0; rules],
        }
    }

    /// Total number of rules `m` (the length of the dense `xi`).
    pub fn rules(&self) -> usize {
        self.rules
    }

    pub(crate) fn clear(&mut self) {
        self.len = 0;
    }

    #[inline]
    pub(crate) fn push(&mut self, rule: usize, strength: f64) {
        self.pairs[self.len] = (rule, strength);
        self.len += 1;
    }

    /// The two-input product rule (12): every pair of firing sets `(s0, g0)` of input 1 and
    /// `(s1, g1)` of input 2 fires rule `s0 stride + s1` with `g0 g1`, normalised.
    #[inline(always)]
    pub(crate) fn set_product(&mut self, a: &[(usize, f64)], b: &[(usize, f64)], stride: usize) {
        let n = a.len() * b.len();
        let pairs = &mut self.pairs[..n];
        let mut k = 0;
        let mut total = 0.0;
        for &(s0, g0) in a {
            for &(s1, g1) in b {
                let strength = g0 * g1;
                pairs[k] = (s0 * stride + s1, strength);
                total += strength;
                k += 1;
            }
        }
        self.len = n;
        self.normalise(total);
    }

    /// The dense buffer, to be written whole.
    #[inline]
    pub(crate) fn dense_mut(&mut self) -> &mut [f64] {
        &mut self.dense
    }

    /// The dense buffer as last written.
    #[inline]
    pub(crate) fn dense(&self) -> &[f64] {
        &self.dense
    }

    /// The dense buffer written from the firing rules: `xi_i` at each, zero elsewhere.
    pub(crate) fn scatter(&mut self) -> &[f64] {
        self.dense.fill(0.0);
        for &(i, w) in &self.pairs[..self.len] {
            self.dense[i] = w;
        }
        &self.dense
    }

    /// The pairs of the dense buffer's positive entries.
    pub(crate) fn set_from_dense(&mut self) {
        let mut k = 0;
        for (i, &w) in self.dense.iter().enumerate() {
            if w > 0.0 {
                self.pairs[k] = (i, w);
                k += 1;
            }
        }
        self.len = k;
    }

    /// The firing rules of `block`: those with a positive `xi`.
    #[inline]
    pub(crate) fn set_block(&mut self, block: &Block2) {
        let mut k = 0;
        for (rule, xi) in block.pairs() {
            if xi > 0.0 {
                self.pairs[k] = (rule, xi);
                k += 1;
            }
        }
        self.len = k;
    }

    /// Divides every strength by `total` (the center-average denominator of (11)).
    #[inline]
    pub(crate) fn normalise(&mut self, total: f64) {
        let inv = 1.0 / total;
        for p in &mut self.pairs[..self.len] {
            p.1 *= inv;
        }
    }

    /// The (rule, xi) pairs of the firing rules.
    #[inline]
    pub fn pairs(&self) -> &[(usize, f64)] {
        &self.pairs[..self.len]
    }

    /// The (rule, xi) pairs of the firing rules, by value.
    pub fn firing(&self) -> impl Iterator<Item = (usize, f64)> + Clone + '_ {
        self.pairs().iter().copied()
    }

    /// Number of firing rules.
    pub fn firing_count(&self) -> usize {
        self.len
    }

    /// `theta^T xi`, the output of the fuzzy system (13).
    #[inline]
    pub fn dot(&self, theta: &[f64]) -> f64 {
        let mut s = 0.0;
        for &(i, w) in self.pairs() {
            s += theta[i] * w;
        }
        s
    }

    /// `||xi||^2`; at most one, since the strengths sum to one.
    #[inline]
    pub fn norm_sq(&self) -> f64 {
        let mut s = 0.0;
        for &(_, w) in self.pairs() {
            s += w * w;
        }
        s
    }
}
