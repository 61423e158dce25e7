//! The ABS lab's presets as the page lists them: name, group and one line on what each
//! shows; the configurations are in [`super::presets`].

use super::config::AbsKind;
use super::presets::*;
use super::AbsConfig;
use crate::lab::Preset;

/// The group of the presets on a surface (its short name in [`SURFACE_NAMES`]).
fn surface_group(short: &str) -> &'static str {
    match short {
        "dry" => "Dry asphalt",
        "wet" => "Wet asphalt",
        "concrete" => "Dry concrete",
        "cobble-dry" => "Dry cobblestone",
        "cobble-wet" => "Wet cobblestone",
        "snow" => "Snow",
        "ice" => "Ice",
        _ => "Other ABS runs",
    }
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

/// Every ABS preset, in the order the page lists them.
pub fn all() -> Vec<Preset<AbsConfig>> {
    let mut out = Vec::new();
    for two_axle in [false, true] {
        for (short, surface) in SURFACE_NAMES {
            for (ctrl, kind) in CONTROLLER_NAMES {
                let (suffix, form, group) = if two_axle {
                    ("-2axle", "two-axle car", "Two-axle car")
                } else {
                    ("", "quarter car", surface_group(short))
                };
                out.push(Preset::new(
                    format!("abs-{short}-{ctrl}{suffix}"),
                    group,
                    format!(
                        "ABS lab: {form} from 100 km/h on {}, {}",
                        surface.replace('_', " "),
                        abs_description(kind)
                    ),
                    surface_controller(surface, kind, two_axle),
                ));
            }
        }
    }
    for (short, surface) in SURFACE_NAMES {
        for (law, kind, what) in [
            ("smc", AbsKind::SlidingMode, "sliding mode [24]"),
            ("fuzzy", AbsKind::Fuzzy, "fuzzy [25]"),
        ] {
            out.push(Preset::new(
                format!("abs-{short}-{law}-predictor"),
                "Delay compensation, T_d = 50 ms",
                format!(
                    "ABS lab: quarter car from 100 km/h on {}, T_d = 50 ms, {what} seeing the wheel predicted over the delay",
                    surface.replace('_', " ")
                ),
                predicted(surface, kind),
            ));
        }
    }
    for (ctrl, kind) in CONTROLLER_NAMES.iter().skip(1).copied() {
        out.push(Preset::new(
            format!("abs-dry-{ctrl}-mismatch"),
            "The controller's model 10 % off",
            format!(
                "ABS lab: quarter car from 100 km/h on asphalt dry, {}, the controller's model of the plant 10 % high (R, J, K_b, tau, T_d, mass)",
                abs_description(kind)
            ),
            mismatched("asphalt_dry", kind),
        ));
    }
    let sensors = "Realistic and ideal sensors";
    out.push(Preset::new(
        "abs-dry-smc-sensed",
        sensors,
        "ABS lab: quarter car from 100 km/h on dry asphalt, sliding mode seeing only sensed signals (48-tooth tone wheel, accelerometer with bias, pressure sensor) and the estimated speed",
        // The same run as `abs-dry-smc` since every preset senses; kept by name for links.
        base("asphalt_dry", AbsKind::SlidingMode),
    ));
    out.push(Preset::new(
        "abs-dry-smc-ideal",
        sensors,
        "ABS lab: quarter car from 100 km/h on dry asphalt, sliding mode reading the true state (ideal sensors), for teaching the law alone",
        ideal_sensing("asphalt_dry", AbsKind::SlidingMode),
    ));
    out.push(Preset::new(
        "dry-to-ice",
        "Road changes",
        "ABS lab: dry asphalt for 15 m then ice, surface identification moving the target slip",
        dry_to_ice(true),
    ));
    out.push(Preset::new(
        "dry-to-ice-fixed",
        "Road changes",
        "ABS lab: dry asphalt for 15 m then ice, sliding mode keeping its target slip 0.15",
        dry_to_ice(false),
    ));
    let mathworks_group = "MathWorks sldemo_absbrake";
    out.push(Preset::new(
        "mathworks-absbrake",
        mathworks_group,
        "ABS lab: the MathWorks sldemo_absbrake single wheel in SI units, bang-bang ABS on",
        mathworks(true),
    ));
    out.push(Preset::new(
        "mathworks-absbrake-off",
        mathworks_group,
        "ABS lab: the MathWorks sldemo_absbrake single wheel, ABS off (the pressure ramps up)",
        mathworks(false),
    ));
    out
}
