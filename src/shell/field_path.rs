//! Reading a type from a JSON value while noting the field being read, so that an error names
//! its field's path (`plant.a.2.0`, `road.0.table`): the job `serde_path_to_error` did, in a
//! form that cost the wasm module 66 kB less (1,196 -> 1,130 kB, docs/speed.md).
//!
//! `Tracked` reads a [`Value`] as `serde_json`'s own reader does, with one difference: entering a
//! map's value, a list's entry or an enum's variant pushes its key, index or name onto one
//! shared path, and leaving it without an error pops it. When a read fails, the path holds
//! where. `serde_path_to_error` instead wraps every visitor, which adds to the code the derived
//! readers of every configuration type compile to. A test runs both on random bad
//! configurations and compares the paths.

use std::cell::RefCell;

use serde::de::{self, DeserializeOwned, DeserializeSeed, IntoDeserializer, Visitor};
use serde_json::{Error, Value};

/// Reads `T` from `value`; on an error, the path of the field it failed in (empty at the top)
/// and the error.
pub fn from_value<T: DeserializeOwned>(value: Value) -> Result<T, (Vec<String>, Error)> {
    let path = RefCell::new(Vec::new());
    T::deserialize(Tracked { value, path: &path }).map_err(|e| (path.into_inner(), e))
}

type Path = RefCell<Vec<String>>;

/// A value being read at the end of `path`.
struct Tracked<'p> {
    value: Value,
    path: &'p Path,
}

// The path's bookkeeping out of line: the readers below are compiled once for each type they
// read, and these would otherwise be inlined into every one.

#[inline(never)]
fn push(path: &Path, segment: String) {
    path.borrow_mut().push(segment);
}

#[inline(never)]
fn push_index(path: &Path, index: usize) {
    path.borrow_mut().push(index.to_string());
}

#[inline(never)]
fn pop(path: &Path) {
    path.borrow_mut().pop();
}

impl<'de> de::Deserializer<'de> for Tracked<'_> {
    type Error = Error;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        match self.value {
            Value::Array(items) => read_seq(items, self.path, visitor),
            Value::Object(map) => read_map(map, self.path, visitor),
            Value::Null => visitor.visit_unit(),
            Value::Bool(b) => visitor.visit_bool(b),
            // As `serde_json` visits them: a non-negative integer, a negative one, a float.
            Value::Number(n) => match (n.as_u64(), n.as_i64()) {
                (Some(u), _) => visitor.visit_u64(u),
                (None, Some(i)) => visitor.visit_i64(i),
                _ => visitor.visit_f64(n.as_f64().unwrap_or(f64::NAN)),
            },
            Value::String(s) => visitor.visit_string(s),
        }
    }

    /// A struct is read from an object alone (`serde_json` would take a list of its fields in
    /// order too): the derived readers' list visitors are then never compiled in, which is
    /// about a tenth of the wasm module.
    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Error> {
        self.deserialize_map(visitor)
    }

    fn deserialize_map<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        match self.value {
            Value::Object(map) => read_map(map, self.path, visitor),
            other => Err(de::Error::invalid_type(unexpected(&other), &visitor)),
        }
    }

    fn deserialize_seq<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        match self.value {
            Value::Array(items) => read_seq(items, self.path, visitor),
            other => Err(de::Error::invalid_type(unexpected(&other), &visitor)),
        }
    }

    fn deserialize_tuple<V: Visitor<'de>>(
        self,
        _len: usize,
        visitor: V,
    ) -> Result<V::Value, Error> {
        self.deserialize_seq(visitor)
    }

    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _len: usize,
        visitor: V,
    ) -> Result<V::Value, Error> {
        self.deserialize_seq(visitor)
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        match self.value {
            Value::Null => visitor.visit_none(),
            _ => visitor.visit_some(self),
        }
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        visitor: V,
    ) -> Result<V::Value, Error> {
        visitor.visit_newtype_struct(self)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Error> {
        match self.value {
            Value::Object(map) if map.len() == 1 => {
                let (variant, value) = map.into_iter().next().expect("one entry");
                visitor.visit_enum(Variant {
                    variant,
                    value,
                    path: self.path,
                })
            }
            // A unit variant by its name.
            Value::String(s) => visitor.visit_enum(IntoDeserializer::<Error>::into_deserializer(s)),
            // The errors `serde_json` gives.
            Value::Object(_) => Err(de::Error::invalid_value(
                de::Unexpected::Map,
                &"map with a single key",
            )),
            other => Err(de::Error::invalid_type(
                unexpected(&other),
                &"string or map",
            )),
        }
    }

    /// An identifier (a field's or a variant's name) is a string, as `serde_json` reads it: a
    /// number is not taken as a variant's index.
    fn deserialize_identifier<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        match self.value {
            Value::String(s) => visitor.visit_string(s),
            other => Err(de::Error::invalid_type(unexpected(&other), &visitor)),
        }
    }

    fn deserialize_ignored_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        visitor.visit_unit()
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        unit unit_struct
    }
}

/// `visitor` on the list `items`, each entry read at its index.
fn read_seq<'de, V: Visitor<'de>>(
    items: Vec<Value>,
    path: &Path,
    visitor: V,
) -> Result<V::Value, Error> {
    let len = items.len();
    let mut seq = Entries {
        items: items.into_iter(),
        index: 0,
        path,
    };
    let out = visitor.visit_seq(&mut seq)?;
    if seq.items.len() == 0 {
        Ok(out)
    } else {
        Err(de::Error::invalid_length(len, &"fewer elements in array"))
    }
}

/// `visitor` on the object `map`, each value read at its key.
fn read_map<'de, V: Visitor<'de>>(
    map: serde_json::Map<String, Value>,
    path: &Path,
    visitor: V,
) -> Result<V::Value, Error> {
    let len = map.len();
    let mut fields = Fields {
        entries: map.into_iter(),
        value: None,
        path,
    };
    let out = visitor.visit_map(&mut fields)?;
    if fields.entries.len() == 0 {
        Ok(out)
    } else {
        Err(de::Error::invalid_length(len, &"fewer elements in map"))
    }
}

/// What `value` is, for an error ("integer `1`", "map").
fn unexpected(value: &Value) -> de::Unexpected<'_> {
    match value {
        Value::Null => de::Unexpected::Unit,
        Value::Bool(b) => de::Unexpected::Bool(*b),
        Value::Number(n) => match (n.as_u64(), n.as_i64()) {
            (Some(u), _) => de::Unexpected::Unsigned(u),
            (None, Some(i)) => de::Unexpected::Signed(i),
            _ => de::Unexpected::Float(n.as_f64().unwrap_or(f64::NAN)),
        },
        Value::String(s) => de::Unexpected::Str(s),
        Value::Array(_) => de::Unexpected::Seq,
        Value::Object(_) => de::Unexpected::Map,
    }
}

/// A list's entries, each read at its index.
struct Entries<'p> {
    items: std::vec::IntoIter<Value>,
    index: usize,
    path: &'p Path,
}

impl<'de> de::SeqAccess<'de> for Entries<'_> {
    type Error = Error;

    fn next_element_seed<T: DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, Error> {
        let Some(value) = self.items.next() else {
            return Ok(None);
        };
        push_index(self.path, self.index);
        self.index += 1;
        let out = seed.deserialize(Tracked {
            value,
            path: self.path,
        })?;
        pop(self.path);
        Ok(Some(out))
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.items.len())
    }
}

/// An object's fields, each value read at its key. The key is on the path from the moment it
/// is read, so an unknown field is named by its own path.
struct Fields<'p> {
    entries: serde_json::map::IntoIter,
    value: Option<Value>,
    path: &'p Path,
}

impl<'de> de::MapAccess<'de> for Fields<'_> {
    type Error = Error;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, Error> {
        let Some((key, value)) = self.entries.next() else {
            return Ok(None);
        };
        self.value = Some(value);
        let out = seed.deserialize(IntoDeserializer::<Error>::into_deserializer(key.as_str()));
        push(self.path, key);
        out.map(Some)
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, Error> {
        let value = self
            .value
            .take()
            .ok_or_else(|| <Error as de::Error>::custom("a value was read before its key"))?;
        let out = seed.deserialize(Tracked {
            value,
            path: self.path,
        })?;
        pop(self.path);
        Ok(out)
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.entries.len())
    }
}

/// An enum written `{"variant": value}`, its value read at the variant's name.
struct Variant<'p> {
    variant: String,
    value: Value,
    path: &'p Path,
}

impl<'de, 'p> de::EnumAccess<'de> for Variant<'p> {
    type Error = Error;
    type Variant = VariantValue<'p>;

    fn variant_seed<S: DeserializeSeed<'de>>(
        self,
        seed: S,
    ) -> Result<(S::Value, VariantValue<'p>), Error> {
        let tag = seed.deserialize(IntoDeserializer::<Error>::into_deserializer(
            self.variant.as_str(),
        ))?;
        // On the path once it names a variant: an unknown one is the enum's own error.
        push(self.path, self.variant);
        Ok((
            tag,
            VariantValue {
                value: self.value,
                path: self.path,
            },
        ))
    }
}

/// The value of an enum's variant, the variant's name on the path until it is read.
struct VariantValue<'p> {
    value: Value,
    path: &'p Path,
}

impl<'p> VariantValue<'p> {
    /// `read` on the value; the variant's name leaves the path when it succeeds.
    fn read<T>(self, read: impl FnOnce(Tracked<'p>) -> Result<T, Error>) -> Result<T, Error> {
        let path = self.path;
        let out = read(Tracked {
            value: self.value,
            path,
        })?;
        pop(path);
        Ok(out)
    }
}

impl<'de> de::VariantAccess<'de> for VariantValue<'_> {
    type Error = Error;

    fn unit_variant(self) -> Result<(), Error> {
        self.read(de::Deserialize::deserialize)
    }

    fn newtype_variant_seed<T: DeserializeSeed<'de>>(self, seed: T) -> Result<T::Value, Error> {
        self.read(|v| seed.deserialize(v))
    }

    fn tuple_variant<V: Visitor<'de>>(self, _len: usize, visitor: V) -> Result<V::Value, Error> {
        self.read(|v| de::Deserializer::deserialize_seq(v, visitor))
    }

    fn struct_variant<V: Visitor<'de>>(
        self,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Error> {
        self.read(|v| de::Deserializer::deserialize_map(v, visitor))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::abs::AbsConfig;
    use crate::rng::splitmix64;
    use crate::shell::LabConfig;
    use crate::tracking::TrackingConfig;
    use crate::vss::VssConfig;

    /// `serde_path_to_error`'s path, in the same segments.
    fn reference<T: DeserializeOwned>(value: Value) -> Result<T, (Vec<String>, String)> {
        use serde_path_to_error::Segment;
        serde_path_to_error::deserialize(value).map_err(|e| {
            let path = e
                .path()
                .iter()
                .filter_map(|s| match s {
                    Segment::Seq { index } => Some(index.to_string()),
                    Segment::Map { key } => Some(key.clone()),
                    Segment::Enum { variant } => Some(variant.clone()),
                    Segment::Unknown => None,
                })
                .collect();
            (path, e.inner().to_string())
        })
    }

    /// Every node of `v` (its path from the root).
    fn nodes(v: &Value, at: Vec<String>, out: &mut Vec<Vec<String>>) {
        out.push(at.clone());
        let mut down = |k: String, c: &Value| {
            let mut p = at.clone();
            p.push(k);
            nodes(c, p, out);
        };
        match v {
            Value::Object(m) => m.iter().for_each(|(k, c)| down(k.clone(), c)),
            Value::Array(a) => a
                .iter()
                .enumerate()
                .for_each(|(i, c)| down(i.to_string(), c)),
            _ => {}
        }
    }

    fn node_mut<'a>(v: &'a mut Value, path: &[String]) -> &'a mut Value {
        path.iter().fold(v, |v, k| match v {
            Value::Object(m) => m.get_mut(k).expect("a key of the node list"),
            Value::Array(a) => &mut a[k.parse::<usize>().expect("an index")],
            _ => unreachable!("a leaf has no children"),
        })
    }

    fn agree<T: DeserializeOwned>(value: &Value, what: &str) -> bool {
        let ours = from_value::<T>(value.clone()).map(|_| ());
        let theirs = reference::<T>(value.clone()).map(|_| ());
        match (ours, theirs) {
            (Ok(()), Ok(())) => false,
            // A list where a struct belongs: `serde_json` reads the list as the struct's fields
            // in order (and fails inside it or on its length, or takes an empty one for the
            // defaults); ours refuses the list itself.
            (Err((p, e)), theirs)
                if e.to_string()
                    .starts_with("invalid type: sequence, expected struct") =>
            {
                let q = theirs.err().map_or_else(|| p.clone(), |(q, _)| q);
                let node = p.iter().try_fold(value, |v, k| match v {
                    Value::Object(m) => m.get(k),
                    Value::Array(a) => a.get(k.parse::<usize>().ok()?),
                    _ => None,
                });
                assert!(matches!(node, Some(Value::Array(_))), "{what}: {p:?} {e}");
                assert!(q.starts_with(&p), "{what}: {p:?} against {q:?}");
                true
            }
            (Err((p, e)), Err((q, f))) => {
                assert_eq!((&p, e.to_string()), (&q, f), "{what}");
                true
            }
            (a, b) => panic!("{what}: ours {a:?}, serde_path_to_error {b:?}"),
        }
    }

    #[test]
    fn bad_fields_are_named_as_serde_path_to_error_names_them() {
        let bad = [
            Value::from("x"),
            Value::from(-1),
            Value::from(1.5),
            Value::from(u64::MAX),
            Value::Null,
            Value::Bool(true),
            Value::Array(vec![]),
            Value::Array(vec![Value::from(1), Value::from("y")]),
            serde_json::json!({}),
            serde_json::json!({"bogus": 1}),
        ];
        let mut errors = 0;
        let mut tried = 0;
        // Every preset, and every built-in tuning spec (an internally tagged enum inside).
        let mut roots: Vec<(String, Value)> = crate::shell::presets::all()
            .iter()
            .map(|p| (p.name.clone(), p.config.to_value()))
            .collect();
        for name in crate::tune::builtin::NAMES {
            let spec = crate::tune::builtin::find(name).expect("a built-in spec");
            let mut v = serde_json::to_value(spec).expect("a spec serialises");
            v.as_object_mut()
                .unwrap()
                .insert("lab".into(), "tune".into());
            roots.push((name.to_string(), v));
        }
        for (n, (name, mut root)) in roots.into_iter().enumerate() {
            let lab = root.as_object_mut().and_then(|m| m.remove("lab"));
            let mut all = Vec::new();
            nodes(&root, Vec::new(), &mut all);
            for k in 0..100u64 {
                let r = splitmix64((n as u64) << 32 | k);
                let path = &all[(r % all.len() as u64) as usize];
                let mut v = root.clone();
                match (r >> 32) % 4 {
                    // A field left out (a required one is missing in its parent).
                    0 if !path.is_empty() => {
                        if let Value::Object(m) = node_mut(&mut v, &path[..path.len() - 1]) {
                            m.remove(path.last().unwrap());
                        }
                    }
                    // An unknown field beside the known ones.
                    1 => {
                        if let Value::Object(m) = node_mut(&mut v, path) {
                            m.insert("bogus".into(), Value::from(1));
                        }
                    }
                    _ => {
                        *node_mut(&mut v, path) =
                            bad[((r >> 40) % bad.len() as u64) as usize].clone()
                    }
                }
                let what = format!("{name} at {}", path.join("."));
                tried += 1;
                let failed = match lab.as_ref().and_then(Value::as_str) {
                    Some("abs") => agree::<AbsConfig>(&v, &what),
                    Some("vss") => agree::<VssConfig>(&v, &what),
                    Some("tune") => agree::<crate::tune::TuningSpec>(&v, &what),
                    _ => agree::<TrackingConfig>(&v, &what),
                };
                errors += usize::from(failed);
            }
        }
        // Most mutations are errors (a left-out field may have a default, an unknown one may
        // be allowed): the paths of at least half are compared.
        assert!(errors * 2 > tried, "{errors} errors of {tried} mutations");
        // And a whole configuration, its lab tag included.
        let e = LabConfig::from_value(serde_json::json!({"lab": "vss", "plant": {"a": "no"}}))
            .unwrap_err();
        assert_eq!(e.field, "plant.a");
    }
}
