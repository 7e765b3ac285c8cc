//! Sampling a sphere by the cone of directions it subtends at an outside point (pbrt-v4's `Sphere::Sample`
//! with a context, section 6.2.4; Mitsuba 3's `Sphere::sample_direction`): every sample lands on the cap the
//! point sees, with the same solid-angle density `1 / (2 pi (1 - cos theta_max))`.

use crate::geometry::{Frame, Sphere};
use glam::{Vec2, Vec3};
use std::f32::consts::PI;

/// The cone a sphere subtends at a point outside it.
#[derive(Clone, Copy, Debug)]
pub struct SphereCone {
    sphere: Sphere,
    /// Cone axis, from the point to the centre.
    frame: Frame,
    sin2_max: f32,
    sin_max: f32,
    /// `1 - cos theta_max`, the cone's solid angle over `2 pi`.
    one_minus_cos_max: f32,
}

/// A point drawn on a sphere by [`SphereCone::sample`].
#[derive(Clone, Copy, Debug)]
pub struct ConeSample {
    /// Position on the sphere.
    pub p: Vec3,
    /// Rounding-error bound of `p`.
    pub p_err: Vec3,
    /// Outward unit normal at `p`.
    pub n: Vec3,
}

impl SphereCone {
    /// The cone `sphere` subtends at `p`; `None` when `p` is inside or on the sphere (or the numbers are not
    /// finite), where the sphere is sampled by area instead.
    pub fn new(sphere: &Sphere, p: Vec3) -> Option<Self> {
        let axis = sphere.center - p;
        let dist2 = axis.length_squared();
        let r2 = sphere.radius * sphere.radius;
        // A point on the sphere itself (a shading point of the light's own shape) lies on either side by
        // rounding, and from just outside the cone would be the tangent hemisphere with its samples all at
        // the point: such points, up to some 100 ulps of the coordinates, sample by area, right from either side.
        let scale = sphere.radius + sphere.center.abs().max_element() + p.abs().max_element();
        let margin = sphere.radius + 1e-5 * scale;
        if !(dist2 > margin * margin) || !dist2.is_finite() {
            return None;
        }
        let sin2_max = r2 / dist2;
        // `1 - cos = sin^2 / (1 + cos)`, which does not cancel for small cones (f32 would lose all of
        // `1 - sqrt(1 - s)` below `s = 1e-7`, and pbrt-v4's first-order series is off by `s / 4`).
        let one_minus_cos_max = sin2_max / (1.0 + (1.0 - sin2_max).max(0.0).sqrt());
        if !(one_minus_cos_max > 0.0) {
            return None;
        }
        Some(Self {
            sphere: *sphere,
            frame: Frame::from_normal(axis / dist2.sqrt()),
            sin2_max,
            sin_max: sin2_max.sqrt(),
            one_minus_cos_max,
        })
    }

    /// Solid-angle density of every direction in the cone.
    pub fn pdf(&self) -> f32 {
        1.0 / (2.0 * PI * self.one_minus_cos_max)
    }

    /// The point of the visible cap met by a direction uniform in the cone: `1 - cos theta` uniform in
    /// `[0, 1 - cos theta_max]` (and `sin^2 theta = (1 - cos)(1 + cos)`, exact for small cones), then the
    /// angle `alpha` at the centre between the axis and the normal of the point that direction meets first,
    /// `cos alpha = sin^2 theta / sin theta_max + cos theta sqrt(1 - sin^2 theta / sin^2 theta_max)` (the law
    /// of sines in the triangle of the point, the centre and the hit).
    pub fn sample(&self, u: Vec2) -> ConeSample {
        let one_minus_cos = u.x * self.one_minus_cos_max;
        let (sin2, cos) = (one_minus_cos * (2.0 - one_minus_cos), 1.0 - one_minus_cos);
        let cos_alpha = sin2 / self.sin_max + cos * (1.0 - sin2 / self.sin2_max).max(0.0).sqrt();
        let sin_alpha = (1.0 - cos_alpha * cos_alpha).max(0.0).sqrt();
        let (sin_phi, cos_phi) = (2.0 * PI * u.y).sin_cos();
        let local = Vec3::new(sin_alpha * cos_phi, sin_alpha * sin_phi, cos_alpha);
        let n = -self.frame.to_world(local).normalize();
        let (p, p_err) = self.sphere.point(n);
        ConeSample { p, p_err, n }
    }
}
