//! `thinlens`: Mitsuba 3's perspective camera with a thin lens at its circular aperture (`aperture_radius`,
//! `focus_distance`, and the field of view of `perspective`): depth of field.

use super::{parse_fov, require_rigid, Projection, SensorInput, View};
use crate::geometry::Ray;
use crate::plugin::Props;
use crate::plugin::Result;
use crate::sampling::square_to_disk;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// A thin lens of radius `aperture` focused at distance `focus` along the view axis.
#[derive(Debug)]
pub struct ThinLens {
    tan_half: Vec2,
    aperture: f32,
    focus: f32,
}

impl Projection for ThinLens {
    fn ray(&self, view: &View, ndc: Vec2, lens: Vec2) -> (Ray, f32) {
        // The pinhole direction through the film point meets the plane of focus at z = focus; every ray
        // from the aperture through that point is in focus there (thin-lens equation).
        let pinhole = Vec3::new((1.0 - 2.0 * ndc.x) * self.tan_half.x, (1.0 - 2.0 * ndc.y) * self.tan_half.y, 1.0);
        let focus = pinhole * self.focus;
        let a = self.aperture * square_to_disk(lens);
        let aperture = Vec3::new(a.x, a.y, 0.0);
        view.clipped(aperture, focus - aperture)
    }

    fn uses_lens(&self) -> bool {
        true
    }
}

pub(super) fn build(p: &Props, input: &SensorInput) -> Result<Arc<dyn Projection>> {
    require_rigid(p, input)?;
    let fov_x = parse_fov(p, input.aspect)?;
    let Some((aperture, _)) = p.float("aperture_radius")? else {
        return Err(p
            .ctx
            .err(p.node, "a thinlens sensor needs <float name=\"aperture_radius\"> (Mitsuba 3 has no default)"));
    };
    if !(aperture >= 0.0 && aperture.is_finite()) {
        let n = p.child("aperture_radius").unwrap_or(p.node);
        return Err(p.ctx.attr_err(n, "value", format!("`aperture_radius` must be at least 0, found {aperture}")));
    }
    // Mitsuba 3 thinlens.cpp: a zero aperture becomes the smallest positive one.
    let aperture = aperture.max(f32::EPSILON);
    let focus = p.float_in("focus_distance", 0.0, |v| v > 0.0 && v.is_finite(), "positive")?;
    if p.child("focus_distance").is_none() {
        return Err(p
            .ctx
            .err(p.node, "a thinlens sensor needs <float name=\"focus_distance\"> (the distance in focus)"));
    }
    let tx = (0.5 * fov_x.to_radians()).tan();
    Ok(Arc::new(ThinLens { tan_half: Vec2::new(tx, tx / input.aspect), aperture, focus }))
}

/// Parameters of `thinlens` besides the shared ones.
pub(super) const PARAMS: &[&str] = &["fov", "fov_axis", "focal_length", "aperture_radius", "focus_distance"];
