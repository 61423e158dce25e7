//! The arctangent of the electric drive's friction (51), on the simulation's longest chain of
//! dependent operations.
//!
//! The reduction and the minimax coefficients are those of fdlibm's `s_atan.c` (Sun
//! Microsystems, 1993, freely distributable with its notice, which the `libm` crate keeps):
//!
//! - `|x| < 7/16`: `atan(x) = x - x P(x^2)`;
//! - otherwise `atan(x) = atan(c) + atan(t)` with `c` in {1/2, 1, 3/2, inf} and `t` the
//!   reduced argument, `|t| < 7/16`.
//!
//! `P(z) = z (a0 + a1 z + ... + a10 z^10)` is evaluated by Estrin's scheme (pairs, then
//! powers `z^2`, `z^4`, `z^8`) instead of fdlibm's Horner form: about 24 cycles of dependent
//! latency instead of 40, at the same accuracy (within one unit in the last place of `libm`'s
//! result; see the tests). The function is plain Rust with no fused multiply-add, so it gives
//! the same bits natively and in WebAssembly.

/// `atan(c)` high and low parts for `c` = 1/2, 1, 3/2, inf (fdlibm's `atanhi`, `atanlo`).
const ATAN_HI: [f64; 4] = [
    f64::from_bits(0x3FDD_AC67_0561_BB4F),
    f64::from_bits(0x3FE9_21FB_5444_2D18),
    f64::from_bits(0x3FEF_730B_D281_F69B),
    f64::from_bits(0x3FF9_21FB_5444_2D18),
];
const ATAN_LO: [f64; 4] = [
    f64::from_bits(0x3C7A_2B7F_222F_65E2),
    f64::from_bits(0x3C81_A626_3314_5C07),
    f64::from_bits(0x3C70_0788_7AF0_CBBD),
    f64::from_bits(0x3C91_A626_3314_5C07),
];
/// fdlibm's `aT[0..11]`.
const A: [f64; 11] = [
    f64::from_bits(0x3FD5_5555_5555_550D),
    f64::from_bits(0xBFC9_9999_9998_EBC4),
    f64::from_bits(0x3FC2_4924_9200_83FF),
    f64::from_bits(0xBFBC_71C6_FE23_1671),
    f64::from_bits(0x3FB7_45CD_C54C_206E),
    f64::from_bits(0xBFB3_B0F2_AF74_9A6D),
    f64::from_bits(0x3FB1_0D66_A0D0_3D51),
    f64::from_bits(0xBFAD_DE2D_52DE_FD9A),
    f64::from_bits(0x3FA9_7B4B_2476_0DEB),
    f64::from_bits(0xBFA2_B444_2C6A_6C2F),
    f64::from_bits(0x3F90_AD3A_E322_DA11),
];

const TWO_POW_66: f64 = f64::from_bits(0x4410_0000_0000_0000);
const TWO_POW_MINUS_27: f64 = f64::from_bits(0x3E40_0000_0000_0000);

/// `a0 + a1 z + ... + a10 z^10` by Estrin's scheme.
#[inline(always)]
fn q(z: f64) -> f64 {
    let z2 = z * z;
    let z4 = z2 * z2;
    let z8 = z4 * z4;
    let p01 = A[0] + A[1] * z;
    let p23 = A[2] + A[3] * z;
    let p45 = A[4] + A[5] * z;
    let p67 = A[6] + A[7] * z;
    let p89 = A[8] + A[9] * z;
    let r0 = p01 + p23 * z2;
    let r1 = p45 + p67 * z2;
    let r2 = p89 + A[10] * z2;
    (r0 + r1 * z4) + r2 * z8
}

/// `atan(x)` in radians, in `[-pi/2, pi/2]`; NaN for NaN.
#[inline(always)]
pub fn atan(x: f64) -> f64 {
    let a = x.abs();
    if x.is_nan() {
        return x;
    }
    if a >= TWO_POW_66 {
        return ATAN_HI[3].copysign(x);
    }
    if a < 0.4375 {
        if a < TWO_POW_MINUS_27 {
            // |x| < 2^-27: atan(x) = x to the last bit.
            return x;
        }
        let z = x * x;
        return x - (x * z) * q(z);
    }
    let (id, t) = if a < 0.6875 {
        (0, (2.0 * a - 1.0) / (2.0 + a))
    } else if a < 1.1875 {
        (1, (a - 1.0) / (a + 1.0))
    } else if a < 2.4375 {
        (2, (a - 1.5) / (1.0 + 1.5 * a))
    } else {
        (3, -1.0 / a)
    };
    let z = t * t;
    let r = ATAN_HI[id] - (((t * z) * q(z) - ATAN_LO[id]) - t);
    r.copysign(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::uniform_pm1;

    /// Distance in units in the last place.
    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    #[test]
    fn within_one_ulp_of_libm_everywhere() {
        let mut worst = 0;
        // Dense over the reduction intervals, then log-uniform over 1e-10 .. 1e20.
        for k in 0..=400_000 {
            let x = -4.0 + 8.0 * k as f64 / 400_000.0;
            worst = worst.max(ulps(atan(x), libm::atan(x)));
        }
        for k in 0..200_000 {
            let e = -10.0 + 30.0 * (uniform_pm1(7, 0, k) + 1.0) / 2.0;
            let x = 10f64.powf(e) * uniform_pm1(7, 1, k).signum();
            worst = worst.max(ulps(atan(x), libm::atan(x)));
        }
        assert!(worst <= 1, "{worst} ulp from libm");
    }

    #[test]
    fn special_values() {
        use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};
        assert_eq!(atan(0.0), 0.0);
        assert!(atan(-0.0).is_sign_negative());
        assert_eq!(atan(1.0), FRAC_PI_4);
        assert_eq!(atan(f64::INFINITY), FRAC_PI_2);
        assert_eq!(atan(f64::NEG_INFINITY), -FRAC_PI_2);
        assert_eq!(atan(1e300), FRAC_PI_2);
        assert!(atan(f64::NAN).is_nan());
        assert_eq!(atan(1e-12), 1e-12);
        for x in [0.3, 0.5, 0.9, 2.0, 5.0, 1e6] {
            assert_eq!(atan(-x), -atan(x));
        }
    }
}
