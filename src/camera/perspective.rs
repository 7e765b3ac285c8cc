//! `perspective`: Mitsuba 3's pinhole camera (`fov` and `fov_axis` or `focal_length`, `near_clip`,
//! `far_clip`, `principal_point_offset_x/y`; `focus_distance` is read and has no effect on a pinhole).

use super::{parse_fov, require_rigid, Projection, SensorInput, View};
use crate::geometry::Ray;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// A pinhole at the camera's origin.
#[derive(Debug)]
pub struct Perspective {
    /// Tangents of the half field of view, horizontally and vertically.
    tan_half: Vec2,
    /// Shift of the image centre, as a fraction of the film (Mitsuba's principal point offset).
    principal_point: Vec2,
}

impl Perspective {
    /// A pinhole with horizontal field of view `fov_x` degrees on a film of `aspect` (width over height).
    pub fn new(fov_x: f32, aspect: f32, principal_point: Vec2) -> Self {
        let tx = (0.5 * fov_x.to_radians()).tan();
        Self { tan_half: Vec2::new(tx, tx / aspect), principal_point }
    }
}

impl Projection for Perspective {
    fn ray(&self, view: &View, ndc: Vec2, _lens: Vec2) -> (Ray, f32) {
        let ndc = ndc + self.principal_point;
        let local = Vec3::new((1.0 - 2.0 * ndc.x) * self.tan_half.x, (1.0 - 2.0 * ndc.y) * self.tan_half.y, 1.0);
        let dir = view.to_world.transform_vector3(local).normalize();
        let o = view.to_world.transform_point3(Vec3::ZERO);
        // Clip planes are perpendicular to the view axis, so the distances along `dir` scale by 1 / cos.
        let inv_cos = local.length();
        let t_near = view.near * inv_cos;
        (Ray::new(o + t_near * dir, dir), (view.far - view.near) * inv_cos)
    }
}

pub(super) fn build(p: &Props, input: &SensorInput) -> Result<Arc<dyn Projection>> {
    require_rigid(p, input)?;
    let fov_x = parse_fov(p, input.aspect)?;
    // Mitsuba 3 perspective.cpp: the principal point offsets default to 0; `focus_distance` belongs to
    // every projective camera and only a thin lens uses it.
    let x = p.float_in("principal_point_offset_x", 0.0, f32::is_finite, "finite")?;
    let y = p.float_in("principal_point_offset_y", 0.0, f32::is_finite, "finite")?;
    p.float_in("focus_distance", 0.0, |v| v >= 0.0, "at least 0")?;
    Ok(Arc::new(Perspective::new(fov_x, input.aspect, Vec2::new(x, y))))
}

/// Parameters of `perspective` besides the shared ones.
pub(super) const PARAMS: &[&str] =
    &["fov", "fov_axis", "focal_length", "principal_point_offset_x", "principal_point_offset_y", "focus_distance"];
