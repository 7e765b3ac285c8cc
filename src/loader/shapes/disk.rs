//! `disk`: Mitsuba 3's unit disk in the `z = 0` plane, facing +z, placed by `to_world` (a fan of triangles).

use super::{Placed, Placement};
use crate::geometry::{ObjectMap, Shape, UvMap};
use crate::loader::mesh::{disk, flip, transform_mesh};
use crate::plugin::Props;
use crate::plugin::Result;

/// Reads a `<shape type="disk">`.
pub(crate) fn build(_: &Props, pl: &Placement) -> Result<Placed> {
    let mut mesh = disk();
    transform_mesh(&mut mesh, &pl.m);
    if (pl.det < 0.0) != pl.flip_normals {
        flip(&mut mesh);
    }
    // Mitsuba's flip_normals scales z by -1, which leaves (x, y) and so the texture coordinates alone.
    let uv = UvMap::Disk(ObjectMap::new(&pl.m));
    Ok(Placed { shape: Shape::Mesh(mesh), inside_out: false, uv, params: &["to_world", "flip_normals"] })
}
