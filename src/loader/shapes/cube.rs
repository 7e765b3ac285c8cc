//! `cube`: Mitsuba 3's cube `[-1, 1]^3` with outward faces, placed by `to_world`.

use super::{Placed, Placement};
use crate::geometry::{Shape, UvMap};
use crate::loader::mesh::{cube, flip, transform_mesh};
use crate::plugin::Props;
use crate::plugin::Result;

/// Reads a `<shape type="cube">`.
pub(crate) fn build(_: &Props, pl: &Placement) -> Result<Placed> {
    let mut mesh = cube();
    transform_mesh(&mut mesh, &pl.m);
    if pl.flip_normals {
        flip(&mut mesh);
    }
    Ok(Placed {
        shape: Shape::Mesh(mesh),
        inside_out: false,
        uv: UvMap::Primitive,
        params: &["to_world", "flip_normals"],
    })
}
