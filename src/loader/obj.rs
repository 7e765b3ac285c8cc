//! Wavefront OBJ files through `tobj`, after a scan that names the line of any bad index or number.

use crate::geometry::TriangleMesh;
use crate::plugin::values::parse_f32;
use glam::{Vec2, Vec3};
use std::path::Path;

/// Reads an OBJ file in object space: triangulated, one index per vertex (a vertex for each distinct
/// position, texture coordinate and normal triple, as Mitsuba 3's `obj.cpp` keys them), normals as stored
/// (if any), texture coordinates with `v` replaced by `1 - v` when `flip_tex_coords` (Mitsuba's default).
pub(crate) fn read_obj(path: &Path, flip_tex_coords: bool) -> Result<TriangleMesh, String> {
    let name = path.display();
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read mesh file \"{name}\": {e}"))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        format!("mesh file \"{name}\" is not a text OBJ file (invalid UTF-8 at byte {})", e.utf8_error().valid_up_to())
    })?;
    scan(&text).map_err(|(line, m)| format!("{name}:{line}: {m}"))?;
    let opts = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    let (models, _) = tobj::load_obj_buf(&mut text.as_bytes(), &opts, |_| Err(tobj::LoadError::OpenFileFailed))
        .map_err(|e| format!("mesh file \"{name}\": {e}"))?;
    let mut mesh = TriangleMesh::default();
    let (mut normals, mut uvs) = (Vec::new(), Vec::new());
    let (mut with_normals, mut with_uvs) = (0, 0);
    for m in &models {
        let m = &m.mesh;
        let base = mesh.positions.len() as u32;
        mesh.positions.extend(m.positions.chunks_exact(3).map(|c| Vec3::new(c[0], c[1], c[2])));
        mesh.indices.extend(m.indices.chunks_exact(3).map(|c| [base + c[0], base + c[1], base + c[2]]));
        if !m.normals.is_empty() {
            with_normals += 1;
            normals.extend(m.normals.chunks_exact(3).map(|c| Vec3::new(c[0], c[1], c[2])));
        }
        if !m.texcoords.is_empty() {
            with_uvs += 1;
            let v = |v: f32| if flip_tex_coords { 1.0 - v } else { v };
            uvs.extend(m.texcoords.chunks_exact(2).map(|c| Vec2::new(c[0], v(c[1]))));
        }
    }
    if mesh.indices.is_empty() {
        return Err(format!("mesh file \"{name}\" has no faces"));
    }
    if with_normals > 0 {
        if with_normals != models.len() || normals.len() != mesh.positions.len() {
            return Err(format!("mesh file \"{name}\" gives normals for some face vertices but not for others"));
        }
        mesh.normals = Some(normals);
    }
    if with_uvs > 0 {
        if with_uvs != models.len() || uvs.len() != mesh.positions.len() {
            return Err(format!(
                "mesh file \"{name}\" gives texture coordinates for some face vertices but not for others"
            ));
        }
        mesh.uvs = Some(uvs);
    }
    Ok(mesh)
}

/// Checks numbers and face indices line by line (indices must refer to elements defined before them).
fn scan(text: &str) -> Result<(), (usize, String)> {
    let (mut nv, mut nvt, mut nvn) = (0i64, 0i64, 0i64);
    for (i, line) in text.lines().enumerate() {
        let err = |m: String| (i + 1, m);
        let mut tok = line.split_whitespace();
        match tok.next() {
            Some(kind @ ("v" | "vn")) => {
                let nums: Vec<&str> = tok.collect();
                if nums.len() < 3 {
                    return Err(err(format!("`{kind}` needs three numbers, found {}", nums.len())));
                }
                for s in &nums[..3] {
                    parse_f32(s).map_err(err)?;
                }
                if kind == "v" {
                    nv += 1;
                } else {
                    nvn += 1;
                }
            }
            Some("vt") => {
                // Mitsuba 3 reads two numbers (u, v); a third (w) is ignored.
                let nums: Vec<&str> = tok.collect();
                if nums.len() < 2 {
                    return Err(err(format!("`vt` needs two numbers, found {}", nums.len())));
                }
                for s in &nums[..2] {
                    parse_f32(s).map_err(err)?;
                }
                nvt += 1;
            }
            Some("f") => {
                let corners: Vec<&str> = tok.collect();
                if corners.len() < 3 {
                    return Err(err(format!("a face needs at least three vertices, found {}", corners.len())));
                }
                for c in corners {
                    let parts: Vec<&str> = c.split('/').collect();
                    if parts.len() > 3 || parts[0].is_empty() {
                        return Err(err(format!(
                            "expected a face vertex \"v\", \"v/vt\", \"v//vn\" or \"v/vt/vn\", found \"{c}\""
                        )));
                    }
                    for (part, (what, count)) in
                        parts.iter().zip([("vertex", nv), ("texture coordinate", nvt), ("normal", nvn)])
                    {
                        if part.is_empty() {
                            continue;
                        }
                        let k: i64 = part.parse().map_err(|_| err(format!("expected an index, found \"{part}\"")))?;
                        let ok = (k > 0 && k <= count) || (k < 0 && k >= -count);
                        if !ok {
                            return Err(err(format!(
                                "face refers to {what} {k}, but only {count} are defined before this line"
                            )));
                        }
                    }
                }
            }
            _ => {}
        }
    }
    Ok(())
}
