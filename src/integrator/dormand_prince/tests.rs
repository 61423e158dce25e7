//! Tests of the method: its tableau, its order and error control, its breakpoints and
//! failures, and its dense output (whole and of some components).

use super::*;

fn tol(rtol: f64) -> Tolerances {
    Tolerances {
        rtol,
        atol: rtol * 1e-3,
    }
}

/// Integrates `f` from 0 to `t_end` through `breaks`; returns y and the stats.
fn solve<F: FnMut(f64, &[f64], &mut [f64]) -> Result<(), ()>>(
    y0: &[f64],
    t_end: f64,
    tolerance: f64,
    breaks: &[f64],
    mut f: F,
) -> (Vec<f64>, Stats) {
    let mut dp = DormandPrince::new(y0.len(), tol(tolerance), 1e-3, 1.0);
    let mut y = y0.to_vec();
    let mut t = 0.0;
    let mut stops: Vec<f64> = breaks.iter().copied().chain([t_end]).collect();
    crate::order::ascending(&mut stops);
    for stop in stops {
        while t < stop {
            dp.step(&mut t, &mut y, stop, &mut f).unwrap();
        }
        dp.restart();
    }
    (y, dp.stats())
}

#[test]
fn the_tableau_is_consistent() {
    // Row sums are the nodes; the weights of both orders sum to one.
    for s in 0..7 {
        let sum: f64 = A[s].iter().sum();
        assert!((sum - C[s]).abs() < 1e-15, "row {s}");
    }
    assert!((B.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    assert!(
        E.iter().sum::<f64>().abs() < 1e-15,
        "b* sums to one as b does"
    );
    assert_eq!(B[..6], A[6]);
}

#[test]
fn the_error_follows_the_tolerance_on_a_harmonic_oscillator() {
    // x'' = -x over ten periods: x = cos t.
    let t_end = 20.0 * std::f64::consts::PI;
    let mut last = f64::INFINITY;
    for tolerance in [1e-4, 1e-6, 1e-8, 1e-10] {
        let (y, stats) = solve(&[1.0, 0.0], t_end, tolerance, &[], |_, y, dy| {
            dy[0] = y[1];
            dy[1] = -y[0];
            Ok(())
        });
        let err = (y[0] - t_end.cos()).abs().max((y[1] + t_end.sin()).abs());
        assert!(err < 200.0 * tolerance, "tol {tolerance}: error {err}");
        assert!(err < last, "a tighter tolerance, a smaller error");
        last = err;
        assert!(stats.steps > 0 && stats.evaluations >= 6 * stats.steps);
    }
}

#[test]
fn fixed_steps_converge_at_fifth_order() {
    // Error control off (huge tolerance), steps h and h/2 on y' = -y + sin t.
    let exact = |t: f64| 1.5 * (-t).exp() + 0.5 * (t.sin() - t.cos());
    let run = |h: f64| {
        let mut dp = DormandPrince::new(
            1,
            Tolerances {
                rtol: 1e9,
                atol: 1e9,
            },
            h,
            h,
        );
        let (mut t, mut y) = (0.0, vec![1.0]);
        while t < 2.0 - 1e-12 {
            dp.step::<_, ()>(&mut t, &mut y, 2.0, |t, y, dy| {
                dy[0] = -y[0] + t.sin();
                Ok(())
            })
            .unwrap();
        }
        (y[0] - exact(2.0)).abs()
    };
    let ratio = run(0.04) / run(0.02);
    assert!(
        (28.0..36.0).contains(&ratio),
        "error ratio {ratio}, 32 for order 5"
    );
}

#[test]
fn a_breakpoint_is_never_stepped_over_and_spares_the_rejections() {
    // y' = 1 before t = 0.5, -1 after: y = 0.5 - |t - 0.5|.
    let f = |t: f64, _: &[f64], dy: &mut [f64]| {
        dy[0] = if t < 0.5 { 1.0 } else { -1.0 };
        Ok(())
    };
    let (y, with) = solve(&[0.0], 1.0, 1e-9, &[0.5], f);
    assert!(y[0].abs() < 1e-12, "exact through the kink: {}", y[0]);
    let (y, without) = solve(&[0.0], 1.0, 1e-9, &[], f);
    assert!(y[0].abs() < 1e-6, "{}", y[0]);
    assert!(without.rejected > with.rejected, "{without:?} vs {with:?}");
    // The steps end on the breakpoint.
    let mut dp = DormandPrince::new(1, tol(1e-6), 0.3, 1.0);
    let (mut t, mut y) = (0.0, vec![0.0]);
    while t < 0.5 {
        dp.step(&mut t, &mut y, 0.5, f).unwrap();
        assert!(t <= 0.5);
    }
    assert_eq!(t, 0.5);
}

#[test]
fn the_dense_output_is_accurate_inside_a_step() {
    let mut dp = DormandPrince::new(2, tol(1e-10), 0.5, 0.5);
    let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
    let mut out = [0.0; 2];
    assert!(!dp.dense(0.0, &mut out), "no step yet");
    let rhs = |_: f64, y: &[f64], dy: &mut [f64]| -> Result<(), ()> {
        dy[0] = y[1];
        dy[1] = -y[0];
        Ok(())
    };
    let mut worst = 0.0_f64;
    for _ in 0..20 {
        let t0 = t;
        let h = dp.step(&mut t, &mut y, 10.0, rhs).unwrap();
        for q in 0..=10 {
            let tq = t0 + h * q as f64 / 10.0;
            assert!(dp.dense(tq, &mut out));
            worst = worst
                .max((out[0] - tq.cos()).abs())
                .max((out[1] + tq.sin()).abs());
        }
        assert!(!dp.dense(t + h, &mut out), "outside the last step");
    }
    assert!(worst < 1e-8, "dense output error {worst}");
}

#[test]
fn the_dense_output_of_some_components_is_theirs_in_the_whole_one() {
    // Three oscillators; the extension of components 1 and 4 alone, to the bit, and the
    // others left as they were.
    let mut dp = DormandPrince::new(6, tol(1e-8), 0.1, 0.1);
    let (mut t, mut y) = (0.0, vec![1.0, 0.0, 0.5, -0.2, 2.0, 0.3]);
    let rhs = |_: f64, y: &[f64], dy: &mut [f64]| -> Result<(), ()> {
        for k in 0..3 {
            dy[2 * k] = y[2 * k + 1];
            dy[2 * k + 1] = -((k + 1) as f64).powi(2) * y[2 * k];
        }
        Ok(())
    };
    let mut none = [0.0; 6];
    assert!(!dp.dense_of(0.0, [1].into_iter(), &mut none), "no step yet");
    for _ in 0..5 {
        let t0 = t;
        let h = dp.step(&mut t, &mut y, 10.0, rhs).unwrap();
        for q in 0..=7 {
            let tq = t0 + h * q as f64 / 7.0;
            let mut whole = [0.0; 6];
            assert!(dp.dense(tq, &mut whole));
            let mut some = [f64::NAN; 6];
            assert!(dp.dense_of(tq, [1, 4].into_iter(), &mut some));
            for i in 0..6 {
                if i == 1 || i == 4 {
                    assert_eq!(some[i].to_bits(), whole[i].to_bits(), "component {i}");
                } else {
                    assert!(some[i].is_nan(), "component {i} left alone");
                }
            }
        }
    }
}

#[test]
fn a_refused_state_and_a_singularity_are_failures() {
    let mut dp = DormandPrince::new(1, tol(1e-6), 0.1, 1.0);
    let (mut t, mut y) = (0.0, vec![1.0]);
    let r = dp.step(&mut t, &mut y, 1.0, |_, y: &[f64], _: &mut [f64]| {
        if y[0] > 0.5 {
            Err("no")
        } else {
            Ok(())
        }
    });
    assert_eq!(r, Err(Failure::Rhs("no")));
    // y' = y^2 from 1 blows up at t = 1.
    let mut dp = DormandPrince::new(1, tol(1e-8), 0.01, 1.0);
    let (mut t, mut y) = (0.0, vec![1.0]);
    let mut failed = None;
    while t < 2.0 {
        match dp.step::<_, ()>(&mut t, &mut y, 2.0, |_, y, dy| {
            dy[0] = y[0] * y[0];
            Ok(())
        }) {
            Ok(_) if y[0].is_finite() => {}
            Ok(_) => break,
            Err(e) => {
                failed = Some(e);
                break;
            }
        }
    }
    assert!(t < 1.0 + 1e-6, "stops at the blow-up, t = {t}");
    assert!(failed.is_some() || !y[0].is_finite());
    assert!(dp.stats().smallest < 1e-6);
}
