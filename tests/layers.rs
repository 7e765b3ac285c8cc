//! No import cycle between the rooms of `src/`, the rule of the README's Layout section: a room (a folder
//! directly under `src/`, or a `.rs` file directly in it, such as `scene`, `bsdf` or `skip.rs`) may import only
//! from rooms below it.
//!
//! What counts as an import, file by file (the edges of `shared/tools/import_cycles.py`, with `super::` read as Rust reads it), after dropping
//! `#[cfg(test)] mod NAME { ... }` blocks (tests may import anything) and then `//` comments:
//! - `use crate::a::b::{c, d::e as f};`, with one level of braces expanded (`self` ignored, `as` aliases
//!   stripped), and any `crate::a::b` path anywhere in the text, each going to the longest prefix of the path
//!   that is a module of ours (a file's module: its path under `src/` without `.rs` and without a trailing
//!   `mod`, `lib` or `main`);
//! - `super::a::b` paths, from the parent of the file's module, as Rust reads them (the script resolves them
//!   one level too high in a file that is not a `mod.rs`, which can only hide or invent an edge);
//! - in a `mod.rs`, `lib.rs` or `main.rs`, `name::item` where `name` is a child module of that module (the rows
//!   of a registry table, such as `blend::build`).
//!
//! An import between files of two rooms is an edge between the rooms; any strongly connected component of more
//! than one room is a cycle. The check reads the sources only and does not link the library.

mod check {
    use std::collections::{BTreeMap, BTreeSet};
    use std::fs;
    use std::path::{Path, PathBuf};

    /// A module path under `src/` (`["scene", "props"]`; the crate root is empty).
    type Module = Vec<String>;
    /// For each importing room and each room it imports, the (importing file, imported file) pairs, sorted;
    /// the files relative to the parent of `src/` (`src/scene/desc.rs`).
    pub type RoomEdges = BTreeMap<String, BTreeMap<String, Vec<(PathBuf, PathBuf)>>>;

    /// Every `.rs` file under `dir`, depth first (symbolic links are not followed).
    fn rust_files(dir: &Path, out: &mut BTreeSet<PathBuf>) {
        let entries = fs::read_dir(dir).unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()));
        for entry in entries {
            let entry = entry.unwrap_or_else(|e| panic!("listing {}: {e}", dir.display()));
            let path = entry.path();
            let kind = entry.file_type().unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            if kind.is_dir() {
                rust_files(&path, out);
            } else if kind.is_file() && path.extension().is_some_and(|e| e == "rs") {
                out.insert(path);
            }
        }
    }

    /// The names of `rel` (a path under `src/`), the last without its extension.
    fn names(rel: &Path) -> Vec<String> {
        let mut parts: Vec<String> = rel.iter().map(|c| c.to_string_lossy().into_owned()).collect();
        if let Some(last) = parts.last_mut() {
            if let Some(stem) = last.strip_suffix(".rs") {
                *last = stem.to_string();
            }
        }
        parts
    }

    /// The module of a file, given its path under `src/`: `bsdf/mod.rs` is `bsdf`, `lib.rs` the root.
    fn module_of(rel: &Path) -> Module {
        let mut parts = names(rel);
        if parts.last().is_some_and(|l| ["mod", "lib", "main"].contains(&l.as_str())) {
            parts.pop();
        }
        parts
    }

    /// A word character of a regular expression's `\w`.
    fn is_word(c: char) -> bool {
        c.is_alphanumeric() || c == '_'
    }

    /// A white-space character of a regular expression's `\s` (Python's `str.isspace`).
    fn is_space(c: char) -> bool {
        c.is_whitespace() || ('\u{1c}'..='\u{1f}').contains(&c)
    }

    /// The end of `lit` when `t` holds it at `i`.
    fn lit(t: &[char], i: usize, lit: &str) -> Option<usize> {
        let mut j = i;
        for c in lit.chars() {
            if t.get(j) != Some(&c) {
                return None;
            }
            j += 1;
        }
        Some(j)
    }

    /// The end of the run of characters from `i` that satisfy `f`.
    fn skip(t: &[char], mut i: usize, f: impl Fn(char) -> bool) -> usize {
        while i < t.len() && f(t[i]) {
            i += 1;
        }
        i
    }

    /// Whether a word may start at `i` (a `\b` before a word character).
    fn word_start(t: &[char], i: usize) -> bool {
        i == 0 || !is_word(t[i - 1])
    }

    fn string(t: &[char]) -> String {
        t.iter().collect()
    }

    /// Every match of `at` (which answers a match starting at an index with its value and end), left to right
    /// and without overlaps, as a regular expression's `finditer`.
    fn find_all<R>(t: &[char], at: impl Fn(&[char], usize) -> Option<(R, usize)>) -> Vec<(usize, R, usize)> {
        let mut out = Vec::new();
        let mut i = 0;
        while i < t.len() {
            match at(t, i) {
                Some((r, end)) => {
                    out.push((i, r, end));
                    i = end.max(i + 1);
                }
                None => i += 1,
            }
        }
        out
    }

    /// `#[cfg(test)]\s*mod\s+\w+\s*\{` at `i`.
    fn test_mod_at(t: &[char], i: usize) -> Option<((), usize)> {
        let j = skip(t, lit(t, i, "#[cfg(test)]")?, is_space);
        let j = lit(t, j, "mod")?;
        let k = skip(t, j, is_space);
        let w = skip(t, k, is_word);
        let b = skip(t, w, is_space);
        (k > j && w > k && t.get(b) == Some(&'{')).then_some(((), b + 1))
    }

    /// `t` without its `#[cfg(test)] mod NAME { ... }` blocks (braces counted, strings and comments not told
    /// apart), then without its `//` comments.
    fn strip(t: &[char]) -> Vec<char> {
        let mut kept = Vec::with_capacity(t.len());
        let mut from = 0;
        for (start, (), end) in find_all(t, test_mod_at) {
            if start < from {
                continue;
            }
            kept.extend_from_slice(&t[from..start]);
            let (mut depth, mut j) = (1, end);
            while j < t.len() && depth > 0 {
                match t[j] {
                    '{' => depth += 1,
                    '}' => depth -= 1,
                    _ => {}
                }
                j += 1;
            }
            from = j;
        }
        kept.extend_from_slice(&t[from..]);
        let mut out = Vec::with_capacity(kept.len());
        let mut i = 0;
        while i < kept.len() {
            if kept[i] == '/' && kept.get(i + 1) == Some(&'/') {
                while i < kept.len() && kept[i] != '\n' {
                    i += 1;
                }
            } else {
                out.push(kept[i]);
                i += 1;
            }
        }
        out
    }

    /// `\buse\s+crate::([\w:]+)(?:::\{([^;]*)\})?\s*;` at `i`: the head and the text between the braces.
    #[allow(clippy::type_complexity)]
    fn use_at(t: &[char], i: usize) -> Option<((String, Option<String>), usize)> {
        if !word_start(t, i) {
            return None;
        }
        let j = lit(t, i, "use")?;
        let k = skip(t, j, is_space);
        if k == j {
            return None;
        }
        let head = lit(t, k, "crate::")?;
        let run = skip(t, head, |c| is_word(c) || c == ':');
        for end in (head + 1..=run).rev() {
            if let Some(open) = lit(t, end, "::{") {
                if let Some(semi) = (open..t.len()).find(|&s| t[s] == ';') {
                    let mut close = semi;
                    while close > open && is_space(t[close - 1]) {
                        close -= 1;
                    }
                    if close > open && t[close - 1] == '}' {
                        return Some(((string(&t[head..end]), Some(string(&t[open..close - 1]))), semi + 1));
                    }
                }
            }
            let semi = skip(t, end, is_space);
            if t.get(semi) == Some(&';') {
                return Some(((string(&t[head..end]), None), semi + 1));
            }
        }
        None
    }

    /// `\b{keyword}((?:\w+::)*\w+)` at `i` (`keyword` is `crate::` or `super::`): the path's names.
    fn path_at(t: &[char], i: usize, keyword: &str) -> Option<(Vec<String>, usize)> {
        if !word_start(t, i) {
            return None;
        }
        let mut j = lit(t, i, keyword)?;
        let mut path = Vec::new();
        loop {
            let w = skip(t, j, is_word);
            if w == j {
                break;
            }
            path.push(string(&t[j..w]));
            j = w;
            if lit(t, j, "::").is_some() && t.get(j + 2).is_some_and(|&c| is_word(c)) {
                j += 2;
            } else {
                break;
            }
        }
        (!path.is_empty()).then_some((path, j))
    }

    /// `(?<![:\w])(\w+)::\w+` at `i`: the first name.
    fn child_at(t: &[char], i: usize) -> Option<(String, usize)> {
        if i > 0 && (t[i - 1] == ':' || is_word(t[i - 1])) {
            return None;
        }
        let w = skip(t, i, is_word);
        let item = lit(t, w, "::")?;
        let end = skip(t, item, is_word);
        (w > i && end > item).then(|| (string(&t[i..w]), end))
    }

    /// Python's `str.split(" as ")[0]`, then `.strip("{} \n")`.
    fn unaliased(item: &str) -> &str {
        item.split(" as ").next().unwrap_or("").trim_matches(|c| matches!(c, '{' | '}' | ' ' | '\n'))
    }

    /// For each `.rs` file under `src`, the files of ours it imports (full paths).
    pub fn file_edges(src: &Path) -> BTreeMap<PathBuf, BTreeSet<PathBuf>> {
        let mut files = BTreeSet::new();
        rust_files(src, &mut files);
        let rel = |p: &Path| p.strip_prefix(src).expect("a file under src/").to_path_buf();
        let mods: BTreeMap<Module, PathBuf> = files.iter().map(|p| (module_of(&rel(p)), p.clone())).collect();
        let resolve = |path: &[String]| (1..=path.len()).rev().find_map(|n| mods.get(&path[..n]));
        let mut edges = BTreeMap::new();
        for p in &files {
            let bytes = fs::read(p).unwrap_or_else(|e| panic!("reading {}: {e}", p.display()));
            let text: Vec<char> = String::from_utf8_lossy(&bytes).chars().collect();
            let t = strip(&text);
            let mut to = BTreeSet::new();
            let mut add = |target: Option<&PathBuf>| {
                if let Some(target) = target.filter(|&target| target != p) {
                    to.insert(target.clone());
                }
            };
            for (_, (head, braced), _) in find_all(&t, use_at) {
                let head: Vec<String> = head.split("::").filter(|s| !s.is_empty()).map(String::from).collect();
                if let Some(braced) = &braced {
                    for item in braced.split(',') {
                        let item = unaliased(item.trim_matches(is_space));
                        let mut path = head.clone();
                        path.extend(item.split("::").filter(|s| !s.is_empty() && *s != "self").map(String::from));
                        add(resolve(&path));
                    }
                }
                if braced.as_deref().is_none_or(str::is_empty) {
                    add(resolve(&head));
                }
            }
            for (_, path, _) in find_all(&t, |t, i| path_at(t, i, "crate::")) {
                add(resolve(&path));
            }
            let here = module_of(&rel(p));
            let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            // `super` is the parent of the file's module, for a `mod.rs` as for any other file.
            let base = &here[..here.len().saturating_sub(1)];
            for (_, path, _) in find_all(&t, |t, i| path_at(t, i, "super::")) {
                add(resolve(&[base, &path[..]].concat()));
            }
            if ["mod.rs", "lib.rs", "main.rs"].contains(&name.as_str()) {
                for (_, child, _) in find_all(&t, child_at) {
                    let mut module = here.clone();
                    module.push(child);
                    add(mods.get(&module));
                }
            }
            edges.insert(p.clone(), to);
        }
        edges
    }

    /// The edges between the rooms of `src`, each with the file imports that make it.
    pub fn room_edges(src: &Path) -> RoomEdges {
        let shown = |p: &Path| p.strip_prefix(src.parent().unwrap_or(src)).expect("a file under src/").to_path_buf();
        let room = |p: &Path| {
            let first = p.strip_prefix(src).expect("a file under src/").iter().next().expect("a file name");
            first.to_string_lossy().into_owned()
        };
        let mut rooms = RoomEdges::new();
        for (p, targets) in file_edges(src) {
            for t in targets {
                if room(&t) != room(&p) {
                    rooms.entry(room(&p)).or_default().entry(room(&t)).or_default().push((shown(&p), shown(&t)));
                }
            }
        }
        for pairs in rooms.values_mut().flat_map(BTreeMap::values_mut) {
            pairs.sort();
        }
        rooms
    }

    /// The strongly connected components of more than one room (Tarjan), each sorted, the largest first.
    pub fn cycles(edges: &RoomEdges) -> Vec<Vec<String>> {
        struct Tarjan<'a> {
            edges: &'a RoomEdges,
            index: BTreeMap<&'a str, usize>,
            low: BTreeMap<&'a str, usize>,
            stack: Vec<&'a str>,
            on_stack: BTreeSet<&'a str>,
            comps: Vec<Vec<String>>,
        }
        impl<'a> Tarjan<'a> {
            fn strong(&mut self, v: &'a str) {
                let n = self.index.len();
                self.index.insert(v, n);
                self.low.insert(v, n);
                self.stack.push(v);
                self.on_stack.insert(v);
                let edges = self.edges;
                for w in edges.get(v).into_iter().flat_map(BTreeMap::keys) {
                    let w = w.as_str();
                    if !self.index.contains_key(w) {
                        self.strong(w);
                        let low = self.low[v].min(self.low[w]);
                        self.low.insert(v, low);
                    } else if self.on_stack.contains(w) {
                        let low = self.low[v].min(self.index[w]);
                        self.low.insert(v, low);
                    }
                }
                if self.low[v] == self.index[v] {
                    let mut comp = Vec::new();
                    loop {
                        let w = self.stack.pop().expect("v is on the stack");
                        self.on_stack.remove(w);
                        comp.push(w.to_string());
                        if w == v {
                            break;
                        }
                    }
                    if comp.len() > 1 {
                        comp.sort();
                        self.comps.push(comp);
                    }
                }
            }
        }
        let rooms: BTreeSet<&str> =
            edges.iter().flat_map(|(a, to)| std::iter::once(a).chain(to.keys())).map(String::as_str).collect();
        let mut tarjan = Tarjan {
            edges,
            index: BTreeMap::new(),
            low: BTreeMap::new(),
            stack: Vec::new(),
            on_stack: BTreeSet::new(),
            comps: Vec::new(),
        };
        for v in rooms {
            if !tarjan.index.contains_key(v) {
                tarjan.strong(v);
            }
        }
        let mut comps = tarjan.comps;
        comps.sort_by(|a, b| b.len().cmp(&a.len()).then_with(|| a.cmp(b)));
        comps
    }

    /// Each cycle's rooms and, for each edge between two of them, up to 3 of the imports that make it.
    pub fn report(edges: &RoomEdges, cycles: &[Vec<String>]) -> String {
        use std::fmt::Write;
        let mut out = String::new();
        for comp in cycles {
            writeln!(out, "{} rooms: {}", comp.len(), comp.join(", ")).expect("writing to a String");
            for a in comp {
                for (b, pairs) in edges.get(a).into_iter().flatten().filter(|(b, _)| comp.contains(b)) {
                    let shown: Vec<String> =
                        pairs.iter().take(3).map(|(x, y)| format!("{}->{}", x.display(), y.display())).collect();
                    let more = if pairs.len() > 3 { format!(" (+{})", pairs.len() - 3) } else { String::new() };
                    writeln!(out, "  {a} -> {b}: {}{more}", shown.join(", ")).expect("writing to a String");
                }
            }
        }
        let largest = cycles.first().map_or(0, Vec::len);
        writeln!(out, "{} cycles between rooms of src/, largest {largest} rooms", cycles.len())
            .expect("writing to a String");
        out += "a room may import only from rooms below it; see README.md, Layout";
        out
    }
}

use std::fs;
use std::path::{Path, PathBuf};

use check::{cycles, file_edges, report, room_edges};

#[test]
fn no_import_cycle_between_rooms() {
    let src = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/src"));
    let edges = room_edges(src);
    let found = cycles(&edges);
    assert!(found.is_empty(), "import cycles between the rooms of src/:\n{}", report(&edges, &found));
}

/// A tree of sources under the temporary directory, removed when dropped.
struct Tree(PathBuf);

impl Tree {
    /// `files` (paths under `src/`, contents) written under a directory unique to this process and `name`.
    fn new(name: &str, files: &[(&str, &str)]) -> Tree {
        let root = std::env::temp_dir().join(format!("caustic-layers-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&root);
        for (path, text) in files {
            let path = root.join("src").join(path);
            fs::create_dir_all(path.parent().expect("a file in a folder")).expect("creating the folder");
            fs::write(&path, text).expect("writing the file");
        }
        Tree(root)
    }

    fn src(&self) -> PathBuf {
        self.0.join("src")
    }
}

impl Drop for Tree {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

/// The room edge `a -> b` as shown (`src/a/mod.rs`), empty when there is none.
fn pairs(edges: &check::RoomEdges, a: &str, b: &str) -> Vec<(String, String)> {
    let shown = |p: &Path| p.display().to_string();
    edges.get(a).and_then(|to| to.get(b)).into_iter().flatten().map(|(x, y)| (shown(x), shown(y))).collect()
}

fn pair(x: &str, y: &str) -> (String, String) {
    (x.to_string(), y.to_string())
}

#[test]
fn use_crate_both_ways_is_one_cycle() {
    let tree = Tree::new(
        "use",
        &[
            ("lib.rs", "pub mod a;\npub mod b;\nmod c;\n"),
            ("a/mod.rs", "use crate::b::{inner::Deep, Thing as Other};\npub struct A;\n"),
            ("b/mod.rs", "pub mod inner;\npub struct Thing;\npub fn f() -> crate::a::A {\n    crate::a::A\n}\n"),
            ("b/inner.rs", "pub struct Deep;\n"),
            ("c.rs", "use crate::a::A;\n"),
        ],
    );
    let edges = room_edges(&tree.src());
    let found = cycles(&edges);
    assert_eq!(found, vec![vec!["a".to_string(), "b".to_string()]]);
    assert_eq!(
        pairs(&edges, "a", "b"),
        vec![pair("src/a/mod.rs", "src/b/inner.rs"), pair("src/a/mod.rs", "src/b/mod.rs")]
    );
    assert_eq!(pairs(&edges, "b", "a"), vec![pair("src/b/mod.rs", "src/a/mod.rs")]);
    assert_eq!(pairs(&edges, "c.rs", "a"), vec![pair("src/c.rs", "src/a/mod.rs")]);
    let message = report(&edges, &found);
    assert!(message.contains("2 rooms: a, b\n"), "{message}");
    assert!(message.contains("  a -> b: src/a/mod.rs->src/b/inner.rs, src/a/mod.rs->src/b/mod.rs\n"), "{message}");
    assert!(message.contains("  b -> a: src/b/mod.rs->src/a/mod.rs\n"), "{message}");
    assert!(message.ends_with("a room may import only from rooms below it; see README.md, Layout"), "{message}");
}

#[test]
fn super_path_makes_a_cycle() {
    let tree = Tree::new(
        "super",
        &[
            ("lib.rs", "mod a;\nmod b;\n"),
            ("a/mod.rs", "pub fn f() {\n    super::b::g();\n}\n"),
            ("b/mod.rs", "use crate::a::f;\npub fn g() {}\npub fn h() {\n    f();\n}\n"),
        ],
    );
    let edges = room_edges(&tree.src());
    assert_eq!(pairs(&edges, "a", "b"), vec![pair("src/a/mod.rs", "src/b/mod.rs")]);
    assert_eq!(cycles(&edges), vec![vec!["a".to_string(), "b".to_string()]]);
}

#[test]
fn super_in_a_plain_file_is_its_folder() {
    // In c/leaf.rs, `super::inner` is c/inner.rs, not the room `inner`, which imports c: no cycle.
    let tree = Tree::new(
        "super_leaf",
        &[
            ("lib.rs", "mod c;\nmod inner;\n"),
            ("c/mod.rs", "mod inner;\nmod leaf;\npub struct C;\n"),
            ("c/inner.rs", "pub struct T;\n"),
            ("c/leaf.rs", "use super::inner::T;\n"),
            ("inner/mod.rs", "use crate::c::C;\n"),
        ],
    );
    let edges = room_edges(&tree.src());
    assert!(pairs(&edges, "c", "inner").is_empty(), "{edges:?}");
    assert!(cycles(&edges).is_empty());
}

#[test]
fn registry_row_names_a_child() {
    // The row `child::build` in a's mod.rs is an import of a/child.rs: an edge inside room a, so the cycle is
    // a/child.rs -> b -> a/mod.rs, with the registry's edge between the two files of a.
    let tree = Tree::new(
        "registry",
        &[
            ("lib.rs", "mod a;\nmod b;\npub const ROOMS: [fn(); 1] = [b::build];\n"),
            (
                "a/mod.rs",
                "mod child;\npub struct A;\npub const BUILD: &[(&str, fn())] = &[(\"child\", child::build)];\n",
            ),
            ("a/child.rs", "pub fn build() {\n    let _ = crate::b::B;\n}\n"),
            ("b/mod.rs", "use crate::a::A;\npub struct B;\npub fn build() {}\n"),
        ],
    );
    let src = tree.src();
    let files = file_edges(&src);
    let to = |from: &str| files[&src.join(from)].iter().map(|p| p.strip_prefix(&src).expect("ours").to_path_buf());
    assert_eq!(to("a/mod.rs").collect::<Vec<_>>(), vec![PathBuf::from("a/child.rs")]);
    assert_eq!(to("lib.rs").collect::<Vec<_>>(), vec![PathBuf::from("b/mod.rs")]);
    let edges = room_edges(&src);
    assert_eq!(pairs(&edges, "a", "b"), vec![pair("src/a/child.rs", "src/b/mod.rs")]);
    assert_eq!(pairs(&edges, "lib.rs", "b"), vec![pair("src/lib.rs", "src/b/mod.rs")]);
    assert_eq!(cycles(&edges), vec![vec!["a".to_string(), "b".to_string()]]);
}

#[test]
fn test_modules_and_comments_do_not_count() {
    let b = "// use crate::a::A;\n/// See [`crate::a::A`].\npub struct B;\n\
             #[cfg(test)]\nmod tests {\n    use crate::a::A;\n    fn f() {\n        if true {\n            \
             let _ = crate::a::A;\n        }\n    }\n}\npub fn g() {} // crate::a::A\n";
    let files = [("lib.rs", "mod a;\nmod b;\n"), ("a/mod.rs", "use crate::b::B;\npub struct A;\n"), ("b/mod.rs", b)];
    let tree = Tree::new("tests", &files);
    let edges = room_edges(&tree.src());
    assert_eq!(pairs(&edges, "a", "b"), vec![pair("src/a/mod.rs", "src/b/mod.rs")]);
    assert!(!edges.contains_key("b"), "{edges:?}");
    assert!(cycles(&edges).is_empty());

    // The same import after the test module counts.
    let b = format!("{b}pub fn h() -> crate::a::A {{\n    crate::a::A\n}}\n");
    let tree = Tree::new("tests-control", &[files[0], files[1], ("b/mod.rs", &b)]);
    assert_eq!(cycles(&room_edges(&tree.src())), vec![vec!["a".to_string(), "b".to_string()]]);
}

#[test]
fn chain_without_back_edge_is_no_cycle() {
    let tree = Tree::new(
        "chain",
        &[
            ("lib.rs", "mod a;\nmod b;\nmod c;\n"),
            ("a/mod.rs", "use crate::b::B;\npub struct A;\n"),
            ("b/mod.rs", "use crate::c::{C, self};\npub struct B;\n"),
            ("c/mod.rs", "pub struct C;\n"),
        ],
    );
    let edges = room_edges(&tree.src());
    assert_eq!(pairs(&edges, "a", "b"), vec![pair("src/a/mod.rs", "src/b/mod.rs")]);
    assert_eq!(pairs(&edges, "b", "c"), vec![pair("src/b/mod.rs", "src/c/mod.rs")]);
    assert!(cycles(&edges).is_empty(), "{edges:?}");
}
