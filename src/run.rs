//! A run of any lab behind one interface, so the CLI, the wasm binding and the tests drive
//! every lab the same way: configuration -> simulation -> trace -> summary.

use serde_json::Value;

use crate::abs::AbsSim;
use crate::error::ConfigError;
use crate::lab::LabConfig;
use crate::trace::Trace;
use crate::tracking::TrackingSim;
use crate::vss::VssSim;

/// A simulation of one of the labs.
#[derive(Clone, Debug)]
pub enum LabRun {
    /// Tracking lab.
    Tracking(Box<TrackingSim>),
    /// ABS lab.
    Abs(Box<AbsSim>),
    /// Discrete VSS lab.
    Vss(Box<VssSim>),
}

impl LabRun {
    /// Validates `config` and sets up the run.
    pub fn new(config: &LabConfig) -> Result<Self, ConfigError> {
        Ok(match config {
            LabConfig::Tracking(c) => LabRun::Tracking(Box::new(TrackingSim::new(c)?)),
            LabConfig::Abs(c) => LabRun::Abs(Box::new(AbsSim::new(c)?)),
            LabConfig::Vss(c) => LabRun::Vss(Box::new(VssSim::new(c)?)),
        })
    }

    /// Steps until simulated time has grown by `seconds` or the run ends; returns the steps.
    pub fn advance(&mut self, seconds: f64) -> u64 {
        match self {
            LabRun::Tracking(s) => s.advance(seconds),
            LabRun::Abs(s) => s.advance(seconds),
            LabRun::Vss(s) => s.advance(seconds),
        }
    }

    /// Takes up to `n` integration steps (discrete steps in the VSS lab); returns how many.
    pub fn steps(&mut self, n: u64) -> u64 {
        let mut taken = 0;
        while taken < n && !self.finished() {
            match self {
                LabRun::Tracking(s) => s.step(),
                LabRun::Abs(s) => s.step(),
                LabRun::Vss(s) => s.step(),
            }
            taken += 1;
        }
        taken
    }

    /// Runs to the end.
    pub fn run(&mut self) {
        match self {
            LabRun::Tracking(s) => s.run(),
            LabRun::Abs(s) => s.run(),
            LabRun::Vss(s) => s.run(),
        }
    }

    /// True when the run is over.
    pub fn finished(&self) -> bool {
        match self {
            LabRun::Tracking(s) => s.finished(),
            LabRun::Abs(s) => s.finished(),
            LabRun::Vss(s) => s.finished(),
        }
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        match self {
            LabRun::Tracking(s) => s.time(),
            LabRun::Abs(s) => s.time(),
            LabRun::Vss(s) => s.time(),
        }
    }

    /// The longest the run can last, s (`t_end`, or the ABS lab's `t_max`).
    pub fn t_end(&self) -> f64 {
        match self {
            LabRun::Tracking(s) => s.config().t_end,
            LabRun::Abs(s) => s.config().t_max,
            LabRun::Vss(s) => s.config().period * s.config().steps as f64,
        }
    }

    /// The recorded trace.
    pub fn trace(&self) -> &Trace {
        match self {
            LabRun::Tracking(s) => s.trace(),
            LabRun::Abs(s) => s.trace(),
            LabRun::Vss(s) => s.trace(),
        }
    }

    /// Every trace of the run: the main one first, then any other (the VSS lab's continuous
    /// runs).
    pub fn traces(&self) -> Vec<&Trace> {
        let mut out = vec![self.trace()];
        if let LabRun::Vss(s) = self {
            out.extend(s.continuous_trace());
        }
        out
    }

    /// The summary metrics as a JSON object.
    pub fn summary(&self) -> Value {
        let v = match self {
            LabRun::Tracking(s) => serde_json::to_value(s.summary()),
            LabRun::Abs(s) => serde_json::to_value(s.summary()),
            LabRun::Vss(s) => serde_json::to_value(s.summary()),
        };
        v.unwrap_or(Value::Null)
    }
}
