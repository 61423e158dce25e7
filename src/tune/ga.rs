//! A real-coded genetic algorithm: binary tournament selection, extended line recombination
//! (the breeder genetic algorithm's crossover, Mühlenbein and Schlierkamp-Voosen 1993),
//! self-adaptive Gaussian mutation (each individual carries its own step,
//! inherited and perturbed log-normally, Schwefel's rule as real-coded GAs take it over from
//! evolution strategies: Bäck, *Evolutionary Algorithms in Theory and Practice*, 1996),
//! elitism, and every gene kept in its bounds. Every random draw is a counter-based value of
//! (seed, generation, individual, purpose), so a run is the same for a seed whatever evaluates
//! the costs and in what order.
//!
//! Until issue 24 the crossover was simulated binary crossover (SBX, Deb and Agrawal 1995) and
//! the mutation Deb and Goyal's polynomial one, whose fixed distribution cannot shrink with
//! the distance to the optimum: on the 4-d sphere it stopped at 2.3e-5 and on Rosenbrock at
//! 4.0e-2 (medians of seeds 1-5 at 4,040 and 40,100 evaluations), against 1.0e-15 and
//! 1.9e-10 now.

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
    /// How far beyond its parents extended line recombination may place a child, as a share
    /// of their distance at each end.
    pub line_extension: f64,
    /// The first mutation step of every individual, in unit coordinates.
    pub initial_step: f64,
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
            line_extension: 0.5,
            initial_step: 0.1,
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
const STEP: u64 = 5;

/// A uniform draw in [0, 1) for (generation, individual, purpose, index).
fn draw(seed: u64, generation: usize, individual: usize, purpose: u64, index: usize) -> f64 {
    let stream = purpose << 32 | generation as u64;
    let i = (individual as u64) << 20 | index as u64;
    0.5 * (uniform_pm1(seed, stream, i) + 1.0)
}

/// A standard normal draw for (generation, individual, purpose, index). The normal draw
/// takes two uniform streams, `stream` and `stream + 1`: the streams are doubled so that a
/// generation's second is not the next generation's first.
fn gauss(seed: u64, generation: usize, individual: usize, purpose: u64, index: usize) -> f64 {
    let stream = (purpose << 32 | generation as u64) << 1;
    crate::rng::normal(seed, stream, (individual as u64) << 20 | index as u64)
}

/// The learning rate `tau` of the steps for a run of `generations`: selection drifts a
/// step's logarithm by about `tau` a generation, so `tau = 80 / generations` lets the steps
/// cover the same span of scales over any budget (within [0.01, 1]). A short run adapts
/// fast (the 4-d sphere, 100 generations: 0.8); a long one slowly, which keeps the
/// population spread along a curved valley (Rosenbrock, 400 generations: 0.2; 60 and 80 over
/// the generations met the targets on every seed, 40 and 100 did not).
pub fn learning_rate(generations: usize) -> f64 {
    (80.0 / generations.max(1) as f64).clamp(0.01, 1.0)
}

/// Self-adaptive Gaussian mutation of `genes` (in [0, 1]) with the parents' step `parent`:
/// the child's step is `parent exp(tau z0)` (within [1e-12, 0.5]) and every gene moves by
/// `step z_g`, then is clamped; `z` are standard normal draws. Returns the child's step.
pub fn self_adaptive_mutation(
    genes: &mut [f64],
    parent: f64,
    tau: f64,
    z: impl Fn(usize) -> f64,
) -> f64 {
    // libm's exp, as the rest of the draws: the CLI and the page's wasm take the same steps.
    let step = (parent * libm::exp(tau * z(0))).clamp(1e-12, 0.5);
    for (g, x) in genes.iter_mut().enumerate() {
        *x = (*x + step * z(g + 1)).clamp(0.0, 1.0);
    }
    step
}

/// The algorithm as a state: [`Ga::ask`] gives the generation to evaluate, [`Ga::tell`]
/// takes its costs and breeds the next, so the costs can come from anywhere (threads, web
/// workers) at any pace.
#[derive(Clone, Debug)]
pub struct Ga {
    s: GaSettings,
    genes: usize,
    pop: Vec<Vec<f64>>,
    /// Each individual's own mutation step, in unit coordinates.
    steps: Vec<f64>,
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
        let steps = vec![s.initial_step; pop.len()];
        Self {
            s: s.clone(),
            genes,
            pop,
            steps,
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
            (self.pop, self.steps) = self.breed(&costs);
        }
        r
    }

    /// The next generation from this one and its costs, with each individual's step: the
    /// elites pass unchanged, and each pair of tournament winners is crossed and its children
    /// mutated with the geometric mean of the parents' steps.
    fn breed(&self, costs: &[f64]) -> (Vec<Vec<f64>>, Vec<f64>) {
        let (s, genes, generation, pop) = (&self.s, self.genes, self.generation, &self.pop);
        let n = pop.len();
        let tau = learning_rate(s.generations);
        let order = ranking(costs);
        let elites = s.elites.min(n);
        let mut next: Vec<Vec<f64>> = order.iter().take(elites).map(|&i| pop[i].clone()).collect();
        let mut steps: Vec<f64> = order.iter().take(elites).map(|&i| self.steps[i]).collect();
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
            let (ia, ib) = (pick(0), pick(1));
            let (pa, pb) = (&pop[ia], &pop[ib]);
            let (mut c1, mut c2) = (pa.clone(), pb.clone());
            if draw(s.seed, generation, k, CROSS, 0) < s.crossover {
                for (c, child) in [&mut c1, &mut c2].into_iter().enumerate() {
                    let u = draw(s.seed, generation, k, CROSS, c + 1);
                    line_recombination(child, pa, pb, u, s.line_extension);
                }
            }
            let parent = (self.steps[ia] * self.steps[ib]).sqrt();
            for (c, child) in [c1, c2].into_iter().enumerate() {
                if next.len() == n {
                    break;
                }
                let mut child = child;
                let z = |g: usize| {
                    if g == 0 {
                        gauss(s.seed, generation, k, STEP, c)
                    } else {
                        gauss(s.seed, generation, k, MUTATE, c * genes + g - 1)
                    }
                };
                steps.push(self_adaptive_mutation(&mut child, parent, tau, z));
                next.push(child);
            }
            k += 1;
        }
        (next, steps)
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

/// Extended line recombination (Mühlenbein and Schlierkamp-Voosen, "Predictive models for the
/// breeder genetic algorithm", Evolutionary Computation 1(1), 1993): the child on the line
/// through its parents, `pa + alpha (pb - pa)` with `alpha = -d + (1 + 2d) u` for the uniform
/// draw `u`, so it may fall up to `d` of their distance beyond either; then clamped to [0, 1].
/// Along the line, not gene by gene, it does not depend on the coordinates: in a curved
/// valley the good parents lie along the valley, and so do their children.
pub fn line_recombination(child: &mut [f64], pa: &[f64], pb: &[f64], u: f64, d: f64) {
    let alpha = -d + (1.0 + 2.0 * d) * u;
    for ((c, a), b) in child.iter_mut().zip(pa).zip(pb) {
        *c = (a + alpha * (b - a)).clamp(0.0, 1.0);
    }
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
    crate::order::ranking(costs)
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
    fn line_recombination_stays_on_the_parents_line_within_its_extension() {
        let (pa, pb) = ([0.2, 0.4], [0.6, 0.2]);
        let mut c = [0.0; 2];
        // u = 0 and 1: d beyond either parent; u = 1/2: their midpoint.
        line_recombination(&mut c, &pa, &pb, 0.0, 0.5);
        assert!(
            (c[0] - 0.0).abs() < 1e-15 && (c[1] - 0.5).abs() < 1e-15,
            "{c:?}"
        );
        line_recombination(&mut c, &pa, &pb, 0.5, 0.5);
        assert!(
            (c[0] - 0.4).abs() < 1e-15 && (c[1] - 0.3).abs() < 1e-15,
            "{c:?}"
        );
        line_recombination(&mut c, &pa, &pb, 1.0, 0.5);
        assert!(
            (c[0] - 0.8).abs() < 1e-15 && (c[1] - 0.1).abs() < 1e-15,
            "{c:?}"
        );
        // Clamped into [0, 1].
        line_recombination(&mut c, &[0.9, 0.5], &[1.0, 0.5], 1.0, 2.0);
        assert_eq!(c, [1.0, 0.5]);
    }

    #[test]
    fn the_mutation_keeps_the_genes_in_bounds_and_its_step_follows_the_draw() {
        let mut x = vec![0.5, 0.99, 0.01];
        // z0 = 0: the child keeps the parents' step; genes move by step z.
        let step = self_adaptive_mutation(&mut x, 0.1, 0.6, |g| [0.0, 1.0, 1.0, -1.0][g]);
        assert_eq!(step, 0.1);
        assert!(
            (x[0] - 0.6).abs() < 1e-15 && x[1] == 1.0 && x[2] == 0.0,
            "{x:?}"
        );
        // A draw z0 halves or doubles the step by exp(tau z0), within its limits.
        let mut y = vec![0.5];
        let s = self_adaptive_mutation(&mut y, 0.1, 0.6, |g| {
            if g == 0 {
                -(2f64.ln()) / 0.6
            } else {
                0.0
            }
        });
        assert!((s - 0.05).abs() < 1e-15, "{s}");
        assert_eq!(
            self_adaptive_mutation(&mut y, 0.4, 1.0, |g| if g == 0 { 5.0 } else { 0.0 }),
            0.5
        );
        // The learning rate: 80 / generations within [0.01, 1].
        assert_eq!(learning_rate(100), 0.8);
        assert_eq!(learning_rate(400), 0.2);
        assert_eq!(learning_rate(8), 1.0);
        assert_eq!(learning_rate(100_000), 0.01);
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
