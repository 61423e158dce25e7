//! Lessons: guided activities on a lab, each a sequence of steps (a preset and its changes,
//! a question to predict, what to look for, and a goal checked from the run's summary).
//! A lesson is a data file (`lessons/<id>.json`, docs/lessons.md); the built-in ones are
//! compiled in ([`builtin`]) and reach the CLI (`smclab lessons`, `smclab lesson`), the wasm
//! API (`lessons()`, `checkGoal()`) and the page's lesson picker.

pub mod builtin;
mod goal;

pub use goal::{changed_outside, metric, Condition, ConditionReport, Goal, GoalReport};

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use crate::error::ConfigError;
use crate::shell::config::{deserialize, set_path, LabConfig};
use crate::shell::{presets, schema};

/// Most steps a lesson may have.
pub const MAX_STEPS: usize = 20;

/// A lesson.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    /// Its name in links (`?lesson=tracking-epsilons`): lower-case letters, digits and `-`.
    pub id: String,
    /// The lab it runs in.
    pub lab: String,
    /// Its title.
    pub title: String,
    /// The report's concept it is about, with equation numbers.
    pub topic: String,
    /// A paragraph to start with.
    #[serde(default)]
    pub intro: String,
    /// The steps, in order.
    pub steps: Vec<Step>,
}

/// One step of a lesson.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// Its heading.
    pub title: String,
    /// The preset it starts from.
    pub preset: String,
    /// Fields changed from the preset, `{path: value}`.
    #[serde(default)]
    pub set: Map<String, Value>,
    /// The question to answer before the run.
    #[serde(default)]
    pub predict: String,
    /// What to look for in the run.
    #[serde(default)]
    pub look: String,
    /// The goal, if the step has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal: Option<Goal>,
    /// A change of the allowed fields that reaches the goal (`{path: value}` on top of `set`):
    /// the tests run it, so every goal is shown reachable.
    #[serde(default, skip_serializing_if = "Map::is_empty")]
    pub solution: Map<String, Value>,
}

impl Lesson {
    /// Reads and validates a lesson; errors name the field (`steps.1.preset`).
    pub fn from_value(value: Value) -> Result<Self, ConfigError> {
        let lesson: Lesson = deserialize(value)?;
        lesson.validate()?;
        Ok(lesson)
    }

    /// Checks every rule: the id, the lab, each step's preset (of the lab), that `set` and
    /// `solution` give valid configurations, that a goal's `only` names fields of the lab's
    /// form and that its solution changes only those, and that every goal has a solution.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let id_ok = !self.id.is_empty()
            && self.id.len() <= 60
            && self
                .id
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-');
        if !id_ok {
            return Err(ConfigError::new(
                "id",
                format!(
                    "must be 1 to 60 lower-case letters, digits and '-', got {:?}",
                    self.id
                ),
            ));
        }
        let Some(form) = schema::lab(&self.lab) else {
            return Err(ConfigError::new(
                "lab",
                format!(
                    "must be one of {}, got {:?}",
                    schema::LABS.join(", "),
                    self.lab
                ),
            ));
        };
        for (name, text) in [("title", &self.title), ("topic", &self.topic)] {
            if text.trim().is_empty() {
                return Err(ConfigError::new(name, "must not be empty"));
            }
        }
        if self.steps.is_empty() || self.steps.len() > MAX_STEPS {
            return Err(ConfigError::new(
                "steps",
                format!("must hold 1 to {MAX_STEPS} steps, got {}", self.steps.len()),
            ));
        }
        for (i, step) in self.steps.iter().enumerate() {
            let at = |f: &str| format!("steps.{i}.{f}");
            if step.title.trim().is_empty() {
                return Err(ConfigError::new(at("title"), "must not be empty"));
            }
            self.step_config(i, false)?;
            let Some(goal) = &step.goal else {
                if !step.solution.is_empty() {
                    return Err(ConfigError::new(at("solution"), "needs a goal to reach"));
                }
                continue;
            };
            goal.validate(&at("goal"))?;
            for (j, path) in goal.only.iter().enumerate() {
                if schema::field_for(&form, path).is_none() {
                    return Err(ConfigError::new(
                        format!("steps.{i}.goal.only.{j}"),
                        format!("must name a field of the {} lab, got {path:?}", self.lab),
                    ));
                }
            }
            if step.solution.is_empty() {
                return Err(ConfigError::new(
                    at("solution"),
                    "must give the change that reaches the goal (the tests run it), got none",
                ));
            }
            let keys: Vec<String> = step.solution.keys().cloned().collect();
            if let Some(p) = changed_outside(&goal.only, &keys).first() {
                return Err(ConfigError::new(
                    at("solution"),
                    format!("may change only {:?}, got {p:?}", goal.only),
                ));
            }
            self.step_config(i, true)?;
        }
        Ok(())
    }

    /// Step `i`'s configuration: its preset with `set`, and with the solution on top when
    /// `solved`; validated.
    pub fn step_config(&self, i: usize, solved: bool) -> Result<LabConfig, ConfigError> {
        let step = self.steps.get(i).ok_or_else(|| {
            ConfigError::new(
                "step",
                format!("must be below {}, got {i}", self.steps.len()),
            )
        })?;
        let preset = presets::find(&step.preset)
            .filter(|p| p.config.lab() == self.lab)
            .ok_or_else(|| {
                ConfigError::new(
                    format!("steps.{i}.preset"),
                    format!(
                        "must name a preset of the {} lab, got {:?}",
                        self.lab, step.preset
                    ),
                )
            })?;
        let mut value = preset.config.to_value();
        let changes = step.set.iter().map(|c| ("set", c)).chain(
            step.solution
                .iter()
                .filter(|_| solved)
                .map(|c| ("solution", c)),
        );
        for (part, (path, v)) in changes {
            set_path(&mut value, path, v.clone())
                .map_err(|e| ConfigError::new(format!("steps.{i}.{part}.{path}"), e.to_string()))?;
        }
        let config = LabConfig::from_value(value)
            .map_err(|e| ConfigError::new(format!("steps.{i}"), e.to_string()))?;
        config
            .validate()
            .map_err(|e| ConfigError::new(format!("steps.{i}"), e.to_string()))?;
        Ok(config)
    }
}
