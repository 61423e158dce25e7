//! The one configuration type of every lab ([`LabConfig`], declared by the registry), read
//! from JSON with errors that name the field, and the dotted-path edits of `--set`.

use serde_json::Value;

pub use super::registry::LabConfig;
use super::registry::{LABS, REGISTERED};
use crate::error::ConfigError;

impl LabConfig {
    /// Reads a configuration from a JSON value. A missing `"lab"` means the registry's first
    /// lab (`"tracking"`), in a build of one other lab too (which then refuses it by name).
    /// Type errors and unknown fields name the field's dotted path.
    pub fn from_value(mut value: Value) -> Result<Self, ConfigError> {
        let Some(obj) = value.as_object_mut() else {
            return Err(ConfigError::new(
                "",
                format!("a configuration must be a JSON object, got {value}"),
            ));
        };
        let lab = match obj.remove("lab") {
            None => REGISTERED[0].lab.to_string(),
            Some(Value::String(s)) => s,
            Some(other) => {
                return Err(ConfigError::new(
                    "lab",
                    format!(
                        "must be a string naming the lab ({}), got {other}",
                        quoted(LABS)
                    ),
                ))
            }
        };
        LabConfig::read_as(&lab, value).unwrap_or_else(|| {
            let all: Vec<&str> = REGISTERED.iter().map(|r| r.lab).collect();
            Err(ConfigError::new(
                "lab",
                if all.contains(&lab.as_str()) {
                    format!(
                        "names the {lab} lab, which this build leaves out (it carries {}): \
                         the {lab} lab's page loads a module that carries it",
                        quoted(LABS)
                    )
                } else {
                    format!("must be one of {}, got \"{lab}\"", quoted(&all))
                },
            ))
        })
    }

    /// Reads a configuration from JSON text (a leading byte-order mark is skipped; nesting
    /// and numbers are bounded as [`super::json_in`] says).
    pub fn from_json(text: &str) -> Result<Self, ConfigError> {
        Self::from_value(super::json_in::from_text(text)?)
    }

    /// The configuration as a JSON value, with its `"lab"` tag.
    pub fn to_value(&self) -> Value {
        serde_json::to_value(self).expect("configurations serialise")
    }
}

/// `"tracking", "abs", "vss"`: the names quoted, for messages.
fn quoted(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("\"{n}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Deserialises `value` into `T`, turning serde's error into one that names the field path
/// in the `--set` syntax (`plant.a.2.0`, `road.0.table`).
pub fn deserialize<T: serde::de::DeserializeOwned>(value: Value) -> Result<T, ConfigError> {
    super::field_path::from_value(value)
        .map_err(|(path, e)| ConfigError::new(path.join("."), format!("is invalid: {e}")))
}

/// Sets the field at dotted `path` (`controller.gamma_f`, `fuzzy.inputs.0.domain`) of a JSON
/// configuration to `new`. The parent of the field must exist.
pub fn set_path(root: &mut Value, path: &str, new: Value) -> Result<(), ConfigError> {
    let parts: Vec<&str> = path.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(ConfigError::new(path, "is not a dotted field path"));
    }
    let mut node = root;
    for (i, key) in parts.iter().enumerate() {
        let last = i + 1 == parts.len();
        let here = parts[..=i].join(".");
        node = match node {
            Value::Object(map) => {
                if last {
                    map.insert(key.to_string(), new);
                    return Ok(());
                }
                map.get_mut(*key)
                    .ok_or_else(|| ConfigError::new(here, "is not a field of this configuration"))?
            }
            Value::Array(items) => {
                let len = items.len();
                let slot = key
                    .parse::<usize>()
                    .ok()
                    .and_then(|k| items.get_mut(k))
                    .ok_or_else(|| {
                        ConfigError::new(
                            here.clone(),
                            format!("must index a list of {len} entries (0..{len})"),
                        )
                    })?;
                if last {
                    *slot = new;
                    return Ok(());
                }
                slot
            }
            _ => {
                return Err(ConfigError::new(
                    parts[..i].join("."),
                    "is a value, not a group of fields",
                ))
            }
        };
    }
    Ok(())
}

/// Parses the value of a `--set PATH=VALUE`: JSON when it parses, a string otherwise (so
/// `--set disturbance.kind=none` works without shell quoting).
pub fn parse_set_value(text: &str) -> Value {
    super::json_in::from_text(text).unwrap_or_else(|_| Value::String(text.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn set_nested_and_indexed() {
        let mut v = json!({"a": {"b": 1, "c": [1, 2]}});
        set_path(&mut v, "a.b", json!(5)).unwrap();
        set_path(&mut v, "a.c.1", json!(7)).unwrap();
        assert_eq!(v, json!({"a": {"b": 5, "c": [1, 7]}}));
        let e = set_path(&mut v, "a.c.9", json!(0)).unwrap_err();
        assert_eq!(e.field, "a.c.9");
        let e = set_path(&mut v, "x.y", json!(0)).unwrap_err();
        assert_eq!(e.to_string(), "x is not a field of this configuration");
    }

    #[test]
    fn set_values_parse_as_json_or_string() {
        assert_eq!(parse_set_value("2000"), json!(2000));
        assert_eq!(parse_set_value("[1,-1,0.5]"), json!([1, -1, 0.5]));
        assert_eq!(parse_set_value("\"none\""), json!("none"));
        assert_eq!(parse_set_value("none"), json!("none"));
    }

    #[test]
    fn type_errors_name_the_field_in_set_syntax() {
        let mut v = crate::shell::presets::find("vss-dc-motor-gao")
            .unwrap()
            .config
            .to_value();
        set_path(&mut v, "plant.a.1.0", json!("x")).unwrap();
        let e = LabConfig::from_value(v).unwrap_err();
        assert_eq!(e.field, "plant.a.1.0", "{e}");
    }

    #[test]
    fn unknown_lab_and_non_object() {
        assert!(LabConfig::from_value(json!({"lab": "nope"}))
            .unwrap_err()
            .to_string()
            .starts_with("lab must be one of"));
        assert!(LabConfig::from_value(json!(3)).is_err());
    }
}
