//! `sphere`: Mitsuba 3's analytic sphere of `center` (default the origin) and `radius` (default 1), placed
//! by `to_world` (rotations, uniform scales and translations only).

use super::{Placed, Placement};
use crate::geometry::{ObjectMap, Shape, Sphere, UvMap};
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{DMat3, DMat4, DVec3, Vec3};

/// Reads a `<shape type="sphere">`.
pub(crate) fn build(p: &Props, pl: &Placement) -> Result<Placed> {
    // Mitsuba 3 sphere.cpp: to_world * translate(center) * scale(radius).
    let center = p.point("center")?.map_or(Vec3::ZERO, |(c, _)| c);
    let radius = p.float_in("radius", 1.0, |r| r > 0.0, "positive")?;
    let full = pl.m * DMat4::from_translation(center.as_dvec3()) * DMat4::from_scale(DVec3::splat(radius as f64));
    let l = DMat3::from_mat4(full);
    let r = l.x_axis.length();
    let uniform = [l.y_axis.length(), l.z_axis.length()].iter().all(|s| (s - r).abs() <= 1e-4 * r)
        && [l.x_axis.dot(l.y_axis), l.y_axis.dot(l.z_axis), l.z_axis.dot(l.x_axis)]
            .iter()
            .all(|d| d.abs() <= 1e-4 * r * r);
    if !uniform {
        return Err(p.ctx.err(
            pl.m_node,
            "a sphere's `to_world` may only rotate, scale uniformly and translate; found a non-uniform scale or shear",
        ));
    }
    // A mirroring to_world turns the sphere inside out, as in Mitsuba's update().
    let inside_out = pl.flip_normals != (pl.det < 0.0);
    let s = Sphere { center: full.transform_point3(DVec3::ZERO).as_vec3(), radius: r as f32 };
    // Mitsuba's uv comes from the direction in the object space of `full` (a mirror included).
    let uv = UvMap::Sphere(ObjectMap::new(&full));
    Ok(Placed { shape: Shape::Sphere(s), inside_out, uv, params: &["center", "radius", "to_world", "flip_normals"] })
}
