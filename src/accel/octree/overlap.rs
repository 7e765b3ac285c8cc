//! Exact primitive/box overlap tests used to decide which octree cells hold a primitive.

use crate::geometry::{Aabb, Quad, Sphere};
use glam::{DVec3, Vec3};

/// Triangle/box overlap by the separating-axis theorem (Akenine-Möller 2001, "Fast 3D Triangle-Box
/// Overlap Testing"): the 3 box normals, the triangle normal and the 9 edge cross products.
///
/// Evaluated in f64, so the answer is exact up to the f64 rounding of the f32 inputs; non-finite
/// triangles overlap nothing. Degenerate triangles (zero area) are tested as their segment or point.
pub fn triangle_box(tri: [Vec3; 3], b: &Aabb) -> bool {
    if !(tri[0].is_finite() && tri[1].is_finite() && tri[2].is_finite()) {
        return false;
    }
    let c = (b.min.as_dvec3() + b.max.as_dvec3()) * 0.5;
    let h = (b.max.as_dvec3() - b.min.as_dvec3()) * 0.5;
    let v = [tri[0].as_dvec3() - c, tri[1].as_dvec3() - c, tri[2].as_dvec3() - c];
    // Box normals: the triangle's bounds against the box.
    let lo = v[0].min(v[1]).min(v[2]);
    let hi = v[0].max(v[1]).max(v[2]);
    if lo.cmpgt(h).any() || hi.cmplt(-h).any() {
        return false;
    }
    let separates = |axis: DVec3| {
        let p = [v[0].dot(axis), v[1].dot(axis), v[2].dot(axis)];
        let r = h.dot(axis.abs());
        p[0].min(p[1]).min(p[2]) > r || p[0].max(p[1]).max(p[2]) < -r
    };
    let e = [v[1] - v[0], v[2] - v[1], v[0] - v[2]];
    // A zero axis (parallel edges) never separates, so degenerate triangles stay conservative.
    for edge in e {
        for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
            if separates(axis.cross(edge)) {
                return false;
            }
        }
    }
    !separates(e[0].cross(e[1]))
}

/// Sphere/box overlap by the squared distance from the centre to the box (Arvo 1990, Graphics Gems).
pub fn sphere_box(s: &Sphere, b: &Aabb) -> bool {
    let c = s.center.as_dvec3();
    let r = s.radius as f64;
    if !(c.is_finite() && r.is_finite()) {
        return false;
    }
    let d = (b.min.as_dvec3() - c).max(DVec3::ZERO) + (c - b.max.as_dvec3()).max(DVec3::ZERO);
    d.length_squared() <= r * r
}

/// Parallelogram/box overlap: the union of its two triangles.
pub fn quad_box(q: &Quad, b: &Aabb) -> bool {
    let [p0, p1, p2, p3] = q.corners();
    triangle_box([p0, p1, p2], b) || triangle_box([p0, p2, p3], b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// Sutherland-Hodgman clipping of the triangle against the six slabs: a non-empty result means overlap.
    fn clip_overlaps(tri: [Vec3; 3], b: &Aabb) -> bool {
        let mut poly: Vec<DVec3> = tri.iter().map(|p| p.as_dvec3()).collect();
        for axis in 0..3 {
            for (bound, sign) in [(b.min[axis] as f64, 1.0), (b.max[axis] as f64, -1.0)] {
                let inside = |p: &DVec3| sign * (p[axis] - bound) >= 0.0;
                let mut out = Vec::new();
                for i in 0..poly.len() {
                    let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
                    if inside(&p) {
                        out.push(p);
                    }
                    if inside(&p) != inside(&q) {
                        let t = (bound - p[axis]) / (q[axis] - p[axis]);
                        let mut x = p + t * (q - p);
                        x[axis] = bound;
                        out.push(x);
                    }
                }
                poly = out;
                if poly.is_empty() {
                    return false;
                }
            }
        }
        true
    }

    #[test]
    fn triangle_box_matches_clipping() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let b = Aabb::new(Vec3::splat(-1.0), Vec3::new(1.0, 0.5, 2.0));
        let (mut hits, mut misses) = (0, 0);
        for _ in 0..200_000 {
            let c = Vec3::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0), rng.random_range(-3.0..4.0));
            let s = rng.random_range(0.05..3.0f32);
            let mut p = || {
                c + s * Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))
            };
            let tri = [p(), p(), p()];
            let sat = triangle_box(tri, &b);
            let clip = clip_overlaps(tri, &b);
            // The clipper can only differ on contact of measure zero; a margin box settles those.
            if sat != clip {
                let grown = Aabb::new(b.min - 1e-4, b.max + 1e-4);
                let shrunk = Aabb::new(b.min + 1e-4, b.max - 1e-4);
                assert!(clip_overlaps(tri, &grown) && !clip_overlaps(tri, &shrunk), "{tri:?}: sat {sat}, clip {clip}");
            }
            if clip {
                hits += 1
            } else {
                misses += 1
            }
        }
        assert!(hits > 20_000 && misses > 20_000, "{hits} {misses}");
    }

    #[test]
    fn degenerate_and_non_finite_triangles() {
        let b = Aabb::new(Vec3::ZERO, Vec3::ONE);
        let p = Vec3::splat(0.5);
        assert!(triangle_box([p, p, p], &b));
        assert!(!triangle_box([Vec3::splat(2.0); 3], &b));
        assert!(triangle_box([Vec3::new(-1.0, 0.5, 0.5), Vec3::new(2.0, 0.5, 0.5), Vec3::new(2.0, 0.5, 0.5)], &b));
        assert!(!triangle_box([Vec3::new(-1.0, 0.5, 2.0), Vec3::new(2.0, 0.5, 2.0), Vec3::new(2.0, 0.5, 2.0)], &b));
        assert!(!triangle_box([Vec3::NAN, p, p], &b));
    }

    #[test]
    fn sphere_box_is_exact_distance() {
        let b = Aabb::new(Vec3::ZERO, Vec3::ONE);
        // The corner (1,1,1) is sqrt(3) from the origin-offset centre (2,2,2).
        let c = Vec3::splat(2.0);
        assert!(sphere_box(&Sphere { center: c, radius: 3f32.sqrt() + 1e-5 }, &b));
        assert!(!sphere_box(&Sphere { center: c, radius: 3f32.sqrt() - 1e-5 }, &b));
        assert!(sphere_box(&Sphere { center: Vec3::splat(0.5), radius: 0.01 }, &b));
        assert!(!sphere_box(&Sphere { center: Vec3::NAN, radius: 1.0 }, &b));
    }

    #[test]
    fn quad_box_covers_both_halves() {
        let b = Aabb::new(Vec3::new(0.8, 0.8, -0.1), Vec3::new(0.9, 0.9, 0.1));
        let q = Quad { origin: Vec3::ZERO, edge_u: Vec3::X, edge_v: Vec3::Y };
        assert!(quad_box(&q, &b));
        let q = Quad { origin: Vec3::ZERO, edge_u: Vec3::X, edge_v: Vec3::new(-1.0, 1.0, 0.0) };
        assert!(!quad_box(&q, &b));
    }
}
