//! The textbook twins of controllers I and II: each equation written as the report writes it,
//! on a dense regressor `xi` of every rule, with no folding, no sparsity and no fused pass.
//! They are slow and plain on purpose; a randomized test below checks that the fast laws in
//! `fuzzy_known_g.rs` and `fuzzy_unknown_g.rs` give the same `u`, `k_s` and adaptation
//! rates on thousands of random states and designs.

use super::anti_windup::AntiWindup;
use super::gains::{k_s_known_g, k_s_unknown_g, UnknownGTerms};
use super::ControlOutput;
use crate::fuzzy::Partition;
use crate::tracking::projection::proj_vec;
use crate::tracking::sliding_surface::SlidingSurface;

/// The dense regressor (12): `xi_l = prod_j mu_{F_j^l}(v_j) / sum_l prod_j mu_{F_j^l}(v_j)`
/// over the full rule grid, the first input varying slowest. `None` when no rule fires.
pub fn regressor(partitions: &[Partition], v: &[f64]) -> Option<Vec<f64>> {
    let counts: Vec<usize> = partitions.iter().map(|p| p.sets.len()).collect();
    let m: usize = counts.iter().product();
    let mut numerators = vec![0.0; m];
    for (l, num) in numerators.iter_mut().enumerate() {
        // Rule l's set of input j: the digits of l in the mixed radix of the set counts.
        let mut rest = l;
        let mut product = 1.0;
        for j in (0..partitions.len()).rev() {
            let set = rest % counts[j];
            rest /= counts[j];
            product *= partitions[j].sets[set].grade(v[j]);
        }
        *num = product;
    }
    let denominator: f64 = numerators.iter().sum();
    (denominator > 0.0).then(|| numerators.iter().map(|n| n / denominator).collect())
}

/// The dense regressor of a Gaussian RBF network: `xi_i = exp(-sum_j ((v_j - c_ij) / w_j)^2 /
/// 2)` for every unit `i` (at `centres[i]`), divided by the sum when `normalised`. `None` when a
/// normalised network has no activation at all.
pub fn rbf_regressor(
    centres: &[Vec<f64>],
    widths: &[f64],
    normalised: bool,
    v: &[f64],
) -> Option<Vec<f64>> {
    let raw: Vec<f64> = centres
        .iter()
        .map(|c| {
            let d2: f64 = (0..v.len())
                .map(|j| ((v[j] - c[j]) / widths[j]).powi(2))
                .sum();
            (-d2 / 2.0).exp()
        })
        .collect();
    let total: f64 = raw.iter().sum();
    if !normalised {
        return Some(raw);
    }
    (total > 0.0).then(|| raw.iter().map(|r| r / total).collect())
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// The design of controller I, as the report states it.
#[derive(Clone, Debug)]
pub struct DesignI {
    /// The sliding surface `s`.
    pub surface: SlidingSurface,
    /// `mu > 0`.
    pub mu: f64,
    /// `gamma_f > 0` of (25).
    pub gamma_f: f64,
    /// `[theta_under, theta_bar]` of every component (22).
    pub bounds: [f64; 2],
    /// `d_f` of (21).
    pub d_f: f64,
    /// `eps1`, `eps2` of (33).
    pub eps: [f64; 2],
    /// `(d, eps3)` when the disturbance term of (33) is in use.
    pub disturbance: Option<(f64, f64)>,
    /// `(u_max, protection)` under an actuator limit.
    pub limit: Option<(f64, AntiWindup)>,
}

/// The `sigma` of the adaptation laws under an actuator limit (report section 6): frozen while
/// the command `u` is beyond `u_max`, or the modified sliding variable `sigma - chi`.
pub fn adaptation_sigma(limit: Option<(f64, AntiWindup)>, sigma: f64, u: f64, chi: f64) -> f64 {
    match limit {
        Some((u_max, AntiWindup::Freeze)) if u.abs() > u_max => 0.0,
        Some((_, AntiWindup::Modified)) => sigma - chi,
        _ => sigma,
    }
}

/// Controller I at one instant: control law (27) with `u_s = -k_s sigma` (32) and `k_s` from
/// (33), and the adaptation law (25). Returns the output and the dense `theta_f'`.
pub fn controller_i(
    d: &DesignI,
    g: f64,
    xi: &[f64],
    e: &[f64; 2],
    xd_n: f64,
    theta_f: &[f64],
    chi: f64,
) -> (ControlOutput, Vec<f64>) {
    let m = xi.len();
    let sigma = d.surface.sigma(e);
    let k_dot_e = d.surface.k_dot_e(e);
    // h >= ||xi_f|| ||theta_bar - theta_under|| (section 4.3.2).
    let width: Vec<f64> = vec![d.bounds[1] - d.bounds[0]; m];
    let h = norm(xi) * norm(&width);
    let k_s = k_s_known_g(d.d_f, d.eps[0], h, d.eps[1], d.disturbance); // (33)
    let u_s = -k_s * sigma; // (32)
    let f_hat = dot(theta_f, xi); // theta_f^T xi_f (13)
    let u = (1.0 / g) * (-f_hat - d.mu * sigma + xd_n - k_dot_e + u_s); // (27)
                                                                        // (25): theta_f' = Proj(gamma_f sigma xi_f), with Proj of (14)-(16).
    let sigma_a = adaptation_sigma(d.limit, sigma, u, chi);
    let alpha: Vec<f64> = xi.iter().map(|x| d.gamma_f * sigma_a * x).collect();
    let mut rates = vec![0.0; m];
    proj_vec(
        theta_f,
        &alpha,
        &vec![d.bounds[0]; m],
        &vec![d.bounds[1]; m],
        &mut rates,
    );
    (
        ControlOutput {
            u,
            sigma,
            k_s,
            g_hat: g,
        },
        rates,
    )
}

/// The design of controller II, as the report states it.
#[derive(Clone, Debug)]
pub struct DesignII {
    /// The sliding surface `s`.
    pub surface: SlidingSurface,
    /// `mu > 0`.
    pub mu: f64,
    /// `[gamma_f, gamma_g]` of (48).
    pub gamma: [f64; 2],
    /// Bounds of `theta_f` (22) and of `theta_g` (41).
    pub bounds: [[f64; 2]; 2],
    /// `d_f` of (21) and `d_g` of (40).
    pub d: [f64; 2],
    /// `eps1`, `eps2`, `eps3` of (50).
    pub eps: [f64; 3],
    /// `(d, eps4)` when the disturbance term of (50) is in use.
    pub disturbance: Option<(f64, f64)>,
    /// `g_lower` of (44) and (50).
    pub g_lower: f64,
    /// `(u_max, protection)` under an actuator limit.
    pub limit: Option<(f64, AntiWindup)>,
}

/// Controller II at one instant: `u_a` (42), control law (44) = (47) with `u_s = -k_s sigma`
/// and `k_s` from (50), and the adaptation laws of (48). Returns the output and the dense
/// `theta_f'` and `theta_g'`.
pub fn controller_ii(
    d: &DesignII,
    xi: &[f64],
    e: &[f64; 2],
    xd_n: f64,
    theta_f: &[f64],
    theta_g: &[f64],
    chi: f64,
) -> (ControlOutput, Vec<f64>, Vec<f64>) {
    let m = xi.len();
    let sigma = d.surface.sigma(e);
    let k_dot_e = d.surface.k_dot_e(e);
    let (f_hat, g_hat) = (dot(theta_f, xi), dot(theta_g, xi)); // (13)
    let u_a = (1.0 / g_hat) * (-f_hat + xd_n - k_dot_e); // (42)
                                                         // h_f >= ||xi_f|| ||theta_f_bar - theta_f_under||, h_g >= ||xi_g|| ||..|| |u_a| (4.3.4).
    let width = |b: [f64; 2]| norm(&vec![b[1] - b[0]; m]);
    let h_f = norm(xi) * width(d.bounds[0]);
    let h_g = norm(xi) * width(d.bounds[1]) * u_a.abs();
    let terms = UnknownGTerms {
        d_f: d.d[0],
        d_g: d.d[1],
        h_f,
        h_g,
        u_a,
        g_lower: d.g_lower,
    };
    let k_s = k_s_unknown_g(&terms, d.eps, d.disturbance); // (50)
    let u_s = -k_s * sigma;
    let u = u_a - (1.0 / d.g_lower) * d.mu * sigma + u_s; // (44), (47)
                                                          // (48): theta_f' = Proj(gamma_f sigma xi_f), theta_g' = Proj(gamma_g sigma xi_g u_a).
    let project = |theta: &[f64], alpha: Vec<f64>, b: [f64; 2]| {
        let mut out = vec![0.0; m];
        proj_vec(theta, &alpha, &vec![b[0]; m], &vec![b[1]; m], &mut out);
        out
    };
    let sigma_a = adaptation_sigma(d.limit, sigma, u, chi);
    let rates_f = project(
        theta_f,
        xi.iter().map(|x| d.gamma[0] * sigma_a * x).collect(),
        d.bounds[0],
    );
    let rates_g = project(
        theta_g,
        xi.iter().map(|x| d.gamma[1] * sigma_a * x * u_a).collect(),
        d.bounds[1],
    );
    (
        ControlOutput {
            u,
            sigma,
            k_s,
            g_hat,
        },
        rates_f,
        rates_g,
    )
}

#[cfg(test)]
mod tests {
    use super::super::anti_windup::Limit;
    use super::super::test_support::Bench;
    use super::super::{FuzzyKnownG, FuzzyUnknownG};
    use super::*;
    use crate::fuzzy::{FuzzySystem, Membership};
    use crate::rng::uniform_pm1;
    use crate::tracking::approximator::Approximator;
    use crate::tracking::plant::{ElectricDrive, Plant};

    /// A uniform value in `[lo, hi]` for draw `k` of stream `s`.
    fn draw(s: u64, k: u64, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * 0.5 * (uniform_pm1(2024, s, k) + 1.0)
    }

    /// The same law over the dense regressor (the simulation's stage for an RBF grid):
    /// returns its output and rates, which must agree with the sparse stage's.
    fn dense_stage<L: super::super::AdaptiveLaw>(
        law: &mut L,
        limit: Option<Limit>,
        mut bench: Bench,
        plant: &Plant,
        (x, e, xd_n): ([f64; 2], [f64; 2], f64),
    ) -> (ControlOutput, Bench) {
        use super::super::anti_windup::Unlimited;
        use super::super::Adapted;
        let out = match limit {
            None => bench.evaluate(
                &mut Adapted::<_, _, true> {
                    law,
                    adapt: Unlimited,
                },
                plant,
                x,
                e,
                xd_n,
            ),
            Some(l) => bench.evaluate(
                &mut Adapted::<_, _, true> { law, adapt: l },
                plant,
                x,
                e,
                xd_n,
            ),
        };
        (out, bench)
    }

    /// The dense stage's output and rates against the sparse stage's, to round-off.
    fn assert_dense_agrees(sparse: (&ControlOutput, &Bench), dense: (&ControlOutput, &Bench)) {
        let near = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()));
        let (s, d) = (sparse.0, dense.0);
        assert!(
            near(s.u, d.u) && near(s.k_s, d.k_s) && near(s.g_hat, d.g_hat),
            "{s:?} {d:?}"
        );
        let rates = |b: &Bench| [b.rate_f.clone(), b.rate_g.clone()].concat();
        for (a, b) in rates(sparse.1).iter().zip(rates(dense.1)) {
            assert!(near(*a, b), "rate {a} against {b}");
        }
    }

    /// An approximator and its textbook regressor.
    enum Basis {
        Fuzzy(Vec<Partition>),
        Rbf(crate::neural::RbfNetwork),
    }

    impl Basis {
        fn approximator(&self) -> Approximator {
            match self {
                Basis::Fuzzy(p) => Approximator::Fuzzy(FuzzySystem::new(p.clone())),
                Basis::Rbf(n) => Approximator::Rbf(n.clone()),
            }
        }

        /// The dense `xi` as the report (12) or the Gaussian formula writes it.
        fn dense(&self, x: &[f64]) -> Option<Vec<f64>> {
            match self {
                Basis::Fuzzy(p) => regressor(p, x),
                Basis::Rbf(n) => {
                    let centres: Vec<Vec<f64>> = (0..n.units()).map(|i| n.centre(i)).collect();
                    rbf_regressor(&centres, &n.widths(), n.normalised(), x)
                }
            }
        }
    }

    /// The fuzzy systems below, and two RBF networks: a normalised 3 x 4 grid, and raw
    /// Gaussians at seven given centres.
    fn bases() -> Vec<Basis> {
        use crate::neural::{Layout, RbfNetwork};
        let mut out: Vec<Basis> = systems().into_iter().map(Basis::Fuzzy).collect();
        let axes = vec![vec![-2.0, 0.0, 2.0], vec![-30.0, -10.0, 10.0, 30.0]];
        out.push(Basis::Rbf(RbfNetwork::new(
            Layout::Grid(axes),
            &[2.0, 20.0],
            true,
        )));
        let centres: Vec<Vec<f64>> = (0..7)
            .map(|i| vec![-1.5 + 0.5 * i as f64, -30.0 + 10.0 * i as f64])
            .collect();
        out.push(Basis::Rbf(RbfNetwork::new(
            Layout::Centres {
                centres,
                capacity: 7,
            },
            &[1.0, 15.0],
            false,
        )));
        out
    }

    /// The Example sets as shoulder triangles (the fast 2 x 2 block), or as the same sets
    /// given explicitly (the general sparse path).
    fn systems() -> [Vec<Partition>; 3] {
        let shoulder = crate::fuzzy::example_partitions();
        let mut explicit = shoulder.clone();
        for p in &mut explicit {
            p.centres = None;
        }
        // A third: Gaussians and triangles that overlap three at a time, so more rules fire
        // at once and the grades do not sum to one before (12) normalises them.
        let mut wide = explicit.clone();
        wide[0].sets = vec![
            Membership::Gaussian([-1.0, 0.8]),
            Membership::Gaussian([1.0, 0.8]),
        ];
        wide[1].sets = (0..7)
            .map(|i| {
                let c = -30.0 + 10.0 * i as f64;
                Membership::Triangle([c - 25.0, c, c + 25.0])
            })
            .collect();
        wide[1].labels = (0..7).map(|i| format!("T{i}")).collect();
        [shoulder, explicit, wide]
    }

    /// No limit, freeze or the modified variable, in turn, with `u_max` at half or twice `|u|`.
    fn limit_of(k: u64, u: f64) -> Option<(f64, AntiWindup)> {
        let u_max = if k % 2 == 0 { 0.5 } else { 2.0 } * u.abs().max(1e-3);
        match k % 3 {
            0 => None,
            1 => Some((u_max, AntiWindup::Freeze)),
            _ => Some((u_max, AntiWindup::Modified)),
        }
    }

    /// Relative closeness, scaled by the sizes of the terms that were summed.
    fn close(a: f64, b: f64, scale: f64) -> bool {
        (a - b).abs() <= 1e-12 * scale.max(1.0)
    }

    #[test]
    fn the_fast_controller_i_is_its_textbook_twin() {
        let plant = Plant::ElectricDrive(ElectricDrive::new(0.1, 10.0));
        let mut compared = 0;
        for basis in bases() {
            for k in 0..2500u64 {
                let lo = draw(1, k, -300.0, 0.0);
                let design = DesignI {
                    surface: SlidingSurface::new(vec![draw(2, k, 1.0, 80.0)]),
                    mu: draw(3, k, 1.0, 500.0),
                    gamma_f: draw(4, k, 10.0, 20000.0),
                    bounds: [lo, lo + draw(5, k, 1.0, 400.0)],
                    d_f: draw(6, k, 0.0, 100.0),
                    eps: [draw(7, k, 1.0, 100.0), draw(8, k, 1.0, 100.0)],
                    disturbance: (k % 2 == 0)
                        .then(|| (draw(9, k, 0.0, 200.0), draw(10, k, 1.0, 100.0))),
                    limit: None,
                };
                let approx = basis.approximator();
                let m = approx.capacity();
                let mut fast = FuzzyKnownG::new(
                    design.surface.clone(),
                    design.mu,
                    design.gamma_f,
                    design.bounds,
                    design.d_f,
                    design.eps,
                    design.disturbance,
                    approx,
                );
                // Parameters inside the bounds, some exactly on one (where Proj may stop).
                let theta: Vec<f64> = (0..m as u64)
                    .map(|i| match (k + i) % 5 {
                        0 => design.bounds[0],
                        1 => design.bounds[1],
                        _ => draw(11, k * 64 + i, design.bounds[0], design.bounds[1]),
                    })
                    .collect();
                let x = [draw(12, k, -2.5, 2.5), draw(13, k, -35.0, 35.0)];
                let e = [draw(14, k, -0.1, 0.1), draw(15, k, -3.0, 3.0)];
                let xd_n = draw(16, k, -1500.0, 1500.0);
                let Some(xi) = basis.dense(&x) else {
                    continue;
                };
                // A third of the cases under each actuator protection, with the limit well
                // below or above the command (never at it, where rounding could decide).
                let chi = draw(17, k, -0.5, 0.5);
                let (free, _) = controller_i(&design, plant.g(&x), &xi, &e, xd_n, &theta, chi);
                let design = DesignI {
                    limit: limit_of(k, free.u),
                    ..design
                };
                fast.limit = design.limit.and_then(|(u, m)| Limit::new(Some(u), m));
                let (want, rates) = controller_i(&design, plant.g(&x), &xi, &e, xd_n, &theta, chi);
                let mut bench = Bench::new(theta.clone(), Vec::new());
                bench.chi = chi;
                let got = bench.evaluate(&mut fast, &plant, x, e, xd_n);
                let mut twin = Bench::new(theta.clone(), Vec::new());
                twin.chi = chi;
                let limit = fast.limit;
                let (dense, twin) = dense_stage(&mut fast, limit, twin, &plant, (x, e, xd_n));
                assert_dense_agrees((&got, &bench), (&dense, &twin));
                let scale = want.k_s * want.sigma.abs() + xd_n.abs() + 200.0;
                assert!(close(got.sigma, want.sigma, 1.0), "sigma at {k}");
                assert!(
                    close(got.k_s, want.k_s, want.k_s),
                    "k_s at {k}: {} {}",
                    got.k_s,
                    want.k_s
                );
                assert!(
                    close(got.u, want.u, scale / 100.0),
                    "u at {k}: {} {}",
                    got.u,
                    want.u
                );
                for (i, (a, b)) in bench.rate_f.iter().zip(&rates).enumerate() {
                    assert!(
                        close(*a, *b, (design.gamma_f * want.sigma).abs()),
                        "rate {i} at {k}: {a} {b}"
                    );
                }
                compared += 1;
            }
        }
        assert!(compared > 12_000, "{compared}");
    }

    #[test]
    fn the_fast_controller_ii_is_its_textbook_twin() {
        let plant = Plant::ElectricDrive(ElectricDrive::new(0.1, 10.0));
        let mut compared = 0;
        for basis in bases() {
            for k in 0..2500u64 {
                let lo_f = draw(21, k, -300.0, 0.0);
                let lo_g = draw(22, k, 1.0, 100.0);
                let design = DesignII {
                    surface: SlidingSurface::new(vec![draw(23, k, 1.0, 80.0)]),
                    mu: draw(24, k, 1.0, 500.0),
                    gamma: [draw(25, k, 10.0, 20000.0), draw(26, k, 10.0, 5000.0)],
                    bounds: [
                        [lo_f, lo_f + draw(27, k, 1.0, 400.0)],
                        [lo_g, lo_g + draw(28, k, 1.0, 200.0)],
                    ],
                    d: [draw(29, k, 0.0, 100.0), draw(30, k, 0.0, 20.0)],
                    eps: [
                        draw(31, k, 1.0, 100.0),
                        draw(32, k, 1.0, 200.0),
                        draw(33, k, 1.0, 100.0),
                    ],
                    disturbance: (k % 2 == 1)
                        .then(|| (draw(34, k, 0.0, 200.0), draw(35, k, 1.0, 100.0))),
                    g_lower: draw(36, k, 1.0, lo_g),
                    limit: None,
                };
                let approx = basis.approximator();
                let m = approx.capacity();
                let mut fast = FuzzyUnknownG::new(
                    design.surface.clone(),
                    design.mu,
                    design.gamma,
                    design.bounds[0],
                    design.bounds[1],
                    design.d,
                    design.eps,
                    design.disturbance,
                    design.g_lower,
                    approx,
                );
                let pick = |b: [f64; 2], s: u64, i: u64| match (k + i) % 4 {
                    0 => b[0],
                    1 => b[1],
                    _ => draw(s, k * 64 + i, b[0], b[1]),
                };
                let theta_f: Vec<f64> = (0..m as u64)
                    .map(|i| pick(design.bounds[0], 37, i))
                    .collect();
                let theta_g: Vec<f64> = (0..m as u64)
                    .map(|i| pick(design.bounds[1], 38, i + 1))
                    .collect();
                let x = [draw(39, k, -2.5, 2.5), draw(40, k, -35.0, 35.0)];
                let e = [draw(41, k, -0.1, 0.1), draw(42, k, -3.0, 3.0)];
                let xd_n = draw(43, k, -1500.0, 1500.0);
                let Some(xi) = basis.dense(&x) else {
                    continue;
                };
                let chi = draw(44, k, -0.5, 0.5);
                let (free, ..) = controller_ii(&design, &xi, &e, xd_n, &theta_f, &theta_g, chi);
                let design = DesignII {
                    limit: limit_of(k, free.u),
                    ..design
                };
                fast.limit = design.limit.and_then(|(u, m)| Limit::new(Some(u), m));
                let (want, rf, rg) = controller_ii(&design, &xi, &e, xd_n, &theta_f, &theta_g, chi);
                let mut bench = Bench::new(theta_f.clone(), theta_g.clone());
                bench.chi = chi;
                let got = bench.evaluate(&mut fast, &plant, x, e, xd_n);
                let mut twin = Bench::new(theta_f.clone(), theta_g.clone());
                twin.chi = chi;
                let limit = fast.limit;
                let (dense, twin) = dense_stage(&mut fast, limit, twin, &plant, (x, e, xd_n));
                assert_dense_agrees((&got, &bench), (&dense, &twin));
                let u_a = want.u + (design.mu / design.g_lower + want.k_s) * want.sigma;
                let scale = (want.k_s * want.sigma).abs() + u_a.abs() + design.mu / design.g_lower;
                assert!(close(got.sigma, want.sigma, 1.0), "sigma at {k}");
                assert!(
                    close(got.k_s, want.k_s, want.k_s),
                    "k_s at {k}: {} {}",
                    got.k_s,
                    want.k_s
                );
                assert!(
                    close(got.u, want.u, scale),
                    "u at {k}: {} {}",
                    got.u,
                    want.u
                );
                let sf = (design.gamma[0] * want.sigma).abs();
                let sg = (design.gamma[1] * want.sigma * u_a).abs();
                for i in 0..m {
                    assert!(close(bench.rate_f[i], rf[i], sf), "theta_f' {i} at {k}");
                    assert!(close(bench.rate_g[i], rg[i], sg), "theta_g' {i} at {k}");
                }
                compared += 1;
            }
        }
        assert!(compared > 12_000, "{compared}");
    }

    #[test]
    fn the_dense_regressor_sums_to_one_and_is_none_outside() {
        let p = crate::fuzzy::example_partitions();
        let xi = regressor(&p, &[0.3, 7.0]).unwrap();
        assert_eq!(xi.len(), 12);
        assert!((xi.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        let mut narrow = p.clone();
        narrow[0].sets = vec![Membership::Triangle([-1.0, 0.0, 1.0])];
        assert!(regressor(&narrow, &[5.0, 0.0]).is_none());
    }
}
