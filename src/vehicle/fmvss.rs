//! FMVSS 126's measures of a sine with dwell (S5.2, S7.9, S7.11, as REFERENCES §6 gives them
//! from NHTSA's papers): the first peak yaw rate after the steering changes sign, the yaw rate
//! 1.0 s and 1.75 s after the completion of steer as ratios of it (lateral stability: at most 35
//! % and 20 %), and the lateral displacement of the centre of gravity 1.07 s after the
//! beginning of steer (responsiveness: at least 1.83 m for runs at 5 A or more); and `A`, the
//! steering-wheel angle of 0.3 g in a slowly increasing steer (S7.6).
//!
//! The simulated yaw rate carries no sensor noise, so the regulation's 6 Hz phaseless
//! Butterworth filter is not applied (it would not move a 0.7 Hz signal measurably), and the
//! displacement is the centre of gravity's own, not a double integral of a_y.

use serde::Serialize;

/// Largest yaw-rate ratio 1.0 s after the completion of steer.
pub const RATIO_1_0S: f64 = 0.35;
/// Largest yaw-rate ratio 1.75 s after the completion of steer.
pub const RATIO_1_75S: f64 = 0.20;
/// Smallest lateral displacement 1.07 s after the beginning of steer, m (GVWR <= 3,500 kg).
pub const DISPLACEMENT_M: f64 = 1.83;
/// From this multiple of `A` on, the displacement is judged.
pub const DISPLACEMENT_FROM_A: f64 = 5.0;
/// The steering-wheel angle that marks the beginning of steer, deg.
pub const BOS_DEG: f64 = 5.0;
/// The lateral acceleration that defines `A`, in g.
pub const A_AT_G: f64 = 0.3;

/// One sine-with-dwell run's measures (null when not reached).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct SwdRun {
    /// Steering-wheel amplitude, deg.
    pub amplitude_deg: f64,
    /// `left` or `right`: the first steer's direction.
    pub direction: &'static str,
    /// The first peak yaw rate after the steering changes sign, rad/s (its magnitude; for a car
    /// that spins out without one, the largest by 1.0 s after the completion of steer).
    pub peak_yaw_rate: Option<f64>,
    /// Yaw rate 1.0 s after the completion of steer over the peak.
    pub yaw_ratio_1_0s: Option<f64>,
    /// Yaw rate 1.75 s after the completion of steer over the peak.
    pub yaw_ratio_1_75s: Option<f64>,
    /// Lateral displacement 1.07 s after the beginning of steer, m, toward the first steer.
    pub lateral_displacement_m: Option<f64>,
    /// True when this run meets S5.2 (stability, and responsiveness where it applies).
    pub pass: Option<bool>,
    /// How the run ended (`completed`, `diverged`, ...).
    pub status: String,
}

/// Reads one run's measures as it goes: fed every step.
#[derive(Clone, Debug)]
pub struct SwdMeter {
    /// The first steer's sign (+1 left).
    sign: f64,
    /// When the steering changes sign, completes, s.
    t_sign: f64,
    t_cos: f64,
    /// Whether the displacement counts (amplitude >= 5 A).
    judge_displacement: bool,
    amplitude: f64,
    t_bos: Option<f64>,
    y_bos: f64,
    prev: Option<(f64, f64, f64, f64)>,
    rising: bool,
    best: f64,
    peak: Option<f64>,
    r_1_0: Option<f64>,
    r_1_75: Option<f64>,
    displacement: Option<f64>,
}

/// The value at `t` on the line through `(t0, v0)` and `(t1, v1)`.
fn at(t: f64, t0: f64, v0: f64, t1: f64, v1: f64) -> f64 {
    if t1 == t0 {
        v1
    } else {
        v0 + (v1 - v0) * (t - t0) / (t1 - t0)
    }
}

impl SwdMeter {
    /// A meter for a run steering `amplitude` deg (`left` first or not) from `at_s`, at `f` Hz
    /// with `dwell` s, where `a_deg` is the car's `A`.
    pub fn new(amplitude: f64, left: bool, at_s: f64, f: f64, dwell: f64, a_deg: f64) -> Self {
        Self {
            sign: if left { 1.0 } else { -1.0 },
            t_sign: at_s + 0.5 / f,
            t_cos: at_s + 1.0 / f + dwell,
            judge_displacement: amplitude >= DISPLACEMENT_FROM_A * a_deg - 1e-9,
            amplitude,
            t_bos: None,
            y_bos: 0.0,
            prev: None,
            rising: false,
            best: 0.0,
            peak: None,
            r_1_0: None,
            r_1_75: None,
            displacement: None,
        }
    }

    /// Completion of steer, s.
    pub fn completion(&self) -> f64 {
        self.t_cos
    }

    /// One step: time, steering-wheel angle (deg), yaw rate (rad/s), lateral position (m).
    pub fn feed(&mut self, t: f64, sw_deg: f64, r: f64, y: f64) {
        if let Some((t0, sw0, r0, y0)) = self.prev {
            if self.t_bos.is_none() && sw_deg.abs() >= BOS_DEG && sw0.abs() < BOS_DEG {
                let tb = at(BOS_DEG, sw0.abs(), t0, sw_deg.abs(), t);
                self.t_bos = Some(tb);
                self.y_bos = at(tb, t0, y0, t, y);
            }
            if let Some(tb) = self.t_bos {
                let target = tb + 1.07;
                if self.displacement.is_none() && t0 < target && t >= target {
                    self.displacement = Some(self.sign * (at(target, t0, y0, t, y) - self.y_bos));
                }
            }
            // The first local peak of the yaw rate in the second steer's direction.
            if t >= self.t_sign && self.peak.is_none() {
                let (s0, s1) = (-self.sign * r0, -self.sign * r);
                if s1 > s0 {
                    self.rising = true;
                    self.best = s1;
                } else if self.rising && s0 > 0.0 {
                    self.peak = Some(self.best);
                }
            }
            // A car that spins out has no local peak: its yaw rate grows on in the second
            // steer's direction. Then the peak is the largest value by the first measure.
            if self.peak.is_none() && t >= self.t_cos + 1.0 && self.rising {
                self.peak = Some(self.best);
            }
            for (offset, slot) in [(1.0, &mut self.r_1_0), (1.75, &mut self.r_1_75)] {
                let target = self.t_cos + offset;
                if slot.is_none() && t0 < target && t >= target {
                    *slot = Some(at(target, t0, r0, t, r));
                }
            }
        }
        self.prev = Some((t, sw_deg, r, y));
    }

    /// The run's measures; `status` names how it ended.
    pub fn result(&self, status: &str) -> SwdRun {
        let ratio = |r: Option<f64>| match (r, self.peak) {
            (Some(r), Some(p)) if p > 0.0 => Some(-self.sign * r / p),
            _ => None,
        };
        let (r1, r2) = (ratio(self.r_1_0), ratio(self.r_1_75));
        let stable = match (r1, r2) {
            (Some(a), Some(b)) => Some(a <= RATIO_1_0S && b <= RATIO_1_75S),
            _ => None,
        };
        let responsive = if self.judge_displacement {
            self.displacement.map(|d| d >= DISPLACEMENT_M)
        } else {
            Some(true)
        };
        // A run that ended (diverged, or the car came to rest after spinning out) before its
        // measures fails.
        let pass = match (stable, responsive, status) {
            (_, _, s) if s != "completed" && s != "running" => Some(false),
            (Some(a), Some(b), _) => Some(a && b),
            (None, _, "completed") => Some(false),
            _ => None,
        };
        SwdRun {
            amplitude_deg: self.amplitude,
            direction: if self.sign > 0.0 { "left" } else { "right" },
            peak_yaw_rate: self.peak,
            yaw_ratio_1_0s: r1,
            yaw_ratio_1_75s: r2,
            lateral_displacement_m: self.displacement,
            pass,
            status: status.into(),
        }
    }
}

/// S7.9's amplitudes for a car whose `A` is `a_deg`: from 1.5 A in steps of 0.5 A, the last the
/// first above 270 deg, capped at 300 deg.
pub fn amplitudes(a_deg: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut k = 1.5;
    while out.len() < 60 {
        let a = k * a_deg;
        if a > 270.0 {
            out.push(a.min(300.0));
            break;
        }
        out.push(a);
        k += 0.5;
    }
    out
}

/// `A` from a slowly increasing steer: the least-squares line of the steering-wheel angle
/// (deg) against the lateral acceleration (g) through the samples between 0.1 g and 0.375 g,
/// read at 0.3 g; None when fewer than two samples fall there, when the car never reached
/// 0.3 g (a road whose friction cannot carry it: the line would be extrapolated along the
/// plateau of a saturated car), or when the line does not rise.
pub fn a_from_ramp(samples: &[(f64, f64)]) -> Option<f64> {
    if !samples.iter().any(|(_, g)| g.abs() >= A_AT_G) {
        return None;
    }
    let pts: Vec<&(f64, f64)> = samples
        .iter()
        .filter(|(_, g)| (0.1..=0.375).contains(&g.abs()))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let (sx, sy) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), (d, g)| (a + g.abs(), b + d.abs()));
    let (mx, my) = (sx / n, sy / n);
    let (sxx, sxy) = pts.iter().fold((0.0, 0.0), |(a, b), (d, g)| {
        (
            a + (g.abs() - mx).powi(2),
            b + (g.abs() - mx) * (d.abs() - my),
        )
    });
    if sxx <= 0.0 {
        return None;
    }
    let slope = sxy / sxx;
    let a = my + slope * (A_AT_G - mx);
    (slope > 0.0 && a > 0.0).then_some(a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_series_runs_from_one_and_a_half_a_to_past_270() {
        let a = amplitudes(20.0);
        assert_eq!(a[0], 30.0);
        assert_eq!(a[1], 40.0);
        assert_eq!(*a.last().unwrap(), 280.0);
        assert!(a[a.len() - 2] <= 270.0);
        assert_eq!(*amplitudes(25.0).last().unwrap(), 275.0);
        assert_eq!(*amplitudes(60.0).last().unwrap(), 300.0);
        assert_eq!(amplitudes(250.0), vec![300.0]);
    }

    #[test]
    fn a_is_read_off_the_regression_line() {
        // delta_sw = 50 a_y (deg per g) + 2: A = 17 deg.
        let s: Vec<(f64, f64)> = (0..100)
            .map(|i| i as f64 * 0.005)
            .map(|g| (50.0 * g + 2.0, g))
            .collect();
        assert!((a_from_ramp(&s).unwrap() - 17.0).abs() < 1e-9);
        assert_eq!(a_from_ramp(&[(1.0, 0.01)]), None);
        // A car that saturates at 0.25 g (snow) has no A, though samples fall in the band.
        let snow: Vec<(f64, f64)> = (0..400)
            .map(|i| (f64::from(i), (0.01 * f64::from(i)).min(0.25)))
            .collect();
        assert_eq!(a_from_ramp(&snow), None);
    }

    #[test]
    fn the_meter_reads_a_made_up_run() {
        // Yaw rate: the second lobe peaks at -0.5 rad/s, then decays.
        let (f, dwell, at_s) = (0.7, 0.5, 1.0);
        let mut m = SwdMeter::new(100.0, true, at_s, f, dwell, 30.0);
        let dt = 1e-3;
        let t_cos = m.completion();
        for k in 0..8000 {
            let t = k as f64 * dt;
            let sw = crate::vehicle::driver::sine_with_dwell(t - at_s, 100.0, f, dwell);
            let r = if t < at_s + 0.5 / f {
                0.3 * libm::sin(2.0 * std::f64::consts::PI * f * (t - at_s)).max(0.0)
            } else if t < t_cos {
                -0.5 * libm::sin(
                    std::f64::consts::PI * (t - at_s - 0.5 / f) / (t_cos - at_s - 0.5 / f),
                )
            } else {
                0.0
            };
            m.feed(t, sw, r, t);
        }
        let run = m.result("completed");
        assert!((run.peak_yaw_rate.unwrap() - 0.5).abs() < 1e-5);
        assert_eq!(run.yaw_ratio_1_0s, Some(0.0));
        assert_eq!(run.pass, Some(true));
        // The beginning of steer is where the steering reaches 5 deg.
        let t_bos = at_s + libm::asin(0.05) / (2.0 * std::f64::consts::PI * f);
        assert!(
            (run.lateral_displacement_m.unwrap() - 1.07).abs() < 1e-6,
            "{t_bos}"
        );
        // At 5 A or more the displacement is judged: 1.07 m is short of 1.83 m.
        let mut judged = SwdMeter::new(100.0, true, at_s, f, dwell, 20.0);
        for k in 0..8000 {
            let t = k as f64 * dt;
            let sw = crate::vehicle::driver::sine_with_dwell(t - at_s, 100.0, f, dwell);
            judged.feed(t, sw, 0.0, t);
        }
        assert_eq!(
            judged
                .result("completed")
                .lateral_displacement_m
                .map(|d| d < DISPLACEMENT_M),
            Some(true)
        );
        let r = judged.result("diverged");
        assert_eq!(r.pass, Some(false));
    }
}
