//! The summary of a discrete VSS run: its metrics, and the numbers that are vectors or
//! matrices with more than one input.

use glam::DVec4;
use serde::Serialize;

use crate::outcome::Outcome;

/// A number, a vector or a matrix by rows: what is a number with one input is a vector (or a
/// matrix) with more.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Numbers {
    /// One number.
    Scalar(f64),
    /// A vector.
    Vector(Vec<f64>),
    /// A matrix, by rows.
    Rows(Vec<Vec<f64>>),
}

impl Numbers {
    /// The number, when it is one.
    pub fn scalar(&self) -> Option<f64> {
        match self {
            Numbers::Scalar(v) => Some(*v),
            _ => None,
        }
    }

    /// The vector, when it is one.
    pub fn vector(&self) -> Option<&[f64]> {
        match self {
            Numbers::Vector(v) => Some(v),
            _ => None,
        }
    }

    /// The rows, when it is a matrix.
    pub fn rows(&self) -> Option<&[Vec<f64>]> {
        match self {
            Numbers::Rows(r) => Some(r),
            _ => None,
        }
    }

    /// `sigma`: a number with one input, a vector of `m` with more.
    pub(crate) fn of(v: DVec4, m: usize) -> Self {
        if m == 1 {
            Numbers::Scalar(v[0])
        } else {
            Numbers::Vector(v.to_array()[..m].to_vec())
        }
    }
}

/// Summary metrics of a run. With `m > 1` inputs each criterion on `sigma` holds for every
/// component: a step counts once the last component has met it, and a size is the largest
/// component's (`|sigma|` is then `max_i |sigma_i|`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct VssSummary {
    /// How the run ended (or `running`).
    pub outcome: Outcome,
    /// Inputs `m` (the columns of `B`, the rows of `S`).
    pub inputs: usize,
    /// `sigma_0`: a number with one input, `m` numbers with more.
    pub sigma0: Numbers,
    /// First `k` by which every component of `sigma` has been inside the band (Gao's, or the
    /// boundary layer of the saturation law), zero to round-off (1e-12 `|sigma_0|`), or of the
    /// other sign than at `k = 0`; null if never.
    pub reaching_step: Option<usize>,
    /// First `k >= 1` by which every component has had `sigma_k,i sigma_0,i <= 0`; null if
    /// never.
    pub first_crossing_step: Option<usize>,
    /// Largest `|sigma_k|` over `k > k_r`, the steps after the reaching step `k_r` (the final
    /// state's `sigma_N` included); null before reaching.
    pub band_halfwidth_measured: Option<f64>,
    /// Gao's `eps T / (1 - qT)`, for that law.
    pub band_halfwidth_predicted: Option<f64>,
    /// Half the zig-zag of `u` after reaching: the largest `|u_k - 2 u_{k-1} + u_{k-2}| / 4`
    /// over `k > k_r + 2` (so that `u_{k-2}` is past the reaching step too; a period-2
    /// oscillation of amplitude `a` gives `a`, a smooth `u` gives `O(T^2)`); null before.
    pub u_chatter_amplitude: Option<f64>,
    /// Largest `|u_k|` (of any input) over every step `k = 0 .. N - 1`.
    pub max_abs_u: f64,
    /// `sigma` at the last step.
    pub sigma_final: Numbers,
    /// How the continuous companion (6)-(7) ran: `completed`, `diverged` (the discrete laws
    /// go on), `running`; null when it is not run (off, or left out: see
    /// `continuous_left_out`).
    pub continuous_outcome: Option<Outcome>,
    /// Why the continuous companion was left out although asked for (a singular `S B_c`);
    /// null otherwise.
    pub continuous_left_out: Option<String>,
    /// Continuous `u_eq(t)` alone: the largest `|sigma(t) - sigma(0)|` over its whole run (up
    /// to its divergence, if it diverged); null when not run.
    pub sigma_drift: Option<f64>,
    /// Continuous `u_eq(t) - (S B_c)^-1 k sgn(sigma)`: the first time by which every
    /// component of `sigma` has reached zero (crossed it, or come within `2 k h` of it, the
    /// resolution of RK4 on a relay with step `h`); null when not run or never.
    pub reaching_time_s: Option<f64>,
    /// The surface `S` in use: `n` numbers with one input, `m` rows of `n` with more.
    pub surface: Numbers,
    /// `S B` of the discrete plant: a number, or the `m x m` matrix.
    pub sb: Numbers,
    /// The discrete `A` and `B` in use.
    pub a_discrete: Vec<Vec<f64>>,
    /// The discrete `B`: `n` numbers, or `n` rows of `m`.
    pub b_discrete: Numbers,
    /// Steps taken.
    pub steps: usize,
}
