//! Spatial and directional bounds of a light's emission, and the importance of a bounded cluster of
//! lights seen from a receiving point (pbrt-v4's `LightBounds`, after Conty Estevez and Kulla 2018,
//! "Importance Sampling of Many Lights with Adaptive Tree Splitting", section 4).

use super::cone::{safe_sqrt, DirectionCone};
use super::LightContext;
use crate::geometry::Aabb;
use glam::Vec3;

/// Where a light (or a cluster of lights) emits and how: its box, its power, and the cone of its emitting
/// normals `(w, theta_o)` widened by the angle `theta_e` its emission spreads past each normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightBounds {
    /// Box holding every emitting point.
    pub bounds: Aabb,
    /// Scalar power, watts (the mean over RGB, as the power pick uses; `4 pi I` for spot lights, as in
    /// pbrt-v4, so that a spot and a point light of one intensity weigh the same inside the beam).
    pub phi: f32,
    /// Unit axis of the normal cone.
    pub w: Vec3,
    /// Cosine of the normal cone's half-angle `theta_o` (-1: normals in every direction).
    pub cos_theta_o: f32,
    /// Cosine of the angle `theta_e` past a normal up to which light leaves (0 for Lambertian emitters).
    pub cos_theta_e: f32,
    /// True when the normals' opposites emit too.
    pub two_sided: bool,
}

/// `cos(max(0, a - b))` from the sines and cosines of `a` and `b` (pbrt-v4's `cosSubClamped`).
fn cos_sub_clamped(sin_a: f32, cos_a: f32, sin_b: f32, cos_b: f32) -> f32 {
    if cos_a > cos_b {
        return 1.0;
    }
    cos_a * cos_b + sin_a * sin_b
}

/// `sin(max(0, a - b))` from the sines and cosines of `a` and `b` (pbrt-v4's `sinSubClamped`).
fn sin_sub_clamped(sin_a: f32, cos_a: f32, sin_b: f32, cos_b: f32) -> f32 {
    if cos_a > cos_b {
        return 0.0;
    }
    sin_a * cos_b - cos_a * sin_b
}

impl LightBounds {
    /// Bounds of nothing, without power: the identity of [`LightBounds::union`].
    pub const EMPTY: LightBounds =
        LightBounds { bounds: Aabb::EMPTY, phi: 0.0, w: Vec3::Z, cos_theta_o: 1.0, cos_theta_e: 1.0, two_sided: false };

    /// The normal cone `(w, cos_theta_o)`.
    pub fn cone(&self) -> DirectionCone {
        DirectionCone { w: self.w, cos_theta: self.cos_theta_o }
    }

    /// Centre of the box.
    pub fn centroid(&self) -> Vec3 {
        self.bounds.center()
    }

    /// Bounds holding both (pbrt-v4's `Union(LightBounds, LightBounds)`); a side without power is left
    /// out.
    pub fn union(&self, b: &LightBounds) -> LightBounds {
        if self.phi == 0.0 {
            return *b;
        }
        if b.phi == 0.0 {
            return *self;
        }
        let cone = self.cone().union(b.cone());
        LightBounds {
            bounds: self.bounds.union(b.bounds),
            phi: self.phi + b.phi,
            w: cone.w,
            cos_theta_o: cone.cos_theta,
            cos_theta_e: self.cos_theta_e.min(b.cos_theta_e),
            two_sided: self.two_sided || b.two_sided,
        }
    }

    /// An upper estimate of the light arriving at `ctx` from these bounds: power over the squared distance
    /// to the centre, times the cosine of the smallest angle between an emitting normal and a direction
    /// to `ctx`, and, on a surface, the `|cos|` of the smallest angle between the normal at `ctx` and a
    /// direction into the box (Conty Estevez and Kulla 2018, equation 3; pbrt-v4's
    /// `LightBounds::Importance`). Zero only where no light of the bounds can reach `ctx`.
    ///
    /// Two departures from pbrt-v4: the distance is clamped below at half the box's diagonal squared
    /// (pbrt-v4 clamps `d^2` at the unsquared half diagonal, which is not scale invariant); and the cosine
    /// past the normal cone is remapped to `(cos_p - cos_theta_e) / (1 - cos_theta_e)`, the same for
    /// Lambertian emitters (`theta_e = pi / 2`) and still positive where a spot's ramp reaches past 90
    /// degrees, where pbrt-v4's `cos_p` turns negative and cuts light the spot sends.
    pub fn importance(&self, ctx: &LightContext) -> f32 {
        let pc = self.centroid();
        let half_diagonal2 = 0.25 * self.bounds.extent().length_squared();
        let d2 = (ctx.p - pc).length_squared().max(half_diagonal2);
        let wi = (ctx.p - pc).normalize_or_zero();
        let mut cos_w = self.w.dot(wi);
        if self.two_sided {
            cos_w = cos_w.abs();
        }
        let sin_w = safe_sqrt(1.0 - cos_w * cos_w);
        let cos_b = DirectionCone::subtended_by(&self.bounds, ctx.p).cos_theta;
        let sin_b = safe_sqrt(1.0 - cos_b * cos_b);
        // theta' = max(0, theta_w - theta_o - theta_b): the angle from the cone to the box's directions.
        let sin_o = safe_sqrt(1.0 - self.cos_theta_o * self.cos_theta_o);
        let cos_x = cos_sub_clamped(sin_w, cos_w, sin_o, self.cos_theta_o);
        let sin_x = sin_sub_clamped(sin_w, cos_w, sin_o, self.cos_theta_o);
        let cos_p = cos_sub_clamped(sin_x, cos_x, sin_b, cos_b);
        if cos_p <= self.cos_theta_e {
            return 0.0;
        }
        let spread = 1.0 - self.cos_theta_e;
        let falloff = if spread > 0.0 { (cos_p - self.cos_theta_e) / spread } else { 1.0 };
        let mut importance = self.phi * falloff / d2;
        if ctx.n != Vec3::ZERO {
            let cos_i = wi.dot(ctx.n).abs();
            let sin_i = safe_sqrt(1.0 - cos_i * cos_i);
            importance *= cos_sub_clamped(sin_i, cos_i, sin_b, cos_b);
        }
        if importance > 0.0 {
            importance
        } else {
            0.0
        }
    }
}

/// Scalar power used by the light tree and the power pick alike: the mean over the RGB channels.
pub(super) fn scalar_power(c: crate::color::Rgb) -> f32 {
    (c.x + c.y + c.z) / 3.0
}

/// Bounds of a light at the point `p` emitting `phi` about the axis `w` up to the angle `theta_o`, and
/// falling to zero at `theta_o + theta_e` (point lights: the whole sphere).
pub(super) fn at_point(p: Vec3, phi: f32, w: Vec3, cos_theta_o: f32, cos_theta_e: f32) -> LightBounds {
    LightBounds { bounds: Aabb::new(p, p), phi, w, cos_theta_o, cos_theta_e, two_sided: false }
}

/// Bounds of a one-sided Lambertian emitter covering all of `shape` (Mitsuba's area emitter), of power
/// `phi`, emitting on the side its normals point to (the other with `flip`): the shape's box, the cone of
/// its normals (a sphere's are every direction), and `theta_e = pi / 2`.
pub(super) fn of_shape(shape: &crate::geometry::Shape, phi: f32, flip: bool) -> LightBounds {
    use crate::geometry::Shape;
    let side = if flip { -1.0 } else { 1.0 };
    let cone = match shape {
        Shape::Sphere(_) => DirectionCone::ENTIRE_SPHERE,
        Shape::Quad(q) => DirectionCone::of(side * q.normal()),
        Shape::Mesh(m) => (0..m.indices.len() as u32)
            .filter_map(|i| {
                let [a, b, c] = m.triangle(i);
                let n = (b - a).cross(c - a);
                (n.length_squared() > 0.0 && n.is_finite()).then(|| DirectionCone::of(side * n))
            })
            .reduce(DirectionCone::union)
            .unwrap_or(DirectionCone::ENTIRE_SPHERE),
    };
    LightBounds {
        bounds: shape.bounds(),
        phi,
        w: cone.w,
        cos_theta_o: cone.cos_theta,
        cos_theta_e: 0.0,
        two_sided: false,
    }
}
