//! A switching surface for `m > 1` inputs by the regular form (Utkin, *Sliding Modes in
//! Control and Optimization*, Springer, 1992, ch. 7): an orthogonal change of coordinates
//! `z = T x` with `T B = [0; B_2]` splits the plant into
//!
//! `z_1' = A_11 z_1 + A_12 z_2`, `z_2' = A_21 z_1 + A_22 z_2 + B_2 u`,
//!
//! and on the surface `sigma = B_2^-1 [K I] z = 0`, that is `z_2 = -K z_1`, the sliding motion
//! is `z_1' = (A_11 - A_12 K) z_1`, of order `n - m`. With `K = A_12^T (A_12 A_12^T)^-1
//! (A_11 - Lambda)` it is `z_1' = Lambda z_1`, `Lambda = diag(poles)`: the poles are placed
//! exactly when `A_12` has full row rank (which needs `n - m <= m`, true for every `m >= 2` and
//! `n <= 4`). The surface in `x` is `S = B_2^-1 [K I] T`, scaled so that `S B = I`: the inputs
//! are decoupled on it. The same algebra places `z = e^{p T}` on a discrete plant.

use glam::{DMat4, DVec4};

use super::matrix::{inverse, MAX_N};

/// A dense row-major block of at most 4 x 4.
type Block = [[f64; MAX_N]; MAX_N];

fn entry(m: &DMat4, i: usize, j: usize) -> f64 {
    m.col(j)[i]
}

/// `count` orthonormal vectors from `vectors` by Gram-Schmidt (twice, for round-off), each
/// kept only when it adds a direction of relative size above 1e-10; with `basis` to start
/// from.
fn orthonormal(mut basis: Vec<DVec4>, vectors: &[DVec4], count: usize) -> Vec<DVec4> {
    for &v in vectors {
        if basis.len() >= count {
            break;
        }
        let scale = v.length();
        let mut w = v;
        for _ in 0..2 {
            for b in &basis {
                w -= *b * b.dot(w);
            }
        }
        if scale > 0.0 && w.length() > 1e-10 * scale {
            basis.push(w / w.length());
        }
    }
    basis
}

/// The surface `S` (its `m` rows in a padded `DMat4`, `S B = I`) whose sliding motion on
/// `(a, b)` (`n` states, `m` inputs, `b`'s columns) has the `n - m` eigenvalues `poles`;
/// `Err` with the reason when `B` has dependent columns or `A_12` lacks full row rank.
pub fn regular_form_surface(
    a: DMat4,
    b: DMat4,
    n: usize,
    m: usize,
    poles: &[f64],
) -> Result<DMat4, &'static str> {
    let columns: Vec<DVec4> = (0..m).map(|j| b.col(j)).collect();
    let range = orthonormal(Vec::new(), &columns, m);
    if range.len() < m {
        return Err("B must have independent columns (one direction per input)");
    }
    let units: Vec<DVec4> = (0..n)
        .map(|i| DVec4::from_array(std::array::from_fn(|j| f64::from(u8::from(i == j)))))
        .collect();
    let all = orthonormal(range.clone(), &units, n);
    // T's rows: the complement of range(B) first, then range(B).
    let rows: Vec<DVec4> = all[m..].iter().chain(&range).copied().collect();
    let r = n - m;
    // A_bar = T A T^T, B_2 = U^T B.
    let mut abar: Block = [[0.0; MAX_N]; MAX_N];
    for i in 0..n {
        for j in 0..n {
            let mut v = 0.0;
            for p in 0..n {
                for q in 0..n {
                    v += rows[i][p] * entry(&a, p, q) * rows[j][q];
                }
            }
            abar[i][j] = v;
        }
    }
    let mut b2 = DMat4::IDENTITY;
    for (i, u) in range.iter().enumerate() {
        for j in 0..m {
            b2.col_mut(j)[i] = u.dot(b.col(j));
        }
    }
    let b2_inv =
        inverse(&b2, m).ok_or("B must have independent columns (one direction per input)")?;
    // K = A_12^T (A_12 A_12^T)^-1 (A_11 - Lambda), m x r.
    let mut k: Block = [[0.0; MAX_N]; MAX_N];
    if r > 0 {
        let mut gram = DMat4::IDENTITY;
        for i in 0..r {
            for j in 0..r {
                gram.col_mut(j)[i] = (0..m).map(|c| abar[i][r + c] * abar[j][r + c]).sum();
            }
        }
        let gram_inv = inverse(&gram, r).ok_or(
            "cannot place the sliding poles: A_12 of the regular form lacks full row rank",
        )?;
        for c in 0..m {
            for j in 0..r {
                let mut v = 0.0;
                for i in 0..r {
                    for l in 0..r {
                        let rhs = abar[l][j] - if l == j { poles[j] } else { 0.0 };
                        v += abar[i][r + c] * entry(&gram_inv, i, l) * rhs;
                    }
                }
                k[c][j] = v;
            }
        }
    }
    // S = B_2^-1 [K I] T: first [K I] T, row c = sum_j K_cj T_j + T_{r+c}.
    let kt: Vec<DVec4> = (0..m)
        .map(|c| (0..r).fold(rows[r + c], |acc, j| acc + rows[j] * k[c][j]))
        .collect();
    let mut s = DMat4::ZERO;
    for i in 0..m {
        let row = (0..m).fold(DVec4::ZERO, |acc, c| acc + kt[c] * entry(&b2_inv, i, c));
        for col in 0..n {
            s.col_mut(col)[i] = row[col];
        }
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::super::matrix::mat;
    use super::*;

    /// `det(A - lambda I)` over the first `n` coordinates.
    fn char_at(a: DMat4, n: usize, lambda: f64) -> f64 {
        let mut m = a;
        for i in 0..MAX_N {
            m.col_mut(i)[i] -= if i < n { lambda } else { 0.0 };
            if i >= n {
                m.col_mut(i)[i] = 1.0;
            }
        }
        m.determinant()
    }

    #[test]
    fn two_carts_on_a_spring_slide_with_the_placed_poles_and_s_b_is_the_identity() {
        let a = mat(&[
            vec![0.0, 1.0, 0.0, 0.0],
            vec![-4.0, -0.2, 4.0, 0.0],
            vec![0.0, 0.0, 0.0, 1.0],
            vec![8.0, 0.0, -8.0, -0.4],
        ]);
        let b = mat(&[
            vec![0.0, 0.0],
            vec![1.0, 0.0],
            vec![0.0, 0.0],
            vec![0.0, 2.0],
        ]);
        let s = regular_form_surface(a, b, 4, 2, &[-2.0, -3.0]).unwrap();
        let sb = s * b;
        for i in 0..4 {
            for j in 0..4 {
                let want = if i == j && i < 2 { 1.0 } else { 0.0 };
                assert!((entry(&sb, i, j) - want).abs() < 1e-12, "S B = {sb}");
            }
        }
        // Under u_eq = -(S B)^-1 S A x the closed loop A - B S A has the sliding poles and
        // m zeros (the motion off the surface is frozen by u_eq).
        let acl = a - b * (s * a);
        for lambda in [0.0, -2.0, -3.0] {
            let d = char_at(acl, 4, lambda);
            assert!(d.abs() < 1e-9, "{lambda}: det {d}");
        }
        assert!(char_at(acl, 4, -1.0).abs() > 1e-3, "-1 is not one");
    }

    #[test]
    fn as_many_inputs_as_states_make_s_the_inverse_of_b_and_a_bad_b_is_named() {
        let a = mat(&[vec![0.0, 1.0], vec![-1.0, 0.0]]);
        let b = mat(&[vec![2.0, 1.0], vec![0.0, 1.0]]);
        let s = regular_form_surface(a, b, 2, 2, &[]).unwrap();
        let sb = s * b;
        assert!((entry(&sb, 0, 0) - 1.0).abs() < 1e-12 && entry(&sb, 0, 1).abs() < 1e-12);
        assert!((entry(&sb, 1, 1) - 1.0).abs() < 1e-12 && entry(&sb, 1, 0).abs() < 1e-12);
        let dependent = mat(&[vec![1.0, 2.0], vec![1.0, 2.0], vec![0.0, 0.0]]);
        let a3 = mat(&[vec![0.0; 3], vec![0.0; 3], vec![0.0; 3]]);
        assert!(regular_form_surface(a3, dependent, 3, 2, &[-1.0])
            .unwrap_err()
            .contains("independent"));
        // Both inputs act on x2 and x3 only and x1 is not driven through A: A_12 = 0.
        let b3 = mat(&[vec![0.0, 0.0], vec![1.0, 0.0], vec![0.0, 1.0]]);
        assert!(regular_form_surface(a3, b3, 3, 2, &[-1.0])
            .unwrap_err()
            .contains("A_12"));
    }
}
