//! `directional`: Mitsuba 3's distant light, irradiance `irradiance` (default 1) arriving along one
//! direction (`direction`, or the +z axis of `to_world`; default +z). It is a Dirac delta in direction: light
//! samples return it, rays never hit it. Its photons leave a disk facing the light that covers the scene's
//! bounding sphere, so its power is the irradiance times the disk's area.

use super::{Aim, EmissionSample, LiSample, Light, LightContext, LightPoint, SceneSphere, ShadowTarget};
use crate::color::Rgb;
use crate::geometry::{Frame, Geometry, SurfacePoint};
use crate::plugin::Props;
use crate::plugin::Result;
use crate::sampling::square_to_disk;
use glam::{DMat4, DVec3, Vec2, Vec3};
use std::sync::Arc;

/// A distant light, with the disk its photons leave.
#[derive(Clone, Copy, Debug)]
pub struct Directional {
    /// Unit direction the light travels in.
    pub direction: Vec3,
    /// Irradiance on a surface facing the light, W/m^2.
    pub irradiance: Rgb,
    /// Centre of the scene's bounding sphere.
    pub centre: Vec3,
    /// Radius of the scene's bounding sphere (and of the emitting disk).
    pub radius: f32,
}

impl Directional {
    /// The light for a scene within the sphere of `centre` and `radius`.
    pub fn new(direction: Vec3, irradiance: Rgb, sphere: SceneSphere) -> Self {
        Self { direction, irradiance, centre: sphere.centre, radius: sphere.radius.max(f32::MIN_POSITIVE) }
    }

    /// Area of the emitting disk.
    pub fn disk_area(&self) -> f32 {
        std::f32::consts::PI * self.radius * self.radius
    }

    /// The point of the emitting plane (tangent to the bounding sphere, upstream) that the light's ray
    /// through `q` starts from.
    pub fn upstream(&self, q: Vec3) -> Vec3 {
        let plane = self.centre - self.direction * self.radius;
        q - self.direction * (q - plane).dot(self.direction)
    }

    /// A point of the emitting plane at offset `offset` (in the plane) from the upstream centre.
    pub fn plane_point(&self, offset: Vec2) -> Vec3 {
        let frame = Frame::from_normal(self.direction);
        self.centre - self.direction * self.radius + frame.to_world(Vec3::new(offset.x, offset.y, 0.0))
    }

    /// A uniform point on the emitting disk.
    pub fn sample_disk(&self, u: Vec2) -> Vec3 {
        self.plane_point(self.radius * square_to_disk(u))
    }

    /// The point `p` of the emitting disk, with the disk's area density.
    pub(crate) fn disk_point(&self, p: Vec3) -> LightPoint {
        LightPoint {
            p,
            p_err: Vec3::ZERO,
            n: self.direction,
            on_surface: false,
            emission: self.irradiance,
            pdf_area: 1.0 / self.disk_area(),
        }
    }
}

impl Light for Directional {
    fn plugin(&self) -> &'static str {
        "directional"
    }

    /// The irradiance over the disk covering the scene.
    fn power(&self) -> Rgb {
        self.disk_area() * self.irradiance
    }

    fn placed(&self, sphere: SceneSphere) -> Arc<dyn Light> {
        Arc::new(Self::new(self.direction, self.irradiance, sphere))
    }

    fn scaled(&self, _: f32) -> Arc<dyn Light> {
        Arc::new(*self)
    }

    /// Irradiance `E` from `-direction`: a Dirac delta in direction.
    fn sample_li(&self, _: &Geometry, _: &LightContext, _: f32, _: Vec2) -> Option<LiSample> {
        Some(LiSample {
            wi: -self.direction,
            li: self.irradiance,
            pdf: 1.0,
            delta: true,
            target: ShadowTarget::Infinity,
        })
    }

    fn pdf_li(&self, _: &Geometry, _: &LightContext, _: Option<&SurfacePoint>, _: Vec3) -> f32 {
        0.0
    }

    /// A uniform point of the disk, travelling along the light (a Dirac delta taken with density 1).
    fn sample_emission(&self, _: &Geometry, _: f32, u_pos: Vec2, _: Vec2) -> EmissionSample {
        let point = self.disk_point(self.sample_disk(u_pos));
        EmissionSample { point, d: self.direction, pdf_dir: 1.0, emitted: self.irradiance }
    }

    fn aim(&self, _: &Geometry, _: f32, _: Vec2) -> Aim {
        Aim::Parallel { beam: *self, pdf_dir: 1.0 }
    }

    fn emitted_toward(&self, point: &LightPoint, _: Vec3) -> Rgb {
        point.emission
    }

    fn radiance_scale(&self, _: f32) -> f32 {
        self.irradiance.max_element()
    }
}

/// Reads a top-level `<emitter type="directional">`: its travel direction and irradiance.
pub(crate) fn build(p: &Props) -> Result<Arc<dyn Light>> {
    let irradiance = p.color("irradiance", Vec3::ONE, |c| c >= 0.0, "at least 0")?;
    let direction = match (p.point("direction")?, p.transform("to_world")?) {
        (Some(_), Some((_, n))) => return Err(p.ctx.err(n, "give either `direction` or `to_world`, not both")),
        (Some((d, n)), None) => (d.as_dvec3(), n),
        (None, Some((m, n))) => (m.transform_vector3(DVec3::Z), n),
        (None, None) => (DMat4::IDENTITY.transform_vector3(DVec3::Z), p.node),
    };
    let (d, node) = direction;
    if !(d.length() > 0.0 && d.is_finite()) {
        return Err(p.ctx.err(node, "the directional light's direction is zero"));
    }
    p.finish(&["irradiance", "direction", "to_world"])?;
    Ok(Arc::new(Directional::new(d.normalize().as_vec3(), irradiance, SceneSphere::default())))
}
