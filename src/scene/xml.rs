//! The parsed XML document with its source locations, `$name` substitution, ids and the nesting guard.

use super::desc::SourceLoc;
use super::error::{Result, SceneError};
use roxmltree::{Node, NodeId};
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

/// Deepest chain of nested or referenced objects accepted (a guard against stack exhaustion).
pub(crate) const MAX_DEPTH: usize = 64;

/// Everything the builders need to read the document and report located errors.
pub(crate) struct Ctx<'a, 'i> {
    /// The parsed document.
    pub doc: &'a roxmltree::Document<'i>,
    /// The scene file, for locations.
    pub file: Arc<PathBuf>,
    /// Directory that relative file names are resolved against.
    pub dir: PathBuf,
    /// `<default>` values, overridden by `-D`.
    pub params: HashMap<String, String>,
    /// Objects carrying an `id`.
    pub ids: HashMap<String, Node<'a, 'i>>,
    stack: RefCell<Vec<NodeId>>,
}

/// Pops the nesting stack when an object has been built.
pub(crate) struct Guard<'s> {
    stack: &'s RefCell<Vec<NodeId>>,
}

impl Drop for Guard<'_> {
    fn drop(&mut self) {
        self.stack.borrow_mut().pop();
    }
}

impl<'a, 'i> Ctx<'a, 'i> {
    /// A context without parameters or ids yet.
    pub fn new(doc: &'a roxmltree::Document<'i>, file: Arc<PathBuf>, dir: PathBuf) -> Self {
        Self { doc, file, dir, params: HashMap::new(), ids: HashMap::new(), stack: RefCell::new(Vec::new()) }
    }

    /// Location of a byte offset.
    pub fn loc_at(&self, pos: usize) -> SourceLoc {
        let p = self.doc.text_pos_at(pos);
        SourceLoc { file: self.file.clone(), line: p.row, col: p.col }
    }

    /// Location of an element (its `<`).
    pub fn loc(&self, node: Node) -> SourceLoc {
        self.loc_at(node.range().start)
    }

    /// Location of an attribute's value, or of the element when the attribute is absent.
    pub fn attr_loc(&self, node: Node, name: &str) -> SourceLoc {
        match node.attribute_node(name) {
            Some(a) => self.loc_at(a.range_value().start),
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
                return Err(SceneError::new(self.loc_at(a.range().start), msg));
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

    /// The object a `<ref id=".."/>` names.
    pub fn lookup(&self, r: Node<'a, 'i>) -> Result<Node<'a, 'i>> {
        let id = self.req_attr(r, "id")?;
        self.ids.get(&id).copied().ok_or_else(|| self.attr_err(r, "id", format!("reference to unknown id \"{id}\"")))
    }

    /// Enters the building of `node` (reached through `via`): detects cycles and bounds the nesting depth.
    pub fn enter(&self, node: Node, via: Node) -> Result<Guard<'_>> {
        let mut s = self.stack.borrow_mut();
        if s.contains(&node.id()) {
            return Err(self.err(via, "cyclic reference: this object contains itself"));
        }
        if s.len() >= MAX_DEPTH {
            return Err(self.err(via, format!("objects are nested more than {MAX_DEPTH} deep")));
        }
        s.push(node.id());
        Ok(Guard { stack: &self.stack })
    }
}

/// Deepest element nesting accepted before parsing (the XML parser recurses once per level).
pub(crate) const MAX_XML_DEPTH: usize = 512;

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
