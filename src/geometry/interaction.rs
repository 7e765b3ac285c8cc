//! Surface points rebuilt from a [`Hit`], with floating-point error bounds, and robust ray spawning.
//!
//! Hit points are recomputed from the primitive (barycentrics for triangles, edge coordinates for quads,
//! re-projection onto spheres) instead of `o + t d`, and carry a conservative bound on their rounding
//! error. New rays leave along the geometric normal by that bound and are rounded away from the surface
//! (pbrt-v4, section 6.8.6), so no fixed epsilon is needed at any scene scale. Every backend uses this code.
//! Texture coordinates and the `u` tangent follow each shape's Mitsuba parameterisation (see [`super::uv`]).

use super::aabb::gamma;
use super::uv::{cylinder_uv, disk_uv, sphere_uv, triangle_uv, ObjectMap, UvHit, UvMap};
use super::{Frame, Geometry, Hit, Ray, Shape};
use glam::{Affine3A, Mat3, Vec2, Vec3};

/// A point on a surface.
#[derive(Clone, Copy, Debug)]
pub struct SurfacePoint {
    /// Position.
    pub p: Vec3,
    /// Per-component bound on the rounding error of `p`.
    pub p_err: Vec3,
    /// Unit geometric normal (from the winding for meshes and quads, outwards for spheres).
    pub ng: Vec3,
    /// Unit shading normal, on the same side as `ng`.
    pub ns: Vec3,
    /// Texture coordinates (Mitsuba's `si.uv`, by the shape's parameterisation: [`super::UvMap`]).
    pub uv: Vec2,
    /// Derivative of the position along `u`, not normalised (Mitsuba's `si.dp_du`, from which its shading
    /// frame takes its first tangent: `ns`-orthogonalised, `coordinate_system(ns)` where it is zero).
    pub dpdu: Vec3,
    /// Derivative of the position along `v`, not normalised (Mitsuba's `si.dp_dv`; zero where `dp_du` is).
    pub dpdv: Vec3,
    /// Shape index.
    pub shape: u32,
    /// Primitive index.
    pub prim: u32,
    /// Instance index, or [`super::NO_INSTANCE`].
    pub instance: u32,
}

impl SurfacePoint {
    /// The shading frame: Mitsuba's `initialize_sh_frame`, its first tangent `dp_du` made orthogonal to
    /// `ns`; around `ns` alone (the same frame as Mitsuba's `coordinate_system`) where `dp_du` is not
    /// computed or lies along `ns`.
    #[inline]
    pub fn frame(&self) -> Frame {
        if self.dpdu == Vec3::ZERO {
            return Frame::from_normal(self.ns);
        }
        let s = (self.dpdu - self.ns * self.ns.dot(self.dpdu)).normalize_or_zero();
        if s == Vec3::ZERO {
            return Frame::from_normal(self.ns);
        }
        Frame { s, t: self.ns.cross(s), n: self.ns }
    }

    /// A ray leaving the surface in direction `d`, with an origin offset to the side `d` points to.
    pub fn spawn(&self, d: Vec3) -> Ray {
        Ray::new(offset_origin(self.p, self.p_err, self.ng, d), d)
    }

    /// A ray from this point towards `target` (itself a surface point with error `target_err` and normal
    /// `target_n`, or an exact point when those are zero). Returns the ray and the `t_max` that stops short
    /// of the target.
    pub fn spawn_to(&self, target: Vec3, target_err: Vec3, target_n: Vec3) -> (Ray, f32) {
        let o = offset_origin(self.p, self.p_err, self.ng, target - self.p);
        let t = if target_n == Vec3::ZERO { target } else { offset_origin(target, target_err, target_n, o - target) };
        (Ray::new(o, t - o), 1.0 - SHADOW_EPSILON)
    }
}

/// Fraction of a shadow ray left out before its end point (pbrt-v4's `ShadowEpsilon`).
pub const SHADOW_EPSILON: f32 = 1e-4;

/// Rounding steps allowed for a triangle test without a conservative t bound (Embree's own f32 tests):
/// the translation to the ray origin, the edge cross product and the triple product, with margin.
const FOREIGN_TEST_STEPS: i32 = 16;

/// Worst conditioning (longest edge squared over twice the area) for which [`foreign_test_error`] bounds
/// the error; a mesh with a worse triangle keeps the exact re-check (Embree's filter, see
/// `accel::embree`), and its offsets stay at this bound.
pub const CONDITION_LIMIT: f32 = 1e4;

/// Conditioning of triangle `(a, b, c)`: its longest edge squared over twice its area, at least 1/sin of
/// its smallest angle; infinite for a degenerate triangle.
pub fn triangle_condition(a: Vec3, b: Vec3, c: Vec3) -> f32 {
    let l2 = (b - a).length_squared().max((c - a).length_squared()).max((c - b).length_squared());
    l2 / (b - a).cross(c - a).length()
}

/// How far off the plane of triangle `(a, b, c)` a ray origin must lie for an f32 triangle test without a
/// conservative t bound to see the triangle behind it: the signed distance it computes (a triple product
/// of the vertices moved to the origin) is off by about `steps * eps * L * (1 + cond)` for an origin
/// within the longest edge `L` of the triangle, `cond` being [`triangle_condition`] (capped at
/// [`CONDITION_LIMIT`]). pbrt-v4's offsets (section 6.8.6) bound only the error of the point itself.
pub fn foreign_test_error(a: Vec3, b: Vec3, c: Vec3) -> f32 {
    let l2 = (b - a).length_squared().max((c - a).length_squared()).max((c - b).length_squared());
    let cond = triangle_condition(a, b, c);
    if !(cond.is_finite() && l2.is_finite()) {
        return 0.0;
    }
    gamma(FOREIGN_TEST_STEPS) * l2.sqrt() * (1.0 + cond.min(CONDITION_LIMIT))
}

/// Offsets `p` along `n` by the error bound, to the side of `w`, then rounds away (pbrt-v4 `OffsetRayOrigin`).
#[inline]
pub fn offset_origin(p: Vec3, p_err: Vec3, n: Vec3, w: Vec3) -> Vec3 {
    let d = n.abs().dot(p_err);
    let offset = if w.dot(n) < 0.0 { -d * n } else { d * n };
    let po = p + offset;
    Vec3::new(round_away(po.x, offset.x), round_away(po.y, offset.y), round_away(po.z, offset.z))
}

/// `v` moved to the next float in the direction of `dir` (pbrt-v4's `NextFloatUp`/`NextFloatDown` by the
/// sign of the offset), unchanged for a zero offset; branch-free on the float's bits.
#[inline]
fn round_away(v: f32, dir: f32) -> f32 {
    // Floats ordered as integers: -0.0 and +0.0 both map to 0, and stepping the integer steps the float.
    let bits = v.to_bits() as i32;
    let ordered = if bits < 0 { i32::MIN.wrapping_sub(bits) } else { bits };
    let step = (dir > 0.0) as i32 - (dir < 0.0) as i32;
    let next = ordered.wrapping_add(step);
    let out = f32::from_bits((if next < 0 { i32::MIN.wrapping_sub(next) } else { next }) as u32);
    // Stepping past an infinity gives a NaN's bits: the infinity stays; a zero offset leaves -0.0 as it is.
    if step == 0 || out.is_nan() {
        v
    } else {
        out
    }
}

impl Geometry {
    /// Rebuilds the surface point of `hit`. `ray` is used only as a fallback for degenerate primitives.
    pub fn surface_point(&self, ray: &Ray, hit: &Hit) -> SurfacePoint {
        self.surface_point_with(ray, hit, self.shapes[hit.shape as usize].foreign_test_error(hit.prim))
    }

    /// [`Geometry::surface_point`] with the primitive's [`foreign_test_error`] given (precomputed, as in
    /// `RenderScene`). An instanced hit is rebuilt in its group's space from the ray carried there, then
    /// mapped to world space: the point with its error bound (see [`super::Instance::point_to_world`]),
    /// the normals by the inverse transpose (as Mitsuba's `instance` does, so a mirroring instance keeps
    /// outward normals outward).
    pub fn surface_point_with(&self, ray: &Ray, hit: &Hit, test_err: f32) -> SurfacePoint {
        let (p, p_err, ng, ns, t) = match self.instances.get(hit.instance as usize) {
            None => {
                let (p, p_err, ng, ns) = self.local_surface(ray, hit, test_err);
                let t = if self.with_uv { self.local_uv(hit, p, ng) } else { UvHit::NONE };
                (p, p_err, ng, ns, t)
            }
            Some(inst) => {
                let (p, p_err, ng, ns) = self.local_surface(&inst.ray_to_local(ray), hit, test_err);
                let t = if self.with_uv { self.local_uv(hit, p, ng) } else { UvHit::NONE };
                let (p, p_err) = inst.point_to_world(p, p_err);
                let ng = inst.normal_to_world(ng).normalize_or_zero();
                let t = UvHit { uv: t.uv, dpdu: inst.vector_to_world(t.dpdu), dpdv: inst.vector_to_world(t.dpdv) };
                (p, p_err, ng, inst.normal_to_world(ns).normalize_or_zero(), t)
            }
        };
        let ng = if ng == Vec3::ZERO { -ray.d.normalize_or_zero() } else { ng };
        let ns = if ns == Vec3::ZERO { ng } else { ns };
        let ns = if ns.dot(ng) < 0.0 { -ns } else { ns };
        let UvHit { uv, dpdu, dpdv } = t;
        SurfacePoint { p, p_err, ng, ns, uv, dpdu, dpdv, shape: hit.shape, prim: hit.prim, instance: hit.instance }
    }

    /// Position, error bound, geometric and shading normals of `hit` in its shape's own space (`ray` is
    /// in that space too).
    fn local_surface(&self, ray: &Ray, hit: &Hit, test_err: f32) -> (Vec3, Vec3, Vec3, Vec3) {
        match &self.shapes[hit.shape as usize] {
            Shape::Mesh(m) => {
                let [a, b, c] = m.triangle(hit.prim);
                let (b1, b2) = (hit.u, hit.v);
                let b0 = 1.0 - b1 - b2;
                let p = b0 * a + b1 * b + b2 * c;
                // pbrt-v4 equation 6.23, and the error of Embree's own test (see `foreign_test_error`).
                let p_err = gamma(7) * ((b0 * a).abs() + (b1 * b).abs() + (b2 * c).abs()) + Vec3::splat(test_err);
                let ng = (b - a).cross(c - a).normalize_or_zero();
                let ns = m
                    .normals
                    .as_ref()
                    .map(|n| {
                        let [ia, ib, ic] = m.indices[hit.prim as usize];
                        (b0 * n[ia as usize] + b1 * n[ib as usize] + b2 * n[ic as usize]).normalize_or_zero()
                    })
                    .filter(|n| *n != Vec3::ZERO)
                    .unwrap_or(ng);
                (p, p_err, ng, ns)
            }
            Shape::Sphere(s) => {
                let hit_p = ray.at(hit.t);
                let rel = hit_p - s.center;
                let n = rel.normalize_or_zero();
                let n = if n == Vec3::ZERO { Vec3::Z } else { n };
                let (p, p_err) = s.point(n);
                (p, p_err, n, n)
            }
            Shape::Quad(q) => {
                let (u, v) = (hit.u, hit.v);
                let p = q.origin + u * q.edge_u + v * q.edge_v;
                let p_err =
                    gamma(4) * (q.origin.abs() + (u * q.edge_u).abs() + (v * q.edge_v).abs()) + Vec3::splat(test_err);
                let ng = q.normal().normalize_or_zero();
                (p, p_err, ng, ng)
            }
        }
    }

    /// Texture coordinates and `u` tangent of `hit` in its shape's own space, `p` and `ng` being the
    /// point and geometric normal [`Geometry::local_surface`] rebuilt (outwards for a sphere).
    fn local_uv(&self, hit: &Hit, p: Vec3, ng: Vec3) -> UvHit {
        let map = self.uv_maps.get(hit.shape as usize).copied().unwrap_or_default();
        match &self.shapes[hit.shape as usize] {
            Shape::Mesh(m) => match map {
                UvMap::Disk(o) => disk_uv(&o, p),
                UvMap::Cylinder(o) => cylinder_uv(&o, p),
                _ => {
                    let [a, b, c] = m.triangle(hit.prim);
                    let [ia, ib, ic] = m.indices[hit.prim as usize].map(|i| i as usize);
                    if map == UvMap::Swapped {
                        // Mitsuba's triangle is (a, c, b): its barycentrics and face normal are ours swapped.
                        let tex = m.uvs.as_ref().map(|t| [t[ia], t[ic], t[ib]]);
                        triangle_uv([a, c, b], tex, hit.v, hit.u, -ng)
                    } else {
                        let tex = m.uvs.as_ref().map(|t| [t[ia], t[ib], t[ic]]);
                        triangle_uv([a, b, c], tex, hit.u, hit.v, ng)
                    }
                }
            },
            Shape::Sphere(s) => match map {
                UvMap::Sphere(o) => sphere_uv(&o, ng),
                // A sphere placed without a map: its object space is its own frame.
                _ => {
                    let own = ObjectMap {
                        to_object: Affine3A::IDENTITY,
                        to_shape: Mat3::from_diagonal(Vec3::splat(s.radius)),
                    };
                    sphere_uv(&own, ng)
                }
            },
            Shape::Quad(q) => match map {
                UvMap::Swapped => UvHit { uv: Vec2::new(hit.v, hit.u), dpdu: q.edge_v, dpdv: q.edge_u },
                _ => UvHit { uv: Vec2::new(hit.u, hit.v), dpdu: q.edge_u, dpdv: q.edge_v },
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The smallest float greater than `v`.
    fn next_float_up(v: f32) -> f32 {
        if v.is_infinite() && v > 0.0 {
            return v;
        }
        let v = if v == -0.0 { 0.0 } else { v };
        let bits = v.to_bits();
        f32::from_bits(if v >= 0.0 { bits + 1 } else { bits - 1 })
    }

    /// The largest float smaller than `v`.
    fn next_float_down(v: f32) -> f32 {
        if v.is_infinite() && v < 0.0 {
            return v;
        }
        let v = if v == 0.0 { -0.0 } else { v };
        let bits = v.to_bits();
        f32::from_bits(if v > 0.0 { bits - 1 } else { bits + 1 })
    }

    #[test]
    fn rounding_away_steps_like_next_float_up_and_down() {
        let values = [
            0.0,
            -0.0,
            1e-45,
            -1e-45,
            f32::MIN_POSITIVE,
            1.0,
            -1.0,
            0.1,
            -3.5e7,
            f32::MAX,
            f32::MIN,
            f32::INFINITY,
            f32::NEG_INFINITY,
        ];
        for v in values {
            assert_eq!(round_away(v, 1.0), next_float_up(v), "up from {v:e}");
            assert_eq!(round_away(v, -1.0), next_float_down(v), "down from {v:e}");
            assert_eq!(round_away(v, 0.0).to_bits(), v.to_bits(), "zero offset at {v:e}");
        }
    }
}
