//! Differential evolution (R. Storn and K. Price, "Differential evolution: a simple and
//! efficient heuristic for global optimization over continuous spaces", J. Global
//! Optimization 11, 1997), in the variant scipy's `differential_evolution` uses by default:
//! `best/1/bin` with the mutation factor dithered per generation in [0.5, 1), crossover 0.7, a
//! Latin-hypercube first population, and a trial component outside the unit box drawn anew
//! inside it. Every draw is a counter-based value of (seed, generation, individual, purpose),
//! as in the genetic algorithm, so a run is the same for a seed however its costs are found.

use super::ga::{best_index, costs_or_worst, GaResult, GenerationRecord, Progress};
use crate::rng::uniform_pm1;

/// Purposes of the draws, as streams.
const INIT: u64 = 11;
const PICK: u64 = 12;
const CROSS: u64 = 13;
const DITHER: u64 = 14;
const BOUND: u64 = 15;

/// Crossover probability (scipy's `recombination`).
pub const CROSSOVER: f64 = 0.7;

/// The mutation factor's range, dithered once a generation (scipy's `mutation=(0.5, 1)`).
pub const MUTATION: [f64; 2] = [0.5, 1.0];

fn draw(seed: u64, generation: usize, individual: usize, purpose: u64, index: usize) -> f64 {
    let stream = purpose << 32 | generation as u64;
    let i = (individual as u64) << 20 | index as u64;
    0.5 * (uniform_pm1(seed, stream, i) + 1.0)
}

/// The algorithm as a state, asked and told a generation at a time like [`super::ga::Ga`].
#[derive(Clone, Debug)]
pub struct DifferentialEvolution {
    seed: u64,
    generations: usize,
    genes: usize,
    /// The population and its costs (empty costs before the first tell).
    pop: Vec<Vec<f64>>,
    costs: Vec<f64>,
    /// What is asked next: the first population, then each generation's trials.
    asked: Vec<Vec<f64>>,
    generation: usize,
    progress: Progress,
    done: bool,
}

impl DifferentialEvolution {
    /// `population` individuals of `genes` unit genes on a Latin hypercube (each gene's
    /// range cut in `population` strata, one point in each, the strata shuffled per gene);
    /// `start`, if any, replaces the first.
    pub fn new(
        genes: usize,
        population: usize,
        generations: usize,
        seed: u64,
        start: Option<&[f64]>,
    ) -> Self {
        let n = population.max(4);
        let mut pop = vec![vec![0.0; genes]; n];
        // Column by column: each gene's strata are shuffled across the individuals.
        #[allow(clippy::needless_range_loop)]
        for g in 0..genes {
            // A shuffle of the strata by sorting random keys (fixed for a seed).
            let keys: Vec<f64> = (0..n).map(|i| draw(seed, 0, i, INIT, 2 * g)).collect();
            for (stratum, &i) in crate::order::ranking(&keys).iter().enumerate() {
                let u = draw(seed, 0, i, INIT, 2 * g + 1);
                pop[i][g] = (stratum as f64 + u) / n as f64;
            }
        }
        if let Some(s) = start {
            pop[0] = s.iter().map(|u| u.clamp(0.0, 1.0)).collect();
        }
        Self {
            seed,
            generations,
            genes,
            asked: pop.clone(),
            pop,
            costs: Vec::new(),
            generation: 0,
            progress: Progress::new(genes),
            done: false,
        }
    }

    /// The individuals whose costs are wanted next; None when done.
    pub fn ask(&self) -> Option<&[Vec<f64>]> {
        (!self.done).then_some(self.asked.as_slice())
    }

    /// Takes the costs of [`Self::ask`]'s individuals (NaN or missing counts as the worst):
    /// the first population's, or the trials', each replacing its target when no worse.
    pub fn tell(&mut self, costs: &[f64]) -> GenerationRecord {
        let n = self.asked.len();
        let costs = costs_or_worst(costs, n);
        if self.costs.is_empty() {
            self.costs = costs.clone();
        } else {
            for (i, (trial, &c)) in self.asked.iter().zip(&costs).enumerate() {
                if c <= self.costs[i] {
                    self.pop[i] = trial.clone();
                    self.costs[i] = c;
                }
            }
        }
        let r = self
            .progress
            .account(self.generation, &self.pop, &self.costs, &costs);
        if self.generation >= self.generations {
            self.done = true;
        } else {
            self.generation += 1;
            self.asked = self.trials();
        }
        r
    }

    /// This generation's trials: for each target `i`, the mutant `best + F (r1 - r2)` (two
    /// other distinct members), crossed with the target gene by gene with probability
    /// [`CROSSOVER`] (one gene, drawn, always from the mutant); a gene outside [0, 1] drawn
    /// anew inside it.
    fn trials(&self) -> Vec<Vec<f64>> {
        let (n, g, seed, k) = (self.pop.len(), self.genes, self.seed, self.generation);
        let f = MUTATION[0] + (MUTATION[1] - MUTATION[0]) * draw(seed, k, 0, DITHER, 0);
        let best = &self.pop[best_index(&self.costs)];
        (0..n)
            .map(|i| {
                // Two distinct members other than i, by rejection over a counter.
                let mut picks = [usize::MAX; 2];
                let mut c = 0;
                for slot in 0..2 {
                    loop {
                        let j = ((draw(seed, k, i, PICK, c) * n as f64) as usize).min(n - 1);
                        c += 1;
                        if j != i && !picks[..slot].contains(&j) {
                            picks[slot] = j;
                            break;
                        }
                    }
                }
                let (r1, r2) = (&self.pop[picks[0]], &self.pop[picks[1]]);
                let forced = ((draw(seed, k, i, CROSS, g) * g as f64) as usize).min(g - 1);
                (0..g)
                    .map(|d| {
                        if d == forced || draw(seed, k, i, CROSS, d) < CROSSOVER {
                            let v = best[d] + f * (r1[d] - r2[d]);
                            if (0.0..=1.0).contains(&v) {
                                v
                            } else {
                                draw(seed, k, i, BOUND, d)
                            }
                        } else {
                            self.pop[i][d]
                        }
                    })
                    .collect()
            })
            .collect()
    }

    /// The best so far and the history.
    pub fn result(&self) -> GaResult {
        self.progress.result()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn minimise(de: &mut DifferentialEvolution, f: impl Fn(&[f64]) -> f64) -> GaResult {
        while let Some(pop) = de.ask() {
            let costs: Vec<f64> = pop.iter().map(|x| f(x)).collect();
            de.tell(&costs);
        }
        de.result()
    }

    #[test]
    fn the_first_population_is_a_latin_hypercube() {
        let de = DifferentialEvolution::new(3, 10, 5, 7, None);
        let pop = de.ask().unwrap();
        for g in 0..3 {
            let mut strata: Vec<usize> = pop.iter().map(|x| (x[g] * 10.0) as usize).collect();
            strata.sort();
            assert_eq!(strata, (0..10).collect::<Vec<_>>());
        }
    }

    #[test]
    fn trials_stay_in_the_box_and_the_population_never_worsens() {
        let f = |x: &[f64]| x.iter().map(|v| (v - 0.3).powi(2)).sum::<f64>();
        let mut de = DifferentialEvolution::new(4, 20, 60, 3, None);
        let mut last = f64::INFINITY;
        while let Some(pop) = de.ask() {
            assert!(pop.iter().flatten().all(|v| (0.0..=1.0).contains(v)));
            let costs: Vec<f64> = pop.iter().map(|x| f(x)).collect();
            let r = de.tell(&costs);
            assert!(r.best <= last);
            last = r.best;
        }
        assert!(de.result().best_cost < 1e-8, "{}", de.result().best_cost);
        // A seed fixes the run.
        let a = minimise(&mut DifferentialEvolution::new(4, 20, 10, 3, None), f);
        let b = minimise(&mut DifferentialEvolution::new(4, 20, 10, 3, None), f);
        assert_eq!(a, b);
    }
}
