//! `cylinder`: Mitsuba 3's open tube from `p0` (default the origin) to `p1` (default +z) of `radius`
//! (default 1), placed by `to_world`; tessellated here (see `mesh::cylinder_tessellation`).

use super::{Placed, Placement};
use crate::geometry::{ObjectMap, Shape, UvMap};
use crate::loader::mesh::{cylinder, cylinder_tessellation, flip, transform_mesh};
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{DMat4, DVec3, Vec3};

/// Reads a `<shape type="cylinder">`.
pub(crate) fn build(p: &Props, pl: &Placement) -> Result<Placed> {
    let p0 = p.point("p0")?.map_or(Vec3::ZERO, |(v, _)| v).as_dvec3();
    let p1 = p.point("p1")?.map_or(Vec3::Z, |(v, _)| v).as_dvec3();
    let radius = p.float_in("radius", 1.0, |r| r > 0.0, "positive")? as f64;
    let radius_local = radius;
    let axis = p1 - p0;
    if !(axis.length() > 0.0) {
        return Err(p.ctx.err(p.node, "the cylinder's `p0` and `p1` coincide"));
    }
    let z = axis.normalize();
    let x = z.any_orthonormal_vector();
    let frame =
        DMat4::from_cols((x * radius).extend(0.0), (z.cross(x) * radius).extend(0.0), axis.extend(0.0), p0.extend(1.0));
    let world = pl.m * frame;
    let length = world.transform_vector3(DVec3::Z).length();
    let radius = world.transform_vector3(DVec3::X).length().min(world.transform_vector3(DVec3::Y).length());
    let (segments, rings) = cylinder_tessellation(length, radius);
    let mut mesh = cylinder(segments, rings);
    transform_mesh(&mut mesh, &world);
    if pl.det < 0.0 {
        // A mirror reverses the winding; the tube stays facing outwards, as its normals do.
        mesh.indices.iter_mut().for_each(|t| t.swap(1, 2));
    }
    if pl.flip_normals {
        flip(&mut mesh);
    }
    Ok(Placed {
        shape: Shape::Mesh(mesh),
        inside_out: false,
        uv: UvMap::Cylinder(ObjectMap::new(&(pl.m * mitsuba_frame(p0, axis, radius_local)))),
        params: &["p0", "p1", "radius", "to_world", "flip_normals"],
    })
}

/// Mitsuba 3's object space of the cylinder (`src/shapes/cylinder.cpp`): `translate(p0) *
/// to_frame(Frame3f(axis / |axis|)) * scale(r, r, |axis|)`, the frame's tangents being
/// `coordinate_system` of the axis (Duff et al. 2017, with Dr.Jit's sign: +1 at zero). The tessellation
/// has a frame of its own; only the texture coordinates need Mitsuba's.
fn mitsuba_frame(p0: DVec3, axis: DVec3, radius: f64) -> DMat4 {
    let length = axis.length();
    let n = axis / length;
    let sign = if n.z >= 0.0 { 1.0 } else { -1.0 };
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    let s = DVec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    let t = DVec3::new(b, sign + n.y * n.y * a, -n.y);
    DMat4::from_cols((s * radius).extend(0.0), (t * radius).extend(0.0), axis.extend(0.0), p0.extend(1.0))
}
