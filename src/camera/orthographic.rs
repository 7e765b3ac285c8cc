//! `orthographic`: Mitsuba 3's parallel projection. The sensor is the square `[-1, 1]` in x (and
//! `[-1/aspect, 1/aspect]` in y) of the local z = `near_clip` plane, placed by `to_world`, which may scale
//! it; every ray runs along the local +z axis.

use super::{Projection, SensorInput, View};
use crate::geometry::Ray;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// Parallel rays from a rectangle.
#[derive(Debug)]
pub struct Orthographic;

impl Projection for Orthographic {
    fn ray(&self, view: &View, ndc: Vec2, _lens: Vec2) -> (Ray, f32) {
        let local = Vec3::new(1.0 - 2.0 * ndc.x, (1.0 - 2.0 * ndc.y) / view.aspect, view.near);
        let o = view.to_world.transform_point3(local);
        let d = view.to_world.transform_vector3(Vec3::Z).normalize();
        (Ray::new(o, d), view.far - view.near)
    }
}

pub(super) fn build(p: &Props, input: &SensorInput) -> Result<Arc<dyn Projection>> {
    let (m, node) = input.to_world;
    if glam::DMat3::from_mat4(m).determinant().abs() < 1e-12 {
        return Err(p.ctx.err(node, "the orthographic sensor's `to_world` is singular"));
    }
    Ok(Arc::new(Orthographic))
}
