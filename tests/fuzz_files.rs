//! Issue 25, item 8: the files a course author or a researcher hands to `smclab lesson FILE`
//! and `smclab tune SPEC`, mutated at random, byte by byte and value by value. Each is read,
//! validated and (when it is still valid) started, in-process; a sample goes through the
//! binary itself. Whatever a file holds, the answer is a named error or a run, never a panic.
//! The counts are in docs/testing.md.

mod common;

use common::paths;
use std::process::Command;

use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::{Config, RngSeed};
use serde_json::{json, Value};
use smclab::shell::config::set_path;
use smclab::shell::json_in;

/// Cases per property.
const CASES: u32 = 300;

fn config(cases: u32) -> Config {
    Config {
        cases,
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(20261223),
        ..Config::default()
    }
}

/// One edit of a file's text: a byte replaced, deleted or inserted, or a stretch cut out.
#[derive(Clone, Debug)]
enum ByteEdit {
    Replace(prop::sample::Index, u8),
    Delete(prop::sample::Index),
    Insert(prop::sample::Index, u8),
    Cut(prop::sample::Index, usize),
}

fn byte_edit() -> impl Strategy<Value = ByteEdit> {
    // Bytes that matter to JSON most of the time, any byte some of the time.
    let byte = prop_oneof![
        3 => prop::sample::select(b"{}[]\",:0123456789.-eE \\ntfn".to_vec()),
        1 => any::<u8>(),
    ];
    prop_oneof![
        (any::<prop::sample::Index>(), byte.clone()).prop_map(|(i, b)| ByteEdit::Replace(i, b)),
        any::<prop::sample::Index>().prop_map(ByteEdit::Delete),
        (any::<prop::sample::Index>(), byte).prop_map(|(i, b)| ByteEdit::Insert(i, b)),
        (any::<prop::sample::Index>(), 1usize..200).prop_map(|(i, n)| ByteEdit::Cut(i, n)),
    ]
}

fn apply(text: &str, edits: &[ByteEdit]) -> Vec<u8> {
    let mut b = text.as_bytes().to_vec();
    for e in edits {
        if b.is_empty() {
            break;
        }
        match e {
            ByteEdit::Replace(i, x) => {
                let i = i.index(b.len());
                b[i] = *x;
            }
            ByteEdit::Delete(i) => {
                b.remove(i.index(b.len()));
            }
            ByteEdit::Insert(i, x) => b.insert(i.index(b.len() + 1), *x),
            ByteEdit::Cut(i, n) => {
                let i = i.index(b.len());
                let end = (i + n).min(b.len());
                b.drain(i..end);
            }
        }
    }
    b
}

/// A value a file's field might be changed to.
fn value() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(Value::Null),
        Just(json!(-1)),
        Just(json!(0)),
        Just(json!(1e300)),
        Just(json!("")),
        Just(json!("example1")),
        Just(json!("abs")),
        Just(json!([])),
        Just(json!({})),
        Just(json!([[[[[[1]]]]]])),
        (-1e4f64..1e4).prop_map(|x| json!(x)),
        "[a-z_.0-9]{0,12}".prop_map(Value::String),
    ]
}

/// `v` with up to three fields replaced.
fn value_edits(mut v: Value, edits: &[(prop::sample::Index, Value)]) -> Value {
    for (i, x) in edits {
        let mut all = Vec::new();
        paths(&v, "", &mut all);
        if all.is_empty() {
            break;
        }
        let _ = set_path(&mut v, &all[i.index(all.len())], x.clone());
    }
    v
}

/// The built-in lessons' texts, as files hold them.
fn lesson_texts() -> Vec<&'static str> {
    smclab::lesson::builtin::FILES
        .iter()
        .map(|(_, t)| *t)
        .collect()
}

/// The built-in tuning specs as JSON text.
fn spec_texts() -> Vec<String> {
    smclab::tune::builtin::NAMES
        .iter()
        .map(|n| serde_json::to_string_pretty(&smclab::tune::builtin::find(n).unwrap()).unwrap())
        .collect()
}

/// What `smclab lesson FILE` does before it runs a step: read, validate; a named error names
/// a field or says what is wrong.
fn read_lesson(bytes: &[u8]) -> Result<smclab::lesson::Lesson, String> {
    let text = std::str::from_utf8(bytes).map_err(|e| e.to_string())?;
    let v = json_in::from_text(text).map_err(|e| e.to_string())?;
    smclab::lesson::Lesson::from_value(v).map_err(|e| {
        assert!(!e.to_string().is_empty());
        e.to_string()
    })
}

/// What `smclab tune SPEC` does before its first generation: read, validate, build the
/// tuning; when it builds, one cost of the middle of the box (a run of its base, capped).
fn read_spec(bytes: &[u8]) -> Result<(), String> {
    let text = std::str::from_utf8(bytes).map_err(|e| e.to_string())?;
    let v = json_in::from_text(text).map_err(|e| e.to_string())?;
    let spec: smclab::tune::TuningSpec =
        smclab::shell::config::deserialize(v).map_err(|e| e.to_string())?;
    let tuning = smclab::tune::Tuning::new(spec).map_err(|e| e.to_string())?;
    let genes = tuning.spec().genes.len();
    let cost = tuning.cost(&vec![0.5; genes]);
    assert!(!cost.is_nan(), "a cost is a number or infinite, never NaN");
    Ok(())
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn a_lesson_file_with_bytes_changed_is_read_or_refused(
        k in 0usize..16,
        edits in proptest::collection::vec(byte_edit(), 1..6),
    ) {
        let texts = lesson_texts();
        let _ = read_lesson(&apply(texts[k % texts.len()], &edits));
    }

    #[test]
    fn a_lesson_file_with_values_changed_is_read_or_refused(
        k in 0usize..16,
        edits in proptest::collection::vec((any::<prop::sample::Index>(), value()), 1..4),
    ) {
        let texts = lesson_texts();
        let v: Value = serde_json::from_str(texts[k % texts.len()]).unwrap();
        let text = value_edits(v, &edits).to_string();
        let _ = read_lesson(text.as_bytes());
    }

    #[test]
    fn a_tuning_spec_with_bytes_changed_is_read_or_refused(
        k in 0usize..5,
        edits in proptest::collection::vec(byte_edit(), 1..6),
    ) {
        let texts = spec_texts();
        let _ = read_spec(&apply(&texts[k % texts.len()], &edits));
    }

    #[test]
    fn a_tuning_spec_with_values_changed_is_read_or_refused(
        k in 0usize..5,
        edits in proptest::collection::vec((any::<prop::sample::Index>(), value()), 1..4),
    ) {
        let texts = spec_texts();
        let v: Value = serde_json::from_str(&texts[k % texts.len()]).unwrap();
        let text = value_edits(v, &edits).to_string();
        let _ = read_spec(text.as_bytes());
    }
}

/// A sample of mutated files through the binary itself: `smclab lesson FILE` and `smclab tune
/// SPEC --set generations=1` exit with a documented code (0 a goal met or a tuning done, 2 a
/// named refusal on one stderr line, 5 a goal not met), never a crash.
#[test]
fn mutated_files_through_the_binary_exit_with_a_documented_code() {
    let dir = std::env::temp_dir().join(format!("smclab-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut runner = proptest::test_runner::TestRunner::new(config(1));
    let edits = proptest::collection::vec(byte_edit(), 1..4);
    let lessons = lesson_texts();
    let specs = spec_texts();
    let mut counts = [0usize; 3];
    for case in 0..40 {
        let e = edits.new_tree(&mut runner).unwrap().current();
        let (bytes, args): (Vec<u8>, Vec<&str>) = if case % 2 == 0 {
            (apply(lessons[case / 2 % lessons.len()], &e), vec!["lesson"])
        } else {
            (
                apply(&specs[case / 2 % specs.len()], &e),
                vec!["tune", "--set", "generations=1", "--set", "population=4"],
            )
        };
        let file = dir.join(format!("case{case}.json"));
        std::fs::write(&file, &bytes).unwrap();
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_smclab"));
        cmd.arg(args[0]).arg(&file).args(&args[1..]);
        let out = cmd.output().unwrap();
        let code = out.status.code();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            matches!(code, Some(0 | 2 | 5)),
            "case {case}: exit {code:?}: {stderr}"
        );
        if code == Some(2) {
            assert!(stderr.starts_with("smclab: "), "case {case}: {stderr}");
            assert!(!stderr.contains("panicked"), "case {case}: {stderr}");
        }
        counts[match code {
            Some(0) => 0,
            Some(2) => 1,
            _ => 2,
        }] += 1;
    }
    // Most mutations break the file; some leave it valid and it runs.
    assert!(counts[1] > 0, "{counts:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}
