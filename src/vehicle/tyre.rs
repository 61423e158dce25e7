//! The tyre: Pacejka's magic formula (MF 5.2, its pure-slip curves and its combined-slip
//! weighting functions), each wheel's peak scaled by the road's friction under it, or a linear
//! tyre (cornering and longitudinal stiffnesses per unit load) for teaching and for the
//! single-track model's closed form.
//!
//! Conventions (SAE-like, x forward, y left): longitudinal slip `kappa = (omega R - v_x) / |v_x|`
//! (positive driving, -1 locked), slip angle `alpha = -atan(v_y / |v_x|)` in the wheel's frame,
//! so that `alpha_f = delta - beta - a r / v` as in Rajamani and a positive `alpha` gives a
//! positive (leftward) force.

use serde::{Deserialize, Serialize};

use crate::error::{check, ConfigError};

/// The MF 5.2 coefficients the lab uses (camber, turn slip and the curves' shifts left out:
/// docs/vehicle-lab.md says which and why). Defaults: CommonRoad's tyre of vehicle 2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MagicFormula {
    /// Longitudinal shape `p_cx1`.
    pub p_cx1: f64,
    /// Longitudinal peak friction `p_dx1` (on the reference surface).
    pub p_dx1: f64,
    /// Longitudinal curvature `p_ex1`.
    pub p_ex1: f64,
    /// Longitudinal slip stiffness per unit load `p_kx1`.
    pub p_kx1: f64,
    /// Lateral shape `p_cy1`.
    pub p_cy1: f64,
    /// Lateral peak friction `p_dy1` (on the reference surface).
    pub p_dy1: f64,
    /// Lateral curvature `p_ey1`.
    pub p_ey1: f64,
    /// Cornering stiffness per unit load `|p_ky1|`, 1/rad (CommonRoad writes it negative).
    pub p_ky1: f64,
    /// Combined slip, `F_x`'s weighting: `r_bx1`, `r_bx2`, `r_cx1`, `r_ex1`.
    pub r_bx1: f64,
    /// See `r_bx1`.
    pub r_bx2: f64,
    /// See `r_bx1`.
    pub r_cx1: f64,
    /// See `r_bx1`.
    pub r_ex1: f64,
    /// Combined slip, `F_y`'s weighting: `r_by1`, `r_by2`, `r_cy1`, `r_ey1`.
    pub r_by1: f64,
    /// See `r_by1`.
    pub r_by2: f64,
    /// See `r_by1`.
    pub r_cy1: f64,
    /// See `r_by1`.
    pub r_ey1: f64,
}

impl Default for MagicFormula {
    /// CommonRoad's `parameters_tire` (vehicle 2, from the ADAMS handbook).
    fn default() -> Self {
        Self {
            p_cx1: 1.6411,
            p_dx1: 1.1739,
            p_ex1: 0.46403,
            p_kx1: 22.303,
            p_cy1: 1.3507,
            p_dy1: 1.0489,
            p_ey1: -0.0074722,
            p_ky1: 21.92,
            r_bx1: 13.276,
            r_bx2: -13.778,
            r_cx1: 1.2568,
            r_ex1: 0.65225,
            r_by1: 7.1433,
            r_by2: 9.1916,
            r_cy1: 1.0719,
            r_ey1: -0.27572,
        }
    }
}

/// Which tyre model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TyreKind {
    /// Pacejka's magic formula with combined slip.
    MagicFormula,
    /// Linear: `F_x = c_x F_z kappa`, `F_y = c_alpha F_z alpha`, no saturation, no coupling.
    Linear,
}

/// The tyre model of every wheel: the kind, and the coefficients of each kind.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TyreConfig {
    /// Which model.
    pub kind: TyreKind,
    /// The magic formula's coefficients.
    pub mf: MagicFormula,
    /// Linear: front cornering stiffness per unit load, 1/rad.
    pub front_cornering: f64,
    /// Linear: rear cornering stiffness per unit load, 1/rad.
    pub rear_cornering: f64,
    /// Linear: longitudinal stiffness per unit load.
    pub longitudinal: f64,
}

impl Default for TyreConfig {
    fn default() -> Self {
        let mf = MagicFormula::default();
        Self {
            kind: TyreKind::MagicFormula,
            front_cornering: mf.p_ky1,
            rear_cornering: mf.p_ky1,
            longitudinal: mf.p_kx1,
            mf,
        }
    }
}

impl TyreConfig {
    /// A linear tyre with these stiffnesses per unit load.
    pub fn linear(front_cornering: f64, rear_cornering: f64, longitudinal: f64) -> Self {
        Self {
            kind: TyreKind::Linear,
            front_cornering,
            rear_cornering,
            longitudinal,
            ..Self::default()
        }
    }

    /// Checks every coefficient, naming the field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let m = &self.mf;
        check::within("car.tyre.mf.p_cx1", m.p_cx1, 0.1, 3.0)?;
        check::within("car.tyre.mf.p_dx1", m.p_dx1, 0.1, 3.0)?;
        check::within("car.tyre.mf.p_ex1", m.p_ex1, -10.0, 1.0)?;
        check::within("car.tyre.mf.p_kx1", m.p_kx1, 1.0, 200.0)?;
        check::within("car.tyre.mf.p_cy1", m.p_cy1, 0.1, 3.0)?;
        check::within("car.tyre.mf.p_dy1", m.p_dy1, 0.1, 3.0)?;
        check::within("car.tyre.mf.p_ey1", m.p_ey1, -10.0, 1.0)?;
        check::within("car.tyre.mf.p_ky1", m.p_ky1, 1.0, 200.0)?;
        for (f, v) in [
            ("car.tyre.mf.r_bx1", m.r_bx1),
            ("car.tyre.mf.r_bx2", m.r_bx2),
            ("car.tyre.mf.r_cx1", m.r_cx1),
            ("car.tyre.mf.r_ex1", m.r_ex1),
            ("car.tyre.mf.r_by1", m.r_by1),
            ("car.tyre.mf.r_by2", m.r_by2),
            ("car.tyre.mf.r_cy1", m.r_cy1),
            ("car.tyre.mf.r_ey1", m.r_ey1),
        ] {
            check::within(f, v, -100.0, 100.0)?;
        }
        check::within("car.tyre.front_cornering", self.front_cornering, 0.5, 200.0)?;
        check::within("car.tyre.rear_cornering", self.rear_cornering, 0.5, 200.0)?;
        check::within("car.tyre.longitudinal", self.longitudinal, 0.5, 200.0)?;
        Ok(())
    }

    /// The longitudinal force's largest slope per unit load (at zero slip).
    pub fn longitudinal_origin_slope(&self) -> f64 {
        match self.kind {
            TyreKind::MagicFormula => self.mf.p_kx1,
            TyreKind::Linear => self.longitudinal,
        }
    }
}

/// The magic formula `y = D sin(C atan(B x - E (B x - atan(B x))))`.
#[inline]
pub fn magic(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    d * libm::sin(c * libm::atan(bx - e * (bx - libm::atan(bx))))
}

/// The combined-slip weighting `G = cos(C atan(B x - E (B x - atan(B x))))` (no shift).
#[inline]
pub fn weighting(b: f64, c: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    libm::cos(c * libm::atan(bx - e * (bx - libm::atan(bx))))
}

impl MagicFormula {
    /// Pure longitudinal force `F_x0(kappa)`, N, under load `fz` on a surface whose peak is
    /// `scale` times the reference's: `D = scale p_dx1 F_z`, `K = p_kx1 F_z`, `B = K/(C D)`.
    pub fn pure_longitudinal(&self, kappa: f64, fz: f64, scale: f64) -> f64 {
        let d = scale * self.p_dx1 * fz;
        if d <= 0.0 {
            return 0.0;
        }
        let b = self.p_kx1 * fz / (self.p_cx1 * d);
        magic(b, self.p_cx1, d, self.p_ex1, kappa)
    }

    /// Pure lateral force `F_y0(alpha)`, N, as [`MagicFormula::pure_longitudinal`].
    pub fn pure_lateral(&self, alpha: f64, fz: f64, scale: f64) -> f64 {
        let d = scale * self.p_dy1 * fz;
        if d <= 0.0 {
            return 0.0;
        }
        let b = self.p_ky1 * fz / (self.p_cy1 * d);
        magic(b, self.p_cy1, d, self.p_ey1, alpha)
    }

    /// Combined slip (MF 5.2): `F_x = G_x,alpha F_x0`, `F_y = G_y,kappa F_y0`, with
    /// `B_x,alpha = r_bx1 cos(atan(r_bx2 kappa))` and `B_y,kappa = r_by1 cos(atan(r_by2 alpha))`,
    /// computed as `cos(atan(z)) = 1 / sqrt(1 + z^2)` (the twin [`MagicFormula::combined_textbook`]
    /// keeps the formula as written; a test holds them together).
    pub fn combined(&self, kappa: f64, alpha: f64, fz: f64, scale: f64) -> [f64; 2] {
        let fx0 = self.pure_longitudinal(kappa, fz, scale);
        let fy0 = self.pure_lateral(alpha, fz, scale);
        let zx = self.r_bx2 * kappa;
        let bxa = self.r_bx1 / (1.0 + zx * zx).sqrt();
        let gxa = weighting(bxa, self.r_cx1, self.r_ex1, alpha);
        let zy = self.r_by2 * alpha;
        let byk = self.r_by1 / (1.0 + zy * zy).sqrt();
        let gyk = weighting(byk, self.r_cy1, self.r_ey1, kappa);
        [gxa * fx0, gyk * fy0]
    }

    /// [`MagicFormula::combined`] as MF 5.2 writes it, `cos(atan(...))` and all.
    pub fn combined_textbook(&self, kappa: f64, alpha: f64, fz: f64, scale: f64) -> [f64; 2] {
        let fx0 = self.pure_longitudinal(kappa, fz, scale);
        let fy0 = self.pure_lateral(alpha, fz, scale);
        let bxa = self.r_bx1 * libm::cos(libm::atan(self.r_bx2 * kappa));
        let gxa = weighting(bxa, self.r_cx1, self.r_ex1, alpha);
        let byk = self.r_by1 * libm::cos(libm::atan(self.r_by2 * alpha));
        let gyk = weighting(byk, self.r_cy1, self.r_ey1, kappa);
        [gxa * fx0, gyk * fy0]
    }
}

/// The forces of one tyre in its own frame, N: `[F_x, F_y]`, under load `fz` and friction
/// scale `scale`; `front` picks the axle's linear stiffness.
#[inline]
pub fn forces(
    tyre: &TyreConfig,
    kappa: f64,
    alpha: f64,
    fz: f64,
    scale: f64,
    front: bool,
) -> [f64; 2] {
    if fz <= 0.0 {
        return [0.0, 0.0];
    }
    match tyre.kind {
        TyreKind::MagicFormula => tyre.mf.combined(kappa, alpha, fz, scale),
        TyreKind::Linear => {
            let c = if front {
                tyre.front_cornering
            } else {
                tyre.rear_cornering
            };
            [tyre.longitudinal * fz * kappa, c * fz * alpha]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slope_at_the_origin_is_bcd_and_the_peak_is_d() {
        let m = MagicFormula::default();
        let fz = 4000.0;
        let h = 1e-7;
        let kx = m.pure_longitudinal(h, fz, 1.0) / h;
        assert!((kx / (m.p_kx1 * fz) - 1.0).abs() < 1e-6, "{kx}");
        let ky = m.pure_lateral(h, fz, 1.0) / h;
        assert!((ky / (m.p_ky1 * fz) - 1.0).abs() < 1e-6, "{ky}");
        // The slope holds on a slippery road, the peak scales with it.
        let ice = m.pure_lateral(h, fz, 0.1) / h;
        assert!((ice / ky - 1.0).abs() < 1e-6);
        let peak = (1..2000)
            .map(|i| m.pure_longitudinal(i as f64 * 5e-4, fz, 0.5))
            .fold(0.0, f64::max);
        assert!((peak / (0.5 * m.p_dx1 * fz) - 1.0).abs() < 1e-4, "{peak}");
    }

    #[test]
    fn curves_are_odd_and_combined_slip_only_takes_force_away() {
        let m = MagicFormula::default();
        for &(k, a) in &[
            (0.05, 0.02),
            (-0.2, 0.1),
            (0.5, -0.3),
            (-1.0, 0.0),
            (0.0, 0.2),
        ] {
            let [fx, fy] = m.combined(k, a, 3000.0, 1.0);
            let [fxm, fym] = m.combined(-k, -a, 3000.0, 1.0);
            assert!((fx + fxm).abs() < 1e-9 && (fy + fym).abs() < 1e-9);
            assert!(fx.abs() <= m.pure_longitudinal(k, 3000.0, 1.0).abs() + 1e-9);
            assert!(fy.abs() <= m.pure_lateral(a, 3000.0, 1.0).abs() + 1e-9);
            // Each force opposes its slip: the tyre dissipates.
            assert!(fx * k >= 0.0 && fy * a >= 0.0);
        }
        // Pure slip is untouched by the weighting.
        let [fx, fy] = m.combined(0.1, 0.0, 3000.0, 1.0);
        assert_eq!(fx, m.pure_longitudinal(0.1, 3000.0, 1.0));
        assert_eq!(fy, 0.0);
    }

    #[test]
    fn the_fast_combined_slip_agrees_with_the_textbook_one() {
        let m = MagicFormula::default();
        let u = |i: u64, lo: f64, hi: f64| {
            lo + (hi - lo) * 0.5 * (1.0 + crate::rng::uniform_pm1(7, i % 4, i / 4))
        };
        for n in 0..2000u64 {
            let k = u(4 * n, -1.0, 1.0);
            let a = u(4 * n + 1, -1.5, 1.5);
            let fz = u(4 * n + 2, 100.0, 8000.0);
            let s = u(4 * n + 3, 0.03, 1.2);
            let [fx, fy] = m.combined(k, a, fz, s);
            let [tx, ty] = m.combined_textbook(k, a, fz, s);
            let tol = 1e-12 * fz;
            assert!(
                (fx - tx).abs() <= tol && (fy - ty).abs() <= tol,
                "{k} {a}: {fx} {tx} {fy} {ty}"
            );
        }
    }

    #[test]
    fn linear_tyre_and_validation() {
        let t = TyreConfig::linear(20.0, 25.0, 22.0);
        assert_eq!(forces(&t, 0.01, 0.02, 1000.0, 1.0, true), [220.0, 400.0]);
        assert_eq!(forces(&t, 0.01, 0.02, 1000.0, 1.0, false)[1], 500.0);
        assert_eq!(forces(&t, 0.01, 0.02, 0.0, 1.0, false), [0.0, 0.0]);
        let bad = TyreConfig::linear(-1.0, 25.0, 22.0);
        let e = bad.validate().unwrap_err();
        assert_eq!(e.field, "car.tyre.front_cornering");
        assert!(TyreConfig::default().validate().is_ok());
    }
}
