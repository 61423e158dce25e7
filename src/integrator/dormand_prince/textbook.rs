//! The textbook twin of the Dormand-Prince step: the stages, the solution, the error norm and
//! the continuous extension as Hairer, Norsett and Wanner write them, every sum a plain loop
//! over the tableau, and a randomized test that the unrolled step of [`super::DormandPrince`]
//! agrees with it.

use super::*;

/// The textbook step, as Hairer et al. write it: the stages `k_s = f(t + c_s h, y + h
/// sum_j a_sj k_j)`, the solution `y + h sum_i b_i k_i`, the error `h sum_i e_i k_i` in the
/// scaled RMS norm, and the continuous extension `y0 + th (dy + (1 - th) (r3 + th (r4 +
/// (1 - th) r5)))`, every sum a plain loop over the tableau.
struct Textbook {
    k: Vec<Vec<f64>>,
    y5: Vec<f64>,
    err: f64,
}

fn textbook<F: FnMut(f64, &[f64], &mut [f64])>(
    t: f64,
    y: &[f64],
    h: f64,
    tol: Tolerances,
    mut f: F,
) -> Textbook {
    let n = y.len();
    let mut k = vec![vec![0.0; n]; 7];
    for s in 0..7 {
        let ys: Vec<f64> = (0..n)
            .map(|i| y[i] + h * (0..s).map(|j| A[s][j] * k[j][i]).sum::<f64>())
            .collect();
        let mut d = vec![0.0; n];
        f(t + C[s] * h, &ys, &mut d);
        k[s] = d;
    }
    let y5: Vec<f64> = (0..n)
        .map(|i| y[i] + h * (0..7).map(|j| B[j] * k[j][i]).sum::<f64>())
        .collect();
    let err = ((0..n)
        .map(|i| {
            let e = h * (0..7).map(|j| E[j] * k[j][i]).sum::<f64>();
            let sc = tol.atol + tol.rtol * y[i].abs().max(y5[i].abs());
            (e / sc).powi(2)
        })
        .sum::<f64>()
        / n as f64)
        .sqrt();
    Textbook { k, y5, err }
}

fn textbook_dense(y: &[f64], tb: &Textbook, h: f64, th: f64) -> Vec<f64> {
    (0..y.len())
        .map(|i| {
            let dy = tb.y5[i] - y[i];
            let r3 = h * tb.k[0][i] - dy;
            let r4 = dy - h * tb.k[6][i] - r3;
            let r5 = h * (0..7).map(|j| D[j] * tb.k[j][i]).sum::<f64>();
            y[i] + th * (dy + (1.0 - th) * (r3 + th * (r4 + (1.0 - th) * r5)))
        })
        .collect()
}

#[test]
#[allow(clippy::needless_range_loop)] // the formulas index the components, as written
fn the_fast_step_agrees_with_the_textbook_step_on_random_problems() {
    use crate::rng::uniform_pm1;
    for case in 0..60u64 {
        let r = |k: u64| uniform_pm1(20261215, case, k);
        let n = 1 + (3.5 * (r(0) + 1.0)) as usize;
        let a: Vec<f64> = (0..n).map(|i| 5.0 * r(10 + i as u64)).collect();
        let rhs = |t: f64, y: &[f64], dy: &mut [f64]| {
            for i in 0..y.len() {
                dy[i] = a[i] * y[i] + libm::sin(y[(i + 1) % y.len()]) + t;
            }
        };
        let y0: Vec<f64> = (0..n).map(|i| 2.0 * r(30 + i as u64)).collect();
        let (t0, h) = (r(1), 0.05 * (r(2) + 1.1));
        let tol = Tolerances {
            rtol: 1e-3,
            atol: 1e-6,
        };
        let tb = textbook(t0, &y0, h, tol, rhs);
        // The fast error norm on the same stages.
        let mut dp = DormandPrince::new(n, tol, h, h);
        for (s, k) in tb.k.iter().enumerate() {
            dp.k[s].copy_from_slice(k);
        }
        dp.y_new.copy_from_slice(&tb.y5);
        let err = dp.error_norm(&y0, h, &mut crate::integrator::Rms);
        assert!(
            (err - tb.err).abs() <= 1e-12 * tb.err.max(1.0),
            "{err} {}",
            tb.err
        );
        // The fast step, accepted whatever its error, and its dense output.
        let loose = Tolerances {
            rtol: 1e6,
            atol: 1e6,
        };
        let mut dp = DormandPrince::new(n, loose, h, h);
        let (mut t, mut y) = (t0, y0.clone());
        let taken = dp
            .step(&mut t, &mut y, t0 + 10.0, |t, y, dy| {
                rhs(t, y, dy);
                Ok::<(), ()>(())
            })
            .unwrap();
        assert_eq!(taken, h);
        for i in 0..n {
            assert!((y[i] - tb.y5[i]).abs() <= 1e-12 * tb.y5[i].abs().max(1.0));
        }
        for th in [0.0, 0.3, 0.5, 0.9, 1.0] {
            let mut out = vec![0.0; n];
            assert!(dp.dense(t0 + th * h, &mut out));
            let want = textbook_dense(&y0, &tb, h, th);
            for i in 0..n {
                assert!(
                    (out[i] - want[i]).abs() <= 1e-11 * want[i].abs().max(1.0),
                    "case {case} theta {th}: {} against {}",
                    out[i],
                    want[i]
                );
            }
        }
    }
}
