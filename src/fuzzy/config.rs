//! Serde configuration of a fuzzy logic system's inputs.

use serde::{Deserialize, Serialize};

use super::membership::Membership;
use super::partition::Partition;
use super::system::{FuzzySystem, MAX_INPUTS};
use crate::error::ConfigError;

/// The fuzzy sets of one input. Give either `centres` (a shoulder-triangle partition whose
/// grades sum to one) or explicit `sets`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputConfig {
    /// Name shown in the page (`x`, `x'`).
    pub name: String,
    /// Operating range `[lower, upper]`; at least one set must fire everywhere on it.
    pub domain: [f64; 2],
    /// Centres of a shoulder-triangle partition, strictly increasing.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub centres: Option<Vec<f64>>,
    /// Explicit sets, used when `centres` is absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sets: Option<Vec<Membership>>,
    /// Set labels, one per set (`["N", "P"]`); numbered when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub labels: Option<Vec<String>>,
}

/// The inputs of a fuzzy logic system, one partition each; the rules are their full grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuzzyConfig {
    /// One entry per input, in the order of the plant's state (`x`, `x'`, ...).
    pub inputs: Vec<InputConfig>,
}

impl InputConfig {
    /// Builds and validates the partition; `field` is this input's path.
    pub fn partition(&self, field: &str) -> Result<Partition, ConfigError> {
        let mut p = match (&self.centres, &self.sets) {
            (Some(c), None) => Partition::shoulder_triangle(
                &self.name,
                c,
                self.domain,
                &format!("{field}.centres"),
            )?,
            (None, Some(sets)) => Partition {
                name: self.name.clone(),
                labels: (1..=sets.len())
                    .map(|i| format!("{}{i}", self.name))
                    .collect(),
                sets: sets.clone(),
                domain: self.domain,
                centres: None,
            },
            _ => {
                return Err(ConfigError::new(
                    field,
                    "must give exactly one of `centres` or `sets`",
                ))
            }
        };
        if let Some(labels) = &self.labels {
            if labels.len() != p.sets.len() {
                return Err(ConfigError::new(
                    format!("{field}.labels"),
                    format!(
                        "must have one label per set ({}), got {}",
                        p.sets.len(),
                        labels.len()
                    ),
                ));
            }
            p.labels = labels.clone();
        }
        p.validate(field)?;
        Ok(p)
    }
}

/// Most rules a fuzzy system may have (the product of its inputs' set counts).
pub const MAX_RULES: usize = 4096;

/// Most sets one input may have, so that the coverage check of a partition (every point of
/// the domain fires a set) stays small.
pub const MAX_SETS: usize = 256;

impl InputConfig {
    /// Number of sets, read from the configuration before anything is built.
    pub fn set_count(&self) -> usize {
        match (&self.centres, &self.sets) {
            (Some(c), _) => c.len(),
            (None, Some(s)) => s.len(),
            (None, None) => 0,
        }
    }
}

impl FuzzyConfig {
    /// The number of rules, counted from the configuration (saturating), so that a count
    /// over [`MAX_RULES`] is refused before any partition is built.
    pub fn rule_count(&self) -> usize {
        self.inputs
            .iter()
            .fold(1usize, |n, i| n.saturating_mul(i.set_count()))
    }

    /// Builds the fuzzy system for a plant of order `order` (one input per state component).
    pub fn build(&self, field: &str, order: usize) -> Result<FuzzySystem, ConfigError> {
        if self.inputs.len() != order || order > MAX_INPUTS {
            return Err(ConfigError::new(
                format!("{field}.inputs"),
                format!(
                    "must have one input per state component ({order}), got {}",
                    self.inputs.len()
                ),
            ));
        }
        // Counts first: validation stays linear in the input, however long a list is.
        for (i, c) in self.inputs.iter().enumerate() {
            let n = c.set_count();
            if n > MAX_SETS {
                let what = if c.centres.is_some() {
                    "centres"
                } else {
                    "sets"
                };
                return Err(ConfigError::new(
                    format!("{field}.inputs.{i}.{what}"),
                    format!("must list at most {MAX_SETS} sets, got {n}"),
                ));
            }
        }
        let rules = self.rule_count();
        if rules > MAX_RULES {
            let counts: Vec<usize> = self.inputs.iter().map(InputConfig::set_count).collect();
            return Err(ConfigError::new(
                format!("{field}.inputs"),
                format!("must give at most {MAX_RULES} rules in all, got {rules} (sets per input {counts:?})"),
            ));
        }
        let parts = self
            .inputs
            .iter()
            .enumerate()
            .map(|(i, c)| c.partition(&format!("{field}.inputs.{i}")))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(FuzzySystem::new(parts))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_or_neither_is_an_error() {
        let c = InputConfig {
            name: "x".into(),
            domain: [-1.0, 1.0],
            centres: None,
            sets: None,
            labels: None,
        };
        let e = c.partition("fuzzy.inputs.0").unwrap_err();
        assert_eq!(
            e.to_string(),
            "fuzzy.inputs.0 must give exactly one of `centres` or `sets`"
        );
    }

    #[test]
    fn json_sets_parse() {
        let c: InputConfig = serde_json::from_str(
            r#"{"name":"x","domain":[-1,1],"sets":[{"left_shoulder":[-1,1]},{"right_shoulder":[-1,1]}]}"#,
        )
        .unwrap();
        let p = c.partition("in").unwrap();
        assert_eq!(p.sets.len(), 2);
    }

    #[test]
    fn wrong_input_count() {
        let f = FuzzyConfig { inputs: vec![] };
        let e = f.build("fuzzy", 2).unwrap_err();
        assert!(e
            .to_string()
            .starts_with("fuzzy.inputs must have one input per state"));
    }
}
