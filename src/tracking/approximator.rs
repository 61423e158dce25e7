//! The approximator `theta^T xi(x)` of the tracking laws: the fuzzy system (11)-(13), a
//! Gaussian RBF network, or a self-organising RBF network that adds units as the state
//! explores. Controllers I (27) and II (44) use any of them with the same projection
//! (14)-(16) and adaptation laws; k_s of (33)/(50) uses each one's own `||xi||`.

use serde::{Deserialize, Serialize};

use crate::basis::{Firing, NoRuleFires, Regressor};
use crate::error::{check, ConfigError};
use crate::fuzzy::{FuzzyConfig, FuzzySystem};
use crate::neural::{Growth, Layout, RbfNetwork};

/// Most units of a network (the parameter vectors' length).
pub const MAX_UNITS: usize = 1024;

/// Which approximator.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ApproximatorKind {
    /// The fuzzy system on the sets of `fuzzy` (11)-(13).
    #[default]
    Fuzzy,
    /// A Gaussian RBF network on a grid or at given centres.
    Rbf,
    /// An RBF network that starts small and adds units (structure learning).
    SelfOrganising,
}

/// The approximator and the settings of the networks (the fuzzy sets are `fuzzy`). Fields of
/// the kinds not chosen are kept.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ApproximatorConfig {
    /// Which one.
    pub kind: ApproximatorKind,
    /// Units per input of an RBF grid spanning the fuzzy inputs' domains (the operating
    /// region); empty for the `centres` below.
    pub grid: Vec<usize>,
    /// Explicit RBF centres `[x, x']` when `grid` is empty; the self-organising network's
    /// initial units (empty: one unit at the initial state).
    pub centres: Vec<Vec<f64>>,
    /// Gaussian widths, one per input; empty for the grid spacing.
    pub widths: Vec<f64>,
    /// Divide `xi` by its sum (needed by controller II, so that `theta_g^T xi > 0`).
    pub normalised: bool,
    /// Self-organising: most units.
    pub max_units: usize,
    /// Self-organising: add a unit when the nearest centre is farther than this, in widths.
    pub grow_distance: f64,
    /// Self-organising: ... and `|e|` exceeds this, rad.
    pub grow_error: f64,
}

impl Default for ApproximatorConfig {
    fn default() -> Self {
        Self {
            kind: ApproximatorKind::Fuzzy,
            grid: vec![3, 4],
            centres: Vec::new(),
            widths: Vec::new(),
            normalised: true,
            max_units: 24,
            grow_distance: 1.0,
            grow_error: 1e-4,
        }
    }
}

/// The approximator of a law.
#[derive(Clone, Debug)]
pub enum Approximator {
    /// The fuzzy system (11)-(13).
    Fuzzy(FuzzySystem),
    /// A Gaussian RBF network.
    Rbf(RbfNetwork),
    /// A self-organising RBF network and its growth rule.
    SelfOrganising(RbfNetwork, Growth),
}

impl Approximator {
    /// The length of the parameter vectors (rules, units, or a growing network's cap).
    pub fn capacity(&self) -> usize {
        match self {
            Approximator::Fuzzy(f) => f.rules(),
            Approximator::Rbf(n) | Approximator::SelfOrganising(n, _) => n.capacity(),
        }
    }

    /// The rules or units in use.
    pub fn units(&self) -> usize {
        match self {
            Approximator::Fuzzy(f) => f.rules(),
            Approximator::Rbf(n) | Approximator::SelfOrganising(n, _) => n.units(),
        }
    }

    /// A regressor buffer of the right size.
    pub fn regressor(&self) -> Regressor {
        Regressor::new(self.capacity())
    }

    /// The regressor at `x`: the fuzzy 2 x 2 block, or the units written into `reg`.
    #[inline(always)]
    pub fn fire<'r>(
        &mut self,
        x: &[f64],
        reg: &'r mut Regressor,
    ) -> Result<Firing<'r>, NoRuleFires> {
        match self {
            Approximator::Fuzzy(f) => f.fire(x, reg),
            Approximator::Rbf(n) | Approximator::SelfOrganising(n, _) => {
                n.fire(x, reg)?;
                Ok(Firing::Sparse(reg))
            }
        }
    }

    /// True when the regressor of every unit is active at once (a Gaussian grid of two
    /// inputs), so the laws do better to run over all of it ([`Self::fire_all`]).
    pub fn dense(&self) -> bool {
        matches!(self, Approximator::Rbf(n) if n.is_grid_of(2))
    }

    /// The regressor at `x` as a dense vector over every rule or unit (zeros included), as
    /// `(g, k)` with `xi = k g`: a two-input Gaussian grid writes its Gaussians and their
    /// normalisation ([`RbfNetwork::fire_raw`]), any other approximator scatters its firing
    /// rules with `k = 1`.
    #[inline(always)]
    pub fn fire_all<'r>(
        &mut self,
        x: &[f64],
        reg: &'r mut Regressor,
    ) -> Result<(&'r [f64], f64), NoRuleFires> {
        if let Approximator::Rbf(n) = self {
            if let Some(k) = n.fire_raw(x, reg.dense_mut())? {
                return Ok((reg.dense(), k));
            }
        }
        self.evaluate(x, reg)?;
        Ok((reg.scatter(), 1.0))
    }

    /// `xi(x)` written into `reg`.
    pub fn evaluate(&mut self, x: &[f64], reg: &mut Regressor) -> Result<(), NoRuleFires> {
        match self {
            Approximator::Fuzzy(f) => f.evaluate(x, reg),
            Approximator::Rbf(n) | Approximator::SelfOrganising(n, _) => n.fire(x, reg),
        }
    }

    /// The centres of a network's units (none for the fuzzy system).
    pub fn centres(&self) -> Vec<Vec<f64>> {
        match self {
            Approximator::Fuzzy(_) => Vec::new(),
            Approximator::Rbf(n) | Approximator::SelfOrganising(n, _) => {
                (0..n.units()).map(|i| n.centre(i)).collect()
            }
        }
    }

    /// A network's Gaussian widths (none for the fuzzy system).
    pub fn widths(&self) -> Option<Vec<f64>> {
        match self {
            Approximator::Fuzzy(_) => None,
            Approximator::Rbf(n) | Approximator::SelfOrganising(n, _) => Some(n.widths()),
        }
    }

    /// True when a self-organising network's rule wants a unit at `x` for error `e`.
    pub fn wants_unit(&self, x: &[f64], e: f64) -> bool {
        match self {
            Approximator::SelfOrganising(n, rule) => rule.wants(n, x, e),
            _ => false,
        }
    }

    /// Adds a unit at `x` to a self-organising network; its index, or None.
    pub fn add_unit(&mut self, x: &[f64]) -> Option<usize> {
        match self {
            Approximator::SelfOrganising(n, _) => n.add(x),
            _ => None,
        }
    }
}

impl ApproximatorConfig {
    /// The approximator: the fuzzy system already built from `fuzzy`, or a network over its
    /// inputs' domains. `x0` is the initial state (a growing network's first unit);
    /// `needs_positive` when the law divides by `theta^T xi` (controller II).
    pub fn build(
        &self,
        fuzzy: &FuzzyConfig,
        system: FuzzySystem,
        x0: [f64; 2],
        needs_positive: bool,
    ) -> Result<Approximator, ConfigError> {
        let f = |name: &str| format!("approximator.{name}");
        if self.kind == ApproximatorKind::Fuzzy {
            return Ok(Approximator::Fuzzy(system));
        }
        if needs_positive && !self.normalised {
            return Err(ConfigError::new(
                f("normalised"),
                "must be true for controller II, so that theta_g^T xi stays above theta_g's lower bound, got false",
            ));
        }
        let domains: Vec<[f64; 2]> = fuzzy.inputs.iter().map(|i| i.domain).collect();
        let q = domains.len();
        let centres_of = |field: &str, list: &[Vec<f64>]| -> Result<Vec<Vec<f64>>, ConfigError> {
            if list.len() > MAX_UNITS {
                return Err(ConfigError::new(
                    f(field),
                    format!("must list at most {MAX_UNITS} centres, got {}", list.len()),
                ));
            }
            for (i, c) in list.iter().enumerate() {
                if c.len() != q {
                    return Err(ConfigError::new(
                        format!("approximator.{field}.{i}"),
                        format!("must have one entry per input ({q}), got {}", c.len()),
                    ));
                }
                for (j, v) in c.iter().enumerate() {
                    check::finite(&format!("approximator.{field}.{i}.{j}"), *v)?;
                }
            }
            Ok(list.to_vec())
        };
        let widths = |spacing: &[f64]| -> Result<Vec<f64>, ConfigError> {
            if self.widths.is_empty() {
                return Ok(spacing.to_vec());
            }
            if self.widths.len() != q {
                return Err(ConfigError::new(
                    f("widths"),
                    format!(
                        "must have one width per input ({q}), or none for the grid spacing, got {}",
                        self.widths.len()
                    ),
                ));
            }
            for (j, w) in self.widths.iter().enumerate() {
                check::positive(&format!("approximator.widths.{j}"), *w)?;
            }
            Ok(self.widths.clone())
        };
        // The grid spacing, or a quarter of each domain for explicit centres.
        let spacing = |n: &[usize]| -> Vec<f64> {
            domains
                .iter()
                .zip(n)
                .map(|(d, &k)| (d[1] - d[0]) / (k.max(2) - 1) as f64)
                .collect()
        };
        Ok(match self.kind {
            ApproximatorKind::Fuzzy => unreachable!("returned above"),
            ApproximatorKind::Rbf if !self.grid.is_empty() => {
                if self.grid.len() != q {
                    return Err(ConfigError::new(
                        f("grid"),
                        format!(
                            "must give units per input ({q} numbers), got {}",
                            self.grid.len()
                        ),
                    ));
                }
                let units = self.grid.iter().fold(1usize, |a, &n| a.saturating_mul(n));
                if self.grid.contains(&0) || units > MAX_UNITS {
                    return Err(ConfigError::new(
                        f("grid"),
                        format!("must give 1 to {MAX_UNITS} units in all, at least one per input, got {:?}", self.grid),
                    ));
                }
                let axes: Vec<Vec<f64>> = domains
                    .iter()
                    .zip(&self.grid)
                    .map(|(d, &n)| {
                        if n == 1 {
                            vec![0.5 * (d[0] + d[1])]
                        } else {
                            (0..n)
                                .map(|k| d[0] + (d[1] - d[0]) * k as f64 / (n - 1) as f64)
                                .collect()
                        }
                    })
                    .collect();
                let w = widths(&spacing(&self.grid))?;
                Approximator::Rbf(RbfNetwork::new(Layout::Grid(axes), &w, self.normalised))
            }
            ApproximatorKind::Rbf => {
                let centres = centres_of("centres", &self.centres)?;
                if centres.is_empty() {
                    return Err(ConfigError::new(
                        f("centres"),
                        "must list the units' centres when approximator.grid is empty, got none",
                    ));
                }
                let w = widths(&spacing(&[4; 4][..q]))?;
                let capacity = centres.len();
                Approximator::Rbf(RbfNetwork::new(
                    Layout::Centres { centres, capacity },
                    &w,
                    self.normalised,
                ))
            }
            ApproximatorKind::SelfOrganising => {
                let mut centres = centres_of("centres", &self.centres)?;
                if centres.is_empty() {
                    centres.push(x0.to_vec());
                }
                if self.max_units < centres.len() || self.max_units > MAX_UNITS {
                    return Err(ConfigError::new(
                        f("max_units"),
                        format!(
                            "must be in [{}, {MAX_UNITS}] (at least the initial units), got {}",
                            centres.len(),
                            self.max_units
                        ),
                    ));
                }
                let w = widths(&spacing(&[4; 4][..q]))?;
                let growth = Growth {
                    distance: check::positive(&f("grow_distance"), self.grow_distance)?,
                    error: check::non_negative(&f("grow_error"), self.grow_error)?,
                };
                Approximator::SelfOrganising(
                    RbfNetwork::new(
                        Layout::Centres {
                            centres,
                            capacity: self.max_units,
                        },
                        &w,
                        self.normalised,
                    ),
                    growth,
                )
            }
        })
    }

    /// The parameter vectors' length, counted from the configuration before anything is
    /// built (for the trace's size); None for the fuzzy system (its rule count).
    pub fn capacity(&self) -> Option<usize> {
        match self.kind {
            ApproximatorKind::Fuzzy => None,
            ApproximatorKind::Rbf if !self.grid.is_empty() => Some(
                self.grid
                    .iter()
                    .fold(1usize, |a, &n| a.saturating_mul(n))
                    .min(MAX_UNITS + 1),
            ),
            ApproximatorKind::Rbf => Some(self.centres.len().min(MAX_UNITS + 1)),
            ApproximatorKind::SelfOrganising => Some(self.max_units.min(MAX_UNITS + 1)),
        }
    }
}
