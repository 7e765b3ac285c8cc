//! Axis-aligned bounding boxes and the robust ray-slab test.

use super::Ray;
use glam::Vec3;

/// An axis-aligned box; the empty box has `min > max`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// Lower corner.
    pub min: Vec3,
    /// Upper corner.
    pub max: Vec3,
}

/// pbrt's gamma(n) = n eps / (1 - n eps), the relative error bound of n floating-point operations.
pub const fn gamma(n: i32) -> f32 {
    let e = f32::EPSILON * 0.5;
    (n as f32 * e) / (1.0 - n as f32 * e)
}

impl Default for Aabb {
    fn default() -> Self {
        Self::EMPTY
    }
}

impl Aabb {
    /// The box that contains nothing.
    pub const EMPTY: Aabb = Aabb { min: Vec3::splat(f32::INFINITY), max: Vec3::splat(f32::NEG_INFINITY) };

    /// The box spanned by two corners.
    pub fn new(min: Vec3, max: Vec3) -> Self {
        Self { min, max }
    }

    /// The smallest box holding all the points.
    pub fn from_points(points: impl IntoIterator<Item = Vec3>) -> Self {
        points.into_iter().fold(Self::EMPTY, |b, p| b.grow(p))
    }

    /// This box grown to hold `p`.
    pub fn grow(self, p: Vec3) -> Self {
        Self { min: self.min.min(p), max: self.max.max(p) }
    }

    /// The union of two boxes.
    pub fn union(self, o: Aabb) -> Self {
        Self { min: self.min.min(o.min), max: self.max.max(o.max) }
    }

    /// True when the box holds no point.
    pub fn is_empty(&self) -> bool {
        !(self.min.x <= self.max.x && self.min.y <= self.max.y && self.min.z <= self.max.z)
    }

    /// Edge lengths.
    pub fn extent(&self) -> Vec3 {
        self.max - self.min
    }

    /// Centre point.
    pub fn center(&self) -> Vec3 {
        0.5 * (self.min + self.max)
    }

    /// True when the boxes share at least one point.
    pub fn overlaps(&self, o: &Aabb) -> bool {
        self.min.cmple(o.max).all() && o.min.cmple(self.max).all()
    }

    /// The parametric interval `[t0, t1]` of the ray inside the box, clipped to `[0, t_max]`.
    ///
    /// `inv_d` is `1 / ray.d`. The far distance is enlarged by `1 + 2 gamma(3)` (pbrt-v4, section 6.8.2) so
    /// rounding never rejects a box the ray really crosses.
    #[inline]
    pub fn intersect_p(&self, ray: &Ray, inv_d: Vec3, t_max: f32) -> Option<(f32, f32)> {
        let ta = (self.min - ray.o) * inv_d;
        let tb = (self.max - ray.o) * inv_d;
        // `min`/`max` of glam ignore a NaN operand (0 * inf), which keeps that slab unbounded.
        let tn = ta.min(tb);
        let tf = tb.max(ta) * (1.0 + 2.0 * gamma(3));
        let t0 = tn.max_element().max(0.0);
        let t1 = tf.min_element().min(t_max);
        (t0 <= t1).then_some((t0, t1))
    }
}
