//! Tracking-lab presets with the report's numbers (section 4.4, Examples 1 and 2).

use super::approximator::{ApproximatorConfig, ApproximatorKind};
use super::config::*;
use super::controller::anti_windup::AntiWindup;
use crate::fuzzy::{FuzzyConfig, InputConfig};

fn labels(names: &[&str]) -> Option<Vec<String>> {
    Some(names.iter().map(|s| s.to_string()).collect())
}

/// The fuzzy sets standing in for the report's Figure 5 (not in its text): `x` has N and P,
/// complementary shoulders with breakpoints -1.5 and 1.5; `x'` has LN, MN, SN, SP, MP, LP, a
/// shoulder-triangle partition centred at -20, -5, -0.5, 0.5, 5, 20. Twelve rules.
pub fn figure5_sets() -> FuzzyConfig {
    FuzzyConfig {
        inputs: vec![
            InputConfig {
                name: "x".into(),
                domain: [-2.0, 2.0],
                centres: Some(vec![-1.5, 1.5]),
                sets: None,
                labels: labels(&["N", "P"]),
            },
            InputConfig {
                name: "x'".into(),
                domain: [-30.0, 30.0],
                centres: Some(vec![-20.0, -5.0, -0.5, 0.5, 5.0, 20.0]),
                sets: None,
                labels: labels(&["LN", "MN", "SN", "SP", "MP", "LP"]),
            },
        ],
    }
}

/// Example 1: controller I (27) on the electric drive (51), `g = 100` known, `eta = 0`.
pub fn example1() -> TrackingConfig {
    TrackingConfig {
        t_end: 10.0,
        dt: 2e-5,
        // 2,000 rows over the 10 s: the charts' resolution (a row every 5 ms, from the
        // dense output under the error-controlled method); the maxima use every step.
        record_every: 250,
        seed: 1,
        divergence_limit: 1e4,
        plant: PlantConfig {
            kind: PlantKind::ElectricDrive,
            j: 0.1,
            c_t: 10.0,
            cart_mass: 1.0,
            pole_mass: 0.1,
            half_length: 0.5,
            gravity: 9.8,
            x0: [0.0, 0.0],
            basis_theta: Vec::new(),
            basis_g: 100.0,
        },
        reference: ReferenceConfig {
            kind: ReferenceKind::Levels,
            amplitude: 1.5,
            period: 0.5,
            levels: Vec::new(),
            step_time: 0.0,
            omega: 1.0,
            sines: Vec::new(),
            model_wn: 20.0,
            model_zeta: 1.0,
        },
        disturbance: DisturbanceConfig {
            kind: DisturbanceKind::None,
            amplitude: 100.0,
            period: 0.01,
            omega: 10.0,
        },
        fuzzy: figure5_sets(),
        approximator: Default::default(),
        measurement: Default::default(),
        integrator: crate::integrator::IntegratorConfig::tracking(),
        controller: ControllerConfig {
            kind: ControllerKind::FuzzyKnownG,
            mu: 250.0,
            s: vec![40.0],
            gamma_f: 5000.0,
            gamma_g: 1000.0,
            theta_f_bounds: [-200.0, 200.0],
            theta_g_bounds: [50.0, 150.0],
            theta_f0: 0.0,
            theta_g0: 150.0,
            d_f: 50.0,
            d_g: 10.0,
            d: 100.0,
            eps1: 50.0,
            eps2: 50.0,
            eps3: 50.0,
            eps4: 50.0,
            g_lower: 50.0,
            u_max: None,
            anti_windup: Default::default(),
            mode: ControlMode::Continuous,
            ts: 1e-3,
        },
    }
}

/// Example 2: controller II (44), `f` and `g` unknown, `eta` random in `[-100, 100]` held 10 ms.
pub fn example2() -> TrackingConfig {
    let mut c = example1();
    c.disturbance.kind = DisturbanceKind::Random;
    let k = &mut c.controller;
    k.kind = ControllerKind::FuzzyUnknownG;
    k.eps2 = 100.0;
    c
}

/// Controller II on the inverted pendulum tracking `(pi/30) sin t`, with `g(x)` unknown.
///
/// Sets: `x` in N, Z, P centred at -0.2, 0, 0.2 rad; `x'` in N, Z, P at -0.5, 0, 0.5 rad/s
/// (nine rules). Bounds: `|theta_f| <= 20` (|f| < 8 for |x| < pi/6) and `theta_g` in
/// `[1, 2]` around `g(0) = 1.46`, with `g_lower = 1` (`g > 1.24` for `|x| <= pi/6`).
pub fn pendulum() -> TrackingConfig {
    let mut c = example1();
    c.plant.kind = PlantKind::InvertedPendulum;
    c.plant.x0 = [-std::f64::consts::PI / 60.0, 0.0];
    c.reference = ReferenceConfig {
        kind: ReferenceKind::Sine,
        amplitude: std::f64::consts::PI / 30.0,
        omega: 1.0,
        ..c.reference
    };
    c.fuzzy = FuzzyConfig {
        inputs: vec![
            InputConfig {
                name: "x".into(),
                domain: [-0.6, 0.6],
                centres: Some(vec![-0.2, 0.0, 0.2]),
                sets: None,
                labels: labels(&["N", "Z", "P"]),
            },
            InputConfig {
                name: "x'".into(),
                domain: [-2.0, 2.0],
                centres: Some(vec![-0.5, 0.0, 0.5]),
                sets: None,
                labels: labels(&["N", "Z", "P"]),
            },
        ],
    };
    c.disturbance.amplitude = 0.5;
    c.disturbance.period = 0.05;
    c.controller = ControllerConfig {
        kind: ControllerKind::FuzzyUnknownG,
        mu: 20.0,
        s: vec![10.0],
        gamma_f: 500.0,
        gamma_g: 50.0,
        theta_f_bounds: [-20.0, 20.0],
        theta_g_bounds: [1.0, 2.0],
        theta_f0: 0.0,
        theta_g0: 1.5,
        // The best fit's worst-case error of f over the sets' domains is 2.80 (Lawson's
        // algorithm, at least 2.79): d_f = 2 broke (21); 3 meets it (issue 24).
        d_f: 3.0,
        d_g: 0.3,
        d: 0.5,
        eps1: 1.0,
        eps2: 20.0,
        eps3: 20.0,
        eps4: 1.0,
        g_lower: 1.0,
        ..c.controller
    };
    c
}

/// `base` with a normalised Gaussian RBF network on a 3 x 4 grid over the fuzzy domains
/// (x at -2, 0, 2; x' at -30, -10, 10, 30): twelve units, as many as Example 1's rules.
///
/// Sized from the accuracy (21) needs, as Sanner and Slotine size theirs: f = -50 atan(5 x')
/// turns from -39 to +39 between x' = -0.2 and 0.2, and a normalised network turns between
/// two centres over about width^2 / spacing. With widths of one spacing (2, 20) the best fit's
/// worst-case error is 62 > d_f = 50 and (21) fails; widths (2, 2) turn it at x' = 0, midway
/// between -10 and 10, and bring it to 4.7 (docs/tracking-lab.md has the table).
fn with_rbf(mut c: TrackingConfig) -> TrackingConfig {
    c.approximator = ApproximatorConfig {
        kind: ApproximatorKind::Rbf,
        grid: vec![3, 4],
        widths: vec![2.0, 2.0],
        ..ApproximatorConfig::default()
    };
    c
}

/// Example 1 with the fuzzy system replaced by a 12-unit RBF network.
pub fn example1_rbf() -> TrackingConfig {
    with_rbf(example1())
}

/// Example 2 with the fuzzy system replaced by a 12-unit RBF network.
pub fn example2_rbf() -> TrackingConfig {
    with_rbf(example2())
}

/// Example 2 with a self-organising RBF network: two units at x = 0, x' = -1 and 1, either
/// side of the rest state where f turns, widths 2 rad and 1 rad/s; a new unit where the state
/// is more than five widths from every centre while |e| > 1e-4 rad, at most 24. (One unit at
/// the rest state, widths (1, 10) and one width apart, as before issue 24, left the best fit
/// 62.7 from f, above d_f = 50.)
pub fn example2_self_organising() -> TrackingConfig {
    let mut c = example2();
    c.approximator = ApproximatorConfig {
        kind: ApproximatorKind::SelfOrganising,
        centres: vec![vec![0.0, -1.0], vec![0.0, 1.0]],
        widths: vec![2.0, 1.0],
        max_units: 24,
        grow_distance: 5.0,
        grow_error: 1e-4,
        ..ApproximatorConfig::default()
    };
    c
}

/// A persistently exciting reference: `x_d = sin(1.3 t) + 0.8 sin(13 t) + 0.4 sin(29 t)`, which
/// visits every rule of the Figure 5 sets (|x'| up to about 23 rad/s).
fn rich_reference(c: &mut TrackingConfig) {
    c.reference.kind = ReferenceKind::Sines;
    c.reference.sines = vec![[1.0, 1.3], [0.8, 13.0], [0.4, 29.0]];
}

/// Example 1 for 20 s on the persistently exciting reference: `theta_f` converges towards
/// `theta*`.
pub fn convergence_rich() -> TrackingConfig {
    let mut c = example1();
    c.t_end = 20.0;
    c.record_every = 500;
    rich_reference(&mut c);
    c
}

/// Example 1 for 20 s on a slow sine (`0.5 sin(0.3 t)`): tracking is good but only the rules
/// near `x' = 0` are excited, and `theta_f` stays far from `theta*`.
pub fn convergence_poor() -> TrackingConfig {
    let mut c = example1();
    c.t_end = 20.0;
    c.record_every = 500;
    c.reference.kind = ReferenceKind::Sines;
    c.reference.sines = vec![[0.5, 0.3]];
    c
}

/// Theorem 1(ii): a plant whose `f` is exactly `theta_true^T xi` on the Figure 5 sets (the
/// drive's friction curve at the set centres, 10 higher for N and 10 lower for P), `g = 100`,
/// `eta = 0`, the exciting reference and `gamma_f = 5e4`: `e -> 0`.
pub fn theorem_ii() -> TrackingConfig {
    let mut c = convergence_rich();
    c.plant.kind = PlantKind::FuzzyBasis;
    c.plant.basis_theta = vec![
        87.9, 86.0, 69.5, -49.5, -66.0, -67.9, 67.9, 66.0, 49.5, -69.5, -86.0, -87.9,
    ];
    c.plant.basis_g = 100.0;
    c.controller.gamma_f = 5e4;
    // Its point is where theta ends after 20 s: ||theta - theta*|| is a small difference of
    // large parameters under a large gain, and sigma's errors add up in it. At 2e-5 (the
    // lab's is 1e-4) it ends 1.6 % from RK4 at dt/10, at 5e-6 within 0.5 % (11,320 steps
    // against RK4's 1,000,000; tests/integrator.rs).
    c.integrator.rtol = 5e-6;
    c
}

/// Example 1 from 0.5 rad off the reference, with eps1 = eps2 = 1000 so that k_s is small and
/// sigma decays at mu, like the first term of the bound (31): the envelope is nearly tight
/// through the transient.
pub fn envelope_tight() -> TrackingConfig {
    let mut c = example1();
    c.t_end = 2.0;
    c.plant.x0 = [0.5, 0.0];
    c.controller.eps1 = 1000.0;
    c.controller.eps2 = 1000.0;
    c.record_every = 50;
    c
}

/// `c` with the actuator limited to `|u| <= u_max` and the adaptation's protection `mode`.
fn limited(mut c: TrackingConfig, u_max: f64, mode: AntiWindup) -> TrackingConfig {
    c.controller.u_max = Some(u_max);
    c.controller.anti_windup = mode;
    c
}

/// Example 1 limited to |u| <= 6 (half the model-inverse peak of about 12.4 after each
/// reference step) with the laws as written: the parameters wind up.
pub fn example1_limited_off() -> TrackingConfig {
    limited(example1(), 6.0, AntiWindup::Off)
}

/// Example 1 limited to |u| <= 6, adaptation frozen while saturated.
pub fn example1_limited_freeze() -> TrackingConfig {
    limited(example1(), 6.0, AntiWindup::Freeze)
}

/// Example 1 limited to |u| <= 6, adaptation on the modified sliding variable.
pub fn example1_limited_modified() -> TrackingConfig {
    limited(example1(), 6.0, AntiWindup::Modified)
}

/// The pendulum limited to |u| <= 4 (its start asks for about 84) with the laws as written:
/// one long saturated transient winds the parameters up, and they decide the error after it.
pub fn pendulum_limited_off() -> TrackingConfig {
    limited(pendulum(), 4.0, AntiWindup::Off)
}

/// The pendulum limited to |u| <= 4, adaptation frozen while saturated.
pub fn pendulum_limited_freeze() -> TrackingConfig {
    limited(pendulum(), 4.0, AntiWindup::Freeze)
}

/// The pendulum limited to |u| <= 4, adaptation on the modified sliding variable.
pub fn pendulum_limited_modified() -> TrackingConfig {
    limited(pendulum(), 4.0, AntiWindup::Modified)
}

/// `c` measuring only the position: a 10 kHz encoder of 1e-4 rad with white noise of 1e-5
/// rad, Levant's differentiator with `L = 2000` (above the reference's |x''| of 1200), and
/// the epsilons ten times larger, so that `k_s` leaves the loop's bandwidth below the
/// estimator's.
fn estimated(mut c: TrackingConfig) -> TrackingConfig {
    use super::estimation::{EstimatorKind, MeasurementConfig, MeasurementKind};
    c.measurement = MeasurementConfig {
        kind: MeasurementKind::Position,
        estimator: EstimatorKind::Differentiator,
        period: 1e-4,
        resolution: 1e-4,
        noise: 1e-5,
        gain: 2000.0,
        settle_time: 0.5,
    };
    // Behind the estimator u is held between readings: the loop has no stiff sigma mode, the
    // integrator runs Dormand-Prince, and its steps are set by the sensor's period (one a
    // reading, 1e-4 s) whatever the tolerance, so the tight 1e-8 costs nothing (100,059 steps
    // against 100,001 at 2e-5) and keeps a reading one quantum either side of an encoder edge
    // where RK4 at dt/10 puts it (Example 2's max |e| 2.4 % off at 2e-5).
    c.integrator.rtol = 1e-8;
    c.integrator.atol = 1e-10;
    let k = &mut c.controller;
    k.eps1 *= 10.0;
    k.eps2 *= 10.0;
    k.eps3 *= 10.0;
    k.eps4 *= 10.0;
    c
}

/// Example 1 with the position measured by a noisy encoder and `x'` from the differentiator.
pub fn example1_estimated() -> TrackingConfig {
    estimated(example1())
}

/// Example 2 with the position measured by a noisy encoder and `x'` from the differentiator.
pub fn example2_estimated() -> TrackingConfig {
    estimated(example2())
}
