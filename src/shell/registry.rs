//! The registry: every lab, one line each. Adding a lab is its folder (which implements
//! [`crate::lab::LabDef`]) and one line here; the configuration type that names its lab, the
//! list of names, the schemas, the presets and the start of a run all follow from the list.

use std::any::Any;

use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::config::deserialize;
use crate::error::ConfigError;
use crate::form::LabSchema;
use crate::lab::{LabDef, Preset, Running, Session};

/// A lab of the registry, for the page's tabs: a build of the page's module per lab carries
/// one lab and lists every other, to link to its page (`cargo build --no-default-features
/// --features abs`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Registered {
    /// Its name (`"tracking"`), also its cargo feature.
    pub lab: &'static str,
    /// Its title (`"Tracking lab"`).
    pub title: &'static str,
    /// Whether this build carries it: its configurations, presets and schema.
    pub carried: bool,
}

/// Whether two strings are equal, in a constant.
const fn same(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// Declares the labs: `Variant => its LabDef, "its feature";`, in the order the page shows
/// their tabs. A lab is in a build when its feature is on (all are by default).
macro_rules! labs {
    ($($(#[$doc:meta])* $variant:ident => $def:ty, $feature:literal;)+) => {
        /// A run of one of the labs; in JSON the field `"lab"` says which (`"tracking"`,
        /// `"abs"`, ...), its other fields are that lab's configuration.
        #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
        #[serde(tag = "lab", rename_all = "snake_case")]
        #[allow(clippy::large_enum_variant)] // made once per run; boxing would only add noise
        pub enum LabConfig {
            $($(#[$doc])* #[cfg(feature = $feature)] $variant(<$def as LabDef>::Config),)+
        }

        /// Every lab the registry lists, whether this build carries it or not, in the order
        /// the page shows their tabs.
        pub const REGISTERED: &[Registered] = &[$(Registered {
            lab: <$def as LabDef>::NAME,
            title: <$def as LabDef>::TITLE,
            carried: cfg!(feature = $feature),
        }),+];

        // A lab's feature is its name, so a build of one lab is `--features <name>`.
        const _: () = {
            $(assert!(
                same(<$def as LabDef>::NAME, $feature),
                concat!("the feature of a lab is its name: ", $feature)
            );)+
        };

        const CARRIED: usize = {
            let mut n = 0;
            let mut i = 0;
            while i < REGISTERED.len() {
                n += REGISTERED[i].carried as usize;
                i += 1;
            }
            assert!(n > 0, "a build carries at least one lab: give one of its features");
            n
        };

        const CARRIED_NAMES: [&str; CARRIED] = {
            let mut out = [""; CARRIED];
            let (mut i, mut j) = (0, 0);
            while i < REGISTERED.len() {
                if REGISTERED[i].carried {
                    out[j] = REGISTERED[i].lab;
                    j += 1;
                }
                i += 1;
            }
            out
        };

        /// Names of the labs this build carries, in the order the page shows their tabs.
        pub const LABS: &[&str] = &CARRIED_NAMES;

        impl LabConfig {
            /// The lab's name (`tracking`, `abs`, ...).
            pub fn lab(&self) -> &'static str {
                match self {
                    $(#[cfg(feature = $feature)] Self::$variant(_) => <$def as LabDef>::NAME,)+
                }
            }

            /// `value` read as lab `lab`'s configuration; None when there is no such lab.
            pub(super) fn read_as(lab: &str, value: Value) -> Option<Result<Self, ConfigError>> {
                $(#[cfg(feature = $feature)]
                if lab == <$def as LabDef>::NAME {
                    return Some(deserialize(value).map(Self::$variant));
                })+
                None
            }

            /// Validates the configuration into its complete model and sets up the run at
            /// `t = 0`; the session holds the configuration for live changes.
            pub fn start(&self) -> Result<Box<dyn Running>, ConfigError> {
                Ok(match self {
                    $(#[cfg(feature = $feature)] Self::$variant(c) => Box::new(Session::<$def>::new(c)?),)+
                })
            }

            /// Validates the configuration without running it (or allocating its trace).
            pub fn validate(&self) -> Result<(), ConfigError> {
                match self {
                    $(#[cfg(feature = $feature)] Self::$variant(c) => <$def as LabDef>::build(c).map(|_| ()),)+
                }
            }

            /// The lab's own configuration, for [`Running::retune`].
            pub fn inner(&self) -> &dyn Any {
                match self {
                    $(#[cfg(feature = $feature)] Self::$variant(c) => c,)+
                }
            }
        }

        /// The schema of lab `name` with its live fields marked, if there is such a lab.
        pub fn schema(name: &str) -> Option<LabSchema> {
            $(#[cfg(feature = $feature)]
            if name == <$def as LabDef>::NAME {
                return Some(<$def as LabDef>::schema_live());
            })+
            None
        }

        /// The paths lab `name` takes while running (empty for a lab that restarts on any
        /// change, or no such lab).
        pub fn live_paths(name: &str) -> &'static [&'static str] {
            $(#[cfg(feature = $feature)]
            if name == <$def as LabDef>::NAME {
                return <$def as LabDef>::LIVE;
            })+
            &[]
        }

        /// Every lab's presets, lab by lab in the registry's order.
        pub fn presets() -> Vec<Preset<LabConfig>> {
            let mut out = Vec::new();
            $(#[cfg(feature = $feature)]
            out.extend(<$def as LabDef>::presets().into_iter().map(|p| p.map(LabConfig::$variant)));)+
            out
        }
    };
}

labs! {
    /// Tracking lab (report section 4).
    Tracking => crate::tracking::TrackingLab, "tracking";
    /// ABS lab (report section 3).
    Abs => crate::abs::AbsLab, "abs";
    /// Discrete VSS lab (report section 2).
    Vss => crate::vss::VssLab, "vss";
    /// The vehicle test bed (the report's ground vehicle).
    Vehicle => crate::vehicle::VehicleLab, "vehicle";
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_lab_is_tagged_by_its_name_and_starts_the_same_way() {
        let presets = presets();
        for name in LABS {
            let p = presets
                .iter()
                .find(|p| p.config.lab() == *name)
                .unwrap_or_else(|| panic!("{name} has no preset"));
            assert_eq!(p.config.to_value()["lab"], *name, "{}", p.name);
            let run = p.config.start().unwrap();
            assert_eq!(run.sim().name(), *name);
            assert!(schema(name).is_some());
            assert_eq!(
                schema(name).unwrap().title,
                REGISTERED.iter().find(|r| r.lab == *name).unwrap().title
            );
            let mut plain = p.config.to_value();
            plain.as_object_mut().unwrap().remove("lab");
            let read = LabConfig::read_as(name, plain).unwrap().unwrap();
            assert_eq!(read, p.config);
        }
        assert!(schema("nope").is_none());
    }

    #[test]
    fn the_default_build_carries_every_lab_it_registers() {
        let names: Vec<&str> = REGISTERED.iter().map(|r| r.lab).collect();
        assert_eq!(names, LABS);
        assert!(REGISTERED.iter().all(|r| r.carried));
        assert_eq!(names, ["tracking", "abs", "vss", "vehicle"]);
        assert!(same("abs", "abs") && !same("abs", "ab") && !same("abs", "abd"));
    }
}
