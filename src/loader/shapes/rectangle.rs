//! `rectangle`: Mitsuba 3's square `[-1, 1]^2` in the `z = 0` plane, facing +z, placed by `to_world`.

use super::{Placed, Placement};
use crate::geometry::{Quad, Shape, UvMap};
use crate::plugin::Props;
use crate::plugin::Result;
use glam::DVec3;

/// Reads a `<shape type="rectangle">`.
pub(crate) fn build(_: &Props, pl: &Placement) -> Result<Placed> {
    let o = pl.m.transform_point3(DVec3::new(-1.0, -1.0, 0.0));
    let eu = pl.m.transform_point3(DVec3::new(1.0, -1.0, 0.0)) - o;
    let ev = pl.m.transform_point3(DVec3::new(-1.0, 1.0, 0.0)) - o;
    // Mitsuba's normal is the inverse transpose of +z: a mirroring to_world swaps the edges.
    let swap = (pl.det < 0.0) != pl.flip_normals;
    let (eu, ev) = if swap { (ev, eu) } else { (eu, ev) };
    let q = Quad { origin: o.as_vec3(), edge_u: eu.as_vec3(), edge_v: ev.as_vec3() };
    // Mitsuba's uv is ((x + 1) / 2, (y + 1) / 2) of the object-space point: the edge coordinates, swapped back.
    let uv = if swap { UvMap::Swapped } else { UvMap::Primitive };
    Ok(Placed { shape: Shape::Quad(q), inside_out: false, uv, params: &["to_world", "flip_normals"] })
}
