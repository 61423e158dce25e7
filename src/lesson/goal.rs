//! A lesson step's goal: conditions on the run's summary metrics ("max |e| after 0.5 s below
//! 1e-4"), and the fields the student may change to reach it.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::error::ConfigError;

/// One condition on a summary metric: exactly one of `below` and `above`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Condition {
    /// The metric's dotted path in the summary (`max_abs_e_after_0_5s`,
    /// `wheels.0.fitted_optimum_slip`).
    pub key: String,
    /// The metric in words, as the page names it (`the ratio to ideal`); the key when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    /// Met when the metric is strictly below this.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub below: Option<f64>,
    /// Met when the metric is strictly above this.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub above: Option<f64>,
}

/// A step's goal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Goal {
    /// The goal in words, as the page shows it.
    pub text: String,
    /// Every condition must hold.
    pub all: Vec<Condition>,
    /// The fields the student may change from the step's settings (a path also allows the
    /// paths inside it: `reference.sines` allows `reference.sines.0.1`); empty: any.
    #[serde(default)]
    pub only: Vec<String>,
}

/// How one condition fared on a summary.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ConditionReport {
    /// The metric's path.
    pub key: String,
    /// The metric in words (the condition's label, else its key).
    pub label: String,
    /// Its value; None when the summary has no number there (a metric not reached).
    pub value: Option<f64>,
    /// `below` or `above`.
    pub op: &'static str,
    /// The threshold.
    pub target: f64,
    /// True when it holds.
    pub met: bool,
}

/// How a goal fared: met when every condition holds and no field outside `only` changed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GoalReport {
    /// True when the goal is reached.
    pub met: bool,
    /// Each condition, in order.
    pub conditions: Vec<ConditionReport>,
    /// Changed fields the goal does not allow.
    pub outside: Vec<String>,
}

impl Condition {
    /// `below` or `above` and its threshold.
    pub fn op(&self) -> (&'static str, f64) {
        match (self.below, self.above) {
            (Some(b), _) => ("below", b),
            (None, Some(a)) => ("above", a),
            (None, None) => ("below", f64::NAN),
        }
    }

    fn validate(&self, field: &str) -> Result<(), ConfigError> {
        if self.key.is_empty() {
            return Err(ConfigError::new(
                format!("{field}.key"),
                "must name a summary metric, got an empty string",
            ));
        }
        match (self.below, self.above) {
            (Some(v), None) | (None, Some(v)) if v.is_finite() => Ok(()),
            (Some(_), Some(_)) => Err(ConfigError::new(
                field,
                "must have one of below and above, got both",
            )),
            (None, None) => Err(ConfigError::new(
                field,
                "must have one of below and above, got neither",
            )),
            (b, a) => Err(ConfigError::new(
                field,
                format!("must have a finite threshold, got {:?}", b.or(a)),
            )),
        }
    }

    /// The condition on `summary`.
    pub fn check(&self, summary: &Value) -> ConditionReport {
        let value = metric(summary, &self.key);
        let (op, target) = self.op();
        let met = value.is_some_and(|v| {
            if op == "below" {
                v < target
            } else {
                v > target
            }
        });
        ConditionReport {
            key: self.key.clone(),
            label: self.label.clone().unwrap_or_else(|| self.key.clone()),
            value,
            op,
            target,
            met,
        }
    }
}

impl Goal {
    /// Checks the goal's own rules; errors name `field` (`steps.0.goal`).
    pub fn validate(&self, field: &str) -> Result<(), ConfigError> {
        if self.text.trim().is_empty() {
            return Err(ConfigError::new(
                format!("{field}.text"),
                "must say the goal in words, got an empty string",
            ));
        }
        if self.all.is_empty() {
            return Err(ConfigError::new(
                format!("{field}.all"),
                "must hold at least one condition, got none",
            ));
        }
        for (i, c) in self.all.iter().enumerate() {
            c.validate(&format!("{field}.all.{i}"))?;
        }
        Ok(())
    }

    /// The goal on `summary`, with `changed` the paths changed from the step's settings.
    pub fn check(&self, summary: &Value, changed: &[String]) -> GoalReport {
        let conditions: Vec<_> = self.all.iter().map(|c| c.check(summary)).collect();
        let outside = changed_outside(&self.only, changed);
        GoalReport {
            met: outside.is_empty() && conditions.iter().all(|c| c.met),
            conditions,
            outside,
        }
    }
}

/// The number at dotted `path` in `summary` (list indices as numbers); None for a missing
/// key, a null or anything that is not a finite number.
pub fn metric(summary: &Value, path: &str) -> Option<f64> {
    let mut at = summary;
    for key in path.split('.') {
        at = match at {
            Value::Object(m) => m.get(key)?,
            Value::Array(a) => a.get(key.parse::<usize>().ok()?)?,
            _ => return None,
        };
    }
    at.as_f64().filter(|v| v.is_finite())
}

/// The paths of `changed` that `only` does not allow (none when `only` is empty): a path is
/// allowed when it is an entry of `only` or lies inside one (`a.b` allows `a.b.0`), or holds
/// one (`a` changed as a whole when only `a.b` differs is reported by its caller as `a.b`).
pub fn changed_outside(only: &[String], changed: &[String]) -> Vec<String> {
    if only.is_empty() {
        return Vec::new();
    }
    changed
        .iter()
        .filter(|p| !crate::lab::live::is_live(only, p))
        .cloned()
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn cond(key: &str, below: Option<f64>, above: Option<f64>) -> Condition {
        Condition {
            key: key.into(),
            label: None,
            below,
            above,
        }
    }

    #[test]
    fn conditions_read_nested_metrics_and_miss_on_null() {
        let s = json!({"a": 0.5, "n": null, "wheels": [{"slip": 0.2}]});
        assert!(cond("a", Some(1.0), None).check(&s).met);
        assert!(!cond("a", Some(0.5), None).check(&s).met, "strictly below");
        assert!(cond("a", None, Some(0.4)).check(&s).met);
        assert!(cond("wheels.0.slip", Some(0.3), None).check(&s).met);
        let r = cond("n", Some(1.0), None).check(&s);
        assert_eq!(
            (r.value, r.met),
            (None, false),
            "a metric not reached never meets"
        );
        assert!(!cond("missing", None, Some(0.0)).check(&s).met);
        assert!(!cond("wheels.x", Some(1.0), None).check(&s).met);
    }

    #[test]
    fn only_allows_its_paths_and_what_lies_inside_them() {
        let only = vec!["controller.eps1".to_string(), "reference.sines".to_string()];
        let changed: Vec<String> = [
            "controller.eps1",
            "reference.sines.0.1",
            "controller.eps10",
            "t_end",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        assert_eq!(
            changed_outside(&only, &changed),
            ["controller.eps10", "t_end"]
        );
        assert!(changed_outside(&[], &changed).is_empty());
    }

    #[test]
    fn a_goal_is_met_when_every_condition_holds_and_nothing_else_changed() {
        let g = Goal {
            text: "t".into(),
            all: vec![cond("a", Some(1.0), None), cond("b", None, Some(2.0))],
            only: vec!["x".into()],
        };
        let s = json!({"a": 0.5, "b": 3.0});
        assert!(g.check(&s, &["x".into()]).met);
        let r = g.check(&s, &["y".into()]);
        assert!(!r.met);
        assert_eq!(r.outside, ["y"]);
        assert!(!g.check(&json!({"a": 0.5, "b": 1.0}), &[]).met);
    }

    #[test]
    fn bad_conditions_are_named() {
        let e = cond("a", Some(1.0), Some(2.0))
            .validate("steps.0.goal.all.0")
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "steps.0.goal.all.0 must have one of below and above, got both"
        );
        let e = cond("a", None, None).validate("g").unwrap_err();
        assert!(e.to_string().contains("got neither"), "{e}");
        let e = cond("", Some(1.0), None).validate("g").unwrap_err();
        assert_eq!(e.field, "g.key");
    }
}
