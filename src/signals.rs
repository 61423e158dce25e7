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
}

#[cfg(test)]
mod tests {
    use super::*;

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
