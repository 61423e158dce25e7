//! Seeded, counter-based random numbers: the value for a given (seed, stream, index) is fixed,
//! so a run is reproducible and any sample can be computed without replaying the ones before.

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mixer.
pub fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Uniform value in `[-1, 1)` for sample `index` of stream `stream` under `seed`.
pub fn uniform_pm1(seed: u64, stream: u64, index: u64) -> f64 {
    let h = splitmix64(splitmix64(seed ^ stream.wrapping_mul(0xD1B5_4A32_D192_ED03)) ^ index);
    // 53 random bits mapped to [0, 1), then to [-1, 1).
    let unit = (h >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
    2.0 * unit - 1.0
}

/// A standard normal value for sample `index` of stream `stream`, by the Box-Muller transform
/// of two seeded uniforms (streams `stream` and `stream + 1`).
pub fn normal(seed: u64, stream: u64, index: u64) -> f64 {
    let u1 = 0.5 * (uniform_pm1(seed, stream, index) + 1.0);
    let u2 = 0.5 * (uniform_pm1(seed, stream + 1, index) + 1.0);
    let r = (-2.0 * libm::log(1.0 - u1)).sqrt();
    r * libm::cos(2.0 * std::f64::consts::PI * u2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deterministic_and_in_range() {
        let mut sum = 0.0;
        for i in 0..10_000 {
            let v = uniform_pm1(7, 1, i);
            assert_eq!(v, uniform_pm1(7, 1, i));
            assert!((-1.0..1.0).contains(&v));
            sum += v;
        }
        // Mean of 10k uniforms on [-1, 1): standard error about 0.0058.
        assert!((sum / 10_000.0).abs() < 0.03);
    }

    #[test]
    fn streams_and_seeds_differ() {
        assert_ne!(uniform_pm1(1, 1, 0), uniform_pm1(1, 2, 0));
        assert_ne!(uniform_pm1(1, 1, 0), uniform_pm1(2, 1, 0));
    }

    #[test]
    fn normal_values_have_unit_variance() {
        let n = 100_000;
        let (mut sum, mut sq) = (0.0, 0.0);
        for i in 0..n {
            let v = normal(3, 40, i);
            assert_eq!(v, normal(3, 40, i));
            sum += v;
            sq += v * v;
        }
        let mean = sum / n as f64;
        let var = sq / n as f64 - mean * mean;
        assert!(mean.abs() < 0.01, "mean {mean}");
        assert!((var - 1.0).abs() < 0.02, "variance {var}");
    }
}
