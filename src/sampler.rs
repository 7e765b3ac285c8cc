//! Random numbers as a pure function of (seed, pixel, sample index, dimension).
//!
//! No state is shared between samples, so an image is the same on any number of threads, and a render
//! split into sample ranges draws exactly the numbers of the full render.

use glam::Vec2;

/// The murmur3 64-bit finaliser: a bijective mixer with full avalanche.
#[inline]
fn fmix64(mut k: u64) -> u64 {
    k ^= k >> 33;
    k = k.wrapping_mul(0xff51_afd7_ed55_8ccd);
    k ^= k >> 33;
    k = k.wrapping_mul(0xc4ce_b9fe_1a85_ec53);
    k ^ (k >> 33)
}

/// Hash of a pair of words.
#[inline]
pub fn hash2(a: u64, b: u64) -> u64 {
    fmix64(a ^ fmix64(b.wrapping_add(0x9e37_79b9_7f4a_7c15)))
}

/// The random stream of one sample; each call consumes one dimension.
#[derive(Clone, Debug)]
pub struct SampleStream {
    key: u64,
    dim: u64,
}

impl SampleStream {
    /// The stream of sample `sample` of pixel `pixel` (a linear pixel index) under `seed`.
    pub fn new(seed: u64, pixel: u64, sample: u64) -> Self {
        Self { key: hash2(hash2(seed, pixel), sample), dim: 0 }
    }

    /// A stream for other uses (photon `index` of pass `pass`, say), kept apart from camera samples by `domain`.
    pub fn for_domain(seed: u64, domain: u64, pass: u64, index: u64) -> Self {
        Self { key: hash2(hash2(hash2(seed, domain ^ 0xa5a5_0000_0000_0000), pass), index), dim: 0 }
    }

    /// An independent stream for a sub-estimator, chosen by `tag`; it does not advance `self`, so skipping
    /// one sub-estimator never shifts the numbers another one sees.
    pub fn child(&self, tag: u64) -> Self {
        Self { key: hash2(self.key, tag ^ 0x5bd1_e995_0000_0000), dim: 0 }
    }

    /// The next uniform number in `[0, 1)`.
    #[inline]
    pub fn next_1d(&mut self) -> f32 {
        let h = hash2(self.key, self.dim);
        self.dim += 1;
        (h >> 40) as f32 * (1.0 / (1u64 << 24) as f32)
    }

    /// The next two uniform numbers.
    #[inline]
    pub fn next_2d(&mut self) -> Vec2 {
        let x = self.next_1d();
        Vec2::new(x, self.next_1d())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a: Vec<f32> = (0..8)
            .map({
                let mut s = SampleStream::new(1, 2, 3);
                move |_| s.next_1d()
            })
            .collect();
        let mut s = SampleStream::new(1, 2, 3);
        assert!(a.iter().all(|&x| x == s.next_1d()));
        let mut t = SampleStream::new(1, 2, 4);
        assert_ne!(a[0], t.next_1d());
    }

    #[test]
    fn uniform_mean_and_range() {
        let mut s = SampleStream::new(7, 0, 0);
        let n = 200_000;
        let mut sum = 0.0f64;
        for _ in 0..n {
            let x = s.next_1d();
            assert!((0.0..1.0).contains(&x));
            sum += x as f64;
        }
        let mean = sum / n as f64;
        // Standard error of the mean of U(0,1) is 1 / sqrt(12 n).
        assert!((mean - 0.5).abs() < 4.0 / (12.0 * n as f64).sqrt(), "mean {mean}");
    }
}
