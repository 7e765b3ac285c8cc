//! Emission sampling for light tracing: a point on the light and a direction leaving it.

use super::{Directional, LightPoint};
use crate::color::Rgb;
use crate::geometry::offset_origin;
use crate::geometry::Sphere;
use glam::Vec3;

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

    /// Origin of the photon's ray: off the surface of an area light, the point itself otherwise.
    pub fn ray_origin(&self) -> Vec3 {
        let p = &self.point;
        if p.on_surface {
            offset_origin(p.p, p.p_err, p.n, self.d)
        } else {
            p.p
        }
    }
}

/// Where photons aimed at the caustic casters start.
#[derive(Clone, Copy, Debug)]
pub enum Aim {
    /// From a point, in directions towards the casters; with a horizon normal (area lights), only above it.
    FromPoint {
        /// The point.
        point: LightPoint,
        /// Normal of the emitting side, for one-sided emitters.
        horizon: Option<Vec3>,
    },
    /// From a point of a sphere light (its outside emitting radiance `radiance`) that the caller draws where
    /// some caster rises above the point's horizon: from the far side of the sphere no caustic path starts.
    FromSphere {
        /// The light's sphere.
        sphere: Sphere,
        /// Radiance leaving it.
        radiance: Rgb,
    },
    /// Along one direction from a plane upstream of the scene: a distant light, or one direction of an
    /// environment chosen with solid-angle density `pdf_dir` (1 for a directional light).
    Parallel {
        /// The beam: its direction, the irradiance it carries and its plane.
        beam: Directional,
        /// Density of the beam's direction.
        pdf_dir: f32,
    },
}
