//! The baseline yaw controller: PID on the yaw-rate error `e = r - r_ref`,
//! `M_z = -(k_p e + k_i int e + k_d e')`, the derivative of the measured error filtered over
//! `tau_d`, the integral frozen while the command is beyond the actuator's limit (anti-windup).

/// The PID law's state.
#[derive(Clone, Debug, PartialEq)]
pub struct YawPid {
    /// Gains `k_p` (N m per rad/s), `k_i` (N m per rad), `k_d` (N m per rad/s^2).
    pub gains: [f64; 3],
    /// The derivative's filter time constant, s.
    pub tau_d: f64,
    /// The actuator's limit, N m.
    pub m_max: f64,
    integral: f64,
    last_e: Option<f64>,
    e_dot: f64,
}

impl YawPid {
    /// The law at rest.
    pub fn new(gains: [f64; 3], tau_d: f64, m_max: f64) -> Self {
        Self {
            gains,
            tau_d,
            m_max,
            integral: 0.0,
            last_e: None,
            e_dot: 0.0,
        }
    }

    /// The moment for the error `e` after a sample of `dt`, N m (before the limit).
    pub fn moment(&mut self, e: f64, dt: f64) -> f64 {
        let [kp, ki, kd] = self.gains;
        if let Some(last) = self.last_e {
            let raw = (e - last) / dt;
            self.e_dot += (1.0 - libm::exp(-dt / self.tau_d)) * (raw - self.e_dot);
        }
        self.last_e = Some(e);
        let trial = self.integral + e * dt;
        let m = -(kp * e + ki * trial + kd * self.e_dot);
        // Anti-windup: the integral grows only while the command is within the limit or the
        // error would bring it back.
        if m.abs() <= self.m_max || (m > 0.0) != (e * ki < 0.0) {
            self.integral = trial;
        }
        m
    }

    /// `int e`, rad.
    pub fn integral(&self) -> f64 {
        self.integral
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn proportional_integral_and_derivative_terms() {
        let mut p = YawPid::new([1000.0, 500.0, 0.0], 0.01, 1e9);
        // A constant error: -kp e - ki e t.
        let mut m = 0.0;
        for _ in 0..100 {
            m = p.moment(0.1, 0.01);
        }
        assert!((m - -(100.0 + 500.0 * 0.1 * 1.0)).abs() < 1e-9, "{m}");
        // A ramp e = t: the filtered derivative reaches 1.
        let mut d = YawPid::new([0.0, 0.0, 10.0], 0.01, 1e9);
        for k in 0..200 {
            m = d.moment(k as f64 * 0.001, 0.001);
        }
        assert!((m + 10.0).abs() < 1e-6, "{m}");
    }

    #[test]
    fn the_integral_stops_growing_at_the_limit() {
        let mut p = YawPid::new([0.0, 1000.0, 0.0], 0.01, 50.0);
        for _ in 0..1000 {
            p.moment(0.1, 0.01);
        }
        // 50 N m at ki 1000 is an integral of 0.05: it stops one sample past it.
        assert!(
            p.integral() <= 0.05 + 0.1 * 0.01 + 1e-12,
            "{}",
            p.integral()
        );
    }
}
