//! Reading a whole Mitsuba 3 scene file: parameters, ids, top-level objects and the integrator default.

use super::bsdf::build_bsdf;
use super::desc::{BsdfDesc, PointLightDesc, SceneDesc, SourceLoc};
use super::error::{Result, SceneError};
use super::integrator::build_integrator;
use super::props::{Obj, Props};
use super::sensor::build_camera;
use super::shapes::build_shape;
use super::xml::{too_deep, Ctx, MAX_XML_DEPTH};
use glam::{DVec3, Vec3};
use roxmltree::{Node, NodeId};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Collects BSDFs so that one declared with an `id` is stored once however often it is referenced.
pub(crate) struct Builder<'c, 'a, 'i> {
    /// The document.
    pub ctx: &'c Ctx<'a, 'i>,
    bsdfs: Vec<BsdfDesc>,
    by_node: HashMap<NodeId, usize>,
    default: Option<usize>,
}

impl Builder<'_, '_, '_> {
    /// Index of the BSDF `obj` in [`SceneDesc::bsdfs`].
    pub fn bsdf_index(&mut self, obj: Obj) -> Result<usize> {
        if let Some(&i) = self.by_node.get(&obj.node.id()) {
            return Ok(i);
        }
        let b = build_bsdf(self.ctx, obj)?;
        self.bsdfs.push(b);
        let i = self.bsdfs.len() - 1;
        self.by_node.insert(obj.node.id(), i);
        Ok(i)
    }

    /// Mitsuba's BSDF for a shape without one: `diffuse` with reflectance 0.5.
    pub fn default_bsdf(&mut self) -> usize {
        *self.default.get_or_insert_with(|| {
            self.bsdfs.push(BsdfDesc::Diffuse { reflectance: Vec3::splat(0.5) });
            self.bsdfs.len() - 1
        })
    }
}

/// Loads a Mitsuba 3 XML scene; `defines` are `-D name=value` overrides of its `<default>`s.
pub fn load_scene(path: &Path, defines: &[(String, String)]) -> Result<SceneDesc> {
    let at_start = || SourceLoc { file: Arc::new(path.to_path_buf()), line: 1, col: 1 };
    let bytes = std::fs::read(path).map_err(|e| SceneError::new(at_start(), format!("cannot read scene file: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let msg = format!("not a text file: invalid UTF-8 at byte {}", e.utf8_error().valid_up_to());
        SceneError::new(at_start(), msg)
    })?;
    load_scene_str(&text, path, defines)
}

/// Loads a scene from a string; `virtual_path` names it in errors and anchors relative mesh paths.
pub fn load_scene_str(xml: &str, virtual_path: &Path, defines: &[(String, String)]) -> Result<SceneDesc> {
    let file = Arc::new(virtual_path.to_path_buf());
    if let Some(pos) = too_deep(xml, MAX_XML_DEPTH) {
        let line = xml[..pos].matches('\n').count() as u32 + 1;
        let col = xml[..pos].rsplit('\n').next().map_or(0, |l| l.chars().count()) as u32 + 1;
        let msg = format!("elements are nested more than {MAX_XML_DEPTH} deep");
        return Err(SceneError::new(SourceLoc { file, line, col }, msg));
    }
    let opts = roxmltree::ParsingOptions { allow_dtd: false, nodes_limit: 50_000_000 };
    let doc = roxmltree::Document::parse_with_options(xml, opts).map_err(|e| {
        let p = e.pos();
        let full = e.to_string();
        let msg = full.rsplit_once(" at ").map_or(full.as_str(), |(m, _)| m).to_string();
        SceneError::new(SourceLoc { file: file.clone(), line: p.row, col: p.col }, format!("malformed XML: {msg}"))
    })?;
    let dir = virtual_path.parent().map_or_else(PathBuf::new, Path::to_path_buf);
    let mut ctx = Ctx::new(&doc, file, dir);
    let root = doc.root_element();
    if root.tag_name().name() != "scene" {
        return Err(ctx
            .err(root, format!("expected <scene version=\"3.0.0\"> as the root, found <{}>", root.tag_name().name())));
    }
    ctx.check_attrs(root, &["version"])?;
    read_defaults(&mut ctx, root, defines)?;
    check_version(&ctx, root)?;
    collect_ids(&mut ctx, root)?;
    let ctx = ctx;
    build_scene(&ctx, root)
}

fn check_version(ctx: &Ctx, root: Node) -> Result<()> {
    let v = ctx.req_attr(root, "version")?;
    match v.split('.').next().and_then(|m| m.trim().parse::<u32>().ok()) {
        Some(2 | 3) => Ok(()),
        Some(_) => Err(ctx.attr_err(
            root,
            "version",
            format!("scene version \"{v}\" is not Mitsuba 3's dialect; expected \"3.x.y\""),
        )),
        None => Err(ctx.attr_err(root, "version", format!("expected a version such as \"3.0.0\", found \"{v}\""))),
    }
}

/// `<default name= value=>` children of the scene; `-D` overrides win.
fn read_defaults(ctx: &mut Ctx, root: Node, defines: &[(String, String)]) -> Result<()> {
    ctx.params.extend(defines.iter().cloned());
    let mut seen = HashMap::new();
    for c in root.children().filter(|c| c.has_tag_name("default")) {
        ctx.check_attrs(c, &["name", "value"])?;
        let (Some(name), Some(value)) = (c.attribute("name"), c.attribute("value")) else {
            return Err(ctx.err(c, "<default> needs `name` and `value`"));
        };
        if name.is_empty() || !name.chars().all(|ch| ch.is_ascii_alphanumeric() || ch == '_') {
            return Err(ctx.attr_err(c, "name", format!("parameter name \"{name}\" must be letters, digits and _")));
        }
        if seen.insert(name.to_string(), ()).is_some() {
            return Err(ctx.attr_err(c, "name", format!("<default> for `{name}` is given twice")));
        }
        ctx.params.entry(name.to_string()).or_insert_with(|| value.to_string());
    }
    Ok(())
}

fn collect_ids<'a, 'i>(ctx: &mut Ctx<'a, 'i>, root: Node<'a, 'i>) -> Result<()> {
    for n in root.descendants().filter(|n| n.is_element() && !n.has_tag_name("ref")) {
        if let Some(id) = ctx.attr(n, "id")? {
            if ctx.ids.insert(id.clone(), n).is_some() {
                return Err(ctx.attr_err(n, "id", format!("id \"{id}\" is declared twice")));
            }
        }
    }
    Ok(())
}

fn build_scene(ctx: &Ctx, root: Node) -> Result<SceneDesc> {
    let mut b = Builder { ctx, bsdfs: Vec::new(), by_node: HashMap::new(), default: None };
    let (mut shapes, mut point_lights) = (Vec::new(), Vec::new());
    let (mut camera, mut integrator) = (None, None);
    for c in root.children() {
        if c.is_text() && c.text().is_some_and(|t| !t.trim().is_empty()) {
            return Err(ctx.err(c, "unexpected text inside <scene>"));
        }
        if !c.is_element() {
            continue;
        }
        let obj = Obj { node: c, at: c };
        match c.tag_name().name() {
            "default" => {}
            "shape" => shapes.push(build_shape(&mut b, obj)?),
            "bsdf" => {
                b.bsdf_index(obj)?;
            }
            "emitter" => point_lights.push(point_light(ctx, obj)?),
            "sensor" if camera.is_some() => return Err(ctx.err(c, "only one <sensor> is supported")),
            "sensor" => camera = Some(build_camera(ctx, obj)?),
            "integrator" if integrator.is_some() => return Err(ctx.err(c, "only one <integrator> is allowed")),
            "integrator" => integrator = Some(build_integrator(ctx, obj)?),
            other => {
                return Err(ctx.err(
                    c,
                    format!("unsupported tag <{other}> in <scene>; expected default, shape, bsdf, emitter, sensor or integrator"),
                ))
            }
        }
    }
    let Some(camera) = camera else {
        return Err(ctx.err(root, "the scene has no <sensor>; expected one <sensor type=\"perspective\">"));
    };
    // Mitsuba 3 scene.cpp: a scene without an integrator uses "path" with its defaults.
    let integrator = integrator.unwrap_or_default();
    Ok(SceneDesc { shapes, bsdfs: b.bsdfs, point_lights, camera, integrator })
}

/// A top-level `<emitter type="point">`.
fn point_light(ctx: &Ctx, obj: Obj) -> Result<PointLightDesc> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    match p.ty.as_str() {
        "point" => {}
        "area" => return Err(ctx.err(obj.node, "an area emitter must be nested inside a <shape>")),
        other => {
            return Err(ctx.attr_err(
                obj.node,
                "type",
                format!("unsupported emitter type \"{other}\"; expected \"point\" (or \"area\" inside a shape)"),
            ))
        }
    }
    // Mitsuba 3 point.cpp: intensity 1; `position` and `to_world` are mutually exclusive.
    let intensity = p.color("intensity", Vec3::ONE, |c| c >= 0.0, "at least 0")?;
    let position = match (p.point("position")?, p.transform("to_world")?) {
        (Some(_), Some((_, n))) => return Err(ctx.err(n, "give either `position` or `to_world`, not both")),
        (Some((pos, _)), None) => pos,
        (None, Some((m, _))) => m.transform_point3(DVec3::ZERO).as_vec3(),
        (None, None) => Vec3::ZERO,
    };
    p.finish(&["intensity", "position", "to_world"])?;
    Ok(PointLightDesc { position, intensity, loc: ctx.loc(obj.at) })
}
