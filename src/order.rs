//! Sorting, in one place: every sort of the crate goes through these few functions, so the
//! wasm module holds one copy of the sorting code for each instead of one a call site (a
//! stable sort is about 8 kB of code each time it is instantiated; docs/speed.md).
//!
//! Each is an unstable sort under a strict total order, which has exactly one sorted
//! arrangement, so its result is the stable sort's: [`f64::total_cmp`] tells apart only
//! values with different bits, and ties of a ranking go by index. A test compares each with
//! the standard library's stable sort on random input.

use std::cmp::Ordering;

/// `v` from the lowest up by [`f64::total_cmp`] (`-NaN < -inf < ... < -0 < +0 < ... < NaN`).
#[inline(never)]
pub fn ascending(v: &mut [f64]) {
    v.sort_unstable_by(f64::total_cmp);
}

/// The indices of `keys` from the lowest key up by [`f64::total_cmp`], ties by index: the
/// order in which a stable sort of `keys` would put them.
#[inline(never)]
pub fn ranking(keys: &[f64]) -> Vec<usize> {
    ranking_by(keys.len(), &|a, b| keys[a].total_cmp(&keys[b]))
}

/// The indices `0..n` in the order of `cmp`, ties by index: the order in which a stable sort
/// by `cmp` would put the items.
#[inline(never)]
pub fn ranking_by(n: usize, cmp: &dyn Fn(usize, usize) -> Ordering) -> Vec<usize> {
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_unstable_by(|&a, &b| cmp(a, b).then(a.cmp(&b)));
    order
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::uniform_pm1;

    /// Random keys with many ties and the special values.
    fn keys(seed: u64, n: usize) -> Vec<f64> {
        let u = |i: usize, j: u64| 0.5 * (uniform_pm1(seed, j, i as u64) + 1.0);
        (0..n)
            .map(|i| match (u(i, 0) * 10.0) as usize {
                0 => f64::NAN,
                1 => -0.0,
                2 => 0.0,
                3 => f64::NEG_INFINITY,
                4 => f64::INFINITY,
                _ => (u(i, 1) * 6.0).floor() - 3.0,
            })
            .collect()
    }

    #[test]
    fn each_sort_agrees_with_the_stable_sort() {
        for (seed, n) in [0, 1, 2, 5, 19, 20, 21, 64, 300].into_iter().enumerate() {
            let k = keys(seed as u64, n);
            let mut stable = k.clone();
            stable.sort_by(f64::total_cmp);
            let mut ours = k.clone();
            ascending(&mut ours);
            assert_eq!(
                ours.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                stable.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
            );
            let mut idx: Vec<usize> = (0..n).collect();
            idx.sort_by(|&a, &b| k[a].total_cmp(&k[b]));
            assert_eq!(ranking(&k), idx, "n = {n}");
            // By a coarser order (the sign alone), where most items tie.
            let sign = |a: usize, b: usize| k[a].is_sign_negative().cmp(&k[b].is_sign_negative());
            let mut idx: Vec<usize> = (0..n).collect();
            idx.sort_by(|&a, &b| sign(a, b));
            assert_eq!(ranking_by(n, &sign), idx, "n = {n}");
        }
    }
}
