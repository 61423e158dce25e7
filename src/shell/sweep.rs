//! A sweep of a configuration: fields scaled together by each of a list of factors (the
//! epsilons' trade-off of (33)/(50)), each run to its end. The CLI's `smclab sweep`.

use serde_json::Value;

use super::config::{set_path, LabConfig};
use super::run::LabRun;
use crate::error::{check, ConfigError};
use crate::form::value_at;
use crate::outcome::Outcome;

/// Most factors of one sweep.
pub const MAX_FACTORS: usize = 64;

/// `(factor, summary, outcome)` for each of `factors`, with every field of `paths` of `base`
/// multiplied by it. The work cap: the runs' steps together at most [`check::MAX_STEPS`].
pub fn scale_sweep(
    base: &Value,
    paths: &[String],
    factors: &[f64],
) -> Result<Vec<(f64, Value, Outcome)>, ConfigError> {
    if factors.is_empty() || factors.len() > MAX_FACTORS {
        return Err(ConfigError::new(
            "factors",
            format!(
                "must list 1 to {MAX_FACTORS} factors, got {}",
                factors.len()
            ),
        ));
    }
    let mut configs = Vec::with_capacity(factors.len());
    for &f in factors {
        check::positive("factors", f)?;
        let mut v = base.clone();
        for p in paths {
            let x = value_at(base, p).and_then(Value::as_f64).ok_or_else(|| {
                ConfigError::new(p.clone(), "must be a number to scale, got none")
            })?;
            set_path(&mut v, p, Value::from(x * f))?;
        }
        let config = LabConfig::from_value(v)?;
        config.validate()?;
        configs.push((f, config));
    }
    let mut steps = 0.0;
    let mut runs = Vec::with_capacity(configs.len());
    for (f, c) in &configs {
        let run = LabRun::new(c)?;
        steps += run.t_end() / run.step_seconds();
        runs.push((*f, run));
    }
    check::step_count("factors", steps, "the sweep's runs together", "")?;
    Ok(runs
        .into_iter()
        .map(|(f, mut run)| {
            run.run();
            run.complete();
            (f, run.summary(), run.outcome())
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_scale_together_and_bad_sweeps_are_named() {
        let mut base = crate::shell::presets::find("example1")
            .unwrap()
            .config
            .to_value();
        set_path(&mut base, "t_end", Value::from(0.2)).unwrap();
        let paths = vec!["controller.eps1".to_string(), "controller.eps2".to_string()];
        let out = scale_sweep(&base, &paths, &[0.5, 2.0]).unwrap();
        assert_eq!(out.len(), 2);
        assert!(out[0].1["max_k_s"].as_f64() > out[1].1["max_k_s"].as_f64());
        assert_eq!(
            scale_sweep(&base, &paths, &[]).unwrap_err().field,
            "factors"
        );
        assert_eq!(
            scale_sweep(&base, &paths, &[-1.0]).unwrap_err().field,
            "factors"
        );
        let e = scale_sweep(&base, &["controller.kind".to_string()], &[1.0]).unwrap_err();
        assert_eq!(e.field, "controller.kind");
    }
}
