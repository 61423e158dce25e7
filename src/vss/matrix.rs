//! Small dense matrices of the VSS lab (state dimension n <= 4) on glam's `DMat4`/`DVec4`,
//! padded with zeros beyond n: zero-order-hold discretisation by the matrix exponential and
//! Ackermann's formula for the switching surface.

use glam::{DMat4, DVec4};

/// Largest state dimension.
pub const MAX_N: usize = 4;

/// The `n x n` row-major `rows` as a padded `DMat4` (zeros outside).
pub fn mat(rows: &[Vec<f64>]) -> DMat4 {
    let mut cols = [[0.0; 4]; 4];
    for (i, row) in rows.iter().enumerate().take(MAX_N) {
        for (j, &v) in row.iter().enumerate().take(MAX_N) {
            cols[j][i] = v;
        }
    }
    DMat4::from_cols_array_2d(&cols)
}

/// The vector `v` padded to four components.
pub fn vec(v: &[f64]) -> DVec4 {
    let mut a = [0.0; 4];
    for (i, &x) in v.iter().enumerate().take(MAX_N) {
        a[i] = x;
    }
    DVec4::from_array(a)
}

/// The matrix whose first column is `v` (a single input's `B`), zeros elsewhere.
pub fn column(v: DVec4) -> DMat4 {
    DMat4::from_cols(v, DVec4::ZERO, DVec4::ZERO, DVec4::ZERO)
}

/// Entry `(i, j)` of `m`.
pub fn at(m: &DMat4, i: usize, j: usize) -> f64 {
    m.col(j)[i]
}

/// The first `n` rows and columns of `m`, row-major.
pub fn rows(m: &DMat4, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| (0..n).map(|j| at(m, i, j)).collect())
        .collect()
}

/// The identity on the first `n` coordinates.
fn identity(n: usize) -> DMat4 {
    let mut cols = [[0.0; 4]; 4];
    for (i, c) in cols.iter_mut().enumerate().take(n) {
        c[i] = 1.0;
    }
    DMat4::from_cols_array_2d(&cols)
}

/// Largest `||A||_1 T` the zero-order hold accepts: `e^{A T}` of a larger one can reach
/// `e^700`, the end of the `f64` range.
pub const MAX_ZOH_NORM: f64 = 700.0;

/// The induced 1-norm of `a`: the largest column sum of absolute values.
pub fn norm1(a: &DMat4) -> f64 {
    (0..4)
        .map(|j| a.col(j).abs().element_sum())
        .fold(0.0, f64::max)
}

/// Zero-order-hold discretisation of `x' = A x + B u` with period `t`:
/// `A_d = e^{A T}`, `B_d = (integral_0^T e^{A s} ds) B`, computed by scaling and squaring
/// (`Phi(2h) = Phi(h)^2`, `Psi(2h) = (I + Phi(h)) Psi(h)`) from a Taylor series on `T / 2^s`.
///
/// The caller keeps `||A||_1 T` within [`MAX_ZOH_NORM`] (see [`norm1`]), so the squarings
/// are at most 11; the count is capped at 64 whatever the input.
pub fn zoh(a: DMat4, b: DVec4, t: f64, n: usize) -> (DMat4, DVec4) {
    let (phi, psi) = phi_psi(a, t, n);
    (phi, psi * b)
}

/// [`zoh`] of every input at once: `B`'s columns are the inputs.
pub fn zoh_inputs(a: DMat4, b: DMat4, t: f64, n: usize) -> (DMat4, DMat4) {
    let (phi, psi) = phi_psi(a, t, n);
    (phi, psi * b)
}

/// `(e^{A T}, integral_0^T e^{A s} ds)` by scaling and squaring (see [`zoh`]).
fn phi_psi(a: DMat4, t: f64, n: usize) -> (DMat4, DMat4) {
    let norm = norm1(&a) * t;
    let squarings = if norm > 0.5 {
        ((norm / 0.5).log2().ceil() as u32).min(64)
    } else {
        0
    };
    let h = t / 2f64.powi(squarings as i32);
    let id = identity(n);
    // Phi = sum (A h)^k / k!, Psi = h sum (A h)^k / (k+1)!
    let ah = a * h;
    let mut term = id;
    let mut phi = id;
    let mut psi = id * h;
    for k in 1..=20 {
        term = term * ah * (1.0 / k as f64);
        phi += term;
        psi += term * (h / (k + 1) as f64);
    }
    for _ in 0..squarings {
        psi = (id + phi) * psi;
        phi = phi * phi;
    }
    (phi, psi)
}

/// The inverse of the `n x n` block of `m`, or `None` when it is singular (to 1e-12 relative).
pub fn inverse(m: &DMat4, n: usize) -> Option<DMat4> {
    let mut padded = *m;
    for i in n..MAX_N {
        padded.col_mut(i)[i] = 1.0;
    }
    let det = padded.determinant();
    let scale = (0..n)
        .map(|j| padded.col(j).abs().max_element())
        .fold(0.0, f64::max)
        .max(1e-300);
    if !det.is_finite() || det.abs() <= 1e-12 * scale.powi(n as i32) {
        return None;
    }
    let mut inv = padded.inverse();
    for i in n..MAX_N {
        inv.col_mut(i)[i] = 0.0;
    }
    Some(inv)
}

/// Ackermann's formula for a switching surface (single input): `S = e_n^T C^-1 p(A)`, where
/// `C = [B AB .. A^{n-1}B]` and `p` has the `n - 1` roots `poles`; on `S x = 0` the sliding
/// motion has exactly those eigenvalues. `None` when `(A, B)` is not controllable.
pub fn ackermann_surface(a: DMat4, b: DVec4, n: usize, poles: &[f64]) -> Option<DVec4> {
    let mut cols = [DVec4::ZERO; 4];
    let mut v = b;
    for c in cols.iter_mut().take(n) {
        *c = v;
        v = a * v;
    }
    let ctrb = DMat4::from_cols(cols[0], cols[1], cols[2], cols[3]);
    let inv = inverse(&ctrb, n)?;
    // Row n-1 of C^-1, as a vector.
    let last = DVec4::from_array(std::array::from_fn(|j| {
        if j < n {
            at(&inv, n - 1, j)
        } else {
            0.0
        }
    }));
    let mut p = identity(n);
    for &r in poles {
        p *= a - identity(n) * r;
    }
    // S = last^T p(A): component j = sum_i last_i p_ij.
    Some(DVec4::from_array(std::array::from_fn(|j| {
        (0..n).map(|i| last[i] * at(&p, i, j)).sum()
    })))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zoh_of_the_double_integrator_is_exact() {
        let a = mat(&[vec![0.0, 1.0], vec![0.0, 0.0]]);
        let b = vec(&[0.0, 1.0]);
        let (ad, bd) = zoh(a, b, 0.1, 2);
        assert_eq!(rows(&ad, 2), vec![vec![1.0, 0.1], vec![0.0, 1.0]]);
        assert!((bd[0] - 0.005).abs() < 1e-15 && (bd[1] - 0.1).abs() < 1e-15);
        assert_eq!(bd[2], 0.0);
    }

    #[test]
    fn zoh_matches_the_scalar_exponential_with_squaring() {
        // x' = -3 x + u over T = 2: e^{-6}, (1 - e^{-6}) / 3.
        let (ad, bd) = zoh(mat(&[vec![-3.0]]), vec(&[1.0]), 2.0, 1);
        assert!((at(&ad, 0, 0) - (-6f64).exp()).abs() < 1e-13);
        assert!((bd[0] - (1.0 - (-6f64).exp()) / 3.0).abs() < 1e-13);
        // A rotation: e^{[[0, w], [-w, 0]] T} = [[cos, sin], [-sin, cos]].
        let w = 2.0;
        let (r, _) = zoh(
            mat(&[vec![0.0, w], vec![-w, 0.0]]),
            vec(&[0.0, 1.0]),
            1.3,
            2,
        );
        assert!((at(&r, 0, 0) - (w * 1.3f64).cos()).abs() < 1e-12);
        assert!((at(&r, 0, 1) - (w * 1.3f64).sin()).abs() < 1e-12);
    }

    #[test]
    fn ackermann_places_the_sliding_pole() {
        // Double integrator: S = [-p, 1], sliding motion x1' = p x1.
        let a = mat(&[vec![0.0, 1.0], vec![0.0, 0.0]]);
        let s = ackermann_surface(a, vec(&[0.0, 1.0]), 2, &[-2.0]).unwrap();
        assert!((s[0] - 2.0).abs() < 1e-12 && (s[1] - 1.0).abs() < 1e-12);
        // Third order: the closed loop under u_eq has the two poles and one at zero.
        let a3 = mat(&[
            vec![0.0, 1.0, 0.0],
            vec![0.0, 0.0, 1.0],
            vec![1.0, -1.0, 0.5],
        ]);
        let b3 = vec(&[0.0, 0.0, 1.0]);
        let s3 = ackermann_surface(a3, b3, 3, &[-1.0, -3.0]).unwrap();
        let sb = s3.dot(b3);
        // A_cl = A - B (S B)^-1 S A; its characteristic polynomial is s (s + 1)(s + 3).
        let sa = DVec4::from_array(std::array::from_fn(|j| {
            (0..3).map(|i| s3[i] * at(&a3, i, j)).sum()
        }));
        let acl = DMat4::from_cols_array_2d(&std::array::from_fn(|j| {
            std::array::from_fn(|i| {
                if i < 3 && j < 3 {
                    at(&a3, i, j) - b3[i] * sa[j] / sb
                } else {
                    0.0
                }
            })
        }));
        for lambda in [0.0, -1.0, -3.0] {
            let m = acl - identity(3) * lambda;
            let mut p = m;
            p.col_mut(3)[3] = 1.0;
            assert!(
                p.determinant().abs() < 1e-9,
                "{lambda} is not an eigenvalue"
            );
        }
        // Not controllable: B in an invariant subspace.
        let a2 = mat(&[vec![1.0, 0.0], vec![0.0, 2.0]]);
        assert!(ackermann_surface(a2, vec(&[1.0, 0.0]), 2, &[-1.0]).is_none());
    }
}
