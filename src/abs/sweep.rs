//! Stopping distance against transport delay: the report's finding that the delay "severely
//! impacts" the controllers, computed on demand for the page and the CLI.

use super::config::AbsConfig;
use super::simulation::AbsSim;
use crate::error::{check, ConfigError};

/// The stopping distance of `config` with each brake delay of `delays` (s); NaN where the
/// car did not stop by `t_max`.
///
/// The work cap of one call: `delays.len() * t_max / dt` must be at most
/// [`check::MAX_STEPS`] integration steps, or the call is refused before it starts.
pub fn delay_sweep(config: &AbsConfig, delays: &[f64]) -> Result<Vec<f64>, ConfigError> {
    let steps = delays.len() as f64 * (config.t_max / config.dt);
    let fits = format!(
        "{} delays fit at t_max = {} s",
        (check::MAX_STEPS / (config.t_max / config.dt)).floor(),
        crate::error::num(config.t_max)
    );
    check::step_count("delays", steps, "delays x t_max/dt", &fits)?;
    delays
        .iter()
        .map(|&d| {
            let mut c = config.clone();
            c.brake.delay = d;
            let mut sim = AbsSim::new(&c)?;
            sim.run();
            let s = sim.summary();
            Ok(s.stopping_distance_m.unwrap_or(f64::NAN))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::abs::config::AbsKind;
    use crate::abs::presets::base;

    #[test]
    fn distance_grows_with_the_delay_and_bad_delays_are_named() {
        let c = base("asphalt_dry", AbsKind::SlidingMode);
        let d = delay_sweep(&c, &[0.0, 0.025, 0.05]).unwrap();
        assert!(d[0] < d[1] && d[1] < d[2], "{d:?}");
        let e = delay_sweep(&c, &[0.0, -0.01]).unwrap_err();
        assert_eq!(e.field, "brake.delay");
        let mut never = c.clone();
        never.driver.pressure = 0.0;
        never.t_max = 5000.0;
        let e = delay_sweep(&never, &[0.0, 0.01]).unwrap_err();
        assert_eq!(
            e.field, "delays",
            "the work cap refuses the call before it starts"
        );
    }
}
