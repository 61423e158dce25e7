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

    /// Caps the speed at what an overdue edge allows, rad/s (a wheel that has not reached its
    /// next edge cannot be turning faster).
    pub fn cap(&mut self, bound: f64) {
        self.omega = self.omega.min(bound);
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
        o.cap(3.0);
        assert_eq!(o.omega(), 3.0);
    }
}
