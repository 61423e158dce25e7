//! The low-speed pressure hold: below a set vehicle speed the slip law hands over to a held
//! pressure, a fraction of the pressure it kept on average above that speed.
//!
//! Why: the slip rate of the wheel balance, `lambda' = ((1 - lambda) v' - R omega') / v`,
//! grows as `1 / v`. With the transport delay `T_d` and tone wheels the law falls behind it
//! at low speed. The tone wheel's edges come every `2 pi R / (N v)` seconds, 10 ms at 4 m/s
//! with 48 teeth, so a late release can lock the wheel. A locked wheel brakes at the sliding
//! friction `mu(1)` (0.51 against a peak of 0.80 on wet asphalt) and sends no edges to tell
//! the law so.
//!
//! A constant pressure below the balance at the peak instead has a stable equilibrium on the
//! rising side of the mu-slip curve. There the brake torque `K_b P` equals `mu(lambda) N R`,
//! and a slip above it raises the tire torque that spins the wheel back up. So holding
//! `fraction` of the average pressure keeps the wheel rolling at about `fraction` of the
//! peak friction to the cut-out. If the slip reading still passes `release_slip` (the wheel
//! was already past the peak when the hold began, or the road got slipperier), the hold
//! releases to half its pressure until the slip comes back.
//!
//! This is the lab's own low-speed logic, in the spirit of the low-speed modes of production
//! units, not a law of the report: docs/abs-lab.md gives its measured gain and cost.

use super::brake::Command;
use super::controller::Measurement;

/// The averaging time of the pressure the hold learns above its speed, s.
const AVERAGING_TIME: f64 = 0.3;

/// The share of the hold pressure kept while the slip reading is above `release_slip`.
const RELEASE_SHARE: f64 = 0.5;

/// The hold's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoldSettings {
    /// Below this vehicle speed (as the controller sees it) the hold takes over, m/s.
    pub speed: f64,
    /// The held share of the average pressure, in (0, 1].
    pub fraction: f64,
    /// A slip reading above this releases the hold to half its pressure.
    pub release_slip: f64,
}

/// One wheel unit's hold.
#[derive(Clone, Debug)]
pub struct LowSpeedHold {
    settings: HoldSettings,
    /// The average pressure reading above the hold speed, bar (None before the first sample).
    average: Option<f64>,
    /// When the hold took over, s.
    since: Option<f64>,
}

impl LowSpeedHold {
    /// A hold that has seen no pressure yet.
    pub fn new(settings: HoldSettings) -> Self {
        Self {
            settings,
            average: None,
            since: None,
        }
    }

    /// The command at the sample `m` (its time, period, pressure and slip readings and the
    /// driver's demand), with `v` the vehicle speed the controller sees. `law` is the slip
    /// law's own command, called only above the speed.
    pub fn command(&mut self, m: &Measurement, v: f64, law: impl FnOnce() -> Command) -> Command {
        let (t, period, pressure, slip, driver) = (m.t, m.period, m.pressure, m.slip, m.driver);
        let s = self.settings;
        let average = match self.average {
            // Above the speed: the average `P_bar += (period / T_a) (P - P_bar)`.
            Some(a) if v >= s.speed => a + (period / AVERAGING_TIME).min(1.0) * (pressure - a),
            Some(a) => a,
            None => pressure,
        };
        self.average = Some(average);
        if v >= s.speed {
            return law();
        }
        self.since.get_or_insert(t);
        let share = if slip > s.release_slip {
            RELEASE_SHARE
        } else {
            1.0
        };
        Command::Pressure((share * s.fraction * average).min(driver).max(0.0))
    }

    /// When the hold took over, s (None: not yet).
    pub fn since(&self) -> Option<f64> {
        self.since
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hold() -> LowSpeedHold {
        LowSpeedHold::new(HoldSettings {
            speed: 5.0,
            fraction: 0.9,
            release_slip: 0.3,
        })
    }

    /// A sample at `t` (period 1 ms) with `pressure` and `slip` read and `driver` asked.
    fn at(t: f64, pressure: f64, slip: f64, driver: f64) -> Measurement {
        Measurement {
            t,
            pressure,
            slip,
            driver,
            period: 1e-3,
            ..Measurement::default()
        }
    }

    fn pressure(c: Command) -> f64 {
        match c {
            Command::Pressure(p) => p,
            Command::Rate(_) => panic!("a rate"),
        }
    }

    #[test]
    fn above_the_speed_the_law_commands_and_the_average_follows_the_reading() {
        let mut h = hold();
        for k in 0..3000 {
            let c = h.command(&at(k as f64 * 1e-3, 40.0, 0.1, 150.0), 20.0, || {
                Command::Rate(7.0)
            });
            assert_eq!(c, Command::Rate(7.0));
        }
        assert_eq!(h.since(), None);
        // Ten averaging times at 40 bar from a start at 40: still 40.
        let c = h.command(&at(3.0, 60.0, 0.1, 150.0), 4.0, || unreachable!());
        assert!((pressure(c) - 0.9 * 40.0).abs() < 1e-9);
        assert_eq!(h.since(), Some(3.0));
    }

    #[test]
    fn the_average_has_the_stated_time_constant() {
        let mut h = hold();
        h.command(&at(0.0, 0.0, 0.1, 150.0), 20.0, || Command::Rate(0.0));
        for k in 1..=300 {
            h.command(&at(k as f64 * 1e-3, 50.0, 0.1, 150.0), 20.0, || {
                Command::Rate(0.0)
            });
        }
        // One averaging time of a step from 0 to 50 bar: 50 (1 - (1 - 1/300)^300) = 31.6.
        let p = pressure(h.command(&at(0.4, 0.0, 0.1, 150.0), 1.0, || unreachable!()));
        let expected = 0.9 * 50.0 * (1.0 - (1.0f64 - 1.0 / 300.0).powi(300));
        assert!((p - expected).abs() < 1e-9, "{p} against {expected}");
    }

    #[test]
    fn a_slip_past_the_release_halves_the_hold_and_the_driver_caps_it() {
        let mut h = hold();
        h.command(&at(0.0, 40.0, 0.1, 150.0), 20.0, || Command::Rate(0.0));
        let low = |slip, driver| hold_at(&mut h.clone(), slip, driver);
        assert!((low(0.5, 150.0) - 0.5 * 36.0).abs() < 1e-9);
        assert!((low(0.2, 150.0) - 36.0).abs() < 1e-9);
        assert_eq!(low(0.2, 20.0), 20.0);
    }

    fn hold_at(h: &mut LowSpeedHold, slip: f64, driver: f64) -> f64 {
        pressure(h.command(&at(1.0, 80.0, slip, driver), 3.0, || unreachable!()))
    }
}
