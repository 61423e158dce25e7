//! The discrete VSS lab's claims (issue 4 section 5), each checked on its preset.

use serde_json::json;
use smclab::shell::config::{set_path, LabConfig};
use smclab::vss::{VssConfig, VssSim, VssSummary};

fn config(name: &str, edits: &[(&str, serde_json::Value)]) -> Result<VssConfig, String> {
    let mut v = smclab::shell::presets::find(name)
        .expect("preset")
        .config
        .to_value();
    for (p, val) in edits {
        set_path(&mut v, p, val.clone()).map_err(|e| e.to_string())?;
    }
    match LabConfig::from_value(v).map_err(|e| e.to_string())? {
        LabConfig::Vss(c) => Ok(c),
        other => panic!("not a VSS preset: {other:?}"),
    }
}

fn run(name: &str, edits: &[(&str, serde_json::Value)]) -> (VssSim, VssSummary) {
    let mut sim = VssSim::new(&config(name, edits).unwrap()).expect("valid");
    sim.run();
    let s = sim.summary();
    (sim, s)
}

fn column<'a>(sim: &'a VssSim, name: &str) -> &'a [f64] {
    sim.trace().column_by_name(name).unwrap()
}

#[test]
fn equivalent_control_reaches_in_one_step_and_stays_with_a_linear_law() {
    for plant in smclab::vss::presets::PLANTS {
        let (sim, s) = run(&format!("vss-{plant}-eq"), &[]);
        let sigma = column(&sim, "sigma");
        assert!(sigma[0].abs() > 0.1);
        assert_eq!(s.reaching_step, Some(1), "{plant}");
        for (k, v) in sigma.iter().enumerate().skip(1) {
            assert!(v.abs() < 1e-12 * sigma[0].abs(), "{plant}: sigma_{k} = {v}");
        }
        // On the surface u_k = -(S B)^-1 S A x_k is one fixed row times x_k: linear in x.
        let surface = s.surface.vector().unwrap();
        let n = surface.len();
        let xs: Vec<&[f64]> = (1..=n).map(|i| column(&sim, &format!("x{i}"))).collect();
        let u = column(&sim, "u");
        let sa: Vec<f64> = (0..n)
            .map(|j| (0..n).map(|i| surface[i] * s.a_discrete[i][j]).sum())
            .collect();
        for k in 1..u.len() - 1 {
            let lin: f64 = -(0..n).map(|j| sa[j] * xs[j][k]).sum::<f64>() / s.sb.scalar().unwrap();
            assert!(
                (u[k] - lin).abs() <= 1e-9 * (1.0 + lin.abs()),
                "{plant} k={k}"
            );
        }
    }
}

#[test]
fn gao_band_holds_after_the_first_crossing_and_the_crossing_matches_the_recursion() {
    for plant in smclab::vss::presets::PLANTS {
        let (sim, s) = run(&format!("vss-{plant}-gao"), &[]);
        let (q, eps, t) = (5.0, 1.0, 0.01);
        let band = eps * t / (1.0 - q * t);
        assert!((s.band_halfwidth_predicted.unwrap() - band).abs() < 1e-15);
        let sigma = column(&sim, "sigma");
        let crossing = (1..sigma.len())
            .find(|&k| sigma[k] * sigma[0] <= 0.0)
            .unwrap();
        for (k, v) in sigma.iter().enumerate().skip(crossing) {
            assert!(
                v.abs() <= band * (1.0 + 1e-9),
                "{plant}: |sigma_{k}| = {v} > {band}"
            );
        }
        // The law's own recursion s_{k+1} = (1 - qT) s_k - eps T sgn(s_k) from sigma_0.
        let (mut r, mut k) = (sigma[0], 0);
        while r * sigma[0] > 0.0 {
            r = (1.0 - q * t) * r - eps * t * r.signum();
            k += 1;
        }
        assert_eq!(crossing, k, "{plant}");
        assert_eq!(s.first_crossing_step, Some(k));
        // A period-2 zig-zag settles in the band.
        let tail = &sigma[sigma.len() - 10..];
        assert!(
            tail.windows(2).all(|w| w[0] * w[1] < 0.0),
            "{plant}: {tail:?}"
        );
    }
}

#[test]
fn sampled_sign_band_shrinks_in_proportion_to_the_period() {
    for plant in smclab::vss::presets::PLANTS {
        let name = format!("vss-{plant}-sign");
        let band = |t: f64| {
            let steps = (4.0 / t).round() as usize;
            let s = run(&name, &[("period", json!(t)), ("steps", json!(steps))]).1;
            s.band_halfwidth_measured.unwrap()
        };
        let (b1, b2) = (band(0.01), band(0.005));
        let ratio = b1 / b2;
        assert!(
            (ratio - 2.0).abs() <= 0.4,
            "{plant}: band {b1} at T, {b2} at T/2, ratio {ratio}"
        );
    }
}

#[test]
fn continuous_equivalent_control_never_reaches_and_switching_does() {
    for plant in smclab::vss::presets::PLANTS {
        let name = format!("vss-{plant}-eq");
        let cfg = config(&name, &[]).unwrap();
        let (sim, s) = run(&name, &[]);
        assert!(
            s.sigma_drift.unwrap() <= 1e-9,
            "{plant}: drift {}",
            s.sigma_drift.unwrap()
        );
        let c = sim.continuous_trace().unwrap();
        let eq = c.column_by_name("eq_sigma").unwrap();
        let sigma0 = s.sigma0.scalar().unwrap();
        assert!(eq.iter().all(|v| (v - sigma0).abs() <= 1e-9));
        // sigma' = -k (S B_c) sgn(sigma): zero at |sigma_0| / (k |S B_c|), then held there.
        let k = cfg.continuous.k;
        let sbc = 1.0; // every preset plant has S B_c = 1 by Ackermann's formula
        let expect = sigma0.abs() / (k * sbc);
        let t_reach = s.reaching_time_s.unwrap();
        assert!(
            (t_reach - expect).abs() < 0.01,
            "{plant}: reached at {t_reach}, expected {expect}"
        );
        let t = c.column_by_name("t").unwrap();
        let sw = c.column_by_name("sw_sigma").unwrap();
        let h = cfg.period / cfg.continuous.substeps as f64;
        for (ti, v) in t.iter().zip(sw) {
            if *ti > t_reach {
                assert!(v.abs() <= 2.0 * k * h, "{plant}: sigma {v} at {ti}");
            }
        }
    }
}

#[test]
fn bad_matrices_and_surfaces_give_named_errors() {
    type Case<'a> = (&'a str, &'a [(&'a str, serde_json::Value)], &'a str);
    let cases: &[Case] = &[
        (
            "vss-double-integrator-eq",
            &[
                ("plant.discrete", json!(true)),
                ("continuous.enabled", json!(false)),
                ("surface.s", json!([1.0, 0.0])),
            ],
            "surface.s must make S B invertible, got S B = 0",
        ),
        (
            "vss-double-integrator-sign",
            &[("surface.s", json!([1.0, 0.0]))],
            "surface.s must make S B_c invertible",
        ),
        (
            "vss-double-integrator-eq",
            &[("plant.discrete", json!(true))],
            "continuous.enabled must be false",
        ),
        (
            "vss-double-integrator-eq",
            &[("plant.a", json!([[0.0, 1.0]]))],
            "plant.a must be a square matrix",
        ),
        (
            "vss-double-integrator-eq",
            &[("plant.a", json!([[0.0, 1.0], [0.0]]))],
            "plant.a must be a square matrix",
        ),
        (
            "vss-double-integrator-eq",
            &[("plant.b", json!([0.0, 1.0, 2.0]))],
            "plant.b must have 2 entries",
        ),
        (
            "vss-dc-motor-gao",
            &[("x0", json!([1.0, 0.0]))],
            "x0 must have 3 entries",
        ),
        (
            "vss-dc-motor-gao",
            &[("controller.q", json!(200.0))],
            "controller.q must satisfy 1 - q T > 0",
        ),
        (
            "vss-dc-motor-gao",
            &[("surface.sliding_poles", json!([-1.0]))],
            "surface.sliding_poles must list n - 1 = 2 poles",
        ),
        (
            "vss-unstable3-sign",
            &[("plant.discrete", json!(true))],
            "controller.kind must be equivalent or gao",
        ),
    ];
    for (name, edits, want) in cases {
        let got = match config(name, edits) {
            Err(e) => e,
            Ok(c) => VssSim::new(&c).expect_err("must be rejected").to_string(),
        };
        assert!(got.starts_with(want), "got `{got}`, want `{want}`");
    }
    // Non-finite entries, through the JSON path: a string is not a number.
    let e = config("vss-double-integrator-eq", &[("plant.a.0.1", json!("x"))]).unwrap_err();
    assert!(e.starts_with("plant.a"), "{e}");
    let mut c = config("vss-double-integrator-eq", &[]).unwrap();
    c.plant.a[1][0] = f64::NAN;
    assert_eq!(
        VssSim::new(&c).unwrap_err().to_string(),
        "plant.a.1.0 must be finite, got NaN"
    );
}

#[test]
fn kotta_interval_closes_in_on_u_eq_near_the_surface() {
    let (sim, _) = run("vss-double-integrator-gao", &[]);
    let (lo, hi, ueq, sigma) = (
        column(&sim, "kotta_lo"),
        column(&sim, "kotta_hi"),
        column(&sim, "u_eq"),
        column(&sim, "sigma"),
    );
    for k in 0..lo.len() {
        assert!(lo[k] <= ueq[k] && ueq[k] <= hi[k]);
    }
    let width = |k: usize| hi[k] - lo[k];
    assert!(width(lo.len() - 1) < 0.01 * width(0));
    // The width is 2 |sigma| / |S B|: proportional to the distance to the surface.
    assert!((width(0) / width(20) - sigma[0].abs() / sigma[20].abs()).abs() < 1e-9);
}

#[test]
fn a_matched_disturbance_keeps_gao_near_the_surface_and_the_limit_bounds_u() {
    let edits = [
        ("disturbance.kind", json!("random")),
        ("disturbance.amplitude", json!(0.001)),
        ("controller.u_max", json!(5.0)),
    ];
    let (_, s) = run("vss-double-integrator-gao", &edits);
    assert!(s.max_abs_u <= 5.0);
    assert!(s.reaching_step.is_some());
    let last = s.sigma_final.scalar().unwrap();
    assert!(last.abs() < 0.05, "{last}");
}

#[test]
fn a_singular_s_b_c_leaves_the_continuous_companion_out_and_the_discrete_law_runs() {
    // Issue 24, item 10: S = [1, 0] on the double integrator has S B_c = 0 but S B_d = T^2/2,
    // so u_eq (4) is defined and reaches the surface in one step; the companion's u_eq(t) (7)
    // is not, and it is left out with the reason instead of ending the run after one step.
    let (sim, s) = run(
        "vss-double-integrator-eq",
        &[("surface.s", serde_json::json!([1.0, 0.0]))],
    );
    assert_eq!(s.outcome, smclab::outcome::Outcome::Completed);
    assert_eq!(s.steps, 400);
    assert_eq!(s.continuous_outcome, None);
    let why = s.continuous_left_out.expect("a reason");
    assert!(why.contains("S B_c") && why.contains("singular"), "{why}");
    let sb = s.sb.scalar().unwrap();
    assert!((sb - 0.01f64.powi(2) / 2.0).abs() < 1e-15, "{sb}");
    assert_eq!(s.reaching_step, Some(1));
    assert!(sim.continuous_trace().is_none());
    // The sampling zero at -1: u_eq rings from step to step (alternating sign).
    let u = column(&sim, "u");
    assert!(u[5] * u[6] < 0.0 && u[6] * u[7] < 0.0, "{:?}", &u[..8]);
    // A nearly singular S B_c lets the companion run until it leaves its range: that ends
    // the companion, named in its own outcome, never the discrete law.
    let (_, s) = run(
        "vss-double-integrator-eq",
        &[("surface.s", serde_json::json!([1.0, 1e-8]))],
    );
    assert_eq!(s.outcome, smclab::outcome::Outcome::Completed);
    assert_eq!(s.steps, 400);
    match s.continuous_outcome {
        Some(smclab::outcome::Outcome::Diverged { variable, .. }) => {
            assert!(variable.starts_with("continuous"), "{variable}")
        }
        other => panic!("{other:?}"),
    }
    // A run with a regular S B_c reports its companion completed.
    let s = run("vss-double-integrator-eq", &[]).1;
    assert_eq!(
        s.continuous_outcome,
        Some(smclab::outcome::Outcome::Completed)
    );
    assert_eq!(s.continuous_left_out, None);
}

/// Issue 24, item 11: the equivalent control (4) in matrix form, u_eq = -(S B)^-1 S A x,
/// puts every component of sigma on zero in one step on the two-input plant, and the
/// continuous u_eq(t) keeps sigma where it starts while the switching run reaches zero at
/// max_i |sigma_i(0)| / k (each sigma_i' = -k sgn(sigma_i)).
#[test]
fn two_inputs_the_equivalent_control_zeroes_both_sigmas_in_one_step() {
    let (sim, s) = run("vss-two-input-eq", &[]);
    assert_eq!(s.inputs, 2);
    assert_eq!(s.reaching_step, Some(1));
    let sigma0 = s.sigma0.vector().unwrap().to_vec();
    let size0 = sigma0.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    for name in ["sigma1", "sigma2"] {
        let sigma = column(&sim, name);
        for (k, v) in sigma.iter().enumerate().skip(1) {
            assert!(v.abs() < 1e-12 * size0, "{name}_{k} = {v}");
        }
    }
    // S B = I for the regular-form surface on (A_c, B_c); the discrete S B is near T I.
    let sb = s.sb.rows().unwrap();
    assert!(
        (sb[0][0] - 0.01).abs() < 2e-4 && sb[0][1].abs() < 1e-5,
        "{sb:?}"
    );
    assert!(column(&sim, "u1").len() == 401 && column(&sim, "u2").len() == 401);
    assert!(s.sigma_drift.unwrap() <= 1e-9, "{:?}", s.sigma_drift);
    let t = s.reaching_time_s.unwrap();
    assert!(
        (t - size0 / 1.0).abs() < 0.01,
        "reached at {t}, expected {size0}"
    );
    // The sliding motion has the placed poles: on S x = 0, p1' = -2 p1 and p2' = -3 p2 (the
    // regular form decouples the two carts here), so from k = 1 p1 falls by e^(-2 T) a step
    // and p2 by e^(-3 T), to the discretisation's O(T^2).
    let (p1, p2) = (column(&sim, "x1"), column(&sim, "x3"));
    for k in 5..50 {
        assert!((p1[k + 1] / p1[k] - (-0.02f64).exp()).abs() < 1e-3, "k {k}");
        assert!((p2[k + 1] / p2[k] - (-0.03f64).exp()).abs() < 1e-3, "k {k}");
    }
}

/// Gao's law per component: each sigma_i follows its own recursion from sigma_i(0), the
/// run counts the crossing when the last component has crossed, and after it every
/// component stays in the band eps T / (1 - q T).
#[test]
fn two_inputs_gao_holds_each_component_in_the_band() {
    let (sim, s) = run("vss-two-input-gao", &[]);
    let (q, eps, t) = (5.0, 1.0, 0.01);
    let band = eps * t / (1.0 - q * t);
    let mut last = 0;
    for (i, name) in ["sigma1", "sigma2"].into_iter().enumerate() {
        let sigma = column(&sim, name);
        let s0 = s.sigma0.vector().unwrap()[i];
        assert!((sigma[0] - s0).abs() < 1e-15);
        let (mut r, mut k) = (s0, 0);
        while r * s0 > 0.0 {
            r = (1.0 - q * t) * r - eps * t * r.signum();
            k += 1;
        }
        let crossing = (1..sigma.len()).find(|&j| sigma[j] * s0 <= 0.0).unwrap();
        assert_eq!(crossing, k, "{name}");
        for (j, v) in sigma.iter().enumerate().skip(crossing) {
            assert!(v.abs() <= band * (1.0 + 1e-9), "{name}_{j} = {v}");
        }
        last = last.max(k);
    }
    assert_eq!(s.first_crossing_step, Some(last));
    assert!(s.band_halfwidth_measured.unwrap() <= band * (1.0 + 1e-9));
    assert!((s.band_halfwidth_predicted.unwrap() - band).abs() < 1e-15);
}

#[test]
fn two_inputs_bad_shapes_and_a_singular_s_b_give_named_errors() {
    type Case<'a> = (&'a [(&'a str, serde_json::Value)], &'a str);
    let cases: &[Case] = &[
        (
            &[(
                "surface.s",
                json!([[1.0, 0.0, 0.0, 0.0], [2.0, 0.0, 0.0, 0.0]]),
            )],
            "surface.s must make the m x m S B invertible, got S B = [[",
        ),
        (
            &[("surface.s", json!([1.0, 0.0, 0.0, 0.0]))],
            "surface.s must have m = 2 rows of n = 4 entries (one per input), got one row",
        ),
        (
            &[("surface.s", json!([[1.0, 0.0, 0.0, 0.0]]))],
            "surface.s must have m = 2 rows (one per input), got 1",
        ),
        (
            &[("surface.s", json!([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0]]))],
            "surface.s.1 must have 4 entries",
        ),
        (
            &[(
                "plant.b",
                json!([[0.0, 0.0], [1.0], [0.0, 0.0], [0.0, 2.0]]),
            )],
            "plant.b.1 must have 2 entries (one per input, as row 0), got 1",
        ),
        (
            &[("plant.b", json!([[0.0, 0.0], [1.0, 0.0]]))],
            "plant.b must have 4 rows (the state dimension), got 2",
        ),
        (
            &[("plant.b", json!(vec![vec![1.0, 0.0, 0.0, 0.0, 0.0]; 4]))],
            "plant.b must have 1 to n = 4 columns (one per input), got 5",
        ),
        (
            &[("surface.sliding_poles", json!([-1.0]))],
            "surface.sliding_poles must list n - m = 2 poles, got 1",
        ),
        (
            &[(
                "plant.b",
                json!([[0.0, 0.0], [1.0, 2.0], [0.0, 0.0], [0.0, 0.0]]),
            )],
            "surface.sliding_poles cannot be placed: B must have independent columns",
        ),
    ];
    for (edits, want) in cases {
        let got = match config("vss-two-input-eq", edits) {
            Err(e) => e,
            Ok(c) => VssSim::new(&c).expect_err("must be rejected").to_string(),
        };
        assert!(got.starts_with(want), "got `{got}`, want `{want}`");
    }
    // A given two-row S runs; a matched disturbance acts along B 1.
    let (_, s) = run(
        "vss-two-input-gao",
        &[
            (
                "surface.s",
                json!([[2.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.5, 0.5]]),
            ),
            ("disturbance.kind", json!("random")),
            ("disturbance.amplitude", json!(0.001)),
        ],
    );
    assert_eq!(s.outcome, smclab::outcome::Outcome::Completed);
    assert!(s.reaching_step.is_some());
}

/// The page runs a compared law without the continuous companion (6)-(7) (`www/vss/lab.js`,
/// `lane`): a law's own figures and trace do not depend on it, on every VSS preset.
#[test]
fn a_law_runs_the_same_without_its_continuous_companion() {
    let names: Vec<String> = smclab::shell::presets::all()
        .into_iter()
        .filter(|p| matches!(p.config, LabConfig::Vss(_)))
        .map(|p| p.name.to_string())
        .collect();
    assert_eq!(names.len(), 14);
    for name in &names {
        for law in ["equivalent", "gao", "sampled_sign", "sampled_sat"] {
            let kind = ("controller.kind", json!(law));
            let (on_sim, mut on) = run(name, std::slice::from_ref(&kind));
            let (off_sim, off) = run(name, &[kind, ("continuous.enabled", json!(false))]);
            assert!(off.continuous_outcome.is_none() && off.sigma_drift.is_none());
            on.continuous_outcome = None;
            on.continuous_left_out = None;
            on.sigma_drift = None;
            on.reaching_time_s = None;
            assert_eq!(on, off, "{name} under {law}");
            // To the bit (the band of a law without one is NaN throughout).
            let bits = |sim: &VssSim| -> Vec<Vec<u64>> {
                let t = sim.trace();
                t.names()
                    .iter()
                    .map(|n| {
                        t.column_by_name(n)
                            .unwrap()
                            .iter()
                            .map(|v| v.to_bits())
                            .collect()
                    })
                    .collect()
            };
            assert_eq!(bits(&on_sim), bits(&off_sim), "{name} under {law}");
        }
    }
}
