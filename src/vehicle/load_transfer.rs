//! Quasi-static load transfer: each wheel's normal load from the static axle loads, the
//! longitudinal transfer `m a_x h / L` between axles and the lateral transfer of each axle
//! `m a_y h chi / t` between sides (`chi` the axle's share of the roll stiffness).

use super::car::{CarParams, G};

/// Normal loads FL, FR, RL, RR, N, under body accelerations `ax`, `ay` (m/s^2) on a grade of
/// `grade` rad; a wheel that would lift carries 0 (the others keep the total).
pub fn normal_loads(car: &CarParams, ax: f64, ay: f64, grade: f64) -> [f64; 4] {
    let l = car.wheelbase();
    let weight = car.mass * G * libm::cos(grade);
    let (front, rear) = (weight * car.b / l, weight * car.a / l);
    if !car.load_transfer {
        return [front / 2.0, front / 2.0, rear / 2.0, rear / 2.0];
    }
    let m_h = car.mass * car.cg_height;
    let dx = m_h * ax / l;
    let dy_f = m_h * ay * car.roll_share_front / car.track_front;
    let dy_r = m_h * ay * (1.0 - car.roll_share_front) / car.track_rear;
    let axle_f = (front - dx).max(0.0);
    let axle_r = (rear + dx).max(0.0);
    let side = |axle: f64, d: f64| {
        let left = (axle / 2.0 - d).clamp(0.0, axle);
        [left, axle - left]
    };
    let [fl, fr] = side(axle_f, dy_f);
    let [rl, rr] = side(axle_r, dy_r);
    let total = fl + fr + rl + rr;
    if total > 0.0 && (total - weight).abs() > 1e-9 * weight {
        let k = weight / total;
        return [fl * k, fr * k, rl * k, rr * k];
    }
    [fl, fr, rl, rr]
}

/// [`normal_loads`] with what does not change within a run worked out once: the stage's
/// fast path (a randomized test holds it to the formula as written).
#[derive(Clone, Debug, PartialEq)]
pub struct LoadTransfer {
    on: bool,
    weight: f64,
    axle: [f64; 2],
    dx: f64,
    dy: [f64; 2],
}

impl LoadTransfer {
    /// The constants of `car` on a grade of `grade` rad.
    pub fn new(car: &CarParams, grade: f64) -> Self {
        let l = car.wheelbase();
        let weight = car.mass * G * libm::cos(grade);
        let m_h = car.mass * car.cg_height;
        Self {
            on: car.load_transfer,
            weight,
            axle: [weight * car.b / l, weight * car.a / l],
            dx: m_h / l,
            dy: [
                m_h * car.roll_share_front / car.track_front,
                m_h * (1.0 - car.roll_share_front) / car.track_rear,
            ],
        }
    }

    /// Normal loads FL, FR, RL, RR, N, under body accelerations `ax`, `ay`.
    #[inline]
    pub fn loads(&self, ax: f64, ay: f64) -> [f64; 4] {
        let [front, rear] = self.axle;
        if !self.on {
            return [front / 2.0, front / 2.0, rear / 2.0, rear / 2.0];
        }
        let dx = self.dx * ax;
        let axle_f = (front - dx).max(0.0);
        let axle_r = (rear + dx).max(0.0);
        let side = |axle: f64, d: f64| {
            let left = (axle / 2.0 - d).clamp(0.0, axle);
            [left, axle - left]
        };
        let [fl, fr] = side(axle_f, self.dy[0] * ay);
        let [rl, rr] = side(axle_r, self.dy[1] * ay);
        let total = fl + fr + rl + rr;
        if total > 0.0 && (total - self.weight).abs() > 1e-9 * self.weight {
            let k = self.weight / total;
            return [fl * k, fr * k, rl * k, rr * k];
        }
        [fl, fr, rl, rr]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_prepared_loads_agree_with_the_formula() {
        let u = |i: u64, lo: f64, hi: f64| {
            lo + (hi - lo) * 0.5 * (1.0 + crate::rng::uniform_pm1(11, i % 5, i / 5))
        };
        for n in 0..3000u64 {
            let car = CarParams {
                cg_height: u(5 * n, 0.2, 1.2),
                roll_share_front: u(5 * n + 1, 0.0, 1.0),
                load_transfer: n % 7 != 0,
                ..CarParams::default()
            };
            let (ax, ay, grade) = (
                u(5 * n + 2, -15.0, 15.0),
                u(5 * n + 3, -15.0, 15.0),
                u(5 * n + 4, -0.3, 0.3),
            );
            let want = normal_loads(&car, ax, ay, grade);
            let got = LoadTransfer::new(&car, grade).loads(ax, ay);
            for k in 0..4 {
                assert!(
                    (got[k] - want[k]).abs() <= 1e-9 * want.iter().sum::<f64>(),
                    "{n}: {got:?} {want:?}"
                );
            }
        }
    }

    #[test]
    fn loads_sum_to_the_weight_and_move_as_the_textbook_says() {
        let car = CarParams::default();
        let w = car.mass * G;
        let still = normal_loads(&car, 0.0, 0.0, 0.0);
        assert!((still.iter().sum::<f64>() - w).abs() < 1e-9);
        assert!((still[0] - w * car.b / car.wheelbase() / 2.0).abs() < 1e-9);
        // Braking at 0.8 g moves m a_x h / L to the front axle.
        let brake = normal_loads(&car, -0.8 * G, 0.0, 0.0);
        let moved = car.mass * 0.8 * G * car.cg_height / car.wheelbase();
        assert!((brake[0] + brake[1] - still[0] - still[1] - moved).abs() < 1e-6);
        // A left turn (a_y > 0) loads the right wheels by m a_y h chi / t per axle.
        let turn = normal_loads(&car, 0.0, 0.5 * G, 0.0);
        let df = car.mass * 0.5 * G * car.cg_height * car.roll_share_front / car.track_front;
        assert!((turn[1] - turn[0] - 2.0 * df).abs() < 1e-6);
        assert!((turn.iter().sum::<f64>() - w).abs() < 1e-6);
        // A wheel lifts at most to zero.
        let lift = normal_loads(&car, 0.0, 2.0 * G, 0.0);
        assert!(lift.iter().all(|&f| f >= 0.0));
        assert!(lift[0] == 0.0 && lift[2] == 0.0);
        assert!((lift.iter().sum::<f64>() - w).abs() < 1e-6);
        let off = CarParams {
            load_transfer: false,
            ..car
        };
        assert_eq!(normal_loads(&off, -5.0, 5.0, 0.0), still);
    }
}
