//! A Kalman filter of one wheel's speed and tyre torque from its tone wheel and its pressure
//! sensor: the wheel's own equation `J omega' = T_t - k_b P` (the report's wheel dynamics,
//! section 3) with the tyre torque `T_t = F_x R` a random walk, corrected at each new tooth
//! interval. The laws then see a speed between the edges, a wheel acceleration from the model
//! rather than from differenced edges, and the tyre force `T_t / R` the identification needs.
//! This is the model-based wheel-speed filtering of production units (Kiencke and Nielsen,
//! *Automotive Control Systems*, 2nd ed., 2005, the ABS chapter) written as a two-state Kalman
//! filter (R. E. Kalman, 1960).

/// The filter's state for one wheel.
#[derive(Clone, Debug)]
pub struct WheelObserver {
    /// The estimates: wheel speed, rad/s, and tyre torque, N m.
    omega: f64,
    torque: f64,
    /// Their covariance.
    p: [[f64; 2]; 2],
    /// The wheel unit's inertia, kg m^2, and brake torque per bar, N m/bar.
    inertia: f64,
    gain: f64,
    /// Random-walk intensity of the tyre torque, N m / s^(1/2).
    torque_noise: f64,
    /// Standard deviation of the pressure reading, bar (an input noise on the speed).
    pressure_noise: f64,
    /// Standard deviation of an edge time, s, and the tooth pitch, rad.
    jitter: f64,
    pitch: f64,
    /// Tooth edges already used.
    edges: u64,
}

impl WheelObserver {
    /// A filter of a wheel rolling at `omega0` with no torque on it.
    pub fn new(
        omega0: f64,
        inertia: f64,
        gain: f64,
        torque_noise: f64,
        pressure_noise: f64,
        jitter: f64,
        teeth: u32,
    ) -> Self {
        Self {
            omega: omega0,
            torque: 0.0,
            p: [[1e-4, 0.0], [0.0, 1.0]],
            inertia,
            gain,
            torque_noise,
            pressure_noise,
            jitter,
            pitch: std::f64::consts::TAU / f64::from(teeth),
            edges: 0,
        }
    }

    /// The time update over `dt` under the sensed pressure `pressure`: `omega += dt (T_t -
    /// k_b P) / J`, `T_t` held, `P = F P F^T + Q` with `Q` the random walk's and the pressure
    /// noise's. The speed never goes below zero.
    pub fn predict(&mut self, dt: f64, pressure: f64) {
        let a = dt / self.inertia;
        self.omega = (self.omega + a * (self.torque - self.gain * pressure)).max(0.0);
        let [[p00, p01], [_, p11]] = self.p;
        // F = [[1, a], [0, 1]]; the random walk over dt adds q [[a^2 dt / 3, a dt / 2],
        // [a dt / 2, dt]], the pressure noise (a k_b sigma_P)^2 to the speed.
        let q = self.torque_noise * self.torque_noise;
        let pn = a * self.gain * self.pressure_noise;
        let n01 = p01 + a * p11 + q * dt * a / 2.0;
        self.p = [
            [
                p00 + 2.0 * a * p01 + a * a * p11 + q * dt * a * a / 3.0 + pn * pn,
                n01,
            ],
            [n01, p11 + q * dt],
        ];
    }

    /// The measurement update from tooth interval number `edges` (skipped when already used):
    /// its mean speed `speed` belongs to the interval's midpoint, `age` seconds ago, so it is
    /// compared with `omega - age omega'`. Its variance is that of two jittered edges,
    /// `2 (jitter omega^2 / pitch)^2`.
    pub fn correct(&mut self, edges: u64, speed: f64, age: f64, pressure: f64) {
        if edges == self.edges {
            return;
        }
        self.edges = edges;
        let h1 = -age / self.inertia;
        let predicted = self.omega - age * self.omega_dot(pressure);
        let sd = std::f64::consts::SQRT_2 * self.jitter * speed * speed / self.pitch;
        let r = sd * sd + 1e-12;
        let [[p00, p01], [p10, p11]] = self.p;
        // H = [1, h1]: S = H P H^T + R, K = P H^T / S, P = (I - K H) P.
        let ph0 = p00 + h1 * p01;
        let ph1 = p10 + h1 * p11;
        let s = ph0 + h1 * ph1 + r;
        let (k0, k1) = (ph0 / s, ph1 / s);
        let innovation = speed - predicted;
        self.omega = (self.omega + k0 * innovation).max(0.0);
        self.torque += k1 * innovation;
        self.p = [
            [p00 - k0 * ph0, p01 - k0 * ph1],
            [p10 - k1 * ph0, p11 - k1 * ph1],
        ];
    }

    /// Caps the speed at what an overdue edge allows. A wheel that has not reached its next
    /// edge `since` seconds after the last one turned on average slower than `mean_bound =
    /// pitch / since` over that time; at the acceleration `omega'` it is turning now at most
    /// `mean_bound + max(omega', 0) since / 2`. When the cap binds on a wheel whose edge is
    /// `overdue` (late by a whole interval: it is locking or locked), the wheel is not
    /// spinning up as the filter's torque would have it, so the tyre torque is taken down to
    /// at most the brake's, `k_b P`. Without the first, a wheel spinning up between edges was
    /// cut below its speed at every sample and the filter read each new interval as a still
    /// larger torque (on ice it ran away); without the second, a locked wheel kept the torque
    /// it had and the filter went on believing it turned.
    pub fn cap(&mut self, mean_bound: f64, since: f64, pressure: f64, overdue: bool) {
        let rising = self.omega_dot(pressure).max(0.0) * since.max(0.0) / 2.0;
        let bound = mean_bound + rising;
        if self.omega > bound {
            self.omega = bound;
            if overdue {
                self.torque = self.torque.min(self.gain * pressure);
            }
        }
    }

    /// Keeps the tyre torque within what a tyre can give, `[-limit / 10, limit]` N m (a
    /// braked tyre pulls back; a little forward torque covers the rolling resistance and
    /// noise): `limit` is the most friction a road gives, times the most load the wheel unit
    /// can carry, times its radius.
    pub fn bound_torque(&mut self, limit: f64) {
        self.torque = self.torque.clamp(-limit / 10.0, limit);
    }

    /// The speed estimate, rad/s.
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// The model's wheel acceleration under `pressure`, rad/s^2.
    pub fn omega_dot(&self, pressure: f64) -> f64 {
        (self.torque - self.gain * pressure) / self.inertia
    }

    /// The tyre torque estimate `F_x R`, N m.
    pub fn torque(&self) -> f64 {
        self.torque
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_constant_tyre_torque_from_exact_intervals() {
        // J = 1.2, k_b = 10 N m/bar, 100 bar, T_t = 900 N m: omega' = -83.3 rad/s^2.
        let (j, k, p, t) = (1.2, 10.0, 100.0, 900.0);
        let mut o = WheelObserver::new(80.0, j, k, 2e4, 0.5, 2e-6, 48);
        let omega = |s: f64| 80.0 + (t - k * p) / j * s;
        let mut edge = 0u64;
        let mut last = 0.0;
        for step in 1..=300 {
            let now = step as f64 * 1e-3;
            o.predict(1e-3, p);
            // An interval ends every 1.5 ms; its mean speed is the midpoint's.
            if now - last >= 1.5e-3 {
                edge += 1;
                let mid = now - 0.75e-3;
                o.correct(edge, omega(mid), now - mid, p);
                last = now;
            }
        }
        assert!((o.torque() - t).abs() < 1.0, "{}", o.torque());
        assert!((o.omega() - omega(0.3)).abs() < 1e-3, "{}", o.omega());
        assert!((o.omega_dot(p) - (t - k * p) / j).abs() < 1.0);
    }

    #[test]
    fn an_interval_is_used_once_and_the_cap_holds() {
        let mut o = WheelObserver::new(50.0, 1.0, 10.0, 1e4, 0.0, 2e-6, 48);
        o.correct(1, 40.0, 0.0, 0.0);
        let after = o.omega();
        o.correct(1, 40.0, 0.0, 0.0);
        assert_eq!(o.omega(), after);
        o.cap(3.0, 0.01, 0.0, false);
        // No torque yet: omega' = 0, the cap is the mean bound itself.
        assert_eq!(o.omega(), 3.0);
    }

    /// Runs a filter on a wheel whose speed is `omega(t)`, with edges from a 48-tooth wheel
    /// and the cap applied every 1 ms sample as the sensors do; returns the filter.
    fn run(omega: impl Fn(f64) -> f64, p: f64, t_end: f64, start: f64) -> WheelObserver {
        let pitch = std::f64::consts::TAU / 48.0;
        let mut o = WheelObserver::new(start, 1.0, 20.0, 3e3, 0.5, 2e-6, 48);
        let (mut angle, mut next, mut last_edge, mut edges) = (0.0, pitch, 0.0, 0u64);
        let (mut last_mid, mut last_speed) = (0.0, start);
        let h = 1e-5;
        let steps = (t_end / 1e-3).round() as usize;
        for k in 1..=steps {
            let t1 = k as f64 * 1e-3;
            let mut t = t1 - 1e-3;
            while t < t1 - 1e-12 {
                angle += omega(t + h / 2.0) * h;
                t += h;
                if angle >= next {
                    last_speed = pitch / (t - last_edge);
                    last_mid = 0.5 * (t + last_edge);
                    last_edge = t;
                    next += pitch;
                    edges += 1;
                }
            }
            o.predict(1e-3, p);
            o.correct(edges, last_speed, t1 - last_mid, p);
            let since = t1 - last_edge;
            let overdue = t1 - last_edge > 2.0 * pitch / last_speed;
            o.cap(pitch / since.max(1e-12), since, p, overdue);
        }
        o
    }

    #[test]
    fn a_wheel_spinning_up_on_ice_keeps_its_torque() {
        // Brake released, the tyre spinning the wheel up at 55 rad/s^2 (ice: 0.05 x 3679 N x
        // 0.3 m on J = 1) from 5 rad/s: the filter finds the torque, where the plain cap at
        // pitch / since ran it away to tens of thousands of N m.
        let o = run(|t| 5.0 + 55.0 * t, 0.0, 0.3, 5.0);
        assert!((o.torque() - 55.0).abs() < 15.0, "{}", o.torque());
        assert!(
            (o.omega() - (5.0 + 55.0 * 0.3)).abs() < 0.5,
            "{}",
            o.omega()
        );
    }

    #[test]
    fn a_locked_wheel_is_not_believed_to_turn() {
        // Turning at 20 rad/s under a tyre torque that then stops it: locked from 50 ms on
        // under 40 bar (800 N m). The filter's speed falls with the cap and its torque
        // comes down to at most the brake's, so it does not spin the wheel up again.
        let o = run(|t| (20.0 - 400.0 * t).max(0.0), 40.0, 0.6, 20.0);
        assert!(o.torque() <= 20.0 * 40.0 + 1e-9, "{}", o.torque());
        assert!(o.omega() < 0.5, "{}", o.omega());
    }
}
