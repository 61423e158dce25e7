//! ISO 3888-2:2011's severe lane change: five sections of fixed lengths whose lane widths
//! follow from the car's width `W` (REFERENCES §6; the section table is from a secondary
//! source, docs/vehicle-lab.md says so), the path its driver follows through the lane centres,
//! and whether the car's body left a lane (a cone hit).

/// The lanes: along x from `start`, entry, transition, side lane, transition, exit.
#[derive(Clone, Debug, PartialEq)]
pub struct LaneLayout {
    /// Where the entry lane begins, m.
    pub start: f64,
    /// Section lengths, m: entry 12, transition 13.5, side lane 11, transition 12.5, exit 12.
    pub lengths: [f64; 5],
    /// The three lanes' `[right, left]` edges, m (y to the left): entry, side, exit.
    pub lanes: [[f64; 2]; 3],
}

impl LaneLayout {
    /// The layout for a car of width `w`, the entry lane beginning at `start`: entry `1.1 W +
    /// 0.25` wide about `y = 0`; the side lane `W + 1` wide, 1 m to the left of the entry lane;
    /// the exit lane `1.3 W + 0.25` wide (at least 3 m), its right edge in line with the entry's.
    pub fn for_width(w: f64, start: f64) -> Self {
        let entry = 1.1 * w + 0.25;
        let side_right = entry / 2.0 + 1.0;
        let exit = (1.3 * w + 0.25).max(3.0);
        Self {
            start,
            lengths: [12.0, 13.5, 11.0, 12.5, 12.0],
            lanes: [
                [-entry / 2.0, entry / 2.0],
                [side_right, side_right + w + 1.0],
                [-entry / 2.0, -entry / 2.0 + exit],
            ],
        }
    }

    /// The sections' starts along x, and the end.
    fn breaks(&self) -> [f64; 6] {
        let mut b = [self.start; 6];
        for i in 0..5 {
            b[i + 1] = b[i] + self.lengths[i];
        }
        b
    }

    /// The centre of lane `i`, m.
    fn centre(&self, i: usize) -> f64 {
        (self.lanes[i][0] + self.lanes[i][1]) / 2.0
    }

    /// The driver's path: the lane centres, joined by half cosines across the transitions.
    pub fn centre_y(&self, x: f64) -> f64 {
        let b = self.breaks();
        let blend = |from: f64, to: f64, x0: f64, x1: f64| {
            let s = ((x - x0) / (x1 - x0)).clamp(0.0, 1.0);
            from + (to - from) * 0.5 * (1.0 - libm::cos(std::f64::consts::PI * s))
        };
        if x < b[1] {
            self.centre(0)
        } else if x < b[2] {
            blend(self.centre(0), self.centre(1), b[1], b[2])
        } else if x < b[3] {
            self.centre(1)
        } else if x < b[4] {
            blend(self.centre(1), self.centre(2), b[3], b[4])
        } else {
            self.centre(2)
        }
    }

    /// The lane `[right, left]` at `x` if `x` is inside a lane section (not a transition).
    pub fn lane_at(&self, x: f64) -> Option<[f64; 2]> {
        let b = self.breaks();
        [(0, 0), (2, 1), (4, 2)]
            .iter()
            .find(|(sec, _)| x >= b[*sec] && x <= b[sec + 1])
            .map(|(_, lane)| self.lanes[*lane])
    }

    /// How far, m, a point `(x, y)` of the body is outside the lane at `x` (0 inside it or in a
    /// transition).
    pub fn outside(&self, x: f64, y: f64) -> f64 {
        match self.lane_at(x) {
            Some([r, l]) => (r - y).max(y - l).max(0.0),
            None => 0.0,
        }
    }

    /// Where the course ends, m.
    pub fn end(&self) -> f64 {
        self.breaks()[5]
    }

    /// The cones for the page: `[x, y]` at each lane section's ends, both edges.
    pub fn cones(&self) -> Vec<[f64; 2]> {
        let b = self.breaks();
        let mut out = Vec::new();
        for (sec, lane) in [(0usize, 0usize), (2, 1), (4, 2)] {
            for x in [b[sec], (b[sec] + b[sec + 1]) / 2.0, b[sec + 1]] {
                out.push([x, self.lanes[lane][0]]);
                out.push([x, self.lanes[lane][1]]);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_layout_is_61_m_and_its_lanes_follow_the_width() {
        let l = LaneLayout::for_width(1.61, 0.0);
        assert!((l.end() - 61.0).abs() < 1e-12);
        assert!((l.lanes[0][1] - l.lanes[0][0] - (1.1 * 1.61 + 0.25)).abs() < 1e-12);
        assert!((l.lanes[1][1] - l.lanes[1][0] - 2.61).abs() < 1e-12);
        assert!((l.lanes[1][0] - l.lanes[0][1] - 1.0).abs() < 1e-12);
        assert_eq!(l.lanes[2][0], l.lanes[0][0]);
        assert!((l.lanes[2][1] - l.lanes[2][0] - 3.0).abs() < 1e-12);
        assert_eq!(l.centre_y(5.0), 0.0);
        assert!((l.centre_y(30.0) - (l.lanes[1][0] + l.lanes[1][1]) / 2.0).abs() < 1e-12);
        assert_eq!(l.outside(5.0, 0.0), 0.0);
        assert!((l.outside(5.0, 2.0) - (2.0 - l.lanes[0][1])).abs() < 1e-12);
        assert_eq!(l.outside(15.0, 2.0), 0.0);
        assert_eq!(l.cones().len(), 18);
    }
}
