//! When the wheels count as rolling freely with the car, so that the reference speed may
//! follow them down as well as up: every brake released, every wheel turning with the car's
//! measured acceleration, and that for [`FREE_ROLLING_TIME`] and over at least two new tooth
//! intervals of every wheel. A wheel that was slipping is not a speed reference until it has
//! recovered: a brake released for a sample or two, or on ice a wheel held at 15 % slip by 2
//! to 3 bar whose noisy reading dipped below 1 bar, passed an instantaneous test while the
//! wheel was 4 m/s below the car; and at low speed a tooth interval lasts longer than that
//! time, so a wheel spinning up reads steady until its next edges.

/// How long the wheels must look free-rolling before they count as such, s.
pub const FREE_ROLLING_TIME: f64 = 0.01;

/// New tooth intervals every wheel must show while it looks free-rolling.
pub const FREE_ROLLING_EDGES: u64 = 2;

/// The test's state: how long the wheels have looked free-rolling, and each wheel's edge
/// count when they began to.
#[derive(Clone, Debug)]
pub struct FreeRolling {
    time: f64,
    edges_at_start: Vec<u64>,
}

impl FreeRolling {
    /// For `wheels` wheel units, none rolling free yet.
    pub fn new(wheels: usize) -> Self {
        Self {
            time: 0.0,
            edges_at_start: vec![0; wheels],
        }
    }

    /// One sample of period `dt`: whether the wheels look free-rolling `now`, and each
    /// wheel's edges so far. True once they have looked so long enough.
    pub fn update(&mut self, now: bool, dt: f64, edges: impl Iterator<Item = u64> + Clone) -> bool {
        if !now {
            self.time = 0.0;
        } else if self.time == 0.0 {
            self.time = dt;
            for (start, e) in self.edges_at_start.iter_mut().zip(edges.clone()) {
                *start = e;
            }
        } else {
            self.time += dt;
        }
        let new_edges = self
            .edges_at_start
            .iter()
            .zip(edges)
            .all(|(&start, e)| e >= start + FREE_ROLLING_EDGES);
        self.time >= FREE_ROLLING_TIME - 1e-12 && new_edges
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_after_the_time_and_two_new_edges_and_reset_by_one_sample_that_is_not() {
        let mut f = FreeRolling::new(1);
        let mut free = Vec::new();
        // Edges every 3 ms, samples every 1 ms: free from the 10th sample on.
        for k in 0..15u64 {
            free.push(f.update(true, 1e-3, std::iter::once(k / 3)));
        }
        assert_eq!(free.iter().position(|&x| x), Some(9));
        // One sample that does not look free starts it over.
        assert!(!f.update(false, 1e-3, std::iter::once(5)));
        assert!(!f.update(true, 1e-3, std::iter::once(5)));
        // Long enough, but no new edge (a slow wheel spinning up): not free.
        let mut slow = FreeRolling::new(1);
        let last = (0..50)
            .map(|_| slow.update(true, 1e-3, std::iter::once(7)))
            .last();
        assert_eq!(last, Some(false));
    }
}
