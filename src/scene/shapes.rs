//! Shape plugins: rectangle, cube, disk, cylinder, sphere and the mesh files (obj, ply, serialized), each
//! with its optional BSDF and area emitter (`shapegroup` and `instance` are in `instance.rs`).

use super::desc::{AreaEmitterDesc, ShapeDesc};
use super::error::Result;
use super::loader::Builder;
use super::mesh::{cube, cylinder, disk, flip, transform_mesh, vertex_normals};
use super::obj::read_obj;
use super::ply::read_ply;
use super::props::{Obj, Props};
use super::serialized::read_serialized;
use crate::geometry::{Quad, Shape, Sphere};
use glam::{DMat3, DMat4, DVec3, Vec3};

/// Builds the `<shape>` element `obj` in world space.
pub(crate) fn build_shape<'a, 'i>(b: &mut Builder<'_, 'a, 'i>, obj: Obj<'a, 'i>) -> Result<ShapeDesc> {
    let ctx = b.ctx;
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let (m, m_node) = p.transform("to_world")?.unwrap_or((DMat4::IDENTITY, obj.node));
    let det = DMat3::from_mat4(m).determinant();
    if det == 0.0 {
        return Err(ctx.err(m_node, "`to_world` is singular (it flattens the shape); expected an invertible transform"));
    }
    let flip_normals = p.bool_or("flip_normals", false)?;
    let mut sphere_flip = false;
    let (shape, accepted): (Shape, &[&str]) = match p.ty.as_str() {
        "rectangle" => {
            let o = m.transform_point3(DVec3::new(-1.0, -1.0, 0.0));
            let eu = m.transform_point3(DVec3::new(1.0, -1.0, 0.0)) - o;
            let ev = m.transform_point3(DVec3::new(-1.0, 1.0, 0.0)) - o;
            // Mitsuba's normal is the inverse transpose of +z: a mirroring to_world swaps the edges.
            let (eu, ev) = if (det < 0.0) != flip_normals { (ev, eu) } else { (eu, ev) };
            let q = Quad { origin: o.as_vec3(), edge_u: eu.as_vec3(), edge_v: ev.as_vec3() };
            (Shape::Quad(q), &["to_world", "flip_normals"])
        }
        "cube" => {
            let mut mesh = cube();
            transform_mesh(&mut mesh, &m);
            if flip_normals {
                flip(&mut mesh);
            }
            (Shape::Mesh(mesh), &["to_world", "flip_normals"])
        }
        "disk" => {
            let mut mesh = disk();
            transform_mesh(&mut mesh, &m);
            if (det < 0.0) != flip_normals {
                flip(&mut mesh);
            }
            (Shape::Mesh(mesh), &["to_world", "flip_normals"])
        }
        "cylinder" => {
            // Mitsuba 3 cylinder.cpp: p0 (0, 0, 0), p1 (0, 0, 1), radius 1; an open tube, tessellated here.
            let p0 = p.point("p0")?.map_or(Vec3::ZERO, |(v, _)| v).as_dvec3();
            let p1 = p.point("p1")?.map_or(Vec3::Z, |(v, _)| v).as_dvec3();
            let radius = p.float_in("radius", 1.0, |r| r > 0.0, "positive")? as f64;
            let axis = p1 - p0;
            if !(axis.length() > 0.0) {
                return Err(ctx.err(obj.node, "the cylinder's `p0` and `p1` coincide"));
            }
            let z = axis.normalize();
            let x = z.any_orthonormal_vector();
            let frame = DMat4::from_cols(
                (x * radius).extend(0.0),
                (z.cross(x) * radius).extend(0.0),
                axis.extend(0.0),
                p0.extend(1.0),
            );
            let mut mesh = cylinder();
            transform_mesh(&mut mesh, &(m * frame));
            if det < 0.0 {
                // A mirror reverses the winding; the tube stays facing outwards, as its normals do.
                mesh.indices.iter_mut().for_each(|t| t.swap(1, 2));
            }
            if flip_normals {
                flip(&mut mesh);
            }
            (Shape::Mesh(mesh), &["p0", "p1", "radius", "to_world", "flip_normals"])
        }
        "sphere" => {
            // Mitsuba 3 sphere.cpp: to_world * translate(center) * scale(radius), center 0 and radius 1 by default.
            let center = p.point("center")?.map_or(Vec3::ZERO, |(c, _)| c);
            let radius = p.float_in("radius", 1.0, |r| r > 0.0, "positive")?;
            let full = m * DMat4::from_translation(center.as_dvec3()) * DMat4::from_scale(DVec3::splat(radius as f64));
            let l = DMat3::from_mat4(full);
            let r = l.x_axis.length();
            let uniform = [l.y_axis.length(), l.z_axis.length()].iter().all(|s| (s - r).abs() <= 1e-4 * r)
                && [l.x_axis.dot(l.y_axis), l.y_axis.dot(l.z_axis), l.z_axis.dot(l.x_axis)]
                    .iter()
                    .all(|d| d.abs() <= 1e-4 * r * r);
            if !uniform {
                return Err(ctx.err(m_node, "a sphere's `to_world` may only rotate, scale uniformly and translate; found a non-uniform scale or shear"));
            }
            // A mirroring to_world turns the sphere inside out, as in Mitsuba's update().
            sphere_flip = flip_normals != (det < 0.0);
            let s = Sphere { center: full.transform_point3(DVec3::ZERO).as_vec3(), radius: r as f32 };
            (Shape::Sphere(s), &["center", "radius", "to_world", "flip_normals"])
        }
        "obj" | "ply" | "serialized" => (Shape::Mesh(mesh_file(&p, &m, flip_normals)?), MESH_FILE_PARAMS),
        other => {
            return Err(ctx.attr_err(
                obj.node,
                "type",
                format!(
                "unsupported shape type \"{other}\"; expected rectangle, cube, disk, cylinder, sphere, obj, ply, serialized, shapegroup or instance"
            ),
            ))
        }
    };
    let bsdf = match p.object("bsdf")? {
        Some(o) => b.bsdf_index(o)?,
        None => b.default_bsdf(),
    };
    let emitter = match p.object("emitter")? {
        None => None,
        Some(e) => Some(area_emitter(&p, e, &shape)?),
    };
    p.finish(accepted)?;
    Ok(ShapeDesc { shape, bsdf, emitter, flip_normals: sphere_flip, loc: ctx.loc(obj.at) })
}

/// Parameters of the mesh-file shapes (`shape_index` only for `serialized`).
const MESH_FILE_PARAMS: &[&str] =
    &["filename", "face_normals", "flip_normals", "flip_tex_coords", "shape_index", "to_world"];

/// `obj`, `ply` and `serialized` (Mitsuba 3: `filename`, `face_normals` false, `flip_tex_coords` true,
/// `shape_index` 0): the mesh in world space, with vertex normals computed where the file has none.
fn mesh_file(p: &Props, m: &DMat4, flip_normals: bool) -> Result<crate::geometry::TriangleMesh> {
    let ctx = p.ctx;
    let Some((file, fnode)) = p.string("filename")? else {
        return Err(ctx.err(p.node, format!("a {} shape needs <string name=\"filename\">", p.ty)));
    };
    let face_normals = p.bool_or("face_normals", false)?;
    // Texture coordinates are not used yet, so their orientation does not matter.
    let _ = p.bool_or("flip_tex_coords", true)?;
    let path = ctx.resolve(&file);
    let read = match p.ty.as_str() {
        "obj" => read_obj(&path),
        "ply" => read_ply(&path),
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

/// An `<emitter type="area">` nested in a shape. Besides Mitsuba's `radiance`, caustic accepts `flux`, the
/// total emitted power in watts (the report works in flux), turned into the radiance `flux / (pi A)` of a
/// one-sided Lambertian emitter of area `A`; Mitsuba 3 does not know this parameter.
fn area_emitter<'a, 'i>(
    shape: &Props<'_, 'a, 'i>,
    e: Obj<'a, 'i>,
    geometry: &crate::geometry::Shape,
) -> Result<AreaEmitterDesc> {
    let ctx = shape.ctx;
    let _guard = ctx.enter(e.node, e.at)?;
    let p = Props::new(ctx, e.node)?;
    if p.ty != "area" {
        return Err(ctx.err(e.at, format!("a shape can only carry an \"area\" emitter, found \"{}\"", p.ty)));
    }
    let radiance = match p.child("flux") {
        Some(node) => {
            if p.child("radiance").is_some() {
                return Err(ctx.err(node, "give the area emitter either `radiance` or `flux`, not both"));
            }
            let flux = p.color("flux", Vec3::ZERO, |c| c >= 0.0, "at least 0")?;
            let area = crate::light::AreaSampler::new(geometry).area();
            if !(area > 0.0 && area.is_finite()) {
                return Err(ctx.err(node, "`flux` needs a shape of non-zero, finite area"));
            }
            flux / (std::f32::consts::PI * area)
        }
        // Mitsuba 3 area.cpp: radiance defaults to 1.
        None => p.color("radiance", Vec3::ONE, |c| c >= 0.0, "at least 0")?,
    };
    p.finish(&["radiance", "flux"])?;
    Ok(AreaEmitterDesc { radiance })
}
