//! The form schema of every lab, and the check that a path is one a form or a link may set.

use crate::form::{Field, LabSchema};

pub use super::registry::{Registered, LABS, REGISTERED};

/// The schema of lab `name` with its live fields marked, if there is such a lab.
pub fn lab(name: &str) -> Option<LabSchema> {
    super::registry::schema(name)
}

/// Every lab's schema.
pub fn all() -> Vec<LabSchema> {
    LABS.iter().filter_map(|n| lab(n)).collect()
}

/// The field of `schema` that a `path` sets: the field itself, or the JSON field that holds
/// it (`road.1.surface` is inside `road`). None for a path no form or link may set.
pub fn field_for<'a>(schema: &'a LabSchema, path: &str) -> Option<&'a Field> {
    schema.field(path).or_else(|| {
        schema.fields.iter().find(|f| {
            f.kind == crate::form::FieldKind::Json
                && path
                    .strip_prefix(f.path)
                    .is_some_and(|rest| rest.starts_with('.'))
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form::value_at;
    use crate::shell::presets;
    use serde_json::Value;

    /// Leaf paths of a configuration (lists of numbers count as one leaf).
    fn leaves(v: &Value, path: String, out: &mut Vec<String>) {
        let join = |k: &str| {
            if path.is_empty() {
                k.to_string()
            } else {
                format!("{path}.{k}")
            }
        };
        match v {
            Value::Object(m) => m.iter().for_each(|(k, x)| leaves(x, join(k), out)),
            Value::Array(a) if a.iter().any(|x| x.is_object() || x.is_array()) => a
                .iter()
                .enumerate()
                .for_each(|(i, x)| leaves(x, join(&i.to_string()), out)),
            _ => out.push(path),
        }
    }

    #[test]
    fn every_field_of_every_preset_is_in_its_lab_schema() {
        for p in presets::all() {
            let config = p.config.to_value();
            let schema = lab(p.config.lab()).unwrap();
            let mut paths = Vec::new();
            leaves(&config, String::new(), &mut paths);
            for path in paths.iter().filter(|p| *p != "lab") {
                assert!(
                    field_for(&schema, path).is_some(),
                    "{}: {path} is not in the {} schema",
                    p.name,
                    schema.lab
                );
            }
        }
    }

    #[test]
    fn every_schema_path_is_a_field_of_the_lab() {
        for schema in all() {
            let config = presets::all()
                .into_iter()
                .find(|p| p.config.lab() == schema.lab)
                .unwrap()
                .config
                .to_value();
            for f in &schema.fields {
                // Optional list entries (a fourth state, a second segment) may be absent.
                let optional = [
                    "x0.2",
                    "x0.3",
                    "surface.sliding_poles.1",
                    "surface.sliding_poles.2",
                    "road.0.table",
                ];
                assert!(
                    value_at(&config, f.path).is_some() || optional.contains(&f.path),
                    "{}: schema field {} is not in the configuration",
                    schema.lab,
                    f.path
                );
                for c in f.used_when.iter().flatten() {
                    assert!(
                        value_at(&config, c.path).is_some(),
                        "{}: condition on {}",
                        f.path,
                        c.path
                    );
                }
            }
        }
    }

    #[test]
    fn select_options_are_accepted_and_bounds_are_enforced() {
        use crate::shell::config::{set_path, LabConfig};
        for p in presets::all().into_iter().filter(|p| {
            [
                "example2",
                "abs-dry-fuzzy",
                "abs-dry-id",
                "vss-dc-motor-gao",
                "vss-unstable3-sat",
            ]
            .contains(&p.name.as_str())
        }) {
            let base = p.config.to_value();
            let schema = lab(p.config.lab()).unwrap();
            for f in schema
                .fields
                .iter()
                .filter(|f| f.in_use(&base) && f.group.is_some())
            {
                // Every option of a select validates or is refused by a rule of another field
                // (never as an unknown value of this one).
                for o in &f.options {
                    let mut v = base.clone();
                    set_path(&mut v, f.path, o.value.clone()).unwrap();
                    if let Err(e) = LabConfig::from_value(v).and_then(|c| c.validate()) {
                        assert_ne!(
                            e.field, f.path,
                            "{}: option {} of {}: {e}",
                            p.name, o.value, f.path
                        );
                    }
                }
                // Just outside a bound is refused, naming the field.
                let below = f.min.map(|m| {
                    if f.min_exclusive {
                        m
                    } else {
                        m - 1e-3 * m.abs().max(1.0)
                    }
                });
                let above = f.max.map(|m| m + 1e-3 * m.abs().max(1.0));
                for bad in [below, above].into_iter().flatten() {
                    let mut v = base.clone();
                    let value = if f.kind == crate::form::FieldKind::Integer {
                        Value::from(bad.floor() as i64)
                    } else {
                        Value::from(bad)
                    };
                    if set_path(&mut v, f.path, value.clone()).is_err() {
                        continue;
                    }
                    let r = LabConfig::from_value(v).and_then(|c| c.validate());
                    let e = r.expect_err(&format!(
                        "{}: {} = {value} is outside the schema's bounds",
                        p.name, f.path
                    ));
                    assert!(
                        e.field.starts_with(f.path) || f.path.starts_with(&e.field),
                        "{}: {} = {value}: {e}",
                        p.name,
                        f.path
                    );
                }
            }
        }
    }
}
