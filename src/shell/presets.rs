//! The preset registry of every lab: name, group, one-line description and configuration,
//! each lab's own list ([`crate::lab::LabDef::presets`]) in the registry's order.

use crate::shell::config::LabConfig;

/// A named configuration of any lab.
pub type Preset = crate::lab::Preset<LabConfig>;

/// All presets, in the order the page lists them.
pub fn all() -> Vec<Preset> {
    super::registry::presets()
}

/// The preset called `name`.
pub fn find(name: &str) -> Option<Preset> {
    all().into_iter().find(|p| p.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_has_a_group_and_a_unique_name() {
        let all = all();
        for (i, p) in all.iter().enumerate() {
            assert!(!p.group.is_empty(), "{}", p.name);
            assert!(
                all[..i].iter().all(|q| q.name != p.name),
                "{} twice",
                p.name
            );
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
        assert_eq!(
            group("vss-two-input-gao"),
            "Two inputs: two carts on a spring"
        );
        assert_eq!(
            group("abs-dry-smc-predictor"),
            "Delay compensation, T_d = 50 ms"
        );
        assert_eq!(group("abs-dry-smc-sensed"), "Realistic and ideal sensors");
    }
}
