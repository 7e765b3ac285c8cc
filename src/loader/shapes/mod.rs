//! Shape plugins, one file each: `rectangle`, `cube`, `disk`, `cylinder`, `sphere` and the mesh files
//! (`obj`, `ply`, `serialized`), each with its optional BSDF and area emitter. A plugin reads its own
//! parameters and places its shape in world space; this module reads what every shape has.

mod cube;
mod cylinder;
mod disk;
mod mesh_file;
mod rectangle;
mod sphere;

use crate::geometry::{Shape, UvMap};
use crate::light::AreaEmitterDesc;
use crate::loader::builder::Builder;
use crate::plugin::Result;
use crate::plugin::{Obj, Props};
use crate::scene::desc::ShapeDesc;
use glam::{DMat3, DMat4};
use roxmltree::Node;

/// Where every shape goes: its `to_world` (and the element that gave it), the transform's determinant
/// (negative for a mirror) and `flip_normals`.
pub(crate) struct Placement<'a, 'i> {
    /// The shape's `to_world`.
    pub m: DMat4,
    /// The element of `to_world` (the shape itself when it has none), for errors.
    pub m_node: Node<'a, 'i>,
    /// Determinant of `m`'s linear part; never 0.
    pub det: f64,
    /// Mitsuba's `flip_normals`.
    pub flip_normals: bool,
}

/// A shape read by its plugin.
pub(crate) struct Placed {
    /// The shape in world space.
    pub shape: Shape,
    /// For a sphere: its normals point inwards.
    pub inside_out: bool,
    /// How its texture coordinates are found.
    pub uv: UvMap,
    /// The parameters the plugin reads.
    pub params: &'static [&'static str],
}

/// Reads one `<shape>` of a plugin.
pub(crate) type BuildFn = fn(&Props, &Placement) -> Result<Placed>;

/// The shape plugins, by Mitsuba name (`shapegroup` and `instance` are read by the loader).
pub(crate) const PLUGINS: &[(&str, BuildFn)] = &[
    ("rectangle", rectangle::build),
    ("cube", cube::build),
    ("disk", disk::build),
    ("cylinder", cylinder::build),
    ("sphere", sphere::build),
    ("obj", mesh_file::build),
    ("ply", mesh_file::build),
    ("serialized", mesh_file::build),
];

/// Builds the `<shape>` element `obj` in world space.
pub(crate) fn build_shape<'a, 'i>(b: &mut Builder<'_, 'a, 'i>, obj: Obj<'a, 'i>) -> Result<ShapeDesc> {
    let ctx = b.ctx;
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let build = p.plugin(PLUGINS, |ty, names| {
        format!("unsupported shape type \"{ty}\"; expected {names}, shapegroup or instance")
    })?;
    let (m, m_node) = p.transform("to_world")?.unwrap_or((DMat4::IDENTITY, obj.node));
    let det = DMat3::from_mat4(m).determinant();
    if det == 0.0 {
        return Err(ctx.err(m_node, "`to_world` is singular (it flattens the shape); expected an invertible transform"));
    }
    let flip_normals = p.bool_or("flip_normals", false)?;
    let Placed { shape, inside_out, uv, params: accepted } = build(&p, &Placement { m, m_node, det, flip_normals })?;
    let emitter_obj = p.object("emitter")?;
    let bsdf = match p.object("bsdf")? {
        Some(o) => b.bsdf_index(o)?,
        None => b.default_bsdf(emitter_obj.is_some()),
    };
    let emitter = match emitter_obj {
        None => None,
        Some(e) => {
            // Mitsuba 3 endpoint.cpp: an emitter "can only be attached to a single shape".
            if !b.area_emitters_used.insert(crate::plugin::xml::key(e.node)) {
                return Err(
                    ctx.err(e.at, "this area emitter is already attached to another shape; give each shape its own")
                );
            }
            Some(area_emitter(&p, e, &shape)?)
        }
    };
    p.finish(accepted)?;
    Ok(ShapeDesc { shape, bsdf, emitter, flip_normals: inside_out, uv, loc: ctx.loc(obj.at) })
}

/// An `<emitter type="area">` nested in a shape (read by `light::area`).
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
    crate::light::area::build(&p, geometry)
}
