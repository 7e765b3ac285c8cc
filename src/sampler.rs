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

/// How the numbers of a pixel's samples relate to each other.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SamplerKind {
    /// Every number independent (Mitsuba's `independent`).
    #[default]
    Independent,
    /// An Owen-scrambled Sobol sequence per pixel (Burley 2020, "Practical Hash-based Owen Scrambling"):
    /// the first 32 dimensions of a sample are the 32 coordinates of one Sobol point (Joe and Kuo's
    /// direction numbers), so the pixel position and the first light and BSDF samples are stratified
    /// jointly; later dimensions are padded 1D and 2D Sobol points (Kollig and Keller 2002).
    Sobol,
}

/// Dimensions taken from one Sobol point before padding.
pub const SOBOL_DIMS: u32 = 32;

/// The random stream of one sample; each call consumes one dimension.
#[derive(Clone, Debug)]
pub struct SampleStream {
    /// Independent: the key of this sample. Sobol: the key of the scrambles of this stream's dimensions.
    key: u64,
    /// Sobol: the sample's index in its pixel.
    index: u32,
    dim: u32,
    kind: SamplerKind,
}

impl SampleStream {
    /// The stream of sample `sample` of pixel `pixel` (a linear pixel index) under `seed`.
    pub fn new(seed: u64, pixel: u64, sample: u64) -> Self {
        Self::with_kind(SamplerKind::Independent, seed, pixel, sample)
    }

    /// The stream of sample `sample` of pixel `pixel` drawn by sampler `kind`.
    pub fn with_kind(kind: SamplerKind, seed: u64, pixel: u64, sample: u64) -> Self {
        let key = hash2(seed, pixel);
        match kind {
            SamplerKind::Independent => Self { key: hash2(key, sample), index: 0, dim: 0, kind },
            // Pixels differ by the scrambles of their dimensions, which are seeded by the pixel's key.
            SamplerKind::Sobol => Self { key, index: sample as u32, dim: 0, kind },
        }
    }

    /// A stream for other uses (photon `index` of pass `pass`, say), kept apart from camera samples by `domain`.
    pub fn for_domain(seed: u64, domain: u64, pass: u64, index: u64) -> Self {
        let key = hash2(hash2(hash2(seed, domain ^ 0xa5a5_0000_0000_0000), pass), index);
        Self { key, index: 0, dim: 0, kind: SamplerKind::Independent }
    }

    /// A stream for a sub-estimator, chosen by `tag`; it does not advance `self`, so skipping one
    /// sub-estimator never shifts the numbers another one sees. Independent: a fresh stream. Sobol: the
    /// same point's next dimensions under scrambles of their own, so a child stays stratified jointly with
    /// what its parent drew (siblings share dimensions but not scrambles, which keeps each unbiased).
    pub fn child(&self, tag: u64) -> Self {
        let key = hash2(self.key, tag ^ 0x5bd1_e995_0000_0000);
        match self.kind {
            SamplerKind::Independent => Self { key, index: 0, dim: 0, kind: self.kind },
            SamplerKind::Sobol => Self { key, index: self.index, dim: self.dim, kind: self.kind },
        }
    }

    /// The next uniform number in `[0, 1)`.
    #[inline]
    pub fn next_1d(&mut self) -> f32 {
        let d = self.dim;
        self.dim += 1;
        let h = dim_hash(self.key, d);
        match self.kind {
            SamplerKind::Independent => unit(h),
            SamplerKind::Sobol if d < SOBOL_DIMS => unit_u32(owen(sobol_reversed(d as usize, self.index), h as u32)),
            SamplerKind::Sobol => {
                // Padding: Owen-scrambling the index shuffles the samples (keeping every aligned block of 2^k
                // of them a net, Burley 2020, section 4) apart from every other padded dimension's order.
                unit_u32(owen(nested_uniform_scramble(self.index, (h >> 32) as u32), h as u32))
            }
        }
    }

    /// The next two uniform numbers.
    #[inline]
    pub fn next_2d(&mut self) -> Vec2 {
        if self.kind == SamplerKind::Sobol && self.dim >= SOBOL_DIMS {
            // Padding: a 2D Sobol point whose index is shuffled apart from every other pair's.
            let h = dim_hash(self.key, self.dim);
            let h2 = fmix64(h);
            self.dim += 2;
            let i = nested_uniform_scramble(self.index, (h >> 32) as u32);
            return Vec2::new(unit_u32(owen(i, h as u32)), unit_u32(owen(sobol_reversed(1, i), h2 as u32)));
        }
        let x = self.next_1d();
        Vec2::new(x, self.next_1d())
    }
}

/// Joe and Kuo's direction numbers (new-joe-kuo-6.21201) for Sobol dimensions 1..32: the degree s of the
/// primitive polynomial, its inner coefficients a, and the initial m_1..m_s.
const JOE_KUO: [(u32, u32, [u32; 7]); 31] = [
    (1, 0, [1, 0, 0, 0, 0, 0, 0]),
    (2, 1, [1, 3, 0, 0, 0, 0, 0]),
    (3, 1, [1, 3, 1, 0, 0, 0, 0]),
    (3, 2, [1, 1, 1, 0, 0, 0, 0]),
    (4, 1, [1, 1, 3, 3, 0, 0, 0]),
    (4, 4, [1, 3, 5, 13, 0, 0, 0]),
    (5, 2, [1, 1, 5, 5, 17, 0, 0]),
    (5, 4, [1, 1, 5, 5, 5, 0, 0]),
    (5, 7, [1, 1, 7, 11, 19, 0, 0]),
    (5, 11, [1, 1, 5, 1, 1, 0, 0]),
    (5, 13, [1, 1, 1, 3, 11, 0, 0]),
    (5, 14, [1, 3, 5, 5, 31, 0, 0]),
    (6, 1, [1, 3, 3, 9, 7, 49, 0]),
    (6, 13, [1, 1, 1, 15, 21, 21, 0]),
    (6, 16, [1, 3, 1, 13, 27, 49, 0]),
    (6, 19, [1, 1, 1, 15, 7, 5, 0]),
    (6, 22, [1, 3, 1, 15, 13, 25, 0]),
    (6, 25, [1, 1, 5, 5, 19, 61, 0]),
    (7, 1, [1, 3, 7, 11, 23, 15, 103]),
    (7, 4, [1, 3, 7, 13, 13, 15, 69]),
    (7, 7, [1, 1, 3, 13, 7, 35, 63]),
    (7, 8, [1, 3, 5, 9, 1, 25, 53]),
    (7, 14, [1, 3, 1, 13, 9, 35, 107]),
    (7, 19, [1, 3, 1, 5, 27, 61, 31]),
    (7, 21, [1, 1, 5, 11, 19, 41, 61]),
    (7, 28, [1, 3, 5, 3, 3, 13, 69]),
    (7, 31, [1, 1, 7, 13, 1, 19, 1]),
    (7, 32, [1, 3, 7, 5, 13, 19, 59]),
    (7, 37, [1, 1, 3, 9, 25, 29, 41]),
    (7, 41, [1, 3, 5, 13, 23, 1, 55]),
    (7, 42, [1, 3, 7, 3, 13, 59, 17]),
];

/// The generator matrices with their columns bit-reversed (column j of dimension d is
/// `SOBOL_REVERSED[d][j]`): Owen scrambling works on reversed digits, so points are made reversed.
static SOBOL_REVERSED: [[u32; 32]; SOBOL_DIMS as usize] = reversed(sobol_matrices());

const fn reversed(mut m: [[u32; 32]; SOBOL_DIMS as usize]) -> [[u32; 32]; SOBOL_DIMS as usize] {
    let mut d = 0;
    while d < SOBOL_DIMS as usize {
        let mut j = 0;
        while j < 32 {
            m[d][j] = m[d][j].reverse_bits();
            j += 1;
        }
        d += 1;
    }
    m
}

/// The hash of dimension `d` of a stream.
#[inline]
fn dim_hash(key: u64, d: u32) -> u64 {
    fmix64(key ^ (d as u64 + 1).wrapping_mul(0x9e37_79b9_7f4a_7c15))
}

/// The generator matrices: column j of dimension d is `sobol_matrices()[d][j]`, a 0.32 fixed-point fraction.
const fn sobol_matrices() -> [[u32; 32]; SOBOL_DIMS as usize] {
    let mut v = [[0u32; 32]; SOBOL_DIMS as usize];
    let mut j = 0;
    while j < 32 {
        v[0][j] = 1 << (31 - j);
        j += 1;
    }
    let mut d = 1;
    while d < SOBOL_DIMS as usize {
        let (s, a, init) = JOE_KUO[d - 1];
        let s = s as usize;
        let mut m = [0u32; 33];
        let mut i = 1;
        while i <= 32 {
            m[i] = if i <= s {
                init[i - 1]
            } else {
                // Bratley and Fox's recurrence: m_i = 2 a_1 m_{i-1} ^ ... ^ 2^{s-1} a_{s-1} m_{i-s+1}
                // ^ 2^s m_{i-s} ^ m_{i-s}.
                let mut x = m[i - s] ^ (m[i - s] << s);
                let mut k = 1;
                while k < s {
                    if (a >> (s - 1 - k)) & 1 == 1 {
                        x ^= m[i - k] << k;
                    }
                    k += 1;
                }
                x
            };
            v[d][i - 1] = m[i] << (32 - i);
            i += 1;
        }
        d += 1;
    }
    v
}

/// Coordinate `d` of Sobol point `index`, as a 0.32 fixed-point fraction.
#[cfg(test)]
fn sobol(d: usize, index: u32) -> u32 {
    sobol_reversed(d, index).reverse_bits()
}

/// Sample indices whose Sobol points are tabulated.
const TABLE_POINTS: usize = 1024;

/// The first [`TABLE_POINTS`] points in all [`SOBOL_DIMS`] dimensions, bits reversed (128 KiB; a batch
/// reads a few of its rows).
static SOBOL_TABLE: [[u32; SOBOL_DIMS as usize]; TABLE_POINTS] = sobol_table();

const fn sobol_table() -> [[u32; SOBOL_DIMS as usize]; TABLE_POINTS] {
    let mut t = [[0u32; SOBOL_DIMS as usize]; TABLE_POINTS];
    let mut i = 1;
    while i < TABLE_POINTS {
        // Point i is point i without its lowest set bit, plus that bit's column.
        let (prev, bit) = (i & (i - 1), i.trailing_zeros() as usize);
        let mut d = 0;
        while d < SOBOL_DIMS as usize {
            t[i][d] = t[prev][d] ^ SOBOL_REVERSED[d][bit];
            d += 1;
        }
        i += 1;
    }
    t
}

/// Coordinate `d` of Sobol point `index` with its bits reversed.
#[inline]
fn sobol_reversed(d: usize, mut index: u32) -> u32 {
    if let Some(row) = SOBOL_TABLE.get(index as usize) {
        return row[d];
    }
    let cols = &SOBOL_REVERSED[d];
    let mut x = 0;
    while index != 0 {
        x ^= cols[index.trailing_zeros() as usize];
        index &= index - 1;
    }
    x
}

/// The top 24 bits of a 64-bit hash as a float in `[0, 1)`.
#[inline]
fn unit(h: u64) -> f32 {
    (h >> 40) as f32 * (1.0 / (1u64 << 24) as f32)
}

/// The top 24 bits of `x` as a float in `[0, 1)`.
#[inline]
fn unit_u32(x: u32) -> f32 {
    (x >> 8) as f32 * (1.0 / (1u32 << 24) as f32)
}

/// Burley's hash approximation of the Laine-Karras permutation: bit k of the result depends only on
/// bits 0..=k of `x`.
#[inline]
fn laine_karras(mut x: u32, seed: u32) -> u32 {
    x = x.wrapping_add(seed);
    x ^= x.wrapping_mul(0x6c50_b47c);
    x ^= x.wrapping_mul(0xb82f_1e52);
    x ^= x.wrapping_mul(0xc7af_e638);
    x ^ x.wrapping_mul(0x8d22_f6e6)
}

/// Owen scrambling of a 0.32 fixed-point fraction given with its bits reversed; returns it unreversed.
#[inline]
fn owen(reversed: u32, seed: u32) -> u32 {
    laine_karras(reversed, seed).reverse_bits()
}

/// Owen scrambling of a 0.32 fixed-point fraction (Burley 2020, listing 3). Applied to a sample index, it
/// is a shuffle that maps each aligned block of 2^k indices' low k bits onto all 2^k values, which keeps
/// every power-of-two prefix of a Sobol sequence a net.
#[inline]
fn nested_uniform_scramble(x: u32, seed: u32) -> u32 {
    owen(x.reverse_bits(), seed)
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

    /// Counts, for the first 2^k samples of one pixel, how many land in each of the 2^k elementary
    /// intervals of shape (2^-a, 2^-(k-a)) of the pair drawn after `skip` dimensions: a (0, k, 2)-net has
    /// exactly one in each.
    fn net_violations(k: u32, pixel: u64, skip: u32) -> usize {
        let n = 1usize << k;
        let pts: Vec<Vec2> = (0..n)
            .map(|s| {
                let mut st = SampleStream::with_kind(SamplerKind::Sobol, 3, pixel, s as u64).child(9);
                (0..skip).for_each(|_| _ = st.next_1d());
                st.next_2d()
            })
            .collect();
        let mut bad = 0;
        for a in 0..=k {
            let (nx, ny) = (1usize << a, 1usize << (k - a));
            let mut cells = vec![0u32; n];
            for p in &pts {
                let (x, y) = ((p.x * nx as f32) as usize, (p.y * ny as f32) as usize);
                cells[y.min(ny - 1) * nx + x.min(nx - 1)] += 1;
            }
            bad += cells.iter().filter(|&&c| c != 1).count();
        }
        bad
    }

    #[test]
    fn first_pair_and_padded_pairs_are_nets_for_every_power_of_two() {
        for k in 0..=8 {
            for pixel in [0, 17, 123_456] {
                for skip in [0, SOBOL_DIMS, SOBOL_DIMS + 2, SOBOL_DIMS + 7] {
                    assert_eq!(net_violations(k, pixel, skip), 0, "k {k} pixel {pixel} skip {skip}");
                }
            }
        }
    }

    #[test]
    fn every_dimension_is_stratified() {
        for k in [1, 4, 7] {
            let n = 1usize << k;
            for d in 0..SOBOL_DIMS + 4 {
                let mut strata = vec![0; n];
                for s in 0..n {
                    let mut st = SampleStream::with_kind(SamplerKind::Sobol, 8, 42, s as u64);
                    (0..d).for_each(|_| _ = st.next_1d());
                    strata[(st.next_1d() * n as f32) as usize] += 1;
                }
                assert!(strata.iter().all(|&c| c == 1), "k {k} dim {d}: {strata:?}");
            }
        }
    }

    #[test]
    fn tabulated_points_equal_computed_ones() {
        let computed = |d: usize, mut index: u32| {
            let mut x = 0;
            while index != 0 {
                x ^= SOBOL_REVERSED[d][index.trailing_zeros() as usize];
                index &= index - 1;
            }
            x
        };
        for i in (0..TABLE_POINTS as u32 + 3).chain([4095, 1 << 20, u32::MAX]) {
            for d in 0..SOBOL_DIMS as usize {
                assert_eq!(sobol_reversed(d, i), computed(d, i), "point {i} dimension {d}");
            }
        }
    }

    #[test]
    fn sobol_points_match_the_published_sequence() {
        // The first Sobol points in three dimensions (index order, not Gray-code order).
        let unit = |x: u32| x as f64 / 4_294_967_296.0;
        let p = |i| [0, 1, 2].map(|d| unit(sobol(d, i)));
        assert_eq!(p(1), [0.5, 0.5, 0.5]);
        assert_eq!(p(2), [0.25, 0.75, 0.75]);
        assert_eq!(p(3), [0.75, 0.25, 0.25]);
        // Direction numbers are odd multiples of their bit: every generator matrix is non-singular.
        for (d, cols) in sobol_matrices().iter().enumerate() {
            for (j, &c) in cols.iter().enumerate() {
                assert_eq!(c.trailing_zeros(), 31 - j as u32, "dimension {d} column {j}");
            }
        }
    }

    #[test]
    fn sobol_1d_is_stratified_and_pixels_differ() {
        let n = 64;
        let xs: Vec<f32> = (0..n)
            .map(|s| {
                let mut st = SampleStream::with_kind(SamplerKind::Sobol, 1, 5, s);
                st.next_2d();
                st.next_1d()
            })
            .collect();
        let mut strata = vec![0; n as usize];
        xs.iter().for_each(|&x| strata[(x * n as f32) as usize] += 1);
        assert!(strata.iter().all(|&c| c == 1), "{strata:?}");
        let mut other = SampleStream::with_kind(SamplerKind::Sobol, 1, 6, 0);
        other.next_2d();
        assert_ne!(other.next_1d(), xs[0]);
    }

    #[test]
    fn sobol_is_uniform_over_pixels() {
        // One sample from each of many pixels: scrambling makes every point uniform on its own.
        let n = 100_000;
        let mut sum = Vec2::ZERO;
        let mut quad = [0u32; 4];
        for pixel in 0..n {
            let p = SampleStream::with_kind(SamplerKind::Sobol, 2, pixel, 3).next_2d();
            sum += p;
            quad[(p.x >= 0.5) as usize + 2 * (p.y >= 0.5) as usize] += 1;
        }
        let mean = sum / n as f32;
        let tol = 4.0 / (12.0 * n as f32).sqrt();
        assert!((mean.x - 0.5).abs() < tol && (mean.y - 0.5).abs() < tol, "{mean}");
        for q in quad {
            let e = n as f32 / 4.0;
            assert!((q as f32 - e).abs() < 4.0 * (e * 0.75).sqrt(), "{quad:?}");
        }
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
