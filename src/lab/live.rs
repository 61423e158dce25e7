//! Live changes: the settings a running simulation takes from its current state, without a
//! restart (a gain, the disturbance, the reference), and the check that a new configuration
//! differs from the running one in those alone. The [`super::Session`] that runs a lab holds
//! its configuration and asks these.

use serde_json::Value;

use crate::error::ConfigError;

/// The dotted leaf paths at which `a` and `b` differ (objects are walked, lists compared
/// whole), in `b`'s key order, then `a`'s keys that `b` lacks.
pub fn changed_paths(a: &Value, b: &Value) -> Vec<String> {
    let mut out = Vec::new();
    walk(a, b, "", &mut out);
    out
}

fn walk(a: &Value, b: &Value, prefix: &str, out: &mut Vec<String>) {
    let join = |k: &str| {
        if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (k, v) in y {
                match x.get(k) {
                    Some(u) => walk(u, v, &join(k), out),
                    None => out.push(join(k)),
                }
            }
            out.extend(x.keys().filter(|k| !y.contains_key(*k)).map(|k| join(k)));
        }
        _ if a != b => out.push(prefix.to_string()),
        _ => {}
    }
}

/// True when `path` is one of `live` or lies inside one (`reference` holds `reference.kind`).
pub fn is_live<S: AsRef<str>>(live: &[S], path: &str) -> bool {
    live.iter().any(|l| {
        let l = l.as_ref();
        path == l || path.strip_prefix(l).is_some_and(|r| r.starts_with('.'))
    })
}

/// The paths at which the running configuration `old` and `new` differ, when they are all
/// `live`; an error naming the first other field that changed.
pub fn live_changes<T: serde::Serialize>(
    old: &T,
    new: &T,
    live: &[&str],
) -> Result<Vec<String>, ConfigError> {
    let to_value = |c: &T| serde_json::to_value(c).map_err(|e| ConfigError::new("", e.to_string()));
    check_live(&to_value(old)?, &to_value(new)?, live)
}

/// Ok when `new` differs from `old` only at `live` paths; else an error naming the first
/// other field that changed.
pub fn check_live(old: &Value, new: &Value, live: &[&str]) -> Result<Vec<String>, ConfigError> {
    let changed = changed_paths(old, new);
    if let Some(p) = changed.iter().find(|p| !is_live(live, p)) {
        return Err(ConfigError::new(
            p.clone(),
            "changes only with a restart (while a run plays, the gains, the disturbance and the reference change from the current state)",
        ));
    }
    Ok(changed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn changed_paths_walk_objects_and_compare_lists_whole() {
        let a = json!({"c": {"mu": 1, "s": [40]}, "r": {"kind": "steps"}, "t": 1});
        let b = json!({"c": {"mu": 2, "s": [30]}, "r": {"kind": "steps"}, "t": 1, "n": 0});
        assert_eq!(changed_paths(&a, &b), ["c.mu", "c.s", "n"]);
        assert!(changed_paths(&a, &a).is_empty());
    }

    #[test]
    fn only_live_paths_may_change() {
        let live = ["controller.mu", "reference"];
        let a =
            json!({"controller": {"mu": 1, "kind": "x"}, "reference": {"kind": "steps"}, "dt": 1});
        let b =
            json!({"controller": {"mu": 2, "kind": "x"}, "reference": {"kind": "sine"}, "dt": 1});
        assert_eq!(
            check_live(&a, &b, &live).unwrap(),
            ["controller.mu", "reference.kind"]
        );
        let c =
            json!({"controller": {"mu": 2, "kind": "y"}, "reference": {"kind": "steps"}, "dt": 1});
        let e = check_live(&a, &c, &live).unwrap_err();
        assert_eq!(e.field, "controller.kind");
        assert!(e.to_string().contains("changes only with a restart"), "{e}");
        assert!(!is_live(&live, "controller.mu2"));
    }
}
