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

impl ConfigError {
    /// An error for `field` with a message that states the rule and the value found.
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            message: message.into(),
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

/// Checks for numeric fields, each returning an error that names the field and the value.
pub mod check {
    use super::ConfigError;

    /// `value` must be finite.
    pub fn finite(field: &str, value: f64) -> Result<f64, ConfigError> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(ConfigError::new(
                field,
                format!("must be finite, got {value}"),
            ))
        }
    }

    /// `value` must be finite and strictly positive.
    pub fn positive(field: &str, value: f64) -> Result<f64, ConfigError> {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(ConfigError::new(field, format!("must be > 0, got {value}")))
        }
    }

    /// `value` must be finite and at least zero.
    pub fn non_negative(field: &str, value: f64) -> Result<f64, ConfigError> {
        if value.is_finite() && value >= 0.0 {
            Ok(value)
        } else {
            Err(ConfigError::new(
                field,
                format!("must be >= 0, got {value}"),
            ))
        }
    }

    /// `value` must lie in the closed interval `[lo, hi]`.
    pub fn within(field: &str, value: f64, lo: f64, hi: f64) -> Result<f64, ConfigError> {
        if value.is_finite() && value >= lo && value <= hi {
            Ok(value)
        } else {
            Err(ConfigError::new(
                field,
                format!("must be in [{lo}, {hi}], got {value}"),
            ))
        }
    }

    /// Most trace rows a run may record (about 0.5 GB of columns at 30 columns).
    pub const MAX_TRACE_ROWS: f64 = 2.0e6;

    /// `rows` recorded rows must stay under [`MAX_TRACE_ROWS`], so that no setting can
    /// exhaust the memory of a browser tab.
    pub fn trace_rows(field: &str, rows: f64) -> Result<(), ConfigError> {
        if rows <= MAX_TRACE_ROWS {
            Ok(())
        } else {
            Err(ConfigError::new(
                field,
                format!("must keep the trace under {MAX_TRACE_ROWS:.0} rows, got {rows:.3e} rows"),
            ))
        }
    }

    /// `[lo, hi]` must be finite with `lo < hi`.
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
    fn nan_is_not_positive() {
        assert!(check::positive("dt", f64::NAN).is_err());
        assert!(check::finite("x", f64::INFINITY).is_err());
        assert!(check::interval("b", [1.0, 1.0]).is_err());
        assert_eq!(check::within("s", 0.5, 0.0, 1.0), Ok(0.5));
    }
}
