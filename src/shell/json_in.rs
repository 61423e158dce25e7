//! Reading a configuration's JSON with bounds, from text (the CLI) or from any serde source
//! (a JS object in wasm): at most [`MAX_DEPTH`] levels of nesting, finite numbers only, and
//! every refusal a [`ConfigError`] that names the field in the `--set` syntax (`plant.a.2.0`).

use std::cell::RefCell;
use std::fmt;

use serde::de::{self, DeserializeSeed, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Number, Value};

use crate::error::ConfigError;

/// Deepest nesting of arrays and objects a configuration may have. The deepest real field
/// (`fuzzy.inputs.0.sets.0.points.0`) is 6 levels down.
pub const MAX_DEPTH: usize = 64;

/// Longest configuration text the CLI reads, bytes.
pub const MAX_TEXT_BYTES: usize = 16 * 1024 * 1024;

/// Parses configuration text: a leading UTF-8 byte-order mark is skipped, the nesting is
/// bounded and every number is finite.
pub fn from_text(text: &str) -> Result<Value, ConfigError> {
    if text.len() > MAX_TEXT_BYTES {
        return Err(ConfigError::new(
            "",
            format!(
                "a configuration must be at most {} MiB of JSON, got {:.1} MiB",
                MAX_TEXT_BYTES >> 20,
                text.len() as f64 / 1048576.0
            ),
        ));
    }
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut de = serde_json::Deserializer::from_str(text);
    let value = read(&mut de).map_err(|e| e.or_message("is not valid JSON"))?;
    de.end()
        .map_err(|e| ConfigError::new("", format!("is not valid JSON: {e}")))?;
    Ok(value)
}

/// Reads a JSON value from any serde deserializer with the same bounds as [`from_text`].
pub fn read<'de, D: de::Deserializer<'de>>(deserializer: D) -> Result<Value, ReadError> {
    let failure = RefCell::new(None);
    let seed = Bounded {
        depth: 0,
        path: String::new(),
        failure: &failure,
    };
    seed.deserialize(deserializer).map_err(|e| ReadError {
        named: failure.borrow_mut().take(),
        message: e.to_string(),
    })
}

/// A failure of [`read`]: a named refusal of ours, or the source's own error.
#[derive(Debug)]
pub struct ReadError {
    named: Option<ConfigError>,
    message: String,
}

impl ReadError {
    /// The named refusal, or `what: <the source's message>`.
    pub fn or_message(self, what: &str) -> ConfigError {
        self.named
            .unwrap_or_else(|| ConfigError::new("", format!("{what}: {}", self.message)))
    }
}

struct Bounded<'a> {
    depth: usize,
    path: String,
    failure: &'a RefCell<Option<ConfigError>>,
}

impl<'a> Bounded<'a> {
    fn child(&self, key: &str) -> Bounded<'a> {
        let path = if self.path.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.path)
        };
        Bounded {
            depth: self.depth + 1,
            path,
            failure: self.failure,
        }
    }

    fn refuse<E: de::Error>(&self, message: String) -> E {
        let e = ConfigError::new(self.path.clone(), message);
        let text = e.to_string();
        *self.failure.borrow_mut() = Some(e);
        E::custom(text)
    }

    fn enter<E: de::Error>(&self) -> Result<(), E> {
        if self.depth >= MAX_DEPTH {
            Err(self.refuse(format!(
                "is nested deeper than {MAX_DEPTH} levels of lists and objects"
            )))
        } else {
            Ok(())
        }
    }
}

impl<'de> DeserializeSeed<'de> for Bounded<'_> {
    type Value = Value;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Bounded<'_> {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Value, E> {
        // JS NaN and infinities would otherwise become null, which some fields read as "none".
        Number::from_f64(v)
            .map(Value::Number)
            .ok_or_else(|| self.refuse(format!("must be a finite number, got {v}")))
    }
    fn visit_str<E>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_string()))
    }
    fn visit_string<E>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }
    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_none<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_some<D: de::Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        d.deserialize_any(self)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        self.enter()?;
        let mut out = Vec::new();
        while let Some(v) = seq.next_element_seed(self.child(&out.len().to_string()))? {
            out.push(v);
        }
        Ok(Value::Array(out))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        self.enter()?;
        let mut out = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            let v = map.next_value_seed(self.child(&key))?;
            out.insert(key, v);
        }
        Ok(Value::Object(out))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn nested(depth: usize) -> String {
        format!("{}1{}", "[".repeat(depth), "]".repeat(depth))
    }

    #[test]
    fn depth_is_bounded_with_a_named_error() {
        assert!(from_text(&nested(MAX_DEPTH)).is_ok());
        let e = from_text(&format!("{{\"a\": {{\"b\": {}}}}}", nested(100))).unwrap_err();
        assert!(e.field.starts_with("a.b.0.0"), "{e}");
        assert!(e.message.contains("nested deeper than 64"), "{e}");
        // serde_json's own limit (128) would otherwise answer first; ours is a named error.
        let e = from_text(&nested(6000)).unwrap_err();
        assert!(e.message.contains("nested deeper"), "{e}");
    }

    #[test]
    fn a_byte_order_mark_is_skipped_and_bad_json_is_named() {
        assert_eq!(
            from_text("\u{feff}{\"a\": 1}").unwrap(),
            serde_json::json!({"a": 1})
        );
        let e = from_text("{\"a\": }").unwrap_err();
        assert!(e.message.starts_with("is not valid JSON"), "{e}");
        assert!(from_text("{} x").is_err());
    }

    #[test]
    fn non_finite_numbers_are_refused_by_name() {
        let v = serde_json::json!({"x": 1.5});
        assert_eq!(read(v.clone()).unwrap(), v);
        // A source that can hold NaN, as a JS object can.
        let source = serde::de::value::MapDeserializer::<_, serde::de::value::Error>::new(
            vec![("u_max".to_string(), f64::NAN)].into_iter(),
        );
        let e = read(source).unwrap_err().or_message("x");
        assert_eq!(e.to_string(), "u_max must be a finite number, got NaN");
    }
}
