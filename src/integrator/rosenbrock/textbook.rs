//! The textbook twin of [`super::Ros34pw2`]: one step in the standard form of Hairer and
//! Wanner (7.4), with the matrix `W` written out and multiplied, as the method is published,
//!
//! ```text
//! (I - h gamma W) k_i = h f(t + alpha_i h, y + sum_{j<i} alpha_ij k_j) + h W sum_{j<i} gamma_ij k_j
//! y_new = y + sum_i b_i k_i
//! ```
//!
//! and a randomized test that the transformed form gives the same step.

use super::{ALPHA, B, GAMMA, GAMMA_IJ};

/// `x` solving `m x = b` by Gaussian elimination with partial pivoting (`m` square, small).
#[allow(clippy::needless_range_loop)] // the elimination by index, as written
pub fn solve(mut m: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for col in 0..n {
        let p = (col..n)
            .max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))
            .expect("a row");
        m.swap(col, p);
        b.swap(col, p);
        for row in col + 1..n {
            let f = m[row][col] / m[col][col];
            for k in col..n {
                m[row][k] -= f * m[col][k];
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|k| m[i][k] * x[k]).sum();
        x[i] = (b[i] - s) / m[i][i];
    }
    x
}

/// One step of ROS34PW2 from `(t, y)` of length `h` with the matrix `w`, in the standard form.
#[allow(clippy::needless_range_loop)] // the formulas by index, as written
pub fn step(
    f: &dyn Fn(f64, &[f64]) -> Vec<f64>,
    w: &[Vec<f64>],
    t: f64,
    y: &[f64],
    h: f64,
) -> Vec<f64> {
    let n = y.len();
    let times = |m: &[Vec<f64>], v: &[f64]| -> Vec<f64> {
        (0..n)
            .map(|i| (0..n).map(|j| m[i][j] * v[j]).sum())
            .collect()
    };
    // I - h gamma W.
    let lhs: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| f64::from(u8::from(i == j)) - h * GAMMA * w[i][j])
                .collect()
        })
        .collect();
    let mut k: Vec<Vec<f64>> = Vec::new();
    for i in 0..4 {
        let alpha_i: f64 = ALPHA[i].iter().sum();
        let mut y_i = y.to_vec();
        let mut g_sum = vec![0.0; n];
        for (j, kj) in k.iter().enumerate() {
            for c in 0..n {
                y_i[c] += ALPHA[i][j] * kj[c];
                g_sum[c] += GAMMA_IJ[i][j] * kj[c];
            }
        }
        let fi = f(t + alpha_i * h, &y_i);
        let wg = times(w, &g_sum);
        let rhs: Vec<f64> = (0..n).map(|c| h * fi[c] + h * wg[c]).collect();
        k.push(solve(lhs.clone(), rhs));
    }
    (0..n)
        .map(|c| y[c] + (0..4).map(|i| B[i] * k[i][c]).sum::<f64>())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrator::dormand_prince::Tolerances;
    use crate::integrator::rosenbrock::Ros34pw2;
    use crate::rng::uniform_pm1;

    #[test]
    fn the_transformed_form_takes_the_textbook_step() {
        let mut index = 0;
        let mut draw = |lo: f64, hi: f64| {
            index += 1;
            lo + (hi - lo) * 0.5 * (uniform_pm1(27, 0, index) + 1.0)
        };
        for case in 0..300 {
            let n = 1 + case % 4;
            let a: Vec<Vec<f64>> = (0..n)
                .map(|_| (0..n).map(|_| draw(-50.0, 10.0)).collect())
                .collect();
            let c: Vec<f64> = (0..n).map(|_| draw(-3.0, 3.0)).collect();
            // Any W: the Jacobian's linear part, perturbed (a W-method takes any).
            let w: Vec<Vec<f64>> = a
                .iter()
                .map(|row| row.iter().map(|v| v * draw(0.0, 2.0)).collect())
                .collect();
            let y0: Vec<f64> = (0..n).map(|_| draw(-1.0, 1.0)).collect();
            let (t0, h) = (draw(0.0, 5.0), draw(1e-3, 0.2));
            let f = |t: f64, y: &[f64]| -> Vec<f64> {
                (0..n)
                    .map(|i| {
                        (0..n).map(|j| a[i][j] * y[j]).sum::<f64>()
                            + 0.3 * y[i] * y[i]
                            + c[i] * (2.0 * t).sin()
                    })
                    .collect()
            };
            let want = step(&f, &w, t0, &y0, h);
            // One try accepted whatever its error, of exactly h.
            let tol = Tolerances {
                rtol: 1e30,
                atol: 1e30,
            };
            let mut ros = Ros34pw2::new(n, tol, h, 1e9);
            let (mut t, mut y) = (t0, y0.clone());
            ros.step(
                &mut t,
                &mut y,
                t0 + 1e3,
                |t, y, dy: &mut [f64]| -> Result<(), ()> {
                    dy.copy_from_slice(&f(t, y));
                    Ok(())
                },
                |_, _, inv, x: &mut [f64]| {
                    let m: Vec<Vec<f64>> = (0..n)
                        .map(|i| {
                            (0..n)
                                .map(|j| inv * f64::from(u8::from(i == j)) - w[i][j])
                                .collect()
                        })
                        .collect();
                    let sol = solve(m, x.to_vec());
                    x.copy_from_slice(&sol);
                },
            )
            .unwrap();
            assert!((t - (t0 + h)).abs() < 1e-15);
            for i in 0..n {
                let scale = want[i].abs().max(1.0);
                assert!(
                    (y[i] - want[i]).abs() < 1e-10 * scale,
                    "case {case}, component {i}: {} against {}",
                    y[i],
                    want[i]
                );
            }
        }
    }

    #[test]
    fn the_textbook_step_converges_at_order_3_with_any_matrix() {
        // y' = -y^2 + cos t on [0, 1], reference by a step 1/4096; with W = the Jacobian and
        // with W = 0 the error falls by about 2^3 = 8 as the step halves.
        let f = |t: f64, y: &[f64]| vec![-y[0] * y[0] + t.cos()];
        let run = |steps: usize, exact_w: bool| -> f64 {
            let h = 1.0 / steps as f64;
            let mut y = vec![0.5];
            for k in 0..steps {
                let w = vec![vec![if exact_w { -2.0 * y[0] } else { 0.0 }]];
                y = step(&f, &w, k as f64 * h, &y, h);
            }
            y[0]
        };
        for exact_w in [true, false] {
            let reference = run(4096, exact_w);
            let e: Vec<f64> = [16, 32, 64]
                .iter()
                .map(|&n| (run(n, exact_w) - reference).abs())
                .collect();
            for pair in e.windows(2) {
                let rate = (pair[0] / pair[1]).log2();
                assert!(
                    (2.7..3.4).contains(&rate),
                    "W exact {exact_w}: rate {rate} ({e:?})"
                );
            }
        }
    }
}
