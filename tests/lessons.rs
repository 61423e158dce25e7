//! The lessons (issue 13, part 1): every file of `lessons/` is built in and valid, every goal
//! is not met by the step's own settings (so there is something to do) and is met by the
//! step's solution, which changes only the fields the goal allows; the lessons cover every lab
//! and the topics of the report's next stage.

use serde_json::Value;
use smclab::lesson::{builtin, Lesson};
use smclab::shell::LabRun;

fn summary_of(lesson: &Lesson, step: usize, solved: bool) -> Value {
    let config = lesson.step_config(step, solved).unwrap();
    let mut run = LabRun::new(&config).unwrap();
    run.run();
    run.summary()
}

#[test]
fn every_lesson_file_is_built_in_and_valid() {
    let mut files: Vec<String> = std::fs::read_dir("lessons")
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".json"))
        .collect();
    files.sort();
    let mut listed: Vec<String> = builtin::FILES
        .iter()
        .map(|(id, _)| format!("{id}.json"))
        .collect();
    listed.sort();
    assert_eq!(files, listed, "lessons/ and builtin::FILES differ");
    let all = builtin::all();
    assert_eq!(
        all.len(),
        builtin::FILES.len(),
        "a built-in lesson does not read"
    );
    for (id, text) in builtin::FILES {
        let value = smclab::shell::json_in::from_text(text).unwrap();
        let lesson = Lesson::from_value(value).unwrap_or_else(|e| panic!("{id}: {e}"));
        assert_eq!(lesson.id, id, "a lesson's id is its file name");
    }
}

#[test]
fn every_goal_needs_the_change_and_the_solution_reaches_it() {
    for lesson in builtin::all() {
        for (i, step) in lesson.steps.iter().enumerate() {
            let Some(goal) = &step.goal else { continue };
            let at = format!("{} step {i}", lesson.id);
            let before = goal.check(&summary_of(&lesson, i, false), &[]);
            assert!(!before.met, "{at}: met before any change: {before:?}");
            let changed: Vec<String> = step.solution.keys().cloned().collect();
            let after = goal.check(&summary_of(&lesson, i, true), &changed);
            assert!(
                after.met,
                "{at}: the solution does not reach the goal: {after:?}"
            );
        }
    }
}

#[test]
fn the_lessons_cover_every_lab_and_the_next_stage_topics() {
    let all = builtin::all();
    for lab in ["tracking", "abs", "vss"] {
        let n = all.iter().filter(|l| l.lab == lab).count();
        assert!(n >= 3, "{lab} has {n} lessons");
    }
    // Issue 10's topics (approximators, estimation, limited authority, convergence) and issue
    // 11's (sensors, identification on any road, delay compensation) each have a lesson.
    for id in [
        "tracking-rbf",
        "tracking-estimation",
        "tracking-limited",
        "tracking-convergence",
        "abs-sensors",
        "abs-surface-fit",
        "abs-delay",
    ] {
        assert!(all.iter().any(|l| l.id == id), "no lesson {id}");
    }
}

#[test]
fn bad_lessons_get_named_errors() {
    let good: Value = serde_json::from_str(builtin::FILES[0].1).unwrap();
    let cases = [
        ("/id", Value::from("Bad Id"), "id must be 1 to 60"),
        ("/lab", Value::from("kitchen"), "lab must be one of"),
        (
            "/steps/0/preset",
            Value::from("abs-dry-smc"),
            "steps.0.preset must name a preset of the tracking lab",
        ),
        (
            "/steps/1/goal/only/0",
            Value::from("nonsense.field"),
            "steps.1.goal.only.0 must name a field",
        ),
        (
            "/steps/1/solution",
            serde_json::json!({"t_end": 3}),
            "steps.1.solution may change only",
        ),
        (
            "/steps/1/goal/all/0/above",
            Value::from(1.0),
            "steps.1.goal.all.0 must have one of below and above, got both",
        ),
        (
            "/steps/0/set",
            serde_json::json!({"controller.mu": -1}),
            "steps.0",
        ),
        (
            "/steps/1/solution",
            serde_json::json!({}),
            "steps.1.solution must give the change",
        ),
    ];
    for (pointer, value, expected) in cases {
        let mut v = good.clone();
        // The parent holds the entry (new keys too).
        let (parent, key) = pointer.rsplit_once('/').unwrap();
        match v.pointer_mut(parent).unwrap_or_else(|| panic!("{pointer}")) {
            Value::Object(m) => {
                m.insert(key.to_string(), value);
            }
            Value::Array(a) => a[key.parse::<usize>().unwrap()] = value,
            _ => panic!("{pointer}"),
        }
        let e = Lesson::from_value(v).expect_err(pointer).to_string();
        assert!(e.contains(expected), "{pointer}: {e}");
    }
    let mut v = good.clone();
    v["extra"] = Value::from(1);
    assert!(Lesson::from_value(v)
        .unwrap_err()
        .to_string()
        .contains("extra"));
}
