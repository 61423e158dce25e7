//! The vehicle's reference speed as an ABS unit estimates it: no sensor measures the speed
//! over ground, so the unit integrates the longitudinal accelerometer and pulls the estimate
//! up to the fastest wheel whenever that wheel reads faster, since a braked wheel never
//! outruns the car; while no wheel is braked (every pressure reading below a threshold, every
//! wheel turning with the car's acceleration) the wheels roll freely, and the estimate follows
//! them both ways. This is the wheel-speed-plus-acceleration scheme of production ABS as
//! described, for example, in U. Kiencke and L. Nielsen, *Automotive Control Systems*,
//! 2nd ed., Springer 2005 (the ABS chapter's reference velocity). Its error grows with the
//! accelerometer's uncalibrated bias times the time the wheels spend slipping.

/// The estimator's state.
#[derive(Clone, Debug)]
pub struct ReferenceSpeed {
    /// The estimate `v_ref`, m/s.
    v: f64,
    /// The rate at which a faster wheel pulls the estimate up, 1/s.
    gain: f64,
    /// The accelerometer's bias as learnt from the model's acceleration, m/s^2.
    bias: f64,
    /// Time constant of that learning, s.
    bias_filter: f64,
}

impl ReferenceSpeed {
    /// Starts at the speed `v0` the unit has been tracking while the car rolled; with
    /// `bias_filter > 0` (s) it learns the accelerometer's bias from a model acceleration.
    pub fn new(v0: f64, gain: f64, bias_filter: f64) -> Self {
        Self {
            v: v0,
            gain,
            bias: 0.0,
            bias_filter,
        }
    }

    /// One sample of period `dt`. With a `model` acceleration (the car's deceleration from the
    /// wheels' estimated tyre forces) the bias is learnt first,
    /// `b += (1 - e^(-dt / tau_b)) (a - model - b)`, and taken off: `v_p = v_ref + (a - b) dt`;
    /// then, when the fastest wheel reads `v_w > v_p` or every wheel is `free`,
    /// `v_ref = v_p + (1 - e^(-gain dt)) (v_w - v_p)`, else `v_ref = v_p`. Never below zero.
    pub fn update(&mut self, a: f64, v_wheel: f64, free: bool, dt: f64, model: Option<f64>) -> f64 {
        if let (Some(m), true) = (model, self.bias_filter > 0.0) {
            self.bias += (1.0 - libm::exp(-dt / self.bias_filter)) * (a - m - self.bias);
        }
        let predicted = self.v + (a - self.bias) * dt;
        let r = v_wheel - predicted;
        self.v = if r > 0.0 || free {
            predicted + (1.0 - libm::exp(-self.gain * dt)) * r
        } else {
            predicted
        }
        .max(0.0);
        self.v
    }

    /// The estimate, m/s.
    pub fn value(&self) -> f64 {
        self.v
    }

    /// The accelerometer bias learnt so far, m/s^2.
    pub fn bias(&self) -> f64 {
        self.bias
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_the_accelerometer_while_the_wheel_slips() {
        // True v = 25 - 8 t; the wheel at 15 % slip; the accelerometer exact.
        let mut r = ReferenceSpeed::new(25.0, 200.0, 0.0);
        for k in 1..=2000 {
            let t = k as f64 * 1e-3;
            r.update(-8.0, 0.85 * (25.0 - 8.0 * t), false, 1e-3, None);
        }
        assert!((r.value() - 9.0).abs() < 1e-9, "{}", r.value());
    }

    #[test]
    fn a_bias_drifts_at_its_rate_and_a_free_wheel_takes_it_back() {
        let mut r = ReferenceSpeed::new(25.0, 200.0, 0.0);
        // Reads 0.1 m/s^2 less deceleration than there is, for 1 s of slip.
        for k in 1..=1000 {
            let t = k as f64 * 1e-3;
            r.update(-8.0 + 0.1, 0.85 * (25.0 - 8.0 * t), false, 1e-3, None);
        }
        assert!((r.value() - 17.1).abs() < 1e-9, "{}", r.value());
        // A bias the other way drifts low, until the free-rolling wheel (now reading the
        // car's speed) pulls it up within a few samples.
        let mut r = ReferenceSpeed::new(17.0, 200.0, 0.0);
        for _ in 0..100 {
            r.update(-0.1, 17.0, false, 1e-3, None);
        }
        assert!((r.value() - 17.0).abs() < 0.01, "{}", r.value());
        // And a drift upward comes back down while the brake is released.
        let mut r = ReferenceSpeed::new(4.5, 200.0, 0.0);
        for _ in 0..100 {
            r.update(0.05, 3.75, true, 1e-3, None);
        }
        assert!((r.value() - 3.75).abs() < 0.01, "{}", r.value());
    }

    #[test]
    fn a_model_acceleration_teaches_the_bias_and_stops_the_drift() {
        // True v = 25 - 8 t, the accelerometer 0.3 m/s^2 off, the model exact: the bias is
        // learnt within a few time constants and the estimate ends near the truth, where
        // without the model it drifts by 0.3 m/s^2 x 2 s.
        let run = |tau: f64| {
            let mut r = ReferenceSpeed::new(25.0, 200.0, tau);
            for k in 1..=2000 {
                let t = k as f64 * 1e-3;
                r.update(-8.0 + 0.3, 0.85 * (25.0 - 8.0 * t), false, 1e-3, Some(-8.0));
            }
            r
        };
        let learnt = run(0.1);
        assert!((learnt.bias() - 0.3).abs() < 1e-6, "{}", learnt.bias());
        assert!((learnt.value() - 9.0).abs() < 0.05, "{}", learnt.value());
        let plain = run(0.0);
        assert!((plain.value() - 9.6).abs() < 1e-9, "{}", plain.value());
    }
}
