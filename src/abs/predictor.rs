//! Delay compensation (issue 11, part 3): a model-based prediction of the wheel over the
//! transport delay `T_d`, in front of the slip laws, in the manner of a Smith predictor. A
//! command issued now acts `T_d` later, so the law is given the wheel as it will be then.
//!
//! The commands of the last `T_d` are still in flight and known to the controller. Over the
//! next `T_d` the pressure follows the brake's lag `tau` towards a pressure command; under a
//! rate command (the fuzzy law's, through the valves) the valve rate `q` follows the lag
//! towards it and the pressure integrates `q`, the predictor keeping its own `q` from the
//! commands that have already arrived. The wheel obeys
//! `J omega' = F R - K_b P`. The tire force moves with the predicted slip along the local slope
//! `dF/dlambda`, which is estimated from successive samples and low-pass filtered, or, for
//! sensed signals, by a regression of the force on the slip over a window; the vehicle's
//! deceleration is held at its measured value. The pressure starts from the brake's model
//! driven by the commands that have arrived (as a Smith predictor runs its plant model), not
//! from the pressure reading, whose noise the prediction would carry over `T_d`. The
//! prediction runs one controller period at a time, with the lag's exact solution for a held
//! target.

use std::collections::VecDeque;

use super::brake::Command;
use super::controller::Measurement;

/// The prediction's state: the commands still in flight, oldest first.
#[derive(Clone, Debug)]
pub struct Predictor {
    /// Commands in flight: `T_d / period` of them.
    in_flight: VecDeque<Command>,
    /// The controller period, s.
    period: f64,
    /// The valve rate `q` the commands that arrived have built up, bar/s.
    q: f64,
    len: usize,
    /// `exp(-period / tau)`.
    decay: f64,
    /// Mean over a period of the lag's approach, `tau / period (1 - decay)`.
    mean: f64,
    /// The last (slip, tire force) seen, and the filtered slope dF/dlambda.
    last: Option<(f64, f64)>,
    slope: f64,
    /// The slope assumed before any sample, per newton of normal load.
    prior: f64,
    /// The regression's window, s (0: successive differences), and its exponentially
    /// weighted means of slip and force and (co)variances `[lambda, F, var lambda, cov]`.
    window: f64,
    stats: [f64; 4],
    /// The pressure the arrived commands have built in the brake's model, bar, and the
    /// driver's pressure that caps it.
    p_model: f64,
    driver: f64,
}

/// Least variance of the slip over the regression's window before its slope is used (a slip
/// spread of 0.01): a steady slip says nothing about the curve's slope.
const SLOPE_MIN_VARIANCE: f64 = 1e-4;

impl Predictor {
    /// A prediction over `delay` for a controller of sample `period` and a brake of lag `lag`;
    /// the in-flight commands start at `initial`, and the slope dF/dlambda at `prior` times
    /// the normal load until the samples estimate it, by successive differences (`window` 0)
    /// or by a regression over `window` seconds.
    pub fn new(delay: f64, period: f64, lag: f64, initial: f64, prior: f64, window: f64) -> Self {
        let len = (delay / period).round() as usize;
        let decay = libm::exp(-period / lag);
        Self {
            in_flight: std::iter::repeat_n(Command::Pressure(initial), len).collect(),
            period,
            q: 0.0,
            len,
            decay,
            mean: lag / period * (1.0 - decay),
            last: None,
            slope: 0.0,
            prior,
            window,
            stats: [0.0; 4],
            p_model: 0.0,
            driver: f64::INFINITY,
        }
    }

    /// The measurement `m` carried `T_d` ahead: wheel speed, slip, slip rate, pressure, tire
    /// force and vehicle speed as they will be when a command issued now takes effect. Each
    /// call also updates the slope estimate from `m`.
    pub fn predict(&mut self, m: &Measurement) -> Measurement {
        self.predict_on(m, None)
    }

    /// [`Self::predict`] along a friction curve the law believes, `mu(lambda)` (an identified
    /// surface or a fitted Burckhardt curve), when it has one: the predicted force moves by
    /// `N (mu(lambda) - mu(lambda_0))` from the measured one instead of along the local slope,
    /// so a slip predicted past the curve's peak is predicted to lose force, as it will.
    pub fn predict_on(
        &mut self,
        m: &Measurement,
        curve: Option<&dyn Fn(f64) -> f64>,
    ) -> Measurement {
        let h = m.period;
        self.driver = m.driver;
        let force0 = m.tire_force();
        if self.last.is_none() {
            self.slope = self.prior * m.normal_load;
        }
        if self.window > 0.0 {
            self.regress(m.slip, force0, h);
        } else if let Some((l0, f0)) = self.last {
            let dl = m.slip - l0;
            if dl.abs() > 1e-4 {
                let s = (force0 - f0) / dl;
                self.slope += 0.2 * (s - self.slope);
            }
        }
        self.last = Some((m.slip, force0));
        if self.len == 0 {
            return *m; // nothing in flight: the wheel acts on the command now
        }
        let mut force = force0;
        let (mut p, mut omega, mut v, mut q) = (self.p_model, m.omega, m.v, self.q);
        for &command in &self.in_flight {
            let p_mean = match command {
                Command::Pressure(target) => {
                    let target = target.clamp(0.0, m.driver);
                    // Over a period P(s) = target + (P - target) exp(-s / tau): its mean and
                    // its end; the valve rate decays.
                    let mean = target + (p - target) * self.mean;
                    p = target + (p - target) * self.decay;
                    q *= self.decay;
                    mean
                }
                Command::Rate(r) => {
                    // q(s) = r + (q - r) exp(-s / tau); P grows by its integral, h (r + (q - r)
                    // mean), and over the period P averages P + r h / 2 + (q - r) tau (1 -
                    // mean) (within the pressure's limits).
                    let tau = h * self.mean / (1.0 - self.decay);
                    let avg = p + 0.5 * r * h + (q - r) * tau * (1.0 - self.mean);
                    p = (p + h * (r + (q - r) * self.mean)).clamp(0.0, m.driver);
                    q = r + (q - r) * self.decay;
                    avg.clamp(0.0, m.driver)
                }
            };
            omega += h * (force * m.radius - m.gain * p_mean) / m.inertia;
            v = (v + h * m.v_dot).max(0.0);
            let slip = if v > 0.0 {
                1.0 - omega * m.radius / v
            } else {
                0.0
            };
            force = match curve {
                Some(mu) => force0 + m.normal_load * (mu(slip) - mu(m.slip)),
                None => force0 + self.slope * (slip - m.slip),
            };
        }
        let omega = omega.max(0.0);
        let omega_dot = (force * m.radius - m.gain * p) / m.inertia;
        let slip = if v > 0.0 {
            (1.0 - omega * m.radius / v).clamp(0.0, 1.0)
        } else {
            0.0
        };
        Measurement {
            v,
            omega,
            omega_dot,
            slip,
            slip_rate: ((1.0 - slip) * m.v_dot - m.radius * omega_dot) / v.max(0.1),
            pressure: p,
            ..*m
        }
    }

    /// The slope as the regression of the force on the slip over the window: exponentially
    /// weighted means and (co)variances, `dF/dlambda = cov(lambda, F) / var(lambda)` once the
    /// slip has spread enough.
    fn regress(&mut self, slip: f64, force: f64, h: f64) {
        let w = 1.0 - libm::exp(-h / self.window);
        let [ml, mf, vl, c] = &mut self.stats;
        if self.last.is_none() {
            (*ml, *mf) = (slip, force);
        }
        let (dl, df) = (slip - *ml, force - *mf);
        *ml += w * dl;
        *mf += w * df;
        *vl = (1.0 - w) * (*vl + w * dl * dl);
        *c = (1.0 - w) * (*c + w * dl * df);
        if *vl > SLOPE_MIN_VARIANCE {
            self.slope = *c / *vl;
        }
    }

    /// The pressure the commands that have arrived built in the brake's model, bar: what a
    /// unit without a pressure sensor reads.
    pub fn modelled_pressure(&self) -> f64 {
        self.p_model
    }

    /// Notes the command just issued: it joins the commands in flight, and the oldest
    /// arrives at the brake (its valve rate, for a rate command, builds up over the period)
    /// and moves the brake's model over the period.
    pub fn push(&mut self, command: Command) {
        let arrived = if self.len == 0 {
            command
        } else {
            self.in_flight.push_back(command);
            self.in_flight.pop_front().unwrap_or(command)
        };
        self.p_model = match arrived {
            Command::Pressure(target) => {
                let target = target.clamp(0.0, self.driver);
                target + (self.p_model - target) * self.decay
            }
            Command::Rate(r) => (self.p_model + self.period * (r + (self.q - r) * self.mean))
                .clamp(0.0, self.driver),
        };
        self.q = match arrived {
            Command::Pressure(_) => self.q * self.decay,
            Command::Rate(r) => r + (self.q - r) * self.decay,
        };
    }
}

#[cfg(test)]
mod tests {
    use super::super::controller::test_support::wheel;
    use super::*;

    #[test]
    fn with_no_delay_the_measurement_is_unchanged() {
        let mut p = Predictor::new(0.0, 1e-3, 0.01, 0.0, 0.0, 0.0);
        let m = wheel(20.0, 0.1);
        let q = p.predict(&m);
        assert_eq!(q.omega, m.omega);
        assert_eq!(q.pressure, m.pressure);
        assert!((q.slip - m.slip).abs() < 1e-12);
    }

    #[test]
    fn the_tire_force_follows_the_estimated_slope() {
        // Samples along F = 4000 + 20000 lambda: the slope is learnt, and a predicted rise of
        // the slip raises the predicted force by slope times the rise.
        let mut p = Predictor::new(0.02, 1e-3, 0.01, 0.0, 0.0, 0.0);
        let mut m = wheel(20.0, 0.1);
        m.omega_dot = 0.0;
        for k in 0..200 {
            m.slip = 0.05 + 0.001 * (k % 50) as f64;
            m.omega = (1.0 - m.slip) * m.v / m.radius;
            m.pressure = (4000.0 + 20000.0 * m.slip) * m.radius / m.gain;
            let q = p.predict(&m);
            // A little more pressure than the balance in flight: the slip rises a little.
            p.push(Command::Pressure(1.05 * m.pressure));
            if k > 150 {
                let rise = q.slip - m.slip;
                let want = m.tire_force() + 20000.0 * rise;
                assert!(
                    (q.tire_force() - want).abs() < 0.02 * want,
                    "{} {want}",
                    q.tire_force()
                );
            }
        }
    }

    #[test]
    fn the_pressure_follows_the_lag_and_the_wheel_its_balance() {
        // 20 ms of commands at 80 bar from a measured 20 bar, lag 10 ms: the exact lag gives
        // P = 80 - 60 exp(-2). The wheel integrates F R - K_b P with F held.
        let (delay, period, lag) = (0.02, 1e-3, 0.01);
        let mut p = Predictor::new(delay, period, lag, 0.0, 0.0, 0.0);
        for _ in 0..20 {
            p.push(Command::Pressure(80.0));
        }
        let mut m = wheel(20.0, 0.1);
        m.pressure = 20.0;
        m.driver = 150.0;
        p.p_model = 20.0; // the brake's model at the measured pressure
        let q = p.predict(&m);
        let want_p = 80.0 - 60.0 * (-2.0f64).exp();
        assert!(
            (q.pressure - want_p).abs() < 1e-9,
            "{} {want_p}",
            q.pressure
        );
        // The integral of P over 20 ms: 80 T - 60 tau (1 - exp(-2)).
        let int_p = 80.0 * delay - 60.0 * lag * (1.0 - (-2.0f64).exp());
        let f = m.tire_force();
        let want_omega = m.omega + (f * m.radius * delay - m.gain * int_p) / m.inertia;
        assert!((q.omega - want_omega).abs() < 1e-9 * want_omega.abs().max(1.0));
        assert!((q.v - (m.v + m.v_dot * delay)).abs() < 1e-12);
        // No slope estimated yet (one sample): the predicted tire force is the measured one.
        assert!((q.tire_force() - f).abs() < 1e-9 * f.abs());
        // Commands above the driver's demand are limited to it, as the brake limits them.
        m.driver = 50.0;
        assert!(p.predict(&m).pressure < 50.0);
    }

    #[test]
    fn a_rate_command_builds_the_valve_rate_and_the_pressure_integrates_it() {
        // 20 ms of +1000 bar/s from q = 0 and 20 bar, lag 10 ms: q(s) = 1000 (1 - e^(-s/tau)),
        // so P rises by 1000 (T - tau (1 - e^(-2))).
        let (delay, period, lag) = (0.02, 1e-3, 0.01);
        let mut p = Predictor::new(delay, period, lag, 0.0, 0.0, 0.0);
        for _ in 0..20 {
            p.push(Command::Rate(1000.0));
        }
        let mut m = wheel(20.0, 0.1);
        m.pressure = 20.0;
        m.driver = 150.0;
        // The rates have not arrived yet (the queue held pressures of 0): q decayed to 0.
        p.p_model = 20.0;
        let q = p.predict(&m);
        let want = 20.0 + 1000.0 * (delay - lag * (1.0 - (-2.0f64).exp()));
        assert!((q.pressure - want).abs() < 1e-9, "{} {want}", q.pressure);
        // Once they arrive, the predictor's own q carries them on.
        for _ in 0..20 {
            p.push(Command::Rate(0.0));
        }
        // The arrived rates moved the brake's model by the first prediction's rise.
        assert!((p.p_model - want).abs() < 1e-9, "{} {want}", p.p_model);
        p.p_model = 20.0;
        let q = p.predict(&m);
        // q at the start = 1000 (1 - e^(-2)); then zero commands: P rises by q tau (1 - e^(-2)).
        let q0 = 1000.0 * (1.0 - (-2.0f64).exp());
        let want = 20.0 + q0 * lag * (1.0 - (-2.0f64).exp());
        assert!((q.pressure - want).abs() < 1e-9, "{} {want}", q.pressure);
    }

    #[test]
    fn the_slope_regression_finds_a_noisy_curve_s_slope() {
        // Samples along F = 4000 + 20000 lambda with force noise of 200 N, the slip sweeping
        // 0.05 to 0.10: successive differences scatter, the 30 ms regression does not.
        let slope = |window: f64| {
            let mut p = Predictor::new(0.02, 1e-3, 0.01, 0.0, 0.0, window);
            let mut m = wheel(20.0, 0.1);
            m.omega_dot = 0.0;
            let mut worst: f64 = 0.0;
            for k in 0..400 {
                m.slip = 0.075 + 0.025 * (k as f64 * 0.2).sin();
                let noise = 200.0 * crate::rng::normal(3, 0, k as u64);
                m.pressure = (4000.0 + 20000.0 * m.slip + noise) * m.radius / m.gain;
                p.predict(&m);
                if k >= 300 {
                    worst = worst.max((p.slope - 20000.0).abs() / 20000.0);
                }
            }
            worst
        };
        assert!(slope(0.03) < 0.1, "regression: {}", slope(0.03));
        assert!(slope(0.0) > 0.3, "differences: {}", slope(0.0));
    }
}
