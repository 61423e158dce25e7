//! Configuration errors: every message names the field, the value and the rule.

use std::fmt;

/// A configuration that was read but breaks a rule, or could not be read at all.
///
/// `Display` gives one line such as `controller.gamma_f must be > 0, got -3`: the CLI prints it
/// on stderr and the wasm API throws it as the message of a JS `Error`.
#[derive(Clone, Debug, PartialEq)]
pub struct ConfigError {
    /// Dotted path of the offending field (`controller.gamma_f`, `fuzzy.inputs.1.centres`).
    pub field: String,
    /// What was wrong, starting with the rule (`must be > 0, got -3`).
    pub message: String,
}

/// Longest message an error keeps, in characters; the rest is cut, so that a huge value
/// echoed in a message (a 50 MB string) never floods stderr or the page.
pub const MAX_MESSAGE_CHARS: usize = 300;

/// Longest field path an error keeps, in characters.
pub const MAX_FIELD_CHARS: usize = 120;

/// `text` cut to at most `max` characters, saying how much was cut.
pub fn cut(text: String, max: usize) -> String {
    match text.char_indices().nth(max) {
        None => text,
        Some((end, _)) => {
            let rest = text[end..].chars().count();
            format!("{}… ({rest} more characters)", &text[..end])
        }
    }
}

impl ConfigError {
    /// An error for `field` with a message that states the rule and the value found. Both are
    /// cut to [`MAX_FIELD_CHARS`] and [`MAX_MESSAGE_CHARS`].
    #[inline(never)]
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            field: cut(field.into(), MAX_FIELD_CHARS),
            message: cut(message.into(), MAX_MESSAGE_CHARS),
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.field.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{} {}", self.field, self.message)
        }
    }
}

impl std::error::Error for ConfigError {}

/// A number as a message shows it: as Rust prints it, but in exponent form when that would run
/// to many digits (|v| >= 1e15 or below 1e-9), so `1e300` reads `1e300`, not 301 digits.
pub fn num(v: f64) -> String {
    let a = v.abs();
    if v.is_finite() && v != 0.0 && !(1e-9..1e15).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Checks for numeric fields, each returning an error that names the field and the value.
pub mod check {
    use super::{num, ConfigError};

    /// `value` must be finite.
    #[inline(never)]
    pub fn finite(field: &str, value: f64) -> Result<f64, ConfigError> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(ConfigError::new(
                field,
                format!("must be finite, got {}", num(value)),
            ))
        }
    }

    /// `value` must be finite and strictly positive.
    #[inline(never)]
    pub fn positive(field: &str, value: f64) -> Result<f64, ConfigError> {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(ConfigError::new(
                field,
                format!("must be > 0, got {}", num(value)),
            ))
        }
    }

    /// `value` must be finite and at least zero.
    #[inline(never)]
    pub fn non_negative(field: &str, value: f64) -> Result<f64, ConfigError> {
        if value.is_finite() && value >= 0.0 {
            Ok(value)
        } else {
            Err(ConfigError::new(
                field,
                format!("must be >= 0, got {}", num(value)),
            ))
        }
    }

    /// `value` must lie in the closed interval `[lo, hi]`.
    #[inline(never)]
    pub fn within(field: &str, value: f64, lo: f64, hi: f64) -> Result<f64, ConfigError> {
        if value.is_finite() && value >= lo && value <= hi {
            Ok(value)
        } else {
            Err(ConfigError::new(
                field,
                format!("must be in [{}, {}], got {}", num(lo), num(hi), num(value)),
            ))
        }
    }

    /// Most bytes the trace columns of one run may take: 256 MiB, counted over every column
    /// (8 bytes a value), the same natively and in wasm.
    pub const MAX_TRACE_BYTES: f64 = 256.0 * 1024.0 * 1024.0;

    /// Most integration steps one run may take (the work cap of one CLI or wasm call).
    pub const MAX_STEPS: f64 = 5.0e7;

    /// `rows` recorded rows of `columns` columns must fit in [`MAX_TRACE_BYTES`], so that no
    /// setting can exhaust the memory of a browser tab. The arithmetic is in `f64`, so that
    /// it cannot overflow a 32-bit `usize` in wasm.
    #[inline(never)]
    pub fn trace_memory(field: &str, rows: f64, columns: usize) -> Result<(), ConfigError> {
        let bytes = rows * columns as f64 * 8.0;
        if bytes <= MAX_TRACE_BYTES {
            Ok(())
        } else {
            Err(ConfigError::new(
                field,
                format!(
                    "must keep the trace within {} MiB, got {rows:.3e} rows of {columns} columns ({:.3e} MiB)",
                    MAX_TRACE_BYTES / 1048576.0,
                    bytes / 1048576.0
                ),
            ))
        }
    }

    /// The longest run time of [`MAX_STEPS`] steps of `dt`, rounded down to a nanosecond (so
    /// that `5e7 x 2e-5` reads 1000, not 1000.0000000000001).
    pub fn fitting_time(dt: f64) -> f64 {
        (MAX_STEPS * dt * 1e9).floor() / 1e9
    }

    /// `steps` (computed in `f64`) must be at most [`MAX_STEPS`]; `fits` says what setting
    /// would fit (`"t_end at most 1000 s fits at dt = 2e-5 s"`), or is empty.
    #[inline(never)]
    pub fn step_count(field: &str, steps: f64, what: &str, fits: &str) -> Result<(), ConfigError> {
        if steps <= MAX_STEPS {
            Ok(())
        } else {
            // Whole steps as an integer while they are one (5.0005e7 would show as 5.000e7,
            // as if it were the limit).
            let got = if steps < 1e15 {
                format!("{}", steps.ceil())
            } else {
                num(steps)
            };
            let fits = if fits.is_empty() {
                String::new()
            } else {
                format!("; {fits}")
            };
            Err(ConfigError::new(
                field,
                format!(
                    "must give at most {} integration steps ({what}), got {got}{fits}",
                    MAX_STEPS as u64
                ),
            ))
        }
    }

    /// `[lo, hi]` must be finite with `lo < hi`.
    #[inline(never)]
    pub fn interval(field: &str, pair: [f64; 2]) -> Result<[f64; 2], ConfigError> {
        let [lo, hi] = pair;
        if lo.is_finite() && hi.is_finite() && lo < hi {
            Ok(pair)
        } else {
            Err(ConfigError::new(
                field,
                format!("must be [lower, upper] with lower < upper, got [{lo}, {hi}]"),
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn message_names_field_rule_and_value() {
        let e = check::positive("controller.gamma_f", -3.0).unwrap_err();
        assert_eq!(e.to_string(), "controller.gamma_f must be > 0, got -3");
    }

    #[test]
    fn long_messages_are_cut() {
        let e = ConfigError::new("a".repeat(500), format!("got {}", "x".repeat(1_000_000)));
        assert!(e.field.chars().count() < MAX_FIELD_CHARS + 40);
        assert!(e.message.chars().count() < MAX_MESSAGE_CHARS + 40);
        assert!(e.message.ends_with("more characters)"));
        assert_eq!(cut("short".into(), 10), "short");
        assert_eq!(cut("ééé".into(), 2), "éé… (1 more characters)");
    }

    #[test]
    fn trace_memory_is_counted_over_every_column() {
        assert!(check::trace_memory("x", 2.0e6, 16).is_ok());
        let e = check::trace_memory("record_every", 2.0e6, 8202).unwrap_err();
        assert!(e
            .to_string()
            .starts_with("record_every must keep the trace within 256 MiB"));
    }

    #[test]
    fn nan_is_not_positive() {
        assert!(check::positive("dt", f64::NAN).is_err());
        assert!(check::finite("x", f64::INFINITY).is_err());
        assert!(check::interval("b", [1.0, 1.0]).is_err());
        assert_eq!(check::within("s", 0.5, 0.0, 1.0), Ok(0.5));
    }
}
