//! The road: segments along the route, each with its surface, so a stop can run from dry
//! asphalt onto ice.

use serde::Serialize;

use super::friction::FrictionTable;

/// A segment as the page draws it: where it starts, its name and its table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SegmentView {
    /// Start position, m.
    pub from_m: f64,
    /// Surface name.
    pub name: String,
    /// Slip points of its table.
    pub slip: Vec<f64>,
    /// `mu` at those points.
    pub mu: Vec<f64>,
    /// Optimum slip.
    pub peak_slip: f64,
    /// Peak `mu`.
    pub peak_mu: f64,
}

/// One stretch of road from `from_m` on.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// Start position along the route, m.
    pub from_m: f64,
    /// Name of the surface (a built-in name, or `table` for a user table).
    pub name: String,
    /// Its friction table.
    pub table: FrictionTable,
}

/// Segments sorted by start, the first starting at 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Road {
    segments: Vec<Segment>,
}

impl Road {
    /// A road from validated segments (sorted, the first at 0; checked by the config).
    pub fn new(segments: Vec<Segment>) -> Self {
        debug_assert!(!segments.is_empty() && segments[0].from_m == 0.0);
        Self { segments }
    }

    /// Index of the segment at position `x` (the first one before the road starts).
    #[inline]
    pub fn index_at(&self, x: f64) -> usize {
        self.segments
            .partition_point(|s| s.from_m <= x)
            .saturating_sub(1)
    }

    /// The segment at position `x`.
    #[inline]
    pub fn at(&self, x: f64) -> &Segment {
        &self.segments[self.index_at(x)]
    }

    /// The segments with their tables, for drawing.
    pub fn views(&self) -> Vec<SegmentView> {
        self.segments
            .iter()
            .map(|s| {
                let (slip, mu) = s.table.points().unzip();
                let (peak_slip, peak_mu) = s.table.peak();
                SegmentView {
                    from_m: s.from_m,
                    name: s.name.clone(),
                    slip,
                    mu,
                    peak_slip,
                    peak_mu,
                }
            })
            .collect()
    }

    /// All segments.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// The physical-limit stopping distance from `v0` with every wheel at the peak of the
    /// surface under it, deceleration `mu_peak(x) g`: on each segment `v^2` falls linearly
    /// with distance, `d(v^2)/dx = -2 mu_peak g`. Infinite when some segment has no grip.
    pub fn ideal_distance(&self, v0: f64, g: f64) -> f64 {
        let mut v2 = v0 * v0;
        for (i, s) in self.segments.iter().enumerate() {
            let decel = s.table.peak().1 * g;
            let end = self.segments.get(i + 1).map_or(f64::INFINITY, |n| n.from_m);
            let needed = if decel > 0.0 {
                v2 / (2.0 * decel)
            } else {
                f64::INFINITY
            };
            if s.from_m + needed <= end {
                return s.from_m + needed;
            }
            v2 -= 2.0 * decel * (end - s.from_m);
        }
        f64::INFINITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(mu: f64) -> FrictionTable {
        FrictionTable::new(&[[0.0, mu], [1.0, mu]], "t").unwrap()
    }

    fn seg(from_m: f64, mu: f64) -> Segment {
        Segment {
            from_m,
            name: format!("mu{mu}"),
            table: flat(mu),
        }
    }

    #[test]
    fn segments_by_position() {
        let r = Road::new(vec![seg(0.0, 1.0), seg(20.0, 0.1)]);
        assert_eq!(r.index_at(-1.0), 0);
        assert_eq!(r.index_at(19.99), 0);
        assert_eq!(r.index_at(20.0), 1);
        assert_eq!(r.at(1e6).name, "mu0.1");
    }

    #[test]
    fn ideal_distance_one_surface_and_a_change() {
        let g = 9.81;
        let v0: f64 = 100.0 / 3.6;
        let one = Road::new(vec![seg(0.0, 1.17)]);
        // docs/references.md: 33.6 m on dry asphalt from 100 km/h.
        assert!((one.ideal_distance(v0, g) - 33.6).abs() < 0.05);
        let split = Road::new(vec![seg(0.0, 1.0), seg(10.0, 0.05)]);
        let v2_at_10 = v0 * v0 - 2.0 * 1.0 * g * 10.0;
        let expect = 10.0 + v2_at_10 / (2.0 * 0.05 * g);
        assert!((split.ideal_distance(v0, g) - expect).abs() < 1e-9);
        // The change lies beyond the stop: only the first surface counts.
        let late = Road::new(vec![seg(0.0, 1.0), seg(100.0, 0.05)]);
        assert!((late.ideal_distance(v0, g) - v0 * v0 / (2.0 * g)).abs() < 1e-9);
    }
}
