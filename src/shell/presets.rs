//! The preset registry of every lab: name, one-line description and configuration.

use serde::Serialize;

use crate::abs::config::AbsKind;
use crate::abs::presets as abs;
use crate::shell::config::LabConfig;
use crate::tracking::presets as tracking;
use crate::vss::presets as vss;

/// A named configuration.
#[derive(Clone, Debug, Serialize)]
pub struct Preset {
    /// Name used on the CLI and in page URLs.
    pub name: String,
    /// One line: what it shows, with the report's equation numbers.
    pub description: String,
    /// The configuration.
    pub config: LabConfig,
    /// The group the page lists it under (the report's examples, a surface, a plant).
    pub group: String,
}

fn preset(name: impl Into<String>, description: impl Into<String>, config: LabConfig) -> Preset {
    let name = name.into();
    Preset {
        group: group_of(&name).to_string(),
        name,
        description: description.into(),
        config,
    }
}

/// The group of the preset called `name`, for the page's preset list.
pub fn group_of(name: &str) -> &'static str {
    let surface = |s: &str| match s {
        "dry" => "Dry asphalt",
        "wet" => "Wet asphalt",
        "concrete" => "Dry concrete",
        "cobble-dry" => "Dry cobblestone",
        "cobble-wet" => "Wet cobblestone",
        "snow" => "Snow",
        "ice" => "Ice",
        _ => "Other ABS runs",
    };
    if let Some(rest) = name.strip_prefix("vss-") {
        return match rest.split_once('-').map_or(rest, |(p, _)| p) {
            "double" => "Double integrator",
            "dc" => "DC motor position loop",
            "two" => "Two inputs: two carts on a spring",
            _ => "Open-loop unstable third order",
        };
    }
    if let Some(rest) = name.strip_prefix("abs-") {
        if rest.ends_with("-2axle") {
            return "Two-axle car";
        }
        if rest.ends_with("-predictor") {
            return "Delay compensation, T_d = 50 ms";
        }
        if rest.ends_with("-mismatch") {
            return "The controller's model 10 % off";
        }
        if rest.ends_with("-sensed") || rest.ends_with("-ideal") {
            return "Realistic and ideal sensors";
        }
        let key = if rest.starts_with("cobble-") {
            &rest[..10]
        } else {
            rest.split('-').next().unwrap_or(rest)
        };
        return surface(key);
    }
    if name.starts_with("dry-to-ice") {
        return "Road changes";
    }
    if name.starts_with("mathworks") {
        return "MathWorks sldemo_absbrake";
    }
    if name.ends_with("-rbf") || name.ends_with("-self-organising") {
        return "Neural and self-organising approximators";
    }
    if name.contains("-limited-") {
        return "Limited actuator authority";
    }
    if name.ends_with("-estimated") {
        return "Sliding-mode state estimation";
    }
    if name.starts_with("convergence")
        || name.starts_with("theorem")
        || name.starts_with("envelope")
    {
        return "Parameter convergence and the theorems";
    }
    "The report's examples"
}

/// What each ABS controller is, for the preset descriptions.
fn abs_description(kind: AbsKind) -> &'static str {
    match kind {
        AbsKind::None => "no ABS, the wheels lock",
        AbsKind::BangBang => "bang-bang slip control at 0.15",
        AbsKind::RuleBased => "rule-based apply/hold/release (Figure 4)",
        AbsKind::Fuzzy => "fuzzy ABS on slip error and rate [25]",
        AbsKind::SlidingMode => "sliding-mode slip control at 0.15 [24], [13]",
        AbsKind::OptimumSearch => "sliding-mode optimum search, lambda* unknown [3]",
        AbsKind::SurfaceId => "surface identification around sliding mode",
    }
}

/// All presets, in the order the page lists them.
pub fn all() -> Vec<Preset> {
    let mut out = vec![
        preset(
            "example1",
            "Tracking lab, report Example 1: controller I (27), (33) on the electric drive (51), g = 100 known, eta = 0",
            LabConfig::Tracking(tracking::example1()),
        ),
        preset(
            "example2",
            "Tracking lab, report Example 2: controller II (44), (50), f and g unknown, random disturbance |eta| <= 100",
            LabConfig::Tracking(tracking::example2()),
        ),
        preset(
            "pendulum",
            "Tracking lab: controller II (44) on the inverted pendulum, unknown state-dependent g(x), x_d = (pi/30) sin t",
            LabConfig::Tracking(tracking::pendulum()),
        ),
        preset(
            "example1-rbf",
            "Tracking lab: Example 1 with a 12-unit Gaussian RBF network in place of the fuzzy system, same projection (14)-(16) and laws (25), (27)",
            LabConfig::Tracking(tracking::example1_rbf()),
        ),
        preset(
            "example2-rbf",
            "Tracking lab: Example 2 with a 12-unit Gaussian RBF network for f and g, controller II (44), (48)",
            LabConfig::Tracking(tracking::example2_rbf()),
        ),
        preset(
            "example2-self-organising",
            "Tracking lab: Example 2 with a self-organising RBF network that adds a unit where the state is far from every centre and |e| is large",
            LabConfig::Tracking(tracking::example2_self_organising()),
        ),
        preset(
            "convergence-rich",
            "Tracking lab: Example 1 on a persistently exciting reference (three sines): theta_f converges towards the best fit theta*",
            LabConfig::Tracking(tracking::convergence_rich()),
        ),
        preset(
            "convergence-poor",
            "Tracking lab: Example 1 on a slow sine: good tracking, but theta_f stays far from theta*",
            LabConfig::Tracking(tracking::convergence_poor()),
        ),
        preset(
            "theorem-ii",
            "Tracking lab, Theorem 1(ii): f exactly theta_true^T xi, eta = 0, so e -> 0",
            LabConfig::Tracking(tracking::theorem_ii()),
        ),
        preset(
            "envelope-tight",
            "Tracking lab: Example 1 from 0.5 rad off with large eps1, eps2: sigma decays at mu and the bound (31) is nearly tight",
            LabConfig::Tracking(tracking::envelope_tight()),
        ),
        preset(
            "example1-limited-off",
            "Tracking lab: Example 1 with |u| <= 6 (report section 6), the laws as written: the parameters wind up towards their bounds",
            LabConfig::Tracking(tracking::example1_limited_off()),
        ),
        preset(
            "example1-limited-freeze",
            "Tracking lab: Example 1 with |u| <= 6, adaptation frozen while the command is beyond the limit",
            LabConfig::Tracking(tracking::example1_limited_freeze()),
        ),
        preset(
            "example1-limited-modified",
            "Tracking lab: Example 1 with |u| <= 6, adaptation on the modified sliding variable sigma - chi",
            LabConfig::Tracking(tracking::example1_limited_modified()),
        ),
        preset(
            "pendulum-limited-off",
            "Tracking lab: the pendulum with |u| <= 4 against the 84 its start asks for, the laws as written: the parameters wind up during the transient and track worse after it",
            LabConfig::Tracking(tracking::pendulum_limited_off()),
        ),
        preset(
            "pendulum-limited-freeze",
            "Tracking lab: the pendulum with |u| <= 4, adaptation frozen while saturated: the error after the transient falls to about a quarter",
            LabConfig::Tracking(tracking::pendulum_limited_freeze()),
        ),
        preset(
            "pendulum-limited-modified",
            "Tracking lab: the pendulum with |u| <= 4, adaptation on the modified sliding variable sigma - chi: the error after the transient falls by more than half",
            LabConfig::Tracking(tracking::pendulum_limited_modified()),
        ),
        preset(
            "example1-estimated",
            "Tracking lab: Example 1 measuring only the position (a noisy 1e-4 rad encoder at 10 kHz), x' from Levant's differentiator",
            LabConfig::Tracking(tracking::example1_estimated()),
        ),
        preset(
            "example2-estimated",
            "Tracking lab: Example 2 measuring only the position, x' from Levant's differentiator",
            LabConfig::Tracking(tracking::example2_estimated()),
        ),
    ];
    for two_axle in [false, true] {
        for (short, surface) in abs::SURFACE_NAMES {
            for (ctrl, kind) in abs::CONTROLLER_NAMES {
                let (suffix, form) = if two_axle {
                    ("-2axle", "two-axle car")
                } else {
                    ("", "quarter car")
                };
                out.push(preset(
                    format!("abs-{short}-{ctrl}{suffix}"),
                    format!(
                        "ABS lab: {form} from 100 km/h on {}, {}",
                        surface.replace('_', " "),
                        abs_description(kind)
                    ),
                    LabConfig::Abs(abs::surface_controller(surface, kind, two_axle)),
                ));
            }
        }
    }
    for (short, surface) in abs::SURFACE_NAMES {
        for (law, kind, what) in [
            ("smc", AbsKind::SlidingMode, "sliding mode [24]"),
            ("fuzzy", AbsKind::Fuzzy, "fuzzy [25]"),
        ] {
            out.push(preset(
                format!("abs-{short}-{law}-predictor"),
                format!(
                    "ABS lab: quarter car from 100 km/h on {}, T_d = 50 ms, {what} seeing the wheel predicted over the delay",
                    surface.replace('_', " ")
                ),
                LabConfig::Abs(abs::predicted(surface, kind)),
            ));
        }
    }
    for (ctrl, kind) in abs::CONTROLLER_NAMES.iter().skip(1).copied() {
        out.push(preset(
            format!("abs-dry-{ctrl}-mismatch"),
            format!(
                "ABS lab: quarter car from 100 km/h on asphalt dry, {}, the controller's model of the plant 10 % high (R, J, K_b, tau, T_d, mass)",
                abs_description(kind)
            ),
            LabConfig::Abs(abs::mismatched("asphalt_dry", kind)),
        ));
    }
    out.push(preset(
        "abs-dry-smc-sensed",
        "ABS lab: quarter car from 100 km/h on dry asphalt, sliding mode seeing only sensed signals (48-tooth tone wheel, accelerometer with bias, pressure sensor) and the estimated speed",
        // The same run as `abs-dry-smc` since every preset senses; kept by name for links.
        LabConfig::Abs(abs::base("asphalt_dry", AbsKind::SlidingMode)),
    ));
    out.push(preset(
        "abs-dry-smc-ideal",
        "ABS lab: quarter car from 100 km/h on dry asphalt, sliding mode reading the true state (ideal sensors), for teaching the law alone",
        LabConfig::Abs(abs::ideal_sensing("asphalt_dry", AbsKind::SlidingMode)),
    ));
    out.push(preset(
        "dry-to-ice",
        "ABS lab: dry asphalt for 15 m then ice, surface identification moving the target slip",
        LabConfig::Abs(abs::dry_to_ice(true)),
    ));
    out.push(preset(
        "dry-to-ice-fixed",
        "ABS lab: dry asphalt for 15 m then ice, sliding mode keeping its target slip 0.15",
        LabConfig::Abs(abs::dry_to_ice(false)),
    ));
    out.push(preset(
        "mathworks-absbrake",
        "ABS lab: the MathWorks sldemo_absbrake single wheel in SI units, bang-bang ABS on",
        LabConfig::Abs(abs::mathworks(true)),
    ));
    out.push(preset(
        "mathworks-absbrake-off",
        "ABS lab: the MathWorks sldemo_absbrake single wheel, ABS off (the pressure ramps up)",
        LabConfig::Abs(abs::mathworks(false)),
    ));
    for plant in vss::PLANTS {
        for (law, kind) in vss::LAWS {
            let what = match law {
                "eq" => "the equivalent control (4), one-step reaching",
                "gao" => "Gao's reaching law, a quasi-sliding band",
                "sign" => "the continuous design sampled, u_eq - k sgn(sigma)",
                _ => "the continuous design sampled with a boundary layer",
            };
            out.push(preset(
                format!("vss-{plant}-{law}"),
                format!("Discrete VSS lab: {} with {what}", vss::plant(plant).0.name),
                LabConfig::Vss(vss::preset(plant, kind)),
            ));
        }
    }
    for (plant, laws) in vss::MULTI_INPUT {
        for (law, kind) in laws.iter().copied() {
            let what = match law {
                "eq" => "the equivalent control (4) in matrix form, both sigmas zero in one step",
                _ => "Gao's reaching law per component, a quasi-sliding band",
            };
            out.push(preset(
                format!("vss-{plant}-{law}"),
                format!(
                    "Discrete VSS lab: two carts on a spring (4th order, two inputs) with {what}"
                ),
                LabConfig::Vss(vss::two_input(kind)),
            ));
        }
    }
    out
}

/// The preset called `name`.
pub fn find(name: &str) -> Option<Preset> {
    all().into_iter().find(|p| p.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_has_a_group_of_its_lab() {
        let all = all();
        for p in &all {
            assert!(!p.group.is_empty(), "{}", p.name);
        }
        let group = |n: &str| all.iter().find(|p| p.name == n).unwrap().group.clone();
        assert_eq!(group("example1"), "The report's examples");
        assert_eq!(
            group("example2-rbf"),
            "Neural and self-organising approximators"
        );
        assert_eq!(group("abs-cobble-wet-fuzzy"), "Wet cobblestone");
        assert_eq!(group("abs-snow-id"), "Snow");
        assert_eq!(group("abs-dry-smc-2axle"), "Two-axle car");
        assert_eq!(group("vss-dc-motor-gao"), "DC motor position loop");
        assert_eq!(group("vss-unstable3-eq"), "Open-loop unstable third order");
        assert_eq!(group("mathworks-absbrake"), "MathWorks sldemo_absbrake");
        assert_eq!(group("example1-estimated"), "Sliding-mode state estimation");
    }
}
