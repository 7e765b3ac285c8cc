//! `point`: Mitsuba 3's isotropic point light of radiant intensity `intensity` (default 1), at `position`
//! or the origin of `to_world` (the two are exclusive).

use super::bounds;
use super::{Aim, EmissionSample, LiSample, Light, LightBounds, LightContext, LightPoint, SceneSphere, ShadowTarget};
use crate::color::Rgb;
use crate::geometry::{Geometry, SurfacePoint};
use crate::plugin::Props;
use crate::plugin::Result;
use crate::sampling::square_to_uniform_sphere;
use glam::{DVec3, Vec2, Vec3};
use std::f32::consts::PI;
use std::sync::Arc;

/// An isotropic point light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointLight {
    /// Position.
    pub position: Vec3,
    /// Radiant intensity, W/sr.
    pub intensity: Rgb,
}

impl PointLight {
    fn point(&self) -> LightPoint {
        light_point(self.position, self.intensity)
    }
}

/// The one point of a point light, a Dirac delta in position (density 1).
pub(super) fn light_point(position: Vec3, intensity: Rgb) -> LightPoint {
    LightPoint { p: position, p_err: Vec3::ZERO, n: Vec3::ZERO, on_surface: false, emission: intensity, pdf_area: 1.0 }
}

/// Light from a point of intensity `intensity` arriving at `p`: `I / d^2` (the inverse-square law).
pub(super) fn point_li(position: Vec3, intensity: impl FnOnce(Vec3) -> Rgb, p: Vec3) -> Option<LiSample> {
    let d = position - p;
    let dist2 = d.length_squared();
    if !(dist2 > 0.0) || !dist2.is_finite() {
        return None;
    }
    let wi = d / dist2.sqrt();
    let target = ShadowTarget::Point { p: position, p_err: Vec3::ZERO, n: Vec3::ZERO };
    Some(LiSample { wi, li: intensity(-wi) / dist2, pdf: 1.0, delta: true, target })
}

impl Light for PointLight {
    fn plugin(&self) -> &'static str {
        "point"
    }

    /// `4 pi I`.
    fn power(&self) -> Rgb {
        4.0 * PI * self.intensity
    }

    fn placed(&self, _: SceneSphere) -> Arc<dyn Light> {
        Arc::new(*self)
    }

    /// Intensity falls off as `1 / d^2`, so it scales with `k^2`.
    fn scaled(&self, k: f32) -> Arc<dyn Light> {
        Arc::new(Self { position: self.position * k, intensity: self.intensity * k * k })
    }

    fn sample_li(&self, _: &Geometry, ctx: &LightContext, _: f32, _: Vec2) -> Option<LiSample> {
        point_li(self.position, |_| self.intensity, ctx.p)
    }

    fn pdf_li(&self, _: &Geometry, _: &LightContext, _: Option<&SurfacePoint>, _: Vec3) -> f32 {
        0.0
    }

    fn sample_emission(&self, _: &Geometry, _: f32, _: Vec2, u_dir: Vec2) -> EmissionSample {
        let point = self.point();
        EmissionSample { point, d: square_to_uniform_sphere(u_dir), pdf_dir: 1.0 / (4.0 * PI), emitted: self.intensity }
    }

    fn aim(&self, _: &Geometry, _: f32, _: Vec2) -> Aim {
        Aim::FromPoint { point: self.point(), horizon: None }
    }

    fn emitted_toward(&self, point: &LightPoint, _: Vec3) -> Rgb {
        point.emission
    }

    /// Its irradiance at a hundredth of the scene's size.
    fn radiance_scale(&self, diagonal: f32) -> f32 {
        self.intensity.max_element() / (0.01 * diagonal).powi(2)
    }

    /// Its position, emitting in every direction.
    fn bounds(&self, _: &Geometry) -> Option<LightBounds> {
        let phi = 4.0 * PI * bounds::scalar_power(self.intensity);
        Some(bounds::at_point(self.position, phi, Vec3::Z, -1.0, 0.0))
    }
}

/// Reads a `<emitter type="point">`.
pub(crate) fn build(p: &Props) -> Result<Arc<dyn Light>> {
    let intensity = p.color("intensity", Vec3::ONE, |c| c >= 0.0, "at least 0")?;
    let position = match (p.point("position")?, p.transform("to_world")?) {
        (Some(_), Some((_, n))) => return Err(p.ctx.err(n, "give either `position` or `to_world`, not both")),
        (Some((pos, _)), None) => pos,
        (None, Some((m, _))) => m.transform_point3(DVec3::ZERO).as_vec3(),
        (None, None) => Vec3::ZERO,
    };
    p.finish(&["intensity", "position", "to_world"])?;
    Ok(Arc::new(PointLight { position, intensity }))
}
