//! Tests of the method: its coefficients and order, its error control on stiff and mild
//! problems, and its fused stage sums against the sums by stage.

use super::*;

#[test]
fn the_fused_stage_sums_are_the_sums_by_stage_to_the_bit() {
    // The loops as the textbook's sum runs them, one stage at a time.
    let by_stage = |y: &[f64], u: &[Vec<f64>], a: &[f64; 4], skip: bool| {
        let mut out = y.to_vec();
        for (uj, &aj) in u.iter().zip(a) {
            if !skip || aj != 0.0 {
                for (o, &v) in out.iter_mut().zip(uj) {
                    *o += aj * v;
                }
            }
        }
        out
    };
    let r = |k: u64| crate::rng::uniform_pm1(7, k, 0) * 1e3;
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for case in 0..200u64 {
        let n = 1 + (case % 9) as usize;
        let stages = 1 + (case % 3) as usize;
        let mut a = [0.0; 4];
        for (j, aj) in a.iter_mut().enumerate().take(stages) {
            // Some coefficients zero, and some entries -0 or infinite.
            *aj = if (case + j as u64) % 4 == 0 {
                0.0
            } else {
                r(case * 10 + j as u64)
            };
        }
        let entry = |k: u64| match k % 17 {
            0 => -0.0,
            1 => f64::INFINITY,
            _ => r(1000 + k),
        };
        let y: Vec<f64> = (0..n).map(|i| entry(case * 100 + i as u64)).collect();
        let u: Vec<Vec<f64>> = (0..stages)
            .map(|j| {
                (0..n)
                    .map(|i| entry(case * 100 + 50 + (j * n + i) as u64))
                    .collect()
            })
            .collect();
        let mut out = vec![0.0; n];
        stage_sum(&mut out, &y, &u, &a);
        assert_eq!(bits(&out), bits(&by_stage(&y, &u, &a, true)), "case {case}");
        let mut out = y.clone();
        stage_add(&mut out, &u, &a);
        assert_eq!(
            bits(&out),
            bits(&by_stage(&y, &u, &a, false)),
            "case {case}"
        );
    }
}

/// `(inv_h_gamma I - diag(w)) x' = x`, for a diagonal `W`.
fn diagonal(w: Vec<f64>) -> impl FnMut(f64, &[f64], f64, &mut [f64]) {
    move |_, _, inv, x: &mut [f64]| {
        for (xi, wi) in x.iter_mut().zip(&w) {
            *xi /= inv - wi;
        }
    }
}

/// A stepper for one component with tolerances `rtol`, `atol`, first step `h0`, largest `h_max`.
fn scalar(rtol: f64, atol: f64, h0: f64, h_max: f64) -> Ros34pw2 {
    Ros34pw2::new(1, Tolerances { rtol, atol }, h0, h_max)
}

/// One accepted step of the scalar `y' = f(t, y)` towards `t_stop`, with `W = [w]`.
fn step_scalar(
    ros: &mut Ros34pw2,
    t: &mut f64,
    y: &mut [f64],
    t_stop: f64,
    f: impl Fn(f64, f64) -> f64,
    w: f64,
) {
    ros.step(
        t,
        y,
        t_stop,
        |t, y, dy: &mut [f64]| -> Result<(), ()> {
            dy[0] = f(t, y[0]);
            Ok(())
        },
        diagonal(vec![w]),
    )
    .unwrap();
}

#[test]
fn the_coefficients_meet_the_order_conditions() {
    let g = |i: usize, j: usize| if i == j { GAMMA } else { GAMMA_IJ[i][j] };
    let beta: Vec<f64> = (0..4)
        .map(|i| (0..=i).map(|j| ALPHA[i][j] + g(i, j)).sum())
        .collect();
    let a = stage_times();
    for (w, order) in [(B, 3), (B_HAT, 2)] {
        let sum: f64 = w.iter().sum();
        assert!((sum - 1.0).abs() < 1e-14, "order 1: {sum}");
        // Order 2: sum b_i beta'_i = 1/2 - gamma, with beta'_i = sum_j (alpha_ij + gamma_ij).
        let bp: Vec<f64> = (0..4).map(|i| beta[i] - GAMMA).collect();
        let o2: f64 = (0..4).map(|i| w[i] * bp[i]).sum();
        assert!((o2 - (0.5 - GAMMA)).abs() < 1e-13, "order 2: {o2}");
        if order == 3 {
            // Order 3 (W-method conditions include the classical ones): sum b_i alpha_i^2
            // = 1/3.
            let o3: f64 = (0..4).map(|i| w[i] * a[i] * a[i]).sum();
            assert!((o3 - 1.0 / 3.0).abs() < 1e-13, "order 3: {o3}");
            // And sum b_i beta_ij beta'_j = 1/6 - gamma + gamma^2 (beta_ij = alpha_ij
            // + gamma_ij below the diagonal).
            let o3b: f64 = (0..4)
                .map(|i| {
                    w[i] * (0..i)
                        .map(|j| (ALPHA[i][j] + GAMMA_IJ[i][j]) * bp[j])
                        .sum::<f64>()
                })
                .sum();
            let want = 1.0 / 6.0 - GAMMA + GAMMA * GAMMA;
            assert!((o3b - want).abs() < 1e-13, "order 3: {o3b} against {want}");
        }
    }
    // Stiffly accurate: the weights are the last row of alpha + gamma.
    for j in 0..4 {
        assert!((B[j] - (ALPHA[3][j] + g(3, j))).abs() < 1e-15);
    }
}

#[test]
fn a_very_stiff_problem_takes_a_few_steps_and_meets_its_tolerance() {
    // Prothero-Robinson: y' = lambda (y - sin t) + cos t, y(0) = 0, exact y = sin t, with
    // lambda = -1e6: an explicit method needs about 1e6 steps a second of it.
    let lambda = -1e6;
    let mut ros = scalar(1e-6, 1e-9, 1e-3, 1.0);
    let (mut t, mut y) = (0.0, vec![0.0]);
    while t < 10.0 {
        let f = |t: f64, y: f64| lambda * (y - t.sin()) + t.cos();
        step_scalar(&mut ros, &mut t, &mut y, 10.0, f, lambda);
    }
    assert!((y[0] - 10f64.sin()).abs() < 1e-5, "{}", y[0]);
    assert!(ros.stats().steps < 2_000, "{:?}", ros.stats());
}

#[test]
fn a_wrong_matrix_keeps_the_accuracy_on_a_mild_problem() {
    // A W-method: with W = 0 (explicit), W = the Jacobian or W = twice it, the same
    // tolerance gives the same accuracy on the nonstiff y' = -y + sin(3 t) (only the steps
    // differ).
    let exact = |t: f64| {
        // y = C e^-t + (sin 3t - 3 cos 3t) / 10, y(0) = 1.
        let c = 1.0 + 0.3;
        c * (-t).exp() + ((3.0 * t).sin() - 3.0 * (3.0 * t).cos()) / 10.0
    };
    for w in [0.0, -1.0, -2.0] {
        let mut ros = scalar(1e-8, 1e-10, 1e-3, 1.0);
        let (mut t, mut y) = (0.0, vec![1.0]);
        while t < 5.0 {
            let f = |t: f64, y: f64| -y + (3.0 * t).sin();
            step_scalar(&mut ros, &mut t, &mut y, 5.0, f, w);
        }
        assert!((y[0] - exact(5.0)).abs() < 1e-6, "W = {w}: {}", y[0]);
        // The dense output inside the last step is within the tolerance too.
        let (t0, h) = ros.last.unwrap();
        let mut out = [0.0];
        assert!(ros.dense(t0 + 0.5 * h, &mut out));
        assert!((out[0] - exact(t0 + 0.5 * h)).abs() < 1e-6);
    }
}

#[test]
fn a_restart_tries_the_step_that_followed_the_last_restart_not_the_smooth_stretchs() {
    // A stiff mode relaxing to a level that jumps every 10 ms, as the sliding variable of
    // example2 at its disturbance's jumps: y' = lambda (y - d_k), d_k = +-1, lambda = -4000.
    let lambda = -4000.0;
    let mut ros = scalar(1e-4, 1e-6, 1e-5, 1e-2);
    let (mut t, mut y) = (0.0, vec![0.0]);
    let jumps = 100;
    let mut proposed_after_first = None;
    let mut at_jumps = 0;
    for k in 0..jumps {
        let d = if k % 2 == 0 { 1.0 } else { -1.0 };
        let (t0, y0) = (t, y[0]);
        let end = 0.01 * (k + 1) as f64;
        if k > 0 {
            let before = ros.next_step();
            ros.restart();
            let tried = ros.next_step();
            // Before the first restart there is no such step: it tries what it would have.
            let cap = proposed_after_first.unwrap_or(f64::INFINITY);
            assert_eq!(tried, before.min(cap), "jump {k}");
        }
        let mut first = true;
        while t < end {
            let rejected = ros.stats().rejected;
            step_scalar(
                &mut ros,
                &mut t,
                &mut y,
                end,
                |_, y| lambda * (y - d),
                lambda,
            );
            if first && k > 0 {
                at_jumps += ros.stats().rejected - rejected;
                if t < end {
                    proposed_after_first = Some(ros.next_step());
                }
                first = false;
            }
        }
        let exact = d + (y0 - d) * (lambda * (t - t0)).exp();
        assert!(
            (y[0] - exact).abs() < 1e-3,
            "jump {k}: {} against {exact}",
            y[0]
        );
    }
    // Trying the smooth stretch's step (near 10 ms) at each jump was rejected three or four
    // times a jump; the step after the last jump is rejected at most now and then.
    assert!(
        at_jumps < jumps / 10,
        "{at_jumps} rejected at the jumps, {:?}",
        ros.stats()
    );
}

#[test]
fn the_growth_divisor_is_the_clamped_root_to_the_bit() {
    // As the step control writes it: (err^(1/3) / 0.9) kept in [0.2, 5].
    let plain = |err: f64| (libm::pow(err.max(1e-10), 1.0 / 3.0) / 0.9).clamp(0.2, 5.0);
    let mut errs = vec![0.0, 1e-300, 1e-10, SURELY_AT_MOST_GROWTH, 0.005832, 1.0];
    // Every error on a fine grid about the threshold, and at random over [0, 1].
    let at = 0.18f64.powi(3);
    errs.extend((-2000..=2000).map(|k| at * (1.0 + k as f64 * 1e-5)));
    errs.extend((0..5000u64).map(|k| 0.5 + 0.5 * crate::rng::uniform_pm1(11, k, 0)));
    for err in errs {
        assert_eq!(
            growth_divisor(err).to_bits(),
            plain(err).to_bits(),
            "err {err}"
        );
    }
    // The shortcut is taken below the threshold, and the root is below 0.2 there.
    assert!(
        plain(SURELY_AT_MOST_GROWTH) == 0.2
            && libm::pow(SURELY_AT_MOST_GROWTH, 1.0 / 3.0) / 0.9 < 0.2
    );
}
