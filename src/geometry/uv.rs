//! Texture coordinates and the tangents `dp_du`, `dp_dv` at a hit: each shape's parameterisation, as Mitsuba 3's
//! `compute_surface_interaction` of that shape defines it, whatever the shape is made of here (the disk
//! and cylinder are tessellated, the rectangle is a parallelogram, the sphere is analytic).
//!
//! The parameterisations (Mitsuba 3, `src/shapes/*.cpp` and `src/render/mesh.cpp`):
//! - meshes: the vertices' texture coordinates interpolated barycentrically, or without them the
//!   barycentrics `(b1, b2)` themselves; `dp_du` and `dp_dv` solved from the texture coordinates'
//!   differences, or without them (or for a degenerate mapping) the two tangents of `coordinate_system(n)`
//!   of the face normal;
//! - `rectangle`: `(x + 1, y + 1) / 2` of the object-space point; `dp_du`, `dp_dv` are the images of
//!   `(2, 0, 0)` and `(0, 2, 0)`;
//! - `disk`: `(r, phi / 2 pi)` of the object-space point (phi in `[0, 2 pi)`); `dp_du`, `dp_dv` the images
//!   of `(cos phi, sin phi, 0)` and `2 pi r (-sin phi, cos phi, 0)`;
//! - `cylinder`: `(phi / 2 pi, z)` in the unit cylinder of its object space; `dp_du`, `dp_dv` the images of
//!   `2 pi (-y, x, 0)` and `(0, 0, 1)`;
//! - `sphere`: `(phi / 2 pi, theta / pi)` of the object-space direction; `dp_du`, `dp_dv` the images of
//!   `2 pi (-y, x, 0)` and `pi (z cos phi, z sin phi, -sin theta)` (`(1, 0, 0)` at the poles).

use super::Frame;
use glam::{Affine3A, DAffine3, DMat4, DVec3, Mat3, Vec2, Vec3, Vec3A};
use std::f32::consts::{PI, TAU};

/// How a shape's texture coordinates are found at a hit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum UvMap {
    /// The primitive's own coordinates: a mesh's vertex texture coordinates interpolated, or its
    /// barycentrics `(b1, b2)` without them; a parallelogram's `(u, v)` along its two edges.
    #[default]
    Primitive,
    /// As [`UvMap::Primitive`], with the hit's two coordinates swapped: a mesh whose triangles had
    /// vertices 1 and 2 swapped after Mitsuba's order (`flip_normals`), a rectangle whose edges were
    /// swapped (a mirroring `to_world`). Vertex texture coordinates are not affected.
    Swapped,
    /// Mitsuba's `disk`: the point in the disk's object space.
    Disk(ObjectMap),
    /// Mitsuba's `cylinder`: the point in the unit cylinder's object space.
    Cylinder(ObjectMap),
    /// Mitsuba's `sphere`: the outward direction in the sphere's object space.
    Sphere(ObjectMap),
}

/// A shape's object space: the map of points into it and of its vectors back out (Mitsuba's
/// `m_to_object` and the linear part of `m_to_world`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectMap {
    /// Shape space (world space, or its group's space) to object space.
    pub to_object: Affine3A,
    /// Object-space vectors to shape space.
    pub to_shape: Mat3,
}

impl ObjectMap {
    /// The object space of the affine map `to_shape` (object to shape space, invertible), inverted in f64.
    pub fn new(to_shape: &DMat4) -> Self {
        let m = DAffine3::from_mat4(*to_shape);
        let inv = m.inverse();
        let c = |v: DVec3| Vec3A::from(v.as_vec3());
        let to_object = Affine3A::from_cols(
            c(inv.matrix3.x_axis),
            c(inv.matrix3.y_axis),
            c(inv.matrix3.z_axis),
            c(inv.translation),
        );
        Self { to_object, to_shape: m.matrix3.as_mat3() }
    }
}

/// `(u, v)`, `dp_du` and `dp_dv` of a hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UvHit {
    /// Texture coordinates.
    pub uv: Vec2,
    /// Derivative of the position along `u` (not normalised).
    pub dpdu: Vec3,
    /// Derivative of the position along `v` (not normalised).
    pub dpdv: Vec3,
}

impl UvHit {
    /// Zero coordinates and tangents, for geometry that goes without them.
    pub const NONE: UvHit = UvHit { uv: Vec2::ZERO, dpdu: Vec3::ZERO, dpdv: Vec3::ZERO };
}

/// Azimuth of `(x, y)` in `[0, 2 pi)`.
#[inline]
fn azimuth(x: f32, y: f32) -> f32 {
    let phi = y.atan2(x);
    if phi < 0.0 {
        phi + TAU
    } else {
        phi
    }
}

/// The angle between unit `v` and +z, accurate near both poles (Dr.Jit's `unit_angle_z`, which Mitsuba's
/// `dir_to_sph` uses).
#[inline]
fn unit_angle_z(v: Vec3) -> f32 {
    let half_chord = |z: f32| 0.5 * Vec3::new(v.x, v.y, z).length();
    if v.z >= 0.0 {
        2.0 * half_chord(v.z - 1.0).min(1.0).asin()
    } else {
        PI - 2.0 * half_chord(v.z + 1.0).min(1.0).asin()
    }
}

/// `uv`, `dp_du` and `dp_dv` of Mitsuba's sphere at outward unit direction `n` (shape space).
#[inline]
pub fn sphere_uv(m: &ObjectMap, n: Vec3) -> UvHit {
    let d = m.to_object.transform_vector3(n).normalize_or_zero();
    let uv = Vec2::new(azimuth(d.x, d.y) / TAU, unit_angle_z(d) / PI);
    let rd = Vec2::new(d.x, d.y).length();
    let dv = if rd != 0.0 { Vec3::new(d.z * d.x / rd, d.z * d.y / rd, -rd) } else { Vec3::X };
    UvHit { uv, dpdu: m.to_shape * Vec3::new(-d.y, d.x, 0.0) * TAU, dpdv: m.to_shape * dv * PI }
}

/// `uv`, `dp_du` and `dp_dv` of Mitsuba's disk at shape-space point `p`.
#[inline]
pub fn disk_uv(m: &ObjectMap, p: Vec3) -> UvHit {
    let l = m.to_object.transform_point3(p);
    let r = Vec2::new(l.x, l.y).length();
    let uv = Vec2::new(r, azimuth(l.x, l.y) / TAU);
    let (c, s) = if r != 0.0 { (l.x / r, l.y / r) } else { (1.0, 0.0) };
    UvHit { uv, dpdu: m.to_shape * Vec3::new(c, s, 0.0), dpdv: m.to_shape * Vec3::new(-s, c, 0.0) * (TAU * r) }
}

/// `uv`, `dp_du` and `dp_dv` of Mitsuba's cylinder at shape-space point `p`.
#[inline]
pub fn cylinder_uv(m: &ObjectMap, p: Vec3) -> UvHit {
    let l = m.to_object.transform_point3(p);
    let uv = Vec2::new(azimuth(l.x, l.y) / TAU, l.z);
    UvHit { uv, dpdu: m.to_shape * Vec3::new(-l.y, l.x, 0.0) * TAU, dpdv: m.to_shape * Vec3::Z }
}

/// `uv`, `dp_du` and `dp_dv` of a triangle `(p0, p1, p2)` at barycentrics `(b1, b2)`, with the vertices' texture
/// coordinates `t` when the mesh has them; `n` is the face normal in Mitsuba's winding (whose
/// `coordinate_system` gives `dp_du` and `dp_dv` without texture coordinates).
#[inline]
pub fn triangle_uv(p: [Vec3; 3], t: Option<[Vec2; 3]>, b1: f32, b2: f32, n: Vec3) -> UvHit {
    let fallback = |uv| {
        let f = Frame::from_normal(n);
        UvHit { uv, dpdu: f.s, dpdv: f.t }
    };
    let Some([t0, t1, t2]) = t else { return fallback(Vec2::new(b1, b2)) };
    let b0 = 1.0 - b1 - b2;
    let uv = t0 * b0 + t1 * b1 + t2 * b2;
    let (d0, d1) = (t1 - t0, t2 - t0);
    let det = d0.x * d1.y - d0.y * d1.x;
    if det == 0.0 {
        return fallback(uv);
    }
    let (e0, e1) = (p[1] - p[0], p[2] - p[0]);
    UvHit { uv, dpdu: (d1.y * e0 - d0.y * e1) / det, dpdv: (d0.x * e1 - d1.x * e0) / det }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polar_angle_is_exact_at_the_poles_and_the_equator() {
        assert_eq!(unit_angle_z(Vec3::Z), 0.0);
        assert_eq!(unit_angle_z(-Vec3::Z), PI);
        assert!((unit_angle_z(Vec3::X) - 0.5 * PI).abs() < 1e-6);
        let v = Vec3::new(0.3, -0.4, 0.5).normalize();
        assert!((unit_angle_z(v) - v.z.acos()).abs() < 1e-6);
    }

    #[test]
    fn azimuth_runs_from_zero_to_two_pi() {
        assert_eq!(azimuth(1.0, 0.0), 0.0);
        assert!((azimuth(0.0, 1.0) - 0.5 * PI).abs() < 1e-6);
        assert!((azimuth(0.0, -1.0) - 1.5 * PI).abs() < 1e-6);
    }
}
