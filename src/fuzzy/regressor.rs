//! The regressor `xi` of a fuzzy logic system (13), stored sparsely: only firing rules.

/// The normalised firing strengths `xi_l` of the rules that fire, as (rule index, strength)
/// pairs. The strengths sum to one. `theta^T xi` (13) is [`Regressor::dot`].
#[derive(Clone, Debug)]
pub struct Regressor {
    idx: Vec<usize>,
    w: Vec<f64>,
    len: usize,
    rules: usize,
}

impl Regressor {
    /// An empty regressor with room for all `rules` rules.
    pub fn new(rules: usize) -> Self {
        Self {
            idx: vec![0; rules],
            w: vec![0.0; rules],
            len: 0,
            rules,
        }
    }

    /// Total number of rules `m` (the length of the dense `xi`).
    pub fn rules(&self) -> usize {
        self.rules
    }

    pub(super) fn clear(&mut self) {
        self.len = 0;
    }

    #[inline]
    pub(super) fn push(&mut self, rule: usize, strength: f64) {
        self.idx[self.len] = rule;
        self.w[self.len] = strength;
        self.len += 1;
    }

    /// The two-input product rule (12): every pair of firing sets `(s0, g0)` of input 1 and
    /// `(s1, g1)` of input 2 fires rule `s0 stride + s1` with `g0 g1`, normalised.
    #[inline(always)]
    pub(super) fn set_product(&mut self, a: &[(usize, f64)], b: &[(usize, f64)], stride: usize) {
        let n = a.len() * b.len();
        let (idx, w) = (&mut self.idx[..n], &mut self.w[..n]);
        let mut k = 0;
        let mut total = 0.0;
        for &(s0, g0) in a {
            for &(s1, g1) in b {
                let strength = g0 * g1;
                idx[k] = s0 * stride + s1;
                w[k] = strength;
                total += strength;
                k += 1;
            }
        }
        let inv = 1.0 / total;
        for x in w {
            *x *= inv;
        }
        self.len = n;
    }

    /// The two-input product rule (12) on two partitions of unity: sets `i0`, `i0 + 1` of
    /// input 1 with grades `a`, and `j0`, `j0 + 1` of input 2 with grades `b`. Each input's
    /// grades sum to one, so the denominator of (12) is one and `xi` is the product itself;
    /// rules with a zero product do not fire.
    #[inline(always)]
    pub(super) fn set_unit_product(
        &mut self,
        (i0, a): (usize, [f64; 2]),
        (j0, b): (usize, [f64; 2]),
        stride: usize,
    ) {
        let mut k = 0;
        for (di, ga) in a.into_iter().enumerate() {
            for (dj, gb) in b.into_iter().enumerate() {
                let strength = ga * gb;
                if strength > 0.0 {
                    self.idx[k] = (i0 + di) * stride + j0 + dj;
                    self.w[k] = strength;
                    k += 1;
                }
            }
        }
        self.len = k;
    }

    /// Divides every strength by `total` (the center-average denominator of (11)).
    #[inline]
    pub(super) fn normalise(&mut self, total: f64) {
        let inv = 1.0 / total;
        for w in &mut self.w[..self.len] {
            *w *= inv;
        }
    }

    /// The (rule, xi) pairs of the firing rules.
    pub fn firing(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.idx[..self.len]
            .iter()
            .copied()
            .zip(self.w[..self.len].iter().copied())
    }

    /// Number of firing rules.
    pub fn firing_count(&self) -> usize {
        self.len
    }

    /// `theta^T xi`, the output of the fuzzy system (13).
    #[inline]
    pub fn dot(&self, theta: &[f64]) -> f64 {
        let mut s = 0.0;
        for (&i, &w) in self.idx[..self.len].iter().zip(&self.w[..self.len]) {
            s += theta[i] * w;
        }
        s
    }

    /// The Euclidean norm `||xi||`; at most one, since the strengths sum to one.
    #[inline]
    pub fn norm(&self) -> f64 {
        self.norm_sq().sqrt()
    }

    /// `||xi||^2`.
    #[inline]
    pub fn norm_sq(&self) -> f64 {
        let mut s = 0.0;
        for &w in &self.w[..self.len] {
            s += w * w;
        }
        s
    }

    /// Writes `scale * xi` into the dense vector `out` (zero where no rule fires).
    pub fn write_dense(&self, scale: f64, out: &mut [f64]) {
        out.fill(0.0);
        for (i, w) in self.firing() {
            out[i] = scale * w;
        }
    }
}
