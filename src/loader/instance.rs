//! Shape plugins `shapegroup` and `instance` (Mitsuba 3's `shapegroup.cpp` and `instance.cpp`).
//!
//! A shape group holds shapes (with their BSDFs) that are not rendered by themselves; it takes no parameters.
//! An instance places one group with `to_world` (default: the identity). As Mitsuba 3 does, a group may not
//! hold another group or an instance, nor a shape carrying an emitter; an instance takes exactly one
//! shape group, by `<ref>` to a group declared in the scene (Mitsuba 3 fails on one written inside the
//! instance, so that is refused too).

use super::shapes::build_shape;
use crate::geometry::Instance;
use crate::loader::builder::Builder;
use crate::plugin::xml::{key, Ctx};
use crate::plugin::Result;
use crate::plugin::{Obj, Props};
use crate::scene::desc::{GroupDesc, InstanceDesc};
use glam::DMat4;
use roxmltree::Node;

/// The `type` of a `<shape>` element.
fn shape_type(ctx: &Ctx, node: Node) -> Result<Option<String>> {
    if node.has_tag_name("shape") {
        ctx.attr(node, "type")
    } else {
        Ok(None)
    }
}

/// The `<emitter>` a shape element carries, directly or through a `<ref>`.
fn emitter_of<'a, 'i>(ctx: &Ctx<'a, 'i>, shape: Node<'a, 'i>) -> Result<Option<Node<'a, 'i>>> {
    for c in ctx.children(shape) {
        if c.has_tag_name("emitter") || (c.has_tag_name("ref") && ctx.lookup(c)?.has_tag_name("emitter")) {
            return Ok(Some(c));
        }
    }
    Ok(None)
}

/// Index in the scene's groups of the top-level `<shape type="shapegroup">` `obj`, built the first time
/// it is met (by itself or through the `<ref>` of an instance before it).
pub(crate) fn group_index<'a, 'i>(b: &mut Builder<'_, 'a, 'i>, obj: Obj<'a, 'i>) -> Result<usize> {
    if let Some(&g) = b.groups_by_node.get(&key(obj.node)) {
        return Ok(g);
    }
    let ctx = b.ctx;
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let mut shapes = Vec::new();
    for s in p.objects("shape") {
        match shape_type(ctx, s.node)?.as_deref() {
            Some("shapegroup") => {
                return Err(ctx.err(
                    s.at,
                    "a shape group cannot hold another shape group (nested groups are not permitted, as in Mitsuba 3)",
                ))
            }
            Some("instance") => {
                return Err(ctx.err(
                    s.at,
                    "a shape group cannot hold an instance (nested instancing is not permitted, as in Mitsuba 3)",
                ))
            }
            _ => {}
        }
        if let Some(e) = emitter_of(ctx, s.node)? {
            return Err(ctx.err(e, "a shape in a shape group cannot carry an emitter (instancing of emitters is not supported, as in Mitsuba 3)"));
        }
        let shape = build_shape(b, s)?;
        b.shapes.push(shape);
        shapes.push(b.shapes.len() - 1);
    }
    p.finish(&[])?;
    b.groups.push(GroupDesc { shapes, loc: ctx.loc(obj.node) });
    let g = b.groups.len() - 1;
    b.groups_by_node.insert(key(obj.node), g);
    Ok(g)
}

/// A `<shape type="instance">`: one shape group placed by `to_world`.
pub(crate) fn build_instance<'a, 'i>(b: &mut Builder<'_, 'a, 'i>, obj: Obj<'a, 'i>) -> Result<InstanceDesc> {
    let ctx = b.ctx;
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let (m, m_node) = p.transform("to_world")?.unwrap_or((DMat4::IDENTITY, obj.node));
    let objects = p.all_objects();
    for o in &objects {
        if shape_type(ctx, o.node)?.as_deref() != Some("shapegroup") {
            let what = match o.node.attribute("type") {
                Some(ty) => format!("<{} type=\"{ty}\">", o.node.tag_name().name()),
                None => format!("<{}>", o.node.tag_name().name()),
            };
            let msg = format!("an instance can only hold a <shape type=\"shapegroup\">; found a {what}");
            return Err(ctx.err(o.at, msg));
        }
    }
    let group = match objects.as_slice() {
        [] => {
            return Err(ctx.err(
                obj.node,
                "an instance needs the shape group it places: <ref id=\"...\"/> naming a <shape type=\"shapegroup\">",
            ))
        }
        // Mitsuba 3 fails on a group written inside the instance ("Couldn't find key"): it takes top-level
        // groups by reference only.
        [o] if o.node == o.at => {
            return Err(ctx.err(
                o.at,
                "a shape group cannot be written inside an instance: declare it in <scene> with an id and place it with <ref id=\"...\"/> (Mitsuba 3 refuses it too)",
            ))
        }
        [o] => group_index(b, *o)?,
        [_, second, ..] => {
            return Err(ctx.err(second.at, "an instance places exactly one shape group (as in Mitsuba 3)"))
        }
    };
    let Some(instance) = Instance::new(group as u32, &m) else {
        return Err(ctx.err(m_node, "`to_world` is singular (it flattens the group); expected an invertible transform"));
    };
    p.finish(&["to_world"])?;
    Ok(InstanceDesc { instance, loc: ctx.loc(obj.at) })
}
