//! The ABS model's right-hand side: the vehicle, the wheels under their brake torques, the
//! brake hydraulics and the tire's slip dynamics, under the delayed commands.

use super::slip;
use crate::abs::balance::Balance;
use crate::abs::brake::{self, BrakeParams, Command};
use crate::abs::road::Road;
use crate::abs::vehicle::Vehicle;

/// State layout: `[x, v]`, then per wheel unit `[omega, P, q, lambda_t]`.
pub(super) const GLOBAL: usize = 2;
pub(super) const PER_WHEEL: usize = 4;

/// What the right-hand side needs besides the state.
#[derive(Clone, Debug)]
pub(super) struct Model {
    pub(super) vehicle: Vehicle,
    /// The vehicle's balance with its constants worked out.
    pub(super) balance: Balance,
    pub(super) road: Road,
    pub(super) brake: BrakeParams,
    /// Brake torque per bar of each unit (wheels per unit included), N m/bar.
    pub(super) gain: [f64; 2],
    /// Inertia of each unit, kg m^2.
    pub(super) inertia: f64,
    pub(super) relaxation: f64,
    pub(super) omega_max: f64,
    pub(super) wheels: usize,
}

/// One evaluation of the model.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Eval {
    pub(super) decel: f64,
    pub(super) slip: [f64; 2],
    pub(super) mu: [f64; 2],
    pub(super) omega_dot: [f64; 2],
    pub(super) segment: usize,
}

/// A wheel unit's limits as the error-controlled integration holds them over a step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct WheelMode {
    /// The wheel is locked (`omega = 0`).
    pub(super) locked: bool,
    /// The pressure is at zero, or at its ceiling.
    pub(super) floor: bool,
    pub(super) ceiling: bool,
}

impl Model {
    #[allow(clippy::needless_range_loop)] // wheel index into state, commands and results
    /// Writes `y'` under the delayed commands `applied`, pressures capped at `upper`.
    pub(super) fn eval(&self, y: &[f64], dy: &mut [f64], applied: &[Command], upper: f64) -> Eval {
        self.eval_modes(y, dy, applied, upper, None)
    }

    /// [`Self::eval`], with each wheel's limits as modes held over a step (`modes`, for the
    /// error-controlled integration): a rolling wheel follows `J omega' = F R - T_b` even past
    /// zero inside a step (the step that crosses zero is cut there, and the wheel locks), and a
    /// locked one has `omega' = max(0, (F R - T_b) / J)`; a pressure at its floor or ceiling
    /// may only leave it. So no right-hand side jumps inside a step. Without modes, a wheel at
    /// `omega <= 0` decelerating and a pressure at a limit pushing past it are held, as the
    /// fixed step clamps them.
    pub(super) fn eval_modes(
        &self,
        y: &[f64],
        dy: &mut [f64],
        applied: &[Command],
        upper: f64,
        modes: Option<&[WheelMode]>,
    ) -> Eval {
        // The wheel count as a constant, so that the loops over the units unroll.
        if self.wheels == 1 {
            self.eval_units::<1>(y, dy, applied, upper, modes)
        } else {
            self.eval_units::<2>(y, dy, applied, upper, modes)
        }
    }

    /// [`Self::eval_modes`] for `W` wheel units (`W == self.wheels`).
    #[inline(always)]
    pub(super) fn eval_units<const W: usize>(
        &self,
        y: &[f64],
        dy: &mut [f64],
        applied: &[Command],
        upper: f64,
        modes: Option<&[WheelMode]>,
    ) -> Eval {
        let (y, dy) = (
            &y[..GLOBAL + PER_WHEEL * W],
            &mut dy[..GLOBAL + PER_WHEEL * W],
        );
        let applied = &applied[..W];
        let (x, v) = (y[0], y[1].max(0.0));
        let segment = self.road.index_at(x);
        let table = &self.road.segments()[segment].table;
        let r = self.vehicle.wheel_radius;
        let mut e = Eval {
            segment,
            ..Eval::default()
        };
        for w in 0..W {
            let s = &y[GLOBAL + PER_WHEEL * w..];
            e.slip[w] = slip(v, s[0], r);
            let used = if self.relaxation > 0.0 {
                s[3]
            } else {
                e.slip[w]
            };
            e.mu[w] = table.mu(used);
        }
        let forces = self.balance.forces(e.mu, v);
        e.decel = forces.decel;
        dy[0] = v;
        dy[1] = -forces.decel;
        for w in 0..W {
            let base = GLOBAL + PER_WHEEL * w;
            let (omega, p, q, lt) = (y[base], y[base + 1], y[base + 2], y[base + 3]);
            // J omega' = F R - T_b; a locked wheel stays locked, and no wheel exceeds omega_max.
            let mut wd = (forces.tire[w] * r - self.gain[w] * p.max(0.0)) / self.inertia;
            match modes {
                None if omega <= 0.0 && wd < 0.0 => wd = 0.0,
                Some(m) if m[w].locked => wd = wd.max(0.0),
                _ => {}
            }
            if omega >= self.omega_max && wd > 0.0 {
                wd = 0.0;
            }
            e.omega_dot[w] = wd;
            let [dp, dq] = match modes {
                None => brake::derivative(&self.brake, applied[w], p, q, upper),
                Some(m) => {
                    let [dp, dq] = brake::derivative_free(&self.brake, applied[w], p, q, upper);
                    let dp = if m[w].floor { dp.max(0.0) } else { dp };
                    [if m[w].ceiling { dp.min(0.0) } else { dp }, dq]
                }
            };
            dy[base] = wd;
            dy[base + 1] = dp;
            dy[base + 2] = dq;
            dy[base + 3] = if self.relaxation > 0.0 {
                v / self.relaxation * (e.slip[w] - lt)
            } else {
                0.0
            };
        }
        e
    }
}
