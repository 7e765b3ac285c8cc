//! Shape groups and their instances (Mitsuba 3's `shapegroup` and `instance`): a group's shapes are stored
//! once, in the group's own space, and each instance places the group in the world with an affine map.
//!
//! Rays are carried into a group's space by the inverse map and never renormalised, so the ray parameter
//! `t` of a hit is the same in both spaces (`M^-1 (o + t d) = M^-1 o + t M^-1 d`); every backend (Embree's
//! instance geometry, the octree, brute force) reports that `t`. Surface points come back to world space
//! with pbrt-v4's error bounds for transformed points (`Transform::operator()(Point3fi)`), widened by the
//! error of carrying a spawned ray's origin back into the group's space.

use super::aabb::gamma;
use super::{Aabb, Ray};
use glam::{Affine3A, DAffine3, DMat4, Mat3A, Vec3, Vec3A};

/// The instance index of a hit on a shape outside every group.
pub const NO_INSTANCE: u32 = u32::MAX;

/// A shape group: shapes that are not rendered by themselves, only through instances.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Group {
    /// Indices into [`super::Geometry::shapes`] of the group's shapes, in the group's space.
    pub shapes: Vec<u32>,
}

/// One placement of a group.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Instance {
    /// Index into [`super::Geometry::groups`].
    pub group: u32,
    /// Group space to world space.
    pub to_world: Affine3A,
    /// World space to group space: the inverse of `to_world`, inverted in f64 then rounded.
    pub to_local: Affine3A,
    /// Relative error of carrying a point into the group's space, against `|M^-1| (|p| + |T|)`: the
    /// rounding of the map, plus the error of the inverse matrix itself (Embree inverts `to_world` on its
    /// own, in f32), which grows with the condition number of the linear part.
    back_err: f32,
}

/// A shape as it appears in the world: a shape outside every group (`instance` is [`NO_INSTANCE`]), or a
/// group's shape in one instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PlacedShape {
    /// Index into [`super::Geometry::shapes`].
    pub shape: u32,
    /// Index into [`super::Geometry::instances`], or [`NO_INSTANCE`].
    pub instance: u32,
}

/// `|m|`: the matrix of the absolute values of `m`'s entries.
fn abs(m: Mat3A) -> Mat3A {
    Mat3A::from_cols(m.x_axis.abs(), m.y_axis.abs(), m.z_axis.abs())
}

/// An upper bound on the largest singular value of `m`: the square root of the largest row sum of
/// `|M^T M|` (Gershgorin), exact for rotations times a scale.
fn sigma_bound(m: Mat3A) -> f32 {
    let a = abs(m.transpose() * m);
    (a.x_axis + a.y_axis + a.z_axis).max_element().sqrt()
}

fn to_affine3a(m: &DAffine3) -> Affine3A {
    let c = |v: glam::DVec3| Vec3A::from(v.as_vec3());
    Affine3A::from_cols(c(m.matrix3.x_axis), c(m.matrix3.y_axis), c(m.matrix3.z_axis), c(m.translation))
}

impl Instance {
    /// An instance of group `group` placed by the affine `to_world`; `None` when `to_world` is singular or
    /// its inverse does not fit in f32.
    pub fn new(group: u32, to_world: &DMat4) -> Option<Self> {
        let m = DAffine3::from_mat4(*to_world);
        let det = m.matrix3.determinant();
        if !(det != 0.0 && det.is_finite()) {
            return None;
        }
        let inv = m.inverse();
        let (fwd, back) = (to_affine3a(&m), to_affine3a(&inv));
        let finite = |a: &Affine3A| a.matrix3.is_finite() && a.translation.is_finite();
        if !(finite(&fwd) && finite(&back)) || fwd.matrix3.determinant() == 0.0 {
            return None;
        }
        let cond = sigma_bound(fwd.matrix3) * sigma_bound(back.matrix3);
        if !cond.is_finite() {
            return None;
        }
        let back_err = gamma(4) * (1.0 + cond);
        Some(Self { group, to_world: fwd, to_local: back, back_err })
    }

    /// The ray in the group's space, with the same parameter `t` (the direction is not renormalised).
    ///
    /// The origin is `M^-1 (o - T)`, not `M^-1 o + (-M^-1 T)`: near the group, `o - T` is small and nearly
    /// exact, where the second form loses `eps |M^-1 T|` to cancellation.
    #[inline]
    pub fn ray_to_local(&self, ray: &Ray) -> Ray {
        let m = self.to_local.matrix3;
        Ray::new(m.mul_vec3(ray.o - Vec3::from(self.to_world.translation)), m.mul_vec3(ray.d))
    }

    /// A point of the group's space with per-component error `err`, in world space with its error bound.
    ///
    /// The bound is pbrt-v4's for a transformed `Point3fi`, `(1 + gamma_3) |M| err + gamma_3 (|M| |p| +
    /// |t|)`, plus the world-space image `|M| e` of the error `e` that carrying a ray origin at the point
    /// back into the group's space makes (bounded for either form of the map, ours or Embree's: about
    /// `eps (1 + cond M) |M^-1| (|p| + |T|)`): rays spawned from the point are offset by the whole bound, so
    /// their origin stays on its side of the surface in the group's space too.
    #[inline]
    pub fn point_to_world(&self, p: Vec3, err: Vec3) -> (Vec3, Vec3) {
        let g3 = gamma(3);
        let m = abs(self.to_world.matrix3);
        let pw = self.to_world.transform_point3(p);
        let forward =
            (1.0 + g3) * (m * Vec3A::from(err)) + g3 * (m * Vec3A::from(p.abs()) + self.to_world.translation.abs());
        let mi = abs(self.to_local.matrix3);
        let at = Vec3A::from(pw.abs()) + forward + self.to_world.translation.abs();
        let back = (1.0 + g3) * (m * (self.back_err * (mi * at)));
        (pw, Vec3::from(forward + back))
    }

    /// A normal of the group's space in world space (the inverse transpose), not normalised.
    #[inline]
    pub fn normal_to_world(&self, n: Vec3) -> Vec3 {
        self.to_local.matrix3.transpose().mul_vec3(n)
    }

    /// A direction of the group's space in world space.
    #[inline]
    pub fn vector_to_world(&self, v: Vec3) -> Vec3 {
        self.to_world.transform_vector3(v)
    }

    /// World bounds of the group-space box `b`: its eight corners mapped and the box around them grown by
    /// the rounding of the map, so it holds every mapped point.
    pub fn bounds_to_world(&self, b: &Aabb) -> Aabb {
        if b.is_empty() {
            return Aabb::EMPTY;
        }
        let corners = (0..8).map(|i| {
            let pick = |bit: usize, axis: usize| if i & bit == 0 { b.min[axis] } else { b.max[axis] };
            Vec3::new(pick(1, 0), pick(2, 1), pick(4, 2))
        });
        let (mut out, mut err) = (Aabb::EMPTY, Vec3::ZERO);
        for c in corners {
            let (p, e) = self.point_to_world(c, Vec3::ZERO);
            out = out.grow(p);
            err = err.max(e);
        }
        Aabb::new(out.min - err, out.max + err)
    }

    /// World bounds of the images of `points` (group space), grown by the rounding of the map.
    pub fn points_to_world_bounds(&self, points: impl IntoIterator<Item = Vec3>) -> Aabb {
        let (mut out, mut err) = (Aabb::EMPTY, Vec3::ZERO);
        let m = abs(self.to_world.matrix3);
        for p in points {
            out = out.grow(self.to_world.transform_point3(p));
            err = err.max(Vec3::from(m * Vec3A::from(p.abs()) + self.to_world.translation.abs()));
        }
        if out.is_empty() {
            return out;
        }
        let err = gamma(3) * err;
        Aabb::new(out.min - err, out.max + err)
    }

    /// World bounds of the image of the group-space sphere `(centre, radius)`, an ellipsoid: along world axis
    /// `i` it reaches `radius |row i of M|` from the mapped centre (the bounds are exact up to rounding).
    pub fn ellipsoid_bounds(&self, centre: Vec3, radius: f32) -> Aabb {
        let rows = self.to_world.matrix3.transpose();
        let half = radius * Vec3::new(rows.x_axis.length(), rows.y_axis.length(), rows.z_axis.length());
        let c = self.to_world.transform_point3(centre);
        let m = abs(self.to_world.matrix3);
        let err = gamma(4) * (half + Vec3::from(m * Vec3A::from(centre.abs()) + self.to_world.translation.abs()));
        Aabb::new(c - half - err, c + half + err)
    }

    /// A sphere holding the image of the group-space sphere `(centre, radius)`: the mapped centre and the
    /// radius times a bound on the largest singular value of the linear part (the square root of the
    /// largest row sum of `|M^T M|`, exact for rotations times a scale).
    pub fn sphere_to_world(&self, centre: Vec3, radius: f32) -> (Vec3, f32) {
        let sigma = sigma_bound(self.to_world.matrix3);
        (self.to_world.transform_point3(centre), radius * sigma * (1.0 + gamma(4)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    fn sample() -> Instance {
        let m = DMat4::from_translation(DVec3::new(1.0, -2.0, 3.0))
            * DMat4::from_axis_angle(DVec3::new(1.0, 2.0, 0.5).normalize(), 0.7)
            * DMat4::from_scale(DVec3::new(0.5, 2.0, 1.5));
        Instance::new(0, &m).expect("invertible")
    }

    #[test]
    fn singular_transforms_are_refused() {
        assert!(Instance::new(0, &DMat4::from_scale(DVec3::new(1.0, 0.0, 1.0))).is_none());
        assert!(Instance::new(0, &DMat4::from_scale(DVec3::splat(1e-30))).is_none());
        assert!(Instance::new(0, &DMat4::IDENTITY).is_some());
    }

    #[test]
    fn rays_keep_their_parameter() {
        let inst = sample();
        let ray = Ray::new(Vec3::new(0.3, 4.0, -2.0), Vec3::new(-0.2, 0.1, 0.9));
        let local = inst.ray_to_local(&ray);
        for t in [0.0, 0.5, 3.0, 10.0] {
            let back = inst.to_world.transform_point3(local.at(t));
            assert!((back - ray.at(t)).length() < 1e-5 * (1.0 + ray.at(t).length()), "t {t}");
        }
    }

    #[test]
    fn normals_stay_perpendicular_to_surfaces() {
        let inst = sample();
        let (a, b) = (Vec3::new(1.0, 0.2, -0.3), Vec3::new(-0.4, 0.9, 0.1));
        let n = a.cross(b);
        let nw = inst.normal_to_world(n);
        assert!(nw.dot(inst.vector_to_world(a)).abs() < 1e-5 * nw.length());
        assert!(nw.dot(inst.vector_to_world(b)).abs() < 1e-5 * nw.length());
    }

    #[test]
    fn world_bounds_and_spheres_hold_mapped_points() {
        let inst = sample();
        let b = Aabb::new(Vec3::new(-1.0, -0.5, 0.0), Vec3::new(2.0, 0.5, 1.0));
        let wb = inst.bounds_to_world(&b);
        let (c, r) = (b.center(), 0.5 * b.extent().length());
        let (wc, wr) = inst.sphere_to_world(c, r);
        for i in 0..1000 {
            let f = |k: u32| ((i * 7919 + k * 104_729) % 1000) as f32 / 999.0;
            let p = b.min + Vec3::new(f(1), f(2), f(3)) * b.extent();
            let w = inst.to_world.transform_point3(p);
            assert!(w.cmpge(wb.min).all() && w.cmple(wb.max).all(), "{w} outside {wb:?}");
            assert!((w - wc).length() <= wr, "{w} outside the sphere");
        }
        assert!(inst.bounds_to_world(&Aabb::EMPTY).is_empty());
        let eb = inst.ellipsoid_bounds(c, r);
        let pb = inst.points_to_world_bounds((0..1000).map(|i| {
            let f = |k: u32| ((i * 7919 + k * 104_729) % 1000) as f32 / 999.0;
            b.min + Vec3::new(f(1), f(2), f(3)) * b.extent()
        }));
        assert!(pb.min.cmpge(wb.min).all() && pb.max.cmple(wb.max).all(), "points within the corners' box");
        for k in 0..2000 {
            let (z, phi) = (1.0 - 2.0 * (k as f32 + 0.5) / 2000.0, k as f32 * 2.399_963);
            let u = Vec3::new((1.0 - z * z).sqrt() * phi.cos(), (1.0 - z * z).sqrt() * phi.sin(), z);
            let w = inst.to_world.transform_point3(c + r * u);
            assert!(w.cmpge(eb.min).all() && w.cmple(eb.max).all(), "{w} outside {eb:?}");
        }
        // Exact for a scale and a translation: the box of the ellipsoid.
        let m = DMat4::from_translation(DVec3::new(1.0, 2.0, 3.0)) * DMat4::from_scale(DVec3::new(2.0, 0.5, 1.0));
        let eb = Instance::new(0, &m).expect("invertible").ellipsoid_bounds(Vec3::ZERO, 2.0);
        assert!((eb.min - Vec3::new(-3.0, 1.0, 1.0)).abs().max_element() < 1e-5, "{eb:?}");
        assert!((eb.max - Vec3::new(5.0, 3.0, 5.0)).abs().max_element() < 1e-5, "{eb:?}");
    }

    #[test]
    fn mapped_error_bounds_cover_the_rounding() {
        let inst = sample();
        let p = Vec3::new(0.123, -4.56, 7.89);
        let (pw, err) = inst.point_to_world(p, Vec3::ZERO);
        let exact = DAffine3::from_cols(
            inst.to_world.matrix3.x_axis.as_dvec3(),
            inst.to_world.matrix3.y_axis.as_dvec3(),
            inst.to_world.matrix3.z_axis.as_dvec3(),
            inst.to_world.translation.as_dvec3(),
        )
        .transform_point3(p.as_dvec3());
        assert!((pw.as_dvec3() - exact).abs().cmple(err.as_dvec3()).all());
        assert!(err.cmpgt(Vec3::ZERO).all());
    }
}
