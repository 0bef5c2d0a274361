//! Seeded noise that depends only on (seed, channel, sample index): counter-based random
//! numbers, so an instrument's noise is a function of the sample it belongs to and not of how
//! often, or in which order, a master asks for outputs. Same seed, same noise on every
//! platform: the bits come from integer mixing, and the normal deviates from Box-Muller with
//! `libm`'s logarithm and cosine, which are plain Rust (no platform math library).

/// The splitmix64 finalizer: a bijective mix of 64 bits with full avalanche.
fn mix(mut x: u64) -> u64 {
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

/// The random stream of one channel of one instrument.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Stream {
    key: u64,
}

impl Stream {
    /// The stream `channel` under `seed`; different channels are independent.
    pub fn new(seed: i32, channel: u64) -> Self {
        let key = mix(mix(seed as u32 as u64 ^ 0x9E37_79B9_7F4A_7C15)
            ^ channel.wrapping_mul(0xD1B5_4A32_D192_ED03));
        Stream { key }
    }

    fn bits(&self, counter: u64) -> u64 {
        mix(self.key ^ mix(counter.wrapping_add(0x632B_E59B_D9B4_E019)))
    }

    /// Uniform in (0, 1): 53 random bits, never exactly 0 (Box-Muller takes its logarithm).
    pub fn uniform(&self, counter: u64) -> f64 {
        ((self.bits(counter) >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }

    /// Standard normal deviate number `counter`.
    pub fn normal(&self, counter: u64) -> f64 {
        let u1 = self.uniform(counter.wrapping_mul(2));
        let u2 = self.uniform(counter.wrapping_mul(2).wrapping_add(1));
        libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(std::f64::consts::TAU * u2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const N: u64 = 200_000;

    #[test]
    fn normal_deviates_have_zero_mean_unit_variance_and_normal_tails() {
        let s = Stream::new(11, 3);
        let (mut sum, mut sq, mut beyond2, mut beyond3) = (0.0, 0.0, 0u64, 0u64);
        for k in 0..N {
            let x = s.normal(k);
            sum += x;
            sq += x * x;
            beyond2 += u64::from(x.abs() > 2.0);
            beyond3 += u64::from(x.abs() > 3.0);
        }
        let n = N as f64;
        let mean = sum / n;
        let var = sq / n - mean * mean;
        // Standard errors: 1/sqrt(n) for the mean, sqrt(2/n) for the variance.
        assert!(mean.abs() < 4.0 / n.sqrt(), "mean {mean}");
        assert!((var - 1.0).abs() < 4.0 * (2.0 / n).sqrt(), "variance {var}");
        // P(|x| > 2) = 0.0455, P(|x| > 3) = 0.0027 for a normal; Irwin-Hall would give fewer.
        let p2 = beyond2 as f64 / n;
        let p3 = beyond3 as f64 / n;
        assert!(
            (p2 - 0.0455).abs() < 4.0 * (0.0455 * 0.9545 / n).sqrt(),
            "p2 {p2}"
        );
        assert!(
            (p3 - 0.0027).abs() < 4.0 * (0.0027 * 0.9973 / n).sqrt(),
            "p3 {p3}"
        );
    }

    #[test]
    fn the_same_counter_gives_the_same_number_and_channels_differ() {
        let a = Stream::new(5, 0);
        let b = Stream::new(5, 0);
        let c = Stream::new(5, 1);
        let d = Stream::new(6, 0);
        for k in [0, 1, 77, u64::MAX / 3] {
            assert_eq!(a.normal(k).to_bits(), b.normal(k).to_bits());
            assert_ne!(a.normal(k), c.normal(k));
            assert_ne!(a.normal(k), d.normal(k));
        }
    }

    #[test]
    fn a_fixed_seed_gives_fixed_bits() {
        // Pins the generator: a change here changes every seeded run on every platform.
        let s = Stream::new(1, 0);
        assert_eq!(s.bits(1), 0x4b44_c97e_5ae4_91ad);
        assert_eq!(s.normal(0).to_bits(), 0xbfe0_f4ea_7c77_8ee7);
    }
}
