//! What the spherical rectangle and triangle samplers share: the range of solid angles in which they are
//! accurate, the angle between unit vectors, and the solid angle of a triangle.

use glam::{DVec3, Vec3};

/// Smallest solid angle (sr) sampled spherically (pbrt-v4's `MinSphericalSampleArea`): below it the integrand
/// hardly varies over the light and area sampling is as good (see the README's "Spherical light sampling").
pub const MIN_SPHERICAL_SOLID_ANGLE: f32 = 3e-4;

/// Largest solid angle (sr) sampled spherically, pbrt-v4's `MaxSphericalSampleArea`, kept: there Arvo's
/// angle-sum map breaks down as the triangle fills the hemisphere; the maps here are measured up to it.
pub const MAX_SPHERICAL_SOLID_ANGLE: f32 = 6.22;

/// True when a solid angle `omega` lies in the range where spherical sampling is accurate.
pub fn in_spherical_range(omega: f32) -> bool {
    (MIN_SPHERICAL_SOLID_ANGLE..=MAX_SPHERICAL_SOLID_ANGLE).contains(&omega)
}

/// Angle between two unit vectors, accurate near 0 and pi (pbrt-v4's `AngleBetween`).
pub(crate) fn angle_between(a: DVec3, b: DVec3) -> f64 {
    if a.dot(b) < 0.0 {
        std::f64::consts::PI - 2.0 * ((a + b).length() / 2.0).min(1.0).asin()
    } else {
        2.0 * ((b - a).length() / 2.0).min(1.0).asin()
    }
}

/// Solid angle of the triangle `v0 v1 v2` seen from `p` (Van Oosterom and Strackee 1983,
/// `tan(omega / 2) = [a b c] / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|)` with `a = v0 - p` and so on), the
/// triple product taken over the edges so that it keeps its relative precision for tiny triangles.
pub fn triangle_solid_angle(tri: [Vec3; 3], p: Vec3) -> f32 {
    let [v0, v1, v2] = tri;
    let (a, b, c) = (v0 - p, v1 - p, v2 - p);
    let triple = a.dot((v1 - v0).cross(v2 - v0));
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let denom = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    2.0 * triple.abs().atan2(denom)
}
