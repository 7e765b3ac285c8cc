//! Uniform sampling of the solid angle a triangle subtends, and its inverse (Arvo 1995, "Stratified
//! Sampling of Spherical Triangles"; pbrt-v4's `SampleSphericalTriangle` and `InvertSphericalTriangleSample`).

use super::spherical::{in_spherical_range, triangle_solid_angle};
use glam::{Vec2, Vec3};

/// Area of the spherical triangle of the unit vectors `a`, `b`, `c` (Van Oosterom and Strackee 1983, pbrt-v4's
/// `SphericalTriangleArea`).
pub fn spherical_triangle_area(a: Vec3, b: Vec3, c: Vec3) -> f32 {
    (2.0 * a.dot(b.cross(c)).atan2(1.0 + a.dot(b) + a.dot(c) + b.dot(c))).abs()
}

/// Unit directions from `p` to the corners of the sample domain at `u = (0,0), (1,0), (0,1), (1,1)`:
/// `v1, v1, v0, v2` (`u.x = 0` collapses the sub-triangle onto the arc from `v0`'s direction to `v1`'s), the
/// order of `sampling::cosine_warp_weights`.
pub fn spherical_triangle_corners(tri: [Vec3; 3], p: Vec3) -> [Vec3; 4] {
    let [a, b, c] = tri.map(|v| (v - p).normalize_or_zero());
    [b, b, a, c]
}

/// A point of `tri` whose direction from `p` is uniform in the solid angle the triangle subtends, as
/// barycentrics `(b0, b1, b2)` of its vertices, with its density `1 / solid angle`; `None` when the triangle is
/// degenerate as seen from `p` or its solid angle falls outside the accurate range (`in_spherical_range`).
pub fn sample_spherical_triangle(tri: [Vec3; 3], p: Vec3, u: Vec2) -> Option<(Vec3, f32)> {
    let omega = triangle_solid_angle(tri, p);
    if !in_spherical_range(omega) {
        return None;
    }
    sample_spherical_triangle_unbounded(tri, p, u).map(|b| (b, 1.0 / omega))
}

/// [`sample_spherical_triangle`]'s barycentrics without the range check (for measuring the map's accuracy).
///
/// Arvo's map: `u.x` picks the sub-triangle `a b c'`, `c'` on the arc from `a` to `c`, of area `u.x` times the
/// whole; `u.y` the point on the arc from `b` to `c'`, uniform in `1 - cos` from `b`. The arc length `s` of
/// `c' = cos s a + sin s c_perp` is solved from Van Oosterom and Strackee's `tan(A'/2) = [a b c'] / (1 + a.b +
/// a.c' + b.c')`, in which numerator and denominator are linear in `cos s` and `sin s`: with `t = tan(s/2)`,
/// `tan(A'/2) = t [a b c_perp] / (1 + a.b + t b.c_perp)`. This is Arvo's `c'` in exact arithmetic, without his
/// angle sums, whose `f32` excess over pi cancels for small or thin spherical triangles.
pub fn sample_spherical_triangle_unbounded(tri: [Vec3; 3], p: Vec3, u: Vec2) -> Option<Vec3> {
    let [a, b, c] = tri.map(|v| (v - p).normalize_or_zero());
    let c_perp = perp(c, a)?;
    // Both signs flipped together for a clockwise triangle leave the equation for t unchanged.
    let triple = a.dot(b.cross(c_perp)).abs();
    let (ab, bc) = (1.0 + a.dot(b), b.dot(c_perp));
    let half = 0.5 * triangle_solid_angle(tri, p);
    let (sin_h, cos_h) = (u.x * half).sin_cos();
    // tan(s/2) = tan(A'/2) (1 + a.b) / ([a b c_perp] - tan(A'/2) b.c_perp), as a quotient that stays finite.
    let half_s = (sin_h * ab).atan2(cos_h * triple - sin_h * bc);
    if !half_s.is_finite() {
        return None;
    }
    let (sin_hs, cos_hs) = half_s.sin_cos();
    let (sin_s, one_minus_cos_s) = (2.0 * sin_hs * cos_hs, 2.0 * sin_hs * sin_hs);
    let cp = a + (sin_s * c_perp - one_minus_cos_s * a);
    // u.y chooses the point on the arc from b to c', uniform in 1 - cos (taken as |c' - b|^2 / 2, and
    // sin as sqrt((1 - cos)(1 + cos)), without cancellation).
    let one_minus_cos = u.y * 0.5 * (cp - b).length_squared();
    let sin_theta = (one_minus_cos * (2.0 - one_minus_cos)).max(0.0).sqrt();
    let w = match perp(cp, b) {
        Some(cp_perp) => b + (sin_theta * cp_perp - one_minus_cos * b),
        None => b,
    };
    barycentrics(tri, p, w)
}

/// The unit vector in the plane of the unit vectors `v` and `a`, orthogonal to `a`, on `v`'s side; taken from
/// `v - a` so that it keeps its precision when `v` is close to `a`. `None` when `v` and `a` are parallel.
fn perp(v: Vec3, a: Vec3) -> Option<Vec3> {
    let d = v - a;
    let o = d - d.dot(a) * a;
    let len = o.length();
    (len > 0.0 && len.is_finite()).then(|| o / len)
}

/// Barycentrics of where the ray from `p` along `w` meets the plane of `tri` (Moller and Trumbore 1997),
/// clamped into the triangle.
fn barycentrics(tri: [Vec3; 3], p: Vec3, w: Vec3) -> Option<Vec3> {
    let [v0, v1, v2] = tri;
    let (e1, e2) = (v1 - v0, v2 - v0);
    let s1 = w.cross(e2);
    let divisor = s1.dot(e1);
    if divisor == 0.0 || !divisor.is_finite() {
        return None;
    }
    let s = p - v0;
    let b1 = (s.dot(s1) / divisor).clamp(0.0, 1.0);
    let b2 = (w.dot(s.cross(e1)) / divisor).clamp(0.0, 1.0);
    let sum = b1 + b2;
    let (b1, b2) = if sum > 1.0 { (b1 / sum, b2 / sum) } else { (b1, b2) };
    Some(Vec3::new(1.0 - b1 - b2, b1, b2))
}

/// The `u` that [`sample_spherical_triangle`] maps to the unit direction `wi` from `p` into `tri` (the inverse
/// of Arvo's map, after pbrt-v4's `InvertSphericalTriangleSample`): `c'` is where the plane through `p`, `v1`
/// and `wi` cuts the edge `v0 v2`; `u.x` is the share of the solid angle of `v0 v1 c'` and `u.y` the fraction
/// of `1 - cos` from `v1`'s direction to `wi` along the arc to `c'`. Both are taken on the planar triangle
/// with the edge-based solid angle and `1 - cos = |d|^2 / 2`, which keeps them accurate where pbrt-v4's
/// angle sums and its 0.1-degree cut-off near `v0` lose tiny triangles.
pub fn invert_spherical_triangle_sample(tri: [Vec3; 3], p: Vec3, wi: Vec3) -> Vec2 {
    let [v0, v1, v2] = tri;
    let b = (v1 - p).normalize_or_zero();
    let m = b.cross(wi);
    let (e2m, omega) = ((v2 - v0).dot(m), triangle_solid_angle(tri, p));
    if e2m == 0.0 || !(omega > 0.0) {
        return Vec2::splat(0.5);
    }
    let t = clamp01((p - v0).dot(m) / e2m);
    let q = v0 + t * (v2 - v0);
    let u0 = triangle_solid_angle([v0, v1, q], p) / omega;
    let cp = (q - p).normalize_or_zero();
    let span = (cp - b).length_squared();
    let u1 = if span > 0.0 { (wi - b).length_squared() / span } else { 0.0 };
    Vec2::new(clamp01(u0), clamp01(u1))
}

/// `x` clamped to `[0, 1]`, NaN to 0.
fn clamp01(x: f32) -> f32 {
    if x.is_nan() {
        0.0
    } else {
        x.clamp(0.0, 1.0)
    }
}
