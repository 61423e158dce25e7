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

/// Declares the labs: `Variant => its LabDef`, in the order the page shows their tabs.
macro_rules! labs {
    ($($(#[$doc:meta])* $variant:ident => $def:ty),+ $(,)?) => {
        /// A run of one of the labs; in JSON the field `"lab"` says which (`"tracking"`,
        /// `"abs"`, ...), its other fields are that lab's configuration.
        #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
        #[serde(tag = "lab", rename_all = "snake_case")]
        #[allow(clippy::large_enum_variant)] // made once per run; boxing would only add noise
        pub enum LabConfig {
            $($(#[$doc])* $variant(<$def as LabDef>::Config),)+
        }

        /// Names of the labs, in the order the page shows their tabs.
        pub const LABS: &[&str] = &[$(<$def as LabDef>::NAME),+];

        impl LabConfig {
            /// The lab's name (`tracking`, `abs`, ...).
            pub fn lab(&self) -> &'static str {
                match self {
                    $(Self::$variant(_) => <$def as LabDef>::NAME,)+
                }
            }

            /// `value` read as lab `lab`'s configuration; None when there is no such lab.
            pub(super) fn read_as(lab: &str, value: Value) -> Option<Result<Self, ConfigError>> {
                $(if lab == <$def as LabDef>::NAME {
                    return Some(deserialize(value).map(Self::$variant));
                })+
                None
            }

            /// Validates the configuration into its complete model and sets up the run at
            /// `t = 0`; the session holds the configuration for live changes.
            pub fn start(&self) -> Result<Box<dyn Running>, ConfigError> {
                Ok(match self {
                    $(Self::$variant(c) => Box::new(Session::<$def>::new(c)?),)+
                })
            }

            /// Validates the configuration without running it (or allocating its trace).
            pub fn validate(&self) -> Result<(), ConfigError> {
                match self {
                    $(Self::$variant(c) => <$def as LabDef>::build(c).map(|_| ()),)+
                }
            }

            /// The lab's own configuration, for [`Running::retune`].
            pub fn inner(&self) -> &dyn Any {
                match self {
                    $(Self::$variant(c) => c,)+
                }
            }
        }

        /// The schema of lab `name` with its live fields marked, if there is such a lab.
        pub fn schema(name: &str) -> Option<LabSchema> {
            $(if name == <$def as LabDef>::NAME {
                return Some(<$def as LabDef>::schema_live());
            })+
            None
        }

        /// The paths lab `name` takes while running (empty for a lab that restarts on any
        /// change, or no such lab).
        pub fn live_paths(name: &str) -> &'static [&'static str] {
            $(if name == <$def as LabDef>::NAME {
                return <$def as LabDef>::LIVE;
            })+
            &[]
        }

        /// Every lab's presets, lab by lab in the registry's order.
        pub fn presets() -> Vec<Preset<LabConfig>> {
            let mut out = Vec::new();
            $(out.extend(<$def as LabDef>::presets().into_iter().map(|p| p.map(LabConfig::$variant)));)+
            out
        }
    };
}

labs! {
    /// Tracking lab (report section 4).
    Tracking => crate::tracking::TrackingLab,
    /// ABS lab (report section 3).
    Abs => crate::abs::AbsLab,
    /// Discrete VSS lab (report section 2).
    Vss => crate::vss::VssLab,
    /// The vehicle test bed (the report's ground vehicle).
    Vehicle => crate::vehicle::VehicleLab,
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
            let mut plain = p.config.to_value();
            plain.as_object_mut().unwrap().remove("lab");
            let read = LabConfig::read_as(name, plain).unwrap().unwrap();
            assert_eq!(read, p.config);
        }
        assert!(schema("nope").is_none());
    }
}
