//! A tuning specification (JSON, validated with named errors like every configuration): the
//! base preset or configuration, the genes as configuration paths with bounds, the cost, and
//! the algorithm's settings.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::ga::GaSettings;
use crate::error::{check, ConfigError};

/// One gene: a configuration path and its range.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gene {
    /// Dotted configuration path (`controller.gamma_f`), or `x0`, `x1`, ... for a test
    /// function.
    pub path: String,
    /// Least value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Searched on a log scale (both bounds > 0).
    #[serde(default)]
    pub log: bool,
}

impl Gene {
    /// The value at unit coordinate `u` in [0, 1].
    pub fn value(&self, u: f64) -> f64 {
        // The bounds themselves exactly, not through the logarithms' round-off.
        if u <= 0.0 {
            return self.min;
        }
        if u >= 1.0 {
            return self.max;
        }
        if self.log {
            (self.min.ln() + u * (self.max.ln() - self.min.ln())).exp()
        } else {
            self.min + u * (self.max - self.min)
        }
    }

    /// The unit coordinate of `value` (clamped to [0, 1]).
    pub fn unit(&self, value: f64) -> f64 {
        let u = if self.log {
            (value.ln() - self.min.ln()) / (self.max.ln() - self.min.ln())
        } else {
            (value - self.min) / (self.max - self.min)
        };
        u.clamp(0.0, 1.0)
    }
}

/// What a run costs. In JSON an object tagged by `kind` (`{"kind": "tracking",
/// "energy_weight": 1e-6}`), with the fields of that kind.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CostSpec {
    /// The sphere `sum (x_i - 1)^2` of the genes (no simulation): minimum 0 at all ones.
    Sphere,
    /// Rosenbrock's `sum 100 (x_(i+1) - x_i^2)^2 + (1 - x_i)^2`: minimum 0 at all ones.
    Rosenbrock,
    /// A tracking run.
    Tracking(TrackingCost),
    /// An ABS stop on each of a list of surfaces.
    Abs(AbsCost),
    /// A vehicle's sine-with-dwell series with ESC (FMVSS 126).
    Esc(EscCost),
    /// A discrete VSS run.
    Vss(VssCost),
}

/// The kinds of cost, as `kind` names them.
const COST_KINDS: &[&str] = &["sphere", "rosenbrock", "tracking", "abs", "esc", "vss"];

/// A tracking run: `integral e^2 dt + energy_weight integral u^2 dt`, plus `envelope_weight`
/// per envelope violation, `saturation_weight` when |u| reached the actuator limit, and
/// `divergence_penalty` for a run that diverged or stopped early.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackingCost {
    /// Weight of the control energy.
    #[serde(default = "default_energy_weight")]
    pub energy_weight: f64,
    /// Cost of one recorded envelope violation.
    #[serde(default)]
    pub envelope_weight: f64,
    /// Cost of reaching the actuator limit.
    #[serde(default)]
    pub saturation_weight: f64,
    /// Cost of a run that did not complete.
    #[serde(default = "default_divergence_penalty")]
    pub divergence_penalty: f64,
    /// Seeds to average the cost over (the base's own seed when empty).
    #[serde(default)]
    pub seeds: Vec<u64>,
}

/// An ABS stop on each of `surfaces` (the first road segment's surface): the mean ratio of the
/// stopping distance to the ideal, plus `oscillation_weight` times the mean ABS cycling
/// frequency (Hz), and `divergence_penalty` for a car that did not stop.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AbsCost {
    /// Built-in surface names.
    #[serde(default = "default_surfaces")]
    pub surfaces: Vec<String>,
    /// Weight of the slip's cycling frequency, per Hz.
    #[serde(default)]
    pub oscillation_weight: f64,
    /// Cost of a run that did not stop.
    #[serde(default = "default_divergence_penalty")]
    pub divergence_penalty: f64,
}

/// A vehicle's sine-with-dwell series with ESC (FMVSS 126): the mean over the series' runs of
/// the yaw-rate ratios 1.0 s and 1.75 s after the completion of steer, plus `fail_weight` per
/// run that fails S5.2, `displacement_weight` per metre of lateral displacement short of
/// 1.83 m on the runs of 5 A and more, and `brake_weight` per bar s of the ESC's braking on the
/// shown run; `divergence_penalty` for a series that did not complete.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EscCost {
    /// Cost of a run that fails S5.2.
    #[serde(default = "default_fail_weight")]
    pub fail_weight: f64,
    /// Cost per metre of lateral displacement short of 1.83 m.
    #[serde(default = "default_fail_weight")]
    pub displacement_weight: f64,
    /// Cost per bar s of the ESC's braking.
    #[serde(default = "default_brake_weight")]
    pub brake_weight: f64,
    /// Cost of a series that did not complete.
    #[serde(default = "default_divergence_penalty")]
    pub divergence_penalty: f64,
}

/// A discrete VSS run: the reaching step plus `chatter_weight` times the control's chattering
/// amplitude once on the surface; `divergence_penalty` when the band is never reached or the
/// run does not complete.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VssCost {
    /// Weight of the chattering amplitude of u, per unit of u.
    #[serde(default = "default_chatter_weight")]
    pub chatter_weight: f64,
    /// Cost of a run that never reaches the band.
    #[serde(default = "default_divergence_penalty")]
    pub divergence_penalty: f64,
}

/// No fields (the test functions' costs).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct NoFields {}

/// Read as `serde` reads an internally tagged enum, without its buffered form of every
/// variant (about 4 kB of the gzipped wasm module, docs/speed.md): `kind` is taken out and the
/// rest read as that kind's fields, by the configuration reader (whose errors name the field).
impl<'de> Deserialize<'de> for CostSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error;
        let mut fields = serde_json::Map::<String, Value>::deserialize(d)?;
        let kind = match fields.remove("kind") {
            Some(Value::String(k)) => k,
            Some(other) => {
                return Err(D::Error::invalid_type(
                    serde::de::Unexpected::Other(&other.to_string()),
                    &"a string naming the kind of cost",
                ))
            }
            None => return Err(D::Error::missing_field("kind")),
        };
        fn read<T: serde::de::DeserializeOwned, E: Error>(fields: Value) -> Result<T, E> {
            crate::shell::config::deserialize(fields).map_err(|e| E::custom(e.to_string()))
        }
        let fields = Value::Object(fields);
        Ok(match kind.as_str() {
            "sphere" => read::<NoFields, _>(fields).map(|_| CostSpec::Sphere)?,
            "rosenbrock" => read::<NoFields, _>(fields).map(|_| CostSpec::Rosenbrock)?,
            "tracking" => CostSpec::Tracking(read(fields)?),
            "abs" => CostSpec::Abs(read(fields)?),
            "esc" => CostSpec::Esc(read(fields)?),
            "vss" => CostSpec::Vss(read(fields)?),
            other => return Err(D::Error::unknown_variant(other, COST_KINDS)),
        })
    }
}

fn default_fail_weight() -> f64 {
    1.0
}

fn default_brake_weight() -> f64 {
    1e-4
}

fn default_chatter_weight() -> f64 {
    1.0
}

fn default_surfaces() -> Vec<String> {
    ["asphalt_dry", "asphalt_wet", "snow"]
        .map(String::from)
        .to_vec()
}

fn default_energy_weight() -> f64 {
    1e-6
}

fn default_divergence_penalty() -> f64 {
    1e6
}

/// Which optimiser.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// The genetic algorithm.
    Ga,
    /// Uniform random search with the same number of evaluations: the baseline.
    Random,
    /// Differential evolution, best/1/bin ([`super::de`]).
    DifferentialEvolution,
    /// The covariance matrix adaptation evolution strategy ([`super::cma_es`]), `population`
    /// samples a generation.
    CmaEs,
}

/// A whole tuning.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TuningSpec {
    /// A preset name or a configuration (none for a test function).
    #[serde(default)]
    pub base: Option<Value>,
    /// Changes to the base before the genes, by path (`{"t_end": 2}`).
    #[serde(default)]
    pub set: std::collections::BTreeMap<String, Value>,
    /// The genes.
    pub genes: Vec<Gene>,
    /// The cost.
    pub cost: CostSpec,
    /// `ga` (default), `random`, `differential_evolution` or `cma_es`.
    #[serde(default = "default_method")]
    pub method: Method,
    /// Individuals per generation.
    pub population: usize,
    /// Generations after the first.
    pub generations: usize,
    /// The best that pass unchanged.
    #[serde(default = "default_elites")]
    pub elites: usize,
    /// Seed of the algorithm's draws.
    #[serde(default = "default_seed")]
    pub seed: u64,
}

fn default_method() -> Method {
    Method::Ga
}

fn default_elites() -> usize {
    2
}

fn default_seed() -> u64 {
    1
}

/// Most evaluations one tuning may ask for.
pub const MAX_EVALUATIONS: usize = 1_000_000;

impl TuningSpec {
    /// Checks every field; names the first bad one.
    pub fn validate(&self) -> Result<(), ConfigError> {
        if self.genes.is_empty() || self.genes.len() > 64 {
            return Err(ConfigError::new(
                "genes",
                format!("must list 1 to 64 genes, got {}", self.genes.len()),
            ));
        }
        for (i, g) in self.genes.iter().enumerate() {
            let f = |n: &str| format!("genes.{i}.{n}");
            check::finite(&f("min"), g.min)?;
            check::finite(&f("max"), g.max)?;
            if g.min >= g.max {
                return Err(ConfigError::new(
                    f("max"),
                    format!("must be > genes.{i}.min ({}), got {}", g.min, g.max),
                ));
            }
            if g.log && g.min <= 0.0 {
                return Err(ConfigError::new(
                    f("min"),
                    format!("must be > 0 on a log scale, got {}", g.min),
                ));
            }
        }
        if !(2..=10_000).contains(&self.population) {
            return Err(ConfigError::new(
                "population",
                format!("must be in [2, 10000], got {}", self.population),
            ));
        }
        if matches!(self.method, Method::DifferentialEvolution | Method::CmaEs)
            && self.population < 4
        {
            return Err(ConfigError::new(
                "population",
                format!(
                    "must be at least 4 for {} (each trial needs three other members; CMA-ES \
                     ranks at least four samples), got {}",
                    if self.method == Method::CmaEs {
                        "cma_es"
                    } else {
                        "differential_evolution"
                    },
                    self.population
                ),
            ));
        }
        if self.elites >= self.population {
            return Err(ConfigError::new(
                "elites",
                format!(
                    "must be below the population ({}), got {}",
                    self.population, self.elites
                ),
            ));
        }
        let evaluations = self.population * (self.generations + 1);
        if evaluations > MAX_EVALUATIONS {
            return Err(ConfigError::new(
                "generations",
                format!(
                    "must keep population x (generations + 1) at most {MAX_EVALUATIONS}, got \
                     {evaluations}"
                ),
            ));
        }
        let simulated = !matches!(self.cost, CostSpec::Sphere | CostSpec::Rosenbrock);
        if simulated && self.base.is_none() {
            return Err(ConfigError::new(
                "base",
                "a simulated cost needs a base preset or configuration",
            ));
        }
        match &self.cost {
            CostSpec::Tracking(TrackingCost {
                energy_weight,
                envelope_weight,
                saturation_weight,
                divergence_penalty,
                seeds,
            }) => {
                check::non_negative("cost.energy_weight", *energy_weight)?;
                check::non_negative("cost.envelope_weight", *envelope_weight)?;
                check::non_negative("cost.saturation_weight", *saturation_weight)?;
                check::positive("cost.divergence_penalty", *divergence_penalty)?;
                if seeds.len() > 100 {
                    return Err(ConfigError::new(
                        "cost.seeds",
                        format!("must list at most 100 seeds, got {}", seeds.len()),
                    ));
                }
            }
            CostSpec::Abs(AbsCost {
                surfaces,
                oscillation_weight,
                divergence_penalty,
            }) => {
                if surfaces.is_empty() || surfaces.len() > 7 {
                    return Err(ConfigError::new(
                        "cost.surfaces",
                        format!("must list 1 to 7 surfaces, got {}", surfaces.len()),
                    ));
                }
                for (i, name) in surfaces.iter().enumerate() {
                    if crate::abs::friction::SURFACES
                        .iter()
                        .all(|s| s.name != name)
                    {
                        return Err(ConfigError::new(
                            format!("cost.surfaces.{i}"),
                            format!("must be a built-in surface, got \"{name}\""),
                        ));
                    }
                }
                check::non_negative("cost.oscillation_weight", *oscillation_weight)?;
                check::positive("cost.divergence_penalty", *divergence_penalty)?;
            }
            CostSpec::Vss(VssCost {
                chatter_weight,
                divergence_penalty,
            }) => {
                check::non_negative("cost.chatter_weight", *chatter_weight)?;
                check::positive("cost.divergence_penalty", *divergence_penalty)?;
            }
            CostSpec::Esc(EscCost {
                fail_weight,
                displacement_weight,
                brake_weight,
                divergence_penalty,
            }) => {
                check::non_negative("cost.fail_weight", *fail_weight)?;
                check::non_negative("cost.displacement_weight", *displacement_weight)?;
                check::non_negative("cost.brake_weight", *brake_weight)?;
                check::positive("cost.divergence_penalty", *divergence_penalty)?;
            }
            CostSpec::Sphere | CostSpec::Rosenbrock => {}
        }
        Ok(())
    }

    /// The algorithm's settings.
    pub fn ga(&self) -> GaSettings {
        GaSettings {
            population: self.population,
            generations: self.generations,
            elites: self.elites,
            seed: self.seed,
            ..GaSettings::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn read(v: Value) -> Result<CostSpec, String> {
        crate::shell::config::deserialize::<CostSpec>(v).map_err(|e| e.to_string())
    }

    #[test]
    fn every_kind_reads_back_what_it_writes_with_its_defaults() {
        for v in [
            json!({"kind": "sphere"}),
            json!({"kind": "rosenbrock"}),
            json!({"kind": "tracking", "seeds": [1, 2]}),
            json!({"kind": "abs", "surfaces": ["ice"]}),
            json!({"kind": "esc"}),
            json!({"kind": "vss", "chatter_weight": 3.0}),
        ] {
            let c = read(v.clone()).unwrap();
            let written = serde_json::to_value(&c).unwrap();
            assert_eq!(
                written["kind"], v["kind"],
                "the tag first-class in the output"
            );
            assert_eq!(read(written).unwrap(), c, "{v}");
        }
        match read(json!({"kind": "tracking"})).unwrap() {
            CostSpec::Tracking(t) => {
                assert_eq!(t.energy_weight, 1e-6);
                assert_eq!(t.divergence_penalty, 1e6);
                assert!(t.seeds.is_empty());
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_bad_cost_is_refused_by_name() {
        let e = read(json!({"energy_weight": 1})).unwrap_err();
        assert!(e.contains("missing field `kind`"), "{e}");
        let e = read(json!({"kind": "nope"})).unwrap_err();
        assert!(
            e.contains("unknown variant `nope`, expected one of `sphere`"),
            "{e}"
        );
        let e = read(json!({"kind": 3})).unwrap_err();
        assert!(e.contains("a string naming the kind of cost"), "{e}");
        let e = read(json!({"kind": "tracking", "energy_weight": "x"})).unwrap_err();
        assert!(
            e.contains("energy_weight is invalid: invalid type: string \"x\""),
            "{e}"
        );
        let e = read(json!({"kind": "abs", "bogus": 1})).unwrap_err();
        assert!(e.contains("unknown field `bogus`"), "{e}");
        let e = read(json!({"kind": "sphere", "x": 1})).unwrap_err();
        assert!(e.contains("unknown field `x`"), "{e}");
        let e = read(json!([1])).unwrap_err();
        assert!(e.contains("invalid type"), "{e}");
    }
}
