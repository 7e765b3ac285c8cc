//! `constant`: Mitsuba 3's constant environment, radiance `radiance` (default 1) arriving from every
//! direction at infinity. Rays that leave the scene see it; light samples pick a direction uniformly on the
//! sphere; its photons leave a disk facing a uniformly chosen direction that covers the scene's bounding
//! sphere (so its power is `4 pi L` times the disk's area).

use super::{Aim, Directional, EmissionSample, LiSample, Light, LightContext, LightPoint, SceneSphere, ShadowTarget};
use crate::color::Rgb;
use crate::geometry::{Geometry, SurfacePoint};
use crate::plugin::Props;
use crate::plugin::Result;
use crate::sampling::square_to_uniform_sphere;
use glam::{Vec2, Vec3};
use std::f32::consts::PI;
use std::sync::Arc;

/// A constant environment around a scene within `sphere`.
#[derive(Clone, Copy, Debug)]
pub struct Constant {
    /// Radiance from every direction.
    pub radiance: Rgb,
    /// The scene's bounding sphere.
    pub sphere: SceneSphere,
}

impl Constant {
    /// The distant light its photons travelling along `direction` come from.
    fn towards(&self, direction: Vec3) -> Directional {
        Directional::new(direction, self.radiance, self.sphere)
    }
}

impl Light for Constant {
    fn plugin(&self) -> &'static str {
        "constant"
    }

    /// The radiance over every direction through the disk covering the scene, `4 pi L pi r^2`.
    fn power(&self) -> Rgb {
        4.0 * PI * self.towards(Vec3::Z).disk_area() * self.radiance
    }

    fn is_environment(&self) -> bool {
        true
    }

    fn placed(&self, sphere: SceneSphere) -> Arc<dyn Light> {
        Arc::new(Self { sphere, ..*self })
    }

    fn scaled(&self, _: f32) -> Arc<dyn Light> {
        Arc::new(*self)
    }

    fn sample_li(&self, _: &Geometry, _: &LightContext, _: f32, u: Vec2) -> Option<LiSample> {
        let wi = square_to_uniform_sphere(u);
        Some(LiSample { wi, li: self.radiance, pdf: 1.0 / (4.0 * PI), delta: false, target: ShadowTarget::Infinity })
    }

    fn pdf_li(&self, _: &Geometry, _: &LightContext, hit: Option<&SurfacePoint>, _: Vec3) -> f32 {
        if hit.is_some() {
            0.0
        } else {
            1.0 / (4.0 * PI)
        }
    }

    fn radiance_at_infinity(&self, _: Vec3) -> Rgb {
        self.radiance
    }

    /// A uniform direction, then a uniform point of the disk facing it.
    fn sample_emission(&self, _: &Geometry, _: f32, u_pos: Vec2, u_dir: Vec2) -> EmissionSample {
        let beam = self.towards(square_to_uniform_sphere(u_dir));
        let point = beam.disk_point(beam.sample_disk(u_pos));
        EmissionSample { point, d: beam.direction, pdf_dir: 1.0 / (4.0 * PI), emitted: self.radiance }
    }

    fn aim(&self, _: &Geometry, _: f32, u: Vec2) -> Aim {
        Aim::Parallel { beam: self.towards(square_to_uniform_sphere(u)), pdf_dir: 1.0 / (4.0 * PI) }
    }

    fn emitted_toward(&self, point: &LightPoint, _: Vec3) -> Rgb {
        point.emission
    }

    fn radiance_scale(&self, _: f32) -> f32 {
        self.radiance.max_element()
    }
}

/// Reads a top-level `<emitter type="constant">`.
pub(crate) fn build(p: &Props) -> Result<Arc<dyn Light>> {
    let radiance = p.color("radiance", Vec3::ONE, |c| c >= 0.0, "at least 0")?;
    p.finish(&["radiance"])?;
    Ok(Arc::new(Constant { radiance, sphere: SceneSphere::default() }))
}
