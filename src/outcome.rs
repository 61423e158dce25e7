//! How a run ended: every lab reports one [`Outcome`], in its summary and, on the CLI, in the
//! exit code.

use serde::Serialize;

/// The end of a run, or that it has not ended yet.
///
/// In JSON it is an object tagged by `status`: `{"status": "completed"}`,
/// `{"status": "diverged", "at_s": 0.016, "variable": "x"}` or
/// `{"status": "stopped_at_limit", "at_s": 20.0, "limit": "t_max"}`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Outcome {
    /// Still going: more steps remain.
    Running,
    /// The run reached its natural end (the tracking and VSS labs' final time, the ABS lab's
    /// stop).
    Completed,
    /// A state left its finite or allowed range; the run stopped there.
    Diverged {
        /// Time of detection, s.
        at_s: f64,
        /// What left its range (`x`, `x'`, `state`, `regressor (...)`, `x3`, ...).
        variable: String,
    },
    /// A fixed step left its method's region of stability on the loop's stiff mode: from here
    /// on the numbers would be the method's, not the model's, so the run stopped there.
    StepPastStabilityLimit {
        /// Time of detection, s.
        at_s: f64,
        /// The method (`rk4`).
        method: String,
        /// The stiff mode (`sigma` in the tracking lab, `wheel spin` in the vehicle lab).
        mode: String,
        /// `|lambda| dt` the step reached, `lambda` the stiff mode's rate.
        lambda_dt: f64,
        /// The method's limit on the negative real axis (2.785 for RK4).
        limit: f64,
        /// The largest step inside the limit at that instant, s.
        dt_max: f64,
    },
    /// The run was ended by a limit before its natural end (the ABS lab's `t_max` before the
    /// car stopped, or a caller's work cap).
    StoppedAtLimit {
        /// Time reached, s.
        at_s: f64,
        /// Which limit (`t_max`, `work cap`).
        limit: String,
    },
}

impl Outcome {
    /// The CLI's exit code for this outcome: 0 completed, 3 diverged or a step past its
    /// method's stability limit (the numbers past it are not the model's), 4 stopped at a limit
    /// (and 4 for a run still going, which the CLI never reports). Bad input exits with 2
    /// before any run.
    pub fn exit_code(&self) -> u8 {
        match self {
            Outcome::Completed => 0,
            Outcome::Diverged { .. } | Outcome::StepPastStabilityLimit { .. } => 3,
            Outcome::StoppedAtLimit { .. } | Outcome::Running => 4,
        }
    }

    /// True once the run has ended, whichever way.
    pub fn is_final(&self) -> bool {
        !matches!(self, Outcome::Running)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_is_tagged_by_status() {
        let d = Outcome::Diverged {
            at_s: 0.5,
            variable: "x".into(),
        };
        assert_eq!(
            serde_json::to_value(&d).unwrap(),
            serde_json::json!({"status": "diverged", "at_s": 0.5, "variable": "x"})
        );
        assert_eq!(
            serde_json::to_value(Outcome::Completed).unwrap(),
            serde_json::json!({"status": "completed"})
        );
        assert_eq!(d.exit_code(), 3);
        assert_eq!(Outcome::Completed.exit_code(), 0);
        assert!(!Outcome::Running.is_final());
    }
}
