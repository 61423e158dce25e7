//! The driver: what each manoeuvre does with the steering wheel, the pedal and the speed, and a
//! path-following driver (pure pursuit on a preview point, with a reaction lag) for the lane
//! change and the counter-steering on split friction.

use serde::{Deserialize, Serialize};

use super::body::{ix, State};
use super::iso3888::LaneLayout;
use crate::error::{check, ConfigError};

/// km/h in m/s.
pub const KMH: f64 = 1.0 / 3.6;

/// How the driver steers on split friction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SplitSteering {
    /// The steering wheel is held straight.
    Held,
    /// The path-following driver steers back to the straight line.
    Counter,
}

/// The manoeuvres.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ManoeuvreKind {
    /// A road-wheel step at the steering-rate limit, speed held.
    StepSteer,
    /// FMVSS 126 S7.6: the steering wheel turned at a constant rate, speed held.
    SlowlyIncreasingSteer,
    /// FMVSS 126 S7.9: a sine with a dwell at its second peak, throttle released.
    SineWithDwell,
    /// Full braking on split friction (the sides' surfaces are the road's), no ABS.
    SplitMuBrake,
    /// ISO 3888-2 (severe lane change) with a path-following driver.
    LaneChange,
    /// A steady turn at a held speed, then braking with the steering held.
    BrakeInTurn,
}

/// The manoeuvre (each a preset): its kind and the settings the kinds use; speed in km/h,
/// steering-wheel angles in degrees.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ManoeuvreConfig {
    /// Which manoeuvre.
    pub kind: ManoeuvreKind,
    /// Entry speed, km/h.
    pub speed_kmh: f64,
    /// When the steering (or, braking, the pedal) begins, s.
    pub at_s: f64,
    /// Length of the run (at most, for a stop), s; the sine with dwell's is its own.
    pub t_end: f64,
    /// Step steer: the road-wheel angle of the step, rad.
    pub road_wheel_angle: f64,
    /// Slowly increasing steer: the steering-wheel rate, deg/s.
    pub rate_deg_s: f64,
    /// Sine with dwell: the shown run's steering-wheel amplitude, deg; null: the series'
    /// largest.
    pub amplitude_deg: Option<f64>,
    /// Sine with dwell: `A`, the steering-wheel angle of 0.3 g in a slowly increasing steer,
    /// deg; null: measured on this car by S7.6 at the entry speed.
    pub a_deg: Option<f64>,
    /// Sine with dwell: true to run the whole series of S7.9 (from 1.5 A in steps of 0.5 A, the
    /// last the first above 270 deg, at most 300 deg), both directions, into the FMVSS table.
    pub series: bool,
    /// Sine with dwell: true to steer left first.
    pub left_first: bool,
    /// Sine with dwell: the sine's frequency, Hz.
    pub frequency_hz: f64,
    /// Sine with dwell: the dwell at the second peak, s.
    pub dwell_s: f64,
    /// Sine with dwell: how long the run goes on after the completion of steer, s.
    pub after_s: f64,
    /// Braking: the driver's pedal pressure, bar.
    pub pedal_bar: f64,
    /// Braking: how long the pedal takes to reach it, s.
    pub pedal_ramp_s: f64,
    /// Split-mu braking: held straight, or counter-steering by the path-following driver.
    pub steering: SplitSteering,
    /// Brake in a turn: the steering-wheel angle of the turn, deg (turned in from 0 s).
    pub steering_wheel_deg: f64,
    /// Lane change: true to hold the entry speed (else the throttle is released).
    pub hold_speed: bool,
}

impl Default for ManoeuvreConfig {
    fn default() -> Self {
        Self {
            kind: ManoeuvreKind::StepSteer,
            speed_kmh: 60.0,
            at_s: 0.5,
            t_end: 5.0,
            road_wheel_angle: 0.05,
            rate_deg_s: 13.5,
            amplitude_deg: None,
            a_deg: None,
            series: false,
            left_first: true,
            frequency_hz: 0.7,
            dwell_s: 0.5,
            after_s: 2.0,
            pedal_bar: 150.0,
            pedal_ramp_s: 0.2,
            steering: SplitSteering::Held,
            steering_wheel_deg: 30.0,
            hold_speed: false,
        }
    }
}

/// The path-following driver's settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DriverConfig {
    /// Preview time: the aim point is `v * preview_s` ahead, s.
    pub preview_s: f64,
    /// Reaction lag of the driver's steering, s.
    pub lag_s: f64,
    /// Largest steering-wheel rate of the driver, deg/s.
    pub rate_deg_s: f64,
    /// Yaw-rate feedback: the driver also steers `-k (r - r_path)` at the steering wheel,
    /// `r_path = v kappa_path` (zero on a straight line), s (0: the path alone). A driver
    /// catching a car that yaws on split friction reacts to the yaw before the path moves.
    #[serde(default)]
    pub yaw_gain_s: f64,
}

impl Default for DriverConfig {
    fn default() -> Self {
        Self {
            preview_s: 0.8,
            lag_s: 0.1,
            rate_deg_s: 800.0,
            yaw_gain_s: 0.0,
        }
    }
}

/// What the driver sets for one step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DriverOut {
    /// Steering-wheel angle, rad.
    pub steering_wheel: f64,
    /// Pedal pressure demand, bar.
    pub pedal: f64,
    /// Held speed, m/s, or None to coast.
    pub hold_speed: Option<f64>,
}

/// The intended path of a manoeuvre: its lateral position `y(x)`, m.
#[derive(Clone, Debug, PartialEq)]
pub enum Path {
    /// None: the manoeuvre steers by time alone.
    None,
    /// The straight line `y = 0`.
    Straight,
    /// ISO 3888-2's lanes.
    Lanes(LaneLayout),
}

impl Path {
    /// `y` of the path at `x`, m; None when there is no path.
    pub fn y_at(&self, x: f64) -> Option<f64> {
        match self {
            Path::None => None,
            Path::Straight => Some(0.0),
            Path::Lanes(l) => Some(l.centre_y(x)),
        }
    }
}

/// The sine with dwell's steering-wheel profile, deg, at time `tau` after it begins.
pub fn sine_with_dwell(tau: f64, amplitude: f64, f: f64, dwell: f64) -> f64 {
    let period = 1.0 / f;
    let w = 2.0 * std::f64::consts::PI * f;
    if tau < 0.0 {
        0.0
    } else if tau < 0.75 * period {
        amplitude * libm::sin(w * tau)
    } else if tau < 0.75 * period + dwell {
        -amplitude
    } else if tau < period + dwell {
        amplitude * libm::sin(w * (tau - dwell))
    } else {
        0.0
    }
}

/// The pedal's demand, bar: a ramp from `at` over `ramp` to `p`.
pub fn pedal(t: f64, at: f64, ramp: f64, p: f64) -> f64 {
    if t < at {
        0.0
    } else if ramp <= 0.0 || t >= at + ramp {
        p
    } else {
        p * (t - at) / ramp
    }
}

impl ManoeuvreConfig {
    /// Entry speed, m/s.
    pub fn speed(&self) -> f64 {
        KMH * self.speed_kmh
    }

    /// The manoeuvre's name (its `kind`).
    pub fn kind(&self) -> &'static str {
        match self.kind {
            ManoeuvreKind::StepSteer => "step_steer",
            ManoeuvreKind::SlowlyIncreasingSteer => "slowly_increasing_steer",
            ManoeuvreKind::SineWithDwell => "sine_with_dwell",
            ManoeuvreKind::SplitMuBrake => "split_mu_brake",
            ManoeuvreKind::LaneChange => "lane_change",
            ManoeuvreKind::BrakeInTurn => "brake_in_turn",
        }
    }

    /// Checks every field the kind uses, naming it.
    pub fn validate(&self) -> Result<(), ConfigError> {
        use ManoeuvreKind as K;
        let f = |name: &str| format!("manoeuvre.{name}");
        check::within(&f("speed_kmh"), self.speed_kmh, 5.0, 250.0)?;
        check::within(&f("at_s"), self.at_s, 0.0, 100.0)?;
        check::within(&f("t_end"), self.t_end, 0.1, 600.0)?;
        match self.kind {
            K::StepSteer => {
                check::within(&f("road_wheel_angle"), self.road_wheel_angle, -1.0, 1.0)?;
            }
            K::SlowlyIncreasingSteer => {
                check::within(&f("rate_deg_s"), self.rate_deg_s, 0.1, 1000.0)?;
            }
            K::SineWithDwell => {
                if let Some(a) = self.amplitude_deg {
                    check::within(&f("amplitude_deg"), a, 1.0, 720.0)?;
                }
                if let Some(a) = self.a_deg {
                    check::within(&f("a_deg"), a, 0.5, 300.0)?;
                }
                check::within(&f("frequency_hz"), self.frequency_hz, 0.1, 5.0)?;
                check::within(&f("dwell_s"), self.dwell_s, 0.0, 5.0)?;
                check::within(&f("after_s"), self.after_s, 1.75, 60.0)?;
            }
            K::SplitMuBrake | K::BrakeInTurn => {
                check::within(&f("pedal_bar"), self.pedal_bar, 0.0, 400.0)?;
                check::within(&f("pedal_ramp_s"), self.pedal_ramp_s, 0.0, 10.0)?;
                if self.kind == K::BrakeInTurn {
                    check::within(
                        &f("steering_wheel_deg"),
                        self.steering_wheel_deg,
                        -720.0,
                        720.0,
                    )?;
                }
            }
            K::LaneChange => {}
        }
        Ok(())
    }

    /// How long the run lasts at most, s.
    pub fn duration(&self) -> f64 {
        match self.kind {
            ManoeuvreKind::SineWithDwell => {
                self.at_s + 1.0 / self.frequency_hz + self.dwell_s + self.after_s
            }
            _ => self.t_end,
        }
    }

    /// When the brakes first act (the pedal starts), s; None for a manoeuvre without.
    pub fn brake_start(&self) -> Option<f64> {
        matches!(
            self.kind,
            ManoeuvreKind::SplitMuBrake | ManoeuvreKind::BrakeInTurn
        )
        .then_some(self.at_s)
    }
}

/// The driver of a run: the manoeuvre with its path and its steering lag.
#[derive(Clone, Debug)]
pub struct Driver {
    /// The manoeuvre.
    pub manoeuvre: ManoeuvreConfig,
    /// The sine with dwell's amplitude this run steers, deg.
    pub amplitude_deg: f64,
    /// The path-following settings.
    pub settings: DriverConfig,
    /// The intended path.
    pub path: Path,
    /// Steering ratio and wheelbase, for the path follower.
    pub ratio: f64,
    /// See `ratio`.
    pub wheelbase: f64,
    /// The path follower's steering-wheel angle (lagged), rad.
    lagged: f64,
    /// The path follower's steering-wheel angle (lagged and rate limited), rad.
    held: f64,
}

impl Driver {
    /// A driver for `manoeuvre` steering the sine with dwell at `amplitude_deg`.
    pub fn new(
        manoeuvre: ManoeuvreConfig,
        amplitude_deg: f64,
        settings: DriverConfig,
        path: Path,
        ratio: f64,
        wheelbase: f64,
    ) -> Self {
        Self {
            manoeuvre,
            amplitude_deg,
            settings,
            path,
            ratio,
            wheelbase,
            lagged: 0.0,
            held: 0.0,
        }
    }

    /// Pure pursuit: the steering-wheel angle, rad, that turns toward the path's point `v *
    /// preview` ahead, `delta = atan(2 L y_b / d^2)` times the ratio.
    fn pursue(&self, s: &State) -> f64 {
        let v = s[ix::VX].abs().max(1.0);
        let ahead = v * self.settings.preview_s;
        let (x, y, psi) = (s[ix::X], s[ix::Y], s[ix::PSI]);
        let target_y = self.path.y_at(x + ahead).unwrap_or(y);
        let (dx, dy) = (ahead, target_y - y);
        let (sp, cp) = libm::sincos(psi);
        let (xb, yb) = (dx * cp + dy * sp, -dx * sp + dy * cp);
        let d2 = (xb * xb + yb * yb).max(1e-6);
        libm::atan(2.0 * self.wheelbase * yb / d2) * self.ratio
    }

    /// The yaw rate of a car on the path at its speed, `v kappa(x)`, rad/s (the path's
    /// curvature by central differences over 1 m).
    fn path_yaw_rate(&self, s: &State) -> f64 {
        let x = s[ix::X];
        let (Some(a), Some(b), Some(c)) = (
            self.path.y_at(x - 1.0),
            self.path.y_at(x),
            self.path.y_at(x + 1.0),
        ) else {
            return 0.0;
        };
        let slope = (c - a) / 2.0;
        let curvature = (c - 2.0 * b + a) / (1.0 + slope * slope).powf(1.5);
        s[ix::VX] * curvature
    }

    /// The path follower's lagged, rate-limited steering after a step of `dt`.
    fn follow(&mut self, s: &State, dt: f64) -> f64 {
        let want = self.pursue(s) - self.settings.yaw_gain_s * (s[ix::R] - self.path_yaw_rate(s));
        let lag = self.settings.lag_s;
        self.lagged += if lag > 0.0 {
            (want - self.lagged) * (dt / lag).min(1.0)
        } else {
            want - self.lagged
        };
        let max = self.settings.rate_deg_s.to_radians() * dt;
        self.held += (self.lagged - self.held).clamp(-max, max);
        self.held
    }

    /// The driver's commands at time `t` and state `s`, for a step of `dt`.
    pub fn command(&mut self, t: f64, s: &State, dt: f64) -> DriverOut {
        let m = &self.manoeuvre;
        let v0 = m.speed();
        let before = t < m.at_s;
        match m.kind {
            ManoeuvreKind::StepSteer => DriverOut {
                steering_wheel: if before {
                    0.0
                } else {
                    m.road_wheel_angle * self.ratio
                },
                pedal: 0.0,
                hold_speed: Some(v0),
            },
            ManoeuvreKind::SlowlyIncreasingSteer => DriverOut {
                steering_wheel: (m.rate_deg_s * (t - m.at_s).max(0.0)).to_radians(),
                pedal: 0.0,
                hold_speed: Some(v0),
            },
            ManoeuvreKind::SineWithDwell => {
                let sign = if m.left_first { 1.0 } else { -1.0 };
                let deg =
                    sine_with_dwell(t - m.at_s, self.amplitude_deg, m.frequency_hz, m.dwell_s);
                DriverOut {
                    steering_wheel: sign * deg.to_radians(),
                    pedal: 0.0,
                    // The entry speed is held until the steering begins, then the throttle is
                    // released.
                    hold_speed: before.then_some(v0),
                }
            }
            ManoeuvreKind::SplitMuBrake => {
                let p = pedal(t, m.at_s, m.pedal_ramp_s, m.pedal_bar);
                let counter = m.steering == SplitSteering::Counter;
                DriverOut {
                    steering_wheel: if counter { self.follow(s, dt) } else { 0.0 },
                    pedal: p,
                    hold_speed: before.then_some(v0),
                }
            }
            ManoeuvreKind::LaneChange => {
                let hold = m.hold_speed.then_some(v0);
                DriverOut {
                    steering_wheel: self.follow(s, dt),
                    pedal: 0.0,
                    hold_speed: hold,
                }
            }
            ManoeuvreKind::BrakeInTurn => DriverOut {
                steering_wheel: m.steering_wheel_deg.to_radians(),
                pedal: pedal(t, m.at_s, m.pedal_ramp_s, m.pedal_bar),
                hold_speed: before.then_some(v0),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sine_with_dwell_holds_its_second_peak() {
        let (a, f, dwell) = (100.0, 0.7, 0.5);
        let t = 1.0 / f;
        assert_eq!(sine_with_dwell(-0.1, a, f, dwell), 0.0);
        assert!((sine_with_dwell(0.25 * t, a, f, dwell) - a).abs() < 1e-9);
        assert!((sine_with_dwell(0.75 * t + 0.2, a, f, dwell) + a).abs() < 1e-12);
        // Continuous at the dwell's ends and at the completion of steer.
        for tau in [0.75 * t, 0.75 * t + dwell, t + dwell] {
            let (l, r) = (
                sine_with_dwell(tau - 1e-9, a, f, dwell),
                sine_with_dwell(tau + 1e-9, a, f, dwell),
            );
            assert!((l - r).abs() < 1e-5, "{tau}: {l} {r}");
        }
        assert_eq!(sine_with_dwell(t + dwell + 0.01, a, f, dwell), 0.0);
    }

    #[test]
    fn the_pedal_ramps() {
        assert_eq!(pedal(0.5, 1.0, 0.2, 100.0), 0.0);
        assert!((pedal(1.1, 1.0, 0.2, 100.0) - 50.0).abs() < 1e-9);
        assert_eq!(pedal(2.0, 1.0, 0.2, 100.0), 100.0);
        assert_eq!(pedal(1.0, 1.0, 0.0, 100.0), 100.0);
    }

    #[test]
    fn pure_pursuit_turns_toward_the_path() {
        let m = ManoeuvreConfig {
            kind: ManoeuvreKind::LaneChange,
            speed_kmh: 80.0,
            ..ManoeuvreConfig::default()
        };
        let d = Driver::new(m, 0.0, DriverConfig::default(), Path::Straight, 16.0, 2.6);
        let mut s = [0.0; ix::N];
        s[ix::VX] = 20.0;
        s[ix::Y] = 1.0; // left of the line: steer right
        assert!(d.pursue(&s) < 0.0);
        s[ix::Y] = 0.0;
        assert_eq!(d.pursue(&s), 0.0);
        s[ix::PSI] = 0.1; // heading left: steer right
        assert!(d.pursue(&s) < 0.0);
    }
}
