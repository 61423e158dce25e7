//! The tracking lab's plant, reference and disturbance settings, and their builds into the
//! plant (9), the reference x_d and the disturbance eta.

use serde::{Deserialize, Serialize};

use crate::error::{check, ConfigError};
use crate::fuzzy::FuzzyConfig;
use crate::tracking::plant::{ElectricDrive, FuzzyBasis, InvertedPendulum, Plant};
use crate::tracking::reference::Reference;
use crate::tracking::signals::Signal;

/// Which plant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlantKind {
    /// The electric drive (51).
    ElectricDrive,
    /// The inverted pendulum on a cart.
    InvertedPendulum,
    /// `f = theta_true^T xi(x)` on the fuzzy sets, constant `g` (Theorems 1(ii), 2(ii)).
    FuzzyBasis,
}

/// The plant and its initial state. Fields of the other plant kind are kept but unused, so a
/// switch of `kind` loses no setting.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantConfig {
    /// Plant kind.
    pub kind: PlantKind,
    /// Electric drive inertia `J`, kg m^2.
    pub j: f64,
    /// Electric drive torque constant `c_T`, Nm/A.
    pub c_t: f64,
    /// Pendulum cart mass, kg.
    pub cart_mass: f64,
    /// Pendulum pole mass, kg.
    pub pole_mass: f64,
    /// Pendulum half length, m.
    pub half_length: f64,
    /// Gravity, m/s^2.
    pub gravity: f64,
    /// Initial state `[x(0), x'(0)]`.
    pub x0: [f64; 2],
    /// Fuzzy-basis plant: `theta_true`, one value per rule of `fuzzy`.
    #[serde(default)]
    pub basis_theta: Vec<f64>,
    /// Fuzzy-basis plant: the constant `g`.
    #[serde(default = "default_basis_g")]
    pub basis_g: f64,
}

fn default_basis_g() -> f64 {
    100.0
}

/// Which reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReferenceKind {
    /// Piecewise-constant `w(t)` through the reference model.
    Levels,
    /// A step of `w` through the reference model.
    Step,
    /// `x_d = amplitude sin(omega t)`.
    Sine,
    /// `x_d = sum of A_i sin(omega_i t)` over `sines`: a persistently exciting reference.
    Sines,
}

/// The desired trajectory.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceConfig {
    /// Reference kind.
    pub kind: ReferenceKind,
    /// Levels: random levels lie in `[-amplitude, amplitude]`; step: its height; sine: `A`.
    pub amplitude: f64,
    /// Levels: hold time of each level, s.
    pub period: f64,
    /// Levels: the given levels (the first holds on `[0, period)`, the list repeats); empty
    /// for random levels from the seed.
    pub levels: Vec<f64>,
    /// Step: time of the step, s.
    pub step_time: f64,
    /// Sine: angular frequency, rad/s.
    pub omega: f64,
    /// Sines: `[A_i, omega_i]` pairs (rad, rad/s).
    #[serde(default)]
    pub sines: Vec<[f64; 2]>,
    /// Reference model natural frequency, rad/s (20 for `400/(s^2+40s+400)`).
    pub model_wn: f64,
    /// Reference model damping ratio (1 for `400/(s^2+40s+400)`).
    pub model_zeta: f64,
}

/// Which disturbance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DisturbanceKind {
    /// `eta = 0`.
    None,
    /// Uniform in `[-amplitude, amplitude]`, a new value every `period` s.
    Random,
    /// `amplitude sin(omega t)`.
    Sine,
}

/// The disturbance `eta(t)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DisturbanceConfig {
    /// Disturbance kind.
    pub kind: DisturbanceKind,
    /// Peak value, in units of `x''`.
    pub amplitude: f64,
    /// Random: hold time, s.
    pub period: f64,
    /// Sine: angular frequency, rad/s.
    pub omega: f64,
}

impl PlantConfig {
    pub(super) fn build(&self, limit: f64, fuzzy: &FuzzyConfig) -> Result<Plant, ConfigError> {
        // The initial state must lie inside the divergence limit, or the run would stop at once.
        check::within("plant.x0.0", self.x0[0], -limit, limit)?;
        check::within("plant.x0.1", self.x0[1], -limit, limit)?;
        Ok(match self.kind {
            PlantKind::ElectricDrive => Plant::ElectricDrive(ElectricDrive::new(
                check::positive("plant.j", self.j)?,
                check::positive("plant.c_t", self.c_t)?,
            )),
            PlantKind::InvertedPendulum => Plant::InvertedPendulum(InvertedPendulum {
                cart_mass: check::positive("plant.cart_mass", self.cart_mass)?,
                pole_mass: check::positive("plant.pole_mass", self.pole_mass)?,
                half_length: check::positive("plant.half_length", self.half_length)?,
                gravity: check::non_negative("plant.gravity", self.gravity)?,
            }),
            PlantKind::FuzzyBasis => {
                let partitions = fuzzy
                    .inputs
                    .iter()
                    .enumerate()
                    .map(|(i, c)| c.partition(&format!("fuzzy.inputs.{i}")))
                    .collect::<Result<Vec<_>, _>>()?;
                if partitions.len() != 2 || partitions.iter().any(|p| p.centres.is_none()) {
                    return Err(ConfigError::new(
                        "plant.kind",
                        "must not be fuzzy_basis unless fuzzy has two inputs of shoulder-triangle centres",
                    ));
                }
                let rules: usize = partitions.iter().map(|p| p.sets.len()).product();
                if self.basis_theta.len() != rules {
                    return Err(ConfigError::new(
                        "plant.basis_theta",
                        format!(
                            "must have one value per fuzzy rule ({rules}), got {}",
                            self.basis_theta.len()
                        ),
                    ));
                }
                for (i, v) in self.basis_theta.iter().enumerate() {
                    check::finite(&format!("plant.basis_theta.{i}"), *v)?;
                }
                Plant::FuzzyBasis(FuzzyBasis::new(
                    &partitions,
                    self.basis_theta.clone(),
                    check::positive("plant.basis_g", self.basis_g)?,
                ))
            }
        })
    }
}

impl ReferenceConfig {
    pub(super) fn build(&self, seed: u64) -> Result<Reference, ConfigError> {
        check::finite("reference.amplitude", self.amplitude)?;
        let model = |w: Signal| -> Result<Reference, ConfigError> {
            Ok(Reference::Model {
                wn: check::positive("reference.model_wn", self.model_wn)?,
                zeta: check::positive("reference.model_zeta", self.model_zeta)?,
                w,
            })
        };
        match self.kind {
            ReferenceKind::Levels => {
                check::positive("reference.period", self.period)?;
                for (i, l) in self.levels.iter().enumerate() {
                    check::finite(&format!("reference.levels.{i}"), *l)?;
                }
                model(Signal::Levels {
                    period: self.period,
                    amplitude: self.amplitude.abs(),
                    levels: self.levels.clone(),
                    seed,
                    stream: 1,
                })
            }
            ReferenceKind::Step => model(Signal::Step {
                amplitude: self.amplitude,
                at: check::non_negative("reference.step_time", self.step_time)?,
            }),
            ReferenceKind::Sine => Ok(Reference::Sine {
                amplitude: self.amplitude,
                omega: check::finite("reference.omega", self.omega)?,
            }),
            ReferenceKind::Sines => {
                if self.sines.is_empty() || self.sines.len() > 64 {
                    return Err(ConfigError::new(
                        "reference.sines",
                        format!(
                            "must list 1 to 64 [amplitude, omega] pairs, got {}",
                            self.sines.len()
                        ),
                    ));
                }
                for (i, [a, w]) in self.sines.iter().enumerate() {
                    check::finite(&format!("reference.sines.{i}.0"), *a)?;
                    check::within(&format!("reference.sines.{i}.1"), *w, -1e4, 1e4)?;
                }
                Ok(Reference::Sines(self.sines.clone()))
            }
        }
    }
}

impl DisturbanceConfig {
    pub(super) fn build(&self, seed: u64) -> Result<Signal, ConfigError> {
        Ok(match self.kind {
            DisturbanceKind::None => Signal::Zero,
            DisturbanceKind::Random => Signal::Levels {
                period: check::positive("disturbance.period", self.period)?,
                amplitude: check::non_negative("disturbance.amplitude", self.amplitude)?,
                levels: Vec::new(),
                seed,
                stream: 2,
            },
            DisturbanceKind::Sine => Signal::Sine {
                amplitude: check::finite("disturbance.amplitude", self.amplitude)?,
                omega: check::finite("disturbance.omega", self.omega)?,
            },
        })
    }
}
