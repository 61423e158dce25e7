//! The road under the car: a friction map by position and side (uniform, split left/right, a
//! jump along the road, rectangular patches), made of the ABS lab's seven surfaces or one's own
//! `mu(slip)` tables. Each wheel's tyre peak is scaled by `mu_peak(surface) / mu_peak(dry
//! asphalt)`, the surface the tyre's coefficients describe.

use serde::{Deserialize, Serialize};

use crate::abs::friction::{FrictionTable, SURFACES};
use crate::error::{check, ConfigError};

/// A surface: a built-in name (`asphalt_dry`, ..., `ice`) or one's own table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(
    untagged,
    expecting = "a surface name (asphalt_dry, asphalt_wet, concrete_dry, cobblestone_dry, cobblestone_wet, snow, ice) or {\"table\": [[slip, mu], ...]}"
)]
pub enum SurfaceRef {
    /// One of the seven built-in surfaces.
    Named(String),
    /// One's own `mu(slip)` points.
    Table {
        /// `[slip, mu]` points, slip increasing in `[0, 1]`.
        table: Vec<[f64; 2]>,
    },
}

impl SurfaceRef {
    /// A built-in surface by name.
    pub fn named(name: &str) -> Self {
        SurfaceRef::Named(name.into())
    }

    /// The surface's peak friction, or the error naming `field`.
    pub fn peak(&self, field: &str) -> Result<f64, ConfigError> {
        match self {
            SurfaceRef::Named(n) => match SURFACES.iter().position(|s| s.name == n) {
                Some(i) => Ok(FrictionTable::builtin(i).peak().1),
                None => Err(ConfigError::new(
                    field,
                    format!(
                        "must be one of {}, got \"{}\"",
                        SURFACES.map(|s| s.name).join(", "),
                        crate::error::cut(n.clone(), 40)
                    ),
                )),
            },
            SurfaceRef::Table { table } => Ok(FrictionTable::new(table, field)?.peak().1),
        }
    }
}

/// A rectangle of another surface, in road coordinates (x along the road, y to the left).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Patch {
    /// `[from, to]` along the road, m.
    pub x: [f64; 2],
    /// `[from, to]` across the road, m (y to the left).
    pub y: [f64; 2],
    /// Its surface.
    pub surface: SurfaceRef,
}

/// The kinds of friction map.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RoadKind {
    /// `surface` everywhere.
    Uniform,
    /// Split friction: `surface` on the left (`y > split_y`), `other` on the right.
    Split,
    /// A jump along the road: `surface` before `at_x`, `other` beyond.
    Jump,
    /// `surface` with `patches` of others (the first patch that holds a point wins).
    Patches,
}

/// The friction map: its kind and the surfaces and places the kinds use.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RoadConfig {
    /// Which map.
    pub kind: RoadKind,
    /// The main surface: everywhere, the left side, before the jump, outside the patches.
    pub surface: SurfaceRef,
    /// The second surface: the right side, after the jump.
    pub other: SurfaceRef,
    /// Split: the line between the sides, m (y to the left).
    pub split_y: f64,
    /// Jump: where the surface changes, m along the road.
    pub at_x: f64,
    /// Patches: the rectangles of other surfaces.
    pub patches: Vec<Patch>,
}

impl Default for RoadConfig {
    fn default() -> Self {
        Self {
            kind: RoadKind::Uniform,
            surface: SurfaceRef::named("asphalt_dry"),
            other: SurfaceRef::named("ice"),
            split_y: 0.0,
            at_x: 50.0,
            patches: Vec::new(),
        }
    }
}

impl RoadConfig {
    /// One surface everywhere.
    pub fn uniform(surface: &str) -> Self {
        Self {
            surface: SurfaceRef::named(surface),
            ..Self::default()
        }
    }

    /// `left` where `y > 0`, `right` below.
    pub fn split(left: &str, right: &str) -> Self {
        Self {
            kind: RoadKind::Split,
            surface: SurfaceRef::named(left),
            other: SurfaceRef::named(right),
            ..Self::default()
        }
    }
}

/// Most patches one road may hold.
pub const MAX_PATCHES: usize = 64;

/// A validated map: each region's friction scale.
#[derive(Clone, Debug, PartialEq)]
pub struct FrictionMap {
    kind: MapKind,
}

#[derive(Clone, Debug, PartialEq)]
enum MapKind {
    Uniform(f64),
    Split {
        left: f64,
        right: f64,
        y: f64,
    },
    Jump {
        before: f64,
        after: f64,
        x: f64,
    },
    Patches {
        base: f64,
        patches: Vec<([f64; 4], f64)>,
    },
}

/// Peak friction of the reference surface (dry asphalt), which the tyre's coefficients describe.
pub fn reference_peak() -> f64 {
    FrictionTable::builtin(0).peak().1
}

impl RoadConfig {
    /// Validates the map into the friction scales of its regions.
    pub fn build(&self) -> Result<FrictionMap, ConfigError> {
        let r = reference_peak();
        let s = |surface: &SurfaceRef, field: &str| surface.peak(field).map(|p| p / r);
        let main = s(&self.surface, "road.surface")?;
        let kind = match self.kind {
            RoadKind::Uniform => MapKind::Uniform(main),
            RoadKind::Split => MapKind::Split {
                left: main,
                right: s(&self.other, "road.other")?,
                y: check::within("road.split_y", self.split_y, -100.0, 100.0)?,
            },
            RoadKind::Jump => MapKind::Jump {
                before: main,
                after: s(&self.other, "road.other")?,
                x: check::within("road.at_x", self.at_x, -1e5, 1e5)?,
            },
            RoadKind::Patches => {
                let patches = &self.patches;
                if patches.len() > MAX_PATCHES {
                    return Err(ConfigError::new(
                        "road.patches",
                        format!(
                            "must hold at most {MAX_PATCHES} patches, got {}",
                            patches.len()
                        ),
                    ));
                }
                let mut out = Vec::with_capacity(patches.len());
                for (i, p) in patches.iter().enumerate() {
                    let x = check::interval(&format!("road.patches.{i}.x"), p.x)?;
                    let y = check::interval(&format!("road.patches.{i}.y"), p.y)?;
                    let k = s(&p.surface, &format!("road.patches.{i}.surface"))?;
                    out.push(([x[0], x[1], y[0], y[1]], k));
                }
                MapKind::Patches {
                    base: main,
                    patches: out,
                }
            }
        };
        Ok(FrictionMap { kind })
    }
}

impl FrictionMap {
    /// The scale everywhere, for a uniform map.
    pub fn uniform(&self) -> Option<f64> {
        match self.kind {
            MapKind::Uniform(k) => Some(k),
            _ => None,
        }
    }

    /// The friction scale at road position `(x, y)`.
    #[inline]
    pub fn scale_at(&self, x: f64, y: f64) -> f64 {
        match &self.kind {
            MapKind::Uniform(k) => *k,
            MapKind::Split { left, right, y: s } => {
                if y > *s {
                    *left
                } else {
                    *right
                }
            }
            MapKind::Jump {
                before,
                after,
                x: j,
            } => {
                if x < *j {
                    *before
                } else {
                    *after
                }
            }
            MapKind::Patches { base, patches } => patches
                .iter()
                .find(|(r, _)| x >= r[0] && x <= r[1] && y >= r[2] && y <= r[3])
                .map_or(*base, |(_, k)| *k),
        }
    }

    /// The regions for the page to draw: `{x: [a, b], y: [c, d], scale}` (unbounded sides as
    /// +-1e4 m).
    pub fn regions(&self) -> Vec<serde_json::Value> {
        use serde_json::json;
        const FAR: f64 = 1e4;
        match &self.kind {
            MapKind::Uniform(k) => vec![json!({"x": [-FAR, FAR], "y": [-FAR, FAR], "scale": k})],
            MapKind::Split { left, right, y } => vec![
                json!({"x": [-FAR, FAR], "y": [*y, FAR], "scale": left}),
                json!({"x": [-FAR, FAR], "y": [-FAR, *y], "scale": right}),
            ],
            MapKind::Jump { before, after, x } => vec![
                json!({"x": [-FAR, *x], "y": [-FAR, FAR], "scale": before}),
                json!({"x": [*x, FAR], "y": [-FAR, FAR], "scale": after}),
            ],
            MapKind::Patches { base, patches } => {
                let mut out = vec![json!({"x": [-FAR, FAR], "y": [-FAR, FAR], "scale": base})];
                // Drawn last to first, so that the first patch, which wins, is on top.
                for (r, k) in patches.iter().rev() {
                    out.push(json!({"x": [r[0], r[1]], "y": [r[2], r[3]], "scale": k}));
                }
                out
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn surfaces_scale_the_peak_against_dry_asphalt() {
        assert_eq!(
            RoadConfig::uniform("asphalt_dry")
                .build()
                .unwrap()
                .scale_at(0.0, 0.0),
            1.0
        );
        let split = RoadConfig::split("asphalt_dry", "ice").build().unwrap();
        assert_eq!(split.scale_at(5.0, 0.7), 1.0);
        let ice = split.scale_at(5.0, -0.7);
        assert!((ice - 0.05 / reference_peak()).abs() < 1e-3, "{ice}");
        let jump = RoadConfig {
            kind: RoadKind::Jump,
            other: SurfaceRef::named("snow"),
            at_x: 10.0,
            ..RoadConfig::default()
        }
        .build()
        .unwrap();
        assert_eq!(jump.scale_at(9.9, 0.0), 1.0);
        assert!(jump.scale_at(10.1, 0.0) < 0.2);
        let own = RoadConfig {
            kind: RoadKind::Patches,
            patches: vec![Patch {
                x: [0.0, 5.0],
                y: [-1.0, 1.0],
                surface: SurfaceRef::Table {
                    table: vec![[0.0, 0.0], [0.1, 0.5], [1.0, 0.4]],
                },
            }],
            ..RoadConfig::default()
        }
        .build()
        .unwrap();
        assert!((own.scale_at(1.0, 0.0) - 0.5 / reference_peak()).abs() < 1e-12);
        assert_eq!(own.scale_at(6.0, 0.0), 1.0);
        assert_eq!(own.regions().len(), 2);
    }

    #[test]
    fn a_bad_surface_is_named() {
        let e = RoadConfig::split("asphalt_dry", "lava")
            .build()
            .unwrap_err();
        assert_eq!(e.field, "road.other");
        assert!(
            e.message.contains("lava") && e.message.contains("ice"),
            "{}",
            e.message
        );
    }
}
