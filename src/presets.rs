//! The preset registry of every lab: name, one-line description and configuration.

use serde::Serialize;

use crate::lab::LabConfig;
use crate::tracking::presets as tracking;

/// A named configuration.
#[derive(Clone, Debug, Serialize)]
pub struct Preset {
    /// Name used on the CLI and in page URLs.
    pub name: &'static str,
    /// One line: what it shows, with the report's equation numbers.
    pub description: &'static str,
    /// The configuration.
    pub config: LabConfig,
}

/// All presets, in the order the page lists them.
pub fn all() -> Vec<Preset> {
    vec![
        Preset {
            name: "example1",
            description: "Tracking lab, report Example 1: controller I (27), (33) on the electric drive (51), g = 100 known, eta = 0",
            config: LabConfig::Tracking(tracking::example1()),
        },
        Preset {
            name: "example2",
            description: "Tracking lab, report Example 2: controller II (44), (50), f and g unknown, random disturbance |eta| <= 100",
            config: LabConfig::Tracking(tracking::example2()),
        },
        Preset {
            name: "pendulum",
            description: "Tracking lab: controller II (44) on the inverted pendulum, unknown state-dependent g(x), x_d = (pi/30) sin t",
            config: LabConfig::Tracking(tracking::pendulum()),
        },
    ]
}

/// The preset called `name`.
pub fn find(name: &str) -> Option<Preset> {
    all().into_iter().find(|p| p.name == name)
}
