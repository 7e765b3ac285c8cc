//! The pinhole camera with Mitsuba 3's `perspective` conventions, with its film's filter and its sampler.

use crate::geometry::Ray;
use crate::sampler::SamplerKind;
use crate::scene::desc::{CameraDesc, FilterDesc, FovAxis};
use glam::{Affine3A, Vec2, Vec3};

/// A pinhole camera. Local frame: looks along +z, +y up, +x to the image's left (Mitsuba's `lookat`).
#[derive(Clone, Debug)]
pub struct Camera {
    to_world: Affine3A,
    tan_half: Vec2,
    near: f32,
    far: f32,
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// The pixel filter (Mitsuba's `rfilter` of the film).
    pub filter: FilterDesc,
    /// Samples per pixel (the sensor's `<sampler>`).
    pub spp: u32,
    /// Sampler seed.
    pub seed: u64,
    /// How a pixel's samples are placed.
    pub sampler: SamplerKind,
}

/// Horizontal field of view in degrees from Mitsuba's `fov` and `fov_axis` (Mitsuba 3, `parse_fov`).
pub fn horizontal_fov(fov: f32, axis: FovAxis, width: u32, height: u32) -> f32 {
    let (w, h) = (width as f32, height as f32);
    let t = (0.5 * fov.to_radians()).tan();
    let tx = match axis {
        FovAxis::X => t,
        FovAxis::Y => t * w / h,
        FovAxis::Smaller if w > h => t * w / h,
        FovAxis::Smaller => t,
        FovAxis::Larger if w > h => t,
        FovAxis::Larger => t * w / h,
        FovAxis::Diagonal => t * w / (w * w + h * h).sqrt(),
    };
    2.0 * tx.atan().to_degrees()
}

impl Camera {
    /// The camera a scene describes.
    pub fn new(d: &CameraDesc) -> Self {
        let fov_x = horizontal_fov(d.fov, d.fov_axis, d.width, d.height);
        let tx = (0.5 * fov_x.to_radians()).tan();
        let ty = tx * d.height as f32 / d.width as f32;
        Self {
            to_world: d.to_world,
            tan_half: Vec2::new(tx, ty),
            near: d.near_clip,
            far: d.far_clip,
            width: d.width,
            height: d.height,
            filter: d.filter,
            spp: d.spp,
            seed: d.seed,
            sampler: d.sampler,
        }
    }

    /// The primary ray through film position `film` (pixels, origin at the top-left corner) and the
    /// largest ray parameter (the far clip plane).
    pub fn ray(&self, film: Vec2) -> (Ray, f32) {
        let ndc = film / Vec2::new(self.width as f32, self.height as f32);
        let local = Vec3::new((1.0 - 2.0 * ndc.x) * self.tan_half.x, (1.0 - 2.0 * ndc.y) * self.tan_half.y, 1.0);
        let dir = self.to_world.transform_vector3(local).normalize();
        let o = self.to_world.transform_point3(Vec3::ZERO);
        // Clip planes are perpendicular to the view axis, so the distances along `dir` scale by 1 / cos.
        let inv_cos = local.length();
        let t_near = self.near * inv_cos;
        (Ray::new(o + t_near * dir, dir), (self.far - self.near) * inv_cos)
    }
}
