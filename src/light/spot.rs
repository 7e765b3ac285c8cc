//! `spot`: Mitsuba 3's spot light, a point light whose intensity falls off with the angle to its axis:
//! full inside `beam_width`, linearly in the angle down to zero at `cutoff_angle` (Mitsuba's
//! `falloff_curve`), none beyond. Defaults: `intensity` 1, `cutoff_angle` 20 degrees, `beam_width` three
//! quarters of it; `to_world` places it at its origin looking along its +z axis.

use super::bounds;
use super::point::{light_point, point_li};
use super::{Aim, EmissionSample, LiSample, Light, LightBounds, LightContext, LightPoint, SceneSphere};
use crate::color::Rgb;
use crate::geometry::{Geometry, SurfacePoint};
use crate::plugin::Props;
use crate::plugin::Result;
use crate::sampling::square_to_uniform_cone;
use glam::{DMat4, DVec3, Mat3, Vec2, Vec3};
use std::f32::consts::PI;
use std::sync::Arc;

/// The angular profile of a spot light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spot {
    /// World-space axes of the light's frame (its axis is `frame.z_axis`).
    pub frame: Mat3,
    /// Angle where the intensity reaches zero, radians.
    pub cutoff: f32,
    /// Angle up to which the intensity is full, radians.
    pub beam: f32,
}

impl Spot {
    /// The fraction of the intensity sent along the unit world direction `d`.
    pub fn falloff(&self, d: Vec3) -> f32 {
        let cos = self.frame.transpose().mul_vec3(d).z;
        if cos <= self.cutoff.cos() {
            return 0.0;
        }
        if cos >= self.beam.cos() {
            return 1.0;
        }
        ((self.cutoff - cos.clamp(-1.0, 1.0).acos()) / (self.cutoff - self.beam)).clamp(0.0, 1.0)
    }

    /// Solid angle weighted by the falloff, so that the light's power is `intensity` times it:
    /// `2 pi ((1 - cos beam) + integral from beam to cutoff of falloff(theta) sin theta)`.
    pub fn weighted_solid_angle(&self) -> f32 {
        let n = 256;
        let h = (self.cutoff - self.beam) as f64 / n as f64;
        let ramp: f64 = (0..n)
            .map(|i| {
                let t = self.beam as f64 + (i as f64 + 0.5) * h;
                (self.cutoff as f64 - t) / (self.cutoff - self.beam).max(f32::MIN_POSITIVE) as f64 * t.sin() * h
            })
            .sum();
        (2.0 * PI as f64 * ((1.0 - (self.beam as f64).cos()) + ramp)) as f32
    }
}

/// A spot light: a point light with the angular profile [`Spot`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpotLight {
    /// Position.
    pub position: Vec3,
    /// Radiant intensity on the axis, W/sr.
    pub intensity: Rgb,
    /// The angular profile.
    pub spot: Spot,
}

impl SpotLight {
    fn point(&self) -> LightPoint {
        light_point(self.position, self.intensity)
    }
}

impl Light for SpotLight {
    fn plugin(&self) -> &'static str {
        "spot"
    }

    fn power(&self) -> Rgb {
        self.spot.weighted_solid_angle() * self.intensity
    }

    fn placed(&self, _: SceneSphere) -> Arc<dyn Light> {
        Arc::new(*self)
    }

    fn scaled(&self, k: f32) -> Arc<dyn Light> {
        Arc::new(Self { position: self.position * k, intensity: self.intensity * k * k, ..*self })
    }

    fn sample_li(&self, _: &Geometry, ctx: &LightContext, _: f32, _: Vec2) -> Option<LiSample> {
        point_li(self.position, |d| self.intensity * self.spot.falloff(d), ctx.p)
    }

    fn pdf_li(&self, _: &Geometry, _: &LightContext, _: Option<&SurfacePoint>, _: Vec3) -> f32 {
        0.0
    }

    /// Mitsuba's spot: directions uniform in the cutoff cone.
    fn sample_emission(&self, _: &Geometry, _: f32, _: Vec2, u_dir: Vec2) -> EmissionSample {
        let point = self.point();
        let cos_max = self.spot.cutoff.cos();
        let d = self.spot.frame.mul_vec3(square_to_uniform_cone(u_dir, cos_max));
        let pdf_dir = 1.0 / (2.0 * PI * (1.0 - cos_max));
        EmissionSample { point, d, pdf_dir, emitted: self.emitted_toward(&point, d) }
    }

    fn aim(&self, _: &Geometry, _: f32, _: Vec2) -> Aim {
        Aim::FromPoint { point: self.point(), horizon: None }
    }

    fn emitted_toward(&self, point: &LightPoint, d: Vec3) -> Rgb {
        point.emission * self.spot.falloff(d)
    }

    fn radiance_scale(&self, diagonal: f32) -> f32 {
        self.intensity.max_element() / (0.01 * diagonal).powi(2)
    }

    /// Its position, full intensity up to `beam` off its axis and none past `cutoff` (pbrt-v4's
    /// `SpotLight::Bounds`, with `4 pi I` for its power); `theta_e` is widened by [`SPOT_SLACK`].
    fn bounds(&self, _: &Geometry) -> Option<LightBounds> {
        let phi = 4.0 * PI * bounds::scalar_power(self.intensity);
        let axis = self.spot.frame.z_axis.normalize_or_zero();
        let theta_e = (self.spot.cutoff - self.spot.beam).max(0.0) + SPOT_SLACK;
        Some(bounds::at_point(self.position, phi, axis, self.spot.beam.cos(), theta_e.min(PI).cos()))
    }
}

/// Angle added to a spot light's `theta_e`, so that rounding in the importance's cosines (about
/// `sqrt(eps)` in angle near a zero-width ramp) never cuts a direction the spot still lights.
const SPOT_SLACK: f32 = 1e-3;

/// Reads a `<emitter type="spot">`: its position, intensity and profile.
pub(crate) fn build(p: &Props) -> Result<Arc<dyn Light>> {
    let intensity = p.color("intensity", Vec3::ONE, |c| c >= 0.0, "at least 0")?;
    let cutoff = p.float_in("cutoff_angle", 20.0, |a| a > 0.0 && a <= 180.0, "in (0, 180] degrees")?;
    let beam = p.float_in("beam_width", cutoff * 0.75, |b| b >= 0.0 && b <= cutoff, "in [0, cutoff_angle] degrees")?;
    if let Some(n) = p.child("texture") {
        return Err(p.ctx.attr_err(n, "name", "a spot light's projected `texture` is not supported"));
    }
    let (m, _) = p.transform("to_world")?.unwrap_or((DMat4::IDENTITY, p.node));
    let position = m.transform_point3(DVec3::ZERO).as_vec3();
    let z = m.transform_vector3(DVec3::Z).normalize();
    let x = m.transform_vector3(DVec3::X);
    let x = (x - z * x.dot(z)).normalize();
    if !(z.is_finite() && x.is_finite()) {
        return Err(p.ctx.err(p.node, "the spot light's `to_world` is singular"));
    }
    let frame = Mat3::from_cols(x.as_vec3(), z.cross(x).as_vec3(), z.as_vec3());
    p.finish(&["intensity", "cutoff_angle", "beam_width", "to_world"])?;
    let spot = Spot { frame, cutoff: cutoff.to_radians(), beam: beam.to_radians() };
    Ok(Arc::new(SpotLight { position, intensity, spot }))
}

#[cfg(test)]
mod tests {
    use super::Spot;
    use glam::{Mat3, Vec3};

    #[test]
    fn falloff_is_full_in_the_beam_linear_in_angle_and_zero_beyond_the_cutoff() {
        let s = Spot { frame: Mat3::IDENTITY, cutoff: 20f32.to_radians(), beam: 15f32.to_radians() };
        let at = |deg: f32| s.falloff(Vec3::new(deg.to_radians().sin(), 0.0, deg.to_radians().cos()));
        assert_eq!((at(0.0), at(14.0), at(21.0)), (1.0, 1.0, 0.0));
        assert!((at(17.5) - 0.5).abs() < 1e-4, "{}", at(17.5));
        // Without a ramp the weighted solid angle is the cone's.
        let hard = Spot { beam: 20f32.to_radians(), ..s };
        let cone = 2.0 * std::f32::consts::PI * (1.0 - 20f32.to_radians().cos());
        assert!((hard.weighted_solid_angle() - cone).abs() < 1e-5 * cone);
        assert!(s.weighted_solid_angle() < cone && s.weighted_solid_angle() > 0.5 * cone);
    }
}
