//! Issue 28, items 1 and 2: the range controls and the first step are described by each
//! lab's schema. Every live field of the panel has a slider within its bounds that spans the
//! presets' values; each lab marks at most six key knobs, all in its panel; its first step
//! names one sentence and a built-in lesson of the lab.

use serde_json::Value;
use smclab::form::{FieldKind, LabSchema, MAX_KEY_FIELDS};
use smclab::shell::registry::{schema, LABS};

fn schemas() -> Vec<LabSchema> {
    LABS.iter().map(|l| schema(l).expect("a lab")).collect()
}

/// The value at dotted `path` of every preset of lab `lab`, with the preset's name.
fn preset_values(lab: &str, path: &str) -> Vec<(String, Value)> {
    smclab::shell::presets::all()
        .into_iter()
        .filter(|p| p.config.lab() == lab)
        .filter_map(|p| {
            let v = p.config.to_value();
            smclab::form::value_at(&v, path)
                .cloned()
                .map(|x| (p.name.clone(), x))
        })
        .collect()
}

#[test]
fn every_live_field_of_the_panel_has_a_slider_within_its_bounds() {
    for s in schemas() {
        for f in &s.fields {
            let numeric = matches!(
                f.kind,
                FieldKind::Number | FieldKind::Integer | FieldKind::Optional
            );
            if f.live && numeric && f.group.is_some() {
                assert!(
                    f.slider.is_some(),
                    "{}: live {} has no slider",
                    s.lab,
                    f.path
                );
            }
            let Some(sl) = f.slider else { continue };
            assert!(numeric, "{}: {} is not a number", s.lab, f.path);
            assert!(
                f.group.is_some(),
                "{}: {} is not in the panel",
                s.lab,
                f.path
            );
            assert!(sl.min < sl.max, "{}: {}", s.lab, f.path);
            if sl.log {
                assert!(sl.min > 0.0, "{}: {} log from {}", s.lab, f.path, sl.min);
            }
            if let Some(lo) = f.min {
                let ok = if f.min_exclusive {
                    sl.min > lo
                } else {
                    sl.min >= lo
                };
                assert!(
                    ok,
                    "{}: {} slider from {} below {lo}",
                    s.lab, f.path, sl.min
                );
            }
            if let Some(hi) = f.max {
                assert!(sl.max <= hi, "{}: {} slider to {}", s.lab, f.path, sl.max);
            }
        }
    }
}

/// Presets whose value lies outside a slider's span on purpose: the page shows the slider
/// at its end, marked "beyond the slider's span", and the number box holds the value.
const BEYOND: &[(&str, &str)] = &[
    // The MathWorks example's "pressure" is its brake torque gain in SI units, 2,034.
    ("driver.pressure", "mathworks-absbrake"),
    ("driver.pressure", "mathworks-absbrake-off"),
];

#[test]
fn every_slider_spans_the_values_of_its_labs_presets() {
    let mut outside = Vec::new();
    for s in schemas() {
        for f in s.fields.iter().filter(|f| f.slider.is_some()) {
            let sl = f.slider.unwrap();
            for (name, v) in preset_values(s.lab, f.path) {
                let Some(x) = v.as_f64() else { continue };
                if (x < sl.min || x > sl.max) && !BEYOND.contains(&(f.path, name.as_str())) {
                    outside.push(format!(
                        "{} {}: {x} outside [{}, {}]",
                        name, f.path, sl.min, sl.max
                    ));
                }
            }
        }
    }
    assert!(outside.is_empty(), "{outside:#?}");
}

#[test]
fn each_lab_marks_a_few_key_knobs_in_its_panel() {
    for s in schemas() {
        let key: Vec<_> = s.fields.iter().filter(|f| f.key).collect();
        assert!(
            (3..=MAX_KEY_FIELDS).contains(&key.len()),
            "{}: {} key fields",
            s.lab,
            key.len()
        );
        for f in key {
            assert!(
                f.group.is_some(),
                "{}: key {} is not in the panel",
                s.lab,
                f.path
            );
        }
    }
}

#[test]
fn each_lab_names_what_it_shows_and_a_lesson_of_its_own_to_begin_with() {
    for s in schemas() {
        let step = &s.first_step;
        let sentences = step.intro.matches(". ").count();
        assert!(
            step.intro.ends_with('.') && sentences == 0 && step.intro.len() > 40,
            "{}: one sentence: {:?}",
            s.lab,
            step.intro
        );
        let lesson = smclab::lesson::builtin::find(step.lesson)
            .unwrap_or_else(|| panic!("{}: no lesson {}", s.lab, step.lesson));
        assert_eq!(lesson.lab, s.lab, "{}", step.lesson);
        assert!(!step.action.is_empty());
    }
}
