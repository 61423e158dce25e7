//! FMVSS 126's sequence on one car: `A` from a slowly increasing steer (S7.6), and each run of
//! the sine-with-dwell series (S7.9) to its measures, run without a trace.

use super::body::ix;
use super::car::G;
use super::config::{VehicleConfig, VehicleModel};
use super::driver::{ManoeuvreConfig, ManoeuvreKind};
use super::fmvss::{a_from_ramp, SwdMeter, SwdRun};
use super::run::Run;
use crate::error::ConfigError;
use crate::outcome::Outcome;

/// S7.6's steering-wheel rate, deg/s.
pub const RAMP_DEG_S: f64 = 13.5;

/// `A` of the car in `config` at `speed_kmh`: a slowly increasing steer at 13.5 deg/s, speed
/// held, until 0.45 g or 30 s; the regression of [`a_from_ramp`].
pub fn measure_a(config: &VehicleConfig, speed_kmh: f64) -> Result<f64, ConfigError> {
    let ramp = VehicleConfig {
        manoeuvre: ManoeuvreConfig {
            kind: ManoeuvreKind::SlowlyIncreasingSteer,
            speed_kmh,
            rate_deg_s: RAMP_DEG_S,
            at_s: 0.5,
            t_end: 30.0,
            ..ManoeuvreConfig::default()
        },
        ..config.clone()
    };
    let model = ramp.build()?;
    let mut run = Run::new(&model, 0.0, None);
    let mut samples = Vec::new();
    let mut peak: f64 = 0.0;
    while !run.finished() {
        run.step(&model.body);
        let g = run.out.ay / G;
        samples.push((run.command.steering_wheel.to_degrees(), g));
        peak = peak.max(g.abs());
        if g.abs() > 0.45 {
            break;
        }
    }
    a_from_ramp(&samples).ok_or_else(|| {
        ConfigError::new(
            "manoeuvre.a_deg",
            format!(
                "could not be measured: in a slowly increasing steer at {speed_kmh} km/h the car did not reach 0.3 g within 30 s (its peak {peak:.2} g: the road's friction cannot carry it); give a_deg"
            ),
        )
    })
}

/// The status word of an outcome.
pub fn status(o: &Outcome) -> &'static str {
    match o {
        Outcome::Running => "running",
        Outcome::Completed => "completed",
        Outcome::Diverged { .. } => "diverged",
        Outcome::StepPastStabilityLimit { .. } => "step_past_stability_limit",
        Outcome::StoppedAtLimit { .. } => "stopped_at_limit",
    }
}

/// A meter for a run of `model` at `amplitude` deg, left first or not.
pub fn meter(model: &VehicleModel, amplitude: f64, left: bool) -> Option<SwdMeter> {
    let plan = model.swd.as_ref()?;
    let m = &model.manoeuvre;
    Some(SwdMeter::new(
        amplitude,
        left,
        m.at_s,
        m.frequency_hz,
        m.dwell_s,
        plan.a_deg,
    ))
}

/// The steering-wheel angle of the run's state, deg: the road wheels' angle times the ratio.
pub fn handwheel_deg(model: &VehicleModel, run: &Run) -> f64 {
    (run.s[ix::DELTA] * model.body.car.steering_ratio).to_degrees()
}

/// One run of the series, to its measures.
pub fn run_one(model: &VehicleModel, amplitude: f64, left: bool) -> Option<SwdRun> {
    let mut m = meter(model, amplitude, left)?;
    let mut run = Run::new(model, amplitude, Some(left));
    while !run.finished() {
        run.step(&model.body);
        m.feed(
            run.t,
            handwheel_deg(model, &run),
            run.s[ix::R],
            run.s[ix::Y],
        );
    }
    Some(m.result(status(&run.outcome)))
}
