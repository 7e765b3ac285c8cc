//! The parsed XML documents of a scene (its file and the files it includes) with their source locations,
//! `$name` substitution, ids, aliases, Mitsuba's file resolver and the nesting guard.
//!
//! Every document is parsed once into an arena that outlives the building of the scene, so elements of
//! different files are handled alike. `<include>`s are expanded when the documents are read: after that,
//! [`Ctx::children`] lists an element's children with each include replaced by the included scene's
//! children, as Mitsuba 3's parser splices them in.

use crate::plugin::SourceLoc;
use crate::plugin::{Obj, Result, SceneError, Texture};
use roxmltree::{Document, Node, NodeId};
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use typed_arena::Arena;

/// Deepest chain of nested or referenced objects accepted (a guard against stack exhaustion).
pub(crate) const MAX_DEPTH: usize = 64;

/// Deepest chain of `<include>`s (Mitsuba 3's `MI_XML_INCLUDE_MAX_RECURSION`).
const MAX_INCLUDE_DEPTH: usize = 15;

/// Deepest element nesting accepted before parsing (the XML parser recurses once per level).
pub(crate) const MAX_XML_DEPTH: usize = 512;

/// An element's identity across documents.
pub(crate) type Key = (usize, NodeId);

/// The identity of `node` (its document's address and its id there).
pub(crate) fn key(node: Node) -> Key {
    (std::ptr::from_ref(node.document()) as usize, node.id())
}

/// One parsed file.
struct Source {
    /// Address of its document.
    doc: usize,
    file: Arc<PathBuf>,
    /// Written for Mitsuba before 2.0 (camelCase parameter names, upgraded when read).
    legacy: bool,
}

/// The arenas that own the scene's texts and documents while it is built.
pub(crate) struct Arenas<'i> {
    texts: Arena<String>,
    docs: Arena<Document<'i>>,
}

impl Arenas<'_> {
    /// Empty arenas.
    pub fn new() -> Self {
        Self { texts: Arena::new(), docs: Arena::new() }
    }
}

/// Everything the builders need to read the documents and report located errors.
pub(crate) struct Ctx<'a, 'i> {
    texts: &'i Arena<String>,
    docs: &'a Arena<Document<'i>>,
    sources: Vec<Source>,
    /// Directory of the scene file.
    dir: PathBuf,
    /// Mitsuba 3's file resolver: the `<path>`s, latest first, then the working directory and the scene's
    /// directory.
    search: Vec<PathBuf>,
    /// `<default>` values, overridden by `-D`.
    params: HashMap<String, String>,
    /// Objects carrying an `id`, and aliases.
    ids: HashMap<String, Node<'a, 'i>>,
    /// Children of every element, with `<include>`s expanded.
    children: HashMap<Key, Vec<Node<'a, 'i>>>,
    stack: RefCell<Vec<Key>>,
    /// The scene's textures and decoded images, each built once.
    pub textures: crate::plugin::texture::TextureCache,
    /// How a nested `<texture>` is built: the hook the loader installs (it reads `crate::texture`'s plugin
    /// table, which sits above this floor). Without it, a texture parameter is refused.
    pub texture_builder: Option<TextureBuilder>,
    /// Every file name resolved so far (includes, meshes, spectra, images), in order.
    pub resolved: RefCell<Vec<PathBuf>>,
}

/// Builds the texture element `obj` (see [`Ctx::texture_builder`]).
pub type TextureBuilder = for<'c, 'a, 'i> fn(&'c Ctx<'a, 'i>, Obj<'a, 'i>) -> Result<Arc<dyn Texture>>;

/// Pops the nesting stack when an object has been built.
pub(crate) struct Guard<'s> {
    stack: &'s RefCell<Vec<Key>>,
}

impl Drop for Guard<'_> {
    fn drop(&mut self) {
        self.stack.borrow_mut().pop();
    }
}

/// State of the reading of the documents.
struct Walk {
    /// Files being included, outermost first (for cycles and the depth limit).
    files: Vec<PathBuf>,
    /// `<default>` names seen per document (a name given twice in one file is a mistake).
    defaults: HashMap<(usize, String), ()>,
}

impl<'a> Ctx<'a, 'a> {
    /// Reads the scene `text` (of file `path`) and every file it includes; `defines` are `-D` overrides.
    /// Returns the context and the root `<scene>` element.
    pub fn read(
        arenas: &'a Arenas<'a>,
        text: String,
        path: &Path,
        defines: &[(String, String)],
    ) -> Result<(Self, Node<'a, 'a>)> {
        let dir = path.parent().map_or_else(PathBuf::new, Path::to_path_buf);
        let mut search = Vec::new();
        if let Ok(cwd) = std::env::current_dir() {
            search.push(cwd);
        }
        search.push(dir.clone());
        let mut ctx = Self {
            texts: &arenas.texts,
            docs: &arenas.docs,
            sources: Vec::new(),
            dir,
            search,
            params: defines.iter().cloned().collect(),
            ids: HashMap::new(),
            children: HashMap::new(),
            stack: RefCell::new(Vec::new()),
            textures: Default::default(),
            texture_builder: None,
            resolved: RefCell::new(Vec::new()),
        };
        let root = ctx.parse(text, path)?;
        if root.tag_name().name() != "scene" {
            return Err(ctx.err(
                root,
                format!("expected <scene version=\"3.0.0\"> as the root, found <{}>", root.tag_name().name()),
            ));
        }
        ctx.check_attrs(root, &["version"])?;
        if root.attribute("version").is_none() {
            return Err(ctx.err(root, "<scene> needs a `version` attribute, such as version=\"3.0.0\""));
        }
        let mut walk = Walk { files: vec![canonical(path)], defaults: HashMap::new() };
        let mut top = Vec::new();
        ctx.splice(root, &mut walk, &mut top, true)?;
        ctx.children.insert(key(root), top);
        let mut aliases = Vec::new();
        ctx.collect_ids(root, &mut aliases)?;
        ctx.resolve_aliases(&aliases)?;
        Ok((ctx, root))
    }
}

fn canonical(path: &Path) -> PathBuf {
    path.canonicalize().unwrap_or_else(|_| path.to_path_buf())
}

impl<'a, 'i> Ctx<'a, 'i> {
    /// Parses `text` as the document of `path` and returns its root element.
    fn parse(&mut self, text: String, path: &Path) -> Result<Node<'a, 'i>> {
        let file = Arc::new(path.to_path_buf());
        if let Some(pos) = too_deep(&text, MAX_XML_DEPTH) {
            let line = text[..pos].matches('\n').count() as u32 + 1;
            let col = text[..pos].rsplit('\n').next().map_or(0, |l| l.chars().count()) as u32 + 1;
            let msg = format!("elements are nested more than {MAX_XML_DEPTH} deep");
            return Err(SceneError::new(SourceLoc { file, line, col }, msg));
        }
        let texts: &'i Arena<String> = self.texts;
        let text: &'i str = texts.alloc(text).as_str();
        let opts = roxmltree::ParsingOptions { allow_dtd: false, nodes_limit: 50_000_000 };
        let doc = Document::parse_with_options(text, opts).map_err(|e| {
            let p = e.pos();
            let full = e.to_string();
            let msg = full.rsplit_once(" at ").map_or(full.as_str(), |(m, _)| m).to_string();
            SceneError::new(SourceLoc { file: file.clone(), line: p.row, col: p.col }, format!("malformed XML: {msg}"))
        })?;
        let docs: &'a Arena<Document<'i>> = self.docs;
        let doc: &'a Document<'i> = docs.alloc(doc);
        let root = doc.root_element();
        let legacy = match root.attribute("version") {
            Some(v) => is_legacy(v).map_err(|m| self.attr_err_in(&file, root, "version", m))?,
            None => false,
        };
        self.sources.push(Source { doc: std::ptr::from_ref(doc) as usize, file, legacy });
        Ok(root)
    }

    /// Appends the children of `of` to `out`, each `<include>` replaced by the included scene's children
    /// (or by the included object), and records the expanded children of every element below. At the top
    /// level (`top`), `<default>`s and `<path>`s take effect in document order.
    fn splice(&mut self, of: Node<'a, 'i>, walk: &mut Walk, out: &mut Vec<Node<'a, 'i>>, top: bool) -> Result<()> {
        for c in of.children() {
            match c.tag_name().name() {
                _ if !c.is_element() => out.push(c),
                "default" if top => self.default(c, walk)?,
                "path" if top => self.search_path(c)?,
                "include" => {
                    let root = self.include(c, walk)?;
                    if root.has_tag_name("scene") {
                        self.splice(root, walk, out, top)?;
                    } else {
                        self.expand(root, walk)?;
                        out.push(root);
                    }
                    walk.files.pop();
                }
                _ => {
                    self.expand(c, walk)?;
                    out.push(c);
                }
            }
        }
        Ok(())
    }

    /// Records the expanded children of `node` and of everything below it.
    fn expand(&mut self, node: Node<'a, 'i>, walk: &mut Walk) -> Result<()> {
        let mut out = Vec::new();
        self.splice(node, walk, &mut out, false)?;
        self.children.insert(key(node), out);
        Ok(())
    }

    /// `<default name= value=>`: a parameter's value unless `-D` or an earlier `<default>` gave one.
    fn default(&mut self, c: Node<'a, 'i>, walk: &mut Walk) -> Result<()> {
        self.check_attrs(c, &["name", "value"])?;
        let (Some(name), Some(value)) = (c.attribute("name"), c.attribute("value")) else {
            return Err(self.err(c, "<default> needs `name` and `value`"));
        };
        if name.is_empty() || !name.chars().all(|ch| ch.is_ascii_alphanumeric() || ch == '_') {
            return Err(self.attr_err(c, "name", format!("parameter name \"{name}\" must be letters, digits and _")));
        }
        if walk.defaults.insert((key(c).0, name.to_string()), ()).is_some() {
            return Err(self.attr_err(c, "name", format!("<default> for `{name}` is given twice")));
        }
        self.params.entry(name.to_string()).or_insert_with(|| value.to_string());
        Ok(())
    }

    /// `<path value=..>`: a folder searched first for every later relative file name; relative to the
    /// file it appears in, else found through the resolver (Mitsuba 3's `Tag::Resource`).
    fn search_path(&mut self, c: Node<'a, 'i>) -> Result<()> {
        self.check_attrs(c, &["value"])?;
        let value = self.req_attr(c, "value")?;
        let given = Path::new(&value);
        let mut path = given.to_path_buf();
        if !given.is_absolute() {
            path = self.file_of(c).parent().map_or_else(PathBuf::new, Path::to_path_buf).join(given);
            if !path.exists() {
                path = self.resolve(&value);
            }
        }
        if !path.is_dir() {
            return Err(self.attr_err(c, "value", format!("<path>: folder \"{}\" not found", path.display())));
        }
        self.search.insert(0, path);
        Ok(())
    }

    /// Opens the file an `<include>` names; pushes it on the include stack and returns its root element.
    fn include(&mut self, c: Node<'a, 'i>, walk: &mut Walk) -> Result<Node<'a, 'i>> {
        self.check_attrs(c, &["filename"])?;
        let name = self.req_attr(c, "filename")?;
        let mut path = self.resolve(&name);
        if !path.is_file() {
            // Beyond Mitsuba: a name relative to the including file is found too.
            let beside = self.file_of(c).parent().map_or_else(PathBuf::new, Path::to_path_buf).join(&name);
            if beside.is_file() {
                path = beside;
            } else {
                return Err(self.attr_err(c, "filename", format!("included file \"{name}\" not found")));
            }
        }
        let canon = canonical(&path);
        if let Some(i) = walk.files.iter().position(|f| *f == canon) {
            let chain: Vec<String> = walk.files[i..].iter().map(|f| f.display().to_string()).collect();
            return Err(self.attr_err(
                c,
                "filename",
                format!("<include> cycle: \"{name}\" includes itself ({} -> {})", chain.join(" -> "), canon.display()),
            ));
        }
        if walk.files.len() > MAX_INCLUDE_DEPTH {
            return Err(self.attr_err(
                c,
                "filename",
                format!("<include>s are nested more than {MAX_INCLUDE_DEPTH} deep"),
            ));
        }
        let bytes = std::fs::read(&path)
            .map_err(|e| self.attr_err(c, "filename", format!("cannot read included file \"{name}\": {e}")))?;
        let text = String::from_utf8(bytes).map_err(|e| {
            let at = e.utf8_error().valid_up_to();
            self.attr_err(c, "filename", format!("included file \"{name}\" is not text: invalid UTF-8 at byte {at}"))
        })?;
        let root = self.parse(text, &path)?;
        walk.files.push(canon);
        Ok(root)
    }

    /// Records every `id` below `node` in document order; collects the `<alias>`es.
    fn collect_ids(&mut self, node: Node<'a, 'i>, aliases: &mut Vec<Node<'a, 'i>>) -> Result<()> {
        for c in self.children(node) {
            if !c.is_element() || c.has_tag_name("ref") {
                continue;
            }
            if c.has_tag_name("alias") {
                aliases.push(c);
                continue;
            }
            if let Some(id) = self.attr(c, "id")? {
                if self.ids.insert(id.clone(), c).is_some() {
                    return Err(self.attr_err(c, "id", format!("id \"{id}\" is declared twice")));
                }
            }
            self.collect_ids(c, aliases)?;
        }
        Ok(())
    }

    /// Mitsuba 3's `<alias id="existing" as="new"/>`: a second name for an object.
    fn resolve_aliases(&mut self, aliases: &[Node<'a, 'i>]) -> Result<()> {
        for &a in aliases {
            self.check_attrs(a, &["id", "as"])?;
            let (from, to) = (self.req_attr(a, "id")?, self.req_attr(a, "as")?);
            let Some(&target) = self.ids.get(&from) else {
                return Err(self.attr_err(a, "id", format!("<alias> of unknown id \"{from}\"")));
            };
            if self.ids.insert(to.clone(), target).is_some() {
                return Err(self.attr_err(a, "as", format!("id \"{to}\" is declared twice")));
            }
        }
        Ok(())
    }

    /// The children of `node`, with `<include>`s replaced by what they include.
    pub fn children(&self, node: Node<'a, 'i>) -> Vec<Node<'a, 'i>> {
        self.children.get(&key(node)).cloned().unwrap_or_else(|| node.children().collect())
    }

    /// A relative file name found through the resolver (absolute names as given); a name found nowhere
    /// is returned relative to the scene's directory, for the error message.
    pub fn resolve(&self, name: &str) -> PathBuf {
        let p = Path::new(name);
        let path = if p.is_absolute() {
            p.to_path_buf()
        } else {
            self.search.iter().map(|d| d.join(p)).find(|c| c.exists()).unwrap_or_else(|| self.dir.join(p))
        };
        self.resolved.borrow_mut().push(path.clone());
        path
    }

    fn source(&self, node: Node) -> &Source {
        let doc = key(node).0;
        self.sources.iter().find(|s| s.doc == doc).expect("every element comes from a parsed source")
    }

    fn file_of(&self, node: Node) -> Arc<PathBuf> {
        self.source(node).file.clone()
    }

    /// Whether `node` comes from a file written for Mitsuba before 2.0.
    pub fn legacy(&self, node: Node) -> bool {
        self.source(node).legacy
    }

    /// A parameter's `name`, upgraded from a pre-2.0 file's camelCase as Mitsuba 3's `upgrade_tree` does.
    pub fn param_name(&self, node: Node) -> Result<String> {
        let name = self.req_attr(node, "name")?;
        if !self.legacy(node) {
            return Ok(name);
        }
        let name = snake_case(&name);
        let in_diffuse =
            node.parent().is_some_and(|p| p.has_tag_name("bsdf") && p.attribute("type") == Some("diffuse"));
        Ok(if in_diffuse && name == "diffuse_reflectance" { "reflectance".to_string() } else { name })
    }

    /// Location of byte offset `pos` in the document of `node`.
    fn loc_in(&self, node: Node, pos: usize) -> SourceLoc {
        let p = node.document().text_pos_at(pos);
        SourceLoc { file: self.file_of(node), line: p.row, col: p.col }
    }

    /// Location of an element (its `<`).
    pub fn loc(&self, node: Node) -> SourceLoc {
        self.loc_in(node, node.range().start)
    }

    /// Location of an attribute's value, or of the element when the attribute is absent.
    pub fn attr_loc(&self, node: Node, name: &str) -> SourceLoc {
        match node.attribute_node(name) {
            Some(a) => self.loc_in(node, a.range_value().start),
            None => self.loc(node),
        }
    }

    /// An error at an element.
    pub fn err(&self, node: Node, msg: impl Into<String>) -> SceneError {
        SceneError::new(self.loc(node), msg)
    }

    /// An error at an attribute's value.
    pub fn attr_err(&self, node: Node, name: &str, msg: impl Into<String>) -> SceneError {
        SceneError::new(self.attr_loc(node, name), msg)
    }

    /// An error at an attribute of an element whose source is not registered yet.
    fn attr_err_in(&self, file: &Arc<PathBuf>, node: Node, name: &str, msg: String) -> SceneError {
        let pos = node.attribute_node(name).map_or(node.range().start, |a| a.range_value().start);
        let p = node.document().text_pos_at(pos);
        SceneError::new(SourceLoc { file: file.clone(), line: p.row, col: p.col }, msg)
    }

    /// An attribute with `$name` parameters substituted.
    pub fn attr(&self, node: Node, name: &str) -> Result<Option<String>> {
        match node.attribute(name) {
            None => Ok(None),
            Some(v) => self.substitute(v).map(Some).map_err(|m| self.attr_err(node, name, m)),
        }
    }

    /// An attribute that must be present.
    pub fn req_attr(&self, node: Node, name: &str) -> Result<String> {
        self.attr(node, name)?
            .ok_or_else(|| self.err(node, format!("<{}> needs a `{name}` attribute", node.tag_name().name())))
    }

    /// Rejects attributes outside `allowed` (Mitsuba's `check_attributes`).
    pub fn check_attrs(&self, node: Node, allowed: &[&str]) -> Result<()> {
        for a in node.attributes() {
            if !allowed.contains(&a.name()) || a.namespace().is_some() {
                let msg = format!(
                    "unexpected attribute `{}` on <{}>; expected one of: {}",
                    a.name(),
                    node.tag_name().name(),
                    allowed.join(", ")
                );
                return Err(SceneError::new(self.loc_in(node, a.range().start), msg));
            }
        }
        Ok(())
    }

    /// Replaces each `$name` by its parameter value.
    fn substitute(&self, v: &str) -> std::result::Result<String, String> {
        if !v.contains('$') {
            return Ok(v.to_string());
        }
        let mut out = String::with_capacity(v.len());
        let mut rest = v;
        while let Some(i) = rest.find('$') {
            out.push_str(&rest[..i]);
            let after = &rest[i + 1..];
            let n = after.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).unwrap_or(after.len());
            let name = &after[..n];
            match self.params.get(name) {
                Some(val) if !name.is_empty() => out.push_str(val),
                _ => {
                    return Err(format!(
                        "parameter `${name}` has no value; declare <default name=\"{name}\" value=\"...\"/> or pass -D {name}=..."
                    ))
                }
            }
            rest = &after[n..];
        }
        out.push_str(rest);
        Ok(out)
    }

    /// The texture `obj`, built by the installed [`Ctx::texture_builder`].
    pub fn build_texture(&self, obj: Obj<'a, 'i>) -> Result<Arc<dyn Texture>> {
        match self.texture_builder {
            Some(build) => build(self, obj),
            None => Err(self.err(obj.at, "textures are not read here")),
        }
    }

    /// The object a `<ref id=".."/>` names.
    pub fn lookup(&self, r: Node<'a, 'i>) -> Result<Node<'a, 'i>> {
        let id = self.req_attr(r, "id")?;
        self.ids.get(&id).copied().ok_or_else(|| self.attr_err(r, "id", format!("reference to unknown id \"{id}\"")))
    }

    /// Enters the building of `node` (reached through `via`): detects cycles and bounds the nesting depth.
    pub fn enter(&self, node: Node, via: Node) -> Result<Guard<'_>> {
        let mut s = self.stack.borrow_mut();
        if s.contains(&key(node)) {
            return Err(self.err(via, "cyclic reference: this object contains itself"));
        }
        if s.len() >= MAX_DEPTH {
            return Err(self.err(via, format!("objects are nested more than {MAX_DEPTH} deep")));
        }
        s.push(key(node));
        Ok(Guard { stack: &self.stack })
    }
}

/// Whether a scene `version` ("major.minor.patch", as Mitsuba 3 requires) predates Mitsuba 2.0.
fn is_legacy(v: &str) -> std::result::Result<bool, String> {
    let parts: Vec<&str> = v.split(['.', ' ']).filter(|p| !p.is_empty()).collect();
    let nums: Option<Vec<u32>> = parts.iter().map(|p| p.parse().ok()).collect();
    match nums.as_deref() {
        Some(&[major, _, _]) => Ok(major < 2),
        _ => Err(format!("expected a version such as \"3.0.0\" (three numbers), found \"{v}\"")),
    }
}

/// `toWorld` to `to_world`, `intIOR` to `int_ior` (Mitsuba 3's `upgrade_tree`).
fn snake_case(name: &str) -> String {
    let mut out = String::with_capacity(name.len() + 4);
    let b: Vec<char> = name.chars().collect();
    let mut i = 0;
    while i < b.len() {
        out.push(b[i]);
        if i + 1 < b.len() && b[i].is_ascii_lowercase() && b[i + 1].is_ascii_uppercase() {
            out.push('_');
            i += 1;
            while i < b.len() && b[i].is_ascii_uppercase() {
                out.push(b[i].to_ascii_lowercase());
                i += 1;
            }
            continue;
        }
        i += 1;
    }
    out
}

/// Byte offset of the first element nested deeper than `limit`, found by a quote- and comment-aware scan.
pub(crate) fn too_deep(text: &str, limit: usize) -> Option<usize> {
    let b = text.as_bytes();
    let (mut i, mut depth) = (0usize, 0usize);
    let skip_to = |from: usize, end: &str| text[from..].find(end).map_or(b.len(), |k| from + k + end.len());
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &text[i..];
        if rest.starts_with("<!--") {
            i = skip_to(i + 4, "-->");
        } else if rest.starts_with("<![CDATA[") {
            i = skip_to(i + 9, "]]>");
        } else if rest.starts_with("<?") {
            i = skip_to(i + 2, "?>");
        } else if rest.starts_with("<!") {
            i = skip_to(i + 2, ">");
        } else if rest.starts_with("</") {
            depth = depth.saturating_sub(1);
            i = skip_to(i + 2, ">");
        } else {
            depth += 1;
            if depth > limit {
                return Some(i);
            }
            let (mut j, mut quote) = (i + 1, None);
            while j < b.len() {
                match (quote, b[j]) {
                    (None, q @ (b'"' | b'\'')) => quote = Some(q),
                    (Some(q), c) if c == q => quote = None,
                    (None, b'>') => break,
                    _ => {}
                }
                j += 1;
            }
            if j > i + 1 && j < b.len() && b[j - 1] == b'/' {
                depth -= 1;
            }
            i = j + 1;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::snake_case;

    #[test]
    fn camel_case_names_upgrade_as_mitsuba_does() {
        assert_eq!(snake_case("toWorld"), "to_world");
        assert_eq!(snake_case("intIOR"), "int_ior");
        assert_eq!(snake_case("sampleCount"), "sample_count");
        assert_eq!(snake_case("fov"), "fov");
        assert_eq!(snake_case("already_snake"), "already_snake");
    }
}
