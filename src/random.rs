//! The crate's one random generator: SplitMix64, deterministic and seeded, for the
//! dispersion draws, the optimizer's multi-start points and the tests' random problems.
//!
//! It is the generator of the dispersion campaigns, kept bit for bit: users reproduce a
//! campaign by its seed, and `--resume` checks the rows of an interrupted campaign's CSV
//! against the draws of its seed ([`Rng::for_sample`]).

/// SplitMix64 (Steele, Lea and Flood 2014): a 64-bit state advanced by the golden ratio and
/// mixed on output; every seed gives a full-period stream.
#[derive(Clone, Debug)]
pub struct Rng(u64);

/// The golden-ratio increment of SplitMix64 (2^64 / phi).
const GOLDEN: u64 = 0x9e37_79b9_7f4a_7c15;

impl Rng {
    /// The stream of `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed ^ 0x6a09_e667_f3bc_c908)
    }

    /// The stream of one dispersion sample: seeded by the campaign's seed and the sample's
    /// number alone, so that any sample can be drawn alone, in any order, on any worker.
    pub fn for_sample(seed: u64, sample: u64) -> Self {
        let mut g = Self::new(seed);
        Self(g.next_u64() ^ sample.wrapping_mul(GOLDEN))
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(GOLDEN);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in (0, 1): never 0, so that ln(u) is finite.
    pub fn unit(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// Uniform in (lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Standard normal (Box-Muller, one of the pair).
    pub fn normal(&mut self) -> f64 {
        let (u, v) = (self.unit(), self.unit());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The first outputs of SplitMix64 from state 0 (the reference implementation's), and
    /// the dispersion stream of seed 1, sample 1 as campaigns have drawn it: a change here
    /// changes every campaign of a given seed.
    #[test]
    fn the_streams_are_those_campaigns_were_drawn_from() {
        let mut g = Rng(0);
        assert_eq!(g.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(g.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        let first = Rng::for_sample(1, 1).next_u64();
        assert_eq!(first, 0xa540_8dca_c48d_79bf);
        assert_ne!(Rng::for_sample(1, 2).next_u64(), first);
        assert_ne!(Rng::for_sample(2, 1).next_u64(), first);
    }

    #[test]
    fn uniform_and_normal_draws_have_their_moments() {
        let mut g = Rng::new(5);
        let n = 200_000;
        let (mut sum, mut sq, mut lo, mut hi) = (0.0, 0.0, f64::MAX, f64::MIN);
        for _ in 0..n {
            let x = g.uniform(-2.0, 4.0);
            lo = lo.min(x);
            hi = hi.max(x);
            let z = g.normal();
            sum += z;
            sq += z * z;
        }
        assert!(lo > -2.0 && hi < 4.0 && lo < -1.99 && hi > 3.99);
        let mean = sum / n as f64;
        assert!(mean.abs() < 0.01, "{mean}");
        assert!((sq / n as f64 - 1.0).abs() < 0.01);
    }
}
