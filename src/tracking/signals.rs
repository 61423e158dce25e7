//! Input signals of a run: piecewise-constant levels (random from a seed, or a given list),
//! steps and sines. Used for the reference input `w(t)` and the disturbance `eta(t)`.

use crate::rng::uniform_pm1;

/// A scalar signal of time.
#[derive(Clone, Debug, PartialEq)]
pub enum Signal {
    /// Always zero.
    Zero,
    /// A new level every `period` seconds. Level `k` holds on `[k period, (k+1) period)`; it is
    /// `levels[k mod len]` when `levels` is not empty, otherwise uniform in
    /// `[-amplitude, amplitude]` from (`seed`, `stream`).
    Levels {
        /// Hold time of each level, s.
        period: f64,
        /// Half range of the random levels.
        amplitude: f64,
        /// Given levels, repeated when they run out; empty for random levels.
        levels: Vec<f64>,
        /// Seed of the random levels.
        seed: u64,
        /// Random stream, so that two signals under one seed differ.
        stream: u64,
    },
    /// `amplitude` from `at` seconds on, zero before.
    Step {
        /// Height of the step.
        amplitude: f64,
        /// Time of the step, s.
        at: f64,
    },
    /// `amplitude sin(omega t)`.
    Sine {
        /// Peak value.
        amplitude: f64,
        /// Angular frequency, rad/s.
        omega: f64,
    },
}

impl Signal {
    /// True when the signal is constant between switching instants.
    pub fn is_piecewise_constant(&self) -> bool {
        !matches!(self, Signal::Sine { .. })
    }

    /// The value at `t`.
    #[inline]
    pub fn value(&self, t: f64) -> f64 {
        match self {
            Signal::Zero => 0.0,
            Signal::Levels {
                period,
                amplitude,
                levels,
                seed,
                stream,
            } => {
                // Truncation is floor for t >= 0, and saturates to level 0 before t = 0.
                let k = (t / period) as u64;
                if levels.is_empty() {
                    amplitude * uniform_pm1(*seed, *stream, k)
                } else {
                    levels[(k % levels.len() as u64) as usize]
                }
            }
            Signal::Step { amplitude, at } => {
                if t >= *at {
                    *amplitude
                } else {
                    0.0
                }
            }
            Signal::Sine { amplitude, omega } => amplitude * libm::sin(omega * t),
        }
    }

    /// A time up to which the value stays what it is at `t` (on `[t, until)`); infinite when
    /// it never changes again, `t` itself for a signal that is not piecewise constant.
    pub fn level_end(&self, t: f64) -> f64 {
        match self {
            Signal::Zero => f64::INFINITY,
            Signal::Levels { period, .. } => {
                // Level k ends at (k + 1) period; stop a little short of it so that rounding
                // in `t / period` can never put a time before `until` in the next level.
                let k = (t / period).max(0.0).floor();
                ((k + 1.0) * period * (1.0 - 1e-12)).max(t)
            }
            Signal::Step { at, .. } if t < *at => *at,
            Signal::Step { .. } => f64::INFINITY,
            Signal::Sine { .. } => t,
        }
    }
}

/// The value of a piecewise-constant [`Signal`], read again only when its level may have
/// changed: a step then costs a comparison instead of a division and a hash.
#[derive(Clone, Debug)]
pub struct HeldLevel {
    value: f64,
    until: f64,
}

impl Default for HeldLevel {
    fn default() -> Self {
        Self {
            value: 0.0,
            until: f64::NEG_INFINITY,
        }
    }
}

impl HeldLevel {
    /// `signal.value(t)`, for times that do not decrease between calls.
    #[inline(always)]
    pub fn at(&mut self, signal: &Signal, t: f64) -> f64 {
        if t >= self.until {
            self.value = signal.value(t);
            self.until = signal.level_end(t);
        }
        self.value
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn held_level_equals_the_signal() {
        let signals = [
            Signal::Levels {
                period: 0.01,
                amplitude: 100.0,
                levels: vec![],
                seed: 9,
                stream: 2,
            },
            Signal::Levels {
                period: 0.5,
                amplitude: 1.5,
                levels: vec![1.0, -1.0, 0.5],
                seed: 0,
                stream: 0,
            },
            Signal::Step {
                amplitude: 2.0,
                at: 0.3,
            },
            Signal::Zero,
        ];
        for s in &signals {
            // Midpoints of 2e-5 s steps, as the tracking simulation reads them, and exact
            // multiples of 1 ms, which land on the level boundaries.
            let mid = |k: u64| (k as f64 + 0.5) * 2e-5;
            let ms = |k: u64| k as f64 * 1e-3;
            for (times, n) in [(&mid as &dyn Fn(u64) -> f64, 200_000), (&ms, 4_000)] {
                let mut held = HeldLevel::default();
                for k in 0..n {
                    let t = times(k);
                    assert_eq!(held.at(s, t), s.value(t), "{s:?} at {t}");
                }
            }
        }
    }

    #[test]
    fn given_levels_hold_and_repeat() {
        let s = Signal::Levels {
            period: 0.5,
            amplitude: 1.5,
            levels: vec![1.0, -1.0, 0.5],
            seed: 0,
            stream: 0,
        };
        assert_eq!(s.value(0.0), 1.0);
        assert_eq!(s.value(0.49), 1.0);
        assert_eq!(s.value(0.5), -1.0);
        assert_eq!(s.value(1.2), 0.5);
        assert_eq!(s.value(1.5), 1.0);
    }

    #[test]
    fn random_levels_bounded_and_held() {
        let s = Signal::Levels {
            period: 0.5,
            amplitude: 1.5,
            levels: vec![],
            seed: 3,
            stream: 1,
        };
        for k in 0..100 {
            let t = k as f64 * 0.5;
            let v = s.value(t + 0.1);
            assert!(v.abs() <= 1.5);
            assert_eq!(v, s.value(t + 0.4));
        }
    }

    #[test]
    fn step_and_sine() {
        let s = Signal::Step {
            amplitude: 2.0,
            at: 1.0,
        };
        assert_eq!(s.value(0.99), 0.0);
        assert_eq!(s.value(1.0), 2.0);
        let w = Signal::Sine {
            amplitude: 2.0,
            omega: std::f64::consts::PI,
        };
        assert!((w.value(0.5) - 2.0).abs() < 1e-12);
        assert!(!w.is_piecewise_constant());
    }
}
