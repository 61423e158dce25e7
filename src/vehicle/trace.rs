//! The vehicle trace's columns: the body's motion, the driver's inputs and, per wheel (FL, FR,
//! RL, RR), slip, slip angle, forces, normal load and brake pressure; the ESC's reference,
//! sliding variable, moment, Theorem 2's bound and the sideslip it read (zero without ESC).

use super::body::{ix, Outputs, State};
use super::esc::EscOutput;

/// Column names, in order.
pub const COLUMNS: [&str; 42] = [
    "t",
    "x",
    "y",
    "psi",
    "v_x",
    "v_y",
    "r",
    "beta",
    "a_x",
    "a_y",
    "delta",
    "delta_sw",
    "pedal",
    "kappa_fl",
    "kappa_fr",
    "kappa_rl",
    "kappa_rr",
    "alpha_fl",
    "alpha_fr",
    "alpha_rl",
    "alpha_rr",
    "fx_fl",
    "fx_fr",
    "fx_rl",
    "fx_rr",
    "fy_fl",
    "fy_fr",
    "fy_rl",
    "fy_rr",
    "fz_fl",
    "fz_fr",
    "fz_rl",
    "fz_rr",
    "p_fl",
    "p_fr",
    "p_rl",
    "p_rr",
    "r_ref",
    "esc_sigma",
    "esc_mz",
    "esc_bound",
    "beta_hat",
];

/// Sideslip `beta = atan(v_y / v_x)`, rad (0 at a standstill).
pub fn sideslip(s: &State) -> f64 {
    if s[ix::VX] == 0.0 && s[ix::VY] == 0.0 {
        0.0
    } else {
        libm::atan2(s[ix::VY], s[ix::VX].abs())
    }
}

/// One row: time, state, the stage's outputs, the steering-wheel angle (rad), the pedal (bar)
/// and the ESC's sample.
pub fn row(
    t: f64,
    s: &State,
    o: &Outputs,
    steering_wheel: f64,
    pedal: f64,
    esc: &EscOutput,
) -> [f64; 42] {
    let mut r = [0.0; 42];
    r[0] = t;
    r[1] = s[ix::X];
    r[2] = s[ix::Y];
    r[3] = s[ix::PSI];
    r[4] = s[ix::VX];
    r[5] = s[ix::VY];
    r[6] = s[ix::R];
    r[7] = sideslip(s);
    r[8] = o.ax;
    r[9] = o.ay;
    r[10] = s[ix::DELTA];
    r[11] = steering_wheel;
    r[12] = pedal;
    r[13..17].copy_from_slice(&o.kappa);
    r[17..21].copy_from_slice(&o.alpha);
    r[21..25].copy_from_slice(&o.fx);
    r[25..29].copy_from_slice(&o.fy);
    r[29..33].copy_from_slice(&o.fz);
    r[33..37].copy_from_slice(&s[ix::P..ix::P + 4]);
    r[37] = esc.r_ref;
    r[38] = esc.sigma;
    r[39] = esc.m_z;
    r[40] = esc.bound.unwrap_or(0.0);
    r[41] = esc.beta;
    r
}
