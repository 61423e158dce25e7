//! `exp(x)` as `libm::exp` computes it (FreeBSD's `e_exp.c`: `x = k ln2 + r`, a rational
//! approximation on `r`, then `2^k`), without its branches, for `|x| < 708`: the branches'
//! choices become selects, so a loop of them has no call and no jump, and the compiler runs
//! it two at a time. Each operation is `libm::exp`'s, in its order, so the result is the same
//! to the bit; a test holds the two to each other over the whole range and at every threshold.
//! Surface identification takes 48 of them at every controller sample (`curve_fit.rs`).

// libm's constants, by their bits (as FreeBSD gives them).
const LN2HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
const LN2LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
const INVLN2: f64 = f64::from_bits(0x3ff7_1547_652b_82fe);
const P1: f64 = f64::from_bits(0x3fc5_5555_5555_553e);
const P2: f64 = f64::from_bits(0xbf66_c16c_16be_bd93);
const P3: f64 = f64::from_bits(0x3f11_566a_af25_de2c);
const P4: f64 = f64::from_bits(0xbebb_bd41_c5d2_6bf1);
const P5: f64 = f64::from_bits(0x3e66_3769_72be_a4d0);

/// The largest `|x|` [`exp`] takes: below `libm::exp`'s overflow and underflow branches
/// (`|x| >= 708.39`), where it is the same to the bit.
pub const LIMIT: f64 = 708.0;

/// `e^x` for `|x| < LIMIT` (and NaN), the same to the bit as `libm::exp`.
#[inline(always)]
pub fn exp(x: f64) -> f64 {
    // The high word of |x|, as libm reads it for its thresholds.
    let hx = ((x.to_bits() >> 32) as u32) & 0x7fff_ffff;
    let half = if x.is_sign_negative() { -0.5 } else { 0.5 };
    // |x| > 0.5 ln2: k from x / ln2 rounded half away (for |x| < 1.5 ln2 that is libm's
    // `1 - 2 sign`); else k = 0, with hi = x and lo = 0 (x - 0 ln2hi and 0 ln2lo are those).
    let k = if hx > 0x3fd6_2e42 {
        (INVLN2 * x + half) as i32
    } else {
        0
    };
    let kf = k as f64;
    let hi = x - kf * LN2HI;
    let lo = kf * LN2LO;
    let r = hi - lo;
    let rr = r * r;
    let c = r - rr * (P1 + rr * (P2 + rr * (P3 + rr * (P4 + rr * P5))));
    let y = 1.0 + (r * c / (2.0 - c) - lo + hi);
    // 2^k exactly (k within the normal exponents here); libm returns y itself for k = 0,
    // which is y times one.
    let scaled = y * f64::from_bits(((0x3ff + k) as u64) << 52);
    // |x| <= 2^-28: 1 + x.
    if hx > 0x3e30_0000 {
        scaled
    } else {
        1.0 + x
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::uniform_pm1;

    fn same(x: f64) {
        assert_eq!(
            exp(x).to_bits(),
            libm::exp(x).to_bits(),
            "x = {x:e} ({:#x})",
            x.to_bits()
        );
    }

    #[test]
    fn is_libms_exp_to_the_bit() {
        // At random over the range, on a log scale of |x| and uniformly.
        for k in 0..200_000u64 {
            let u = uniform_pm1(21, 0, k);
            let m = 10f64.powf(-30.0 + 32.85 * uniform_pm1(21, 1, k).abs());
            same(u.signum() * m.min(LIMIT * 0.999_999));
            same(LIMIT * u);
        }
        // Every threshold libm reads, each side of it: 2^-28, 0.5 ln2 and 1.5 ln2 by the
        // high word, and the halves of k.
        for &hx in &[0x3e30_0000u64, 0x3fd6_2e42, 0x3ff0_a2b2] {
            for low in [0u64, 1, 0xffff_ffff, 0x8000_0000] {
                for d in [-1i64, 0, 1] {
                    let bits = (((hx as i64 + d) as u64) << 32) | low;
                    same(f64::from_bits(bits));
                    same(-f64::from_bits(bits));
                }
            }
        }
        for j in -1000..=1000 {
            let x = (j as f64 + 0.5) * std::f64::consts::LN_2;
            for t in [
                x,
                f64::from_bits(x.to_bits() + 1),
                f64::from_bits(x.to_bits() - 1),
            ] {
                same(t.clamp(-LIMIT, LIMIT));
            }
        }
        for x in [0.0, -0.0, 1.0, -1.0, -400.0, LIMIT, -LIMIT, 1e-300, -1e-300] {
            same(x);
        }
        assert!(exp(f64::NAN).is_nan());
    }
}
