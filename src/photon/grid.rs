//! A hashed uniform grid over the photons for gathers of bounded radius, as pbrt-v4's SPPM keeps its visible
//! points (Pharr, Jakob and Humphreys, "Physically Based Rendering", 4th ed., section 15.3): cells of twice
//! the largest gather radius, hashed into a table and filled by a counting sort, so the photons of a cell
//! lie together in memory.
//!
//! A ball of radius at most half a cell meets at most the 2 x 2 x 2 cells on its side of the cell centre,
//! so a gather reads eight table entries and the photons they hold, without the kd-tree's descent. Where
//! the map has no photon near (one in nine of the first-vertex gathers on the glass Cornell box), all eight
//! are empty and the gather costs nothing more. Cells sharing an entry are told apart by the distance test, and
//! an entry two of the eight cells share is read once.

use super::Photon;
use glam::{IVec3, Vec3};

/// Largest absolute cell coordinate; farther photons share the border cells (only a slower gather).
const COORD_LIMIT: f32 = (1 << 30) as f32;

/// The photons in a hashed grid; see the module docs.
#[derive(Clone, Debug, Default)]
pub struct PhotonGrid {
    /// Cell edge length, twice the largest radius a gather may use.
    cell: f32,
    /// `photons[start[h]..start[h + 1]]` are the photons of the cells hashed to entry `h`.
    start: Vec<u32>,
    photons: Vec<Photon>,
    /// The photons' positions alone, for the distance tests (five to a cache line instead of two).
    positions: Vec<Vec3>,
}

impl PhotonGrid {
    /// The grid for gathers of radius at most `max_radius` over `photons` (copied; their order within an
    /// entry is theirs). `None` when `max_radius` is not positive and finite or there is nothing to grid.
    pub fn build(photons: &[Photon], max_radius: f32) -> Option<Self> {
        if !(max_radius > 0.0 && max_radius.is_finite()) || photons.is_empty() || photons.len() >= u32::MAX as usize {
            return None;
        }
        let cell = 2.0 * max_radius;
        let entries = (2 * photons.len()).next_power_of_two();
        let mask = entries - 1;
        let keys: Vec<u32> = photons.iter().map(|p| (hash(cell_of(p.position(), cell)) & mask) as u32).collect();
        let mut start = vec![0u32; entries + 1];
        for &k in &keys {
            start[k as usize + 1] += 1;
        }
        for h in 0..entries {
            start[h + 1] += start[h];
        }
        let mut next = start.clone();
        let mut sorted = vec![photons[0]; photons.len()];
        for (ph, &k) in photons.iter().zip(&keys) {
            sorted[next[k as usize] as usize] = *ph;
            next[k as usize] += 1;
        }
        let positions = sorted.iter().map(Photon::position).collect();
        Some(Self { cell, start, photons: sorted, positions })
    }

    /// Largest gather radius the grid answers.
    pub fn max_radius(&self) -> f32 {
        0.5 * self.cell
    }

    /// The photons within `r` (at most [`PhotonGrid::max_radius`]) of `p`: `f` receives each one's index in
    /// [`PhotonGrid::photons`] and its squared distance to `p`. Returns false, visiting nothing, when the
    /// cells to search hold more than `limit` photons (a dense region, where a kd-tree is the better search).
    pub fn within(&self, p: Vec3, r: f32, limit: usize, mut f: impl FnMut(u32, f32)) -> bool {
        debug_assert!(r <= self.max_radius());
        let Some((ranges, n)) = self.entries(p) else { return true };
        let ranges = &ranges[..n];
        if ranges.iter().map(|&(lo, hi)| (hi - lo) as usize).sum::<usize>() > limit {
            return false;
        }
        let r2 = r * r;
        for &(lo, hi) in ranges {
            for (i, q) in (lo..hi).zip(&self.positions[lo as usize..hi as usize]) {
                let d2 = p.distance_squared(*q);
                if d2 <= r2 {
                    f(i, d2);
                }
            }
        }
        true
    }

    /// The photon ranges of the distinct non-empty table entries of the 2 x 2 x 2 cells around `p`, and
    /// their count; `None` for a non-finite `p`.
    fn entries(&self, p: Vec3) -> Option<([(u32, u32); 8], usize)> {
        if !p.is_finite() {
            return None;
        }
        let mask = self.start.len() - 2;
        let q = p / self.cell;
        let c = floor(q);
        // The lower corner of the block: the cell below on each axis where p lies in its cell's lower half.
        let lo = c - IVec3::select((q - c.as_vec3()).cmplt(Vec3::splat(0.5)), IVec3::ONE, IVec3::ZERO);
        let (mut out, mut n) = ([(0u32, 0u32); 8], 0);
        for i in 0..8 {
            let h = hash(lo + IVec3::new(i & 1, (i >> 1) & 1, i >> 2)) & mask;
            let range = (self.start[h], self.start[h + 1]);
            // Ranges of distinct entries are disjoint, so equal ones are the same entry.
            if range.0 < range.1 && !out[..n].contains(&range) {
                out[n] = range;
                n += 1;
            }
        }
        Some((out, n))
    }

    /// The photons in entry order.
    pub fn photons(&self) -> &[Photon] {
        &self.photons
    }

    /// Bytes held by the grid.
    pub fn bytes(&self) -> usize {
        self.photons.capacity() * std::mem::size_of::<Photon>()
            + self.positions.capacity() * std::mem::size_of::<Vec3>()
            + self.start.capacity() * 4
    }
}

/// The cell holding `p`.
fn cell_of(p: Vec3, cell: f32) -> IVec3 {
    floor(p / cell)
}

/// `q.floor()` as integers, clamped to [`COORD_LIMIT`], without libm's `floorf` (a call per axis on the
/// baseline x86-64 target).
fn floor(q: Vec3) -> IVec3 {
    let q = q.clamp(Vec3::splat(-COORD_LIMIT), Vec3::splat(COORD_LIMIT));
    let t = q.as_ivec3();
    t - IVec3::select(t.as_vec3().cmpgt(q), IVec3::ONE, IVec3::ZERO)
}

/// Teschner et al.'s spatial hash ("Optimized Spatial Hashing for Collision Detection of Deformable
/// Objects", 2003), widened to 64 bits.
fn hash(c: IVec3) -> usize {
    let h = (c.x as u32 as u64).wrapping_mul(73_856_093)
        ^ (c.y as u32 as u64).wrapping_mul(19_349_663)
        ^ (c.z as u32 as u64).wrapping_mul(83_492_791);
    (h ^ (h >> 17)) as usize
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Rgb;

    fn photons(n: usize) -> Vec<Photon> {
        let mut s = 0x1234_5678_u64;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 40) as f32 / (1u64 << 24) as f32
        };
        (0..n)
            .map(|_| {
                let p = Vec3::new(next() * 2.0 - 1.0, next() * 0.1, next() * 2.0 - 1.0);
                Photon::new(p, Vec3::Y, Vec3::Y, Rgb::ONE)
            })
            .collect()
    }

    #[test]
    fn within_finds_every_photon_within_the_radius_once() {
        let ph = photons(5000);
        let r = 0.07;
        let grid = PhotonGrid::build(&ph, r).expect("grid");
        for q in [Vec3::ZERO, Vec3::new(0.3, 0.05, -0.71), Vec3::new(-0.999, 0.0, 0.999), Vec3::new(0.14, 0.1, 0.14)] {
            let mut inside = Vec::new();
            assert!(grid.within(q, r, usize::MAX, |i, d2| {
                let p = grid.photons()[i as usize].position();
                assert_eq!(d2, p.distance_squared(q));
                inside.push(p.to_array().map(f32::to_bits))
            }));
            let mut brute: Vec<_> = ph
                .iter()
                .filter(|p| p.position().distance_squared(q) <= r * r)
                .map(|p| p.position().to_array().map(f32::to_bits))
                .collect();
            assert!(!brute.is_empty());
            inside.sort_unstable();
            brute.sort_unstable();
            assert_eq!(inside, brute, "query {q}");
        }
    }

    #[test]
    fn a_dense_block_is_left_to_the_caller_and_bad_input_visits_nothing() {
        let ph = photons(5000);
        let grid = PhotonGrid::build(&ph, 0.5).expect("grid");
        assert!(!grid.within(Vec3::ZERO, 0.5, 100, |_, _| panic!("visited a dense block")));
        assert!(grid.within(Vec3::NAN, 0.5, 0, |_, _| panic!("visited for a NaN point")));
        assert!(grid.within(Vec3::splat(1e30), 0.5, usize::MAX, |_, _| panic!("visited far away")));
        assert!(PhotonGrid::build(&ph, 0.0).is_none());
        assert!(PhotonGrid::build(&ph, f32::INFINITY).is_none());
        assert!(PhotonGrid::build(&[], 1.0).is_none());
    }
}
