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

    /// The physical-limit stopping distance from `v0` down to `v_stop`, with every wheel at
    /// the peak of the surface under it and the deceleration at speed `v` on a surface of peak
    /// `mu` equal to `a + b v^2`, `[a, b] = decel(mu)` (the vehicle's grip, rolling resistance
    /// and grade in `a`, its drag in `b >= 0`).
    ///
    /// On each segment `d(v^2)/dx = -2 (a + b v^2)`, solved exactly:
    /// `v^2(x) = (v_s^2 + a/b) exp(-2 b (x - x_s)) - a/b`, or `v_s^2 - 2 a (x - x_s)` without
    /// drag. Infinite when the car never slows to `v_stop` (no grip, or downhill beyond it).
    pub fn ideal_distance(&self, v0: f64, v_stop: f64, decel: impl Fn(f64) -> [f64; 2]) -> f64 {
        self.ideal_distance_from(0.0, v0, v_stop, decel)
    }

    /// [`Self::ideal_distance`] from position `x0` (m) at speed `v0`: the position where the
    /// car reaches `v_stop`.
    pub fn ideal_distance_from(
        &self,
        x0: f64,
        v0: f64,
        v_stop: f64,
        decel: impl Fn(f64) -> [f64; 2],
    ) -> f64 {
        let target = v_stop * v_stop;
        let mut v2 = v0 * v0;
        for (i, s) in self.segments.iter().enumerate() {
            let end = self.segments.get(i + 1).map_or(f64::INFINITY, |n| n.from_m);
            if end <= x0 {
                continue;
            }
            let start = s.from_m.max(x0);
            let [a, b] = decel(s.table.peak().1);
            if let Some(dx) = distance_to(v2, target, a, b) {
                if start + dx <= end {
                    return start + dx;
                }
            }
            if end.is_infinite() {
                break;
            }
            v2 = speed_sq_after(v2, a, b, end - start);
        }
        f64::INFINITY
    }
}

/// The distance over which `v^2` falls from `v2` to `target` under `d(v^2)/dx = -2 (a + b v^2)`,
/// or None when it never gets there.
fn distance_to(v2: f64, target: f64, a: f64, b: f64) -> Option<f64> {
    if v2 <= target {
        return Some(0.0);
    }
    if b > 0.0 {
        // ln((v2 + a/b) / (target + a/b)) / (2 b), through ln_1p for a small b.
        let c = a / b;
        (target + c > 0.0).then(|| libm::log1p((v2 - target) / (target + c)) / (2.0 * b))
    } else {
        (a > 0.0).then(|| (v2 - target) / (2.0 * a))
    }
}

/// `v^2` after `dx` from `v2` under `d(v^2)/dx = -2 (a + b v^2)`.
fn speed_sq_after(v2: f64, a: f64, b: f64, dx: f64) -> f64 {
    if b > 0.0 {
        let c = a / b;
        (v2 + c) * libm::exp(-2.0 * b * dx) - c
    } else {
        v2 - 2.0 * a * dx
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
        let grip = |mu: f64| [mu * g, 0.0];
        let one = Road::new(vec![seg(0.0, 1.17)]);
        // docs/references.md: 33.6 m on dry asphalt from 100 km/h.
        assert!((one.ideal_distance(v0, 0.0, grip) - 33.6).abs() < 0.05);
        let split = Road::new(vec![seg(0.0, 1.0), seg(10.0, 0.05)]);
        let v2_at_10 = v0 * v0 - 2.0 * 1.0 * g * 10.0;
        let expect = 10.0 + v2_at_10 / (2.0 * 0.05 * g);
        assert!((split.ideal_distance(v0, 0.0, grip) - expect).abs() < 1e-9);
        // The change lies beyond the stop: only the first surface counts.
        let late = Road::new(vec![seg(0.0, 1.0), seg(100.0, 0.05)]);
        let d = late.ideal_distance(v0, 0.0, grip);
        assert!((d - v0 * v0 / (2.0 * g)).abs() < 1e-9);
        // Down to a stop speed: that much less.
        let d1 = late.ideal_distance(v0, 1.0, grip);
        assert!((d - d1 - 1.0 / (2.0 * g)).abs() < 1e-9);
        // No grip on a downhill: never.
        assert!(one.ideal_distance(v0, 0.0, |_| [-0.1, 0.0]).is_infinite());
    }

    #[test]
    fn ideal_distance_with_drag_matches_a_fine_integration() {
        let road = Road::new(vec![seg(0.0, 0.9), seg(15.0, 0.2)]);
        let decel = |mu: f64| [mu * 9.81 + 0.15, 4e-4];
        let (v0, v_stop) = (40.0, 0.05);
        let exact = road.ideal_distance(v0, v_stop, decel);
        // Midpoint steps in x on d(v^2)/dx = -2 (a + b v^2).
        let (mut x, mut v2, h) = (0.0, v0 * v0, 1e-4);
        while v2 > v_stop * v_stop {
            let [a, b] = decel(road.at(x).table.peak().1);
            let mid = v2 - h * (a + b * v2);
            v2 -= 2.0 * h * (a + b * mid);
            x += h;
        }
        assert!((x - exact).abs() < 2e-3, "{x} against {exact}");
        // Drag shortens the stop.
        assert!(exact < road.ideal_distance(v0, v_stop, |mu| [mu * 9.81 + 0.15, 0.0]));
    }
}
