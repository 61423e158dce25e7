//! Tuning by optimisation (issue 12): a real-coded genetic algorithm ([`ga`]) or the random
//! search baseline over genes that are configuration paths, with a cost computed from each
//! run's summary ([`spec::CostSpec`]). One [`Tuning`] evaluates a generation at a time through
//! a caller's function, so the CLI runs them on every core and a page could run them in
//! workers; the result is the same for a seed either way.

pub mod builtin;
pub mod cma_es;
pub mod de;
pub mod ga;
pub mod spec;

use serde::Serialize;
use serde_json::{Map, Value};

use crate::error::ConfigError;
use crate::shell::config::{set_path, LabConfig};
use crate::shell::LabRun;
use ga::{GaResult, GenerationRecord};
pub use spec::{AbsCost, CostSpec, EscCost, Gene, Method, TrackingCost, TuningSpec, VssCost};

/// A validated tuning, ready to evaluate genes.
#[derive(Clone, Debug)]
pub struct Tuning {
    spec: TuningSpec,
    /// The base configuration with the spec's `set` applied (None for a test function).
    base: Option<Value>,
}

/// What `smclab tune` prints.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TuneResult {
    /// The best genes by path.
    pub best_genes: Map<String, Value>,
    /// Their cost.
    pub best_cost: f64,
    /// The base configuration with the best genes (null for a test function).
    pub best_config: Option<Value>,
    /// The base configuration's own cost (null for a test function).
    pub base_cost: Option<f64>,
    /// One record a generation.
    pub history: Vec<GenerationRecord>,
    /// The seed.
    pub seed: u64,
}

impl Tuning {
    /// Validates `spec`: its fields, the base (a preset name or a configuration), and every
    /// gene path against the base (the base with each gene at its bounds must validate).
    pub fn new(spec: TuningSpec) -> Result<Self, ConfigError> {
        spec.validate()?;
        let base = match &spec.base {
            None => None,
            Some(Value::String(name)) => {
                let preset = crate::shell::presets::find(name).ok_or_else(|| {
                    ConfigError::new(
                        "base",
                        format!("must be a preset name or a configuration; no preset is called \"{name}\""),
                    )
                })?;
                Some(preset.config.to_value())
            }
            Some(v) => Some(v.clone()),
        };
        let base = match base {
            None => None,
            Some(mut v) => {
                for (path, value) in &spec.set {
                    set_path(&mut v, path, value.clone())
                        .map_err(|e| ConfigError::new(format!("set.{path}"), e.message))?;
                }
                LabConfig::from_value(v.clone())?.validate()?;
                Some(v)
            }
        };
        let t = Self { spec, base };
        if t.base.is_some() {
            let n = t.spec.genes.len();
            let config = t.config_of(&vec![0.5; n])?;
            LabConfig::from_value(config)
                .and_then(|c| c.validate())
                .map_err(|e| {
                    ConfigError::new("genes", format!("at the middle of their ranges give: {e}"))
                })?;
            for (i, g) in t.spec.genes.iter().enumerate() {
                for u in [0.0, 1.0] {
                    let mut unit = vec![0.5; t.spec.genes.len()];
                    unit[i] = u;
                    let config = t.config_of(&unit).map_err(|e| {
                        ConfigError::new(format!("genes.{i}.path"), format!("{}: {e}", g.path))
                    })?;
                    LabConfig::from_value(config)
                        .and_then(|c| c.validate())
                        .map_err(|e| {
                            ConfigError::new(
                                format!("genes.{i}"),
                                format!("{} = {} gives: {e}", g.path, g.value(u)),
                            )
                        })?;
                }
            }
        }
        Ok(t)
    }

    /// The spec.
    pub fn spec(&self) -> &TuningSpec {
        &self.spec
    }

    /// The genes' values at unit coordinates `unit`. A gene at the unit coordinate of the
    /// base's own value is that value exactly, not its round trip through the scale (a log
    /// gene's `exp(ln)` can move it by an ulp, and an ABS stop is sensitive to that): the start
    /// individual is then the base itself, and the best found is never worse than the base.
    pub fn values(&self, unit: &[f64]) -> Vec<f64> {
        let base = self.base.as_ref();
        self.spec
            .genes
            .iter()
            .zip(unit)
            .map(|(g, &u)| {
                let own = base
                    .and_then(|b| crate::form::value_at(b, &g.path))
                    .and_then(Value::as_f64)
                    .filter(|&v| (g.min..=g.max).contains(&v) && g.unit(v) == u);
                own.unwrap_or_else(|| g.value(u))
            })
            .collect()
    }

    /// The base configuration with the genes at `unit`.
    pub fn config_of(&self, unit: &[f64]) -> Result<Value, ConfigError> {
        let mut v = self.base.clone().unwrap_or(Value::Null);
        for (g, x) in self.spec.genes.iter().zip(self.values(unit)) {
            set_path(&mut v, &g.path, serde_json::json!(x))?;
        }
        Ok(v)
    }

    /// The cost of the genes at `unit` (infinite for a configuration that does not
    /// validate).
    pub fn cost(&self, unit: &[f64]) -> f64 {
        let x = self.values(unit);
        match &self.spec.cost {
            CostSpec::Sphere => x.iter().map(|v| (v - 1.0).powi(2)).sum(),
            CostSpec::Rosenbrock => x
                .windows(2)
                .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
                .sum(),
            CostSpec::Tracking(_) | CostSpec::Abs(_) | CostSpec::Vss(_) | CostSpec::Esc(_) => {
                match self.config_of(unit) {
                    Ok(c) => self.run_cost(c).unwrap_or(f64::INFINITY),
                    Err(_) => f64::INFINITY,
                }
            }
        }
    }

    /// The base configuration's genes in unit coordinates (clamped into the bounds), where
    /// the algorithm starts one individual; None for a test function.
    pub fn start(&self) -> Option<Vec<f64>> {
        let base = self.base.as_ref()?;
        self.spec
            .genes
            .iter()
            .map(|g| {
                crate::form::value_at(base, &g.path)?
                    .as_f64()
                    .map(|v| g.unit(v))
            })
            .collect()
    }

    /// The base configuration's own cost, for comparison (None for a test function).
    pub fn base_cost(&self) -> Option<f64> {
        self.base
            .clone()
            .map(|b| self.run_cost(b).unwrap_or(f64::INFINITY))
    }

    /// The cost of a configuration: the mean over the cost's seeds or surfaces.
    fn run_cost(&self, config: Value) -> Result<f64, ConfigError> {
        let mut variants = Vec::new();
        match &self.spec.cost {
            CostSpec::Tracking(TrackingCost { seeds, .. }) if !seeds.is_empty() => {
                for &seed in seeds {
                    let mut c = config.clone();
                    set_path(&mut c, "seed", serde_json::json!(seed))?;
                    variants.push(c);
                }
            }
            CostSpec::Abs(AbsCost { surfaces, .. }) => {
                for name in surfaces {
                    let mut c = config.clone();
                    set_path(&mut c, "road.0.surface", serde_json::json!(name))?;
                    variants.push(c);
                }
            }
            _ => variants.push(config),
        }
        let n = variants.len() as f64;
        let mut total = 0.0;
        for c in variants {
            total += self.one_cost(c)?;
        }
        Ok(total / n)
    }

    /// The cost of one run.
    fn one_cost(&self, config: Value) -> Result<f64, ConfigError> {
        let config = LabConfig::from_value(config)?;
        let mut run = LabRun::new(&config)?;
        run.run();
        run.complete();
        let s = run.summary();
        let num = |k: &str| s.get(k).and_then(Value::as_f64);
        let completed = s["outcome"]["status"] == "completed";
        Ok(match self.spec.cost {
            CostSpec::Tracking(TrackingCost {
                energy_weight,
                envelope_weight,
                saturation_weight,
                divergence_penalty,
                ..
            }) => {
                if !completed {
                    return Ok(divergence_penalty);
                }
                let t = num("sim_time_s").unwrap_or(0.0);
                let rms = num("rms_e").unwrap_or(0.0);
                let mut cost = rms * rms * t + energy_weight * num("control_energy").unwrap_or(0.0);
                cost += envelope_weight * num("envelope_violations").unwrap_or(0.0);
                if let (Some(limit), Some(peak)) = (config_u_max(&config), num("max_abs_u")) {
                    if peak >= limit {
                        cost += saturation_weight;
                    }
                }
                cost
            }
            CostSpec::Abs(AbsCost {
                oscillation_weight,
                divergence_penalty,
                ..
            }) => match num("ratio_to_ideal") {
                Some(ratio) if completed => {
                    ratio + oscillation_weight * num("abs_frequency_hz").unwrap_or(0.0)
                }
                _ => divergence_penalty,
            },
            CostSpec::Vss(VssCost {
                chatter_weight,
                divergence_penalty,
            }) => match num("reaching_step") {
                Some(k) if completed => {
                    k + chatter_weight * num("u_chatter_amplitude").unwrap_or(0.0)
                }
                _ => divergence_penalty,
            },
            CostSpec::Esc(EscCost {
                fail_weight,
                displacement_weight,
                brake_weight,
                divergence_penalty,
            }) => {
                let runs = s["fmvss"]["runs"].as_array();
                let a = s["fmvss"]["a_deg"].as_f64();
                match (runs, a) {
                    (Some(runs), Some(a)) if completed && !runs.is_empty() => {
                        let mut cost = 0.0;
                        for r in runs {
                            let f = |k: &str| r[k].as_f64();
                            let ratios = f("yaw_ratio_1_0s").unwrap_or(1.0).abs()
                                + f("yaw_ratio_1_75s").unwrap_or(1.0).abs();
                            cost += ratios / runs.len() as f64;
                            if r["pass"] == false {
                                cost += fail_weight;
                            }
                            if f("amplitude_deg").unwrap_or(0.0) >= 5.0 * a - 1e-9 {
                                let y = f("lateral_displacement_m").unwrap_or(0.0).abs();
                                cost += displacement_weight * (1.83 - y).max(0.0);
                            }
                        }
                        cost + brake_weight * s["esc"]["brake_bar_s"].as_f64().unwrap_or(0.0)
                    }
                    _ => divergence_penalty,
                }
            }
            CostSpec::Sphere | CostSpec::Rosenbrock => {
                unreachable!("test functions are not simulated")
            }
        })
    }

    /// The optimiser of this tuning, at its first generation.
    pub fn optimiser(&self) -> Optimiser {
        let genes = self.spec.genes.len();
        match self.spec.method {
            Method::Ga => Optimiser::Ga(ga::Ga::new(
                genes,
                &ga::GaSettings {
                    start: self.start(),
                    ..self.spec.ga()
                },
            )),
            Method::Random => Optimiser::Random(RandomSearch::new(genes, &self.spec)),
            Method::DifferentialEvolution => Optimiser::De(de::DifferentialEvolution::new(
                genes,
                self.spec.population,
                self.spec.generations,
                self.spec.seed,
                self.start().as_deref(),
            )),
            Method::CmaEs => Optimiser::Cma(Box::new(cma_es::CmaEs::new(
                genes,
                self.spec.population,
                self.spec.generations,
                self.spec.seed,
                self.start().as_deref(),
            ))),
        }
    }

    /// The result of an optimiser's run so far: the best genes by path, their configuration,
    /// the base's own cost (one more run) and the history.
    pub fn result(&self, r: &GaResult) -> TuneResult {
        let mut best_genes = Map::new();
        for (g, x) in self.spec.genes.iter().zip(self.values(&r.best)) {
            best_genes.insert(g.path.clone(), serde_json::json!(x));
        }
        TuneResult {
            best_genes,
            best_cost: r.best_cost,
            best_config: self
                .base
                .as_ref()
                .and_then(|_| self.config_of(&r.best).ok()),
            base_cost: self.base_cost(),
            history: r.history.clone(),
            seed: self.spec.seed,
        }
    }

    /// Runs the optimiser; `evaluate` gives the costs of a generation's unit genes in order
    /// (in parallel or not: the result is the same), `progress` sees each generation.
    pub fn run(
        &self,
        mut evaluate: impl FnMut(&[Vec<f64>]) -> Vec<f64>,
        mut progress: impl FnMut(&GenerationRecord),
    ) -> TuneResult {
        let mut opt = self.optimiser();
        while let Some(pop) = opt.ask() {
            let costs = evaluate(pop);
            progress(&opt.tell(&costs));
        }
        self.result(&opt.result())
    }
}

/// The actuator limit of a tracking configuration, when it has one.
fn config_u_max(config: &LabConfig) -> Option<f64> {
    match config {
        #[cfg(feature = "tracking")]
        LabConfig::Tracking(c) => c.controller.u_max,
        #[allow(unreachable_patterns)]
        _ => None,
    }
}

/// The optimiser of a tuning as a state: [`Optimiser::ask`] gives the unit genes to
/// evaluate, [`Optimiser::tell`] takes their costs; the CLI and a page's workers drive it alike.
#[derive(Clone, Debug)]
pub enum Optimiser {
    /// The genetic algorithm.
    Ga(ga::Ga),
    /// The random-search baseline.
    Random(RandomSearch),
    /// Differential evolution, best/1/bin.
    De(de::DifferentialEvolution),
    /// CMA-ES.
    Cma(Box<cma_es::CmaEs>),
}

impl Optimiser {
    /// The individuals whose costs are wanted next; None when done.
    pub fn ask(&self) -> Option<&[Vec<f64>]> {
        match self {
            Optimiser::Ga(g) => g.ask(),
            Optimiser::Random(r) => r.ask(),
            Optimiser::De(d) => d.ask(),
            Optimiser::Cma(c) => c.ask(),
        }
    }

    /// Takes the costs of the last [`Self::ask`], in order.
    pub fn tell(&mut self, costs: &[f64]) -> GenerationRecord {
        match self {
            Optimiser::Ga(g) => g.tell(costs),
            Optimiser::Random(r) => r.tell(costs),
            Optimiser::De(d) => d.tell(costs),
            Optimiser::Cma(c) => c.tell(costs),
        }
    }

    /// The best so far and the history.
    pub fn result(&self) -> GaResult {
        match self {
            Optimiser::Ga(g) => g.result(),
            Optimiser::Random(r) => r.result.clone(),
            Optimiser::De(d) => d.result(),
            Optimiser::Cma(c) => c.result(),
        }
    }
}

/// Uniform random search with as many evaluations as the algorithm would make, a generation's
/// worth at a time: the baseline a student compares with.
#[derive(Clone, Debug)]
pub struct RandomSearch {
    genes: usize,
    population: usize,
    generations: usize,
    seed: u64,
    generation: usize,
    pop: Vec<Vec<f64>>,
    result: GaResult,
    done: bool,
}

impl RandomSearch {
    fn new(genes: usize, spec: &TuningSpec) -> Self {
        let mut r = Self {
            genes,
            population: spec.population,
            generations: spec.generations,
            seed: spec.seed,
            generation: 0,
            pop: Vec::new(),
            result: GaResult {
                best: vec![0.5; genes],
                best_cost: f64::INFINITY,
                history: Vec::new(),
            },
            done: false,
        };
        r.pop = r.draw();
        r
    }

    fn draw(&self) -> Vec<Vec<f64>> {
        let (n, genes) = (self.population, self.genes);
        (0..n)
            .map(|i| {
                (0..genes)
                    .map(|g| {
                        let idx = ((self.generation * n + i) * genes + g) as u64;
                        0.5 * (crate::rng::uniform_pm1(self.seed, 77, idx) + 1.0)
                    })
                    .collect()
            })
            .collect()
    }

    fn ask(&self) -> Option<&[Vec<f64>]> {
        (!self.done).then_some(self.pop.as_slice())
    }

    fn tell(&mut self, costs: &[f64]) -> GenerationRecord {
        for (x, &c) in self.pop.iter().zip(costs) {
            if c < self.result.best_cost {
                self.result.best_cost = c;
                self.result.best = x.clone();
            }
        }
        let n = self.population;
        let r = ga::record(
            self.generation,
            self.result.best_cost,
            costs,
            (self.generation + 1) * n,
        );
        self.result.history.push(r.clone());
        if self.generation >= self.generations {
            self.done = true;
        } else {
            self.generation += 1;
            self.pop = self.draw();
        }
        r
    }
}
