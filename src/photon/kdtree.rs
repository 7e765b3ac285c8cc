//! A balanced implicit kd-tree over photon positions (Jensen, "Realistic Image Synthesis Using Photon
//! Mapping", chapter 6), median-split in place with the split axis kept in the photon's spare bits.
//!
//! The subtree over `photons[lo..hi]` has its root at `mid = lo + (hi - lo) / 2`; the photons in
//! `[lo, mid)` lie on or below the root's split plane and those in `(mid, hi)` on or above it. No pointers,
//! no node array: the tree costs nothing beyond the photons.

use super::Photon;
use crate::color::Rgb;
use crate::geometry::Aabb;
use glam::{DVec3, Vec3};
use std::mem::size_of;

/// Subtrees at least this large are built on two threads.
const PARALLEL_BUILD: usize = 1 << 14;

/// The photon map: photons reordered into an implicit kd-tree, immutable and shared by all threads.
#[derive(Clone, Debug, Default)]
pub struct PhotonMap {
    photons: Vec<Photon>,
    total_flux: Rgb,
}

/// Size and content summary of a [`PhotonMap`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhotonMapStats {
    /// Number of stored photons.
    pub photons: usize,
    /// Bytes held by the photons (the tree itself is implicit).
    pub bytes: usize,
    /// Sum of the stored photons' flux.
    pub total_flux: Rgb,
    /// Depth of the tree (0 for an empty map).
    pub depth: u32,
}

impl PhotonMap {
    /// Balances `photons` into a kd-tree in O(n log n), in parallel and deterministically.
    ///
    /// Photons with a non-finite position or flux are dropped; at most `u32::MAX` photons are kept.
    pub fn build(mut photons: Vec<Photon>) -> Self {
        photons.retain(|p| p.position().is_finite() && p.flux().is_finite());
        photons.truncate(u32::MAX as usize);
        photons.shrink_to_fit();
        balance(&mut photons);
        let total_flux = photons.iter().map(|p| p.flux().as_dvec3()).sum::<DVec3>().as_vec3();
        Self { photons, total_flux }
    }

    /// Number of stored photons.
    pub fn len(&self) -> usize {
        self.photons.len()
    }

    /// True when no photon is stored.
    pub fn is_empty(&self) -> bool {
        self.photons.is_empty()
    }

    /// The photons in tree order; the indices returned by [`PhotonMap::k_nearest`] point into this slice.
    pub fn photons(&self) -> &[Photon] {
        &self.photons
    }

    /// Bytes held by the photons.
    pub fn bytes(&self) -> usize {
        self.photons.capacity() * size_of::<Photon>()
    }

    /// Sum of the stored photons' flux.
    pub fn total_flux(&self) -> Rgb {
        self.total_flux
    }

    /// Size and content summary.
    pub fn stats(&self) -> PhotonMapStats {
        let depth = usize::BITS - self.photons.len().leading_zeros();
        PhotonMapStats { photons: self.len(), bytes: self.bytes(), total_flux: self.total_flux, depth }
    }

    /// The up to `k` photons nearest to `p` within `max_radius` (inclusive), as `(distance^2, index)`
    /// sorted by increasing distance, in `out` (cleared first). A non-finite `p`, `k = 0` or a negative or
    /// NaN radius give nothing; `max_radius` may be infinite.
    pub fn k_nearest(&self, p: Vec3, k: usize, max_radius: f32, out: &mut Vec<(f32, u32)>) {
        out.clear();
        if !p.is_finite() || k == 0 || max_radius.is_nan() || max_radius < 0.0 {
            return;
        }
        self.k_nearest_heap(p, k, max_radius, out);
        out.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    }

    /// [`PhotonMap::k_nearest`] without the sort: `out` is a max-heap on distance, so `out[0]` is the
    /// farthest photon found.
    pub(crate) fn k_nearest_heap(&self, p: Vec3, k: usize, max_radius: f32, out: &mut Vec<(f32, u32)>) {
        out.clear();
        if !p.is_finite() || k == 0 || max_radius.is_nan() || max_radius < 0.0 {
            return;
        }
        let mut bound2 = max_radius * max_radius;
        self.knn(0, self.photons.len(), p, k, &mut bound2, out);
    }

    /// Calls `f(photon, distance^2)` for every photon within `r` of `p` (inclusive). A non-finite `p` or a
    /// negative or NaN `r` visit nothing.
    pub fn within_radius(&self, p: Vec3, r: f32, mut f: impl FnMut(&Photon, f32)) {
        if !p.is_finite() || r.is_nan() || r < 0.0 {
            return;
        }
        self.radius(0, self.photons.len(), p, r * r, &mut f);
    }

    /// Nearest-first traversal with an explicit stack of far subtrees and their plane distances: a far
    /// subtree is entered only if its splitting plane lies within the current bound when it is popped.
    fn knn(&self, lo: usize, hi: usize, p: Vec3, k: usize, bound2: &mut f32, heap: &mut Vec<(f32, u32)>) {
        // A balanced tree over at most u32::MAX photons is at most 33 levels deep.
        let mut stack = [(0u32, 0u32, 0f32); 40];
        let mut top = 0;
        let (mut lo, mut hi) = (lo, hi);
        loop {
            while lo < hi {
                let mid = lo + (hi - lo) / 2;
                let ph = &self.photons[mid];
                offer(heap, k, bound2, p.distance_squared(ph.position()), mid as u32);
                if hi - lo == 1 {
                    break;
                }
                let delta = p[ph.axis()] - ph.position()[ph.axis()];
                let (near, far) = if delta <= 0.0 { ((lo, mid), (mid + 1, hi)) } else { ((mid + 1, hi), (lo, mid)) };
                if far.0 < far.1 && delta * delta <= *bound2 {
                    stack[top] = (far.0 as u32, far.1 as u32, delta * delta);
                    top += 1;
                }
                (lo, hi) = near;
            }
            // The next far subtree still within reach.
            loop {
                if top == 0 {
                    return;
                }
                top -= 1;
                let (flo, fhi, d2) = stack[top];
                if d2 <= *bound2 {
                    (lo, hi) = (flo as usize, fhi as usize);
                    break;
                }
            }
        }
    }

    fn radius(&self, lo: usize, hi: usize, p: Vec3, r2: f32, f: &mut impl FnMut(&Photon, f32)) {
        if lo >= hi {
            return;
        }
        let mid = lo + (hi - lo) / 2;
        let ph = &self.photons[mid];
        let d2 = p.distance_squared(ph.position());
        if d2 <= r2 {
            f(ph, d2);
        }
        if hi - lo == 1 {
            return;
        }
        let axis = ph.axis();
        let delta = p[axis] - ph.position()[axis];
        if delta <= 0.0 || delta * delta <= r2 {
            self.radius(lo, mid, p, r2, f);
        }
        if delta >= 0.0 || delta * delta <= r2 {
            self.radius(mid + 1, hi, p, r2, f);
        }
    }
}

/// Offers a candidate to the bounded max-heap of the `k` nearest; `bound2` is the pruning distance.
fn offer(heap: &mut Vec<(f32, u32)>, k: usize, bound2: &mut f32, d2: f32, index: u32) {
    if d2.is_nan() || d2 > *bound2 {
        return;
    }
    if heap.len() < k {
        heap.push((d2, index));
        sift_up(heap);
        if heap.len() == k {
            *bound2 = heap[0].0;
        }
    } else if d2 < heap[0].0 {
        heap[0] = (d2, index);
        sift_down(heap);
        *bound2 = heap[0].0;
    }
}

fn sift_up(heap: &mut [(f32, u32)]) {
    let mut i = heap.len() - 1;
    while i > 0 {
        let parent = (i - 1) / 2;
        if heap[parent].0 >= heap[i].0 {
            break;
        }
        heap.swap(parent, i);
        i = parent;
    }
}

fn sift_down(heap: &mut [(f32, u32)]) {
    let mut i = 0;
    loop {
        let (l, r) = (2 * i + 1, 2 * i + 2);
        let mut largest = i;
        if l < heap.len() && heap[l].0 > heap[largest].0 {
            largest = l;
        }
        if r < heap.len() && heap[r].0 > heap[largest].0 {
            largest = r;
        }
        if largest == i {
            return;
        }
        heap.swap(i, largest);
        i = largest;
    }
}

/// Median-splits `photons` recursively along the widest axis of their bounds.
fn balance(photons: &mut [Photon]) {
    if photons.len() <= 1 {
        return;
    }
    let bounds = Aabb::from_points(photons.iter().map(Photon::position));
    let axis = bounds.extent().max_position();
    let mid = photons.len() / 2;
    photons.select_nth_unstable_by(mid, |a, b| a.position()[axis].total_cmp(&b.position()[axis]));
    photons[mid].set_axis(axis);
    let (left, rest) = photons.split_at_mut(mid);
    let right = &mut rest[1..];
    if left.len() >= PARALLEL_BUILD {
        rayon::join(|| balance(left), || balance(right));
    } else {
        balance(left);
        balance(right);
    }
}
