//! A real-coded genetic algorithm: binary tournament selection, simulated binary crossover
//! (SBX, Deb and Agrawal, "Simulated binary crossover for continuous search space", Complex
//! Systems 9, 1995), polynomial mutation (Deb and Goyal 1996), elitism, and every gene kept in
//! its bounds. Every random draw is a counter-based value of (seed, generation, individual,
//! purpose), so a run is the same for a seed whatever evaluates the costs and in what order.

use crate::rng::uniform_pm1;

/// The algorithm's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct GaSettings {
    /// Individuals per generation.
    pub population: usize,
    /// Generations after the first.
    pub generations: usize,
    /// The best this many pass unchanged to the next generation.
    pub elites: usize,
    /// Probability that a pair is crossed.
    pub crossover: f64,
    /// SBX distribution index (larger: children nearer their parents).
    pub eta_crossover: f64,
    /// Polynomial-mutation distribution index.
    pub eta_mutation: f64,
    /// Probability that a gene mutates (1 / genes when None).
    pub mutation: Option<f64>,
    /// Seed of every draw.
    pub seed: u64,
    /// An individual to start from (unit genes): the base configuration's own values, so
    /// the best found is never worse than where the tuning started.
    pub start: Option<Vec<f64>>,
}

impl Default for GaSettings {
    fn default() -> Self {
        Self {
            population: 40,
            generations: 30,
            elites: 2,
            crossover: 0.9,
            eta_crossover: 15.0,
            eta_mutation: 20.0,
            mutation: None,
            seed: 1,
            start: None,
        }
    }
}

/// One generation's record.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct GenerationRecord {
    /// 0 for the initial population.
    pub generation: usize,
    /// The lowest cost so far.
    pub best: f64,
    /// The mean finite cost of this generation (null when none was finite).
    pub mean: Option<f64>,
    /// Costs evaluated so far.
    pub evaluations: usize,
}

/// The outcome: the best genes in unit coordinates (each in [0, 1]) and their cost.
#[derive(Clone, Debug, PartialEq)]
pub struct GaResult {
    /// Best genes, each in [0, 1].
    pub best: Vec<f64>,
    /// Their cost.
    pub best_cost: f64,
    /// One record a generation.
    pub history: Vec<GenerationRecord>,
}

/// What every optimiser keeps of its run: the best genes and cost so far, one record a
/// generation, and the evaluations told.
#[derive(Clone, Debug)]
pub(super) struct Progress {
    best: Vec<f64>,
    best_cost: f64,
    history: Vec<GenerationRecord>,
    evaluations: usize,
}

impl Progress {
    /// Nothing told yet, for `genes` genes.
    pub(super) fn new(genes: usize) -> Self {
        Self {
            best: vec![0.5; genes],
            best_cost: f64::INFINITY,
            history: Vec::new(),
            evaluations: 0,
        }
    }

    /// Accounts for generation `generation`, whose told costs are `told`: the lowest of
    /// `costs` (of `candidates`, which may be the population after selection) becomes the
    /// best when lower than the best so far, or when it is the first generation.
    pub(super) fn account(
        &mut self,
        generation: usize,
        candidates: &[Vec<f64>],
        costs: &[f64],
        told: &[f64],
    ) -> GenerationRecord {
        self.evaluations += told.len();
        let b = best_index(costs);
        if costs[b] < self.best_cost || self.history.is_empty() {
            self.best = candidates[b].clone();
            self.best_cost = costs[b];
        }
        let r = record(generation, self.best_cost, told, self.evaluations);
        self.history.push(r.clone());
        r
    }

    /// The best so far and the history.
    pub(super) fn result(&self) -> GaResult {
        GaResult {
            best: self.best.clone(),
            best_cost: self.best_cost,
            history: self.history.clone(),
        }
    }
}

/// Purposes of the draws, as streams.
const INIT: u64 = 1;
const TOURNAMENT: u64 = 2;
const CROSS: u64 = 3;
const MUTATE: u64 = 4;

/// A uniform draw in [0, 1) for (generation, individual, purpose, index).
fn draw(seed: u64, generation: usize, individual: usize, purpose: u64, index: usize) -> f64 {
    let stream = purpose << 32 | generation as u64;
    let i = (individual as u64) << 20 | index as u64;
    0.5 * (uniform_pm1(seed, stream, i) + 1.0)
}

/// The algorithm as a state: [`Ga::ask`] gives the generation to evaluate, [`Ga::tell`]
/// takes its costs and breeds the next, so the costs can come from anywhere (threads, web
/// workers) at any pace.
#[derive(Clone, Debug)]
pub struct Ga {
    s: GaSettings,
    genes: usize,
    pop: Vec<Vec<f64>>,
    generation: usize,
    progress: Progress,
    done: bool,
}

impl Ga {
    /// The first generation of `genes` unit-interval genes (the settings' `start`, if any, as
    /// its first individual).
    pub fn new(genes: usize, s: &GaSettings) -> Self {
        let n = s.population.max(2);
        let mut pop: Vec<Vec<f64>> = (0..n)
            .map(|i| (0..genes).map(|g| draw(s.seed, 0, i, INIT, g)).collect())
            .collect();
        if let Some(start) = &s.start {
            pop[0] = start.iter().map(|u| u.clamp(0.0, 1.0)).collect();
        }
        Self {
            s: s.clone(),
            genes,
            pop,
            generation: 0,
            progress: Progress::new(genes),
            done: false,
        }
    }

    /// The individuals whose costs are wanted next; None once every generation is told.
    pub fn ask(&self) -> Option<&[Vec<f64>]> {
        (!self.done).then_some(self.pop.as_slice())
    }

    /// Takes the costs of [`Self::ask`]'s individuals, in order (a cost that is not a number
    /// counts as the worst; missing ones too), and breeds the next generation.
    pub fn tell(&mut self, costs: &[f64]) -> GenerationRecord {
        let n = self.pop.len();
        let costs = costs_or_worst(costs, n);
        let r = self
            .progress
            .account(self.generation, &self.pop, &costs, &costs);
        if self.generation >= self.s.generations {
            self.done = true;
        } else {
            self.generation += 1;
            self.pop = self.breed(&costs);
        }
        r
    }

    /// The next generation from this one and its costs.
    fn breed(&self, costs: &[f64]) -> Vec<Vec<f64>> {
        let (s, genes, generation, pop) = (&self.s, self.genes, self.generation, &self.pop);
        let n = pop.len();
        let p_mut = s.mutation.unwrap_or(1.0 / genes.max(1) as f64);
        let order = ranking(costs);
        let mut next: Vec<Vec<f64>> = order
            .iter()
            .take(s.elites.min(n))
            .map(|&i| pop[i].clone())
            .collect();
        let mut k = 0;
        while next.len() < n {
            let pick = |j: usize| {
                let a = (draw(s.seed, generation, k, TOURNAMENT, 2 * j) * n as f64) as usize;
                let b = (draw(s.seed, generation, k, TOURNAMENT, 2 * j + 1) * n as f64) as usize;
                let (a, b) = (a.min(n - 1), b.min(n - 1));
                if costs[a] <= costs[b] {
                    a
                } else {
                    b
                }
            };
            let (pa, pb) = (&pop[pick(0)], &pop[pick(1)]);
            let (mut c1, mut c2) = (pa.clone(), pb.clone());
            if draw(s.seed, generation, k, CROSS, 0) < s.crossover {
                for g in 0..genes {
                    let u = draw(s.seed, generation, k, CROSS, g + 1);
                    let (x1, x2) = sbx(pa[g], pb[g], u, s.eta_crossover);
                    c1[g] = x1;
                    c2[g] = x2;
                }
            }
            for (c, child) in [&mut c1, &mut c2].into_iter().enumerate() {
                for (g, x) in child.iter_mut().enumerate() {
                    let idx = 2 * (c * genes + g);
                    if draw(s.seed, generation, k, MUTATE, idx) < p_mut {
                        let u = draw(s.seed, generation, k, MUTATE, idx + 1);
                        *x = polynomial_mutation(*x, u, s.eta_mutation);
                    }
                }
            }
            next.push(c1);
            if next.len() < n {
                next.push(c2);
            }
            k += 1;
        }
        next
    }

    /// The best so far and the history.
    pub fn result(&self) -> GaResult {
        self.progress.result()
    }
}

/// Runs the algorithm on `genes` unit-interval genes. `evaluate` takes a generation's
/// individuals and returns their costs in order (it may run them in parallel); a non-finite
/// cost counts as the worst. `progress` sees each generation's record.
pub fn minimise(
    genes: usize,
    s: &GaSettings,
    mut evaluate: impl FnMut(&[Vec<f64>]) -> Vec<f64>,
    mut progress: impl FnMut(&GenerationRecord),
) -> GaResult {
    let mut ga = Ga::new(genes, s);
    while let Some(pop) = ga.ask() {
        let costs = evaluate(pop);
        progress(&ga.tell(&costs));
    }
    ga.result()
}

/// Simulated binary crossover of one gene pair in [0, 1] for the uniform draw `u`: children
/// spread about the parents' mean as the parents are apart, `beta = (2u)^(1/(eta+1))` or
/// `(1/(2(1-u)))^(1/(eta+1))`; then clamped to [0, 1].
pub fn sbx(x1: f64, x2: f64, u: f64, eta: f64) -> (f64, f64) {
    let beta = if u <= 0.5 {
        (2.0 * u).powf(1.0 / (eta + 1.0))
    } else {
        (1.0 / (2.0 * (1.0 - u))).powf(1.0 / (eta + 1.0))
    };
    let mean = 0.5 * (x1 + x2);
    let half = 0.5 * beta * (x2 - x1);
    ((mean - half).clamp(0.0, 1.0), (mean + half).clamp(0.0, 1.0))
}

/// Polynomial mutation of a gene in [0, 1] for the uniform draw `u`: a shift `delta` in
/// [-1, 1] with density peaked at 0, `(2u)^(1/(eta+1)) - 1` or `1 - (2(1-u))^(1/(eta+1))`,
/// then clamped.
pub fn polynomial_mutation(x: f64, u: f64, eta: f64) -> f64 {
    let delta = if u < 0.5 {
        (2.0 * u).powf(1.0 / (eta + 1.0)) - 1.0
    } else {
        1.0 - (2.0 * (1.0 - u)).powf(1.0 / (eta + 1.0))
    };
    (x + delta).clamp(0.0, 1.0)
}

/// The first `n` of `costs`, a cost that is not a number or is missing counted as the worst.
pub(super) fn costs_or_worst(costs: &[f64], n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| match costs.get(i) {
            Some(c) if !c.is_nan() => *c,
            _ => f64::INFINITY,
        })
        .collect()
}

/// The index of the lowest cost (the first of ties).
pub(super) fn best_index(costs: &[f64]) -> usize {
    let mut b = 0;
    for (i, c) in costs.iter().enumerate() {
        if c.total_cmp(&costs[b]).is_lt() {
            b = i;
        }
    }
    b
}

/// Indices from the lowest cost up (ties by index, so the order is fixed).
fn ranking(costs: &[f64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..costs.len()).collect();
    order.sort_by(|&a, &b| costs[a].total_cmp(&costs[b]).then(a.cmp(&b)));
    order
}

/// The record of a generation with `costs`, the best so far `best`.
pub(super) fn record(
    generation: usize,
    best: f64,
    costs: &[f64],
    evaluations: usize,
) -> GenerationRecord {
    let finite: Vec<f64> = costs.iter().copied().filter(|c| c.is_finite()).collect();
    GenerationRecord {
        generation,
        best,
        mean: (!finite.is_empty()).then(|| finite.iter().sum::<f64>() / finite.len() as f64),
        evaluations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sbx_keeps_the_parents_mean_and_spreads_with_their_distance() {
        for u in [0.1, 0.5, 0.9] {
            let (a, b) = sbx(0.3, 0.5, u, 15.0);
            assert!((a + b - 0.8).abs() < 1e-12);
        }
        // u = 0.5: beta = 1, the children are the parents.
        let (a, b) = sbx(0.3, 0.5, 0.5, 15.0);
        assert!((a - 0.3).abs() < 1e-12 && (b - 0.5).abs() < 1e-12);
        assert_eq!(sbx(0.0, 1.0, 0.999, 2.0), (0.0, 1.0));
    }

    #[test]
    fn mutation_stays_in_bounds_and_is_small_for_a_large_index() {
        for k in 0..1000 {
            let u = k as f64 / 1000.0;
            let y = polynomial_mutation(0.5, u, 20.0);
            assert!((0.0..=1.0).contains(&y));
            if (0.05..0.95).contains(&u) {
                assert!((y - 0.5).abs() < 0.15, "{u}: {y}");
            }
        }
    }

    #[test]
    fn the_best_never_worsens_and_a_seed_fixes_the_run() {
        let sphere = |pop: &[Vec<f64>]| -> Vec<f64> {
            pop.iter()
                .map(|x| x.iter().map(|v| (v - 0.3).powi(2)).sum())
                .collect()
        };
        let s = GaSettings::default();
        let a = minimise(3, &s, sphere, |_| {});
        let b = minimise(3, &s, sphere, |_| {});
        assert_eq!(a, b);
        for w in a.history.windows(2) {
            assert!(w[1].best <= w[0].best);
        }
        assert!(a.best_cost < 1e-4, "{}", a.best_cost);
        // NaN costs count as the worst, never as the best.
        let nan = |pop: &[Vec<f64>]| -> Vec<f64> {
            pop.iter()
                .map(|x| if x[0] < 0.5 { f64::NAN } else { x[0] })
                .collect()
        };
        let r = minimise(1, &s, nan, |_| {});
        assert!(r.best_cost.is_finite() && r.best[0] >= 0.5);
    }
}
