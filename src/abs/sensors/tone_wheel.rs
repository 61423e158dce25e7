//! A wheel-speed sensor on a toothed tone wheel: a pulse at each tooth edge, the speed from the
//! time between two edges. The reading is quantised by the tooth pitch and updates at a rate
//! that falls with the wheel speed (48 teeth: every 1.4 ms at 100 km/h, every 14 ms at 10 km/h);
//! the edge times carry seeded jitter. The wheel acceleration is a low-passed difference of
//! successive readings, as an ABS unit forms it.

use crate::rng::normal;

/// The sensor on one wheel.
#[derive(Clone, Debug)]
pub struct ToneWheel {
    /// Tooth pitch `2 pi / teeth`, rad.
    pitch: f64,
    /// Each tooth's offset from its nominal angle, rad (a fixed pattern; empty for none).
    offsets: Vec<f64>,
    /// Standard deviation of an edge time, s.
    jitter: f64,
    /// Time constant of the acceleration filter, s.
    filter: f64,
    seed: u64,
    stream: u64,
    /// Wheel angle since the start, rad, and the angle of the next edge.
    angle: f64,
    next_edge: f64,
    edges: u64,
    /// Time of the last edge, s.
    last_edge: f64,
    /// The speed over the last interval, rad/s, and that interval's midpoint, s.
    speed: f64,
    mid: f64,
    /// The filtered acceleration, rad/s^2.
    accel: f64,
}

impl ToneWheel {
    /// A sensor of `teeth` teeth on a wheel turning at `omega0` at `t = 0`, an edge just
    /// passed (the unit has been reading the rolling wheel before the brake is applied).
    pub fn new(teeth: u32, jitter: f64, filter: f64, seed: u64, stream: u64, omega0: f64) -> Self {
        let pitch = std::f64::consts::TAU / f64::from(teeth);
        Self {
            pitch,
            offsets: Vec::new(),
            jitter,
            filter,
            seed,
            stream,
            angle: 0.0,
            next_edge: pitch,
            edges: 0,
            last_edge: 0.0,
            speed: omega0,
            mid: if omega0 > 0.0 {
                -0.5 * pitch / omega0
            } else {
                0.0
            },
            accel: 0.0,
        }
    }

    /// The same sensor with its teeth off their nominal angles by a fixed pattern of at most
    /// `error` of the pitch (uniform, seeded by `seed` and the wheel's `stream`; tooth 0, the
    /// reference, exact): the pattern repeats every revolution, as a machined wheel's does.
    pub fn with_spacing_error(mut self, error: f64) -> Self {
        if error > 0.0 {
            let teeth = (std::f64::consts::TAU / self.pitch).round() as u64;
            self.offsets = (0..teeth)
                .map(|k| {
                    if k == 0 {
                        0.0
                    } else {
                        // A stream of its own, apart from the jitter's two.
                        let stream = self.stream | 1 << 40;
                        error * self.pitch * crate::rng::uniform_pm1(self.seed, stream, k)
                    }
                })
                .collect();
            self.next_edge = self.pitch + self.offsets[1 % self.offsets.len()];
        }
        self
    }

    /// The angle of edge number `k` (from 1), rad.
    fn edge_angle(&self, k: u64) -> f64 {
        let nominal = k as f64 * self.pitch;
        match self.offsets.len() {
            0 => nominal,
            n => nominal + self.offsets[(k % n as u64) as usize],
        }
    }

    /// Advances the wheel over a step from `t` to `t + dt` in which its speed went from
    /// `omega0` to `omega1` (the angle by the trapezoid rule), registering every edge passed:
    /// its time by linear interpolation of the angle over the step, plus jitter.
    pub fn advance(&mut self, t: f64, dt: f64, omega0: f64, omega1: f64) {
        let turn = 0.5 * (omega0.max(0.0) + omega1.max(0.0)) * dt;
        let end = self.angle + turn;
        while end >= self.next_edge && turn > 0.0 {
            let at = t + dt * (self.next_edge - self.angle) / turn;
            let jitter = self.jitter * normal(self.seed, self.stream, self.edges);
            // An edge is never seen before the last one.
            let edge = (at + jitter).max(self.last_edge + 1e-9);
            self.edge(edge);
            // Evenly spaced teeth add the pitch (as before the spacing error, to the bit).
            self.next_edge = if self.offsets.is_empty() {
                self.next_edge + self.pitch
            } else {
                self.edge_angle(self.edges + 1)
            };
        }
        self.angle = end;
    }

    fn edge(&mut self, t: f64) {
        let interval = t - self.last_edge;
        let speed = self.pitch / interval;
        let mid = t - 0.5 * interval;
        let span = mid - self.mid;
        if span > 0.0 {
            let raw = (speed - self.speed) / span;
            let k = 1.0 - libm::exp(-span / self.filter);
            self.accel += k * (raw - self.accel);
        }
        self.speed = speed;
        self.mid = mid;
        self.last_edge = t;
        self.edges += 1;
    }

    /// The speed reading at `t`, rad/s: the last interval's, or, once the next edge is
    /// overdue, the most the wheel can be turning without having reached it, `pitch / (t -
    /// t_edge)` (so a locking wheel reads a falling speed, not its last one).
    pub fn speed(&self, t: f64) -> f64 {
        let since = t - self.last_edge;
        if since > 0.0 {
            self.speed.min(self.pitch / since)
        } else {
            self.speed
        }
    }

    /// The acceleration reading, rad/s^2 (zero once the next edge is overdue by an interval:
    /// the wheel is at rest or nearly).
    pub fn accel(&self, t: f64) -> f64 {
        if self.fresh(t) {
            self.accel
        } else {
            0.0
        }
    }

    /// True while the edges come as the last interval predicts (not overdue by a whole
    /// interval): the readings describe a turning wheel.
    pub fn fresh(&self, t: f64) -> bool {
        self.speed > 0.0 && t - self.last_edge <= 2.0 * self.pitch / self.speed
    }

    /// The last tooth interval: its number, its mean speed (rad/s) and its midpoint (s).
    pub fn interval(&self) -> (u64, f64, f64) {
        (self.edges, self.speed, self.mid)
    }

    /// The most the wheel can be turning at `t` without having reached its next edge, rad/s.
    pub fn bound(&self, t: f64) -> f64 {
        let since = t - self.last_edge;
        if since > 0.0 {
            self.pitch / since
        } else {
            f64::INFINITY
        }
    }

    /// Time since the last edge at `t`, s.
    pub fn since(&self, t: f64) -> f64 {
        (t - self.last_edge).max(0.0)
    }

    /// Edges seen so far.
    pub fn edges(&self) -> u64 {
        self.edges
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs a wheel at `omega(t)` for `t_end` seconds in steps of `dt`.
    fn run(w: &mut ToneWheel, omega: impl Fn(f64) -> f64, t_end: f64, dt: f64) {
        let n = (t_end / dt).round() as usize;
        for k in 0..n {
            let t = k as f64 * dt;
            w.advance(t, dt, omega(t), omega(t + dt));
        }
    }

    #[test]
    fn a_spacing_error_reads_a_pattern_that_repeats_every_revolution() {
        // 48 teeth, no jitter, a constant 90 rad/s: each interval reads
        // pitch / ((pitch + d_k+1 - d_k) / omega), off by at most 2 x 2 % of the speed, and the
        // readings repeat tooth for tooth one revolution (48 edges) later.
        let omega = 90.0;
        let mut w = ToneWheel::new(48, 0.0, 0.005, 7, 120, omega).with_spacing_error(0.02);
        let mut readings = Vec::new();
        let dt = 1e-5;
        let mut t = 0.0;
        while readings.len() < 3 * 48 {
            let before = w.edges();
            w.advance(t, dt, omega, omega);
            if w.edges() > before {
                readings.push(w.interval().1);
            }
            t += dt;
        }
        let worst = readings
            .iter()
            .map(|r| (r / omega - 1.0).abs())
            .fold(0.0, f64::max);
        assert!(worst > 0.005 && worst < 0.042, "{worst}");
        for k in 48..readings.len() - 1 {
            assert!(
                (readings[k] - readings[k - 48]).abs() < 1e-6 * omega,
                "edge {k}: {} against {}",
                readings[k],
                readings[k - 48]
            );
        }
        // Without the error every interval reads the speed.
        let mut exact = ToneWheel::new(48, 0.0, 0.005, 7, 120, omega).with_spacing_error(0.0);
        run(&mut exact, |_| omega, 0.2, dt);
        assert!((exact.interval().1 / omega - 1.0).abs() < 1e-3);
    }

    #[test]
    fn a_steady_wheel_reads_its_speed_and_no_acceleration() {
        let mut w = ToneWheel::new(48, 0.0, 0.005, 1, 0, 90.0);
        run(&mut w, |_| 90.0, 0.5, 1e-4);
        let edges = (0.5 * 90.0 / (std::f64::consts::TAU / 48.0)) as u64;
        assert!(w.edges().abs_diff(edges) <= 1, "{} edges", w.edges());
        assert!((w.speed(0.5) - 90.0).abs() < 1e-9, "{}", w.speed(0.5));
        assert!(w.accel(0.5).abs() < 1e-6);
    }

    #[test]
    fn a_decelerating_wheel_reads_its_deceleration_with_the_interval_lag() {
        // omega = 90 - 200 t: the reading is the mean over the last interval, so it lags by
        // half an interval; the filtered difference settles on -200.
        let mut w = ToneWheel::new(48, 0.0, 0.005, 1, 0, 90.0);
        let omega = |t: f64| 90.0 - 200.0 * t;
        run(&mut w, omega, 0.2, 1e-4);
        let interval = std::f64::consts::TAU / 48.0 / omega(0.2);
        assert!((w.speed(0.2) - omega(0.2)).abs() < 200.0 * 1.5 * interval + 1e-6);
        assert!((w.accel(0.2) + 200.0).abs() < 2.0, "{}", w.accel(0.2));
    }

    #[test]
    fn a_locked_wheel_reads_a_falling_speed() {
        let mut w = ToneWheel::new(48, 0.0, 0.005, 1, 0, 50.0);
        run(&mut w, |_| 0.0, 0.1, 1e-4);
        assert_eq!(w.edges(), 0);
        let pitch = std::f64::consts::TAU / 48.0;
        assert!((w.speed(0.1) - pitch / 0.1).abs() < 1e-12);
        assert!(w.speed(1.0) < w.speed(0.1));
        assert_eq!(w.accel(0.1), 0.0);
    }

    #[test]
    fn jitter_spreads_the_reading_as_the_interval_predicts() {
        // Speed error of one interval: omega * sqrt(2) sigma / interval, relative.
        let sigma = 5e-6;
        let mut w = ToneWheel::new(48, sigma, 0.005, 9, 0, 90.0);
        let interval = std::f64::consts::TAU / 48.0 / 90.0;
        let mut sq = 0.0;
        let mut n = 0;
        for k in 0..20_000 {
            let t = k as f64 * 1e-4;
            w.advance(t, 1e-4, 90.0, 90.0);
            if k % 50 == 49 {
                sq += (w.speed(t + 1e-4) - 90.0).powi(2);
                n += 1;
            }
        }
        let rms = (sq / n as f64).sqrt();
        let expected = 90.0 * 2f64.sqrt() * sigma / interval;
        assert!(
            (rms / expected - 1.0).abs() < 0.2,
            "rms {rms} against {expected}"
        );
    }
}
