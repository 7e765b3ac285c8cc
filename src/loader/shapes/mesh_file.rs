//! `obj`, `ply` and `serialized`: triangle meshes read from files (Mitsuba 3's `filename`, `face_normals`
//! false, `flip_tex_coords` (true for OBJ, false for PLY, absent for serialized), `shape_index` 0), placed
//! by `to_world`.

use super::{Placed, Placement};
use crate::geometry::{Shape, TriangleMesh, UvMap};
use crate::loader::mesh::{flip, transform_mesh, vertex_normals};
use crate::loader::obj::read_obj;
use crate::loader::ply::read_ply;
use crate::loader::serialized::read_serialized;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{DMat4, Vec3};

/// Reads a `<shape type="obj">`, `"ply"` or `"serialized"`.
pub(crate) fn build(p: &Props, pl: &Placement) -> Result<Placed> {
    let mesh = mesh_file(p, &pl.m, pl.flip_normals)?;
    let params = if p.ty == "serialized" { SERIALIZED_PARAMS } else { MESH_FILE_PARAMS };
    // `flip_normals` swaps vertices 1 and 2 of every triangle here (Mitsuba negates the normals instead).
    let uv = if pl.flip_normals { UvMap::Swapped } else { UvMap::Primitive };
    Ok(Placed { shape: Shape::Mesh(mesh), inside_out: false, uv, params })
}

/// Parameters of `obj` and `ply`.
const MESH_FILE_PARAMS: &[&str] = &["filename", "face_normals", "flip_normals", "flip_tex_coords", "to_world"];

/// Parameters of `serialized`.
const SERIALIZED_PARAMS: &[&str] = &["filename", "face_normals", "flip_normals", "shape_index", "to_world"];

/// `obj`, `ply` and `serialized` (Mitsuba 3: `filename`, `face_normals` false, `flip_tex_coords` true for
/// `obj.cpp` and false for `ply.cpp`, `shape_index` 0): the mesh in world space, with vertex normals
/// computed where the file has none.
fn mesh_file(p: &Props, m: &DMat4, flip_normals: bool) -> Result<TriangleMesh> {
    let ctx = p.ctx;
    let Some((file, fnode)) = p.string("filename")? else {
        return Err(ctx.err(p.node, format!("a {} shape needs <string name=\"filename\">", p.ty)));
    };
    let face_normals = p.bool_or("face_normals", false)?;
    let path = ctx.resolve(&file);
    let read = match p.ty.as_str() {
        "obj" => read_obj(&path, p.bool_or("flip_tex_coords", true)?),
        "ply" => read_ply(&path, p.bool_or("flip_tex_coords", false)?),
        _ => {
            let index = p.int_in("shape_index", 0, 0, u32::MAX as i64)? as u32;
            read_serialized(&path, index)
        }
    };
    let mut mesh = read.map_err(|msg| ctx.attr_err(fnode, "value", msg))?;
    if face_normals {
        mesh.normals = None;
    }
    transform_mesh(&mut mesh, m);
    if !mesh.positions.iter().all(|p| p.is_finite()) {
        let msg = format!("mesh \"{file}\" has vertices that are not finite after `to_world`");
        return Err(ctx.attr_err(fnode, "value", msg));
    }
    if mesh.uvs.iter().flatten().any(|t| !t.is_finite()) {
        let msg = format!("mesh \"{file}\" has texture coordinates that are not finite");
        return Err(ctx.attr_err(fnode, "value", msg));
    }
    if let Some(n) = &mesh.normals {
        if n.iter().any(|n| *n == Vec3::ZERO || !n.is_finite()) {
            return Err(ctx.attr_err(fnode, "value", format!("mesh \"{file}\" has a zero or invalid vertex normal")));
        }
    }
    if !face_normals && mesh.normals.is_none() {
        mesh.normals = Some(vertex_normals(&mesh.positions, &mesh.indices));
    }
    if flip_normals {
        flip(&mut mesh);
    }
    Ok(mesh)
}
