//! Analytic ray-primitive tests shared by every backend (the octree, brute force, and Embree's sphere
//! callbacks), so the backends cannot disagree on what a primitive is.

use super::aabb::gamma;
use super::{Quad, Ray, Sphere};
use glam::{DVec3, Vec3};

/// Result of a primitive test: ray parameter and two surface coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrimHit {
    /// Ray parameter.
    pub t: f32,
    /// First surface coordinate.
    pub u: f32,
    /// Second surface coordinate.
    pub v: f32,
}

/// Nearest root of the ray-sphere quadratic in `(0, t_max)`.
///
/// Evaluated in f64 with the discriminant written as `r^2 - |f - (f.d / d.d) d|^2` and the roots taken as
/// `q / a` and `c / q` (pbrt-v4, section 6.8.5; Haines et al., "Precision Improvements for Ray/Sphere
/// Intersection", Ray Tracing Gems ch. 7), which avoids the cancellation of the textbook formula for far or
/// large spheres. An origin inside the sphere gets the far root.
#[inline]
pub fn ray_sphere(ray: &Ray, s: &Sphere, t_max: f32) -> Option<PrimHit> {
    let o = ray.o.as_dvec3();
    let d = ray.d.as_dvec3();
    let c = s.center.as_dvec3();
    let r = s.radius as f64;
    let f = o - c;
    let a = d.length_squared();
    let b = f.dot(d);
    let l = f - (b / a) * d;
    let disc = a * (r * r - l.length_squared());
    if !(disc >= 0.0) || !(a > 0.0) {
        return None;
    }
    let fl = f.length();
    let cq = (fl - r) * (fl + r);
    let q = -(b + disc.sqrt().copysign(b));
    let (mut t0, mut t1) = if q == 0.0 { (0.0, 0.0) } else { (q / a, cq / q) };
    if t0 > t1 {
        std::mem::swap(&mut t0, &mut t1);
    }
    let t_max = t_max as f64;
    let t = if t0 > 0.0 && t0 < t_max {
        t0
    } else if t1 > 0.0 && t1 < t_max {
        t1
    } else {
        return None;
    };
    let t = t as f32;
    (t > 0.0 && t < t_max as f32).then_some(PrimHit { t, u: 0.0, v: 0.0 })
}

/// Watertight ray-triangle test (Woop, Benthin and Wald, JCGT 2013; pbrt-v4 section 6.5.3).
///
/// Returns the barycentrics of `p1` and `p2`. Degenerate triangles never hit.
#[inline]
pub fn ray_triangle(ray: &Ray, p0: Vec3, p1: Vec3, p2: Vec3, t_max: f32) -> Option<PrimHit> {
    // A zero-area triangle has no surface; without this test rounding in the shear can still report a hit
    // on a ray through its segment.
    if (p1 - p0).cross(p2 - p0) == Vec3::ZERO {
        return None;
    }
    let d = ray.d;
    // Permute so that z is the largest dimension of the direction.
    let ad = d.abs();
    let kz = if ad.x > ad.y {
        if ad.x > ad.z {
            0
        } else {
            2
        }
    } else if ad.y > ad.z {
        1
    } else {
        2
    };
    if !(ad[kz] > 0.0) {
        return None;
    }
    let kx = if kz == 2 { 0 } else { kz + 1 };
    let ky = if kx == 2 { 0 } else { kx + 1 };
    let perm = |v: Vec3| Vec3::new(v[kx], v[ky], v[kz]);
    let dp = perm(d);
    let mut a = perm(p0 - ray.o);
    let mut b = perm(p1 - ray.o);
    let mut c = perm(p2 - ray.o);
    // Shear so the ray points along +z.
    let sx = -dp.x / dp.z;
    let sy = -dp.y / dp.z;
    let sz = 1.0 / dp.z;
    a.x += sx * a.z;
    a.y += sy * a.z;
    b.x += sx * b.z;
    b.y += sy * b.z;
    c.x += sx * c.z;
    c.y += sy * c.z;
    let mut e0 = b.x * c.y - b.y * c.x;
    let mut e1 = c.x * a.y - c.y * a.x;
    let mut e2 = a.x * b.y - a.y * b.x;
    // Fall back to f64 on exact zero edge functions (the watertight paper's rule).
    if e0 == 0.0 || e1 == 0.0 || e2 == 0.0 {
        let (ad, bd, cd) = (a.as_dvec3(), b.as_dvec3(), c.as_dvec3());
        e0 = (bd.x * cd.y - bd.y * cd.x) as f32;
        e1 = (cd.x * ad.y - cd.y * ad.x) as f32;
        e2 = (ad.x * bd.y - ad.y * bd.x) as f32;
    }
    if (e0 < 0.0 || e1 < 0.0 || e2 < 0.0) && (e0 > 0.0 || e1 > 0.0 || e2 > 0.0) {
        return None;
    }
    let det = e0 + e1 + e2;
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    a.z *= sz;
    b.z *= sz;
    c.z *= sz;
    let t_scaled = e0 * a.z + e1 * b.z + e2 * c.z;
    if det < 0.0 && (t_scaled >= 0.0 || t_scaled < t_max * det) {
        return None;
    }
    if det > 0.0 && (t_scaled <= 0.0 || t_scaled > t_max * det) {
        return None;
    }
    let inv_det = 1.0 / det;
    let t = t_scaled * inv_det;
    if !(t > 0.0 && t < t_max) {
        return None;
    }
    // Keep only hits whose t is provably positive under its rounding-error bound (pbrt-v4, section 6.8.4).
    let max_z = a.z.abs().max(b.z.abs()).max(c.z.abs());
    let max_x = a.x.abs().max(b.x.abs()).max(c.x.abs());
    let max_y = a.y.abs().max(b.y.abs()).max(c.y.abs());
    let delta_x = gamma(5) * (max_x + max_z);
    let delta_y = gamma(5) * (max_y + max_z);
    let delta_e = 2.0 * (gamma(2) * max_x * max_y + delta_y * max_x + delta_x * max_y);
    let max_e = e0.abs().max(e1.abs()).max(e2.abs());
    let delta_z = gamma(3) * max_z;
    let delta_t = 3.0 * (gamma(3) * max_e * max_z + delta_e * max_z + delta_z * max_e) * inv_det.abs();
    if t <= delta_t {
        return None;
    }
    Some(PrimHit { t, u: e1 * inv_det, v: e2 * inv_det })
}

/// Ray-parallelogram test; `u`, `v` are the coordinates along the two edges.
#[inline]
pub fn ray_quad(ray: &Ray, q: &Quad, t_max: f32) -> Option<PrimHit> {
    let o = ray.o.as_dvec3();
    let d = ray.d.as_dvec3();
    let (p0, eu, ev) = (q.origin.as_dvec3(), q.edge_u.as_dvec3(), q.edge_v.as_dvec3());
    let n = eu.cross(ev);
    let denom = n.dot(d);
    if !(denom.abs() > 0.0) || !(n.length_squared() > 0.0) {
        return None;
    }
    let t = n.dot(p0 - o) / denom;
    if !(t > 0.0 && t < t_max as f64) {
        return None;
    }
    let rel = o + t * d - p0;
    // Solve rel = u eu + v ev in the plane by Cramer's rule on the cross products.
    let inv = 1.0 / n.length_squared();
    let u = rel.cross(ev).dot(n) * inv;
    let v = eu.cross(rel).dot(n) * inv;
    if !(0.0..=1.0).contains(&u) || !(0.0..=1.0).contains(&v) {
        return None;
    }
    let t = t as f32;
    (t > 0.0 && t < t_max).then_some(PrimHit { t, u: u as f32, v: v as f32 })
}

/// Distance of `p` from the nearest edge of triangle `(p0, p1, p2)`, relative to its longest edge; used by
/// tests to skip rays that graze an edge, where backends may legitimately disagree.
pub fn relative_edge_distance(p: Vec3, p0: Vec3, p1: Vec3, p2: Vec3) -> f32 {
    let seg = |a: DVec3, b: DVec3, p: DVec3| {
        let ab = b - a;
        let t = ((p - a).dot(ab) / ab.length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
        (a + t * ab - p).length()
    };
    let (p, a, b, c) = (p.as_dvec3(), p0.as_dvec3(), p1.as_dvec3(), p2.as_dvec3());
    let longest = (b - a).length().max((c - b).length()).max((a - c).length()).max(f64::MIN_POSITIVE);
    (seg(a, b, p).min(seg(b, c, p)).min(seg(c, a, p)) / longest) as f32
}
