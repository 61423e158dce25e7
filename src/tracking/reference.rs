//! The desired trajectory `x_d(t)` and its derivatives up to `x_d^(n)`, `n = 2`.

use crate::tracking::signals::Signal;

/// Where `x_d` comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum Reference {
    /// The reference model `wn^2 / (s^2 + 2 zeta wn s + wn^2)` driven by `w(t)`; the report's
    /// is `400 / (s^2 + 40 s + 400)` (`wn = 20`, `zeta = 1`). Its two states are `x_d`, `x_d'`
    /// and `x_d'' = wn^2 (w - x_d) - 2 zeta wn x_d'`.
    Model {
        /// Natural frequency, rad/s.
        wn: f64,
        /// Damping ratio.
        zeta: f64,
        /// Input `w(t)`.
        w: Signal,
    },
    /// `x_d = A sin(omega t)`, exact derivatives; the model states are unused.
    Sine {
        /// Amplitude `A`.
        amplitude: f64,
        /// Angular frequency, rad/s.
        omega: f64,
    },
    /// `x_d = sum_i A_i sin(omega_i t)`: several frequencies, a persistently exciting
    /// reference; exact derivatives.
    Sines(Vec<[f64; 2]>),
}

/// `[x_d, x_d', x_d'']` of a sum of sines, out of line so that the reference model's
/// `desired` stays small enough to inline into the RK4 stage.
#[inline(never)]
fn sines(terms: &[[f64; 2]], t: f64) -> [f64; 3] {
    let mut out = [0.0; 3];
    for &[a, omega] in terms {
        let (s, c) = (libm::sin(omega * t), libm::cos(omega * t));
        out[0] += a * s;
        out[1] += a * omega * c;
        out[2] -= a * omega * omega * s;
    }
    out
}

impl Reference {
    /// The input `w(t)` of the model (zero for a sine).
    #[inline]
    pub fn input(&self, t: f64) -> f64 {
        match self {
            Reference::Model { w, .. } => w.value(t),
            Reference::Sine { .. } | Reference::Sines(_) => 0.0,
        }
    }

    /// `[x_d, x_d', x_d'']` at time `t` from the model state `r = [x_d, x_d']` and input `w`.
    #[inline]
    pub fn desired(&self, t: f64, r: [f64; 2], w: f64) -> [f64; 3] {
        match *self {
            Reference::Model { wn, zeta, .. } => {
                [r[0], r[1], wn * wn * (w - r[0]) - 2.0 * zeta * wn * r[1]]
            }
            Reference::Sine { amplitude, omega } => {
                let (s, c) = (libm::sin(omega * t), libm::cos(omega * t));
                [
                    amplitude * s,
                    amplitude * omega * c,
                    -amplitude * omega * omega * s,
                ]
            }
            Reference::Sines(ref terms) => sines(terms, t),
        }
    }

    /// Time derivative of the model state, given `desired(...)`.
    #[inline]
    pub fn state_derivative(&self, xd: [f64; 3]) -> [f64; 2] {
        match self {
            Reference::Model { .. } => [xd[1], xd[2]],
            Reference::Sine { .. } | Reference::Sines(_) => [0.0, 0.0],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrator::Rk4;

    #[test]
    fn critically_damped_step_response() {
        // Unit step through 400/(s^2+40s+400): x_d(t) = 1 - (1 + 20 t) e^(-20 t).
        let r = Reference::Model {
            wn: 20.0,
            zeta: 1.0,
            w: Signal::Step {
                amplitude: 1.0,
                at: 0.0,
            },
        };
        let mut rk = Rk4::new(2);
        let mut y = [0.0, 0.0];
        let dt = 1e-4;
        for k in 0..2000 {
            let t = k as f64 * dt;
            rk.step(t, dt, &mut y, |_, ts, y, dy| {
                let xd = r.desired(ts, [y[0], y[1]], r.input(t + 0.5 * dt));
                dy.copy_from_slice(&r.state_derivative(xd));
            });
        }
        let t: f64 = 0.2;
        let exact = 1.0 - (1.0 + 20.0 * t) * (-20.0 * t).exp();
        assert!((y[0] - exact).abs() < 1e-10);
    }

    #[test]
    fn jump_of_three_peaks_as_references_say() {
        // docs/references.md: a jump of 3 gives max |x_d'| = 22.07 and max |x_d''| = 1200.
        let r = Reference::Model {
            wn: 20.0,
            zeta: 1.0,
            w: Signal::Step {
                amplitude: 3.0,
                at: 0.0,
            },
        };
        let mut rk = Rk4::new(2);
        let mut y = [0.0, 0.0];
        let dt = 1e-5;
        let (mut vmax, mut amax) = (0.0f64, 0.0f64);
        for k in 0..50_000 {
            let t = k as f64 * dt;
            let xd = r.desired(t, [y[0], y[1]], 3.0);
            vmax = vmax.max(xd[1].abs());
            amax = amax.max(xd[2].abs());
            rk.step(t, dt, &mut y, |_, ts, y, dy| {
                let xd = r.desired(ts, [y[0], y[1]], 3.0);
                dy.copy_from_slice(&r.state_derivative(xd));
            });
        }
        assert!((vmax - 22.07).abs() < 0.01, "{vmax}");
        assert!((amax - 1200.0).abs() < 1e-9, "{amax}");
    }

    #[test]
    fn sine_derivatives() {
        let r = Reference::Sine {
            amplitude: 2.0,
            omega: 3.0,
        };
        let d = r.desired(0.0, [0.0, 0.0], 0.0);
        assert_eq!(d, [0.0, 6.0, -0.0]);
    }
}
