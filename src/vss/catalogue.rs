//! The discrete VSS lab's presets as the page lists them: name, group and one line on what
//! each shows; the configurations are in [`super::presets`].

use super::presets::{plant, preset, two_input, LAWS, MULTI_INPUT, PLANTS};
use super::VssConfig;
use crate::lab::Preset;

/// The group of the presets on a plant (its name in [`PLANTS`] or [`MULTI_INPUT`]).
fn plant_group(name: &str) -> &'static str {
    match name {
        "double-integrator" => "Double integrator",
        "dc-motor" => "DC motor position loop",
        "two-input" => "Two inputs: two carts on a spring",
        _ => "Open-loop unstable third order",
    }
}

/// Every VSS preset, in the order the page lists them.
pub fn all() -> Vec<Preset<VssConfig>> {
    let mut out = Vec::new();
    for name in PLANTS {
        for (law, kind) in LAWS {
            let what = match law {
                "eq" => "the equivalent control (4), one-step reaching",
                "gao" => "Gao's reaching law, a quasi-sliding band",
                "sign" => "the continuous design sampled, u_eq - k sgn(sigma)",
                _ => "the continuous design sampled with a boundary layer",
            };
            out.push(Preset::new(
                format!("vss-{name}-{law}"),
                plant_group(name),
                format!("Discrete VSS lab: {} with {what}", plant(name).0.name),
                preset(name, kind),
            ));
        }
    }
    for (name, laws) in MULTI_INPUT {
        for (law, kind) in laws.iter().copied() {
            let what = match law {
                "eq" => "the equivalent control (4) in matrix form, both sigmas zero in one step",
                _ => "Gao's reaching law per component, a quasi-sliding band",
            };
            out.push(Preset::new(
                format!("vss-{name}-{law}"),
                plant_group(name),
                format!(
                    "Discrete VSS lab: two carts on a spring (4th order, two inputs) with {what}"
                ),
                two_input(kind),
            ));
        }
    }
    out
}
