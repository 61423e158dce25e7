//! The covariance matrix adaptation evolution strategy, (mu/mu_w, lambda)-CMA-ES, as N.
//! Hansen writes it in "The CMA evolution strategy: a tutorial" (arXiv:1604.00772, 2016),
//! with its default weights and learning rates, on the unit box of the genes: a sample
//! outside the box is evaluated at its nearest point in the box and ranked with a penalty on
//! its distance. Every normal draw is a counter-based value of (seed, generation, individual),
//! so a run is the same for a seed however its costs are found.

use super::ga::{costs_or_worst, GaResult, GenerationRecord, Progress};
use crate::rng::normal;

/// Stream of the samples' draws.
const SAMPLE: u64 = 21;

/// The starting step size in unit coordinates (a third of the box).
pub const SIGMA0: f64 = 0.3;

/// The strategy's state.
#[derive(Clone, Debug)]
pub struct CmaEs {
    seed: u64,
    generations: usize,
    n: usize,
    lambda: usize,
    weights: Vec<f64>,
    mu_eff: f64,
    c_c: f64,
    c_s: f64,
    c_1: f64,
    c_mu: f64,
    d_s: f64,
    chi_n: f64,
    mean: Vec<f64>,
    sigma: f64,
    /// The covariance `C = B diag(d^2) B^T`, its eigenvectors (columns of `b`) and the square
    /// roots `d` of its eigenvalues.
    c: Vec<Vec<f64>>,
    b: Vec<Vec<f64>>,
    d: Vec<f64>,
    p_s: Vec<f64>,
    p_c: Vec<f64>,
    /// This generation's samples (unclamped) and what is asked (clamped to the box).
    x: Vec<Vec<f64>>,
    asked: Vec<Vec<f64>>,
    generation: usize,
    progress: Progress,
    done: bool,
}

impl CmaEs {
    /// `lambda` samples a generation (at least 4) of `genes` unit genes about `start` (the
    /// box's centre when None), step size [`SIGMA0`].
    pub fn new(
        genes: usize,
        lambda: usize,
        generations: usize,
        seed: u64,
        start: Option<&[f64]>,
    ) -> Self {
        let n = genes.max(1);
        let lambda = lambda.max(4);
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=mu)
            .map(|i| ((lambda as f64 + 1.0) / 2.0).ln() - (i as f64).ln())
            .collect();
        let total: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / total).collect();
        let mu_eff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let nf = n as f64;
        let c_c = (4.0 + mu_eff / nf) / (nf + 4.0 + 2.0 * mu_eff / nf);
        let c_s = (mu_eff + 2.0) / (nf + mu_eff + 5.0);
        let c_1 = 2.0 / ((nf + 1.3).powi(2) + mu_eff);
        let c_mu =
            (1.0 - c_1).min(2.0 * (mu_eff - 2.0 + 1.0 / mu_eff) / ((nf + 2.0).powi(2) + mu_eff));
        let d_s = 1.0 + 2.0 * (((mu_eff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + c_s;
        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        let identity: Vec<Vec<f64>> = (0..n)
            .map(|i| (0..n).map(|j| f64::from(u8::from(i == j))).collect())
            .collect();
        let mean = match start {
            Some(s) => s.iter().map(|u| u.clamp(0.0, 1.0)).collect(),
            None => vec![0.5; n],
        };
        let mut s = Self {
            seed,
            generations,
            n,
            lambda,
            weights,
            mu_eff,
            c_c,
            c_s,
            c_1,
            c_mu,
            d_s,
            chi_n,
            mean,
            sigma: SIGMA0,
            c: identity.clone(),
            b: identity,
            d: vec![1.0; n],
            p_s: vec![0.0; n],
            p_c: vec![0.0; n],
            x: Vec::new(),
            asked: Vec::new(),
            generation: 0,
            progress: Progress::new(n),
            done: false,
        };
        s.sample();
        s
    }

    /// `x_k = m + sigma B D z_k` with `z_k` standard normal; asked at the nearest point of the
    /// box.
    fn sample(&mut self) {
        let n = self.n;
        self.x = (0..self.lambda)
            .map(|k| {
                let z: Vec<f64> = (0..n)
                    .map(|i| {
                        let idx = ((self.generation * self.lambda + k) * n + i) as u64;
                        normal(self.seed, SAMPLE, idx)
                    })
                    .collect();
                (0..n)
                    .map(|i| {
                        let y: f64 = (0..n).map(|j| self.b[i][j] * self.d[j] * z[j]).sum();
                        self.mean[i] + self.sigma * y
                    })
                    .collect()
            })
            .collect();
        self.asked = self
            .x
            .iter()
            .map(|x| x.iter().map(|v| v.clamp(0.0, 1.0)).collect())
            .collect();
    }

    /// The samples whose costs are wanted next; None when done.
    pub fn ask(&self) -> Option<&[Vec<f64>]> {
        (!self.done).then_some(self.asked.as_slice())
    }

    /// Takes the costs of [`Self::ask`]'s samples (NaN or missing counts as the worst) and
    /// updates the mean, the evolution paths, the covariance and the step size.
    pub fn tell(&mut self, costs: &[f64]) -> GenerationRecord {
        let lambda = self.lambda;
        let costs = costs_or_worst(costs, lambda);
        let r = self
            .progress
            .account(self.generation, &self.asked, &costs, &costs);
        if self.generation >= self.generations {
            self.done = true;
            return r;
        }
        self.update(&costs);
        self.generation += 1;
        if !(self.sigma.is_finite() && self.sigma > 0.0) {
            // Nothing left to search with: the rest of the budget is not spent.
            self.done = true;
            return r;
        }
        self.sample();
        r
    }

    /// One generation's update from the costs of its samples (Hansen's tutorial, eqs. 39-47).
    fn update(&mut self, costs: &[f64]) {
        let n = self.n;
        // Rank by the cost at the box's point plus a penalty on the distance to it.
        let ranked: Vec<f64> = self
            .x
            .iter()
            .zip(&self.asked)
            .zip(costs)
            .map(|((x, a), &c)| {
                let d2: f64 = x.iter().zip(a).map(|(u, v)| (u - v).powi(2)).sum();
                if d2 > 0.0 {
                    c + 1e3 * (1.0 + c.abs()) * d2
                } else {
                    c
                }
            })
            .collect();
        let order = crate::order::ranking(&ranked[..self.lambda]);
        let old = self.mean.clone();
        let sigma = self.sigma;
        // y_i = (x_i:lambda - m_old) / sigma for the mu best.
        let ys: Vec<Vec<f64>> = order
            .iter()
            .take(self.weights.len())
            .map(|&k| (0..n).map(|i| (self.x[k][i] - old[i]) / sigma).collect())
            .collect();
        let y_w: Vec<f64> = (0..n)
            .map(|i| self.weights.iter().zip(&ys).map(|(w, y)| w * y[i]).sum())
            .collect();
        for ((m, o), y) in self.mean.iter_mut().zip(&old).zip(&y_w) {
            *m = o + sigma * y;
        }
        // C^(-1/2) y_w = B D^-1 B^T y_w.
        let bt_y: Vec<f64> = (0..n)
            .map(|j| (0..n).map(|i| self.b[i][j] * y_w[i]).sum())
            .collect();
        let inv_sqrt_y: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| self.b[i][j] * bt_y[j] / self.d[j]).sum())
            .collect();
        let cs = (self.c_s * (2.0 - self.c_s) * self.mu_eff).sqrt();
        for (p, y) in self.p_s.iter_mut().zip(&inv_sqrt_y) {
            *p = (1.0 - self.c_s) * *p + cs * y;
        }
        let ps_norm = self.p_s.iter().map(|v| v * v).sum::<f64>().sqrt();
        let g = (self.generation + 1) as i32;
        let h_s = ps_norm / (1.0 - (1.0 - self.c_s).powi(2 * g)).sqrt()
            < (1.4 + 2.0 / (n as f64 + 1.0)) * self.chi_n;
        let h = f64::from(u8::from(h_s));
        let cc = (self.c_c * (2.0 - self.c_c) * self.mu_eff).sqrt();
        for (p, y) in self.p_c.iter_mut().zip(&y_w) {
            *p = (1.0 - self.c_c) * *p + h * cc * y;
        }
        let keep = 1.0 - self.c_1 - self.c_mu + (1.0 - h) * self.c_1 * self.c_c * (2.0 - self.c_c);
        for i in 0..n {
            for j in 0..=i {
                let rank_mu: f64 = self
                    .weights
                    .iter()
                    .zip(&ys)
                    .map(|(w, y)| w * y[i] * y[j])
                    .sum();
                let v = keep * self.c[i][j]
                    + self.c_1 * self.p_c[i] * self.p_c[j]
                    + self.c_mu * rank_mu;
                self.c[i][j] = v;
                self.c[j][i] = v;
            }
        }
        self.sigma *= ((self.c_s / self.d_s) * (ps_norm / self.chi_n - 1.0)).exp();
        let (values, vectors) = symmetric_eigen(&self.c);
        self.b = vectors;
        self.d = values.iter().map(|v| v.max(1e-300).sqrt()).collect();
    }

    /// The best so far and the history.
    pub fn result(&self) -> GaResult {
        self.progress.result()
    }

    /// The current step size, in unit coordinates.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }
}

/// The eigenvalues and eigenvectors (as the columns of the second result) of the symmetric
/// matrix `a`, by cyclic Jacobi rotations until the off-diagonal part is below 1e-15 of the
/// whole (at most 100 sweeps).
pub fn symmetric_eigen(a: &[Vec<f64>]) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = a.len();
    let mut m: Vec<Vec<f64>> = a.to_vec();
    let mut v: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| f64::from(u8::from(i == j))).collect())
        .collect();
    let total: f64 = m.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
    for _ in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| m[i][j] * m[i][j])
            .sum::<f64>()
            .sqrt();
        if off.is_nan() || off <= 1e-15 * total {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                if m[p][q] == 0.0 {
                    continue;
                }
                let theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                // M <- M J on the columns p and q, then J^T M on the rows p and q.
                for row in m.iter_mut() {
                    let (mkp, mkq) = (row[p], row[q]);
                    row[p] = c * mkp - s * mkq;
                    row[q] = s * mkp + c * mkq;
                }
                let (head, tail) = m.split_at_mut(q);
                for (mpk, mqk) in head[p].iter_mut().zip(tail[0].iter_mut()) {
                    let (a, b) = (*mpk, *mqk);
                    *mpk = c * a - s * b;
                    *mqk = s * a + c * b;
                }
                for row in v.iter_mut() {
                    let (vkp, vkq) = (row[p], row[q]);
                    row[p] = c * vkp - s * vkq;
                    row[q] = s * vkp + c * vkq;
                }
            }
        }
    }
    ((0..n).map(|i| m[i][i]).collect(), v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobi_diagonalises_a_symmetric_matrix() {
        let a = vec![
            vec![4.0, 1.0, 0.5],
            vec![1.0, 3.0, -0.2],
            vec![0.5, -0.2, 1.0],
        ];
        let (values, vectors) = symmetric_eigen(&a);
        for (k, &lambda) in values.iter().enumerate() {
            // A v = lambda v for each column v, and the columns are orthonormal.
            for i in 0..3 {
                let av: f64 = (0..3).map(|j| a[i][j] * vectors[j][k]).sum();
                assert!((av - lambda * vectors[i][k]).abs() < 1e-12);
            }
            for l in 0..3 {
                let dot: f64 = (0..3).map(|i| vectors[i][k] * vectors[i][l]).sum();
                assert!((dot - f64::from(u8::from(k == l))).abs() < 1e-12);
            }
        }
        let trace: f64 = values.iter().sum();
        assert!((trace - 8.0).abs() < 1e-12);
    }

    #[test]
    fn it_finds_the_minimum_of_an_ill_conditioned_quadratic_and_a_seed_fixes_the_run() {
        // Axes scaled 1 : 100 and rotated: the covariance learns the shape.
        let f = |x: &[f64]| {
            let (a, b) = (x[0] - 0.3 + x[1] - 0.6, x[0] - 0.3 - (x[1] - 0.6));
            a * a + 1e4 * b * b
        };
        let run = || {
            let mut es = CmaEs::new(2, 8, 150, 5, None);
            while let Some(pop) = es.ask() {
                assert!(pop.iter().flatten().all(|v| (0.0..=1.0).contains(v)));
                let costs: Vec<f64> = pop.iter().map(|x| f(x)).collect();
                es.tell(&costs);
            }
            es.result()
        };
        let r = run();
        assert!(r.best_cost < 1e-12, "{}", r.best_cost);
        assert_eq!(r, run());
        for w in r.history.windows(2) {
            assert!(w[1].best <= w[0].best);
        }
    }
}
