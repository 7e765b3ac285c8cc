//! Cones of directions (pbrt-v4's `DirectionCone`, section 3.8.4): the normals a light emits about and the
//! directions a box subtends from a point, the two bounds a light tree's importance is made of.

use crate::geometry::Aabb;
use glam::Vec3;
use std::f32::consts::PI;

/// Angle added to every merged cone, so that rounding in the merge never leaves out a direction that one
/// of the merged cones held (about a hundred times the rounding of `acos` and the rotation).
const MERGE_SLACK: f32 = 1e-5;

/// The directions within an angle `acos(cos_theta)` of the unit axis `w`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DirectionCone {
    /// Unit axis.
    pub w: Vec3,
    /// Cosine of the half-angle; -1 for the whole sphere.
    pub cos_theta: f32,
}

/// `sqrt(max(x, 0))`.
pub(super) fn safe_sqrt(x: f32) -> f32 {
    x.max(0.0).sqrt()
}

/// The angle between two unit vectors, accurate for nearly parallel and nearly opposite ones (pbrt-v4's
/// `AngleBetween`).
pub(super) fn angle_between(a: Vec3, b: Vec3) -> f32 {
    if a.dot(b) < 0.0 {
        PI - 2.0 * ((a + b).length() / 2.0).clamp(-1.0, 1.0).asin()
    } else {
        2.0 * ((b - a).length() / 2.0).clamp(-1.0, 1.0).asin()
    }
}

impl DirectionCone {
    /// Every direction.
    pub const ENTIRE_SPHERE: DirectionCone = DirectionCone { w: Vec3::Z, cos_theta: -1.0 };

    /// The single direction `w` (made unit).
    pub fn of(w: Vec3) -> Self {
        Self { w: w.normalize_or_zero(), cos_theta: 1.0 }
    }

    /// The smallest cone holding both (pbrt-v4's `Union(DirectionCone, DirectionCone)`), widened by
    /// [`MERGE_SLACK`].
    pub fn union(self, b: DirectionCone) -> DirectionCone {
        let a = self;
        let (theta_a, theta_b) = (a.cos_theta.clamp(-1.0, 1.0).acos(), b.cos_theta.clamp(-1.0, 1.0).acos());
        let theta_d = angle_between(a.w, b.w);
        if (theta_d + theta_b).min(PI) <= theta_a {
            return a;
        }
        if (theta_d + theta_a).min(PI) <= theta_b {
            return b;
        }
        let theta_o = (theta_a + theta_d + theta_b) / 2.0 + MERGE_SLACK;
        if theta_o >= PI {
            return Self::ENTIRE_SPHERE;
        }
        // Rotate `a.w` towards `b.w` by `theta_o - theta_a` about their common normal (Rodrigues, the axis
        // being orthogonal to `a.w`).
        let axis = a.w.cross(b.w);
        if axis.length_squared() == 0.0 {
            return Self::ENTIRE_SPHERE;
        }
        let axis = axis.normalize();
        let theta_r = theta_o - theta_a;
        let w = (a.w * theta_r.cos() + axis.cross(a.w) * theta_r.sin()).normalize();
        DirectionCone { w, cos_theta: theta_o.cos() }
    }

    /// The directions from `p` towards the points of the box `b`, bounded by its bounding sphere (pbrt-v4's
    /// `BoundSubtendedDirections`); the whole sphere when `p` is inside that sphere.
    pub fn subtended_by(b: &Aabb, p: Vec3) -> DirectionCone {
        let centre = b.center();
        let radius = 0.5 * b.extent().length() * (1.0 + 4.0 * f32::EPSILON);
        let d2 = (centre - p).length_squared();
        if d2 < radius * radius || d2 == 0.0 {
            return Self::ENTIRE_SPHERE;
        }
        let w = (centre - p).normalize();
        DirectionCone { w, cos_theta: safe_sqrt(1.0 - radius * radius / d2) }
    }
}
