//! Emission sampling for light tracing: a point on the light and a direction leaving it.

use super::{Light, LightPoint};
use crate::geometry::{Frame, Geometry};
use crate::sampling::{
    cosine_hemisphere_pdf, square_to_cosine_hemisphere, square_to_uniform_cone, square_to_uniform_sphere,
};
use crate::scene::desc::Rgb;
use glam::{Vec2, Vec3};
use std::f32::consts::PI;

/// A sampled emission: where the light leaves and in which direction.
#[derive(Clone, Copy, Debug)]
pub struct EmissionSample {
    /// The point on the light.
    pub point: LightPoint,
    /// Unit direction of travel, world space.
    pub d: Vec3,
    /// Solid-angle density of `d` given the point.
    pub pdf_dir: f32,
    /// Emitted radiance times `|cos|` at the emitter (area lights) or the intensity (point lights) along `d`.
    pub emitted: Rgb,
}

impl EmissionSample {
    /// The flux this sample carries when it is one of `n` photons and the light was picked with probability
    /// `pmf`: `L cos / (pmf pdf_A pdf_w n)` (Jensen 2001, section 5.1).
    pub fn flux(&self, pmf: f32, n: u64) -> Rgb {
        let pdf = pmf * self.point.pdf_area * self.pdf_dir * n as f32;
        if pdf > 0.0 && pdf.is_finite() {
            self.emitted / pdf
        } else {
            Rgb::ZERO
        }
    }
}

impl Light {
    /// Radiance (area) or intensity (point) leaving `point` along the unit direction `d`, times the cosine
    /// at the emitter for area lights; zero behind a one-sided emitter.
    pub fn emitted_toward(&self, point: &LightPoint, d: Vec3) -> Rgb {
        match self {
            Light::Area { .. } => point.emission * point.n.dot(d).max(0.0),
            Light::Point { spot: None, .. } => point.emission,
            Light::Point { spot: Some(s), .. } => point.emission * s.falloff(d),
            // A Dirac delta in direction: all of it along the light's direction, taken with density 1.
            Light::Directional(_) | Light::Environment(_) => point.emission,
        }
    }

    /// A point uniform in area and a direction: cosine-distributed about the emitting normal for a
    /// Lambertian area light, uniform on the sphere for a point light.
    pub fn sample_emission(&self, geometry: &Geometry, u_pick: f32, u_pos: Vec2, u_dir: Vec2) -> EmissionSample {
        if let Light::Environment(e) = self {
            // A uniform direction (the point's normal), then a uniform point of the disk facing it.
            let centre = self.sample_point(geometry, u_pick, u_dir);
            let point = LightPoint { p: e.towards(centre.n).sample_disk(u_pos), ..centre };
            return EmissionSample { point, d: point.n, pdf_dir: 1.0 / (4.0 * PI), emitted: e.radiance };
        }
        let point = self.sample_point(geometry, u_pick, u_pos);
        let (d, pdf_dir) = match self {
            Light::Area { .. } => {
                let local = square_to_cosine_hemisphere(u_dir);
                (Frame::from_normal(point.n).to_world(local), cosine_hemisphere_pdf(local.z))
            }
            Light::Point { spot: None, .. } => (square_to_uniform_sphere(u_dir), 1.0 / (4.0 * PI)),
            // Mitsuba's spot: uniform in the cutoff cone.
            Light::Point { spot: Some(s), .. } => {
                let cos_max = s.cutoff.cos();
                let d = s.frame.mul_vec3(square_to_uniform_cone(u_dir, cos_max));
                (d, 1.0 / (2.0 * PI * (1.0 - cos_max)))
            }
            Light::Directional(l) => (l.direction, 1.0),
            Light::Environment(_) => unreachable!("environments return above"),
        };
        EmissionSample { point, d, pdf_dir, emitted: self.emitted_toward(&point, d) }
    }
}
