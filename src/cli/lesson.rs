//! `smclab lesson`: a lesson's goals, each step run with its settings (and the student's
//! changes or the lesson's solution) and checked.

use super::{apply_sets, json_text, load_json, out, Failure};
use smclab::shell::config::LabConfig;
use smclab::shell::LabRun;

/// `smclab lesson`: each step with a goal (or `step`), run and checked.
pub(super) fn lesson(
    source: &str,
    step: Option<usize>,
    solution: bool,
    set: &[String],
) -> Result<u8, Failure> {
    use smclab::lesson::{builtin, Lesson};
    let lesson = match builtin::find(source) {
        Some(l) => {
            l.validate()?;
            l
        }
        None => Lesson::from_value(load_json(source, "a lesson (see `smclab lessons`)")?)?,
    };
    let steps: Vec<usize> = match step {
        Some(0) => return Err(Failure("--step counts from 1, got 0".into(), 2)),
        Some(n) if n > lesson.steps.len() => {
            return Err(Failure(
                format!("--step must be at most {}, got {n}", lesson.steps.len()),
                2,
            ))
        }
        Some(n) => vec![n - 1],
        None => (0..lesson.steps.len())
            .filter(|&i| lesson.steps[i].goal.is_some())
            .collect(),
    };
    let mut reports = Vec::new();
    let mut all_met = true;
    for i in steps {
        let s = &lesson.steps[i];
        let Some(goal) = &s.goal else {
            reports.push(serde_json::json!({"step": i + 1, "title": s.title, "goal": null}));
            continue;
        };
        let mut value = lesson.step_config(i, solution)?.to_value();
        apply_sets(&mut value, set)?;
        let config = LabConfig::from_value(value)?;
        config.validate()?;
        let mut run = LabRun::new(&config)?;
        run.run();
        let mut changed: Vec<String> = if solution {
            s.solution.keys().cloned().collect()
        } else {
            Vec::new()
        };
        changed.extend(
            set.iter()
                .filter_map(|kv| kv.split_once('=').map(|(p, _)| p.to_string())),
        );
        let report = goal.check(&run.summary(), &changed);
        all_met &= report.met;
        reports.push(serde_json::json!({
            "step": i + 1, "title": s.title, "goal": goal.text, "met": report.met,
            "conditions": report.conditions, "outside": report.outside,
        }));
    }
    let _ = out(&json_text(&reports));
    Ok(if all_met { 0 } else { 5 })
}
