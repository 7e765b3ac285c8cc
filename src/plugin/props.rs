//! The parameters and nested objects of one plugin element, with Mitsuba's "unused parameter" check.

use super::transform::parse_transform;
use super::values::{parse_bool, parse_f32, parse_int, parse_list};
use super::xml::Ctx;
use crate::color::Rgb;
use crate::color::{spectrum_to_srgb, SpectrumKind};
use crate::plugin::Result;
use crate::plugin::{Texture, Textured};
use glam::{DMat4, Vec3};
use roxmltree::Node;
use std::cell::Cell;
use std::sync::Arc;

const PROPERTY_TAGS: &[&str] =
    &["float", "integer", "boolean", "string", "rgb", "spectrum", "point", "vector", "transform"];
const OBJECT_TAGS: &[&str] =
    &["bsdf", "emitter", "shape", "sensor", "film", "sampler", "rfilter", "integrator", "texture", "medium", "phase"];

/// A nested object: `node` is the object itself, `at` is where it appears (the object or a `<ref>`).
#[derive(Clone, Copy)]
pub(crate) struct Obj<'a, 'i> {
    /// The object's element.
    pub node: Node<'a, 'i>,
    /// The element in this plugin that brought it in.
    pub at: Node<'a, 'i>,
}

/// One plugin element (`<shape type="sphere">`, ...) with its children sorted out.
pub(crate) struct Props<'c, 'a, 'i> {
    /// The document.
    pub ctx: &'c Ctx<'a, 'i>,
    /// The plugin element.
    pub node: Node<'a, 'i>,
    /// Its `type`.
    pub ty: String,
    props: Vec<(String, Node<'a, 'i>, Cell<bool>)>,
    objects: Vec<(Obj<'a, 'i>, Cell<bool>)>,
}

impl<'c, 'a, 'i> Props<'c, 'a, 'i> {
    /// Collects the children of `node`; rejects unknown tags, duplicate names and stray text.
    pub fn new(ctx: &'c Ctx<'a, 'i>, node: Node<'a, 'i>) -> Result<Self> {
        // The root of an included file may carry its `version`.
        let included_root = node.parent().is_some_and(|p| p.is_root());
        ctx.check_attrs(
            node,
            if included_root { &["type", "id", "name", "version"] } else { &["type", "id", "name"] },
        )?;
        let ty = ctx.req_attr(node, "type")?;
        let mut props: Vec<(String, Node, Cell<bool>)> = Vec::new();
        let mut objects = Vec::new();
        for c in ctx.children(node) {
            if c.is_text() && c.text().is_some_and(|t| !t.trim().is_empty()) {
                return Err(ctx.err(c, "unexpected text; expected only elements"));
            }
            if !c.is_element() {
                continue;
            }
            let tag = c.tag_name().name();
            if PROPERTY_TAGS.contains(&tag) {
                let name = ctx.param_name(c)?;
                if props.iter().any(|(n, _, _)| *n == name) {
                    return Err(ctx.attr_err(c, "name", format!("parameter `{name}` is given twice")));
                }
                props.push((name, c, Cell::new(false)));
            } else if OBJECT_TAGS.contains(&tag) {
                objects.push((Obj { node: c, at: c }, Cell::new(false)));
            } else if tag == "ref" {
                ctx.check_attrs(c, &["id", "name"])?;
                objects.push((Obj { node: ctx.lookup(c)?, at: c }, Cell::new(false)));
            } else if tag == "alias" {
                continue;
            } else if tag == "animation" {
                return Err(ctx.err(c, "<animation> (motion blur) is not supported; give a fixed <transform>"));
            } else if tag == "default" || tag == "path" {
                return Err(ctx.err(c, format!("<{tag}> is only allowed directly inside <scene>")));
            } else {
                return Err(ctx.err(
                    c,
                    format!(
                        "unknown tag <{tag}>; expected a parameter ({}) or an object ({}, ref)",
                        PROPERTY_TAGS.join(", "),
                        OBJECT_TAGS.join(", ")
                    ),
                ));
            }
        }
        Ok(Self { ctx, node, ty, props, objects })
    }

    /// `<bsdf type="diffuse">`, for messages.
    pub fn what(&self) -> String {
        format!("<{} type=\"{}\">", self.node.tag_name().name(), self.ty)
    }

    /// The property element called `name`, whatever its tag, marked as used.
    pub fn child(&self, name: &str) -> Option<Node<'a, 'i>> {
        let (_, node, used) = self.props.iter().find(|(n, _, _)| n == name)?;
        used.set(true);
        Some(*node)
    }

    /// The property element called `name`, if any, checked to be one of `tags`.
    fn get(&self, name: &str, tags: &[&str]) -> Result<Option<Node<'a, 'i>>> {
        let Some((_, node, used)) = self.props.iter().find(|(n, _, _)| n == name) else { return Ok(None) };
        used.set(true);
        let tag = node.tag_name().name();
        if !tags.contains(&tag) {
            let want: Vec<String> = tags.iter().map(|t| format!("<{t}>")).collect();
            return Err(self.ctx.err(*node, format!("`{name}` must be {}, found <{tag}>", want.join(" or "))));
        }
        Ok(Some(*node))
    }

    /// The checked `value` attribute of a property element.
    fn value<T>(&self, node: Node, f: impl Fn(&str) -> std::result::Result<T, String>) -> Result<T> {
        self.ctx.check_attrs(node, &["name", "value"])?;
        let v = self.ctx.req_attr(node, "value")?;
        f(&v).map_err(|m| self.ctx.attr_err(node, "value", format!("`{}`: {m}", node.attribute("name").unwrap_or(""))))
    }

    /// A `<float>` (an `<integer>` is accepted too, as Mitsuba's `Properties::get<float>` does).
    pub fn float(&self, name: &str) -> Result<Option<(f32, Node<'a, 'i>)>> {
        match self.get(name, &["float", "integer"])? {
            None => Ok(None),
            Some(n) => Ok(Some((self.value(n, parse_f32)?, n))),
        }
    }

    /// An index of refraction given as a `<float>` or a material name in a `<string>` (Mitsuba's
    /// `lookup_ior`), `default` naming the material when absent.
    pub fn ior(&self, name: &str, default: &str) -> Result<f32> {
        let is_string = self.child(name).is_some_and(|n| n.tag_name().name() == "string");
        if is_string {
            if let Some((s, n)) = self.string(name)? {
                return super::values::named_ior(&s).map_err(|m| self.ctx.attr_err(n, "value", m));
            }
        }
        match self.float(name)? {
            Some((v, _)) if v > 0.0 => Ok(v),
            Some((v, n)) => Err(self.ctx.attr_err(n, "value", format!("`{name}` must be positive, found {v}"))),
            None => super::values::named_ior(default).map_err(|m| self.ctx.err(self.node, m)),
        }
    }

    /// A `<float>` with a default, checked by `ok` (which describes the accepted range).
    pub fn float_in(&self, name: &str, default: f32, ok: impl Fn(f32) -> bool, range: &str) -> Result<f32> {
        match self.float(name)? {
            None => Ok(default),
            Some((v, _)) if ok(v) => Ok(v),
            Some((v, n)) => Err(self.ctx.attr_err(n, "value", format!("`{name}` must be {range}, found {v}"))),
        }
    }

    /// An `<integer>` with a default, checked to lie in `lo..=hi`.
    pub fn int_in(&self, name: &str, default: i64, lo: i64, hi: i64) -> Result<i64> {
        let Some(n) = self.get(name, &["integer"])? else { return Ok(default) };
        let v = self.value(n, parse_int)?;
        if v < lo || v > hi {
            let msg = if hi == i64::MAX {
                format!("`{name}` must be at least {lo}, found {v}")
            } else {
                format!("`{name}` must be in [{lo}, {hi}], found {v}")
            };
            return Err(self.ctx.attr_err(n, "value", msg));
        }
        Ok(v)
    }

    /// A `<boolean>` with a default.
    pub fn bool_or(&self, name: &str, default: bool) -> Result<bool> {
        match self.get(name, &["boolean"])? {
            None => Ok(default),
            Some(n) => self.value(n, parse_bool),
        }
    }

    /// A `<string>`.
    pub fn string(&self, name: &str) -> Result<Option<(String, Node<'a, 'i>)>> {
        match self.get(name, &["string"])? {
            None => Ok(None),
            Some(n) => Ok(Some((self.value(n, |s| Ok(s.to_string()))?, n))),
        }
    }

    /// The builder registered under this element's `type` in a plugin table, or a located error on `type`
    /// whose message `refusal` words from the type and the registered names (comma-separated).
    pub(crate) fn plugin<F: Copy>(&self, table: &[(&str, F)], refusal: impl FnOnce(&str, &str) -> String) -> Result<F> {
        match table.iter().find(|(name, _)| *name == self.ty) {
            Some(&(_, build)) => Ok(build),
            None => {
                let names: Vec<&str> = table.iter().map(|(n, _)| *n).collect();
                Err(self.ctx.attr_err(self.node, "type", refusal(&self.ty, &names.join(", "))))
            }
        }
    }

    /// A colour: `<rgb>` (linear, one value or three), `<spectrum>` (see [`Props::spectrum`]) or `<float>`
    /// (grey); each channel checked by `ok`.
    pub fn color(&self, name: &str, default: Rgb, ok: impl Fn(f32) -> bool, range: &str) -> Result<Rgb> {
        let Some(n) = self.get(name, &["rgb", "spectrum", "float"])? else { return Ok(default) };
        let c = match n.tag_name().name() {
            // Mitsuba 3: one value or three.
            "rgb" => self.value(n, |s| match parse_list(s)?.as_slice() {
                &[v] => Ok(Vec3::splat(v)),
                &[r, g, b] => Ok(Vec3::new(r, g, b)),
                other => Err(format!("expected one or three numbers, found {} in \"{s}\"", other.len())),
            })?,
            "spectrum" => self.spectrum(n, name)?,
            _ => Vec3::splat(self.value(n, parse_f32)?),
        };
        if !c.to_array().into_iter().all(&ok) {
            return Err(self.ctx.attr_err(n, "value", format!("`{name}` must be {range} in every channel, found {c}")));
        }
        Ok(c)
    }

    /// A colour that may be a texture (Mitsuba's `props.texture`): a nested `<texture name=...>` or a
    /// `<ref name=... id=...>` to one, else a constant read as [`Props::color`] reads it.
    pub fn texture_color(
        &self,
        name: &str,
        default: Rgb,
        ok: impl Fn(f32) -> bool,
        range: &str,
    ) -> Result<Textured<Rgb>> {
        match self.texture(name)? {
            Some(t) => Ok(Textured::Texture(t)),
            None => Ok(Textured::Constant(self.color(name, default, ok, range)?)),
        }
    }

    /// A float that may be a texture: as [`Props::texture_color`], the constant read as
    /// [`Props::float_in`] reads it; a texture with no float value is refused.
    pub fn texture_float(
        &self,
        name: &str,
        default: f32,
        ok: impl Fn(f32) -> bool,
        range: &str,
    ) -> Result<Textured<f32>> {
        match self.texture(name)? {
            Some(t) => Ok(Textured::Texture(t)),
            None => Ok(Textured::Constant(self.float_in(name, default, ok, range)?)),
        }
        .and_then(|t| match &t {
            Textured::Texture(tex) => match tex.float_refusal() {
                Some(why) => Err(self.ctx.err(self.texture_at(name).unwrap_or(self.node), format!("`{name}`: {why}"))),
                None => Ok(t),
            },
            Textured::Constant(_) => Ok(t),
        })
    }

    /// The texture object called `name` (a nested `<texture>` or a `<ref>` to one), built, if any.
    fn texture(&self, name: &str) -> Result<Option<Arc<dyn Texture>>> {
        let mut found = None;
        for (o, used) in &self.objects {
            if o.node.tag_name().name() != "texture" || self.ctx.attr(o.at, "name")?.as_deref() != Some(name) {
                continue;
            }
            if found.is_some() {
                return Err(self.ctx.err(o.at, format!("`{name}` is given twice")));
            }
            used.set(true);
            found = Some(*o);
        }
        let Some(o) = found else { return Ok(None) };
        if let Some((_, n, _)) = self.props.iter().find(|(n, _, _)| n == name) {
            return Err(self.ctx.attr_err(*n, "name", format!("`{name}` is given twice: as a value and as a texture")));
        }
        self.ctx.textures.need_uv();
        self.ctx.build_texture(o).map(Some)
    }

    /// Where the parameter called `name` is given, as a value or as a texture, if it is (without marking
    /// it read).
    pub fn given(&self, name: &str) -> Option<Node<'a, 'i>> {
        self.props.iter().find(|(n, _, _)| n == name).map(|(_, node, _)| *node).or_else(|| self.texture_at(name))
    }

    /// Where the texture called `name` is given.
    fn texture_at(&self, name: &str) -> Option<Node<'a, 'i>> {
        self.objects
            .iter()
            .find(|(o, _)| o.node.has_tag_name("texture") && o.at.attribute("name") == Some(name))
            .map(|(o, _)| o.at)
    }

    /// A `<spectrum>` as Mitsuba 3 reads it in RGB mode: one value (grey), `wavelength:value` pairs, or the
    /// `filename` of a `.spd` file of such pairs (one per line); emitted radiance and the unbounded
    /// `eta`, `k`, `int_ior`, `ext_ior` are integrated without the D65 weighting of reflectances.
    fn spectrum(&self, n: Node<'a, 'i>, name: &str) -> Result<Rgb> {
        let ctx = self.ctx;
        ctx.check_attrs(n, &["name", "value", "filename"])?;
        let (value, file) = (ctx.attr(n, "value")?, ctx.attr(n, "filename")?);
        let (text, attr) = match (value, file) {
            (Some(v), None) => (v, "value"),
            (None, Some(f)) => {
                let path = ctx.resolve(&f);
                let text = std::fs::read_to_string(&path)
                    .map_err(|e| ctx.attr_err(n, "filename", format!("cannot read spectrum file \"{f}\": {e}")))?;
                let pairs: Vec<String> = text
                    .lines()
                    .map(|l| l.split('#').next().unwrap_or("").trim())
                    .filter(|l| !l.is_empty())
                    .map(|l| l.split_whitespace().collect::<Vec<_>>().join(":"))
                    .collect();
                (pairs.join(" "), "filename")
            }
            _ => return Err(ctx.err(n, "<spectrum> needs either `value` or `filename`")),
        };
        let bad = |m: String| ctx.attr_err(n, attr, format!("`{name}`: {m}"));
        if !text.contains(':') {
            return Ok(Vec3::splat(parse_f32(&text).map_err(bad)?));
        }
        let (mut wavelengths, mut values) = (Vec::new(), Vec::new());
        for token in text.split(|c: char| c == ',' || c.is_whitespace()).filter(|t| !t.is_empty()) {
            let Some((w, v)) = token.split_once(':') else {
                return Err(bad(format!("expected wavelength:value pairs, found \"{token}\"")));
            };
            let (w, v) = (parse_f32(w).map_err(bad)?, parse_f32(v).map_err(bad)?);
            if wavelengths.last().is_some_and(|&last| w <= last) {
                return Err(bad("wavelengths must increase".into()));
            }
            wavelengths.push(w);
            values.push(v);
        }
        if wavelengths.len() < 2 {
            return Err(bad("a spectrum needs at least two wavelength:value pairs".into()));
        }
        let unbounded = self.node.has_tag_name("emitter") || matches!(name, "eta" | "k" | "int_ior" | "ext_ior");
        let kind = if unbounded { SpectrumKind::Unbounded } else { SpectrumKind::Reflectance };
        Ok(spectrum_to_srgb(&wavelengths, &values, kind))
    }

    /// A `<point>` or `<vector>`: `value="x, y, z"` (or one value for all three) or `x`, `y`, `z` attributes,
    /// missing ones 0 (Mitsuba 3's `expand_value_to_xyz` and `parse_vector`).
    pub fn point(&self, name: &str) -> Result<Option<(Vec3, Node<'a, 'i>)>> {
        let Some(n) = self.get(name, &["point", "vector"])? else { return Ok(None) };
        self.ctx.check_attrs(n, &["name", "value", "x", "y", "z"])?;
        if let Some(v) = self.ctx.attr(n, "value")? {
            if n.has_attribute("x") || n.has_attribute("y") || n.has_attribute("z") {
                return Err(self.ctx.err(n, format!("`{name}`: give either `value` or x, y, z, not both")));
            }
            let list = parse_list(&v).map_err(|m| self.ctx.attr_err(n, "value", format!("`{name}`: {m}")))?;
            let p = match *list.as_slice() {
                [v] => Vec3::splat(v),
                [x, y, z] => Vec3::new(x, y, z),
                _ => {
                    let m = format!("`{name}`: expected three numbers \"x, y, z\" (or one), found \"{v}\"");
                    return Err(self.ctx.attr_err(n, "value", m));
                }
            };
            return Ok(Some((p, n)));
        }
        let mut p = [0.0; 3];
        for (i, a) in ["x", "y", "z"].into_iter().enumerate() {
            if let Some(v) = self.ctx.attr(n, a)? {
                p[i] = parse_f32(&v).map_err(|m| self.ctx.attr_err(n, a, format!("`{name}`: {m}")))?;
            }
        }
        Ok(Some((Vec3::from(p), n)))
    }

    /// A `<transform>`, composed first to last.
    pub fn transform(&self, name: &str) -> Result<Option<(DMat4, Node<'a, 'i>)>> {
        match self.get(name, &["transform"])? {
            None => Ok(None),
            Some(n) => Ok(Some((parse_transform(self.ctx, n)?, n))),
        }
    }

    /// The nested objects with tag `tag` (directly or through `<ref>`), marked as used.
    pub fn objects(&self, tag: &str) -> Vec<Obj<'a, 'i>> {
        self.objects
            .iter()
            .filter(|(o, _)| o.node.tag_name().name() == tag)
            .map(|(o, used)| {
                used.set(true);
                *o
            })
            .collect()
    }

    /// Every nested object, whatever its tag, marked as used.
    pub fn all_objects(&self) -> Vec<Obj<'a, 'i>> {
        self.objects
            .iter()
            .map(|(o, used)| {
                used.set(true);
                *o
            })
            .collect()
    }

    /// At most one nested object with tag `tag`.
    pub fn object(&self, tag: &str) -> Result<Option<Obj<'a, 'i>>> {
        let objs = self.objects(tag);
        match objs.as_slice() {
            [] => Ok(None),
            [o] => Ok(Some(*o)),
            [_, second, ..] => Err(self.ctx.err(second.at, format!("{} takes at most one <{tag}>", self.what()))),
        }
    }

    /// Fails on the first parameter or object nobody asked for (Mitsuba's "unreferenced property" error).
    pub fn finish(&self, accepted: &[&str]) -> Result<()> {
        if let Some((name, node, _)) = self.props.iter().find(|(_, _, u)| !u.get()) {
            return Err(self.ctx.attr_err(
                *node,
                "name",
                format!("`{name}` is not a parameter of {}; expected one of: {}", self.what(), accepted.join(", ")),
            ));
        }
        if let Some((o, _)) = self.objects.iter().find(|(_, u)| !u.get()) {
            return Err(self
                .ctx
                .err(o.at, format!("a <{}> is not allowed inside {}", o.node.tag_name().name(), self.what())));
        }
        Ok(())
    }
}
