//! Descriptions of a lab's configuration fields for forms: the path, a label, the unit, the
//! bounds, the options with their labels and the settings under which a field is in use.
//! The page builds its parameter panel from these (`schema()` in wasm, `smclab schema` on the
//! CLI), so no fact of the model is copied into JavaScript.

use serde::Serialize;
use serde_json::Value;

/// What a field holds, which decides how a form edits it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FieldKind {
    /// A finite number.
    Number,
    /// A whole number.
    Integer,
    /// A number, or null for "none" (an actuator limit).
    Optional,
    /// One of `options` (a string).
    Select,
    /// True or false, with `options` naming the two.
    Bool,
    /// Free text (a name).
    Text,
    /// Any JSON value (a list, a matrix, a table).
    Json,
}

/// A condition on another field: its value is one of `one_of`, or (for a list) it has at
/// least `min_len` entries.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Condition {
    /// The other field's path.
    pub path: &'static str,
    /// Values that satisfy the condition (empty when `min_len` is used).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub one_of: Vec<Value>,
    /// Least length of the list at `path`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub min_len: Option<usize>,
}

/// A value of a select or bool field and its label.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Choice {
    /// The value as the configuration holds it.
    pub value: Value,
    /// What a person reads.
    pub label: String,
}

/// One configuration field.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Field {
    /// Dotted path (`controller.gamma_f`, `controller.s.0`), as `--set` takes it.
    pub path: &'static str,
    /// Short label; `_x` (or `_{xy}`) marks a subscript: `γ_f`, `θ_f lower`, `u_max`.
    pub label: &'static str,
    /// Unit, empty when none.
    pub unit: &'static str,
    /// What it holds.
    pub kind: FieldKind,
    /// Least value, when bounded below.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// True when the least value itself is refused (`> 0`).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub min_exclusive: bool,
    /// Largest value, when bounded above.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    /// The choices of a select or bool field.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub options: Vec<Choice>,
    /// The field is in use when any one of these lists of conditions holds in full; always
    /// when empty. A form hides a field that is not in use.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub used_when: Vec<Vec<Condition>>,
    /// The panel group it is shown in; none for a field the generic panel does not show
    /// (the lab's page edits it its own way, or only links and the CLI set it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub group: Option<&'static str>,
    /// A longer explanation, with the report's equation numbers.
    #[serde(skip_serializing_if = "str::is_empty")]
    pub help: &'static str,
    /// True when a running simulation takes a change of it from its current state (see
    /// [`crate::lab::live`]); a change of any other field restarts the run.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub live: bool,
    /// The span of the range control the page draws beside the number box (issue 28): every
    /// live number field of the panel has one, and a lab's key knobs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub slider: Option<Slider>,
    /// One of the lab's few key knobs (at most [`MAX_KEY_FIELDS`]), shown first; the panel
    /// folds the others under "More".
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub key: bool,
}

/// The most key knobs a lab marks.
pub const MAX_KEY_FIELDS: usize = 6;

/// A range control's span: `[min, max]` within the field's bounds, on a logarithmic scale
/// when `log` (a gain that matters by its order of magnitude; then `min > 0`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Slider {
    /// The left end.
    pub min: f64,
    /// The right end.
    pub max: f64,
    /// True for a logarithmic scale.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub log: bool,
}

impl Slider {
    /// A linear span `[min, max]`.
    pub const fn linear(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            log: false,
        }
    }
    /// A logarithmic span `[min, max]`, `0 < min < max`.
    pub const fn log(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            log: true,
        }
    }
}

/// What a lab shows, in one sentence, and where a newcomer begins: the lesson the page
/// offers above the charts (issue 28, item 2).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FirstStep {
    /// One sentence on what the lab shows.
    pub intro: &'static str,
    /// The id of the lesson to start with (a built-in lesson of this lab).
    pub lesson: &'static str,
    /// The button's text.
    pub action: &'static str,
}

/// The schema of one lab: its fields in panel order.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LabSchema {
    /// `tracking`, `abs` or `vss`.
    pub lab: &'static str,
    /// The lab's title.
    pub title: &'static str,
    /// Every field.
    pub fields: Vec<Field>,
    /// What the lab shows and where to begin.
    pub first_step: FirstStep,
}

impl LabSchema {
    /// The field at `path`.
    pub fn field(&self, path: &str) -> Option<&Field> {
        self.fields.iter().find(|f| f.path == path)
    }

    /// Gives the fields at the paths of `sliders` their range controls and marks those of
    /// `key` as the lab's key knobs. A path that names no field is a mistake of the lab's
    /// schema (a test runs every lab's).
    pub fn with_controls(mut self, sliders: &[(&str, Slider)], key: &[&str]) -> Self {
        for (path, s) in sliders {
            match self.fields.iter_mut().find(|f| f.path == *path) {
                Some(f) => f.slider = Some(*s),
                None => debug_assert!(false, "{}: no field {path} for a slider", self.lab),
            }
        }
        for path in key {
            match self.fields.iter_mut().find(|f| f.path == *path) {
                Some(f) => f.key = true,
                None => debug_assert!(false, "{}: no key field {path}", self.lab),
            }
        }
        self
    }
}

/// A field of `kind` at `path`; the builder methods below fill in the rest.
#[inline(never)]
pub fn field(path: &'static str, label: &'static str, kind: FieldKind) -> Field {
    Field {
        path,
        label,
        unit: "",
        kind,
        min: None,
        min_exclusive: false,
        max: None,
        options: Vec::new(),
        used_when: Vec::new(),
        group: None,
        help: "",
        live: false,
        slider: None,
        key: false,
    }
}

/// A number field.
#[inline(never)]
pub fn number(path: &'static str, label: &'static str) -> Field {
    field(path, label, FieldKind::Number)
}

/// A JSON field outside the generic panel.
#[inline(never)]
pub fn json(path: &'static str, label: &'static str) -> Field {
    field(path, label, FieldKind::Json)
}

/// `path` is one of `values`.
#[inline(never)]
pub fn is(path: &'static str, values: &[&str]) -> Condition {
    Condition {
        path,
        one_of: values.iter().map(|v| Value::from(*v)).collect(),
        min_len: None,
    }
}

/// The bool at `path` is true.
#[inline(never)]
pub fn is_true(path: &'static str) -> Condition {
    Condition {
        path,
        one_of: vec![Value::Bool(true)],
        min_len: None,
    }
}

/// The list at `path` has at least `n` entries.
#[inline(never)]
pub fn min_len(path: &'static str, n: usize) -> Condition {
    Condition {
        path,
        one_of: Vec::new(),
        min_len: Some(n),
    }
}

impl Field {
    /// Sets the unit.
    #[inline(never)]
    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = unit;
        self
    }
    /// `> 0`.
    #[inline(never)]
    pub fn positive(mut self) -> Self {
        self.min = Some(0.0);
        self.min_exclusive = true;
        self
    }
    /// `>= 0`.
    #[inline(never)]
    pub fn non_negative(mut self) -> Self {
        self.min = Some(0.0);
        self
    }
    /// Within `[lo, hi]`.
    #[inline(never)]
    pub fn within(mut self, lo: f64, hi: f64) -> Self {
        self.min = Some(lo);
        self.max = Some(hi);
        self
    }
    /// The choices, as `(value, label)` pairs.
    #[inline(never)]
    pub fn options(mut self, choices: &[(&str, &str)]) -> Self {
        self.options = choices
            .iter()
            .map(|(v, l)| Choice {
                value: Value::from(*v),
                label: l.to_string(),
            })
            .collect();
        self
    }
    /// The labels of `true` and `false` of a bool field.
    #[inline(never)]
    pub fn bool_labels(mut self, yes: &str, no: &str) -> Self {
        self.options = vec![
            Choice {
                value: Value::Bool(true),
                label: yes.into(),
            },
            Choice {
                value: Value::Bool(false),
                label: no.into(),
            },
        ];
        self
    }
    /// In use when all of `conditions` hold (or any earlier `when`).
    #[inline(never)]
    pub fn when(mut self, conditions: Vec<Condition>) -> Self {
        self.used_when.push(conditions);
        self
    }
    /// Shown in panel group `group`.
    #[inline(never)]
    pub fn group(mut self, group: &'static str) -> Self {
        self.group = Some(group);
        self
    }
    /// The longer explanation.
    #[inline(never)]
    pub fn help(mut self, help: &'static str) -> Self {
        self.help = help;
        self
    }

    /// True when the field is in use in the configuration `config`.
    pub fn in_use(&self, config: &Value) -> bool {
        self.used_when.is_empty()
            || self
                .used_when
                .iter()
                .any(|all| all.iter().all(|c| c.holds(config)))
    }
}

impl Condition {
    /// True when the condition holds in `config`.
    pub fn holds(&self, config: &Value) -> bool {
        let v = value_at(config, self.path);
        match self.min_len {
            Some(n) => v.and_then(Value::as_array).is_some_and(|a| a.len() >= n),
            None => v.is_some_and(|v| self.one_of.contains(v)),
        }
    }
}

/// The value at dotted `path` in `root`.
pub fn value_at<'a>(root: &'a Value, path: &str) -> Option<&'a Value> {
    path.split('.').try_fold(root, |node, key| match node {
        Value::Object(m) => m.get(key),
        Value::Array(a) => key.parse::<usize>().ok().and_then(|i| a.get(i)),
        _ => None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn conditions_read_the_configuration() {
        let f = number("controller.q", "q")
            .when(vec![is("controller.kind", &["gao"])])
            .when(vec![min_len("plant.a", 3)]);
        assert!(f.in_use(&json!({"controller": {"kind": "gao"}, "plant": {"a": [[1]]}})));
        assert!(f.in_use(&json!({"controller": {"kind": "eq"}, "plant": {"a": [1, 2, 3]}})));
        assert!(!f.in_use(&json!({"controller": {"kind": "eq"}, "plant": {"a": [1, 2]}})));
        assert_eq!(
            value_at(&json!({"a": [0, {"b": 5}]}), "a.1.b"),
            Some(&json!(5))
        );
        let j = serde_json::to_value(number("dt", "dt").positive().unit("s")).unwrap();
        assert_eq!(
            j,
            json!({"path": "dt", "label": "dt", "unit": "s", "kind": "number", "min": 0.0, "min_exclusive": true})
        );
    }
}
