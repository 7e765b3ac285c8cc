//! Reading a Mitsuba 3 scene file into a [`SceneDesc`]: the documents, the top-level objects through each
//! kind's plugin table, the integrator default. The loader sits above every plugin kind and every
//! integrator, whose tables it reads; the plugins read their parameters through [`crate::plugin`].

mod bsdf;
pub(crate) mod builder;
mod instance;
mod integrator;
mod mesh;
mod obj;
mod ply;
mod serialized;
mod shapes;
pub(crate) mod texture;

pub use crate::plugin::SceneError;

use crate::camera::sensor::build_camera;
use crate::loader::instance::{build_instance, group_index};
use crate::loader::integrator::build_integrator;
use crate::loader::shapes::build_shape;
use crate::plugin::xml::{key, Arenas, Ctx};
use crate::plugin::{Obj, Props, Result, SourceLoc};
use crate::scene::desc::{EmitterDesc, IntegratorDesc, SceneDesc};
use builder::Builder;
use roxmltree::Node;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Loads a Mitsuba 3 XML scene and the files it includes; `defines` are `-D name=value` overrides of its
/// `<default>`s.
pub fn load_scene(path: &Path, defines: &[(String, String)]) -> Result<SceneDesc> {
    load_scene_files(path, defines).map(|(desc, _)| desc)
}

/// [`load_scene`], also returning every file the scene names (includes, meshes, spectra, images), in the
/// order the loader resolved them: what a render of it reads besides the scene file.
pub fn load_scene_files(path: &Path, defines: &[(String, String)]) -> Result<(SceneDesc, Vec<PathBuf>)> {
    let at_start = || SourceLoc { file: Arc::new(path.to_path_buf()), line: 1, col: 1 };
    let bytes = std::fs::read(path).map_err(|e| SceneError::new(at_start(), format!("cannot read scene file: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let msg = format!("not a text file: invalid UTF-8 at byte {}", e.utf8_error().valid_up_to());
        SceneError::new(at_start(), msg)
    })?;
    let arenas = Arenas::new();
    let (ctx, root) = read_documents(&arenas, text, path, defines)?;
    let desc = build_scene(&ctx, root)?;
    Ok((desc, ctx.resolved.take()))
}

/// Loads a scene from a string; `virtual_path` names it in errors and anchors relative file names.
pub fn load_scene_str(xml: &str, virtual_path: &Path, defines: &[(String, String)]) -> Result<SceneDesc> {
    load(xml.to_string(), virtual_path, defines)
}

/// A top-level texture and its id, if it has one.
pub type NamedTexture = (Option<String>, Arc<dyn crate::texture::Texture>);

/// The top-level `<texture>`s of a scene document (its id, if any, with each), read as a scene reads
/// them, without building the rest of the scene: for tools and tests of textures, which no plugin
/// evaluates yet.
pub fn load_textures_str(xml: &str, virtual_path: &Path, defines: &[(String, String)]) -> Result<Vec<NamedTexture>> {
    let arenas = Arenas::new();
    let (ctx, root) = read_documents(&arenas, xml.to_string(), virtual_path, defines)?;
    let mut out = Vec::new();
    for c in ctx.children(root).into_iter().filter(|c| c.has_tag_name("texture")) {
        out.push((ctx.attr(c, "id")?, ctx.build_texture(Obj { node: c, at: c })?));
    }
    Ok(out)
}

/// The integrator plugin `name` with its defaults, read as a scene's `<integrator type="NAME"/>` is (what
/// `--integrator NAME` switches to).
pub fn default_integrator(name: &str) -> Result<IntegratorDesc> {
    let xml = format!("<scene version=\"3.0.0\"><integrator type=\"{name}\"/></scene>");
    let arenas = Arenas::new();
    let (ctx, root) = read_documents(&arenas, xml, Path::new("--integrator"), &[])?;
    let node = ctx.children(root).into_iter().find(|c| c.is_element()).ok_or_else(|| ctx.err(root, "no integrator"))?;
    build_integrator(&ctx, Obj { node, at: node })
}

/// The documents of a scene, with the loader's hooks installed.
pub(crate) fn read_documents<'a>(
    arenas: &'a Arenas<'a>,
    text: String,
    path: &Path,
    defines: &[(String, String)],
) -> Result<(Ctx<'a, 'a>, Node<'a, 'a>)> {
    let (mut ctx, root) = Ctx::read(arenas, text, path, defines)?;
    ctx.texture_builder = Some(texture::build_texture);
    Ok((ctx, root))
}

fn load(text: String, path: &Path, defines: &[(String, String)]) -> Result<SceneDesc> {
    let arenas = Arenas::new();
    let (ctx, root) = read_documents(&arenas, text, path, defines)?;
    build_scene(&ctx, root)
}

/// A top-level `<shape>`: a shape plugin, a shape group (rendered only through its instances) or an
/// instance of one.
fn add_shape<'a, 'i>(b: &mut Builder<'_, 'a, 'i>, obj: Obj<'a, 'i>) -> Result<()> {
    match b.ctx.attr(obj.node, "type")?.as_deref() {
        Some("shapegroup") => group_index(b, obj).map(drop),
        Some("instance") => build_instance(b, obj).map(|i| b.instances.push(i)),
        _ => build_shape(b, obj).map(|s| b.shapes.push(s)),
    }
}

fn build_scene<'a>(ctx: &Ctx<'a, 'a>, root: Node<'a, 'a>) -> Result<SceneDesc> {
    let mut b = Builder::new(ctx);
    let mut emitters = Vec::<EmitterDesc>::new();
    // Top-level area emitters, declared for shapes to reference by id.
    let mut area_declarations = Vec::new();
    let (mut camera, mut integrator) = (None, None);
    for c in ctx.children(root) {
        if c.is_text() && c.text().is_some_and(|t| !t.trim().is_empty()) {
            return Err(ctx.err(c, "unexpected text inside <scene>"));
        }
        if !c.is_element() {
            continue;
        }
        let obj = Obj { node: c, at: c };
        match c.tag_name().name() {
            "alias" => {}
            "shape" => add_shape(&mut b, obj)?,
            "bsdf" => {
                b.bsdf_index(obj)?;
            }
            // Built (and checked) now, and by every reference through the same element.
            "texture" => {
                ctx.build_texture(obj)?;
            }
            "emitter" if ctx.attr(c, "type")?.as_deref() == Some("area") => area_declarations.push(c),
            "emitter" => {
                let e = emitter(ctx, obj)?;
                if e.light.is_environment() && emitters.iter().any(|o| o.light.is_environment()) {
                    return Err(ctx.err(c, "a scene can have only one environment emitter (as in Mitsuba 3)"));
                }
                emitters.push(e);
            }
            "sensor" if camera.is_some() => return Err(ctx.err(c, "only one <sensor> is supported")),
            "sensor" => camera = Some(build_camera(ctx, obj)?),
            "integrator" if integrator.is_some() => return Err(ctx.err(c, "only one <integrator> is allowed")),
            "integrator" => integrator = Some(build_integrator(ctx, obj)?),
            other => {
                return Err(ctx.err(
                    c,
                    format!("unsupported tag <{other}> in <scene>; expected default, shape, bsdf, texture, emitter, sensor or integrator"),
                ))
            }
        }
    }
    if let Some(&unused) = area_declarations.iter().find(|n| !b.area_emitters_used.contains(&key(**n))) {
        return Err(
            ctx.err(unused, "an area emitter must be nested inside a <shape> or referenced by one (<ref id=\"...\"/>)")
        );
    }
    let Some(camera) = camera else {
        return Err(ctx.err(root, "the scene has no <sensor>; expected one <sensor type=\"perspective\">"));
    };
    // Mitsuba 3 scene.cpp: a scene without an integrator uses "path" with its defaults.
    let integrator = match integrator {
        Some(i) => i,
        None => default_integrator("path")?,
    };
    Ok(SceneDesc {
        shapes: b.shapes,
        groups: b.groups,
        instances: b.instances,
        bsdfs: b.bsdfs,
        emitters,
        camera,
        integrator,
        with_uv: ctx.textures.uv_read(),
    })
}

/// A top-level `<emitter>`, read by its plugin in `light::PLUGINS`.
fn emitter<'a, 'i>(ctx: &Ctx<'a, 'i>, obj: Obj<'a, 'i>) -> Result<EmitterDesc> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let build = p.plugin(crate::light::PLUGINS, |ty, names| {
        format!("unsupported emitter type \"{ty}\"; expected {names} (or area inside a shape)")
    })?;
    Ok(EmitterDesc { light: build(&p)?, loc: ctx.loc(obj.at) })
}
