//! Fixed-step classical Runge-Kutta (RK4) integration with preallocated stage buffers.
//!
//! [`Rk4`] is the dense scheme; [`SparseTailRk4`] is the same scheme for a state whose tail
//! (the adaptation parameters) has a derivative that is zero outside a few entries per step.
//! [`DormandPrince`] is the error-controlled 5(4) pair with dense output (issue 14), and
//! [`rosenbrock::Ros34pw2`] the linearly implicit, error-controlled Rosenbrock-W method for
//! a loop with a stiff mode (issue 27).

pub mod choice;
pub mod dormand_prince;
pub mod error_norm;
pub mod rosenbrock;
mod sparse_tail;

pub use choice::{IntegratorConfig, Method};
pub use dormand_prince::{DormandPrince, Tolerances};
pub use error_norm::{ErrorNorm, Rms};
pub use sparse_tail::{SparseTailRk4, StageHead, StageTail, Touched};

/// Classical fourth-order Runge-Kutta for `y' = f(t, y)` on a state of fixed length.
///
/// `y_{k+1} = y_k + dt/6 (k1 + 2 k2 + 2 k3 + k4)`. The stage buffers are allocated once, in
/// [`Rk4::new`]; [`Rk4::step`] allocates nothing.
#[derive(Clone, Debug)]
pub struct Rk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    tmp: Vec<f64>,
}

impl Rk4 {
    /// Buffers for a state of `len` components.
    pub fn new(len: usize) -> Self {
        Self {
            k1: vec![0.0; len],
            k2: vec![0.0; len],
            k3: vec![0.0; len],
            k4: vec![0.0; len],
            tmp: vec![0.0; len],
        }
    }

    /// Advances `y` from `t` to `t + dt`. `f(stage, t, y, dy)` writes the derivative at stage
    /// `0..4` (stage 0 is evaluated at the start of the step, on `y` itself).
    pub fn step<F>(&mut self, t: f64, dt: f64, y: &mut [f64], mut f: F)
    where
        F: FnMut(usize, f64, &[f64], &mut [f64]),
    {
        let half = 0.5 * dt;
        f(0, t, y, &mut self.k1);
        for ((o, &yi), &k) in self.tmp.iter_mut().zip(y.iter()).zip(&self.k1) {
            *o = yi + half * k;
        }
        f(1, t + half, &self.tmp, &mut self.k2);
        for ((o, &yi), &k) in self.tmp.iter_mut().zip(y.iter()).zip(&self.k2) {
            *o = yi + half * k;
        }
        f(2, t + half, &self.tmp, &mut self.k3);
        for ((o, &yi), &k) in self.tmp.iter_mut().zip(y.iter()).zip(&self.k3) {
            *o = yi + dt * k;
        }
        f(3, t + dt, &self.tmp, &mut self.k4);
        let sixth = dt / 6.0;
        let stages = self
            .k1
            .iter()
            .zip(&self.k2)
            .zip(self.k3.iter().zip(&self.k4));
        for (yi, ((&k1, &k2), (&k3, &k4))) in y.iter_mut().zip(stages) {
            *yi += sixth * (k1 + 2.0 * (k2 + k3) + k4);
        }
    }

    /// [`Self::step`] on a state of `N` components, a number known when compiling, so that
    /// the loops over the components unroll: the same sums in the same order, so the same
    /// bits (a randomized test holds the two to it). Buffers of another length than `N` take
    /// [`Self::step`].
    #[inline]
    pub fn step_fixed<const N: usize, F>(&mut self, t: f64, dt: f64, y: &mut [f64; N], mut f: F)
    where
        F: FnMut(usize, f64, &[f64], &mut [f64]),
    {
        let Self {
            k1,
            k2,
            k3,
            k4,
            tmp,
        } = self;
        fn fixed<const N: usize>(v: &mut [f64]) -> Option<&mut [f64; N]> {
            v.try_into().ok()
        }
        let (Some(k1), Some(k2), Some(k3), Some(k4), Some(tmp)) = (
            fixed::<N>(k1),
            fixed::<N>(k2),
            fixed::<N>(k3),
            fixed::<N>(k4),
            fixed::<N>(tmp),
        ) else {
            return self.step(t, dt, y, f);
        };
        let half = 0.5 * dt;
        f(0, t, y, k1);
        for i in 0..N {
            tmp[i] = y[i] + half * k1[i];
        }
        f(1, t + half, tmp, k2);
        for i in 0..N {
            tmp[i] = y[i] + half * k2[i];
        }
        f(2, t + half, tmp, k3);
        for i in 0..N {
            tmp[i] = y[i] + dt * k3[i];
        }
        f(3, t + dt, tmp, k4);
        let sixth = dt / 6.0;
        for i in 0..N {
            y[i] += sixth * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponential_decay_is_fourth_order() {
        // y' = -y, y(0) = 1: global error of RK4 scales as dt^4.
        let err = |dt: f64| {
            let mut rk = Rk4::new(1);
            let mut y = [1.0];
            let n = (1.0 / dt).round() as usize;
            for k in 0..n {
                rk.step(k as f64 * dt, dt, &mut y, |_, _, y, dy| dy[0] = -y[0]);
            }
            (y[0] - (-1.0f64).exp()).abs()
        };
        let (e1, e2) = (err(0.1), err(0.05));
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.2, "observed order {order}");
    }

    #[test]
    fn harmonic_oscillator_keeps_energy() {
        let mut rk = Rk4::new(2);
        let mut y = [1.0, 0.0];
        let dt = 1e-3;
        for k in 0..10_000 {
            rk.step(k as f64 * dt, dt, &mut y, |_, _, y, dy| {
                dy[0] = y[1];
                dy[1] = -y[0];
            });
        }
        let energy = y[0] * y[0] + y[1] * y[1];
        assert!((energy - 1.0).abs() < 1e-10);
        assert!((y[0] - 10.0f64.cos()).abs() < 1e-9);
    }

    #[test]
    fn the_fixed_length_step_is_the_step_to_the_bit() {
        use proptest::prelude::*;
        use proptest::test_runner::{Config, TestRunner};
        // A random nonlinear right-hand side on 6 components, 20 steps.
        let case = (
            prop::collection::vec(-50.0f64..50.0, 36),
            prop::collection::vec(-10.0f64..10.0, 6),
            1e-6f64..0.1,
        );
        let mut runner = TestRunner::new(Config::with_cases(200));
        runner
            .run(&case, |(a, y0, dt)| {
                let f = |_: usize, t: f64, y: &[f64], dy: &mut [f64]| {
                    for i in 0..6 {
                        let row: f64 = (0..6).map(|j| a[6 * i + j] * y[j]).sum();
                        dy[i] = row.sin() * (1.0 + t) - 0.1 * y[i] * y[i].abs();
                    }
                };
                let (mut plain, mut fixed) = (Rk4::new(6), Rk4::new(6));
                let (mut y, mut z) = ([0.0; 6], [0.0; 6]);
                y.copy_from_slice(&y0);
                z.copy_from_slice(&y0);
                for k in 0..20 {
                    let t = k as f64 * dt;
                    plain.step(t, dt, &mut y, f);
                    fixed.step_fixed(t, dt, &mut z, f);
                }
                prop_assert_eq!(y.map(f64::to_bits), z.map(f64::to_bits));
                Ok(())
            })
            .unwrap();
    }

    #[test]
    fn stage_times_are_classical() {
        let mut rk = Rk4::new(1);
        let mut seen = Vec::new();
        let mut y = [0.0];
        rk.step(1.0, 0.5, &mut y, |s, t, _, dy| {
            seen.push((s, t));
            dy[0] = 1.0;
        });
        assert_eq!(seen, vec![(0, 1.0), (1, 1.25), (2, 1.25), (3, 1.5)]);
        assert!((y[0] - 0.5).abs() < 1e-15);
    }
}
