//! Configuration of a discrete VSS run: one JSON document, every field validated.

use serde::{Deserialize, Serialize};

use super::controller::{VssController, VssLaw};
use super::matrix::{
    ackermann_surface, column, inverse, mat, norm1, rows, vec, zoh_inputs, MAX_N, MAX_ZOH_NORM,
};
use super::plant::LinearPlant;
use super::switching_surface::SwitchingSurface;
use crate::error::{check, ConfigError};

/// A whole run of the discrete VSS lab.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VssConfig {
    /// Sampling period `T`, s.
    pub period: f64,
    /// Number of discrete steps.
    pub steps: usize,
    /// Seed of the random disturbance.
    pub seed: u64,
    /// The plant.
    pub plant: VssPlantConfig,
    /// Initial state `x_0`.
    pub x0: Vec<f64>,
    /// The switching surface.
    pub surface: SurfaceConfig,
    /// The controller.
    pub controller: VssControllerConfig,
    /// The disturbance `d_k` of (1).
    pub disturbance: VssDisturbanceConfig,
    /// The continuous-time counterpart (6)-(7).
    pub continuous: ContinuousConfig,
}

/// `(A, B)`: discrete, or continuous and discretised with a zero-order hold.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VssPlantConfig {
    /// A name for people.
    pub name: String,
    /// `A` (row-major, `n x n`, `n` from 2 to 4).
    pub a: Vec<Vec<f64>>,
    /// `B`: `n` entries for one input, or `n` rows of `m` entries for `m <= n` inputs.
    pub b: VectorOrRows,
    /// True when `(A, B)` is already discrete; false for `(A_c, B_c)` discretised at `T`.
    pub discrete: bool,
}

/// A vector (one input's `B`, one surface's `S`) or a matrix as its rows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(
    untagged,
    expecting = "a list of numbers, or a matrix as a list of rows of numbers"
)]
pub enum VectorOrRows {
    /// One input: `n` entries.
    Vector(Vec<f64>),
    /// The rows of a matrix.
    Rows(Vec<Vec<f64>>),
}

impl From<Vec<f64>> for VectorOrRows {
    fn from(v: Vec<f64>) -> Self {
        VectorOrRows::Vector(v)
    }
}

/// `S` given, or designed from the poles of the sliding motion: by Ackermann's formula for
/// one input, by the regular form for more ([`super::regular_form`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurfaceConfig {
    /// `S`: `n` entries for one input, `m` rows of `n` for `m` inputs; or null to design it
    /// from `sliding_poles`.
    pub s: Option<VectorOrRows>,
    /// The `n - m` poles of the sliding motion, continuous-time (1/s): placed on `(A_c, B_c)`,
    /// or at `z = e^{p T}` on a discrete plant.
    pub sliding_poles: Vec<f64>,
}

/// Which law.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VssKind {
    /// `u_eq` (4).
    Equivalent,
    /// Gao's reaching law.
    Gao,
    /// The continuous design sampled, with `sgn`.
    SampledSign,
    /// The continuous design sampled, with `sat` (boundary layer).
    SampledSat,
}

/// Controller parameters (all kept when the kind changes).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VssControllerConfig {
    /// The law.
    pub kind: VssKind,
    /// Gao's `q`, 1/s.
    pub q: f64,
    /// Gao's `eps`.
    pub eps: f64,
    /// Switching gain `k` of the sampled laws.
    pub k: f64,
    /// Boundary layer `phi` of `sampled_sat`.
    pub boundary: f64,
    /// `|u| <= u_max`, or null.
    pub u_max: Option<f64>,
}

/// Which disturbance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VssDisturbanceKind {
    /// `d_k = 0`.
    None,
    /// `d_k = amplitude v`.
    Constant,
    /// `d_k = amplitude r_k v`, `r_k` uniform in [-1, 1] from the seed.
    Random,
}

/// `d_k` along `B` (matched) or along `direction`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VssDisturbanceConfig {
    /// The kind.
    pub kind: VssDisturbanceKind,
    /// Its size.
    pub amplitude: f64,
    /// True for `v = B` (in the range of `B`); false for `v = direction`.
    pub matched: bool,
    /// `v` when not matched (`n` entries).
    pub direction: Vec<f64>,
}

/// The continuous-time runs: `u_eq(t)` alone, and `u_eq(t) - k sgn(sigma)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContinuousConfig {
    /// Run them (needs a continuous plant).
    pub enabled: bool,
    /// RK4 steps per sampling period.
    pub substeps: usize,
    /// Switching gain `k` of the second run.
    pub k: f64,
}

/// The complete, validated model of a run: everything the simulation reads. Built by
/// [`VssConfig::build`]; the simulation never looks at the configuration again.
#[derive(Clone, Debug)]
pub struct VssModel {
    /// Sampling period `T`, s.
    pub period: f64,
    /// Number of discrete steps.
    pub steps: usize,
    /// Seed of the random disturbance.
    pub seed: u64,
    /// The plant.
    pub plant: LinearPlant,
    /// The controller.
    pub controller: VssController,
    /// `x_0`.
    pub x0: glam::DVec4,
    /// The disturbance's kind.
    pub disturbance_kind: VssDisturbanceKind,
    /// The disturbance direction times its amplitude (zero for none; along `B 1` when
    /// matched).
    pub disturbance: glam::DVec4,
    /// The continuous runs, when on: RK4 steps per period and the switching gain `k`.
    pub continuous: Option<(usize, f64)>,
    /// Why the continuous runs are left out although `continuous.enabled` asks for them (a
    /// singular or ill-conditioned `S B_c`, for which `u_eq(t)` (7) is not defined); the
    /// discrete laws run all the same.
    pub continuous_left_out: Option<String>,
}

/// `S B_c` counts as singular within this of `|S| |B_c|` (largest entries): the continuous
/// `u_eq(t)` (7) divides by it.
pub const SINGULAR_SB: f64 = 1e-9;

/// A run stops as diverged when a state component's magnitude exceeds this (or is not finite).
pub const DIVERGENCE_LIMIT: f64 = 1e100;

/// Trace columns of the discrete run besides the state (`k, t`, `band`, and per input
/// `sigma, u, u_eq, kotta_lo, kotta_hi`), and of the continuous runs besides their two states
/// (`t` and each run's `sigma`), with `m` inputs.
pub fn trace_columns(m: usize) -> [usize; 2] {
    [3 + 5 * m, 1 + 2 * m]
}

/// `B` as a matrix of `n` rows (its columns the inputs) and the number of inputs `m`.
fn input_matrix(
    field: &str,
    b: &VectorOrRows,
    n: usize,
) -> Result<(glam::DMat4, usize), ConfigError> {
    match b {
        VectorOrRows::Vector(v) => {
            check_vector(field, v, n)?;
            Ok((column(vec(v)), 1))
        }
        VectorOrRows::Rows(r) => {
            if r.len() != n {
                return Err(ConfigError::new(
                    field,
                    format!("must have {n} rows (the state dimension), got {}", r.len()),
                ));
            }
            let m = r[0].len();
            if !(1..=n).contains(&m) {
                return Err(ConfigError::new(
                    field,
                    format!("must have 1 to n = {n} columns (one per input), got {m}"),
                ));
            }
            for (i, row) in r.iter().enumerate() {
                if row.len() != m {
                    return Err(ConfigError::new(
                        format!("{field}.{i}"),
                        format!(
                            "must have {m} entries (one per input, as row 0), got {}",
                            row.len()
                        ),
                    ));
                }
                for (j, &x) in row.iter().enumerate() {
                    check::finite(&format!("{field}.{i}.{j}"), x)?;
                }
            }
            Ok((mat(r), m))
        }
    }
}

/// `S` of `m` rows of `n` entries (a vector for one input).
fn surface_matrix(s: &VectorOrRows, n: usize, m: usize) -> Result<SwitchingSurface, ConfigError> {
    let field = "surface.s";
    match s {
        VectorOrRows::Vector(v) if m == 1 => {
            check_vector(field, v, n)?;
            Ok(SwitchingSurface::row(vec(v)))
        }
        VectorOrRows::Vector(_) => Err(ConfigError::new(
            field,
            format!("must have m = {m} rows of n = {n} entries (one per input), got one row"),
        )),
        VectorOrRows::Rows(r) => {
            if r.len() != m {
                return Err(ConfigError::new(
                    field,
                    format!("must have m = {m} rows (one per input), got {}", r.len()),
                ));
            }
            for (i, row) in r.iter().enumerate() {
                check_vector(&format!("{field}.{i}"), row, n)?;
            }
            Ok(SwitchingSurface { s: mat(r), m })
        }
    }
}

/// The largest entry's magnitude of the `rows x cols` block of `a`.
fn largest(a: &glam::DMat4, rows: usize, cols: usize) -> f64 {
    (0..cols)
        .flat_map(|j| (0..rows).map(move |i| a.col(j)[i].abs()))
        .fold(0.0, f64::max)
}

/// `(S B)^-1` when the `m x m` `S B` is regular: `|det(S B)| > tol (|S| |B|)^m` (largest
/// entries).
fn regular_inverse(sb: &glam::DMat4, m: usize, tol: f64, scale: f64) -> Option<glam::DMat4> {
    let mut padded = *sb;
    for i in m..MAX_N {
        padded.col_mut(i)[i] = 1.0;
    }
    let det = padded.determinant();
    if !det.is_finite() || det.abs() <= tol * scale.powi(m as i32) {
        return None;
    }
    inverse(sb, m)
}

/// `S B` for a message: a number for one input, rows for more.
fn shown(sb: &glam::DMat4, m: usize) -> String {
    if m == 1 {
        format!("{}", sb.col(0)[0])
    } else {
        format!("{:?}", rows(sb, m))
    }
}

fn check_vector(field: &str, v: &[f64], n: usize) -> Result<(), ConfigError> {
    if v.len() != n {
        return Err(ConfigError::new(
            field,
            format!(
                "must have {n} entries (the state dimension), got {}",
                v.len()
            ),
        ));
    }
    for (i, &x) in v.iter().enumerate() {
        check::finite(&format!("{field}.{i}"), x)?;
    }
    Ok(())
}

impl VssConfig {
    /// The state dimension `n` from `plant.a`.
    pub fn n(&self) -> usize {
        self.plant.a.len()
    }

    /// Validates every field and builds the complete model of the run.
    pub fn build(&self) -> Result<VssModel, ConfigError> {
        let t = check::positive("period", self.period)?;
        if self.steps == 0 || self.steps > 1_000_000 {
            return Err(ConfigError::new(
                "steps",
                format!("must be in 1..=1000000, got {}", self.steps),
            ));
        }
        let n = self.n();
        if !(2..=MAX_N).contains(&n) || self.plant.a.iter().any(|r| r.len() != n) {
            let shape: Vec<usize> = self.plant.a.iter().map(Vec::len).collect();
            return Err(ConfigError::new(
                "plant.a",
                format!(
                    "must be a square matrix of size 2 to {MAX_N}, got rows of lengths {shape:?}"
                ),
            ));
        }
        for (i, row) in self.plant.a.iter().enumerate() {
            check_vector(&format!("plant.a.{i}"), row, n)?;
        }
        let (bc, m) = input_matrix("plant.b", &self.plant.b, n)?;
        check_vector("x0", &self.x0, n)?;
        for (i, &x) in self.x0.iter().enumerate() {
            check::within(&format!("x0.{i}"), x, -DIVERGENCE_LIMIT, DIVERGENCE_LIMIT)?;
        }
        let ac = mat(&self.plant.a);
        if !self.plant.discrete && norm1(&ac) * t > MAX_ZOH_NORM {
            return Err(ConfigError::new(
                "period",
                format!(
                    "must keep ||A||_1 T within {MAX_ZOH_NORM} so that e^(A T) is finite, got ||A||_1 = {}, T = {t}",
                    norm1(&ac)
                ),
            ));
        }
        check::trace_memory("steps", self.steps as f64 + 1.0, trace_columns(m)[0] + n)?;
        let plant = if self.plant.discrete {
            LinearPlant {
                n,
                m,
                a: ac,
                b: bc,
                continuous: None,
            }
        } else {
            let (a, b) = zoh_inputs(ac, bc, t, n);
            LinearPlant {
                n,
                m,
                a,
                b,
                continuous: Some((ac, bc)),
            }
        };
        let surface = match &self.surface.s {
            Some(s) => surface_matrix(s, n, m)?,
            None => {
                let p = &self.surface.sliding_poles;
                if p.len() != n - m {
                    let what = if m == 1 { "n - 1" } else { "n - m" };
                    return Err(ConfigError::new(
                        "surface.sliding_poles",
                        format!("must list {what} = {} poles, got {}", n - m, p.len()),
                    ));
                }
                for (i, &v) in p.iter().enumerate() {
                    check::finite(&format!("surface.sliding_poles.{i}"), v)?;
                }
                let (a, b, poles) = match plant.continuous {
                    Some((ac, bc)) => (ac, bc, p.clone()),
                    None => (
                        plant.a,
                        plant.b,
                        p.iter().map(|&v| libm::exp(v * t)).collect(),
                    ),
                };
                let placed = |why: &str| {
                    ConfigError::new("surface.sliding_poles", format!("cannot be placed: {why}"))
                };
                if m == 1 {
                    let s = ackermann_surface(a, b.col(0), n, &poles)
                        .ok_or_else(|| placed("(A, B) is not controllable"))?;
                    SwitchingSurface::row(s)
                } else {
                    let s = super::regular_form::regular_form_surface(a, b, n, m, &poles)
                        .map_err(placed)?;
                    SwitchingSurface { s, m }
                }
            }
        };
        let s = surface.s;
        let sb = s * plant.b;
        let scale = |b: &glam::DMat4| largest(&s, m, n) * largest(b, n, m);
        let Some(sb_inv) = regular_inverse(&sb, m, 1e-12, scale(&plant.b)) else {
            return Err(ConfigError::new(
                "surface.s",
                if m == 1 {
                    format!(
                        "must make S B invertible, got S B = {} (S = {:?})",
                        shown(&sb, 1),
                        &s.row(0).to_array()[..n]
                    )
                } else {
                    format!(
                        "must make the m x m S B invertible, got S B = {}",
                        shown(&sb, m)
                    )
                },
            ));
        };
        let c = &self.controller;
        let law = match c.kind {
            VssKind::Equivalent => VssLaw::Equivalent,
            VssKind::Gao => {
                let q = check::positive("controller.q", c.q)?;
                if q * t >= 1.0 {
                    return Err(ConfigError::new(
                        "controller.q",
                        format!("must satisfy 1 - q T > 0 (q < {}), got {q}", 1.0 / t),
                    ));
                }
                VssLaw::Gao {
                    q,
                    eps: check::non_negative("controller.eps", c.eps)?,
                }
            }
            VssKind::SampledSign | VssKind::SampledSat => {
                let Some((_, bc)) = plant.continuous else {
                    return Err(ConfigError::new(
                        "controller.kind",
                        "must be equivalent or gao on a discrete plant: the sampled laws need the continuous (A_c, B_c)",
                    ));
                };
                let sbc = s * bc;
                if regular_inverse(&sbc, m, 1e-12, scale(&bc)).is_none() {
                    return Err(ConfigError::new(
                        "surface.s",
                        format!("must make S B_c invertible, got S B_c = {}", shown(&sbc, m)),
                    ));
                }
                VssLaw::Sampled {
                    k: check::non_negative("controller.k", c.k)?,
                    boundary: match c.kind {
                        VssKind::SampledSat => {
                            Some(check::positive("controller.boundary", c.boundary)?)
                        }
                        _ => None,
                    },
                }
            }
        };
        let u_max = match c.u_max {
            Some(m) => Some(check::positive("controller.u_max", m)?),
            None => None,
        };
        let d = &self.disturbance;
        check::non_negative("disturbance.amplitude", d.amplitude)?;
        // Matched: in the range of B, along B 1 (every input's column at once).
        let direction = if d.matched {
            plant.b * glam::DVec4::from_array(std::array::from_fn(|i| f64::from(u8::from(i < m))))
        } else {
            check_vector("disturbance.direction", &d.direction, n)?;
            vec(&d.direction)
        };
        let disturbance = match d.kind {
            VssDisturbanceKind::None => glam::DVec4::ZERO,
            _ => direction * d.amplitude,
        };
        if self.continuous.enabled {
            if plant.continuous.is_none() {
                return Err(ConfigError::new(
                    "continuous.enabled",
                    "must be false for a discrete plant (no A_c, B_c)",
                ));
            }
            if self.continuous.substeps == 0 || self.continuous.substeps > 10_000 {
                return Err(ConfigError::new(
                    "continuous.substeps",
                    format!("must be in 1..=10000, got {}", self.continuous.substeps),
                ));
            }
            // In f64: the product overflows a 32-bit usize in wasm.
            check::trace_memory(
                "continuous.substeps",
                self.steps as f64 * self.continuous.substeps as f64 + 1.0,
                trace_columns(m)[1] + 2 * n,
            )?;
            check::non_negative("continuous.k", self.continuous.k)?;
        }
        let controller = VssController::new(law, surface, &plant, t, u_max, sb_inv);
        // The continuous companion needs an invertible S B_c of its own; without one it is
        // left out with the reason, and the discrete laws (which need only S B) still run.
        let continuous_left_out = match (self.continuous.enabled, plant.continuous) {
            (true, Some((_, bc))) => {
                let sbc = s * bc;
                regular_inverse(&sbc, m, SINGULAR_SB, scale(&bc))
                    .is_none()
                    .then(|| {
                        if m == 1 {
                            format!(
                                "S B_c = {:e} is singular (|S B_c| <= {SINGULAR_SB:e} |S| |B_c|): the continuous u_eq(t) (7) is not defined",
                                sbc.col(0)[0]
                            )
                        } else {
                            format!(
                                "S B_c = {} is singular (|det| <= {SINGULAR_SB:e} (|S| |B_c|)^m): the continuous u_eq(t) (7) is not defined",
                                shown(&sbc, m)
                            )
                        }
                    })
            }
            _ => None,
        };
        Ok(VssModel {
            period: t,
            steps: self.steps,
            seed: self.seed,
            plant,
            controller,
            x0: vec(&self.x0),
            disturbance_kind: d.kind,
            disturbance,
            continuous: (self.continuous.enabled && continuous_left_out.is_none())
                .then_some((self.continuous.substeps, self.continuous.k)),
            continuous_left_out,
        })
    }
}
