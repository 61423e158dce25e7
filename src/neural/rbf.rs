//! A radial basis function network `theta^T xi(x)` with Gaussian units, the neural
//! counterpart of the fuzzy system (11)-(13): `xi_i = exp(-||(x - c_i) / w||^2 / 2)`, divided by
//! their sum when normalised (then `xi` sums to one, as the fuzzy regressor (12) does).
//! Sanner and Slotine, "Gaussian networks for direct adaptive control", IEEE Trans. Neural
//! Networks 3(6), 1992, use such units with a sliding-mode robust term and the same Lyapunov
//! argument.

use crate::basis::{NoRuleFires, Regressor};

/// Where the units sit.
#[derive(Clone, Debug, PartialEq)]
pub enum Layout {
    /// The full grid of the given coordinates per input (the first input varies slowest,
    /// like the fuzzy rule grid). Each Gaussian is the product of one factor per input, so a
    /// grid evaluates `sum n_j` exponentials instead of `prod n_j`.
    Grid(Vec<Vec<f64>>),
    /// Units at the given centres, `centres[i]` one per input; at most `capacity` of them
    /// (a growing network adds centres up to it).
    Centres {
        /// The centres in use.
        centres: Vec<Vec<f64>>,
        /// Most units (the parameter vectors are this long).
        capacity: usize,
    },
}

/// A Gaussian RBF network.
#[derive(Clone, Debug)]
pub struct RbfNetwork {
    layout: Layout,
    /// `1 / w_j` per input.
    inv_width: Vec<f64>,
    normalised: bool,
    /// Scratch: the per-input factors of a grid.
    factors: Vec<Vec<f64>>,
}

impl RbfNetwork {
    /// The network on `layout` with Gaussian widths `widths` (one per input, > 0).
    pub fn new(layout: Layout, widths: &[f64], normalised: bool) -> Self {
        let factors = match &layout {
            Layout::Grid(axes) => axes.iter().map(|a| vec![0.0; a.len()]).collect(),
            Layout::Centres { .. } => Vec::new(),
        };
        Self {
            layout,
            inv_width: widths.iter().map(|w| 1.0 / w).collect(),
            normalised,
            factors,
        }
    }

    /// The units the parameter vectors have room for (a grid's size, a growing network's cap).
    pub fn capacity(&self) -> usize {
        match &self.layout {
            Layout::Grid(axes) => axes.iter().map(Vec::len).product(),
            Layout::Centres { capacity, .. } => *capacity,
        }
    }

    /// True for a grid of `inputs` inputs.
    pub fn is_grid_of(&self, inputs: usize) -> bool {
        matches!(&self.layout, Layout::Grid(axes) if axes.len() == inputs)
    }

    /// The units in use.
    pub fn units(&self) -> usize {
        match &self.layout {
            Layout::Grid(_) => self.capacity(),
            Layout::Centres { centres, .. } => centres.len(),
        }
    }

    /// The centre of unit `i`.
    pub fn centre(&self, i: usize) -> Vec<f64> {
        match &self.layout {
            Layout::Grid(axes) => {
                let mut rest = i;
                let mut c = vec![0.0; axes.len()];
                for j in (0..axes.len()).rev() {
                    c[j] = axes[j][rest % axes[j].len()];
                    rest /= axes[j].len();
                }
                c
            }
            Layout::Centres { centres, .. } => centres[i].clone(),
        }
    }

    /// The widths `w_j`.
    pub fn widths(&self) -> Vec<f64> {
        self.inv_width.iter().map(|v| 1.0 / v).collect()
    }

    /// True when `xi` is divided by its sum.
    pub fn normalised(&self) -> bool {
        self.normalised
    }

    /// A regressor buffer sized for this network.
    pub fn regressor(&self) -> Regressor {
        Regressor::new(self.capacity())
    }

    /// The smallest distance from `v` to a centre, in widths: `min_i ||(v - c_i) / w||`
    /// (infinite with no unit).
    pub fn nearest(&self, v: &[f64]) -> f64 {
        let d2 = match &self.layout {
            Layout::Centres { centres, .. } => centres
                .iter()
                .map(|c| self.scaled_sq(v, c))
                .fold(f64::INFINITY, f64::min),
            Layout::Grid(_) => (0..self.units())
                .map(|i| self.scaled_sq(v, &self.centre(i)))
                .fold(f64::INFINITY, f64::min),
        };
        d2.sqrt()
    }

    /// Whether every centre is farther than `d` widths from `v`: `nearest(v) > d`. With free
    /// centres (the layout that grows) it is decided unit by unit from the newest (where a
    /// growing network's state has just been), stopping at the first centre within `d`; the
    /// square root is taken of each distance, as `nearest` takes it of the smallest: a root is
    /// monotone, so the two agree exactly. A grid, which does not grow, asks `nearest`.
    pub fn farther_than(&self, v: &[f64], d: f64) -> bool {
        match &self.layout {
            Layout::Centres { centres, .. } => centres
                .iter()
                .rev()
                .all(|c| self.scaled_sq(v, c).sqrt() > d),
            Layout::Grid(_) => self.nearest(v) > d,
        }
    }

    fn scaled_sq(&self, v: &[f64], c: &[f64]) -> f64 {
        v.iter()
            .zip(c)
            .zip(&self.inv_width)
            .map(|((x, c), k)| {
                let d = (x - c) * k;
                d * d
            })
            .sum()
    }

    /// Adds a unit at `centre`; returns its index, or None when the network is full (or a
    /// grid).
    pub fn add(&mut self, centre: &[f64]) -> Option<usize> {
        match &mut self.layout {
            Layout::Centres { centres, capacity } if centres.len() < *capacity => {
                centres.push(centre.to_vec());
                Some(centres.len() - 1)
            }
            _ => None,
        }
    }

    /// A two-input grid writes its units' Gaussians `g(v)` before normalisation, in order, into
    /// `out` (as long as the grid) and returns `Some(k)`, `xi = k g`: `k = 1 / sum g` when
    /// normalised, else 1. Any other network writes nothing and returns None. The errors are
    /// those of [`Self::fire`].
    ///
    /// Leaving the division to the caller takes it off the path from `v` to `theta^T xi`:
    /// `theta^T xi = k (theta^T g)`, and `k` is formed while the sums run.
    #[inline(always)]
    pub fn fire_raw(&mut self, v: &[f64], out: &mut [f64]) -> Result<Option<f64>, NoRuleFires> {
        let (Layout::Grid(axes), [fa, fb]) = (&self.layout, self.factors.as_mut_slice()) else {
            return Ok(None);
        };
        // The units are the outer product of the two axes' factors, and their sum is the
        // product of the axes' sums: g_(i nb + j) = a_i b_j, sum g = (sum a) (sum b).
        let sa = axis_factors(v[0], &axes[0], self.inv_width[0], fa);
        let sb = axis_factors(v[1], &axes[1], self.inv_width[1], fb);
        for (row, &a) in out.chunks_exact_mut(fb.len()).zip(fa.iter()) {
            for (x, &b) in row.iter_mut().zip(fb.iter()) {
                *x = a * b;
            }
        }
        if !self.normalised {
            return Ok(Some(1.0));
        }
        if sa <= 0.0 || sb <= 0.0 {
            let input = usize::from(sa > 0.0);
            return Err(NoRuleFires {
                input,
                value: v[input],
            });
        }
        Ok(Some(1.0 / (sa * sb)))
    }

    /// [`Self::fire_raw`] with the normalisation applied: `xi(v)` of every unit into `out`,
    /// and true; false for a network other than a two-input grid.
    #[inline]
    pub fn fire_dense(&mut self, v: &[f64], out: &mut [f64]) -> Result<bool, NoRuleFires> {
        let Some(k) = self.fire_raw(v, out)? else {
            return Ok(false);
        };
        if k != 1.0 {
            scale(out, k);
        }
        Ok(true)
    }

    /// Writes `xi(v)` into `reg`: every unit with a positive activation, normalised when the
    /// network is. An error when a normalised network has no unit within reach of `v` (every
    /// activation underflows to zero), as a fuzzy system with no rule firing.
    ///
    /// Out of line: the fuzzy system's stage holds a call to it rather than its body.
    #[inline(never)]
    pub fn fire(&mut self, v: &[f64], reg: &mut Regressor) -> Result<(), NoRuleFires> {
        if self.fire_dense(v, reg.dense_mut())? {
            reg.set_from_dense();
            return Ok(());
        }
        reg.clear();
        let mut total = 0.0;
        match &self.layout {
            Layout::Grid(axes) => {
                for (j, axis) in axes.iter().enumerate() {
                    for (f, c) in self.factors[j].iter_mut().zip(axis) {
                        let d = (v[j] - c) * self.inv_width[j];
                        *f = libm::exp(-0.5 * d * d);
                    }
                }
                for unit in 0..self.capacity() {
                    let mut rest = unit;
                    let mut g = 1.0;
                    for j in (0..axes.len()).rev() {
                        g *= self.factors[j][rest % axes[j].len()];
                        rest /= axes[j].len();
                    }
                    if g > 0.0 {
                        reg.push(unit, g);
                        total += g;
                    }
                }
            }
            Layout::Centres { centres, .. } => {
                for (i, c) in centres.iter().enumerate() {
                    let g = libm::exp(-0.5 * self.scaled_sq(v, c));
                    if g > 0.0 {
                        reg.push(i, g);
                        total += g;
                    }
                }
            }
        }
        if self.normalised {
            if total <= 0.0 {
                return Err(NoRuleFires {
                    input: 0,
                    value: v[0],
                });
            }
            reg.normalise(total);
        }
        Ok(())
    }
}

/// The Gaussian factors `exp(-((v - c) / w)^2 / 2)` of one grid axis, written into `out`; returns
/// their sum.
#[inline(always)]
fn axis_factors(v: f64, centres: &[f64], inv_w: f64, out: &mut [f64]) -> f64 {
    let mut sum = 0.0;
    for (f, c) in out.iter_mut().zip(centres) {
        let d = (v - c) * inv_w;
        *f = exp_neg(-0.5 * d * d);
        sum += *f;
    }
    sum
}

/// `2^(j/64)` for `j = 0..64`: `exp(j ln 2 / 64)` by its Taylor series to the 24th power,
/// summed from the smallest term up (within an eps of the rounded value; a test checks it
/// against `exp2`).
const EXP2_TABLE: [f64; 64] = {
    let mut t = [1.0; 64];
    let mut j = 1;
    while j < 64 {
        let x = j as f64 * std::f64::consts::LN_2 / 64.0;
        // Horner from the 24th term down: 1 + x (1 + x/2 (1 + x/3 (...))).
        let mut p = 1.0;
        let mut n = 24;
        while n > 0 {
            p = 1.0 + x / n as f64 * p;
            n -= 1;
        }
        t[j] = p;
        j += 1;
    }
    t
};

/// `exp(x)` for `x <= 0`, inline and without branches, so a loop of Gaussians keeps its
/// values in registers: `x = (64 e + j) ln 2 / 64 + r` with `|r| <= ln 2 / 128`, and
/// `exp(x) = 2^e 2^(j/64) exp(r)`, `2^(j/64)` from [`EXP2_TABLE`] and `exp(r)` by its Taylor
/// series to `r^5` (truncation below 4e-17): within 3 eps relative of `exp` (2 measured).
/// `x` below -708 is taken as -708 (a result under 1e-307 where `exp` gives less).
#[inline(always)]
fn exp_neg(x: f64) -> f64 {
    // ln 2 / 64 in two parts (Cody and Waite): HI has 32 significant bits, so k HI is exact
    // for the |k| < 2^17 that occur, and LO is the rest.
    const HI: f64 = 0.010_830_424_693_267_56;
    const LO: f64 = 2.981_585_826_985_293_3e-12;
    // Adding 1.5 * 2^52 rounds to an integer held in the low bits (no rounding instruction).
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    let x = if x < -708.0 { -708.0 } else { x };
    let shifted = x * (64.0 / std::f64::consts::LN_2) + SHIFT;
    let k = shifted.to_bits() as i32;
    let kd = shifted - SHIFT;
    let r = (x - kd * HI) - kd * LO;
    let r2 = r * r;
    let p = (1.0 + r) + r2 * ((0.5 + r * (1.0 / 6.0)) + r2 * (1.0 / 24.0 + r * (1.0 / 120.0)));
    let two_e = f64::from_bits(((i64::from(k >> 6) + 1023) as u64) << 52);
    EXP2_TABLE[(k & 63) as usize] * p * two_e
}

#[inline(always)]
fn scale(values: &mut [f64], by: f64) {
    for x in values {
        *x *= by;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plain formula: every unit's Gaussian, then the division by the sum.
    fn dense(net: &RbfNetwork, v: &[f64]) -> Vec<f64> {
        let w = net.widths();
        let raw: Vec<f64> = (0..net.capacity())
            .map(|i| {
                if i >= net.units() {
                    return 0.0;
                }
                let c = net.centre(i);
                let d2: f64 = (0..v.len()).map(|j| ((v[j] - c[j]) / w[j]).powi(2)).sum();
                (-d2 / 2.0).exp()
            })
            .collect();
        let total: f64 = raw.iter().sum();
        if net.normalised() {
            raw.iter().map(|r| r / total).collect()
        } else {
            raw
        }
    }

    fn as_dense(reg: &Regressor) -> Vec<f64> {
        let mut out = vec![0.0; reg.rules()];
        for (i, w) in reg.firing() {
            out[i] = w;
        }
        out
    }

    #[test]
    fn the_inline_exponential_is_within_three_eps_of_libm() {
        for (j, t) in EXP2_TABLE.iter().enumerate() {
            let exact = libm::exp2(j as f64 / 64.0);
            assert!(
                (t - exact).abs() <= f64::EPSILON * exact,
                "2^({j}/64): {t} {exact}"
            );
        }
        let mut worst = 0.0f64;
        for k in 0..200_000u64 {
            // Dense near zero, where the Gaussians live, and across the whole range.
            let x = if k % 2 == 0 {
                -0.5 * (k as f64 / 20_000.0).powi(2)
            } else {
                -708.0 * (k as f64 / 200_000.0)
            };
            let (a, b) = (exp_neg(x), libm::exp(x));
            worst = worst.max((a - b).abs() / (b * f64::EPSILON));
        }
        assert!(worst <= 3.0, "worst error {worst} eps (2 measured)");
        assert_eq!(exp_neg(0.0), 1.0);
        assert!(exp_neg(-800.0) > 0.0 && exp_neg(-800.0) < 1e-307);
    }

    #[test]
    fn grid_and_centres_match_the_plain_gaussian_formula() {
        let axes = vec![vec![-1.5, 0.0, 1.5], vec![-20.0, -5.0, 5.0, 20.0]];
        for normalised in [true, false] {
            let mut grid = RbfNetwork::new(Layout::Grid(axes.clone()), &[1.0, 8.0], normalised);
            let centres: Vec<Vec<f64>> = (0..12).map(|i| grid.centre(i)).collect();
            assert_eq!(
                centres[5],
                vec![0.0, -5.0],
                "the first input varies slowest"
            );
            let mut free = RbfNetwork::new(
                Layout::Centres {
                    centres,
                    capacity: 16,
                },
                &[1.0, 8.0],
                normalised,
            );
            let (mut a, mut b) = (grid.regressor(), free.regressor());
            for k in 0..400 {
                let v = [
                    -2.0 + 4.0 * (k % 20) as f64 / 19.0,
                    -30.0 + 60.0 * (k / 20) as f64 / 19.0,
                ];
                grid.fire(&v, &mut a).unwrap();
                free.fire(&v, &mut b).unwrap();
                for (x, y) in as_dense(&a).iter().zip(dense(&grid, &v)) {
                    // exp(a) exp(b) against exp(a + b): a few roundings apart.
                    assert!((x - y).abs() <= 1e-13 * y.abs(), "grid at {v:?}: {x} {y}");
                }
                let db = as_dense(&b);
                for (x, y) in db.iter().zip(dense(&free, &v)) {
                    assert!(
                        (x - y).abs() <= 1e-13 * y.abs(),
                        "centres at {v:?}: {x} {y}"
                    );
                }
                if normalised {
                    assert!((db.iter().sum::<f64>() - 1.0).abs() < 1e-12);
                }
            }
        }
    }

    #[test]
    fn a_network_grows_to_its_cap_and_measures_distance_in_widths() {
        let mut net = RbfNetwork::new(
            Layout::Centres {
                centres: vec![vec![0.0, 0.0]],
                capacity: 2,
            },
            &[0.5, 2.0],
            true,
        );
        assert!((net.nearest(&[1.0, 2.0]) - 5f64.sqrt()).abs() < 1e-12);
        assert!((net.nearest(&[1.0, 0.0]) - 2.0).abs() < 1e-12);
        assert_eq!(net.add(&[1.0, 0.0]), Some(1));
        assert_eq!(net.add(&[2.0, 0.0]), None, "full");
        assert_eq!(net.units(), 2);
        assert_eq!(net.nearest(&[1.0, 0.0]), 0.0);
        // Far from every unit a normalised network fires nothing: an error, not a NaN.
        let mut reg = net.regressor();
        assert!(net.fire(&[1e6, 0.0], &mut reg).is_err());
    }

    /// The growth rule's early-stopping test against the distance it stands for, on random
    /// networks of either layout, random points and thresholds, and thresholds equal to a
    /// unit's own distance (where `>` decides).
    #[test]
    fn farther_than_is_the_nearest_distance_compared() {
        use crate::rng::uniform_pm1;
        let grid = RbfNetwork::new(
            Layout::Grid(vec![vec![-1.5, 0.0, 1.5], vec![-20.0, -5.0, 5.0, 20.0]]),
            &[1.0, 8.0],
            true,
        );
        for seed in 0..200u64 {
            let r = |i: u64| uniform_pm1(seed, 7, i);
            let centres = (0..1 + seed % 9)
                .map(|i| vec![3.0 * r(2 * i), 30.0 * r(2 * i + 1)])
                .collect();
            let free = RbfNetwork::new(
                Layout::Centres {
                    centres,
                    capacity: 16,
                },
                &[0.5 + r(100).abs(), 4.0 + 4.0 * r(101)],
                true,
            );
            for net in [&grid, &free] {
                let v = [3.0 * r(200), 30.0 * r(201)];
                let nearest = net.nearest(&v);
                for d in [nearest, nearest * (1.0 + 1e-15), 2.0 * r(300).abs()] {
                    assert_eq!(net.farther_than(&v, d), nearest > d, "{v:?} {d}");
                }
            }
        }
    }
}
